# A mixed course: flat dry sand, a 10° sandy-loam incline, then a 10 cm bump on clay.
# Segments must touch exactly (end_m of one = start_m of the next); each profile starts at
# the previous segment's end height.
name: sand_to_loam_hill
segments:
  - start_m: -5.0
    end_m: 1.5
    profile: flat
    soil: dry_sand
  - start_m: 1.5
    end_m: 4.0
    profile: "slope:10"
    soil: sandy_loam
  - start_m: 4.0
    end_m: 6.0
    profile: "bump:0.10:1.0"
    soil: clayey_soil
  - start_m: 6.0
    end_m: 30.0
    profile: flat
    soil: clayey_soil
