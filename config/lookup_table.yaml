# Wheel look-up table made by `wheel-reconfig table build`; do not edit by hand
# (the fingerprint ties it to the model and rover configuration that made it).
format: wheel-reconfig-table/1
fingerprint: a7fe2ee94b3d5223fdc118a74439124d5c4d840fac27af2441d042d680fe3a75
model: plant
made_by: wheel-reconfig 0.1.0 (model version 1)
rover:
  geometry:
    design_radius_m: 0.15
    wheelbase_rear_m: 0.45
    wheelbase_front_m: 0.45
    bogie_pivot_m:
    - 0.375
    - 0.45
    rocker_pivot_m:
    - 0.55
    - 0.5
    chassis_cg_m:
    - 0.6
    - 0.5
    chassis_gyration_m: 0.5
  masses:
    link_density_kg_per_m: 10.0
    wheel_kg: 2.0
    motor_kg: 2.0
    chassis_kg: 30.0
  gravity_mps2: 3.711
  wheel_spin_inertia_kgm2: 0.0225
  contact:
    damping_n_s_per_m: 1500.0
    rest_speed_mps: 0.005
    shear_damping_n_s_per_m: 300.0
  joints:
    bogie_deg:
    - -30.0
    - 30.0
    stop_stiffness_nm_per_rad: 5000.0
    stop_damping_nm_s_per_rad: 100.0
  motor:
    voltage_v: 24.0
    stall_torque_nm: 30.0
    no_load_speed_rpm: 50.0
    stall_current_a: 10.0
    no_load_current_a: 0.0
    law: thesis
  actuator:
    radius_min_m: 0.13
    radius_max_m: 0.17
    rate_mps: 0.01
    coupling_m:
    - - 0.13
      - 0.22
    - - 0.17
      - 0.18
grid:
  soils:
  - dry_sand
  - sandy_loam
  - clayey_soil
  - mars_simulant
  slopes_deg:
  - 5.0
  - 10.0
  - 15.0
  - 20.0
  - 25.0
  - 30.0
  obstacles_m:
  - 0.05
  - 0.1
  - 0.15
  - 0.2
  candidates:
    count: 9
    radius_min_m: 0.13
    radius_max_m: 0.17
  weights:
    slip: 5.0
    egp: 1.0
    power: 1.0
    slip_floor: 0.01
    egp_floor_pa: 1.0
    power_floor_w: 0.01
  run:
    duration_s: 10.0
    dt_s: 0.005
    duty_pct: 50.0
soils:
- name: dry_sand
  n: 1.1
  kc: 900.0
  kphi: 1523400.0
  cohesion_pa: 1000.0
  friction_angle_deg: 30.0
  shear_modulus_m: 0.025
  unit_weight_n_m3: 15696.0
  a0: 0.4
  a1: 0.1
  lambda: 1.0
  kpc: null
  kpgamma: null
  source: thesis Table 4.3; unit weight assumed
- name: sandy_loam
  n: 0.7
  kc: 5300.0
  kphi: 1515000.0
  cohesion_pa: 1700.0
  friction_angle_deg: 29.0
  shear_modulus_m: 0.025
  unit_weight_n_m3: 14715.0
  a0: 0.4
  a1: 0.1
  lambda: 1.0
  kpc: null
  kpgamma: null
  source: thesis Table 4.3; unit weight assumed
- name: clayey_soil
  n: 0.5
  kc: 13200.0
  kphi: 692200.0
  cohesion_pa: 4140.0
  friction_angle_deg: 13.0
  shear_modulus_m: 0.01
  unit_weight_n_m3: 17658.0
  a0: 0.4
  a1: 0.1
  lambda: 1.0
  kpc: null
  kpgamma: null
  source: thesis Table 4.3; unit weight assumed
- name: mars_simulant
  n: 0.67
  kc: 67280.0
  kphi: 680.0
  cohesion_pa: 1330.0
  friction_angle_deg: 29.48
  shear_modulus_m: 0.018
  unit_weight_n_m3: 540.0
  a0: 0.4
  a1: 0.1
  lambda: 1.0
  kpc: 20.68
  kpgamma: 52.61
  source: thesis Table 3.2; K assumed
candidates:
- radius_m: 0.13
  width_m: 0.22
- radius_m: 0.135
  width_m: 0.215
- radius_m: 0.14
  width_m: 0.21
- radius_m: 0.14500000000000002
  width_m: 0.205
- radius_m: 0.15000000000000002
  width_m: 0.19999999999999998
- radius_m: 0.155
  width_m: 0.195
- radius_m: 0.16
  width_m: 0.19
- radius_m: 0.165
  width_m: 0.185
- radius_m: 0.17
  width_m: 0.18
cells:
- soil: dry_sand
  terrain:
    kind: flat
  metrics:
  - slip: 0.009370133756332966
    egp_pa: 2483.65828490205
    power_w: 5.044227469133547
    stuck: false
  - slip: 0.008969484849718124
    egp_pa: 2447.2911950455723
    power_w: 5.140002477118344
    stuck: false
  - slip: 0.008592394936438949
    egp_pa: 2416.075745520725
    power_w: 5.236591623051557
    stuck: false
  - slip: 0.00823613501252507
    egp_pa: 2389.6594413855564
    power_w: 5.334126326814805
    stuck: false
  - slip: 0.007898297722259121
    egp_pa: 2367.7542289117614
    power_w: 5.432743162835029
    stuck: false
  - slip: 0.007576741712912669
    egp_pa: 2350.1282658466503
    power_w: 5.532584744347657
    stuck: false
  - slip: 0.007269545479366288
    egp_pa: 2336.599565876282
    power_w: 5.633800739112057
    stuck: false
  - slip: 0.006974969987728337
    egp_pa: 2327.031179785833
    power_w: 5.736549023845109
    stuck: false
  - slip: 0.006691424722868412
    egp_pa: 2321.327670578309
    power_w: 5.840996996957147
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06528497267049072
    egp_pa: 2479.9392490839195
    power_w: 12.966611165968626
    stuck: false
  - slip: 0.06425829393659095
    egp_pa: 2443.6043416955763
    power_w: 13.430585945354192
    stuck: false
  - slip: 0.06326454629235259
    egp_pa: 2412.422697731792
    power_w: 13.895010364110561
    stuck: false
  - slip: 0.06229651270936402
    egp_pa: 2386.041851861368
    power_w: 14.35964835157623
    stuck: false
  - slip: 0.06136853889447231
    egp_pa: 2364.1707156196308
    power_w: 14.82569464745479
    stuck: false
  - slip: 0.06044684353050835
    egp_pa: 2346.580705576435
    power_w: 15.29068720219232
    stuck: false
  - slip: 0.059591908401346094
    egp_pa: 2333.0819793478977
    power_w: 15.760140239160899
    stuck: false
  - slip: 0.05873367592670519
    egp_pa: 2323.5456719179783
    power_w: 16.228351915867243
    stuck: false
  - slip: 0.05790485626790756
    egp_pa: 2317.8715601145545
    power_w: 16.69856328686884
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.13027111086210688
    egp_pa: 2464.2358961732157
    power_w: 20.631996830909607
    stuck: false
  - slip: 0.12878845362776367
    egp_pa: 2427.8302090399825
    power_w: 21.463321722756078
    stuck: false
  - slip: 0.12732299233192393
    egp_pa: 2396.586398925608
    power_w: 22.29352383622616
    stuck: false
  - slip: 0.1259047283495764
    egp_pa: 2370.138149022035
    power_w: 23.124766697363302
    stuck: false
  - slip: 0.1245597701339591
    egp_pa: 2348.1904059348794
    power_w: 23.958312831003123
    stuck: false
  - slip: 0.12320468919437084
    egp_pa: 2330.525695275106
    power_w: 24.788610866898917
    stuck: false
  - slip: 0.12197197982003875
    egp_pa: 2316.9328721495303
    power_w: 25.625634214326475
    stuck: false
  - slip: 0.12071173399494702
    egp_pa: 2307.3037012256013
    power_w: 26.45862688472446
    stuck: false
  - slip: 0.11950417967626592
    egp_pa: 2301.5213142456378
    power_w: 27.29397288860194
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.208269850763913
    egp_pa: 2438.123873347686
    power_w: 27.939175582342056
    stuck: false
  - slip: 0.20659511334371683
    egp_pa: 2401.491088668291
    power_w: 29.13046912750235
    stuck: false
  - slip: 0.2049915603097606
    egp_pa: 2370.0165310955217
    power_w: 30.324665589091172
    stuck: false
  - slip: 0.20352001914108675
    egp_pa: 2343.328890682451
    power_w: 31.518680683567528
    stuck: false
  - slip: 0.20193843618492582
    egp_pa: 2321.1849740186885
    power_w: 32.707652903248054
    stuck: false
  - slip: 0.200629929671528
    egp_pa: 2303.2511433311493
    power_w: 33.907201795071714
    stuck: false
  - slip: 0.19925053678942753
    egp_pa: 2289.4372507327166
    power_w: 35.09875964648092
    stuck: false
  - slip: 0.19798181631745979
    egp_pa: 2279.5425000684936
    power_w: 36.29371933098717
    stuck: false
  - slip: 0.19668014324497615
    egp_pa: 2273.4985391764317
    power_w: 37.485065381559814
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.3045922841371674
    egp_pa: 2403.634411048558
    power_w: 34.78004559971198
    stuck: false
  - slip: 0.3031636609767366
    egp_pa: 2366.5196983257188
    power_w: 36.32577909319264
    stuck: false
  - slip: 0.3020555016171265
    egp_pa: 2334.539129263757
    power_w: 37.87753424948704
    stuck: false
  - slip: 0.30099775945661
    egp_pa: 2307.38437479775
    power_w: 39.42869571283616
    stuck: false
  - slip: 0.2999457054728705
    egp_pa: 2284.7726240599427
    power_w: 40.97414911808042
    stuck: false
  - slip: 0.2988784108561325
    egp_pa: 2266.4435469851387
    power_w: 42.51849708664917
    stuck: false
  - slip: 0.2979957813336649
    egp_pa: 2252.1790633864
    power_w: 44.062991537925264
    stuck: false
  - slip: 0.29727153790473987
    egp_pa: 2241.814153030866
    power_w: 45.61312975697751
    stuck: false
  - slip: 0.29649650622877116
    egp_pa: 2235.306872473133
    power_w: 47.15380714442141
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.43041251446181406
    egp_pa: 2363.073445148416
    power_w: 41.076764527360936
    stuck: false
  - slip: 0.430379890506641
    egp_pa: 2324.9969093424997
    power_w: 42.979739733232364
    stuck: false
  - slip: 0.4301120278820673
    egp_pa: 2292.242187291414
    power_w: 44.87434163645342
    stuck: false
  - slip: 0.4298798029693948
    egp_pa: 2264.3752763254306
    power_w: 46.76614664591905
    stuck: false
  - slip: 0.42976997737054967
    egp_pa: 2241.0372767164354
    power_w: 48.65770383382505
    stuck: false
  - slip: 0.4296632839893031
    egp_pa: 2222.033268070383
    power_w: 50.53986360287417
    stuck: false
  - slip: 0.42983676959009326
    egp_pa: 2207.077571301712
    power_w: 52.42865698702277
    stuck: false
  - slip: 0.430401054720335
    egp_pa: 2196.003446296965
    power_w: 54.31999000710766
    stuck: false
  - slip: 0.4309018124503888
    egp_pa: 2188.7743270856904
    power_w: 56.20225561014091
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6366194206284466
    egp_pa: 2318.7408412963346
    power_w: 46.83331727325373
    stuck: true
  - slip: 0.6401190680307843
    egp_pa: 2279.4296379437105
    power_w: 49.07290626685726
    stuck: true
  - slip: 0.6439039018724914
    egp_pa: 2245.5669594668884
    power_w: 51.304964924784784
    stuck: true
  - slip: 0.6502969291639357
    egp_pa: 2216.465909838651
    power_w: 53.554515040076545
    stuck: true
  - slip: 0.6590721794117389
    egp_pa: 2192.191987916779
    power_w: 55.77400719912782
    stuck: true
  - slip: 0.62702093567626
    egp_pa: 2554.539049297392
    power_w: 57.498889423945684
    stuck: true
  - slip: 0.6038724333863753
    egp_pa: 2647.7007531506392
    power_w: 59.729860009511
    stuck: true
  - slip: 0.5922166882206888
    egp_pa: 2712.540816310525
    power_w: 61.920782860646625
    stuck: true
  - slip: 0.5738242985776312
    egp_pa: 2768.452591880515
    power_w: 63.98351126549394
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013201653688753265
    egp_pa: 2486.8324029370424
    power_w: 5.33660375918832
    stuck: false
  - slip: 0.012699338153091622
    egp_pa: 2450.3099622392697
    power_w: 5.440711537171465
    stuck: false
  - slip: 0.012202907395215333
    egp_pa: 2418.953613061154
    power_w: 5.543639952646237
    stuck: false
  - slip: 0.011759620735203953
    egp_pa: 2392.4140516358116
    power_w: 5.649449581151927
    stuck: false
  - slip: 0.011320961979777416
    egp_pa: 2370.3945172156373
    power_w: 5.754192590212083
    stuck: false
  - slip: 0.010957207225307094
    egp_pa: 2352.667577529158
    power_w: 5.867109665213525
    stuck: false
  - slip: 0.010556472828275756
    egp_pa: 2339.046832169593
    power_w: 5.974341354695609
    stuck: false
  - slip: 0.010211642153693185
    egp_pa: 2329.395301316934
    power_w: 6.087173052015624
    stuck: false
  - slip: 0.009853081987877307
    egp_pa: 2323.6174796590994
    power_w: 6.199640511008173
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.022957771713379788
    egp_pa: 2495.3355318998147
    power_w: 6.190080920011953
    stuck: false
  - slip: 0.02216053520270868
    egp_pa: 2458.3779544215654
    power_w: 6.31461082434258
    stuck: false
  - slip: 0.02153413373395678
    egp_pa: 2426.6503050101282
    power_w: 6.44752284705177
    stuck: false
  - slip: 0.020817965043965523
    egp_pa: 2399.757253428336
    power_w: 6.570524901823179
    stuck: false
  - slip: 0.02020620504658562
    egp_pa: 2377.418923367196
    power_w: 6.703382553216171
    stuck: false
  - slip: 0.01964539303360817
    egp_pa: 2359.4148681761853
    power_w: 6.838152121249348
    stuck: false
  - slip: 0.019195953112248667
    egp_pa: 2345.545030764738
    power_w: 6.980003123832086
    stuck: false
  - slip: 0.018626143789715763
    egp_pa: 2335.65342225101
    power_w: 7.115642549958082
    stuck: false
  - slip: 0.018197166499326674
    egp_pa: 2329.6765716554128
    power_w: 7.261353398923089
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.038780264611062036
    egp_pa: 2507.949439344499
    power_w: 7.614806045363994
    stuck: false
  - slip: 0.03760588160371469
    egp_pa: 2470.3394002753857
    power_w: 7.77721452446212
    stuck: false
  - slip: 0.03670659614129915
    egp_pa: 2438.0607423470997
    power_w: 7.947415227285108
    stuck: false
  - slip: 0.03564213004972294
    egp_pa: 2410.6054581667026
    power_w: 8.113444558416344
    stuck: false
  - slip: 0.03479479747235978
    egp_pa: 2387.819996708109
    power_w: 8.283323695920611
    stuck: false
  - slip: 0.03398661027146024
    egp_pa: 2369.380047942369
    power_w: 8.467464466744945
    stuck: false
  - slip: 0.033143711986922564
    egp_pa: 2355.1081984258144
    power_w: 8.642434458695297
    stuck: false
  - slip: 0.03246396882528673
    egp_pa: 2344.855827165993
    power_w: 8.82972967972894
    stuck: false
  - slip: 0.031798428584169286
    egp_pa: 2338.577505661985
    power_w: 9.014182032554613
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.061336736334961096
    egp_pa: 2523.7120670806507
    power_w: 9.646011126544552
    stuck: false
  - slip: 0.06009891708306342
    egp_pa: 2485.329583991791
    power_w: 9.875100369173555
    stuck: false
  - slip: 0.05841153761147022
    egp_pa: 2452.2261336350216
    power_w: 10.084476652488227
    stuck: false
  - slip: 0.05699999620120003
    egp_pa: 2424.142651363197
    power_w: 10.296660359582335
    stuck: false
  - slip: 0.05569927162678201
    egp_pa: 2400.7344993205593
    power_w: 10.527440696364582
    stuck: false
  - slip: 0.05474048092206593
    egp_pa: 2381.828127956274
    power_w: 10.768960802674385
    stuck: false
  - slip: 0.05372728440628414
    egp_pa: 2367.138210706668
    power_w: 11.00814612756802
    stuck: false
  - slip: 0.05260379466528305
    egp_pa: 2356.409895961454
    power_w: 11.255373041639027
    stuck: false
  - slip: 0.05148637103400664
    egp_pa: 2349.7078406553187
    power_w: 11.487789192614787
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021872382624884532
    egp_pa: 2483.6583482509573
    power_w: 1.4613204595578457
    stuck: false
  - slip: 0.02105533851991655
    egp_pa: 2447.291257388844
    power_w: 1.4907858836982162
    stuck: false
  - slip: 0.020299153256399697
    egp_pa: 2416.0758072140716
    power_w: 1.5206283403741465
    stuck: false
  - slip: 0.019597339545789048
    egp_pa: 2389.659502547998
    power_w: 1.5508998152186297
    stuck: false
  - slip: 0.018944283789335613
    egp_pa: 2367.7542900253034
    power_w: 1.5816539395274087
    stuck: false
  - slip: 0.018335106904930964
    egp_pa: 2350.1283271704588
    power_w: 1.6129464714562265
    stuck: false
  - slip: 0.017765543501286906
    egp_pa: 2336.5996275362645
    power_w: 1.6448358035490114
    stuck: false
  - slip: 0.01723184707089409
    egp_pa: 2327.031242124373
    power_w: 1.6773835060321314
    stuck: false
  - slip: 0.016730711236432484
    egp_pa: 2321.3277338206003
    power_w: 1.7106549182918624
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16560984220590505
    egp_pa: 2479.9369933164367
    power_w: 9.060759694267087
    stuck: false
  - slip: 0.1633374532539715
    egp_pa: 2443.5950612937318
    power_w: 9.45487499801937
    stuck: false
  - slip: 0.16104623149191755
    egp_pa: 2412.407663328859
    power_w: 9.846589911516578
    stuck: false
  - slip: 0.15880340189241135
    egp_pa: 2386.020303465011
    power_w: 10.239501723237513
    stuck: false
  - slip: 0.15662240603892633
    egp_pa: 2364.142400416184
    power_w: 10.63372793161135
    stuck: false
  - slip: 0.1544169824649773
    egp_pa: 2346.5458156934933
    power_w: 11.025441149324957
    stuck: false
  - slip: 0.1522977389613182
    egp_pa: 2333.0442835037784
    power_w: 11.420825581051519
    stuck: false
  - slip: 0.1501645200023254
    egp_pa: 2323.502757763619
    power_w: 11.813444164809926
    stuck: false
  - slip: 0.1480801199864716
    egp_pa: 2317.8239547220683
    power_w: 12.207728043916713
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.3251652219746659
    egp_pa: 2465.07513818279
    power_w: 16.188917596372463
    stuck: false
  - slip: 0.32212936067358605
    egp_pa: 2428.5699730454003
    power_w: 16.95137155826223
    stuck: false
  - slip: 0.3190217535202241
    egp_pa: 2397.228710587278
    power_w: 17.713086054044464
    stuck: false
  - slip: 0.3158807492139349
    egp_pa: 2370.6938320142503
    power_w: 18.475383745764994
    stuck: false
  - slip: 0.31267796847839474
    egp_pa: 2348.6765922110867
    power_w: 19.237133653375906
    stuck: false
  - slip: 0.30939035888605204
    egp_pa: 2330.9445684011234
    power_w: 19.997234390002667
    stuck: false
  - slip: 0.3059677825505215
    egp_pa: 2317.315604043565
    power_w: 20.751573633434226
    stuck: false
  - slip: 0.3027998023228613
    egp_pa: 2307.615618352738
    power_w: 21.514790380619765
    stuck: false
  - slip: 0.2994890449112906
    egp_pa: 2301.7851648865703
    power_w: 22.27370570199599
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009875459918166
    egp_pa: 2442.708499670888
    power_w: 22.59512134353718
    stuck: false
  - slip: 0.4987645181710066
    egp_pa: 2405.5926546981063
    power_w: 23.738830591842305
    stuck: false
  - slip: 0.4961484914082736
    egp_pa: 2373.702329681392
    power_w: 24.877989734333184
    stuck: false
  - slip: 0.493006185578297
    egp_pa: 2346.6847779601203
    power_w: 26.00979720247194
    stuck: false
  - slip: 0.4898645653597649
    egp_pa: 2324.1919357629004
    power_w: 27.146988014853196
    stuck: false
  - slip: 0.4863892489573219
    egp_pa: 2306.007716564264
    power_w: 28.275464687793924
    stuck: false
  - slip: 0.4828211858632421
    egp_pa: 2291.9295098718803
    power_w: 29.405510533869794
    stuck: false
  - slip: 0.4789206823601393
    egp_pa: 2281.8286185041206
    power_w: 30.531539301064264
    stuck: false
  - slip: 0.4751345361289158
    egp_pa: 2275.56100204075
    power_w: 31.659940957806253
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6758464786183884
    egp_pa: 2423.803501710404
    power_w: 27.691567200393223
    stuck: true
  - slip: 0.687268819593076
    egp_pa: 2381.9451404344372
    power_w: 29.410077928859515
    stuck: true
  - slip: 0.6938641271769943
    egp_pa: 2346.2659592451846
    power_w: 31.05556557926612
    stuck: true
  - slip: 0.693621418027703
    egp_pa: 2318.021361961853
    power_w: 32.585435016448876
    stuck: true
  - slip: 0.69227054043155
    egp_pa: 2294.4833256473466
    power_w: 34.106111491965024
    stuck: true
  - slip: 0.6898792086225868
    egp_pa: 2275.3605876404895
    power_w: 35.61378067443721
    stuck: true
  - slip: 0.6871301675030234
    egp_pa: 2260.3843022250007
    power_w: 37.116448160421015
    stuck: true
  - slip: 0.6839904806128171
    egp_pa: 2249.403302761663
    power_w: 38.61674147932387
    stuck: true
  - slip: 0.6803971445166562
    egp_pa: 2242.3159642399883
    power_w: 40.111838443890605
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6691600900741627
    egp_pa: 2498.239136731423
    power_w: 28.64108425974531
    stuck: true
  - slip: 0.679698684636433
    egp_pa: 2461.155203027792
    power_w: 30.407191166861868
    stuck: true
  - slip: 0.6891922104960028
    egp_pa: 2433.0152455915695
    power_w: 32.19031763590282
    stuck: true
  - slip: 0.6988508074482143
    egp_pa: 2404.3861605499196
    power_w: 33.99311666225046
    stuck: true
  - slip: 0.707964836269869
    egp_pa: 2380.0904681613843
    power_w: 35.844507632402504
    stuck: true
  - slip: 0.7154142606907392
    egp_pa: 2364.697561658861
    power_w: 37.64757515258001
    stuck: true
  - slip: 0.7245754509968871
    egp_pa: 2347.7893372571702
    power_w: 39.604447514354696
    stuck: true
  - slip: 0.7317434100771583
    egp_pa: 2331.8108262298433
    power_w: 41.467585800391355
    stuck: true
  - slip: 0.7375600703544108
    egp_pa: 2337.44807381169
    power_w: 43.305773139433846
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6079136603449825
    egp_pa: 2929.5459267404117
    power_w: 30.016595745401315
    stuck: true
  - slip: 0.6126127996818594
    egp_pa: 2928.7992036749374
    power_w: 31.916708660722747
    stuck: true
  - slip: 0.6184177661299662
    egp_pa: 2927.669692690625
    power_w: 33.83625045749313
    stuck: true
  - slip: 0.6236317028782007
    egp_pa: 2929.3424256637013
    power_w: 35.691649698406856
    stuck: true
  - slip: 0.6269020483435814
    egp_pa: 2946.6564922361445
    power_w: 37.67209184836007
    stuck: true
  - slip: 0.6331359161159124
    egp_pa: 2942.172400595042
    power_w: 39.51079960386963
    stuck: true
  - slip: 0.636176200413677
    egp_pa: 2956.2517156837243
    power_w: 41.43772259745305
    stuck: true
  - slip: 0.6370152218422757
    egp_pa: 2999.216292627601
    power_w: 43.492625857371706
    stuck: true
  - slip: 0.6464054702166337
    egp_pa: 2984.6607326504372
    power_w: 45.30957286028945
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.02874440962728531
    egp_pa: 2486.352374392722
    power_w: 1.7514504598364582
    stuck: false
  - slip: 0.027709771028188824
    egp_pa: 2449.852030055171
    power_w: 1.788816890611832
    stuck: false
  - slip: 0.026695171791065207
    egp_pa: 2418.518269437256
    power_w: 1.8212062331691914
    stuck: false
  - slip: 0.025725255673905933
    egp_pa: 2391.9952417438376
    power_w: 1.852980327481399
    stuck: false
  - slip: 0.02488200018867726
    egp_pa: 2369.9943429972313
    power_w: 1.8879660471347584
    stuck: false
  - slip: 0.024209608620348433
    egp_pa: 2352.283272573927
    power_w: 1.932044743013379
    stuck: false
  - slip: 0.023426205950140933
    egp_pa: 2338.678099949653
    power_w: 1.9652561362825363
    stuck: false
  - slip: 0.02276681272491739
    egp_pa: 2329.0402725725667
    power_w: 2.006479524185992
    stuck: false
  - slip: 0.022130410390423655
    egp_pa: 2323.273185758446
    power_w: 2.045436558129644
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.04916292217195645
    egp_pa: 2494.054903609434
    power_w: 2.685473778493641
    stuck: false
  - slip: 0.04724455378258483
    egp_pa: 2457.1806022951073
    power_w: 2.7267352494774784
    stuck: false
  - slip: 0.04559425391075587
    egp_pa: 2425.5226303068116
    power_w: 2.7727908199062443
    stuck: false
  - slip: 0.04391791063993678
    egp_pa: 2398.6778642590098
    power_w: 2.8188160839774414
    stuck: false
  - slip: 0.042673488034891544
    egp_pa: 2376.429492283292
    power_w: 2.8738091950262583
    stuck: false
  - slip: 0.04137253008762073
    egp_pa: 2358.463755983351
    power_w: 2.927639157632443
    stuck: false
  - slip: 0.040081650538333215
    egp_pa: 2344.6495680677235
    power_w: 2.9748397824517765
    stuck: false
  - slip: 0.039047223822250954
    egp_pa: 2334.8228425777274
    power_w: 3.031174504685016
    stuck: false
  - slip: 0.038093154932883844
    egp_pa: 2328.8942783905
    power_w: 3.0967894061320895
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08626170691632828
    egp_pa: 2506.5990736457434
    power_w: 4.383274441385416
    stuck: false
  - slip: 0.08294680243991454
    egp_pa: 2469.116300705275
    power_w: 4.4446843092264645
    stuck: false
  - slip: 0.079701543502392
    egp_pa: 2436.9796282247958
    power_w: 4.49127812509609
    stuck: false
  - slip: 0.07681106919107056
    egp_pa: 2409.6726127115903
    power_w: 4.5564659640770335
    stuck: false
  - slip: 0.07435720345790776
    egp_pa: 2387.1042978309224
    power_w: 4.6245824891300185
    stuck: false
  - slip: 0.07205585686706258
    egp_pa: 2368.8008470220093
    power_w: 4.701303307408297
    stuck: false
  - slip: 0.06974009913927509
    egp_pa: 2354.7030497997457
    power_w: 4.764982141531837
    stuck: false
  - slip: 0.06769718081462302
    egp_pa: 2344.510063382071
    power_w: 4.847702305459254
    stuck: false
  - slip: 0.0658786495442475
    egp_pa: 2338.402998721521
    power_w: 4.925211998788066
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.14981144301033666
    egp_pa: 2545.2951450474766
    power_w: 7.112112571787004
    stuck: false
  - slip: 0.14333535276274964
    egp_pa: 2507.264727166119
    power_w: 7.179028059016064
    stuck: false
  - slip: 0.13679613890953093
    egp_pa: 2476.292095838862
    power_w: 7.215789409998196
    stuck: false
  - slip: 0.13160484020931487
    egp_pa: 2450.8071305021117
    power_w: 7.284781864018771
    stuck: false
  - slip: 0.1276022942603392
    egp_pa: 2430.2884135231575
    power_w: 7.39180410729796
    stuck: false
  - slip: 0.12270232842072952
    egp_pa: 2409.9551172009933
    power_w: 7.466327542251845
    stuck: false
  - slip: 0.118306884306925
    egp_pa: 2398.4978677984236
    power_w: 7.534577392785674
    stuck: false
  - slip: 0.11536257500616622
    egp_pa: 2389.5162307986984
    power_w: 7.653573213012246
    stuck: false
  - slip: 0.11250684418321273
    egp_pa: 2383.994596047562
    power_w: 7.763461225577371
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808014828
    egp_pa: 2483.6583461594723
    power_w: 0.7724765206112586
    stuck: false
  - slip: 0.008050176565041223
    egp_pa: 2447.2912556595556
    power_w: 0.7879172817411737
    stuck: false
  - slip: 0.007775648235642221
    egp_pa: 2416.0758058193433
    power_w: 0.8035895103964771
    stuck: false
  - slip: 0.007522117721024815
    egp_pa: 2389.6595016602646
    power_w: 0.8195210838134033
    stuck: false
  - slip: 0.007287460565495317
    egp_pa: 2367.754289426609
    power_w: 0.8357406954894371
    stuck: false
  - slip: 0.007069835553887059
    egp_pa: 2350.128326846234
    power_w: 0.8522781063818785
    stuck: false
  - slip: 0.006867639872454821
    egp_pa: 2336.5996274740914
    power_w: 0.8691644044530674
    stuck: false
  - slip: 0.006679472582970993
    egp_pa: 2327.0312423144055
    power_w: 0.886432279840068
    stuck: false
  - slip: 0.006504104592196675
    egp_pa: 2321.327734256048
    power_w: 0.904116311874915
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11909129966830552
    egp_pa: 2479.919487023491
    power_w: 8.425891453767253
    stuck: false
  - slip: 0.11780144250402569
    egp_pa: 2443.5871160604033
    power_w: 8.803095942164441
    stuck: false
  - slip: 0.11656625409341176
    egp_pa: 2412.404202407476
    power_w: 9.182017096734967
    stuck: false
  - slip: 0.11535057404682829
    egp_pa: 2386.021155647255
    power_w: 9.561880073091498
    stuck: false
  - slip: 0.11411106380124351
    egp_pa: 2364.1524324467337
    power_w: 9.939128121950814
    stuck: false
  - slip: 0.11295117590323495
    egp_pa: 2346.5560486240693
    power_w: 10.31890167615915
    stuck: false
  - slip: 0.11172797480954877
    egp_pa: 2333.0645469925194
    power_w: 10.694602982960104
    stuck: false
  - slip: 0.11058735280350514
    egp_pa: 2323.525716012096
    power_w: 11.073870115301483
    stuck: false
  - slip: 0.10946338312553505
    egp_pa: 2317.850733043377
    power_w: 11.45269548960704
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.25346758859812385
    egp_pa: 2464.562462310591
    power_w: 15.687162413087723
    stuck: false
  - slip: 0.2517355266646486
    egp_pa: 2428.1206469801054
    power_w: 16.430441572969915
    stuck: false
  - slip: 0.2499724562534653
    egp_pa: 2396.840873406412
    power_w: 17.174536057467673
    stuck: false
  - slip: 0.24812777159401297
    egp_pa: 2370.3650648753123
    power_w: 17.912027087986537
    stuck: false
  - slip: 0.24638982118897193
    egp_pa: 2348.389044311817
    power_w: 18.655100949708398
    stuck: false
  - slip: 0.24458885623496399
    egp_pa: 2330.696958853657
    power_w: 19.395379178830012
    stuck: false
  - slip: 0.24284931558653164
    egp_pa: 2317.085854787903
    power_w: 20.13627622141556
    stuck: false
  - slip: 0.2410219059052897
    egp_pa: 2307.439202594602
    power_w: 20.872305029880565
    stuck: false
  - slip: 0.2392304229071437
    egp_pa: 2301.6454070071563
    power_w: 21.60755157965469
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.42417898226641687
    egp_pa: 2440.370618995207
    power_w: 22.34622887684243
    stuck: false
  - slip: 0.42329382692806733
    egp_pa: 2403.503733773783
    power_w: 23.454601080546503
    stuck: false
  - slip: 0.42200550519828545
    egp_pa: 2371.8586304264195
    power_w: 24.55506776876922
    stuck: false
  - slip: 0.4209436863252178
    egp_pa: 2344.9911472697986
    power_w: 25.663551927098325
    stuck: false
  - slip: 0.41945643691966605
    egp_pa: 2322.6908092806084
    power_w: 26.758730950502883
    stuck: false
  - slip: 0.4178509794924586
    egp_pa: 2304.681394303359
    power_w: 27.85473485730799
    stuck: false
  - slip: 0.41639350356580346
    egp_pa: 2290.7338213405997
    power_w: 28.952957297727714
    stuck: false
  - slip: 0.41477110893443286
    egp_pa: 2280.7557253004666
    power_w: 30.049117716754097
    stuck: false
  - slip: 0.4135056790587354
    egp_pa: 2274.5773851347935
    power_w: 31.14936538914826
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6632347333377807
    egp_pa: 2411.1897332526282
    power_w: 28.128971394188415
    stuck: true
  - slip: 0.6662799688208197
    egp_pa: 2373.485667033556
    power_w: 29.589135446667235
    stuck: true
  - slip: 0.6692234797021314
    egp_pa: 2340.9886620158422
    power_w: 31.052470093358984
    stuck: true
  - slip: 0.6710285192670566
    egp_pa: 2313.7730595397948
    power_w: 32.50277693962973
    stuck: true
  - slip: 0.6724403749635165
    egp_pa: 2290.357815125135
    power_w: 33.94854590131181
    stuck: true
  - slip: 0.6747543632687177
    egp_pa: 2273.269213948421
    power_w: 35.402725859044544
    stuck: true
  - slip: 0.6757072185097198
    egp_pa: 2258.277082029582
    power_w: 36.840282637732756
    stuck: true
  - slip: 0.6773005103154074
    egp_pa: 2248.4526283734167
    power_w: 38.280960006769234
    stuck: true
  - slip: 0.6784311421735864
    egp_pa: 2241.651346991647
    power_w: 39.71057831983626
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.668348899422706
    egp_pa: 2498.135891753101
    power_w: 28.92158930438459
    stuck: true
  - slip: 0.6796992333500921
    egp_pa: 2459.0186897426493
    power_w: 30.53127223134693
    stuck: true
  - slip: 0.6900853834412456
    egp_pa: 2427.461591153027
    power_w: 32.126369876201906
    stuck: true
  - slip: 0.6987374349578185
    egp_pa: 2410.4286632624235
    power_w: 33.72711609565423
    stuck: true
  - slip: 0.7067140478627882
    egp_pa: 2398.206980185442
    power_w: 35.282665807274334
    stuck: true
  - slip: 0.7151278817768901
    egp_pa: 2380.8875371220547
    power_w: 36.85461669668122
    stuck: true
  - slip: 0.721818684179368
    egp_pa: 2373.4501560730605
    power_w: 38.392805123158944
    stuck: true
  - slip: 0.7294903245230436
    egp_pa: 2366.150887971219
    power_w: 39.95591940120785
    stuck: true
  - slip: 0.7353914912797576
    egp_pa: 2370.084276849697
    power_w: 41.49871773200571
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.59271895052321
    egp_pa: 3016.850033600351
    power_w: 29.24460595380691
    stuck: true
  - slip: 0.5986950578889821
    egp_pa: 3008.2327243748678
    power_w: 30.83683589717781
    stuck: true
  - slip: 0.6052491749324772
    egp_pa: 2999.263257636795
    power_w: 32.330210809270966
    stuck: true
  - slip: 0.6115593445365812
    egp_pa: 2987.582784768642
    power_w: 33.86557551023246
    stuck: true
  - slip: 0.6161657876966342
    egp_pa: 2988.5642107137637
    power_w: 35.371857940611946
    stuck: true
  - slip: 0.6232042878107547
    egp_pa: 2984.4493339415735
    power_w: 36.87361718069844
    stuck: true
  - slip: 0.6279270002779471
    egp_pa: 2993.549084044978
    power_w: 38.46970840620713
    stuck: true
  - slip: 0.6313956455424365
    egp_pa: 3007.7851363954105
    power_w: 39.91762387727782
    stuck: true
  - slip: 0.6355514200178791
    egp_pa: 3017.8753926546688
    power_w: 41.39798987488049
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013321445144290992
    egp_pa: 2486.378720450094
    power_w: 1.038989015588665
    stuck: false
  - slip: 0.012926423354192801
    egp_pa: 2449.8790588954835
    power_w: 1.0625651965733027
    stuck: false
  - slip: 0.01249548056643289
    egp_pa: 2418.5455123235383
    power_w: 1.081969036307929
    stuck: false
  - slip: 0.012126599014227024
    egp_pa: 2392.019022798075
    power_w: 1.1050997025784253
    stuck: false
  - slip: 0.01178503452665972
    egp_pa: 2370.0156892997716
    power_w: 1.1287662042858313
    stuck: false
  - slip: 0.011531078528546254
    egp_pa: 2352.3032263608447
    power_w: 1.156614051157613
    stuck: false
  - slip: 0.011196783708376049
    egp_pa: 2338.694752053552
    power_w: 1.1769664348388527
    stuck: false
  - slip: 0.010899886573386947
    egp_pa: 2329.053762933907
    power_w: 1.1987778087433563
    stuck: false
  - slip: 0.01069374977843779
    egp_pa: 2323.2882918780665
    power_w: 1.2270825377351058
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028168215336415493
    egp_pa: 2493.9558930741364
    power_w: 1.877682604540179
    stuck: false
  - slip: 0.027190674047520322
    egp_pa: 2457.065050063789
    power_w: 1.9165135444764723
    stuck: false
  - slip: 0.026504353552172417
    egp_pa: 2425.4075217219647
    power_w: 1.9569316689990575
    stuck: false
  - slip: 0.0257675314109688
    egp_pa: 2398.5857827717596
    power_w: 2.00097588709449
    stuck: false
  - slip: 0.02509171362674049
    egp_pa: 2376.3134526894355
    power_w: 2.0357416960687043
    stuck: false
  - slip: 0.024510289348233013
    egp_pa: 2358.353176824337
    power_w: 2.0894111418534176
    stuck: false
  - slip: 0.02381861947948209
    egp_pa: 2344.523185146657
    power_w: 2.12243249663555
    stuck: false
  - slip: 0.02343428885278835
    egp_pa: 2334.7048476531227
    power_w: 2.1746050634146097
    stuck: false
  - slip: 0.022889858780921733
    egp_pa: 2328.7557558115095
    power_w: 2.2190987256839247
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05514989125454398
    egp_pa: 2507.8864101626123
    power_w: 3.3821452581236047
    stuck: false
  - slip: 0.05320190763975018
    egp_pa: 2472.16330189427
    power_w: 3.444950795397136
    stuck: false
  - slip: 0.05157721387794085
    egp_pa: 2441.6151628473103
    power_w: 3.5072755283764088
    stuck: false
  - slip: 0.050201105096956807
    egp_pa: 2414.747058231559
    power_w: 3.58158264484756
    stuck: false
  - slip: 0.04912985910276177
    egp_pa: 2393.7226858630243
    power_w: 3.6538036659370086
    stuck: false
  - slip: 0.04739174252032755
    egp_pa: 2375.4635625101523
    power_w: 3.7167044546876817
    stuck: false
  - slip: 0.04697538684129559
    egp_pa: 2363.346782529104
    power_w: 3.806399554788009
    stuck: false
  - slip: 0.04545201908776172
    egp_pa: 2353.461868665677
    power_w: 3.873045180033018
    stuck: false
  - slip: 0.04480853272594593
    egp_pa: 2348.6424198756945
    power_w: 3.962988779906979
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10095017474462516
    egp_pa: 2558.119315351715
    power_w: 5.740178685142777
    stuck: false
  - slip: 0.09784497165284768
    egp_pa: 2522.677668834168
    power_w: 5.826594900560037
    stuck: false
  - slip: 0.09449527016503652
    egp_pa: 2489.9371886203007
    power_w: 5.924271331886774
    stuck: false
  - slip: 0.09161121054685394
    egp_pa: 2463.5405841230613
    power_w: 6.0113205823575475
    stuck: false
  - slip: 0.08912737413601186
    egp_pa: 2441.4733117787964
    power_w: 6.115662028312799
    stuck: false
  - slip: 0.08695074287900832
    egp_pa: 2423.592889072223
    power_w: 6.216491246617349
    stuck: false
  - slip: 0.08516749036974118
    egp_pa: 2410.280839992913
    power_w: 6.3430780035762675
    stuck: false
  - slip: 0.08308366455182757
    egp_pa: 2402.2298729960403
    power_w: 6.442498668941423
    stuck: false
  - slip: 0.08176574488677374
    egp_pa: 2397.6294334501667
    power_w: 6.578477873948418
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.003881426848350753
    egp_pa: 2483.6583245601596
    power_w: 2.5863392206761433
    stuck: false
  - slip: 0.003977638556453917
    egp_pa: 2447.291235930334
    power_w: 2.611838663654001
    stuck: false
  - slip: 0.0040624364414622175
    egp_pa: 2416.075787559878
    power_w: 2.63678369618766
    stuck: false
  - slip: 0.004137690835868689
    egp_pa: 2389.6594847772203
    power_w: 2.661199944058155
    stuck: false
  - slip: 0.00420495278547288
    egp_pa: 2367.754273719982
    power_w: 2.685111510991746
    stuck: false
  - slip: 0.004265516500718327
    egp_pa: 2350.1283118091583
    power_w: 2.708541049280835
    stuck: false
  - slip: 0.0043204650598126304
    egp_pa: 2336.599613275645
    power_w: 2.731509840997078
    stuck: false
  - slip: 0.004370714705587634
    egp_pa: 2327.031228859308
    power_w: 2.7540378764899183
    stuck: false
  - slip: 0.004417042308877736
    egp_pa: 2321.3277213811652
    power_w: 2.7761439390099474
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05635166713095686
    egp_pa: 2479.955777092743
    power_w: 10.443094834873369
    stuck: false
  - slip: 0.056505844768229924
    egp_pa: 2443.627178630798
    power_w: 10.829937618258095
    stuck: false
  - slip: 0.05670223646693139
    egp_pa: 2412.443789357443
    power_w: 11.219895856795109
    stuck: false
  - slip: 0.0568640001031983
    egp_pa: 2386.0645638410206
    power_w: 11.606700472145345
    stuck: false
  - slip: 0.05705493158818404
    egp_pa: 2364.1921062715987
    power_w: 11.994929422377691
    stuck: false
  - slip: 0.0572235378134019
    egp_pa: 2346.600897242025
    power_w: 12.379545931167609
    stuck: false
  - slip: 0.05738518353369785
    egp_pa: 2333.1072506683354
    power_w: 12.762685570503034
    stuck: false
  - slip: 0.057579273754325144
    egp_pa: 2323.5699759642766
    power_w: 13.14785432079733
    stuck: false
  - slip: 0.05777009681227927
    egp_pa: 2317.8969603432797
    power_w: 13.530203946722889
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.1175703456577537
    egp_pa: 2464.224113838434
    power_w: 18.06191417844176
    stuck: false
  - slip: 0.11812081052875818
    egp_pa: 2427.8315509518557
    power_w: 18.812115122427365
    stuck: false
  - slip: 0.11865813859987305
    egp_pa: 2396.594735567481
    power_w: 19.560770415833026
    stuck: false
  - slip: 0.11917399527505172
    egp_pa: 2370.1604588374166
    power_w: 20.30686826912565
    stuck: false
  - slip: 0.11974605453613674
    egp_pa: 2348.220437033076
    power_w: 21.055518806036645
    stuck: false
  - slip: 0.12032353043808719
    egp_pa: 2330.5569727476027
    power_w: 21.799259876780493
    stuck: false
  - slip: 0.12088629813149483
    egp_pa: 2316.9852746716197
    power_w: 22.5427519694607
    stuck: false
  - slip: 0.12154870917136691
    egp_pa: 2307.345172647156
    power_w: 23.288599490346975
    stuck: false
  - slip: 0.12214512965664041
    egp_pa: 2301.5779800499586
    power_w: 24.02570429995759
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19133176815594657
    egp_pa: 2438.064600633075
    power_w: 25.337303635458277
    stuck: false
  - slip: 0.19276378228497357
    egp_pa: 2401.4449748438337
    power_w: 26.446537860039236
    stuck: false
  - slip: 0.19414299522845513
    egp_pa: 2370.006306503525
    power_w: 27.548035855451428
    stuck: false
  - slip: 0.19551918200054264
    egp_pa: 2343.3686354504416
    power_w: 28.64534347380421
    stuck: false
  - slip: 0.196997295538872
    egp_pa: 2321.2133708837696
    power_w: 29.7478623230135
    stuck: false
  - slip: 0.1984159851121309
    egp_pa: 2303.343492625551
    power_w: 30.844219887455843
    stuck: false
  - slip: 0.19990159839838237
    egp_pa: 2289.549889584063
    power_w: 31.936129021974132
    stuck: false
  - slip: 0.20161636702691857
    egp_pa: 2279.645378947379
    power_w: 33.0366866018519
    stuck: false
  - slip: 0.2032408006746117
    egp_pa: 2273.6075483960417
    power_w: 34.12750673760008
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.2826204137351794
    egp_pa: 2403.440589495973
    power_w: 32.16957535316983
    stuck: false
  - slip: 0.2855989545497893
    egp_pa: 2366.370710754891
    power_w: 33.62020111057287
    stuck: false
  - slip: 0.28853919732427524
    egp_pa: 2334.506415380401
    power_w: 35.06597661830889
    stuck: false
  - slip: 0.2914525682240758
    egp_pa: 2307.4680652186635
    power_w: 36.507713674977325
    stuck: false
  - slip: 0.2943077541800357
    egp_pa: 2284.9622999653666
    power_w: 37.94301123108572
    stuck: false
  - slip: 0.29762903951059977
    egp_pa: 2266.626199804302
    power_w: 39.38882477459919
    stuck: false
  - slip: 0.30055223084663457
    egp_pa: 2252.481182354688
    power_w: 40.81049059995976
    stuck: false
  - slip: 0.30388294162494006
    egp_pa: 2242.159006311836
    power_w: 42.249585371402375
    stuck: false
  - slip: 0.3073633727171688
    egp_pa: 2235.6402202945974
    power_w: 43.68477108047837
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.4009538422139509
    egp_pa: 2362.570257338981
    power_w: 38.462738770384014
    stuck: false
  - slip: 0.4062847572079143
    egp_pa: 2324.777209462085
    power_w: 40.23961767141331
    stuck: false
  - slip: 0.4115881626187736
    egp_pa: 2292.2382583995263
    power_w: 42.01154115123041
    stuck: false
  - slip: 0.41648378038234973
    egp_pa: 2264.6230790880145
    power_w: 43.76966696913057
    stuck: false
  - slip: 0.42216385614640267
    egp_pa: 2241.3789515461467
    power_w: 45.54696852348717
    stuck: false
  - slip: 0.4277258344572308
    egp_pa: 2222.4708117322125
    power_w: 47.30853976473958
    stuck: false
  - slip: 0.4330773953671477
    egp_pa: 2207.679428466561
    power_w: 49.06255069579353
    stuck: false
  - slip: 0.4386827817033268
    egp_pa: 2196.7983221826016
    power_w: 50.80953498466134
    stuck: false
  - slip: 0.4449557582935695
    egp_pa: 2189.5856698952443
    power_w: 52.57333395441909
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826577857902137
    egp_pa: 2317.9021457298763
    power_w: 44.134234303359825
    stuck: false
  - slip: 0.592818127143194
    egp_pa: 2278.994433517036
    power_w: 46.23085103616189
    stuck: false
  - slip: 0.6023334462027784
    egp_pa: 2245.589233364726
    power_w: 48.298815524426914
    stuck: false
  - slip: 0.6129002647439895
    egp_pa: 2216.9487462688794
    power_w: 50.37962929466848
    stuck: false
  - slip: 0.6238667561854498
    egp_pa: 2192.927474944336
    power_w: 52.44334332621406
    stuck: false
  - slip: 0.6364539413866895
    egp_pa: 2173.077915129928
    power_w: 54.52636837027046
    stuck: false
  - slip: 0.5842383346911291
    egp_pa: 2620.0851748486652
    power_w: 56.696828388949356
    stuck: true
  - slip: 0.5764553141087432
    egp_pa: 2651.2831192070407
    power_w: 58.75366116619038
    stuck: true
  - slip: 0.573424908509494
    egp_pa: 2676.347534251114
    power_w: 60.8195303636954
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.007365293362392227
    egp_pa: 2486.8034863072794
    power_w: 2.8671163235668273
    stuck: false
  - slip: 0.007415468541283776
    egp_pa: 2450.274077834379
    power_w: 2.90324968116302
    stuck: false
  - slip: 0.007435856212542054
    egp_pa: 2418.911818265049
    power_w: 2.9353812954309935
    stuck: false
  - slip: 0.007420700863092528
    egp_pa: 2392.3606000719747
    power_w: 2.961900315757115
    stuck: false
  - slip: 0.007443493421384957
    egp_pa: 2370.3340524031805
    power_w: 2.9967482146369235
    stuck: false
  - slip: 0.007480328633587219
    egp_pa: 2352.60078882095
    power_w: 3.030771561002125
    stuck: false
  - slip: 0.0074767978242382335
    egp_pa: 2338.9703874644865
    power_w: 3.058506472770137
    stuck: false
  - slip: 0.007498699459121367
    egp_pa: 2329.3165271161174
    power_w: 3.088633046523798
    stuck: false
  - slip: 0.007524181775990624
    egp_pa: 2323.533680479675
    power_w: 3.1198043925340566
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.016568153625651137
    egp_pa: 2495.210543813311
    power_w: 3.6890407133415906
    stuck: false
  - slip: 0.01641360130619314
    egp_pa: 2458.2136577602937
    power_w: 3.745696879102733
    stuck: false
  - slip: 0.016339896277778643
    egp_pa: 2426.464796294122
    power_w: 3.7995547900844486
    stuck: false
  - slip: 0.016199712240455758
    egp_pa: 2399.5358677987533
    power_w: 3.852556559699663
    stuck: false
  - slip: 0.016167019903103957
    egp_pa: 2377.201233751514
    power_w: 3.908046485407629
    stuck: false
  - slip: 0.01606722931063101
    egp_pa: 2359.1634797527786
    power_w: 3.9649572310263563
    stuck: false
  - slip: 0.016010671929964294
    egp_pa: 2345.2706452790726
    power_w: 4.020896946517907
    stuck: false
  - slip: 0.015938072977472118
    egp_pa: 2335.3640450915645
    power_w: 4.080506359918955
    stuck: false
  - slip: 0.015907490360413102
    egp_pa: 2329.3777085814754
    power_w: 4.131236389151196
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.031470364088914536
    egp_pa: 2507.5649884469085
    power_w: 5.056674458605192
    stuck: false
  - slip: 0.031222069543388437
    egp_pa: 2469.928115242027
    power_w: 5.144389085013102
    stuck: false
  - slip: 0.030845511729837006
    egp_pa: 2437.55964102687
    power_w: 5.235579304150484
    stuck: false
  - slip: 0.030723033039945207
    egp_pa: 2410.1242238609243
    power_w: 5.334578990740978
    stuck: false
  - slip: 0.030554014797926996
    egp_pa: 2387.305850892899
    power_w: 5.427547153488658
    stuck: false
  - slip: 0.03030895308002579
    egp_pa: 2368.842496405616
    power_w: 5.530316703727522
    stuck: false
  - slip: 0.03021603598084696
    egp_pa: 2354.5702448831676
    power_w: 5.617718414566373
    stuck: false
  - slip: 0.030164699126987642
    egp_pa: 2344.3394510647004
    power_w: 5.729197024263322
    stuck: false
  - slip: 0.02992925053972634
    egp_pa: 2338.002558391846
    power_w: 5.821647391054816
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.053076862362283574
    egp_pa: 2522.9131659267205
    power_w: 6.994896003080177
    stuck: false
  - slip: 0.05274725247503481
    egp_pa: 2484.454776893552
    power_w: 7.1417111053728295
    stuck: false
  - slip: 0.05203909841859633
    egp_pa: 2451.336471562426
    power_w: 7.288014113711375
    stuck: false
  - slip: 0.05155042878169455
    egp_pa: 2423.3490338070146
    power_w: 7.427959835871401
    stuck: false
  - slip: 0.051092563712968254
    egp_pa: 2400.031933082898
    power_w: 7.564260140774063
    stuck: false
  - slip: 0.05101587655662703
    egp_pa: 2381.314559112449
    power_w: 7.728431104763899
    stuck: false
  - slip: 0.05060653275085051
    egp_pa: 2366.440303475501
    power_w: 7.892357006031152
    stuck: false
  - slip: 0.05053611359686968
    egp_pa: 2356.2030687456004
    power_w: 8.043931387649014
    stuck: false
  - slip: 0.05055163057296566
    egp_pa: 2349.654593604682
    power_w: 8.204112546021019
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
