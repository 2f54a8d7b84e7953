# Thesis sample simulation 2 (section 4.5.2, Figs 4.20-4.21): flat to x = 1.2 m, then a
# straight 20° incline, dry sand (the appendix's ground profile).
# Run: wheel-reconfig simulate --course config/courses/thesis_slope20.yaml --start moving --duration 12 --plot out/slope
name: thesis_slope20
segments:
  - start_m: -5.0
    end_m: 1.2
    profile: flat
    soil: dry_sand
  - start_m: 1.2
    end_m: 20.0
    profile: "slope:20"
    soil: dry_sand
