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
  - slip: 0.009370133756333018
    egp_pa: 2483.6582849020497
    power_w: 5.044227469133544
    stuck: false
  - slip: 0.008969484849718103
    egp_pa: 2447.291195045573
    power_w: 5.140002477118341
    stuck: false
  - slip: 0.008592394936438959
    egp_pa: 2416.0757455207254
    power_w: 5.236591623051558
    stuck: false
  - slip: 0.008236135012525228
    egp_pa: 2389.6594413855564
    power_w: 5.334126326814803
    stuck: false
  - slip: 0.00789829772225921
    egp_pa: 2367.7542289117614
    power_w: 5.432743162835029
    stuck: false
  - slip: 0.0075767417129127684
    egp_pa: 2350.128265846651
    power_w: 5.532584744347653
    stuck: false
  - slip: 0.007269545479366583
    egp_pa: 2336.5995658762845
    power_w: 5.633800739112075
    stuck: false
  - slip: 0.006974969987728317
    egp_pa: 2327.0311797858326
    power_w: 5.736549023845111
    stuck: false
  - slip: 0.0066914247228687445
    egp_pa: 2321.327670578309
    power_w: 5.84099699695715
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06528497267049074
    egp_pa: 2479.9392490839177
    power_w: 12.96661116596862
    stuck: false
  - slip: 0.06425829393659081
    egp_pa: 2443.6043416955767
    power_w: 13.430585945354185
    stuck: false
  - slip: 0.06326454629235255
    egp_pa: 2412.422697731799
    power_w: 13.895010364110556
    stuck: false
  - slip: 0.06229651270936389
    egp_pa: 2386.0418518613687
    power_w: 14.359648351576237
    stuck: false
  - slip: 0.06136853889447238
    egp_pa: 2364.1707156196294
    power_w: 14.825694647454782
    stuck: false
  - slip: 0.06044684353050831
    egp_pa: 2346.5807055764367
    power_w: 15.290687202192311
    stuck: false
  - slip: 0.059591908401346094
    egp_pa: 2333.081979347899
    power_w: 15.7601402391609
    stuck: false
  - slip: 0.05873367592670515
    egp_pa: 2323.5456719179792
    power_w: 16.228351915867254
    stuck: false
  - slip: 0.057904856267907596
    egp_pa: 2317.871560114557
    power_w: 16.69856328686886
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.13027111086210685
    egp_pa: 2464.2358961732207
    power_w: 20.631996830909614
    stuck: false
  - slip: 0.1287884536277637
    egp_pa: 2427.8302090399825
    power_w: 21.463321722756085
    stuck: false
  - slip: 0.12732299233192368
    egp_pa: 2396.586398925607
    power_w: 22.29352383622618
    stuck: false
  - slip: 0.12590472834957664
    egp_pa: 2370.1381490220347
    power_w: 23.12476669736329
    stuck: false
  - slip: 0.12455977013395902
    egp_pa: 2348.1904059348817
    power_w: 23.95831283100312
    stuck: false
  - slip: 0.12320468919437089
    egp_pa: 2330.525695275108
    power_w: 24.78861086689894
    stuck: false
  - slip: 0.12197197982003888
    egp_pa: 2316.9328721495303
    power_w: 25.625634214326475
    stuck: false
  - slip: 0.12071173399494702
    egp_pa: 2307.303701225607
    power_w: 26.45862688472447
    stuck: false
  - slip: 0.11950417967626585
    egp_pa: 2301.521314245637
    power_w: 27.293972888601957
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.20826985076391322
    egp_pa: 2438.123873347684
    power_w: 27.939175582342067
    stuck: false
  - slip: 0.20659511334371747
    egp_pa: 2401.4910886682937
    power_w: 29.130469127502344
    stuck: false
  - slip: 0.2049915603097604
    egp_pa: 2370.0165310955226
    power_w: 30.32466558909116
    stuck: false
  - slip: 0.20352001914108675
    egp_pa: 2343.3288906824505
    power_w: 31.518680683567528
    stuck: false
  - slip: 0.20193843618492582
    egp_pa: 2321.1849740186863
    power_w: 32.70765290324802
    stuck: false
  - slip: 0.20062992967152782
    egp_pa: 2303.2511433311497
    power_w: 33.90720179507176
    stuck: false
  - slip: 0.19925053678942758
    egp_pa: 2289.4372507327166
    power_w: 35.098759646480914
    stuck: false
  - slip: 0.1979818163174605
    egp_pa: 2279.542500068494
    power_w: 36.29371933098719
    stuck: false
  - slip: 0.19668014324497632
    egp_pa: 2273.4985391764326
    power_w: 37.48506538155977
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.3045922841371664
    egp_pa: 2403.6344110485616
    power_w: 34.780045599711954
    stuck: false
  - slip: 0.3031636609767368
    egp_pa: 2366.519698325721
    power_w: 36.325779093192644
    stuck: false
  - slip: 0.30205550161712635
    egp_pa: 2334.5391292637546
    power_w: 37.87753424948702
    stuck: false
  - slip: 0.3009977594566109
    egp_pa: 2307.38437479775
    power_w: 39.428695712836095
    stuck: false
  - slip: 0.2999457054728703
    egp_pa: 2284.7726240599395
    power_w: 40.97414911808044
    stuck: false
  - slip: 0.29887841085613237
    egp_pa: 2266.443546985141
    power_w: 42.51849708664916
    stuck: false
  - slip: 0.2979957813336645
    egp_pa: 2252.179063386399
    power_w: 44.062991537925285
    stuck: false
  - slip: 0.29727153790473976
    egp_pa: 2241.814153030865
    power_w: 45.61312975697744
    stuck: false
  - slip: 0.29649650622877116
    egp_pa: 2235.3068724731297
    power_w: 47.15380714442141
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.4304125144618138
    egp_pa: 2363.0734451484077
    power_w: 41.07676452736092
    stuck: false
  - slip: 0.4303798905066422
    egp_pa: 2324.9969093425016
    power_w: 42.979739733232364
    stuck: false
  - slip: 0.4301120278820742
    egp_pa: 2292.242187291415
    power_w: 44.87434163645348
    stuck: false
  - slip: 0.42987980296939377
    egp_pa: 2264.3752763254324
    power_w: 46.76614664591906
    stuck: false
  - slip: 0.42976997737054656
    egp_pa: 2241.037276716435
    power_w: 48.657703833825074
    stuck: false
  - slip: 0.4296632839893029
    egp_pa: 2222.033268070384
    power_w: 50.5398636028742
    stuck: false
  - slip: 0.4298367695900944
    egp_pa: 2207.07757130171
    power_w: 52.42865698702267
    stuck: false
  - slip: 0.43040105472033824
    egp_pa: 2196.0034462969616
    power_w: 54.31999000710755
    stuck: false
  - slip: 0.43090181245039205
    egp_pa: 2188.7743270856827
    power_w: 56.20225561014096
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6366194206284571
    egp_pa: 2318.7408412963387
    power_w: 46.83331727325374
    stuck: true
  - slip: 0.6401190680307901
    egp_pa: 2279.42963794371
    power_w: 49.07290626685727
    stuck: true
  - slip: 0.6439039018724869
    egp_pa: 2245.5669594668857
    power_w: 51.30496492478477
    stuck: true
  - slip: 0.6502969291639357
    egp_pa: 2216.4659098386514
    power_w: 53.55451504007658
    stuck: true
  - slip: 0.6590721794117248
    egp_pa: 2192.1919879167745
    power_w: 55.77400719912796
    stuck: true
  - slip: 0.6270209356763137
    egp_pa: 2554.5390492973766
    power_w: 57.49888942393934
    stuck: true
  - slip: 0.6038724333890878
    egp_pa: 2647.7007531532577
    power_w: 59.7298600094703
    stuck: true
  - slip: 0.5922166882228775
    egp_pa: 2712.5408163141583
    power_w: 61.920782860574036
    stuck: true
  - slip: 0.5738242985770202
    egp_pa: 2768.452591879409
    power_w: 63.983511265515006
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013201653688753402
    egp_pa: 2486.832402937044
    power_w: 5.336603759188334
    stuck: false
  - slip: 0.012699338153091629
    egp_pa: 2450.3099622392688
    power_w: 5.440711537171454
    stuck: false
  - slip: 0.012202907395215366
    egp_pa: 2418.953613061156
    power_w: 5.543639952646234
    stuck: false
  - slip: 0.011759620735203919
    egp_pa: 2392.4140516358134
    power_w: 5.649449581151911
    stuck: false
  - slip: 0.011320961979777408
    egp_pa: 2370.3945172156364
    power_w: 5.7541925902120905
    stuck: false
  - slip: 0.010957207225307108
    egp_pa: 2352.6675775291556
    power_w: 5.867109665213543
    stuck: false
  - slip: 0.010556472828275777
    egp_pa: 2339.0468321695926
    power_w: 5.974341354695604
    stuck: false
  - slip: 0.010211642153693181
    egp_pa: 2329.3953013169335
    power_w: 6.087173052015624
    stuck: false
  - slip: 0.009853081987877382
    egp_pa: 2323.6174796591004
    power_w: 6.199640511008173
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.022957771713379715
    egp_pa: 2495.3355318998147
    power_w: 6.190080920011935
    stuck: false
  - slip: 0.022160535202708817
    egp_pa: 2458.3779544215654
    power_w: 6.31461082434259
    stuck: false
  - slip: 0.02153413373395673
    egp_pa: 2426.650305010127
    power_w: 6.447522847051745
    stuck: false
  - slip: 0.020817965043965558
    egp_pa: 2399.7572534283368
    power_w: 6.5705249018231955
    stuck: false
  - slip: 0.020206205046585643
    egp_pa: 2377.418923367195
    power_w: 6.70338255321615
    stuck: false
  - slip: 0.019645393033608263
    egp_pa: 2359.4148681761862
    power_w: 6.838152121249335
    stuck: false
  - slip: 0.019195953112248716
    egp_pa: 2345.545030764738
    power_w: 6.980003123832105
    stuck: false
  - slip: 0.01862614378971586
    egp_pa: 2335.6534222510077
    power_w: 7.115642549958063
    stuck: false
  - slip: 0.018197166499326824
    egp_pa: 2329.676571655412
    power_w: 7.261353398923097
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03878026461106195
    egp_pa: 2507.9494393444966
    power_w: 7.614806045364
    stuck: false
  - slip: 0.037605881603714426
    egp_pa: 2470.3394002753894
    power_w: 7.777214524462119
    stuck: false
  - slip: 0.03670659614129885
    egp_pa: 2438.0607423471006
    power_w: 7.947415227285097
    stuck: false
  - slip: 0.03564213004972331
    egp_pa: 2410.6054581667026
    power_w: 8.113444558416354
    stuck: false
  - slip: 0.03479479747235973
    egp_pa: 2387.8199967081036
    power_w: 8.28332369592059
    stuck: false
  - slip: 0.03398661027146013
    egp_pa: 2369.3800479423676
    power_w: 8.467464466744946
    stuck: false
  - slip: 0.03314371198692281
    egp_pa: 2355.108198425817
    power_w: 8.642434458695291
    stuck: false
  - slip: 0.03246396882528672
    egp_pa: 2344.8558271659927
    power_w: 8.829729679728938
    stuck: false
  - slip: 0.031798428584168974
    egp_pa: 2338.577505661979
    power_w: 9.01418203255461
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.061336736334960985
    egp_pa: 2523.7120670806476
    power_w: 9.646011126544519
    stuck: false
  - slip: 0.06009891708306353
    egp_pa: 2485.3295839917905
    power_w: 9.875100369173564
    stuck: false
  - slip: 0.058411537611470034
    egp_pa: 2452.226133635018
    power_w: 10.084476652488197
    stuck: false
  - slip: 0.05699999620119992
    egp_pa: 2424.1426513632014
    power_w: 10.296660359582349
    stuck: false
  - slip: 0.05569927162678121
    egp_pa: 2400.7344993205616
    power_w: 10.527440696364579
    stuck: false
  - slip: 0.05474048092206584
    egp_pa: 2381.828127956277
    power_w: 10.768960802674373
    stuck: false
  - slip: 0.0537272844062843
    egp_pa: 2367.1382107066675
    power_w: 11.008146127568041
    stuck: false
  - slip: 0.052603794665283476
    egp_pa: 2356.409895961454
    power_w: 11.255373041639029
    stuck: false
  - slip: 0.05148637103400678
    egp_pa: 2349.707840655317
    power_w: 11.487789192614779
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021872382624884
    egp_pa: 2483.658348250919
    power_w: 1.4613204595578262
    stuck: false
  - slip: 0.021055338519916793
    egp_pa: 2447.2912573888593
    power_w: 1.4907858836982102
    stuck: false
  - slip: 0.020299153256399787
    egp_pa: 2416.075807214075
    power_w: 1.5206283403741387
    stuck: false
  - slip: 0.01959733954578902
    egp_pa: 2389.6595025479915
    power_w: 1.5508998152186204
    stuck: false
  - slip: 0.018944283789336092
    egp_pa: 2367.7542900253034
    power_w: 1.5816539395274496
    stuck: false
  - slip: 0.018335106904931148
    egp_pa: 2350.1283271704606
    power_w: 1.6129464714562491
    stuck: false
  - slip: 0.017765543501287267
    egp_pa: 2336.59962753627
    power_w: 1.6448358035490398
    stuck: false
  - slip: 0.017231847070894334
    egp_pa: 2327.031242124371
    power_w: 1.6773835060321338
    stuck: false
  - slip: 0.01673071123643251
    egp_pa: 2321.327733820607
    power_w: 1.7106549182918651
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16560984220590547
    egp_pa: 2479.9369933164367
    power_w: 9.060759694267094
    stuck: false
  - slip: 0.16333745325397184
    egp_pa: 2443.595061293739
    power_w: 9.454874998019367
    stuck: false
  - slip: 0.16104623149191744
    egp_pa: 2412.4076633288605
    power_w: 9.84658991151659
    stuck: false
  - slip: 0.1588034018924114
    egp_pa: 2386.020303465007
    power_w: 10.239501723237536
    stuck: false
  - slip: 0.156622406038926
    egp_pa: 2364.1424004161863
    power_w: 10.63372793161135
    stuck: false
  - slip: 0.15441698246497756
    egp_pa: 2346.5458156935024
    power_w: 11.025441149324966
    stuck: false
  - slip: 0.1522977389613194
    egp_pa: 2333.0442835037834
    power_w: 11.420825581051515
    stuck: false
  - slip: 0.15016452000232514
    egp_pa: 2323.5027577636224
    power_w: 11.813444164809933
    stuck: false
  - slip: 0.14808011998647166
    egp_pa: 2317.8239547220746
    power_w: 12.207728043916715
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.32516522197466613
    egp_pa: 2465.0751381827868
    power_w: 16.188917596372445
    stuck: false
  - slip: 0.3221293606735864
    egp_pa: 2428.5699730453985
    power_w: 16.951371558262228
    stuck: false
  - slip: 0.3190217535202245
    egp_pa: 2397.2287105872783
    power_w: 17.713086054044503
    stuck: false
  - slip: 0.31588074921393616
    egp_pa: 2370.6938320142535
    power_w: 18.475383745765008
    stuck: false
  - slip: 0.31267796847839446
    egp_pa: 2348.676592211093
    power_w: 19.2371336533759
    stuck: false
  - slip: 0.30939035888605254
    egp_pa: 2330.9445684011316
    power_w: 19.99723439000267
    stuck: false
  - slip: 0.3059677825505246
    egp_pa: 2317.3156040435656
    power_w: 20.75157363343416
    stuck: false
  - slip: 0.30279980232286324
    egp_pa: 2307.6156183527396
    power_w: 21.51479038061975
    stuck: false
  - slip: 0.29948904491129064
    egp_pa: 2301.785164886568
    power_w: 22.27370570199604
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009875459918157
    egp_pa: 2442.708499670891
    power_w: 22.59512134353719
    stuck: false
  - slip: 0.4987645181710034
    egp_pa: 2405.5926546981173
    power_w: 23.738830591842337
    stuck: false
  - slip: 0.4961484914082752
    egp_pa: 2373.702329681382
    power_w: 24.877989734333177
    stuck: false
  - slip: 0.4930061855782983
    egp_pa: 2346.684777960113
    power_w: 26.00979720247192
    stuck: false
  - slip: 0.48986456535976547
    egp_pa: 2324.191935762908
    power_w: 27.14698801485318
    stuck: false
  - slip: 0.4863892489573212
    egp_pa: 2306.007716564281
    power_w: 28.27546468779399
    stuck: false
  - slip: 0.4828211858632387
    egp_pa: 2291.9295098718726
    power_w: 29.40551053386981
    stuck: false
  - slip: 0.4789206823601369
    egp_pa: 2281.828618504115
    power_w: 30.53153930106429
    stuck: false
  - slip: 0.4751345361289123
    egp_pa: 2275.56100204075
    power_w: 31.659940957806253
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6758464786183881
    egp_pa: 2423.803501710387
    power_w: 27.691567200393184
    stuck: true
  - slip: 0.6872688195930735
    egp_pa: 2381.945140434422
    power_w: 29.410077928859444
    stuck: true
  - slip: 0.69386412717699
    egp_pa: 2346.265959245178
    power_w: 31.055565579266112
    stuck: true
  - slip: 0.6936214180277046
    egp_pa: 2318.0213619618394
    power_w: 32.58543501644879
    stuck: true
  - slip: 0.6922705404315503
    egp_pa: 2294.4833256473407
    power_w: 34.10611149196507
    stuck: true
  - slip: 0.6898792086225841
    egp_pa: 2275.3605876404963
    power_w: 35.61378067443726
    stuck: true
  - slip: 0.6871301675030225
    egp_pa: 2260.384302225006
    power_w: 37.11644816042106
    stuck: true
  - slip: 0.6839904806128211
    egp_pa: 2249.403302761666
    power_w: 38.616741479323835
    stuck: true
  - slip: 0.6803971445166591
    egp_pa: 2242.315964239994
    power_w: 40.111838443890655
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6691600900741729
    egp_pa: 2498.2391367314835
    power_w: 28.6410842597434
    stuck: true
  - slip: 0.6796986846364215
    egp_pa: 2461.155203027647
    power_w: 30.407191166864056
    stuck: true
  - slip: 0.6891922104960088
    egp_pa: 2433.015245591636
    power_w: 32.1903176359017
    stuck: true
  - slip: 0.6988508074482086
    egp_pa: 2404.386160549842
    power_w: 33.99311666225233
    stuck: true
  - slip: 0.7079648362698733
    egp_pa: 2380.0904681613583
    power_w: 35.84450763240197
    stuck: true
  - slip: 0.7154142606907389
    egp_pa: 2364.6975616588597
    power_w: 37.64757515258103
    stuck: true
  - slip: 0.7245754509968975
    egp_pa: 2347.7893372572125
    power_w: 39.60444751435294
    stuck: true
  - slip: 0.7317434100772194
    egp_pa: 2331.8108262304017
    power_w: 41.467585800367566
    stuck: true
  - slip: 0.7375600703544519
    egp_pa: 2337.448073812102
    power_w: 43.305773139412224
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6079136603449645
    egp_pa: 2929.5459267402975
    power_w: 30.01659574540192
    stuck: true
  - slip: 0.61261279968193
    egp_pa: 2928.7992036750015
    power_w: 31.91670866071717
    stuck: true
  - slip: 0.6184177661300113
    egp_pa: 2927.669692690742
    power_w: 33.83625045748929
    stuck: true
  - slip: 0.6236317028764647
    egp_pa: 2929.342425650828
    power_w: 35.691649698517736
    stuck: true
  - slip: 0.6269020483435792
    egp_pa: 2946.6564922362327
    power_w: 37.672091848361575
    stuck: true
  - slip: 0.6331359161155764
    egp_pa: 2942.1724005934975
    power_w: 39.51079960391341
    stuck: true
  - slip: 0.6361762004137913
    egp_pa: 2956.251715684026
    power_w: 41.437722597438295
    stuck: true
  - slip: 0.6370152218456996
    egp_pa: 2999.216292650665
    power_w: 43.49262585690352
    stuck: true
  - slip: 0.6464054702165801
    egp_pa: 2984.660732648876
    power_w: 45.309572860300804
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028744409627285698
    egp_pa: 2486.3523743927276
    power_w: 1.7514504598364837
    stuck: false
  - slip: 0.027709771028189223
    egp_pa: 2449.852030055172
    power_w: 1.7888168906118491
    stuck: false
  - slip: 0.026695171791065297
    egp_pa: 2418.51826943726
    power_w: 1.8212062331692003
    stuck: false
  - slip: 0.025725255673906072
    egp_pa: 2391.9952417438426
    power_w: 1.8529803274814196
    stuck: false
  - slip: 0.02488200018867695
    egp_pa: 2369.994342997217
    power_w: 1.8879660471347304
    stuck: false
  - slip: 0.02420960862034836
    egp_pa: 2352.2832725739204
    power_w: 1.9320447430133765
    stuck: false
  - slip: 0.02342620595014092
    egp_pa: 2338.6780999496527
    power_w: 1.965256136282532
    stuck: false
  - slip: 0.022766812724917346
    egp_pa: 2329.040272572571
    power_w: 2.0064795241859885
    stuck: false
  - slip: 0.02213041039042361
    egp_pa: 2323.273185758437
    power_w: 2.045436558129639
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.049162922171956724
    egp_pa: 2494.054903609454
    power_w: 2.685473778493687
    stuck: false
  - slip: 0.04724455378258489
    egp_pa: 2457.180602295134
    power_w: 2.7267352494775596
    stuck: false
  - slip: 0.045594253910753536
    egp_pa: 2425.5226303068125
    power_w: 2.7727908199062083
    stuck: false
  - slip: 0.04391791063993764
    egp_pa: 2398.677864259021
    power_w: 2.818816083977503
    stuck: false
  - slip: 0.042673488034891606
    egp_pa: 2376.4294922832723
    power_w: 2.873809195026236
    stuck: false
  - slip: 0.04137253008762137
    egp_pa: 2358.463755983354
    power_w: 2.9276391576324725
    stuck: false
  - slip: 0.040081650538332014
    egp_pa: 2344.649568067728
    power_w: 2.9748397824517196
    stuck: false
  - slip: 0.03904722382225153
    egp_pa: 2334.8228425776997
    power_w: 3.031174504684996
    stuck: false
  - slip: 0.03809315493288417
    egp_pa: 2328.8942783905177
    power_w: 3.096789406132148
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08626170691633465
    egp_pa: 2506.5990736457384
    power_w: 4.383274441385661
    stuck: false
  - slip: 0.08294680243991627
    egp_pa: 2469.116300705285
    power_w: 4.444684309226717
    stuck: false
  - slip: 0.07970154350239365
    egp_pa: 2436.979628224805
    power_w: 4.491278125096219
    stuck: false
  - slip: 0.0768110691910721
    egp_pa: 2409.672612711573
    power_w: 4.556465964077088
    stuck: false
  - slip: 0.07435720345790812
    egp_pa: 2387.104297830913
    power_w: 4.6245824891300895
    stuck: false
  - slip: 0.07205585686706581
    egp_pa: 2368.8008470220248
    power_w: 4.701303307408507
    stuck: false
  - slip: 0.0697400991392744
    egp_pa: 2354.7030497997293
    power_w: 4.76498214153179
    stuck: false
  - slip: 0.06769718081462166
    egp_pa: 2344.510063382052
    power_w: 4.847702305459117
    stuck: false
  - slip: 0.06587864954424551
    egp_pa: 2338.4029987215004
    power_w: 4.925211998787882
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.14981144301031607
    egp_pa: 2545.2951450474548
    power_w: 7.112112571786314
    stuck: false
  - slip: 0.14333535276275133
    egp_pa: 2507.264727166104
    power_w: 7.179028059016135
    stuck: false
  - slip: 0.13679613890951248
    egp_pa: 2476.292095838896
    power_w: 7.215789409997457
    stuck: false
  - slip: 0.13160484020930033
    egp_pa: 2450.807130502118
    power_w: 7.284781864018103
    stuck: false
  - slip: 0.12760229426033562
    egp_pa: 2430.2884135231466
    power_w: 7.391804107297706
    stuck: false
  - slip: 0.12270232842072382
    egp_pa: 2409.955117201
    power_w: 7.466327542251581
    stuck: false
  - slip: 0.1183068843069377
    egp_pa: 2398.497867798394
    power_w: 7.534577392786046
    stuck: false
  - slip: 0.1153625750061575
    egp_pa: 2389.5162307987366
    power_w: 7.653573213012008
    stuck: false
  - slip: 0.11250684418321748
    egp_pa: 2383.994596047582
    power_w: 7.763461225577771
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808015123
    egp_pa: 2483.6583461594664
    power_w: 0.772476520611268
    stuck: false
  - slip: 0.00805017656504174
    egp_pa: 2447.2912556595747
    power_w: 0.7879172817412645
    stuck: false
  - slip: 0.007775648235641985
    egp_pa: 2416.075805819431
    power_w: 0.803589510396472
    stuck: false
  - slip: 0.007522117721025237
    egp_pa: 2389.659501660266
    power_w: 0.8195210838134109
    stuck: false
  - slip: 0.00728746056549504
    egp_pa: 2367.754289426613
    power_w: 0.8357406954894107
    stuck: false
  - slip: 0.0070698355538870335
    egp_pa: 2350.128326846221
    power_w: 0.8522781063818604
    stuck: false
  - slip: 0.00686763987245505
    egp_pa: 2336.5996274740905
    power_w: 0.8691644044530854
    stuck: false
  - slip: 0.006679472582971032
    egp_pa: 2327.0312423144055
    power_w: 0.8864322798400481
    stuck: false
  - slip: 0.006504104592196453
    egp_pa: 2321.327734256049
    power_w: 0.9041163118748861
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11909129966830521
    egp_pa: 2479.919487023488
    power_w: 8.425891453767282
    stuck: false
  - slip: 0.11780144250402573
    egp_pa: 2443.587116060393
    power_w: 8.803095942164415
    stuck: false
  - slip: 0.11656625409341119
    egp_pa: 2412.4042024074874
    power_w: 9.182017096734958
    stuck: false
  - slip: 0.11535057404682887
    egp_pa: 2386.0211556472577
    power_w: 9.561880073091519
    stuck: false
  - slip: 0.11411106380124351
    egp_pa: 2364.152432446727
    power_w: 9.939128121950787
    stuck: false
  - slip: 0.11295117590323565
    egp_pa: 2346.5560486240765
    power_w: 10.318901676159157
    stuck: false
  - slip: 0.11172797480954862
    egp_pa: 2333.064546992532
    power_w: 10.694602982960129
    stuck: false
  - slip: 0.11058735280350547
    egp_pa: 2323.525716012092
    power_w: 11.07387011530146
    stuck: false
  - slip: 0.10946338312553483
    egp_pa: 2317.8507330433704
    power_w: 11.452695489607036
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.25346758859812235
    egp_pa: 2464.5624623105928
    power_w: 15.687162413087716
    stuck: false
  - slip: 0.25173552666465016
    egp_pa: 2428.120646980127
    power_w: 16.43044157296996
    stuck: false
  - slip: 0.2499724562534642
    egp_pa: 2396.8408734064064
    power_w: 17.174536057467662
    stuck: false
  - slip: 0.2481277715940143
    egp_pa: 2370.3650648752964
    power_w: 17.912027087986544
    stuck: false
  - slip: 0.24638982118897204
    egp_pa: 2348.38904431184
    power_w: 18.655100949708448
    stuck: false
  - slip: 0.24458885623496476
    egp_pa: 2330.6969588536604
    power_w: 19.39537917883007
    stuck: false
  - slip: 0.24284931558653022
    egp_pa: 2317.085854787896
    power_w: 20.136276221415553
    stuck: false
  - slip: 0.24102190590529057
    egp_pa: 2307.4392025946017
    power_w: 20.872305029880554
    stuck: false
  - slip: 0.23923042290714425
    egp_pa: 2301.6454070071545
    power_w: 21.607551579654643
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.4241789822664175
    egp_pa: 2440.3706189952086
    power_w: 22.34622887684242
    stuck: false
  - slip: 0.4232938269280638
    egp_pa: 2403.5037337737494
    power_w: 23.45460108054653
    stuck: false
  - slip: 0.42200550519829044
    egp_pa: 2371.858630426386
    power_w: 24.555067768769113
    stuck: false
  - slip: 0.4209436863252161
    egp_pa: 2344.9911472697686
    power_w: 25.66355192709829
    stuck: false
  - slip: 0.41945643691966356
    egp_pa: 2322.6908092806193
    power_w: 26.758730950502894
    stuck: false
  - slip: 0.4178509794924614
    egp_pa: 2304.681394303347
    power_w: 27.85473485730795
    stuck: false
  - slip: 0.4163935035658022
    egp_pa: 2290.733821340567
    power_w: 28.95295729772774
    stuck: false
  - slip: 0.4147711089344339
    egp_pa: 2280.7557253004456
    power_w: 30.04911771675407
    stuck: false
  - slip: 0.4135056790587346
    egp_pa: 2274.5773851347876
    power_w: 31.14936538914825
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6632347333377718
    egp_pa: 2411.1897332526282
    power_w: 28.128971394188362
    stuck: true
  - slip: 0.6662799688208084
    egp_pa: 2373.485667033568
    power_w: 29.589135446667257
    stuck: true
  - slip: 0.6692234797021298
    egp_pa: 2340.988662015839
    power_w: 31.052470093359016
    stuck: true
  - slip: 0.6710285192670602
    egp_pa: 2313.7730595398157
    power_w: 32.50277693962983
    stuck: true
  - slip: 0.6724403749635165
    egp_pa: 2290.357815125161
    power_w: 33.94854590131182
    stuck: true
  - slip: 0.6747543632687142
    egp_pa: 2273.269213948411
    power_w: 35.402725859044565
    stuck: true
  - slip: 0.6757072185097478
    egp_pa: 2258.2770820295127
    power_w: 36.84028263773276
    stuck: true
  - slip: 0.6773005103154123
    egp_pa: 2248.4526283734235
    power_w: 38.28096000676934
    stuck: true
  - slip: 0.6784311421735835
    egp_pa: 2241.651346991604
    power_w: 39.710578319836344
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.668348899422722
    egp_pa: 2498.1358917530833
    power_w: 28.921589304382557
    stuck: true
  - slip: 0.6796992333500995
    egp_pa: 2459.0186897425374
    power_w: 30.53127223134475
    stuck: true
  - slip: 0.6900853834412546
    egp_pa: 2427.461591153075
    power_w: 32.12636987619958
    stuck: true
  - slip: 0.6987374349578133
    egp_pa: 2410.4286632623252
    power_w: 33.72711609565483
    stuck: true
  - slip: 0.7067140478629467
    egp_pa: 2398.206980185941
    power_w: 35.282665807234636
    stuck: true
  - slip: 0.7151278817767678
    egp_pa: 2380.8875371217378
    power_w: 36.854616696725245
    stuck: true
  - slip: 0.7218186841793468
    egp_pa: 2373.45015607312
    power_w: 38.39280512316743
    stuck: true
  - slip: 0.7294903245230567
    egp_pa: 2366.1508879713233
    power_w: 39.95591940120636
    stuck: true
  - slip: 0.7353914912799824
    egp_pa: 2370.084276849847
    power_w: 41.498717731933496
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5927189505228339
    egp_pa: 3016.85003359969
    power_w: 29.244605953819235
    stuck: true
  - slip: 0.5986950578891809
    egp_pa: 3008.2327243751474
    power_w: 30.836835897177046
    stuck: true
  - slip: 0.6052491749325098
    egp_pa: 2999.26325763685
    power_w: 32.33021080927573
    stuck: true
  - slip: 0.6115593445368955
    egp_pa: 2987.58278476907
    power_w: 33.86557551022033
    stuck: true
  - slip: 0.616165787696708
    egp_pa: 2988.5642107138156
    power_w: 35.371857940611626
    stuck: true
  - slip: 0.6232042878107409
    egp_pa: 2984.4493339413066
    power_w: 36.87361718069787
    stuck: true
  - slip: 0.6279270002778155
    egp_pa: 2993.549084045346
    power_w: 38.46970840620767
    stuck: true
  - slip: 0.6313956455424197
    egp_pa: 3007.7851363956042
    power_w: 39.91762387728264
    stuck: true
  - slip: 0.6355514200180153
    egp_pa: 3017.875392654824
    power_w: 41.39798987486928
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013321445144290999
    egp_pa: 2486.3787204501227
    power_w: 1.038989015588697
    stuck: false
  - slip: 0.012926423354192617
    egp_pa: 2449.879058895488
    power_w: 1.0625651965733065
    stuck: false
  - slip: 0.01249548056643258
    egp_pa: 2418.5455123235356
    power_w: 1.08196903630793
    stuck: false
  - slip: 0.01212659901422695
    egp_pa: 2392.01902279806
    power_w: 1.1050997025783997
    stuck: false
  - slip: 0.011785034526659586
    egp_pa: 2370.0156892997875
    power_w: 1.1287662042858613
    stuck: false
  - slip: 0.011531078528546608
    egp_pa: 2352.303226360852
    power_w: 1.1566140511576237
    stuck: false
  - slip: 0.011196783708375228
    egp_pa: 2338.69475205354
    power_w: 1.1769664348387987
    stuck: false
  - slip: 0.010899886573387063
    egp_pa: 2329.053762933901
    power_w: 1.1987778087433623
    stuck: false
  - slip: 0.01069374977843701
    egp_pa: 2323.288291878053
    power_w: 1.2270825377350763
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028168215336417956
    egp_pa: 2493.955893074101
    power_w: 1.8776826045401915
    stuck: false
  - slip: 0.027190674047519913
    egp_pa: 2457.0650500637785
    power_w: 1.9165135444764172
    stuck: false
  - slip: 0.026504353552173593
    egp_pa: 2425.4075217219793
    power_w: 1.956931668999052
    stuck: false
  - slip: 0.025767531410969668
    egp_pa: 2398.5857827717105
    power_w: 2.000975887094418
    stuck: false
  - slip: 0.025091713626741386
    egp_pa: 2376.313452689407
    power_w: 2.0357416960687535
    stuck: false
  - slip: 0.024510289348233582
    egp_pa: 2358.353176824359
    power_w: 2.0894111418534953
    stuck: false
  - slip: 0.023818619479481672
    egp_pa: 2344.523185146698
    power_w: 2.1224324966356565
    stuck: false
  - slip: 0.0234342888527888
    egp_pa: 2334.704847653105
    power_w: 2.174605063414659
    stuck: false
  - slip: 0.022889858780920758
    egp_pa: 2328.755755811512
    power_w: 2.219098725683933
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05514989125454373
    egp_pa: 2507.8864101626214
    power_w: 3.382145258123611
    stuck: false
  - slip: 0.05320190763974925
    egp_pa: 2472.1633018942903
    power_w: 3.4449507953971583
    stuck: false
  - slip: 0.051577213877939176
    egp_pa: 2441.6151628472758
    power_w: 3.507275528376084
    stuck: false
  - slip: 0.05020110509695502
    egp_pa: 2414.747058231553
    power_w: 3.5815826448473813
    stuck: false
  - slip: 0.04912985910276241
    egp_pa: 2393.7226858630374
    power_w: 3.6538036659371813
    stuck: false
  - slip: 0.047391742520318934
    egp_pa: 2375.463562510171
    power_w: 3.716704454687439
    stuck: false
  - slip: 0.04697538684129086
    egp_pa: 2363.346782529083
    power_w: 3.8063995547878284
    stuck: false
  - slip: 0.04545201908775506
    egp_pa: 2353.4618686657045
    power_w: 3.873045180032638
    stuck: false
  - slip: 0.04480853272594485
    egp_pa: 2348.642419875714
    power_w: 3.962988779906879
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10095017474463984
    egp_pa: 2558.1193153516742
    power_w: 5.740178685143449
    stuck: false
  - slip: 0.09784497165282947
    egp_pa: 2522.6776688341856
    power_w: 5.826594900559087
    stuck: false
  - slip: 0.09449527016506809
    egp_pa: 2489.9371886202925
    power_w: 5.924271331887809
    stuck: false
  - slip: 0.09161121054685124
    egp_pa: 2463.5405841231045
    power_w: 6.011320582357162
    stuck: false
  - slip: 0.08912737413599026
    egp_pa: 2441.473311778827
    power_w: 6.115662028311889
    stuck: false
  - slip: 0.08695074287900367
    egp_pa: 2423.59288907221
    power_w: 6.216491246617155
    stuck: false
  - slip: 0.08516749036968796
    egp_pa: 2410.2808399929745
    power_w: 6.3430780035746235
    stuck: false
  - slip: 0.08308366455184443
    egp_pa: 2402.2298729960944
    power_w: 6.44249866894197
    stuck: false
  - slip: 0.08176574488677346
    egp_pa: 2397.629433450182
    power_w: 6.578477873948411
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.0038814268483504505
    egp_pa: 2483.6583245601596
    power_w: 2.5863392206761313
    stuck: false
  - slip: 0.0039776385564538625
    egp_pa: 2447.291235930334
    power_w: 2.6118386636540025
    stuck: false
  - slip: 0.004062436441462464
    egp_pa: 2416.0757875598774
    power_w: 2.636783696187667
    stuck: false
  - slip: 0.004137690835868555
    egp_pa: 2389.6594847772203
    power_w: 2.6611999440581817
    stuck: false
  - slip: 0.004204952785472816
    egp_pa: 2367.754273719982
    power_w: 2.6851115109917343
    stuck: false
  - slip: 0.004265516500718263
    egp_pa: 2350.1283118091364
    power_w: 2.7085410492808353
    stuck: false
  - slip: 0.00432046505981231
    egp_pa: 2336.599613275645
    power_w: 2.731509840997057
    stuck: false
  - slip: 0.004370714705587856
    egp_pa: 2327.0312288593077
    power_w: 2.75403787648992
    stuck: false
  - slip: 0.004417042308877934
    egp_pa: 2321.3277213811652
    power_w: 2.776143939009951
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05635166713095679
    egp_pa: 2479.955777092745
    power_w: 10.443094834873385
    stuck: false
  - slip: 0.0565058447682299
    egp_pa: 2443.6271786307957
    power_w: 10.829937618258095
    stuck: false
  - slip: 0.0567022364669314
    egp_pa: 2412.4437893574436
    power_w: 11.219895856795109
    stuck: false
  - slip: 0.05686400010319823
    egp_pa: 2386.0645638410197
    power_w: 11.606700472145338
    stuck: false
  - slip: 0.05705493158818411
    egp_pa: 2364.1921062715983
    power_w: 11.994929422377684
    stuck: false
  - slip: 0.05722353781340195
    egp_pa: 2346.6008972420254
    power_w: 12.379545931167609
    stuck: false
  - slip: 0.05738518353369768
    egp_pa: 2333.107250668336
    power_w: 12.76268557050302
    stuck: false
  - slip: 0.05757927375432519
    egp_pa: 2323.5699759642753
    power_w: 13.147854320797341
    stuck: false
  - slip: 0.05777009681227894
    egp_pa: 2317.8969603432797
    power_w: 13.530203946722875
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.11757034565775375
    egp_pa: 2464.2241138384325
    power_w: 18.061914178441764
    stuck: false
  - slip: 0.11812081052875804
    egp_pa: 2427.831550951861
    power_w: 18.81211512242737
    stuck: false
  - slip: 0.11865813859987305
    egp_pa: 2396.594735567481
    power_w: 19.560770415833026
    stuck: false
  - slip: 0.11917399527505153
    egp_pa: 2370.1604588374157
    power_w: 20.30686826912563
    stuck: false
  - slip: 0.11974605453613668
    egp_pa: 2348.220437033077
    power_w: 21.05551880603667
    stuck: false
  - slip: 0.12032353043808737
    egp_pa: 2330.5569727476054
    power_w: 21.799259876780503
    stuck: false
  - slip: 0.12088629813149455
    egp_pa: 2316.985274671619
    power_w: 22.5427519694607
    stuck: false
  - slip: 0.12154870917136683
    egp_pa: 2307.3451726471567
    power_w: 23.288599490346986
    stuck: false
  - slip: 0.12214512965664119
    egp_pa: 2301.5779800499618
    power_w: 24.02570429995762
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19133176815594732
    egp_pa: 2438.0646006330753
    power_w: 25.33730363545824
    stuck: false
  - slip: 0.19276378228497384
    egp_pa: 2401.4449748438383
    power_w: 26.44653786003924
    stuck: false
  - slip: 0.1941429952284547
    egp_pa: 2370.006306503531
    power_w: 27.548035855451438
    stuck: false
  - slip: 0.19551918200054208
    egp_pa: 2343.3686354504384
    power_w: 28.64534347380424
    stuck: false
  - slip: 0.19699729553887294
    egp_pa: 2321.2133708837655
    power_w: 29.747862323013464
    stuck: false
  - slip: 0.19841598511213024
    egp_pa: 2303.34349262555
    power_w: 30.844219887455836
    stuck: false
  - slip: 0.19990159839838384
    egp_pa: 2289.5498895840597
    power_w: 31.936129021974182
    stuck: false
  - slip: 0.20161636702691962
    egp_pa: 2279.645378947378
    power_w: 33.0366866018519
    stuck: false
  - slip: 0.20324080067461514
    egp_pa: 2273.607548396046
    power_w: 34.12750673760004
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.28262041373517427
    egp_pa: 2403.440589495974
    power_w: 32.16957535316986
    stuck: false
  - slip: 0.2855989545497885
    egp_pa: 2366.3707107548985
    power_w: 33.62020111057294
    stuck: false
  - slip: 0.28853919732427563
    egp_pa: 2334.506415380406
    power_w: 35.06597661830887
    stuck: false
  - slip: 0.29145256822407534
    egp_pa: 2307.468065218657
    power_w: 36.50771367497721
    stuck: false
  - slip: 0.29430775418003635
    egp_pa: 2284.9622999653716
    power_w: 37.94301123108571
    stuck: false
  - slip: 0.29762903951060055
    egp_pa: 2266.6261998043
    power_w: 39.38882477459923
    stuck: false
  - slip: 0.3005522308466352
    egp_pa: 2252.4811823546843
    power_w: 40.81049059995978
    stuck: false
  - slip: 0.30388294162493684
    egp_pa: 2242.1590063118356
    power_w: 42.24958537140249
    stuck: false
  - slip: 0.30736337271717046
    egp_pa: 2235.6402202945965
    power_w: 43.68477108047837
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.4009538422139518
    egp_pa: 2362.5702573389754
    power_w: 38.46273877038403
    stuck: false
  - slip: 0.4062847572079081
    egp_pa: 2324.777209462094
    power_w: 40.239617671413384
    stuck: false
  - slip: 0.4115881626187705
    egp_pa: 2292.2382583995327
    power_w: 42.0115411512304
    stuck: false
  - slip: 0.41648378038234507
    egp_pa: 2264.6230790880113
    power_w: 43.76966696913063
    stuck: false
  - slip: 0.4221638561464022
    egp_pa: 2241.3789515461544
    power_w: 45.54696852348724
    stuck: false
  - slip: 0.4277258344572259
    egp_pa: 2222.470811732209
    power_w: 47.308539764739635
    stuck: false
  - slip: 0.4330773953671492
    egp_pa: 2207.679428466567
    power_w: 49.062550695793604
    stuck: false
  - slip: 0.4386827817033283
    egp_pa: 2196.7983221826
    power_w: 50.80953498466131
    stuck: false
  - slip: 0.444955758293571
    egp_pa: 2189.585669895247
    power_w: 52.573333954418935
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826577857902014
    egp_pa: 2317.902145729866
    power_w: 44.134234303359825
    stuck: false
  - slip: 0.5928181271431826
    egp_pa: 2278.9944335170235
    power_w: 46.23085103616187
    stuck: false
  - slip: 0.6023334462027877
    egp_pa: 2245.5892333647266
    power_w: 48.29881552442688
    stuck: false
  - slip: 0.612900264743992
    egp_pa: 2216.948746268881
    power_w: 50.379629294668426
    stuck: false
  - slip: 0.6238667561854537
    egp_pa: 2192.9274749443302
    power_w: 52.44334332621402
    stuck: false
  - slip: 0.6364539413866819
    egp_pa: 2173.0779151299316
    power_w: 54.526368370270646
    stuck: false
  - slip: 0.5842383346911484
    egp_pa: 2620.085174848687
    power_w: 56.696828388949484
    stuck: true
  - slip: 0.576455314108515
    egp_pa: 2651.283119207042
    power_w: 58.75366116619008
    stuck: true
  - slip: 0.5734249085093884
    egp_pa: 2676.34753425109
    power_w: 60.81953036369487
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.007365293362392236
    egp_pa: 2486.8034863072803
    power_w: 2.8671163235668304
    stuck: false
  - slip: 0.0074154685412837484
    egp_pa: 2450.27407783438
    power_w: 2.9032496811630235
    stuck: false
  - slip: 0.007435856212542028
    egp_pa: 2418.911818265049
    power_w: 2.9353812954310015
    stuck: false
  - slip: 0.007420700863092545
    egp_pa: 2392.360600071976
    power_w: 2.9619003157571036
    stuck: false
  - slip: 0.0074434934213850204
    egp_pa: 2370.33405240318
    power_w: 2.996748214636927
    stuck: false
  - slip: 0.007480328633587212
    egp_pa: 2352.6007888209497
    power_w: 3.030771561002119
    stuck: false
  - slip: 0.007476797824238164
    egp_pa: 2338.9703874644865
    power_w: 3.0585064727701456
    stuck: false
  - slip: 0.00749869945912143
    egp_pa: 2329.3165271161233
    power_w: 3.0886330465238077
    stuck: false
  - slip: 0.007524181775990638
    egp_pa: 2323.5336804796766
    power_w: 3.1198043925340673
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.016568153625651283
    egp_pa: 2495.2105438133153
    power_w: 3.6890407133416097
    stuck: false
  - slip: 0.016413601306193112
    egp_pa: 2458.2136577602923
    power_w: 3.7456968791027343
    stuck: false
  - slip: 0.0163398962777786
    egp_pa: 2426.4647962941226
    power_w: 3.799554790084443
    stuck: false
  - slip: 0.016199712240455785
    egp_pa: 2399.535867798756
    power_w: 3.85255655969968
    stuck: false
  - slip: 0.01616701990310392
    egp_pa: 2377.2012337515125
    power_w: 3.908046485407622
    stuck: false
  - slip: 0.016067229310631197
    egp_pa: 2359.1634797527727
    power_w: 3.964957231026358
    stuck: false
  - slip: 0.01601067192996426
    egp_pa: 2345.270645279067
    power_w: 4.020896946517906
    stuck: false
  - slip: 0.015938072977472236
    egp_pa: 2335.364045091564
    power_w: 4.080506359918943
    stuck: false
  - slip: 0.015907490360413456
    egp_pa: 2329.377708581476
    power_w: 4.131236389151208
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03147036408891432
    egp_pa: 2507.564988446911
    power_w: 5.056674458605196
    stuck: false
  - slip: 0.031222069543388076
    egp_pa: 2469.9281152420253
    power_w: 5.144389085013096
    stuck: false
  - slip: 0.030845511729837283
    egp_pa: 2437.55964102687
    power_w: 5.235579304150498
    stuck: false
  - slip: 0.03072303303994525
    egp_pa: 2410.124223860934
    power_w: 5.334578990740958
    stuck: false
  - slip: 0.0305540147979269
    egp_pa: 2387.305850892902
    power_w: 5.427547153488688
    stuck: false
  - slip: 0.03030895308002625
    egp_pa: 2368.8424964056094
    power_w: 5.530316703727525
    stuck: false
  - slip: 0.030216035980847173
    egp_pa: 2354.570244883174
    power_w: 5.617718414566394
    stuck: false
  - slip: 0.0301646991269872
    egp_pa: 2344.3394510647045
    power_w: 5.729197024263309
    stuck: false
  - slip: 0.029929250539726848
    egp_pa: 2338.002558391838
    power_w: 5.821647391054809
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05307686236228337
    egp_pa: 2522.9131659267227
    power_w: 6.9948960030801945
    stuck: false
  - slip: 0.052747252475035346
    egp_pa: 2484.454776893552
    power_w: 7.141711105372819
    stuck: false
  - slip: 0.05203909841859632
    egp_pa: 2451.336471562429
    power_w: 7.288014113711408
    stuck: false
  - slip: 0.05155042878169519
    egp_pa: 2423.3490338070205
    power_w: 7.427959835871438
    stuck: false
  - slip: 0.05109256371296819
    egp_pa: 2400.0319330828925
    power_w: 7.564260140774008
    stuck: false
  - slip: 0.05101587655662681
    egp_pa: 2381.314559112456
    power_w: 7.728431104763916
    stuck: false
  - slip: 0.05060653275085019
    egp_pa: 2366.4403034754982
    power_w: 7.892357006031176
    stuck: false
  - slip: 0.05053611359686958
    egp_pa: 2356.203068745605
    power_w: 8.043931387648964
    stuck: false
  - slip: 0.050551630572965946
    egp_pa: 2349.6545936046673
    power_w: 8.204112546020987
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
