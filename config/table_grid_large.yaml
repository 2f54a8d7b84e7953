# Scale-out example grid for `table build --shard K/N` + `table merge` (README "Tables past one
# machine"; deploy/k8s, deploy/slurm). 10 soils x (flat + 30 slopes + 10 obstacles) x 25
# candidates = 410 cells, 10,250 plant runs of 10 s. Paths are relative to the repository root
# (run from there, as the container and the Slurm script do). The six deploy/soils files are
# synthetic looser/wetter variants of the thesis soils, made for this example only.
soils:
  - dry_sand                # thesis Table 4.3
  - sandy_loam              # thesis Table 4.3
  - clayey_soil             # thesis Table 4.3
  - mars_simulant           # thesis Table 3.2
  - deploy/soils/dry_sand_loose.yaml
  - deploy/soils/dry_sand_wet.yaml
  - deploy/soils/sandy_loam_loose.yaml
  - deploy/soils/sandy_loam_wet.yaml
  - deploy/soils/clayey_soil_loose.yaml
  - deploy/soils/clayey_soil_wet.yaml
slopes_deg: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30]
obstacles_m: [0.02, 0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20]
candidates:                 # radii evenly spread; width from the rover's coupling curve
  count: 25
  radius_min_m: 0.13
  radius_max_m: 0.17
weights:
  slip: 5.0
  egp: 1.0
  power: 1.0
run:                        # as config/table_grid.yaml
  duration_s: 10.0
  dt_s: 0.005
  duty_pct: 50.0
