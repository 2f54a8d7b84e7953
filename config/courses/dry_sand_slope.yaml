# Sample bag course: flat dry sand, then a 15° dry-sand incline to the end.
# Table winners: dry_sand/flat r = 0.17 m, dry_sand/slope:15 r = 0.15 m.
name: dry_sand_slope
segments:
  - start_m: -5.0
    end_m: 2.5
    profile: flat
    soil: dry_sand
  - start_m: 2.5
    end_m: 30.0
    profile: "slope:15"
    soil: dry_sand
