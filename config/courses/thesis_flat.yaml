# Thesis sample simulation 1 (section 4.5.2, Figs 4.17-4.19): horizontal flat ground, dry sand.
# Run: wheel-reconfig simulate --course config/courses/thesis_flat.yaml --start rest --plot out/flat
name: thesis_flat
segments:
  - start_m: -5.0
    end_m: 60.0
    profile: flat
    soil: dry_sand
