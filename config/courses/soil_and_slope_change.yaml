# Closed-loop HIL course (tests/closed_loop.rs, bags/): the soil changes, then the slope.
# Mars simulant flat (table winner r = 0.13 m), dry sand flat (0.17 m), then a 15° dry-sand
# incline (0.15 m) that runs to the end. Front wheel starts near x = 1.1 m.
name: soil_and_slope_change
segments:
  - start_m: -5.0
    end_m: 3.0
    profile: flat
    soil: mars_simulant
  - start_m: 3.0
    end_m: 6.0
    profile: flat
    soil: dry_sand
  - start_m: 6.0
    end_m: 40.0
    profile: "slope:15"
    soil: dry_sand
