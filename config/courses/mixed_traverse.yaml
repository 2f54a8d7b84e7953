# Sample bag course (several minutes at 0.1 m/s): soils and slopes change along the way.
# Table winners: mars_simulant/flat 0.13 m, dry_sand/flat 0.17, dry_sand/slope:15 0.15,
# clayey_soil/flat 0.17, clayey_soil/slope:10 0.145, mars_simulant/obstacle:0.1 0.165 m.
name: mixed_traverse
segments:
  - start_m: -5.0
    end_m: 3.0
    profile: flat
    soil: mars_simulant
  - start_m: 3.0
    end_m: 5.5
    profile: flat
    soil: dry_sand
  - start_m: 5.5
    end_m: 8.0
    profile: "slope:15"
    soil: dry_sand
  - start_m: 8.0
    end_m: 10.5
    profile: flat
    soil: clayey_soil
  - start_m: 10.5
    end_m: 13.0
    profile: "slope:10"
    soil: clayey_soil
  - start_m: 13.0
    end_m: 15.0
    profile: flat
    soil: mars_simulant
  - start_m: 15.0
    end_m: 16.0
    profile: "bump:0.10:1.0"
    soil: mars_simulant
  - start_m: 16.0
    end_m: 40.0
    profile: flat
    soil: mars_simulant
