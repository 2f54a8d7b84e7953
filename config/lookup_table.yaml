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
  - slip: 0.009370133756332997
    egp_pa: 2483.65828490205
    power_w: 5.044227469133562
    stuck: false
  - slip: 0.008969484849718141
    egp_pa: 2447.2911950455727
    power_w: 5.140002477118345
    stuck: false
  - slip: 0.008592394936438949
    egp_pa: 2416.075745520725
    power_w: 5.236591623051555
    stuck: false
  - slip: 0.008236135012525098
    egp_pa: 2389.659441385556
    power_w: 5.334126326814802
    stuck: false
  - slip: 0.007898297722259114
    egp_pa: 2367.754228911762
    power_w: 5.432743162835029
    stuck: false
  - slip: 0.007576741712912667
    egp_pa: 2350.1282658466507
    power_w: 5.532584744347657
    stuck: false
  - slip: 0.0072695454793663
    egp_pa: 2336.599565876282
    power_w: 5.633800739112073
    stuck: false
  - slip: 0.0069749699877283584
    egp_pa: 2327.0311797858326
    power_w: 5.736549023845109
    stuck: false
  - slip: 0.0066914247228684115
    egp_pa: 2321.327670578309
    power_w: 5.840996996957147
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.0652849726704907
    egp_pa: 2479.93924908392
    power_w: 12.96661116596862
    stuck: false
  - slip: 0.06425829393659084
    egp_pa: 2443.604341695575
    power_w: 13.430585945354181
    stuck: false
  - slip: 0.06326454629235255
    egp_pa: 2412.4226977317935
    power_w: 13.895010364110558
    stuck: false
  - slip: 0.06229651270936393
    egp_pa: 2386.041851861368
    power_w: 14.35964835157624
    stuck: false
  - slip: 0.06136853889447232
    egp_pa: 2364.17071561963
    power_w: 14.825694647454792
    stuck: false
  - slip: 0.0604468435305083
    egp_pa: 2346.5807055764367
    power_w: 15.290687202192322
    stuck: false
  - slip: 0.059591908401346094
    egp_pa: 2333.0819793478977
    power_w: 15.760140239160904
    stuck: false
  - slip: 0.05873367592670512
    egp_pa: 2323.545671917979
    power_w: 16.228351915867247
    stuck: false
  - slip: 0.05790485626790762
    egp_pa: 2317.871560114557
    power_w: 16.698563286868865
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.13027111086210694
    egp_pa: 2464.235896173217
    power_w: 20.63199683090961
    stuck: false
  - slip: 0.1287884536277636
    egp_pa: 2427.8302090399825
    power_w: 21.46332172275609
    stuck: false
  - slip: 0.12732299233192348
    egp_pa: 2396.5863989256077
    power_w: 22.293523836226182
    stuck: false
  - slip: 0.12590472834957658
    egp_pa: 2370.1381490220347
    power_w: 23.124766697363295
    stuck: false
  - slip: 0.12455977013395925
    egp_pa: 2348.1904059348785
    power_w: 23.958312831003084
    stuck: false
  - slip: 0.12320468919437093
    egp_pa: 2330.525695275106
    power_w: 24.788610866898928
    stuck: false
  - slip: 0.12197197982003878
    egp_pa: 2316.9328721495317
    power_w: 25.62563421432648
    stuck: false
  - slip: 0.12071173399494699
    egp_pa: 2307.303701225602
    power_w: 26.458626884724474
    stuck: false
  - slip: 0.11950417967626598
    egp_pa: 2301.5213142456378
    power_w: 27.29397288860194
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.20826985076391324
    egp_pa: 2438.123873347684
    power_w: 27.939175582342052
    stuck: false
  - slip: 0.2065951133437172
    egp_pa: 2401.491088668291
    power_w: 29.130469127502362
    stuck: false
  - slip: 0.2049915603097606
    egp_pa: 2370.016531095527
    power_w: 30.324665589091165
    stuck: false
  - slip: 0.2035200191410871
    egp_pa: 2343.3288906824496
    power_w: 31.518680683567503
    stuck: false
  - slip: 0.20193843618492588
    egp_pa: 2321.1849740186876
    power_w: 32.70765290324803
    stuck: false
  - slip: 0.20062992967152818
    egp_pa: 2303.251143331154
    power_w: 33.90720179507169
    stuck: false
  - slip: 0.19925053678942764
    egp_pa: 2289.4372507327184
    power_w: 35.098759646480914
    stuck: false
  - slip: 0.19798181631745956
    egp_pa: 2279.5425000684945
    power_w: 36.293719330987194
    stuck: false
  - slip: 0.19668014324497632
    egp_pa: 2273.4985391764326
    power_w: 37.48506538155981
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.30459228413716877
    egp_pa: 2403.6344110485575
    power_w: 34.780045599711954
    stuck: false
  - slip: 0.30316366097673764
    egp_pa: 2366.519698325721
    power_w: 36.32577909319266
    stuck: false
  - slip: 0.30205550161712624
    egp_pa: 2334.5391292637546
    power_w: 37.87753424948703
    stuck: false
  - slip: 0.3009977594566084
    egp_pa: 2307.384374797749
    power_w: 39.428695712836145
    stuck: false
  - slip: 0.29994570547287025
    egp_pa: 2284.772624059942
    power_w: 40.974149118080405
    stuck: false
  - slip: 0.2988784108561337
    egp_pa: 2266.443546985143
    power_w: 42.518497086649205
    stuck: false
  - slip: 0.2979957813336646
    egp_pa: 2252.1790633864
    power_w: 44.06299153792524
    stuck: false
  - slip: 0.2972715379047386
    egp_pa: 2241.8141530308662
    power_w: 45.61312975697753
    stuck: false
  - slip: 0.2964965062287699
    egp_pa: 2235.3068724731284
    power_w: 47.15380714442118
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.4304125144618148
    egp_pa: 2363.0734451484095
    power_w: 41.07676452736096
    stuck: false
  - slip: 0.4303798905066433
    egp_pa: 2324.9969093425043
    power_w: 42.979739733232364
    stuck: false
  - slip: 0.43011202788207564
    egp_pa: 2292.2421872914206
    power_w: 44.87434163645343
    stuck: false
  - slip: 0.4298798029693965
    egp_pa: 2264.3752763254333
    power_w: 46.766146645919044
    stuck: false
  - slip: 0.4297699773705505
    egp_pa: 2241.037276716442
    power_w: 48.65770383382505
    stuck: false
  - slip: 0.42966328398930337
    egp_pa: 2222.0332680703855
    power_w: 50.53986360287412
    stuck: false
  - slip: 0.4298367695900918
    egp_pa: 2207.0775713017188
    power_w: 52.42865698702279
    stuck: false
  - slip: 0.4304010547203349
    egp_pa: 2196.003446296963
    power_w: 54.31999000710768
    stuck: false
  - slip: 0.4309018124503881
    egp_pa: 2188.7743270856818
    power_w: 56.202255610140945
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6366194206284561
    egp_pa: 2318.7408412963377
    power_w: 46.83331727325371
    stuck: true
  - slip: 0.6401190680307912
    egp_pa: 2279.4296379437037
    power_w: 49.07290626685713
    stuck: true
  - slip: 0.6439039018724733
    egp_pa: 2245.5669594668857
    power_w: 51.30496492478486
    stuck: true
  - slip: 0.650296929163931
    egp_pa: 2216.4659098386537
    power_w: 53.5545150400766
    stuck: true
  - slip: 0.6590721794117349
    egp_pa: 2192.191987916776
    power_w: 55.77400719912784
    stuck: true
  - slip: 0.6270209356761286
    egp_pa: 2554.539049297349
    power_w: 57.498889423970766
    stuck: true
  - slip: 0.6038724333879785
    egp_pa: 2647.7007531521663
    power_w: 59.72986000948747
    stuck: true
  - slip: 0.5922166882207396
    egp_pa: 2712.5408163105863
    power_w: 61.920782860643875
    stuck: true
  - slip: 0.5738242985757321
    egp_pa: 2768.452591877255
    power_w: 63.98351126555516
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013201653688753328
    egp_pa: 2486.8324029370424
    power_w: 5.336603759188314
    stuck: false
  - slip: 0.012699338153091586
    egp_pa: 2450.30996223927
    power_w: 5.440711537171458
    stuck: false
  - slip: 0.012202907395215276
    egp_pa: 2418.9536130611555
    power_w: 5.543639952646222
    stuck: false
  - slip: 0.01175962073520397
    egp_pa: 2392.4140516358107
    power_w: 5.649449581151913
    stuck: false
  - slip: 0.011320961979777422
    egp_pa: 2370.3945172156386
    power_w: 5.754192590212081
    stuck: false
  - slip: 0.010957207225307098
    egp_pa: 2352.6675775291556
    power_w: 5.867109665213525
    stuck: false
  - slip: 0.010556472828275756
    egp_pa: 2339.0468321695926
    power_w: 5.974341354695603
    stuck: false
  - slip: 0.010211642153693147
    egp_pa: 2329.39530131693
    power_w: 6.087173052015603
    stuck: false
  - slip: 0.009853081987877313
    egp_pa: 2323.6174796591004
    power_w: 6.199640511008165
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.02295777171337976
    egp_pa: 2495.3355318998115
    power_w: 6.190080920011944
    stuck: false
  - slip: 0.022160535202708803
    egp_pa: 2458.3779544215618
    power_w: 6.314610824342589
    stuck: false
  - slip: 0.02153413373395657
    egp_pa: 2426.6503050101273
    power_w: 6.447522847051748
    stuck: false
  - slip: 0.020817965043965634
    egp_pa: 2399.7572534283327
    power_w: 6.570524901823168
    stuck: false
  - slip: 0.02020620504658566
    egp_pa: 2377.418923367197
    power_w: 6.703382553216178
    stuck: false
  - slip: 0.01964539303360828
    egp_pa: 2359.4148681761862
    power_w: 6.838152121249335
    stuck: false
  - slip: 0.01919595311224865
    egp_pa: 2345.545030764738
    power_w: 6.9800031238321
    stuck: false
  - slip: 0.018626143789715877
    egp_pa: 2335.6534222510104
    power_w: 7.115642549958056
    stuck: false
  - slip: 0.018197166499326806
    egp_pa: 2329.676571655416
    power_w: 7.261353398923089
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.038780264611061904
    egp_pa: 2507.949439344501
    power_w: 7.61480604536398
    stuck: false
  - slip: 0.03760588160371473
    egp_pa: 2470.339400275389
    power_w: 7.7772145244621385
    stuck: false
  - slip: 0.036706596141299015
    egp_pa: 2438.0607423470997
    power_w: 7.94741522728508
    stuck: false
  - slip: 0.035642130049722866
    egp_pa: 2410.6054581667063
    power_w: 8.113444558416356
    stuck: false
  - slip: 0.034794797472359494
    egp_pa: 2387.819996708104
    power_w: 8.283323695920599
    stuck: false
  - slip: 0.03398661027146012
    egp_pa: 2369.380047942376
    power_w: 8.46746446674497
    stuck: false
  - slip: 0.03314371198692282
    egp_pa: 2355.108198425817
    power_w: 8.6424344586953
    stuck: false
  - slip: 0.0324639688252868
    egp_pa: 2344.85582716599
    power_w: 8.829729679728935
    stuck: false
  - slip: 0.031798428584169446
    egp_pa: 2338.5775056619786
    power_w: 9.014182032554611
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.061336736334960694
    egp_pa: 2523.7120670806526
    power_w: 9.646011126544526
    stuck: false
  - slip: 0.06009891708306364
    egp_pa: 2485.3295839917873
    power_w: 9.875100369173575
    stuck: false
  - slip: 0.05841153761146995
    egp_pa: 2452.2261336350166
    power_w: 10.084476652488194
    stuck: false
  - slip: 0.0569999962012003
    egp_pa: 2424.142651363205
    power_w: 10.296660359582393
    stuck: false
  - slip: 0.05569927162678207
    egp_pa: 2400.7344993205575
    power_w: 10.527440696364568
    stuck: false
  - slip: 0.05474048092206565
    egp_pa: 2381.828127956279
    power_w: 10.768960802674405
    stuck: false
  - slip: 0.053727284406284215
    egp_pa: 2367.138210706668
    power_w: 11.008146127568022
    stuck: false
  - slip: 0.052603794665283164
    egp_pa: 2356.409895961455
    power_w: 11.255373041639029
    stuck: false
  - slip: 0.05148637103400614
    egp_pa: 2349.7078406553246
    power_w: 11.487789192614787
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021872382624884557
    egp_pa: 2483.658348250957
    power_w: 1.4613204595578473
    stuck: false
  - slip: 0.02105533851991655
    egp_pa: 2447.2912573888448
    power_w: 1.4907858836982086
    stuck: false
  - slip: 0.020299153256399725
    egp_pa: 2416.075807214071
    power_w: 1.5206283403741458
    stuck: false
  - slip: 0.01959733954578904
    egp_pa: 2389.6595025479987
    power_w: 1.5508998152186293
    stuck: false
  - slip: 0.018944283789335613
    egp_pa: 2367.754290025303
    power_w: 1.5816539395274147
    stuck: false
  - slip: 0.01833510690493092
    egp_pa: 2350.128327170458
    power_w: 1.612946471456222
    stuck: false
  - slip: 0.017765543501286885
    egp_pa: 2336.599627536264
    power_w: 1.6448358035490038
    stuck: false
  - slip: 0.01723184707089411
    egp_pa: 2327.0312421243725
    power_w: 1.6773835060321356
    stuck: false
  - slip: 0.01673071123643251
    egp_pa: 2321.3277338206008
    power_w: 1.7106549182918662
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16560984220590547
    egp_pa: 2479.936993316441
    power_w: 9.06075969426709
    stuck: false
  - slip: 0.16333745325397067
    egp_pa: 2443.5950612937363
    power_w: 9.454874998019372
    stuck: false
  - slip: 0.16104623149191769
    egp_pa: 2412.407663328859
    power_w: 9.846589911516569
    stuck: false
  - slip: 0.1588034018924113
    egp_pa: 2386.020303465006
    power_w: 10.239501723237506
    stuck: false
  - slip: 0.15662240603892652
    egp_pa: 2364.142400416189
    power_w: 10.63372793161135
    stuck: false
  - slip: 0.1544169824649775
    egp_pa: 2346.5458156934965
    power_w: 11.025441149324939
    stuck: false
  - slip: 0.15229773896131846
    egp_pa: 2333.044283503778
    power_w: 11.420825581051506
    stuck: false
  - slip: 0.15016452000232558
    egp_pa: 2323.5027577636206
    power_w: 11.813444164809923
    stuck: false
  - slip: 0.14808011998647186
    egp_pa: 2317.8239547220687
    power_w: 12.207728043916726
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.3251652219746655
    egp_pa: 2465.0751381827845
    power_w: 16.18891759637246
    stuck: false
  - slip: 0.3221293606735865
    egp_pa: 2428.569973045391
    power_w: 16.95137155826223
    stuck: false
  - slip: 0.3190217535202242
    egp_pa: 2397.228710587269
    power_w: 17.713086054044528
    stuck: false
  - slip: 0.3158807492139368
    egp_pa: 2370.6938320142526
    power_w: 18.47538374576504
    stuck: false
  - slip: 0.3126779684783932
    egp_pa: 2348.676592211088
    power_w: 19.237133653375903
    stuck: false
  - slip: 0.3093903588860509
    egp_pa: 2330.944568401121
    power_w: 19.997234390002692
    stuck: false
  - slip: 0.3059677825505235
    egp_pa: 2317.3156040435606
    power_w: 20.75157363343416
    stuck: false
  - slip: 0.3027998023228615
    egp_pa: 2307.6156183527523
    power_w: 21.514790380619786
    stuck: false
  - slip: 0.299489044911291
    egp_pa: 2301.7851648865726
    power_w: 22.273705701996057
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009875459918169
    egp_pa: 2442.7084996708736
    power_w: 22.595121343537166
    stuck: false
  - slip: 0.4987645181710085
    egp_pa: 2405.5926546980995
    power_w: 23.73883059184231
    stuck: false
  - slip: 0.4961484914082788
    egp_pa: 2373.7023296813873
    power_w: 24.87798973433324
    stuck: false
  - slip: 0.4930061855782948
    egp_pa: 2346.684777960111
    power_w: 26.009797202471912
    stuck: false
  - slip: 0.489864565359766
    egp_pa: 2324.1919357629035
    power_w: 27.14698801485312
    stuck: false
  - slip: 0.48638924895732144
    egp_pa: 2306.0077165642642
    power_w: 28.27546468779395
    stuck: false
  - slip: 0.4828211858632398
    egp_pa: 2291.9295098718717
    power_w: 29.40551053386975
    stuck: false
  - slip: 0.4789206823601346
    egp_pa: 2281.8286185041147
    power_w: 30.531539301064356
    stuck: false
  - slip: 0.47513453612891404
    egp_pa: 2275.5610020407526
    power_w: 31.659940957806317
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6758464786183874
    egp_pa: 2423.803501710386
    power_w: 27.691567200393088
    stuck: true
  - slip: 0.6872688195930757
    egp_pa: 2381.945140434417
    power_w: 29.410077928859533
    stuck: true
  - slip: 0.6938641271769894
    egp_pa: 2346.2659592451582
    power_w: 31.05556557926611
    stuck: true
  - slip: 0.693621418027701
    egp_pa: 2318.021361961838
    power_w: 32.58543501644882
    stuck: true
  - slip: 0.6922705404315558
    egp_pa: 2294.4833256473444
    power_w: 34.106111491965066
    stuck: true
  - slip: 0.6898792086225821
    egp_pa: 2275.360587640525
    power_w: 35.61378067443724
    stuck: true
  - slip: 0.6871301675030175
    egp_pa: 2260.3843022250107
    power_w: 37.116448160421015
    stuck: true
  - slip: 0.6839904806128239
    egp_pa: 2249.4033027616942
    power_w: 38.616741479323835
    stuck: true
  - slip: 0.6803971445166526
    egp_pa: 2242.3159642400046
    power_w: 40.11183844389064
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6691600900741766
    egp_pa: 2498.239136731475
    power_w: 28.64108425974384
    stuck: true
  - slip: 0.679698684636428
    egp_pa: 2461.155203027669
    power_w: 30.40719116686222
    stuck: true
  - slip: 0.6891922104960134
    egp_pa: 2433.015245591699
    power_w: 32.19031763590209
    stuck: true
  - slip: 0.6988508074482112
    egp_pa: 2404.3861605498246
    power_w: 33.9931166622513
    stuck: true
  - slip: 0.7079648362698601
    egp_pa: 2380.0904681613138
    power_w: 35.844507632405666
    stuck: true
  - slip: 0.7154142606907384
    egp_pa: 2364.69756165894
    power_w: 37.64757515258241
    stuck: true
  - slip: 0.7245754509968806
    egp_pa: 2347.789337257041
    power_w: 39.60444751435776
    stuck: true
  - slip: 0.7317434100771814
    egp_pa: 2331.8108262302517
    power_w: 41.46758580038444
    stuck: true
  - slip: 0.7375600703544292
    egp_pa: 2337.448073811773
    power_w: 43.30577313942589
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6079136603449459
    egp_pa: 2929.5459267404044
    power_w: 30.016595745403794
    stuck: true
  - slip: 0.612612799681915
    egp_pa: 2928.7992036749274
    power_w: 31.916708660719376
    stuck: true
  - slip: 0.6184177661300158
    egp_pa: 2927.6696926914956
    power_w: 33.83625045748426
    stuck: true
  - slip: 0.6236317028805131
    egp_pa: 2929.3424256803837
    power_w: 35.69164969825967
    stuck: true
  - slip: 0.6269020483435456
    egp_pa: 2946.6564922358502
    power_w: 37.67209184836274
    stuck: true
  - slip: 0.6331359161157942
    egp_pa: 2942.1724005945866
    power_w: 39.51079960388974
    stuck: true
  - slip: 0.6361762004139143
    egp_pa: 2956.2517156846943
    power_w: 41.43772259742325
    stuck: true
  - slip: 0.637015221845613
    egp_pa: 2999.216292649765
    power_w: 43.49262585691926
    stuck: true
  - slip: 0.6464054702164482
    egp_pa: 2984.660732646599
    power_w: 45.30957286032633
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028744409627285136
    egp_pa: 2486.352374392717
    power_w: 1.751450459836453
    stuck: false
  - slip: 0.027709771028188928
    egp_pa: 2449.852030055173
    power_w: 1.7888168906118467
    stuck: false
  - slip: 0.026695171791065953
    egp_pa: 2418.518269437264
    power_w: 1.8212062331692327
    stuck: false
  - slip: 0.025725255673906183
    egp_pa: 2391.9952417438376
    power_w: 1.8529803274814214
    stuck: false
  - slip: 0.024882000188677034
    egp_pa: 2369.9943429972286
    power_w: 1.8879660471347488
    stuck: false
  - slip: 0.02420960862034835
    egp_pa: 2352.2832725739213
    power_w: 1.9320447430133743
    stuck: false
  - slip: 0.023426205950140704
    egp_pa: 2338.6780999496527
    power_w: 1.9652561362825232
    stuck: false
  - slip: 0.022766812724917502
    egp_pa: 2329.0402725725676
    power_w: 2.006479524185987
    stuck: false
  - slip: 0.022130410390423516
    egp_pa: 2323.273185758438
    power_w: 2.0454365581296226
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.04916292217195719
    egp_pa: 2494.054903609435
    power_w: 2.685473778493665
    stuck: false
  - slip: 0.04724455378258449
    egp_pa: 2457.180602295143
    power_w: 2.726735249477567
    stuck: false
  - slip: 0.04559425391075439
    egp_pa: 2425.522630306831
    power_w: 2.7727908199062385
    stuck: false
  - slip: 0.04391791063993755
    egp_pa: 2398.677864258989
    power_w: 2.8188160839774405
    stuck: false
  - slip: 0.042673488034893015
    egp_pa: 2376.429492283285
    power_w: 2.873809195026306
    stuck: false
  - slip: 0.041372530087620624
    egp_pa: 2358.463755983343
    power_w: 2.9276391576324494
    stuck: false
  - slip: 0.04008165053833205
    egp_pa: 2344.649568067724
    power_w: 2.974839782451739
    stuck: false
  - slip: 0.039047223822250406
    egp_pa: 2334.82284257769
    power_w: 3.0311745046849152
    stuck: false
  - slip: 0.03809315493288426
    egp_pa: 2328.894278390516
    power_w: 3.0967894061322148
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08626170691633579
    egp_pa: 2506.5990736457143
    power_w: 4.38327444138561
    stuck: false
  - slip: 0.08294680243991813
    egp_pa: 2469.116300705265
    power_w: 4.444684309226744
    stuck: false
  - slip: 0.07970154350239318
    egp_pa: 2436.979628224794
    power_w: 4.491278125096184
    stuck: false
  - slip: 0.07681106919107565
    egp_pa: 2409.6726127115658
    power_w: 4.556465964077271
    stuck: false
  - slip: 0.07435720345790713
    egp_pa: 2387.104297830895
    power_w: 4.6245824891298435
    stuck: false
  - slip: 0.07205585686706478
    egp_pa: 2368.8008470219984
    power_w: 4.7013033074084625
    stuck: false
  - slip: 0.06974009913927134
    egp_pa: 2354.7030497997516
    power_w: 4.764982141531567
    stuck: false
  - slip: 0.0676971808146204
    egp_pa: 2344.5100633820566
    power_w: 4.847702305458933
    stuck: false
  - slip: 0.06587864954424634
    egp_pa: 2338.402998721527
    power_w: 4.925211998787996
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.14981144301030416
    egp_pa: 2545.295145047439
    power_w: 7.112112571786082
    stuck: false
  - slip: 0.14333535276273918
    egp_pa: 2507.264727166106
    power_w: 7.179028059015704
    stuck: false
  - slip: 0.13679613890950398
    egp_pa: 2476.292095838893
    power_w: 7.215789409997235
    stuck: false
  - slip: 0.13160484020932536
    egp_pa: 2450.807130502127
    power_w: 7.284781864019064
    stuck: false
  - slip: 0.1276022942603451
    egp_pa: 2430.2884135231693
    power_w: 7.391804107297884
    stuck: false
  - slip: 0.12270232842072783
    egp_pa: 2409.9551172010033
    power_w: 7.466327542251902
    stuck: false
  - slip: 0.11830688430692204
    egp_pa: 2398.497867798428
    power_w: 7.534577392785541
    stuck: false
  - slip: 0.11536257500615699
    egp_pa: 2389.516230798715
    power_w: 7.653573213012021
    stuck: false
  - slip: 0.11250684418319849
    egp_pa: 2383.994596047647
    power_w: 7.763461225576867
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808014854
    egp_pa: 2483.6583461594723
    power_w: 0.772476520611262
    stuck: false
  - slip: 0.008050176565041272
    egp_pa: 2447.2912556595547
    power_w: 0.7879172817411784
    stuck: false
  - slip: 0.007775648235642217
    egp_pa: 2416.0758058193446
    power_w: 0.8035895103964767
    stuck: false
  - slip: 0.007522117721024822
    egp_pa: 2389.6595016602637
    power_w: 0.8195210838134068
    stuck: false
  - slip: 0.007287460565495354
    egp_pa: 2367.7542894266094
    power_w: 0.8357406954894391
    stuck: false
  - slip: 0.007069835553887074
    egp_pa: 2350.128326846236
    power_w: 0.8522781063818788
    stuck: false
  - slip: 0.006867639872454804
    egp_pa: 2336.599627474091
    power_w: 0.8691644044530624
    stuck: false
  - slip: 0.006679472582971013
    egp_pa: 2327.0312423144064
    power_w: 0.8864322798400804
    stuck: false
  - slip: 0.006504104592196652
    egp_pa: 2321.327734256048
    power_w: 0.904116311874916
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11909129966830549
    egp_pa: 2479.9194870234924
    power_w: 8.425891453767251
    stuck: false
  - slip: 0.11780144250402635
    egp_pa: 2443.5871160603933
    power_w: 8.803095942164415
    stuck: false
  - slip: 0.11656625409341237
    egp_pa: 2412.404202407482
    power_w: 9.182017096734956
    stuck: false
  - slip: 0.11535057404682869
    egp_pa: 2386.021155647252
    power_w: 9.561880073091498
    stuck: false
  - slip: 0.11411106380124364
    egp_pa: 2364.1524324467227
    power_w: 9.939128121950809
    stuck: false
  - slip: 0.11295117590323507
    egp_pa: 2346.5560486240624
    power_w: 10.318901676159136
    stuck: false
  - slip: 0.11172797480954855
    egp_pa: 2333.064546992522
    power_w: 10.69460298296012
    stuck: false
  - slip: 0.11058735280350528
    egp_pa: 2323.5257160120887
    power_w: 11.07387011530146
    stuck: false
  - slip: 0.10946338312553473
    egp_pa: 2317.85073304336
    power_w: 11.452695489607027
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.25346758859812185
    egp_pa: 2464.562462310599
    power_w: 15.687162413087709
    stuck: false
  - slip: 0.25173552666464893
    egp_pa: 2428.1206469801123
    power_w: 16.430441572969894
    stuck: false
  - slip: 0.24997245625346362
    egp_pa: 2396.840873406404
    power_w: 17.17453605746765
    stuck: false
  - slip: 0.24812777159401186
    egp_pa: 2370.365064875309
    power_w: 17.912027087986544
    stuck: false
  - slip: 0.24638982118897168
    egp_pa: 2348.38904431181
    power_w: 18.655100949708405
    stuck: false
  - slip: 0.24458885623496274
    egp_pa: 2330.6969588536494
    power_w: 19.39537917883005
    stuck: false
  - slip: 0.2428493155865309
    egp_pa: 2317.0858547878843
    power_w: 20.136276221415525
    stuck: false
  - slip: 0.2410219059052926
    egp_pa: 2307.4392025945594
    power_w: 20.87230502988046
    stuck: false
  - slip: 0.23923042290714625
    egp_pa: 2301.6454070071636
    power_w: 21.60755157965467
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.42417898226641854
    egp_pa: 2440.3706189952013
    power_w: 22.34622887684246
    stuck: false
  - slip: 0.42329382692806794
    egp_pa: 2403.5037337737526
    power_w: 23.45460108054656
    stuck: false
  - slip: 0.4220055051982914
    egp_pa: 2371.8586304263986
    power_w: 24.555067768769113
    stuck: false
  - slip: 0.4209436863252191
    egp_pa: 2344.9911472697922
    power_w: 25.663551927098307
    stuck: false
  - slip: 0.41945643691967
    egp_pa: 2322.6908092806057
    power_w: 26.758730950502844
    stuck: false
  - slip: 0.4178509794924641
    egp_pa: 2304.6813943033358
    power_w: 27.85473485730798
    stuck: false
  - slip: 0.41639350356579863
    egp_pa: 2290.733821340575
    power_w: 28.952957297727693
    stuck: false
  - slip: 0.4147711089344339
    egp_pa: 2280.7557253004416
    power_w: 30.04911771675404
    stuck: false
  - slip: 0.4135056790587351
    egp_pa: 2274.577385134794
    power_w: 31.149365389148237
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6632347333377733
    egp_pa: 2411.1897332526496
    power_w: 28.128971394188387
    stuck: true
  - slip: 0.6662799688208065
    egp_pa: 2373.48566703353
    power_w: 29.589135446667107
    stuck: true
  - slip: 0.66922347970213
    egp_pa: 2340.98866201583
    power_w: 31.052470093358995
    stuck: true
  - slip: 0.6710285192670543
    egp_pa: 2313.7730595398057
    power_w: 32.502776939629875
    stuck: true
  - slip: 0.672440374963512
    egp_pa: 2290.3578151251468
    power_w: 33.94854590131182
    stuck: true
  - slip: 0.6747543632687218
    egp_pa: 2273.2692139483706
    power_w: 35.402725859044516
    stuck: true
  - slip: 0.675707218509752
    egp_pa: 2258.2770820295223
    power_w: 36.84028263773276
    stuck: true
  - slip: 0.6773005103154066
    egp_pa: 2248.4526283733917
    power_w: 38.280960006769234
    stuck: true
  - slip: 0.678431142173582
    egp_pa: 2241.6513469916345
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
  - slip: 0.6683488994227104
    egp_pa: 2498.135891753061
    power_w: 28.921589304382742
    stuck: true
  - slip: 0.6796992333501128
    egp_pa: 2459.0186897425156
    power_w: 30.53127223133985
    stuck: true
  - slip: 0.6900853834412418
    egp_pa: 2427.461591153066
    power_w: 32.12636987620046
    stuck: true
  - slip: 0.6987374349578223
    egp_pa: 2410.4286632622657
    power_w: 33.72711609565169
    stuck: true
  - slip: 0.7067140478629678
    egp_pa: 2398.206980185802
    power_w: 35.28266580723006
    stuck: true
  - slip: 0.715127881776735
    egp_pa: 2380.8875371214763
    power_w: 36.8546166967334
    stuck: true
  - slip: 0.7218186841793784
    egp_pa: 2373.450156072737
    power_w: 38.39280512315615
    stuck: true
  - slip: 0.7294903245231046
    egp_pa: 2366.1508879715893
    power_w: 39.95591940118943
    stuck: true
  - slip: 0.7353914912804629
    egp_pa: 2370.0842768502703
    power_w: 41.49871773178246
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.592718950522965
    egp_pa: 3016.8500335997896
    power_w: 29.24460595381397
    stuck: true
  - slip: 0.5986950578892292
    egp_pa: 3008.2327243750133
    power_w: 30.83683589717599
    stuck: true
  - slip: 0.6052491749325745
    egp_pa: 2999.263257636895
    power_w: 32.330210809279414
    stuck: true
  - slip: 0.6115593445368712
    egp_pa: 2987.5827847687037
    power_w: 33.865575510216736
    stuck: true
  - slip: 0.6161657876968052
    egp_pa: 2988.564210714137
    power_w: 35.37185794061115
    stuck: true
  - slip: 0.6232042878105591
    egp_pa: 2984.449333941032
    power_w: 36.87361718069714
    stuck: true
  - slip: 0.6279270002778224
    egp_pa: 2993.549084045082
    power_w: 38.46970840620852
    stuck: true
  - slip: 0.6313956455430675
    egp_pa: 3007.7851363959
    power_w: 39.917623877272334
    stuck: true
  - slip: 0.6355514200181028
    egp_pa: 3017.8753926556883
    power_w: 41.39798987486635
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013321445144291592
    egp_pa: 2486.3787204500986
    power_w: 1.0389890155886863
    stuck: false
  - slip: 0.01292642335419307
    egp_pa: 2449.879058895475
    power_w: 1.0625651965732938
    stuck: false
  - slip: 0.01249548056643295
    egp_pa: 2418.545512323526
    power_w: 1.0819690363079326
    stuck: false
  - slip: 0.012126599014227074
    egp_pa: 2392.0190227980597
    power_w: 1.1050997025783922
    stuck: false
  - slip: 0.011785034526659308
    egp_pa: 2370.0156892997916
    power_w: 1.1287662042858582
    stuck: false
  - slip: 0.011531078528546283
    egp_pa: 2352.3032263608407
    power_w: 1.1566140511576088
    stuck: false
  - slip: 0.011196783708376318
    egp_pa: 2338.6947520535537
    power_w: 1.1769664348388331
    stuck: false
  - slip: 0.010899886573387217
    egp_pa: 2329.053762933901
    power_w: 1.1987778087433636
    stuck: false
  - slip: 0.010693749778437263
    egp_pa: 2323.2882918780388
    power_w: 1.227082537735069
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028168215336418435
    egp_pa: 2493.9558930741314
    power_w: 1.8776826045402253
    stuck: false
  - slip: 0.027190674047522057
    egp_pa: 2457.0650500637666
    power_w: 1.916513544476474
    stuck: false
  - slip: 0.026504353552173007
    egp_pa: 2425.407521721955
    power_w: 1.956931668999011
    stuck: false
  - slip: 0.02576753141097114
    egp_pa: 2398.585782771689
    power_w: 2.0009758870944645
    stuck: false
  - slip: 0.025091713626741202
    egp_pa: 2376.313452689421
    power_w: 2.035741696068756
    stuck: false
  - slip: 0.024510289348232104
    egp_pa: 2358.3531768243565
    power_w: 2.089411141853462
    stuck: false
  - slip: 0.023818619479484493
    egp_pa: 2344.5231851466856
    power_w: 2.1224324966356938
    stuck: false
  - slip: 0.02343428885278717
    egp_pa: 2334.7048476531195
    power_w: 2.1746050634146146
    stuck: false
  - slip: 0.022889858780921802
    egp_pa: 2328.7557558115213
    power_w: 2.2190987256839696
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.055149891254542845
    egp_pa: 2507.8864101626577
    power_w: 3.38214525812354
    stuck: false
  - slip: 0.053201907639750266
    egp_pa: 2472.1633018942457
    power_w: 3.4449507953972462
    stuck: false
  - slip: 0.0515772138779352
    egp_pa: 2441.6151628473067
    power_w: 3.5072755283761246
    stuck: false
  - slip: 0.050201105096955946
    egp_pa: 2414.7470582315486
    power_w: 3.5815826448473915
    stuck: false
  - slip: 0.04912985910276268
    egp_pa: 2393.7226858630297
    power_w: 3.653803665937038
    stuck: false
  - slip: 0.04739174252032228
    egp_pa: 2375.463562510207
    power_w: 3.7167044546875943
    stuck: false
  - slip: 0.046975386841289
    egp_pa: 2363.3467825290822
    power_w: 3.8063995547877028
    stuck: false
  - slip: 0.04545201908775879
    egp_pa: 2353.461868665702
    power_w: 3.8730451800328383
    stuck: false
  - slip: 0.044808532725955426
    egp_pa: 2348.6424198756795
    power_w: 3.962988779907471
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10095017474462993
    egp_pa: 2558.11931535174
    power_w: 5.740178685143212
    stuck: false
  - slip: 0.09784497165284649
    egp_pa: 2522.677668834127
    power_w: 5.826594900559773
    stuck: false
  - slip: 0.09449527016506275
    egp_pa: 2489.937188620293
    power_w: 5.924271331887288
    stuck: false
  - slip: 0.09161121054684501
    egp_pa: 2463.540584123174
    power_w: 6.011320582356982
    stuck: false
  - slip: 0.08912737413601228
    egp_pa: 2441.473311778751
    power_w: 6.115662028313066
    stuck: false
  - slip: 0.086950742879006
    egp_pa: 2423.5928890722653
    power_w: 6.21649124661711
    stuck: false
  - slip: 0.08516749036974595
    egp_pa: 2410.2808399929513
    power_w: 6.343078003575858
    stuck: false
  - slip: 0.08308366455185519
    egp_pa: 2402.22987299603
    power_w: 6.442498668942304
    stuck: false
  - slip: 0.08176574488677037
    egp_pa: 2397.6294334501918
    power_w: 6.5784778739479535
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.0038814268483507524
    egp_pa: 2483.65832456016
    power_w: 2.5863392206761477
    stuck: false
  - slip: 0.0039776385564539085
    egp_pa: 2447.291235930334
    power_w: 2.611838663654002
    stuck: false
  - slip: 0.004062436441462224
    egp_pa: 2416.075787559878
    power_w: 2.6367836961876585
    stuck: false
  - slip: 0.004137690835868739
    egp_pa: 2389.6594847772203
    power_w: 2.6611999440581515
    stuck: false
  - slip: 0.004204952785472873
    egp_pa: 2367.754273719982
    power_w: 2.685111510991745
    stuck: false
  - slip: 0.004265516500718351
    egp_pa: 2350.128311809158
    power_w: 2.708541049280834
    stuck: false
  - slip: 0.004320465059812653
    egp_pa: 2336.5996132756445
    power_w: 2.7315098409970777
    stuck: false
  - slip: 0.004370714705587625
    egp_pa: 2327.031228859308
    power_w: 2.7540378764899165
    stuck: false
  - slip: 0.004417042308877695
    egp_pa: 2321.3277213811657
    power_w: 2.7761439390099336
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05635166713095687
    egp_pa: 2479.9557770927445
    power_w: 10.443094834873376
    stuck: false
  - slip: 0.05650584476822993
    egp_pa: 2443.627178630799
    power_w: 10.829937618258093
    stuck: false
  - slip: 0.0567022364669314
    egp_pa: 2412.4437893574427
    power_w: 11.21989585679511
    stuck: false
  - slip: 0.05686400010319812
    egp_pa: 2386.064563841017
    power_w: 11.60670047214534
    stuck: false
  - slip: 0.05705493158818404
    egp_pa: 2364.1921062715983
    power_w: 11.994929422377686
    stuck: false
  - slip: 0.05722353781340192
    egp_pa: 2346.600897242025
    power_w: 12.379545931167609
    stuck: false
  - slip: 0.05738518353369785
    egp_pa: 2333.1072506683363
    power_w: 12.762685570503029
    stuck: false
  - slip: 0.05757927375432496
    egp_pa: 2323.569975964276
    power_w: 13.147854320797364
    stuck: false
  - slip: 0.05777009681227919
    egp_pa: 2317.896960343279
    power_w: 13.53020394672287
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.11757034565775369
    egp_pa: 2464.224113838434
    power_w: 18.061914178441764
    stuck: false
  - slip: 0.11812081052875796
    egp_pa: 2427.831550951866
    power_w: 18.812115122427368
    stuck: false
  - slip: 0.11865813859987288
    egp_pa: 2396.594735567481
    power_w: 19.560770415833044
    stuck: false
  - slip: 0.11917399527505153
    egp_pa: 2370.1604588374175
    power_w: 20.306868269125655
    stuck: false
  - slip: 0.11974605453613678
    egp_pa: 2348.220437033078
    power_w: 21.05551880603665
    stuck: false
  - slip: 0.12032353043808718
    egp_pa: 2330.5569727476045
    power_w: 21.7992598767805
    stuck: false
  - slip: 0.12088629813149472
    egp_pa: 2316.9852746716183
    power_w: 22.54275196946069
    stuck: false
  - slip: 0.12154870917136774
    egp_pa: 2307.345172647158
    power_w: 23.28859949034697
    stuck: false
  - slip: 0.12214512965664152
    egp_pa: 2301.5779800499595
    power_w: 24.02570429995761
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19133176815594763
    egp_pa: 2438.064600633076
    power_w: 25.337303635458294
    stuck: false
  - slip: 0.1927637822849738
    egp_pa: 2401.4449748438333
    power_w: 26.44653786003923
    stuck: false
  - slip: 0.19414299522845677
    egp_pa: 2370.006306503532
    power_w: 27.548035855451456
    stuck: false
  - slip: 0.19551918200054197
    egp_pa: 2343.3686354504393
    power_w: 28.645343473804246
    stuck: false
  - slip: 0.19699729553887213
    egp_pa: 2321.2133708837678
    power_w: 29.747862323013493
    stuck: false
  - slip: 0.19841598511213066
    egp_pa: 2303.343492625548
    power_w: 30.844219887455836
    stuck: false
  - slip: 0.1999015983983846
    egp_pa: 2289.5498895840637
    power_w: 31.936129021974164
    stuck: false
  - slip: 0.20161636702691843
    egp_pa: 2279.645378947379
    power_w: 33.03668660185195
    stuck: false
  - slip: 0.20324080067461134
    egp_pa: 2273.607548396046
    power_w: 34.127506737600086
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.2826204137351755
    egp_pa: 2403.4405894959737
    power_w: 32.169575353169805
    stuck: false
  - slip: 0.2855989545497896
    egp_pa: 2366.370710754896
    power_w: 33.62020111057278
    stuck: false
  - slip: 0.2885391973242757
    egp_pa: 2334.5064153803983
    power_w: 35.06597661830885
    stuck: false
  - slip: 0.291452568224075
    egp_pa: 2307.468065218663
    power_w: 36.507713674977204
    stuck: false
  - slip: 0.2943077541800354
    egp_pa: 2284.9622999653593
    power_w: 37.94301123108566
    stuck: false
  - slip: 0.2976290395105993
    egp_pa: 2266.6261998043005
    power_w: 39.38882477459924
    stuck: false
  - slip: 0.3005522308466342
    egp_pa: 2252.481182354686
    power_w: 40.81049059995979
    stuck: false
  - slip: 0.3038829416249352
    egp_pa: 2242.1590063118356
    power_w: 42.249585371402475
    stuck: false
  - slip: 0.30736337271717146
    egp_pa: 2235.6402202945947
    power_w: 43.68477108047835
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.40095384221395003
    egp_pa: 2362.570257338976
    power_w: 38.46273877038399
    stuck: false
  - slip: 0.4062847572079151
    egp_pa: 2324.777209462082
    power_w: 40.23961767141329
    stuck: false
  - slip: 0.411588162618773
    egp_pa: 2292.2382583995313
    power_w: 42.01154115123042
    stuck: false
  - slip: 0.4164837803823486
    egp_pa: 2264.623079088017
    power_w: 43.769666969130654
    stuck: false
  - slip: 0.4221638561464048
    egp_pa: 2241.378951546151
    power_w: 45.546968523487195
    stuck: false
  - slip: 0.4277258344572304
    egp_pa: 2222.47081173221
    power_w: 47.3085397647396
    stuck: false
  - slip: 0.4330773953671485
    egp_pa: 2207.6794284665616
    power_w: 49.062550695793576
    stuck: false
  - slip: 0.4386827817033299
    egp_pa: 2196.798322182605
    power_w: 50.809534984661276
    stuck: false
  - slip: 0.4449557582935742
    egp_pa: 2189.585669895243
    power_w: 52.573333954419
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826577857902226
    egp_pa: 2317.9021457298677
    power_w: 44.13423430335988
    stuck: false
  - slip: 0.5928181271431985
    egp_pa: 2278.9944335170335
    power_w: 46.23085103616188
    stuck: false
  - slip: 0.6023334462027812
    egp_pa: 2245.5892333647375
    power_w: 48.2988155244269
    stuck: false
  - slip: 0.6129002647439865
    egp_pa: 2216.9487462688758
    power_w: 50.37962929466842
    stuck: false
  - slip: 0.6238667561854468
    egp_pa: 2192.927474944338
    power_w: 52.443343326214084
    stuck: false
  - slip: 0.6364539413866906
    egp_pa: 2173.077915129934
    power_w: 54.526368370270646
    stuck: false
  - slip: 0.5842383346910585
    egp_pa: 2620.0851748486616
    power_w: 56.69682838894924
    stuck: true
  - slip: 0.5764553141084857
    egp_pa: 2651.283119207046
    power_w: 58.75366116619
    stuck: true
  - slip: 0.5734249085095915
    egp_pa: 2676.347534251108
    power_w: 60.819530363695584
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.007365293362392206
    egp_pa: 2486.8034863072803
    power_w: 2.867116323566831
    stuck: false
  - slip: 0.007415468541283839
    egp_pa: 2450.274077834377
    power_w: 2.903249681163019
    stuck: false
  - slip: 0.007435856212542014
    egp_pa: 2418.9118182650486
    power_w: 2.9353812954309935
    stuck: false
  - slip: 0.007420700863092458
    egp_pa: 2392.360600071975
    power_w: 2.9619003157571115
    stuck: false
  - slip: 0.0074434934213849216
    egp_pa: 2370.3340524031773
    power_w: 2.996748214636914
    stuck: false
  - slip: 0.007480328633587205
    egp_pa: 2352.600788820949
    power_w: 3.0307715610021164
    stuck: false
  - slip: 0.007476797824238227
    egp_pa: 2338.9703874644874
    power_w: 3.058506472770154
    stuck: false
  - slip: 0.007498699459121416
    egp_pa: 2329.31652711612
    power_w: 3.0886330465238077
    stuck: false
  - slip: 0.007524181775990585
    egp_pa: 2323.533680479674
    power_w: 3.1198043925340535
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.01656815362565099
    egp_pa: 2495.2105438133135
    power_w: 3.689040713341585
    stuck: false
  - slip: 0.016413601306193033
    egp_pa: 2458.2136577602914
    power_w: 3.745696879102728
    stuck: false
  - slip: 0.016339896277778616
    egp_pa: 2426.464796294122
    power_w: 3.7995547900844526
    stuck: false
  - slip: 0.01619971224045573
    egp_pa: 2399.535867798755
    power_w: 3.8525565596996723
    stuck: false
  - slip: 0.01616701990310377
    egp_pa: 2377.201233751514
    power_w: 3.908046485407631
    stuck: false
  - slip: 0.016067229310631176
    egp_pa: 2359.1634797527718
    power_w: 3.9649572310263452
    stuck: false
  - slip: 0.01601067192996385
    egp_pa: 2345.2706452790676
    power_w: 4.020896946517869
    stuck: false
  - slip: 0.015938072977472507
    egp_pa: 2335.364045091567
    power_w: 4.080506359918958
    stuck: false
  - slip: 0.01590749036041346
    egp_pa: 2329.3777085814745
    power_w: 4.131236389151201
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.031470364088914994
    egp_pa: 2507.5649884469094
    power_w: 5.056674458605212
    stuck: false
  - slip: 0.031222069543388343
    egp_pa: 2469.928115242031
    power_w: 5.144389085013109
    stuck: false
  - slip: 0.0308455117298372
    egp_pa: 2437.5596410268704
    power_w: 5.235579304150497
    stuck: false
  - slip: 0.03072303303994509
    egp_pa: 2410.124223860928
    power_w: 5.33457899074096
    stuck: false
  - slip: 0.03055401479792692
    egp_pa: 2387.3058508929
    power_w: 5.427547153488698
    stuck: false
  - slip: 0.030308953080025975
    egp_pa: 2368.8424964056094
    power_w: 5.530316703727487
    stuck: false
  - slip: 0.03021603598084734
    egp_pa: 2354.570244883168
    power_w: 5.617718414566386
    stuck: false
  - slip: 0.0301646991269867
    egp_pa: 2344.339451064701
    power_w: 5.7291970242632555
    stuck: false
  - slip: 0.029929250539726494
    egp_pa: 2338.0025583918327
    power_w: 5.821647391054761
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05307686236228356
    egp_pa: 2522.9131659267255
    power_w: 6.994896003080187
    stuck: false
  - slip: 0.05274725247503523
    egp_pa: 2484.4547768935518
    power_w: 7.141711105372868
    stuck: false
  - slip: 0.05203909841859594
    egp_pa: 2451.336471562415
    power_w: 7.288014113711337
    stuck: false
  - slip: 0.05155042878169549
    egp_pa: 2423.349033807018
    power_w: 7.427959835871443
    stuck: false
  - slip: 0.051092563712968365
    egp_pa: 2400.0319330828925
    power_w: 7.564260140774072
    stuck: false
  - slip: 0.05101587655662688
    egp_pa: 2381.314559112458
    power_w: 7.728431104763916
    stuck: false
  - slip: 0.05060653275085025
    egp_pa: 2366.4403034754946
    power_w: 7.892357006031186
    stuck: false
  - slip: 0.05053611359687018
    egp_pa: 2356.2030687456136
    power_w: 8.043931387648998
    stuck: false
  - slip: 0.05055163057296558
    egp_pa: 2349.6545936046664
    power_w: 8.204112546020983
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
