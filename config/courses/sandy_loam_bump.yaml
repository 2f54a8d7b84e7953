# Sample bag course: flat sandy loam with a 10 cm half-sine bump (1 m long) at x = 2.5 m.
# Table winners: sandy_loam/flat and sandy_loam/obstacle:0.1 are both r = 0.17 m.
name: sandy_loam_bump
segments:
  - start_m: -5.0
    end_m: 2.5
    profile: flat
    soil: sandy_loam
  - start_m: 2.5
    end_m: 3.5
    profile: "bump:0.10:1.0"
    soil: sandy_loam
  - start_m: 3.5
    end_m: 30.0
    profile: flat
    soil: sandy_loam
