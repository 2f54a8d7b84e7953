# Thesis sample simulation 3 (section 4.5.2, Figs 4.22-4.23): flat to x = 1.2 m, then a
# half-sine obstacle 15 cm high and 1.2 m long (the appendix's 0.15*sin profile), dry sand.
# Run: wheel-reconfig simulate --course config/courses/thesis_bump15.yaml --start moving --duration 14 --plot out/bump
name: thesis_bump15
segments:
  - start_m: -5.0
    end_m: 1.2
    profile: flat
    soil: dry_sand
  - start_m: 1.2
    end_m: 2.4
    profile: "bump:0.15:1.2"
    soil: dry_sand
  - start_m: 2.4
    end_m: 60.0
    profile: flat
    soil: dry_sand
