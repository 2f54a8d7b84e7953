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
  - slip: 0.009370133756332985
    egp_pa: 2483.6582849020497
    power_w: 5.04422746913357
    stuck: false
  - slip: 0.008969484849718101
    egp_pa: 2447.291195045573
    power_w: 5.140002477118342
    stuck: false
  - slip: 0.008592394936438973
    egp_pa: 2416.0757455207254
    power_w: 5.2365916230515515
    stuck: false
  - slip: 0.00823613501252503
    egp_pa: 2389.659441385557
    power_w: 5.334126326814805
    stuck: false
  - slip: 0.0078982977222592
    egp_pa: 2367.7542289117614
    power_w: 5.432743162835027
    stuck: false
  - slip: 0.007576741712912741
    egp_pa: 2350.1282658466507
    power_w: 5.532584744347653
    stuck: false
  - slip: 0.007269545479366513
    egp_pa: 2336.5995658762845
    power_w: 5.633800739112067
    stuck: false
  - slip: 0.006974969987728385
    egp_pa: 2327.0311797858326
    power_w: 5.736549023845113
    stuck: false
  - slip: 0.0066914247228687445
    egp_pa: 2321.327670578309
    power_w: 5.840996996957177
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06528497267049072
    egp_pa: 2479.9392490839177
    power_w: 12.966611165968619
    stuck: false
  - slip: 0.06425829393659109
    egp_pa: 2443.604341695578
    power_w: 13.43058594535419
    stuck: false
  - slip: 0.06326454629235248
    egp_pa: 2412.422697731794
    power_w: 13.895010364110558
    stuck: false
  - slip: 0.062296512709363955
    egp_pa: 2386.0418518613683
    power_w: 14.359648351576231
    stuck: false
  - slip: 0.06136853889447236
    egp_pa: 2364.170715619626
    power_w: 14.825694647454787
    stuck: false
  - slip: 0.060446843530508255
    egp_pa: 2346.5807055764362
    power_w: 15.29068720219232
    stuck: false
  - slip: 0.059591908401346066
    egp_pa: 2333.081979347898
    power_w: 15.760140239160904
    stuck: false
  - slip: 0.05873367592670523
    egp_pa: 2323.5456719179792
    power_w: 16.228351915867258
    stuck: false
  - slip: 0.05790485626790768
    egp_pa: 2317.871560114556
    power_w: 16.698563286868875
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.1302711108621065
    egp_pa: 2464.2358961732184
    power_w: 20.63199683090961
    stuck: false
  - slip: 0.12878845362776367
    egp_pa: 2427.8302090399834
    power_w: 21.46332172275608
    stuck: false
  - slip: 0.12732299233192354
    egp_pa: 2396.586398925609
    power_w: 22.293523836226175
    stuck: false
  - slip: 0.12590472834957667
    egp_pa: 2370.1381490220356
    power_w: 23.12476669736331
    stuck: false
  - slip: 0.12455977013395886
    egp_pa: 2348.190405934878
    power_w: 23.958312831003067
    stuck: false
  - slip: 0.12320468919437089
    egp_pa: 2330.525695275105
    power_w: 24.78861086689895
    stuck: false
  - slip: 0.12197197982003856
    egp_pa: 2316.9328721495294
    power_w: 25.625634214326464
    stuck: false
  - slip: 0.1207117339949469
    egp_pa: 2307.303701225607
    power_w: 26.458626884724474
    stuck: false
  - slip: 0.11950417967626592
    egp_pa: 2301.5213142456373
    power_w: 27.293972888601928
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.20826985076391324
    egp_pa: 2438.1238733476857
    power_w: 27.939175582342056
    stuck: false
  - slip: 0.20659511334371794
    egp_pa: 2401.4910886682937
    power_w: 29.13046912750237
    stuck: false
  - slip: 0.2049915603097604
    egp_pa: 2370.0165310955194
    power_w: 30.324665589091175
    stuck: false
  - slip: 0.203520019141087
    egp_pa: 2343.3288906824496
    power_w: 31.518680683567517
    stuck: false
  - slip: 0.2019384361849259
    egp_pa: 2321.1849740186867
    power_w: 32.707652903248025
    stuck: false
  - slip: 0.20062992967152796
    egp_pa: 2303.2511433311483
    power_w: 33.907201795071714
    stuck: false
  - slip: 0.1992505367894275
    egp_pa: 2289.4372507327175
    power_w: 35.09875964648092
    stuck: false
  - slip: 0.19798181631746023
    egp_pa: 2279.5425000684936
    power_w: 36.29371933098718
    stuck: false
  - slip: 0.1966801432449765
    egp_pa: 2273.498539176432
    power_w: 37.485065381559785
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.30459228413716793
    egp_pa: 2403.634411048559
    power_w: 34.78004559971199
    stuck: false
  - slip: 0.3031636609767372
    egp_pa: 2366.5196983257247
    power_w: 36.32577909319262
    stuck: false
  - slip: 0.30205550161712635
    egp_pa: 2334.5391292637555
    power_w: 37.87753424948702
    stuck: false
  - slip: 0.30099775945661145
    egp_pa: 2307.3843747977508
    power_w: 39.42869571283609
    stuck: false
  - slip: 0.2999457054728703
    egp_pa: 2284.7726240599436
    power_w: 40.97414911808045
    stuck: false
  - slip: 0.29887841085613387
    egp_pa: 2266.4435469851387
    power_w: 42.51849708664919
    stuck: false
  - slip: 0.29799578133366444
    egp_pa: 2252.179063386398
    power_w: 44.06299153792525
    stuck: false
  - slip: 0.2972715379047389
    egp_pa: 2241.814153030863
    power_w: 45.61312975697756
    stuck: false
  - slip: 0.2964965062287694
    egp_pa: 2235.306872473131
    power_w: 47.153807144421364
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.43041251446181583
    egp_pa: 2363.0734451484086
    power_w: 41.0767645273609
    stuck: false
  - slip: 0.43037989050664427
    egp_pa: 2324.9969093425043
    power_w: 42.979739733232336
    stuck: false
  - slip: 0.43011202788206965
    egp_pa: 2292.2421872914224
    power_w: 44.8743416364535
    stuck: false
  - slip: 0.42987980296939793
    egp_pa: 2264.3752763254333
    power_w: 46.766146645918965
    stuck: false
  - slip: 0.429769977370551
    egp_pa: 2241.0372767164376
    power_w: 48.65770383382509
    stuck: false
  - slip: 0.42966328398930115
    egp_pa: 2222.033268070383
    power_w: 50.53986360287416
    stuck: false
  - slip: 0.42983676959009465
    egp_pa: 2207.0775713017088
    power_w: 52.42865698702275
    stuck: false
  - slip: 0.43040105472033824
    egp_pa: 2196.0034462969575
    power_w: 54.31999000710759
    stuck: false
  - slip: 0.4309018124503914
    egp_pa: 2188.7743270856854
    power_w: 56.20225561014102
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6366194206284564
    egp_pa: 2318.740841296337
    power_w: 46.83331727325373
    stuck: true
  - slip: 0.640119068030781
    egp_pa: 2279.429637943703
    power_w: 49.07290626685722
    stuck: true
  - slip: 0.6439039018724804
    egp_pa: 2245.566959466887
    power_w: 51.304964924784784
    stuck: true
  - slip: 0.6502969291639284
    egp_pa: 2216.4659098386533
    power_w: 53.55451504007665
    stuck: true
  - slip: 0.6590721794117367
    egp_pa: 2192.191987916771
    power_w: 55.77400719912784
    stuck: true
  - slip: 0.6270209356763398
    egp_pa: 2554.5390492974034
    power_w: 57.4988894239339
    stuck: true
  - slip: 0.6038724333897753
    egp_pa: 2647.700753153925
    power_w: 59.7298600094604
    stuck: true
  - slip: 0.5922166882226826
    egp_pa: 2712.540816313845
    power_w: 61.92078286058046
    stuck: true
  - slip: 0.5738242985771679
    egp_pa: 2768.452591879681
    power_w: 63.983511265508824
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013201653688753284
    egp_pa: 2486.8324029370433
    power_w: 5.336603759188325
    stuck: false
  - slip: 0.012699338153091625
    egp_pa: 2450.3099622392688
    power_w: 5.440711537171454
    stuck: false
  - slip: 0.01220290739521538
    egp_pa: 2418.9536130611573
    power_w: 5.543639952646233
    stuck: false
  - slip: 0.011759620735203966
    egp_pa: 2392.414051635813
    power_w: 5.649449581151917
    stuck: false
  - slip: 0.011320961979777342
    egp_pa: 2370.3945172156364
    power_w: 5.754192590212087
    stuck: false
  - slip: 0.010957207225307053
    egp_pa: 2352.667577529156
    power_w: 5.867109665213522
    stuck: false
  - slip: 0.010556472828275756
    egp_pa: 2339.0468321695926
    power_w: 5.9743413546956035
    stuck: false
  - slip: 0.01021164215369315
    egp_pa: 2329.3953013169316
    power_w: 6.0871730520156095
    stuck: false
  - slip: 0.009853081987877377
    egp_pa: 2323.617479659098
    power_w: 6.19964051100817
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.022957771713379604
    egp_pa: 2495.335531899816
    power_w: 6.190080920011925
    stuck: false
  - slip: 0.022160535202708675
    egp_pa: 2458.377954421564
    power_w: 6.314610824342596
    stuck: false
  - slip: 0.021534133733956764
    egp_pa: 2426.6503050101282
    power_w: 6.447522847051755
    stuck: false
  - slip: 0.020817965043965533
    egp_pa: 2399.757253428335
    power_w: 6.570524901823174
    stuck: false
  - slip: 0.02020620504658578
    egp_pa: 2377.418923367192
    power_w: 6.70338255321616
    stuck: false
  - slip: 0.01964539303360828
    egp_pa: 2359.414868176189
    power_w: 6.838152121249337
    stuck: false
  - slip: 0.01919595311224877
    egp_pa: 2345.5450307647375
    power_w: 6.980003123832091
    stuck: false
  - slip: 0.018626143789715905
    egp_pa: 2335.653422251006
    power_w: 7.115642549958054
    stuck: false
  - slip: 0.0181971664993268
    egp_pa: 2329.676571655413
    power_w: 7.261353398923086
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03878026461106207
    egp_pa: 2507.9494393444984
    power_w: 7.614806045364
    stuck: false
  - slip: 0.03760588160371451
    egp_pa: 2470.3394002753926
    power_w: 7.777214524462127
    stuck: false
  - slip: 0.03670659614129889
    egp_pa: 2438.0607423470983
    power_w: 7.94741522728511
    stuck: false
  - slip: 0.035642130049723414
    egp_pa: 2410.6054581667063
    power_w: 8.113444558416369
    stuck: false
  - slip: 0.03479479747235985
    egp_pa: 2387.819996708106
    power_w: 8.283323695920588
    stuck: false
  - slip: 0.03398661027146018
    egp_pa: 2369.3800479423676
    power_w: 8.467464466744948
    stuck: false
  - slip: 0.033143711986922814
    egp_pa: 2355.108198425816
    power_w: 8.642434458695293
    stuck: false
  - slip: 0.03246396882528665
    egp_pa: 2344.8558271659895
    power_w: 8.82972967972893
    stuck: false
  - slip: 0.031798428584168766
    egp_pa: 2338.577505661979
    power_w: 9.01418203255459
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.06133673633496125
    egp_pa: 2523.712067080646
    power_w: 9.646011126544533
    stuck: false
  - slip: 0.06009891708306365
    egp_pa: 2485.32958399179
    power_w: 9.875100369173566
    stuck: false
  - slip: 0.058411537611469944
    egp_pa: 2452.226133635016
    power_w: 10.084476652488206
    stuck: false
  - slip: 0.05699999620119972
    egp_pa: 2424.142651363199
    power_w: 10.296660359582349
    stuck: false
  - slip: 0.05569927162678153
    egp_pa: 2400.7344993205625
    power_w: 10.527440696364575
    stuck: false
  - slip: 0.05474048092206585
    egp_pa: 2381.8281279562725
    power_w: 10.768960802674375
    stuck: false
  - slip: 0.05372728440628416
    egp_pa: 2367.138210706664
    power_w: 11.008146127568011
    stuck: false
  - slip: 0.05260379466528343
    egp_pa: 2356.4098959614576
    power_w: 11.255373041639057
    stuck: false
  - slip: 0.05148637103400653
    egp_pa: 2349.707840655318
    power_w: 11.487789192614771
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.02187238262488447
    egp_pa: 2483.658348250933
    power_w: 1.4613204595578515
    stuck: false
  - slip: 0.021055338519916783
    egp_pa: 2447.291257388861
    power_w: 1.4907858836982084
    stuck: false
  - slip: 0.02029915325639944
    egp_pa: 2416.0758072140734
    power_w: 1.5206283403741223
    stuck: false
  - slip: 0.01959733954578913
    egp_pa: 2389.659502547997
    power_w: 1.5508998152186322
    stuck: false
  - slip: 0.018944283789335752
    egp_pa: 2367.7542900253043
    power_w: 1.581653939527427
    stuck: false
  - slip: 0.018335106904931165
    egp_pa: 2350.128327170457
    power_w: 1.6129464714562496
    stuck: false
  - slip: 0.017765543501287135
    egp_pa: 2336.5996275362672
    power_w: 1.6448358035490185
    stuck: false
  - slip: 0.017231847070894195
    egp_pa: 2327.031242124372
    power_w: 1.6773835060321176
    stuck: false
  - slip: 0.01673071123643226
    egp_pa: 2321.327733820602
    power_w: 1.7106549182918094
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.1656098422059059
    egp_pa: 2479.9369933164367
    power_w: 9.060759694267107
    stuck: false
  - slip: 0.1633374532539714
    egp_pa: 2443.595061293733
    power_w: 9.454874998019374
    stuck: false
  - slip: 0.16104623149191757
    egp_pa: 2412.407663328858
    power_w: 9.846589911516574
    stuck: false
  - slip: 0.15880340189241174
    egp_pa: 2386.0203034650144
    power_w: 10.239501723237527
    stuck: false
  - slip: 0.15662240603892594
    egp_pa: 2364.1424004161863
    power_w: 10.633727931611327
    stuck: false
  - slip: 0.1544169824649774
    egp_pa: 2346.5458156935015
    power_w: 11.025441149324948
    stuck: false
  - slip: 0.1522977389613186
    egp_pa: 2333.044283503776
    power_w: 11.420825581051538
    stuck: false
  - slip: 0.15016452000232547
    egp_pa: 2323.5027577636224
    power_w: 11.813444164809919
    stuck: false
  - slip: 0.14808011998647172
    egp_pa: 2317.823954722067
    power_w: 12.207728043916713
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.32516522197466463
    egp_pa: 2465.0751381827818
    power_w: 16.188917596372445
    stuck: false
  - slip: 0.32212936067358694
    egp_pa: 2428.569973045398
    power_w: 16.951371558262196
    stuck: false
  - slip: 0.3190217535202236
    egp_pa: 2397.228710587277
    power_w: 17.71308605404453
    stuck: false
  - slip: 0.31588074921393644
    egp_pa: 2370.6938320142563
    power_w: 18.475383745765054
    stuck: false
  - slip: 0.31267796847839313
    egp_pa: 2348.676592211084
    power_w: 19.23713365337592
    stuck: false
  - slip: 0.3093903588860531
    egp_pa: 2330.944568401123
    power_w: 19.997234390002628
    stuck: false
  - slip: 0.30596778255052254
    egp_pa: 2317.3156040435597
    power_w: 20.751573633434184
    stuck: false
  - slip: 0.30279980232286036
    egp_pa: 2307.6156183527405
    power_w: 21.5147903806198
    stuck: false
  - slip: 0.2994890449112897
    egp_pa: 2301.785164886566
    power_w: 22.27370570199602
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009875459918173
    egp_pa: 2442.708499670891
    power_w: 22.59512134353715
    stuck: false
  - slip: 0.49876451817100814
    egp_pa: 2405.5926546981054
    power_w: 23.7388305918423
    stuck: false
  - slip: 0.4961484914082777
    egp_pa: 2373.7023296813854
    power_w: 24.877989734333198
    stuck: false
  - slip: 0.4930061855782976
    egp_pa: 2346.684777960104
    power_w: 26.009797202471884
    stuck: false
  - slip: 0.4898645653597666
    egp_pa: 2324.191935762907
    power_w: 27.146988014853214
    stuck: false
  - slip: 0.486389248957322
    egp_pa: 2306.0077165642733
    power_w: 28.27546468779397
    stuck: false
  - slip: 0.48282118586323874
    egp_pa: 2291.9295098718794
    power_w: 29.40551053386981
    stuck: false
  - slip: 0.47892068236013724
    egp_pa: 2281.8286185041075
    power_w: 30.531539301064278
    stuck: false
  - slip: 0.4751345361289154
    egp_pa: 2275.5610020407416
    power_w: 31.659940957806185
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6758464786183849
    egp_pa: 2423.803501710393
    power_w: 27.691567200393088
    stuck: true
  - slip: 0.6872688195930742
    egp_pa: 2381.945140434411
    power_w: 29.4100779288595
    stuck: true
  - slip: 0.6938641271769833
    egp_pa: 2346.265959245173
    power_w: 31.05556557926612
    stuck: true
  - slip: 0.6936214180277024
    egp_pa: 2318.021361961835
    power_w: 32.58543501644883
    stuck: true
  - slip: 0.6922705404315542
    egp_pa: 2294.483325647353
    power_w: 34.10611149196513
    stuck: true
  - slip: 0.6898792086225818
    egp_pa: 2275.3605876405045
    power_w: 35.6137806744372
    stuck: true
  - slip: 0.6871301675030134
    egp_pa: 2260.3843022250066
    power_w: 37.11644816042097
    stuck: true
  - slip: 0.6839904806128199
    egp_pa: 2249.403302761668
    power_w: 38.61674147932384
    stuck: true
  - slip: 0.6803971445166591
    egp_pa: 2242.3159642399955
    power_w: 40.111838443890676
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6691600900741714
    egp_pa: 2498.2391367315154
    power_w: 28.64108425974384
    stuck: true
  - slip: 0.6796986846364207
    egp_pa: 2461.1552030276484
    power_w: 30.407191166864113
    stuck: true
  - slip: 0.6891922104960025
    egp_pa: 2433.0152455915922
    power_w: 32.19031763590218
    stuck: true
  - slip: 0.6988508074482174
    egp_pa: 2404.386160549887
    power_w: 33.993116662250536
    stuck: true
  - slip: 0.7079648362698726
    egp_pa: 2380.0904681613774
    power_w: 35.84450763240324
    stuck: true
  - slip: 0.7154142606907398
    egp_pa: 2364.697561658891
    power_w: 37.64757515258257
    stuck: true
  - slip: 0.7245754509968855
    egp_pa: 2347.789337257153
    power_w: 39.604447514357
    stuck: true
  - slip: 0.7317434100771841
    egp_pa: 2331.810826230108
    power_w: 41.46758580038236
    stuck: true
  - slip: 0.7375600703544455
    egp_pa: 2337.448073812036
    power_w: 43.30577313941611
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6079136603449763
    egp_pa: 2929.545926740483
    power_w: 30.016595745401002
    stuck: true
  - slip: 0.6126127996818497
    egp_pa: 2928.7992036747964
    power_w: 31.91670866072305
    stuck: true
  - slip: 0.6184177661299831
    egp_pa: 2927.669692690726
    power_w: 33.83625045749058
    stuck: true
  - slip: 0.6236317028763937
    egp_pa: 2929.342425650358
    power_w: 35.691649698522646
    stuck: true
  - slip: 0.6269020483435221
    egp_pa: 2946.6564922359125
    power_w: 37.67209184836632
    stuck: true
  - slip: 0.6331359161155041
    egp_pa: 2942.172400593123
    power_w: 39.51079960392261
    stuck: true
  - slip: 0.636176200413697
    egp_pa: 2956.25171568372
    power_w: 41.43772259744808
    stuck: true
  - slip: 0.637015221845294
    egp_pa: 2999.216292648538
    power_w: 43.492625856959236
    stuck: true
  - slip: 0.6464054702165879
    egp_pa: 2984.660732649279
    power_w: 45.30957286029941
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028744409627285583
    egp_pa: 2486.352374392723
    power_w: 1.751450459836462
    stuck: false
  - slip: 0.0277097710281895
    egp_pa: 2449.852030055173
    power_w: 1.788816890611844
    stuck: false
  - slip: 0.026695171791065352
    egp_pa: 2418.518269437263
    power_w: 1.8212062331692054
    stuck: false
  - slip: 0.025725255673906364
    egp_pa: 2391.9952417438512
    power_w: 1.8529803274814416
    stuck: false
  - slip: 0.024882000188676808
    egp_pa: 2369.9943429972204
    power_w: 1.8879660471347264
    stuck: false
  - slip: 0.02420960862034804
    egp_pa: 2352.2832725739236
    power_w: 1.932044743013351
    stuck: false
  - slip: 0.02342620595014058
    egp_pa: 2338.6780999496555
    power_w: 1.9652561362825274
    stuck: false
  - slip: 0.022766812724917557
    egp_pa: 2329.0402725725753
    power_w: 2.0064795241860147
    stuck: false
  - slip: 0.022130410390423325
    egp_pa: 2323.273185758438
    power_w: 2.045436558129622
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.04916292217195645
    egp_pa: 2494.0549036094535
    power_w: 2.685473778493682
    stuck: false
  - slip: 0.04724455378258426
    egp_pa: 2457.1806022951414
    power_w: 2.7267352494775214
    stuck: false
  - slip: 0.04559425391075381
    egp_pa: 2425.5226303068075
    power_w: 2.772790819906197
    stuck: false
  - slip: 0.043917910639937656
    egp_pa: 2398.677864259015
    power_w: 2.8188160839775
    stuck: false
  - slip: 0.04267348803489166
    egp_pa: 2376.4294922832737
    power_w: 2.8738091950262534
    stuck: false
  - slip: 0.04137253008762292
    egp_pa: 2358.46375598336
    power_w: 2.9276391576325613
    stuck: false
  - slip: 0.0400816505383319
    egp_pa: 2344.6495680677262
    power_w: 2.974839782451709
    stuck: false
  - slip: 0.03904722382224959
    egp_pa: 2334.8228425776997
    power_w: 3.03117450468495
    stuck: false
  - slip: 0.038093154932884545
    egp_pa: 2328.894278390524
    power_w: 3.0967894061321846
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08626170691633384
    egp_pa: 2506.5990736457316
    power_w: 4.383274441385646
    stuck: false
  - slip: 0.0829468024399158
    egp_pa: 2469.116300705282
    power_w: 4.4446843092267185
    stuck: false
  - slip: 0.07970154350239246
    egp_pa: 2436.9796282247867
    power_w: 4.491278125096137
    stuck: false
  - slip: 0.07681106919107343
    egp_pa: 2409.6726127115744
    power_w: 4.556465964077153
    stuck: false
  - slip: 0.07435720345790713
    egp_pa: 2387.1042978308965
    power_w: 4.62458248912995
    stuck: false
  - slip: 0.07205585686706462
    egp_pa: 2368.800847022016
    power_w: 4.7013033074084
    stuck: false
  - slip: 0.06974009913927358
    egp_pa: 2354.703049799739
    power_w: 4.764982141531763
    stuck: false
  - slip: 0.0676971808146235
    egp_pa: 2344.5100633820534
    power_w: 4.8477023054591175
    stuck: false
  - slip: 0.06587864954424522
    egp_pa: 2338.402998721517
    power_w: 4.925211998787893
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.14981144301031904
    egp_pa: 2545.295145047442
    power_w: 7.11211257178652
    stuck: false
  - slip: 0.14333535276273915
    egp_pa: 2507.264727166104
    power_w: 7.179028059015733
    stuck: false
  - slip: 0.13679613890951092
    egp_pa: 2476.292095838891
    power_w: 7.2157894099973365
    stuck: false
  - slip: 0.1316048402093137
    egp_pa: 2450.8071305021103
    power_w: 7.284781864018553
    stuck: false
  - slip: 0.12760229426033587
    egp_pa: 2430.288413523145
    power_w: 7.39180410729774
    stuck: false
  - slip: 0.12270232842072622
    egp_pa: 2409.9551172009883
    power_w: 7.466327542251621
    stuck: false
  - slip: 0.11830688430692966
    egp_pa: 2398.4978677984027
    power_w: 7.534577392785802
    stuck: false
  - slip: 0.11536257500616487
    egp_pa: 2389.516230798735
    power_w: 7.65357321301236
    stuck: false
  - slip: 0.11250684418321388
    egp_pa: 2383.9945960475743
    power_w: 7.763461225577688
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808015291
    egp_pa: 2483.6583461594664
    power_w: 0.7724765206112816
    stuck: false
  - slip: 0.008050176565041482
    egp_pa: 2447.291255659575
    power_w: 0.7879172817412498
    stuck: false
  - slip: 0.007775648235642039
    egp_pa: 2416.0758058194247
    power_w: 0.8035895103964679
    stuck: false
  - slip: 0.007522117721025029
    egp_pa: 2389.6595016602637
    power_w: 0.8195210838134013
    stuck: false
  - slip: 0.007287460565495232
    egp_pa: 2367.7542894266094
    power_w: 0.8357406954894205
    stuck: false
  - slip: 0.007069835553887019
    egp_pa: 2350.1283268462107
    power_w: 0.852278106381848
    stuck: false
  - slip: 0.006867639872455451
    egp_pa: 2336.599627474092
    power_w: 0.8691644044531264
    stuck: false
  - slip: 0.006679472582970965
    egp_pa: 2327.0312423144132
    power_w: 0.8864322798400408
    stuck: false
  - slip: 0.006504104592196543
    egp_pa: 2321.327734256048
    power_w: 0.904116311874894
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11909129966830538
    egp_pa: 2479.9194870234833
    power_w: 8.42589145376726
    stuck: false
  - slip: 0.11780144250402554
    egp_pa: 2443.5871160604065
    power_w: 8.803095942164397
    stuck: false
  - slip: 0.11656625409341204
    egp_pa: 2412.404202407503
    power_w: 9.182017096734969
    stuck: false
  - slip: 0.11535057404682854
    egp_pa: 2386.021155647256
    power_w: 9.561880073091514
    stuck: false
  - slip: 0.11411106380124396
    egp_pa: 2364.1524324467346
    power_w: 9.939128121950803
    stuck: false
  - slip: 0.11295117590323532
    egp_pa: 2346.5560486240793
    power_w: 10.318901676159168
    stuck: false
  - slip: 0.1117279748095487
    egp_pa: 2333.064546992529
    power_w: 10.694602982960111
    stuck: false
  - slip: 0.11058735280350561
    egp_pa: 2323.5257160120914
    power_w: 11.073870115301476
    stuck: false
  - slip: 0.10946338312553504
    egp_pa: 2317.8507330433677
    power_w: 11.452695489607041
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.25346758859812274
    egp_pa: 2464.5624623105878
    power_w: 15.687162413087709
    stuck: false
  - slip: 0.25173552666464966
    egp_pa: 2428.120646980125
    power_w: 16.43044157296994
    stuck: false
  - slip: 0.24997245625346362
    egp_pa: 2396.8408734064105
    power_w: 17.174536057467662
    stuck: false
  - slip: 0.24812777159401345
    egp_pa: 2370.365064875298
    power_w: 17.912027087986495
    stuck: false
  - slip: 0.24638982118897176
    egp_pa: 2348.389044311835
    power_w: 18.655100949708448
    stuck: false
  - slip: 0.24458885623496487
    egp_pa: 2330.696958853662
    power_w: 19.395379178830037
    stuck: false
  - slip: 0.24284931558653122
    egp_pa: 2317.0858547878966
    power_w: 20.13627622141555
    stuck: false
  - slip: 0.24102190590528852
    egp_pa: 2307.439202594593
    power_w: 20.872305029880522
    stuck: false
  - slip: 0.23923042290714316
    egp_pa: 2301.645407007144
    power_w: 21.607551579654643
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.4241789822664159
    egp_pa: 2440.3706189952018
    power_w: 22.346228876842396
    stuck: false
  - slip: 0.42329382692806766
    egp_pa: 2403.5037337737544
    power_w: 23.45460108054653
    stuck: false
  - slip: 0.42200550519828917
    egp_pa: 2371.8586304263968
    power_w: 24.555067768769167
    stuck: false
  - slip: 0.42094368632521845
    egp_pa: 2344.9911472697813
    power_w: 25.6635519270982
    stuck: false
  - slip: 0.4194564369196662
    egp_pa: 2322.690809280617
    power_w: 26.758730950502887
    stuck: false
  - slip: 0.4178509794924638
    egp_pa: 2304.681394303352
    power_w: 27.85473485730797
    stuck: false
  - slip: 0.4163935035658028
    egp_pa: 2290.7338213405696
    power_w: 28.952957297727703
    stuck: false
  - slip: 0.41477110893443503
    egp_pa: 2280.7557253004447
    power_w: 30.04911771675404
    stuck: false
  - slip: 0.4135056790587368
    egp_pa: 2274.577385134783
    power_w: 31.149365389148205
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6632347333377747
    egp_pa: 2411.189733252636
    power_w: 28.128971394188405
    stuck: true
  - slip: 0.6662799688208038
    egp_pa: 2373.485667033555
    power_w: 29.589135446667264
    stuck: true
  - slip: 0.6692234797021327
    egp_pa: 2340.9886620158236
    power_w: 31.052470093358956
    stuck: true
  - slip: 0.6710285192670513
    egp_pa: 2313.7730595398184
    power_w: 32.502776939629896
    stuck: true
  - slip: 0.6724403749635052
    egp_pa: 2290.35781512518
    power_w: 33.94854590131188
    stuck: true
  - slip: 0.674754363268716
    egp_pa: 2273.269213948414
    power_w: 35.402725859044644
    stuck: true
  - slip: 0.6757072185097511
    egp_pa: 2258.2770820295245
    power_w: 36.8402826377327
    stuck: true
  - slip: 0.6773005103154158
    egp_pa: 2248.452628373416
    power_w: 38.28096000676925
    stuck: true
  - slip: 0.6784311421735859
    egp_pa: 2241.651346991607
    power_w: 39.71057831983639
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6683488994226993
    egp_pa: 2498.1358917530056
    power_w: 28.92158930438569
    stuck: true
  - slip: 0.6796992333501053
    egp_pa: 2459.0186897425156
    power_w: 30.531272231343202
    stuck: true
  - slip: 0.6900853834412558
    egp_pa: 2427.461591153061
    power_w: 32.12636987620074
    stuck: true
  - slip: 0.6987374349578137
    egp_pa: 2410.428663262361
    power_w: 33.72711609565638
    stuck: true
  - slip: 0.7067140478629214
    egp_pa: 2398.2069801858765
    power_w: 35.28266580724211
    stuck: true
  - slip: 0.7151278817767358
    egp_pa: 2380.887537121556
    power_w: 36.85461669673412
    stuck: true
  - slip: 0.7218186841793527
    egp_pa: 2373.450156073191
    power_w: 38.39280512316585
    stuck: true
  - slip: 0.7294903245230279
    egp_pa: 2366.150887971214
    power_w: 39.95591940121825
    stuck: true
  - slip: 0.7353914912801582
    egp_pa: 2370.0842768500847
    power_w: 41.498717731880845
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.592718950522746
    egp_pa: 3016.8500335997683
    power_w: 29.24460595382236
    stuck: true
  - slip: 0.598695057888953
    egp_pa: 3008.232724374838
    power_w: 30.836835897184095
    stuck: true
  - slip: 0.605249174932422
    egp_pa: 2999.263257637148
    power_w: 32.33021080926987
    stuck: true
  - slip: 0.6115593445368618
    egp_pa: 2987.5827847688884
    power_w: 33.86557551022223
    stuck: true
  - slip: 0.6161657876966803
    egp_pa: 2988.564210713732
    power_w: 35.37185794061154
    stuck: true
  - slip: 0.6232042878107119
    egp_pa: 2984.4493339412156
    power_w: 36.87361718069961
    stuck: true
  - slip: 0.6279270002778695
    egp_pa: 2993.549084045399
    power_w: 38.469708406209186
    stuck: true
  - slip: 0.6313956455421105
    egp_pa: 3007.7851363954956
    power_w: 39.917623877282615
    stuck: true
  - slip: 0.6355514200177746
    egp_pa: 3017.875392654658
    power_w: 41.39798987488267
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.01332144514429087
    egp_pa: 2486.3787204501177
    power_w: 1.0389890155886876
    stuck: false
  - slip: 0.012926423354192784
    egp_pa: 2449.8790588954757
    power_w: 1.062565196573305
    stuck: false
  - slip: 0.012495480566432389
    egp_pa: 2418.5455123235283
    power_w: 1.0819690363079206
    stuck: false
  - slip: 0.012126599014227081
    egp_pa: 2392.0190227980524
    power_w: 1.1050997025783924
    stuck: false
  - slip: 0.011785034526659632
    egp_pa: 2370.0156892997925
    power_w: 1.1287662042858728
    stuck: false
  - slip: 0.011531078528546533
    egp_pa: 2352.3032263608543
    power_w: 1.1566140511576226
    stuck: false
  - slip: 0.011196783708375855
    egp_pa: 2338.694752053549
    power_w: 1.1769664348388547
    stuck: false
  - slip: 0.010899886573386836
    egp_pa: 2329.0537629338996
    power_w: 1.198777808743349
    stuck: false
  - slip: 0.010693749778436873
    egp_pa: 2323.2882918780624
    power_w: 1.227082537735073
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028168215336419434
    egp_pa: 2493.955893074111
    power_w: 1.8776826045403368
    stuck: false
  - slip: 0.027190674047519108
    egp_pa: 2457.0650500637735
    power_w: 1.9165135444764172
    stuck: false
  - slip: 0.026504353552172427
    egp_pa: 2425.407521721975
    power_w: 1.9569316689989926
    stuck: false
  - slip: 0.025767531410969328
    egp_pa: 2398.585782771732
    power_w: 2.000975887094434
    stuck: false
  - slip: 0.02509171362674183
    egp_pa: 2376.3134526894128
    power_w: 2.035741696068731
    stuck: false
  - slip: 0.02451028934823296
    egp_pa: 2358.353176824356
    power_w: 2.089411141853471
    stuck: false
  - slip: 0.023818619479481603
    egp_pa: 2344.52318514668
    power_w: 2.122432496635632
    stuck: false
  - slip: 0.023434288852789028
    egp_pa: 2334.7048476531177
    power_w: 2.174605063414697
    stuck: false
  - slip: 0.022889858780920338
    egp_pa: 2328.7557558115077
    power_w: 2.2190987256839625
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05514989125454561
    egp_pa: 2507.8864101626027
    power_w: 3.38214525812367
    stuck: false
  - slip: 0.05320190763974933
    egp_pa: 2472.1633018943317
    power_w: 3.444950795397208
    stuck: false
  - slip: 0.05157721387793607
    egp_pa: 2441.615162847307
    power_w: 3.50727552837607
    stuck: false
  - slip: 0.050201105096953656
    egp_pa: 2414.7470582315486
    power_w: 3.5815826448472436
    stuck: false
  - slip: 0.049129859102760944
    egp_pa: 2393.7226858630333
    power_w: 3.65380366593701
    stuck: false
  - slip: 0.04739174252031714
    egp_pa: 2375.463562510178
    power_w: 3.7167044546874735
    stuck: false
  - slip: 0.04697538684128907
    egp_pa: 2363.346782529123
    power_w: 3.806399554787839
    stuck: false
  - slip: 0.04545201908775768
    egp_pa: 2353.4618686657027
    power_w: 3.873045180032836
    stuck: false
  - slip: 0.04480853272594273
    egp_pa: 2348.6424198757145
    power_w: 3.962988779906874
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10095017474464114
    egp_pa: 2558.1193153516365
    power_w: 5.740178685143403
    stuck: false
  - slip: 0.09784497165283357
    egp_pa: 2522.6776688341874
    power_w: 5.826594900559259
    stuck: false
  - slip: 0.09449527016506554
    egp_pa: 2489.9371886203253
    power_w: 5.924271331887805
    stuck: false
  - slip: 0.09161121054684601
    egp_pa: 2463.540584123125
    power_w: 6.011320582356796
    stuck: false
  - slip: 0.08912737413599738
    egp_pa: 2441.4733117787828
    power_w: 6.1156620283120855
    stuck: false
  - slip: 0.08695074287899833
    egp_pa: 2423.592889072225
    power_w: 6.216491246616899
    stuck: false
  - slip: 0.08516749036971683
    egp_pa: 2410.2808399929886
    power_w: 6.343078003575511
    stuck: false
  - slip: 0.08308366455184135
    egp_pa: 2402.2298729960444
    power_w: 6.442498668941878
    stuck: false
  - slip: 0.08176574488676062
    egp_pa: 2397.6294334502245
    power_w: 6.578477873948006
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.0038814268483503486
    egp_pa: 2483.6583245601596
    power_w: 2.5863392206761295
    stuck: false
  - slip: 0.00397763855645386
    egp_pa: 2447.2912359303346
    power_w: 2.6118386636540016
    stuck: false
  - slip: 0.004062436441462476
    egp_pa: 2416.075787559886
    power_w: 2.63678369618767
    stuck: false
  - slip: 0.004137690835868561
    egp_pa: 2389.6594847772208
    power_w: 2.6611999440581826
    stuck: false
  - slip: 0.004204952785472834
    egp_pa: 2367.7542737199824
    power_w: 2.685111510991728
    stuck: false
  - slip: 0.0042655165007183795
    egp_pa: 2350.128311809133
    power_w: 2.7085410492808357
    stuck: false
  - slip: 0.0043204650598123754
    egp_pa: 2336.5996132756454
    power_w: 2.7315098409970604
    stuck: false
  - slip: 0.00437071470558791
    egp_pa: 2327.031228859308
    power_w: 2.7540378764899187
    stuck: false
  - slip: 0.004417042308877726
    egp_pa: 2321.3277213811652
    power_w: 2.776143939009949
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05635166713095683
    egp_pa: 2479.9557770927463
    power_w: 10.443094834873381
    stuck: false
  - slip: 0.056505844768229875
    egp_pa: 2443.6271786307966
    power_w: 10.829937618258096
    stuck: false
  - slip: 0.05670223646693139
    egp_pa: 2412.443789357445
    power_w: 11.21989585679511
    stuck: false
  - slip: 0.05686400010319823
    egp_pa: 2386.0645638410197
    power_w: 11.606700472145329
    stuck: false
  - slip: 0.05705493158818412
    egp_pa: 2364.192106271598
    power_w: 11.99492942237769
    stuck: false
  - slip: 0.05722353781340148
    egp_pa: 2346.600897242026
    power_w: 12.37954593116761
    stuck: false
  - slip: 0.0573851835336976
    egp_pa: 2333.107250668334
    power_w: 12.762685570503018
    stuck: false
  - slip: 0.057579273754325144
    egp_pa: 2323.569975964275
    power_w: 13.14785432079735
    stuck: false
  - slip: 0.05777009681227943
    egp_pa: 2317.896960343279
    power_w: 13.53020394672285
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.11757034565775366
    egp_pa: 2464.224113838433
    power_w: 18.061914178441757
    stuck: false
  - slip: 0.1181208105287581
    egp_pa: 2427.831550951865
    power_w: 18.812115122427368
    stuck: false
  - slip: 0.11865813859987269
    egp_pa: 2396.59473556748
    power_w: 19.560770415833026
    stuck: false
  - slip: 0.11917399527505175
    egp_pa: 2370.1604588374166
    power_w: 20.306868269125637
    stuck: false
  - slip: 0.11974605453613674
    egp_pa: 2348.2204370330787
    power_w: 21.055518806036645
    stuck: false
  - slip: 0.12032353043808706
    egp_pa: 2330.5569727476045
    power_w: 21.799259876780503
    stuck: false
  - slip: 0.12088629813149483
    egp_pa: 2316.9852746716174
    power_w: 22.542751969460692
    stuck: false
  - slip: 0.12154870917136691
    egp_pa: 2307.3451726471576
    power_w: 23.288599490346975
    stuck: false
  - slip: 0.12214512965664022
    egp_pa: 2301.5779800499613
    power_w: 24.025704299957628
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19133176815594763
    egp_pa: 2438.0646006330726
    power_w: 25.337303635458255
    stuck: false
  - slip: 0.19276378228497384
    egp_pa: 2401.4449748438346
    power_w: 26.446537860039236
    stuck: false
  - slip: 0.1941429952284575
    egp_pa: 2370.0063065035342
    power_w: 27.548035855451424
    stuck: false
  - slip: 0.19551918200054175
    egp_pa: 2343.3686354504375
    power_w: 28.645343473804246
    stuck: false
  - slip: 0.1969972955388727
    egp_pa: 2321.2133708837678
    power_w: 29.747862323013482
    stuck: false
  - slip: 0.19841598511213013
    egp_pa: 2303.3434926255504
    power_w: 30.84421988745583
    stuck: false
  - slip: 0.19990159839838176
    egp_pa: 2289.549889584061
    power_w: 31.936129021974164
    stuck: false
  - slip: 0.20161636702691954
    egp_pa: 2279.645378947379
    power_w: 33.03668660185188
    stuck: false
  - slip: 0.20324080067461367
    egp_pa: 2273.6075483960453
    power_w: 34.12750673760005
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.28262041373517643
    egp_pa: 2403.4405894959714
    power_w: 32.169575353169854
    stuck: false
  - slip: 0.2855989545497885
    egp_pa: 2366.370710754896
    power_w: 33.62020111057295
    stuck: false
  - slip: 0.28853919732427563
    egp_pa: 2334.5064153804014
    power_w: 35.06597661830885
    stuck: false
  - slip: 0.29145256822407484
    egp_pa: 2307.4680652186553
    power_w: 36.50771367497724
    stuck: false
  - slip: 0.29430775418003535
    egp_pa: 2284.9622999653648
    power_w: 37.94301123108572
    stuck: false
  - slip: 0.2976290395106
    egp_pa: 2266.626199804301
    power_w: 39.3888247745992
    stuck: false
  - slip: 0.3005522308466337
    egp_pa: 2252.481182354684
    power_w: 40.810490599959806
    stuck: false
  - slip: 0.30388294162493507
    egp_pa: 2242.1590063118365
    power_w: 42.249585371402425
    stuck: false
  - slip: 0.30736337271716957
    egp_pa: 2235.640220294598
    power_w: 43.68477108047838
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.40095384221395397
    egp_pa: 2362.5702573389744
    power_w: 38.462738770384014
    stuck: false
  - slip: 0.40628475720790447
    egp_pa: 2324.7772094620937
    power_w: 40.23961767141334
    stuck: false
  - slip: 0.41158816261877257
    egp_pa: 2292.23825839954
    power_w: 42.01154115123042
    stuck: false
  - slip: 0.41648378038234607
    egp_pa: 2264.623079088016
    power_w: 43.76966696913066
    stuck: false
  - slip: 0.42216385614640267
    egp_pa: 2241.37895154615
    power_w: 45.54696852348715
    stuck: false
  - slip: 0.42772583445722884
    egp_pa: 2222.470811732209
    power_w: 47.3085397647396
    stuck: false
  - slip: 0.43307739536714823
    egp_pa: 2207.6794284665684
    power_w: 49.06255069579356
    stuck: false
  - slip: 0.43868278170332725
    egp_pa: 2196.7983221826034
    power_w: 50.809534984661205
    stuck: false
  - slip: 0.44495575829357015
    egp_pa: 2189.585669895241
    power_w: 52.573333954419034
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826577857902171
    egp_pa: 2317.90214572987
    power_w: 44.134234303359804
    stuck: false
  - slip: 0.5928181271431923
    egp_pa: 2278.9944335170385
    power_w: 46.23085103616184
    stuck: false
  - slip: 0.6023334462027827
    egp_pa: 2245.5892333647344
    power_w: 48.29881552442705
    stuck: false
  - slip: 0.6129002647440044
    egp_pa: 2216.948746268878
    power_w: 50.37962929466844
    stuck: false
  - slip: 0.6238667561854515
    egp_pa: 2192.9274749443343
    power_w: 52.44334332621389
    stuck: false
  - slip: 0.6364539413866933
    egp_pa: 2173.077915129932
    power_w: 54.52636837027063
    stuck: false
  - slip: 0.5842383346911341
    egp_pa: 2620.085174848691
    power_w: 56.69682838894947
    stuck: true
  - slip: 0.5764553141084205
    egp_pa: 2651.2831192070435
    power_w: 58.75366116618977
    stuck: true
  - slip: 0.5734249085094306
    egp_pa: 2676.3475342511097
    power_w: 60.81953036369522
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.0073652933623922666
    egp_pa: 2486.8034863072803
    power_w: 2.867116323566831
    stuck: false
  - slip: 0.007415468541283744
    egp_pa: 2450.274077834379
    power_w: 2.903249681163018
    stuck: false
  - slip: 0.0074358562125420025
    egp_pa: 2418.911818265047
    power_w: 2.935381295430994
    stuck: false
  - slip: 0.0074207008630925555
    egp_pa: 2392.3606000719765
    power_w: 2.961900315757101
    stuck: false
  - slip: 0.0074434934213849545
    egp_pa: 2370.3340524031796
    power_w: 2.9967482146369155
    stuck: false
  - slip: 0.007480328633587279
    egp_pa: 2352.6007888209506
    power_w: 3.0307715610021266
    stuck: false
  - slip: 0.0074767978242381225
    egp_pa: 2338.9703874644874
    power_w: 3.0585064727701456
    stuck: false
  - slip: 0.007498699459121468
    egp_pa: 2329.316527116124
    power_w: 3.088633046523803
    stuck: false
  - slip: 0.00752418177599064
    egp_pa: 2323.533680479677
    power_w: 3.1198043925340615
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.016568153625651148
    egp_pa: 2495.210543813317
    power_w: 3.6890407133415897
    stuck: false
  - slip: 0.016413601306193078
    egp_pa: 2458.2136577602896
    power_w: 3.7456968791027316
    stuck: false
  - slip: 0.016339896277778543
    egp_pa: 2426.4647962941235
    power_w: 3.7995547900844513
    stuck: false
  - slip: 0.01619971224045576
    egp_pa: 2399.5358677987565
    power_w: 3.85255655969967
    stuck: false
  - slip: 0.016167019903103878
    egp_pa: 2377.201233751513
    power_w: 3.908046485407624
    stuck: false
  - slip: 0.016067229310631054
    egp_pa: 2359.1634797527795
    power_w: 3.964957231026351
    stuck: false
  - slip: 0.016010671929964266
    egp_pa: 2345.270645279065
    power_w: 4.0208969465178805
    stuck: false
  - slip: 0.01593807297747232
    egp_pa: 2335.364045091566
    power_w: 4.08050635991895
    stuck: false
  - slip: 0.01590749036041352
    egp_pa: 2329.3777085814727
    power_w: 4.131236389151206
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.031470364088914425
    egp_pa: 2507.5649884469103
    power_w: 5.056674458605214
    stuck: false
  - slip: 0.03122206954338813
    egp_pa: 2469.9281152420253
    power_w: 5.144389085013097
    stuck: false
  - slip: 0.030845511729837558
    egp_pa: 2437.5596410268736
    power_w: 5.2355793041505105
    stuck: false
  - slip: 0.030723033039945353
    egp_pa: 2410.1242238609298
    power_w: 5.334578990740971
    stuck: false
  - slip: 0.03055401479792703
    egp_pa: 2387.3058508929025
    power_w: 5.427547153488696
    stuck: false
  - slip: 0.030308953080026162
    egp_pa: 2368.8424964056126
    power_w: 5.5303167037275305
    stuck: false
  - slip: 0.030216035980847284
    egp_pa: 2354.570244883169
    power_w: 5.617718414566378
    stuck: false
  - slip: 0.03016469912698712
    egp_pa: 2344.3394510646995
    power_w: 5.7291970242632795
    stuck: false
  - slip: 0.029929250539726487
    egp_pa: 2338.0025583918355
    power_w: 5.821647391054772
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05307686236228362
    egp_pa: 2522.9131659267214
    power_w: 6.994896003080197
    stuck: false
  - slip: 0.052747252475035034
    egp_pa: 2484.4547768935545
    power_w: 7.141711105372828
    stuck: false
  - slip: 0.052039098418596
    egp_pa: 2451.33647156243
    power_w: 7.288014113711353
    stuck: false
  - slip: 0.0515504287816951
    egp_pa: 2423.349033807014
    power_w: 7.427959835871411
    stuck: false
  - slip: 0.05109256371296816
    egp_pa: 2400.031933082896
    power_w: 7.564260140773986
    stuck: false
  - slip: 0.051015876556626975
    egp_pa: 2381.3145591124576
    power_w: 7.728431104763916
    stuck: false
  - slip: 0.05060653275084968
    egp_pa: 2366.4403034754946
    power_w: 7.892357006031166
    stuck: false
  - slip: 0.05053611359686997
    egp_pa: 2356.2030687456095
    power_w: 8.043931387649
    stuck: false
  - slip: 0.050551630572966334
    egp_pa: 2349.6545936046705
    power_w: 8.204112546021019
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
