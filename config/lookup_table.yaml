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
  - slip: 0.00937013375633311
    egp_pa: 2483.6582849020438
    power_w: 5.044227469133686
    stuck: false
  - slip: 0.008969484849718502
    egp_pa: 2447.291195045477
    power_w: 5.140002477118332
    stuck: false
  - slip: 0.00859239493643879
    egp_pa: 2416.075745520714
    power_w: 5.236591623051485
    stuck: false
  - slip: 0.008236135012525642
    egp_pa: 2389.65944138554
    power_w: 5.334126326814814
    stuck: false
  - slip: 0.007898297722259256
    egp_pa: 2367.7542289117737
    power_w: 5.432743162835029
    stuck: false
  - slip: 0.007576741712912435
    egp_pa: 2350.1282658467126
    power_w: 5.532584744347661
    stuck: false
  - slip: 0.007269545479366417
    egp_pa: 2336.599565876308
    power_w: 5.633800739112066
    stuck: false
  - slip: 0.0069749699877278215
    egp_pa: 2327.0311797858312
    power_w: 5.736549023844882
    stuck: false
  - slip: 0.006691424722868483
    egp_pa: 2321.3276705783114
    power_w: 5.840996996957184
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06528497267048994
    egp_pa: 2479.939249083918
    power_w: 12.966611165968569
    stuck: false
  - slip: 0.0642582939365897
    egp_pa: 2443.6043416955767
    power_w: 13.430585945354128
    stuck: false
  - slip: 0.06326454629235184
    egp_pa: 2412.4226977318067
    power_w: 13.895010364110522
    stuck: false
  - slip: 0.06229651270936278
    egp_pa: 2386.0418518613687
    power_w: 14.35964835157615
    stuck: false
  - slip: 0.0613685388944718
    egp_pa: 2364.1707156196094
    power_w: 14.825694647454739
    stuck: false
  - slip: 0.06044684353050778
    egp_pa: 2346.580705576435
    power_w: 15.29068720219227
    stuck: false
  - slip: 0.059591908401345546
    egp_pa: 2333.0819793479
    power_w: 15.76014023916087
    stuck: false
  - slip: 0.0587336759267044
    egp_pa: 2323.545671917978
    power_w: 16.228351915867215
    stuck: false
  - slip: 0.05790485626790698
    egp_pa: 2317.871560114556
    power_w: 16.6985632868688
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.13027111086210622
    egp_pa: 2464.235896173219
    power_w: 20.631996830909564
    stuck: false
  - slip: 0.12878845362776328
    egp_pa: 2427.8302090399843
    power_w: 21.463321722756042
    stuck: false
  - slip: 0.12732299233192337
    egp_pa: 2396.586398925609
    power_w: 22.293523836226143
    stuck: false
  - slip: 0.12590472834957608
    egp_pa: 2370.138149022035
    power_w: 23.12476669736327
    stuck: false
  - slip: 0.12455977013395854
    egp_pa: 2348.1904059348813
    power_w: 23.958312831003106
    stuck: false
  - slip: 0.12320468919437051
    egp_pa: 2330.525695275108
    power_w: 24.788610866898907
    stuck: false
  - slip: 0.12197197982003848
    egp_pa: 2316.93287214953
    power_w: 25.625634214326453
    stuck: false
  - slip: 0.12071173399494652
    egp_pa: 2307.303701225609
    power_w: 26.458626884724453
    stuck: false
  - slip: 0.1195041796762657
    egp_pa: 2301.5213142456373
    power_w: 27.293972888601893
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.2082698507639121
    egp_pa: 2438.1238733476875
    power_w: 27.939175582342035
    stuck: false
  - slip: 0.2065951133437163
    egp_pa: 2401.491088668293
    power_w: 29.13046912750234
    stuck: false
  - slip: 0.20499156030975943
    egp_pa: 2370.016531095521
    power_w: 30.324665589091126
    stuck: false
  - slip: 0.20352001914108567
    egp_pa: 2343.328890682449
    power_w: 31.51868068356756
    stuck: false
  - slip: 0.20193843618492535
    egp_pa: 2321.1849740186854
    power_w: 32.707652903248004
    stuck: false
  - slip: 0.20062992967152746
    egp_pa: 2303.2511433311483
    power_w: 33.90720179507183
    stuck: false
  - slip: 0.1992505367894267
    egp_pa: 2289.4372507327153
    power_w: 35.09875964648092
    stuck: false
  - slip: 0.19798181631745995
    egp_pa: 2279.542500068494
    power_w: 36.293719330987194
    stuck: false
  - slip: 0.19668014324497599
    egp_pa: 2273.4985391764285
    power_w: 37.485065381559735
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.3045922841371676
    egp_pa: 2403.634411048559
    power_w: 34.780045599711904
    stuck: false
  - slip: 0.3031636609767358
    egp_pa: 2366.519698325724
    power_w: 36.32577909319263
    stuck: false
  - slip: 0.3020555016171438
    egp_pa: 2334.5391292637582
    power_w: 37.877534249486686
    stuck: false
  - slip: 0.3009977594566102
    egp_pa: 2307.384374797745
    power_w: 39.42869571283611
    stuck: false
  - slip: 0.29994570547287003
    egp_pa: 2284.7726240599386
    power_w: 40.974149118080405
    stuck: false
  - slip: 0.2988784108561328
    egp_pa: 2266.443546985138
    power_w: 42.518497086649184
    stuck: false
  - slip: 0.2979957813336645
    egp_pa: 2252.1790633863993
    power_w: 44.062991537925264
    stuck: false
  - slip: 0.2972715379047411
    egp_pa: 2241.8141530308662
    power_w: 45.61312975697751
    stuck: false
  - slip: 0.29649650622877305
    egp_pa: 2235.3068724731293
    power_w: 47.15380714442129
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.43041251446181167
    egp_pa: 2363.0734451484113
    power_w: 41.07676452736088
    stuck: false
  - slip: 0.43037989050664277
    egp_pa: 2324.996909342499
    power_w: 42.97973973323233
    stuck: false
  - slip: 0.43011202788206804
    egp_pa: 2292.2421872914183
    power_w: 44.874341636453416
    stuck: false
  - slip: 0.4298798029693933
    egp_pa: 2264.375276325433
    power_w: 46.76614664591897
    stuck: false
  - slip: 0.4297699773705483
    egp_pa: 2241.037276716435
    power_w: 48.65770383382501
    stuck: false
  - slip: 0.4296632839893017
    egp_pa: 2222.033268070384
    power_w: 50.53986360287415
    stuck: false
  - slip: 0.4298367695900935
    egp_pa: 2207.0775713017097
    power_w: 52.42865698702273
    stuck: false
  - slip: 0.43040105472033613
    egp_pa: 2196.0034462969616
    power_w: 54.31999000710747
    stuck: false
  - slip: 0.43090181245038633
    egp_pa: 2188.774327085686
    power_w: 56.20225561014094
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.63661942062846
    egp_pa: 2318.740841296335
    power_w: 46.83331727325369
    stuck: true
  - slip: 0.6401190680307728
    egp_pa: 2279.429637943709
    power_w: 49.07290626685725
    stuck: true
  - slip: 0.643903901872476
    egp_pa: 2245.566959466886
    power_w: 51.304964924784734
    stuck: true
  - slip: 0.6502969291639324
    egp_pa: 2216.4659098386505
    power_w: 53.554515040076566
    stuck: true
  - slip: 0.6590721794117241
    egp_pa: 2192.191987916779
    power_w: 55.774007199127766
    stuck: true
  - slip: 0.6270209356761316
    egp_pa: 2554.539049297329
    power_w: 57.49888942396642
    stuck: true
  - slip: 0.6038724333893845
    egp_pa: 2647.700753153553
    power_w: 59.72986000946613
    stuck: true
  - slip: 0.5922166882230978
    egp_pa: 2712.540816314539
    power_w: 61.92078286056703
    stuck: true
  - slip: 0.5738242985776103
    egp_pa: 2768.452591880446
    power_w: 63.98351126549545
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013201653688752493
    egp_pa: 2486.8324029370424
    power_w: 5.336603759188266
    stuck: false
  - slip: 0.012699338153091032
    egp_pa: 2450.309962239268
    power_w: 5.440711537171409
    stuck: false
  - slip: 0.01220290739521477
    egp_pa: 2418.953613061156
    power_w: 5.54363995264618
    stuck: false
  - slip: 0.011759620735203457
    egp_pa: 2392.4140516358125
    power_w: 5.649449581151873
    stuck: false
  - slip: 0.011320961979776887
    egp_pa: 2370.3945172156364
    power_w: 5.754192590212027
    stuck: false
  - slip: 0.010957207225306643
    egp_pa: 2352.667577529157
    power_w: 5.867109665213479
    stuck: false
  - slip: 0.010556472828275274
    egp_pa: 2339.0468321695926
    power_w: 5.974341354695559
    stuck: false
  - slip: 0.010211642153692746
    egp_pa: 2329.3953013169316
    power_w: 6.087173052015567
    stuck: false
  - slip: 0.009853081987876957
    egp_pa: 2323.6174796591
    power_w: 6.199640511008136
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.022957771713378566
    egp_pa: 2495.3355318998115
    power_w: 6.1900809200118685
    stuck: false
  - slip: 0.022160535202708057
    egp_pa: 2458.3779544215645
    power_w: 6.314610824342513
    stuck: false
  - slip: 0.021534133733956018
    egp_pa: 2426.650305010127
    power_w: 6.447522847051689
    stuck: false
  - slip: 0.020817965043964975
    egp_pa: 2399.7572534283404
    power_w: 6.570524901823129
    stuck: false
  - slip: 0.020206205046585005
    egp_pa: 2377.4189233671946
    power_w: 6.703382553216099
    stuck: false
  - slip: 0.019645393033607763
    egp_pa: 2359.4148681761862
    power_w: 6.838152121249297
    stuck: false
  - slip: 0.019195953112248133
    egp_pa: 2345.545030764739
    power_w: 6.980003123832025
    stuck: false
  - slip: 0.018626143789715385
    egp_pa: 2335.6534222510077
    power_w: 7.115642549958011
    stuck: false
  - slip: 0.01819716649932628
    egp_pa: 2329.676571655416
    power_w: 7.261353398923018
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.0387802646110608
    egp_pa: 2507.9494393444966
    power_w: 7.614806045363918
    stuck: false
  - slip: 0.03760588160371344
    egp_pa: 2470.339400275389
    power_w: 7.77721452446208
    stuck: false
  - slip: 0.0367065961412981
    egp_pa: 2438.0607423470988
    power_w: 7.947415227285051
    stuck: false
  - slip: 0.03564213004972216
    egp_pa: 2410.605458166702
    power_w: 8.11344455841627
    stuck: false
  - slip: 0.03479479747235906
    egp_pa: 2387.819996708103
    power_w: 8.283323695920533
    stuck: false
  - slip: 0.033986610271459446
    egp_pa: 2369.38004794237
    power_w: 8.467464466744882
    stuck: false
  - slip: 0.033143711986922175
    egp_pa: 2355.108198425821
    power_w: 8.642434458695245
    stuck: false
  - slip: 0.032463968825286335
    egp_pa: 2344.855827165993
    power_w: 8.829729679728873
    stuck: false
  - slip: 0.03179842858416826
    egp_pa: 2338.5775056619823
    power_w: 9.014182032554531
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.06133673633496006
    egp_pa: 2523.712067080648
    power_w: 9.646011126544451
    stuck: false
  - slip: 0.06009891708306258
    egp_pa: 2485.329583991795
    power_w: 9.875100369173456
    stuck: false
  - slip: 0.05841153761146942
    egp_pa: 2452.2261336350202
    power_w: 10.084476652488089
    stuck: false
  - slip: 0.05699999620119933
    egp_pa: 2424.1426513632
    power_w: 10.296660359582258
    stuck: false
  - slip: 0.05569927162678071
    egp_pa: 2400.734499320558
    power_w: 10.527440696364497
    stuck: false
  - slip: 0.054740480922065016
    egp_pa: 2381.8281279562784
    power_w: 10.768960802674307
    stuck: false
  - slip: 0.05372728440628379
    egp_pa: 2367.138210706666
    power_w: 11.008146127567949
    stuck: false
  - slip: 0.05260379466528281
    egp_pa: 2356.4098959614544
    power_w: 11.255373041638965
    stuck: false
  - slip: 0.051486371034006155
    egp_pa: 2349.7078406553214
    power_w: 11.487789192614757
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021872382624884012
    egp_pa: 2483.658348250886
    power_w: 1.4613204595578089
    stuck: false
  - slip: 0.021055338519916904
    egp_pa: 2447.2912573888657
    power_w: 1.4907858836982064
    stuck: false
  - slip: 0.020299153256400623
    egp_pa: 2416.075807214041
    power_w: 1.5206283403741514
    stuck: false
  - slip: 0.01959733954579208
    egp_pa: 2389.6595025480483
    power_w: 1.5508998152187776
    stuck: false
  - slip: 0.01894428378933412
    egp_pa: 2367.7542900252975
    power_w: 1.581653939527292
    stuck: false
  - slip: 0.01833510690493106
    egp_pa: 2350.1283271704506
    power_w: 1.612946471456188
    stuck: false
  - slip: 0.017765543501287274
    egp_pa: 2336.599627536294
    power_w: 1.6448358035490123
    stuck: false
  - slip: 0.01723184707089426
    egp_pa: 2327.031242124373
    power_w: 1.6773835060321336
    stuck: false
  - slip: 0.016730711236432442
    egp_pa: 2321.3277338205544
    power_w: 1.7106549182918598
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16560984220590313
    egp_pa: 2479.9369933164426
    power_w: 9.060759694267029
    stuck: false
  - slip: 0.16333745325396945
    egp_pa: 2443.5950612937363
    power_w: 9.454874998019301
    stuck: false
  - slip: 0.16104623149191574
    egp_pa: 2412.4076633288537
    power_w: 9.846589911516526
    stuck: false
  - slip: 0.1588034018924093
    egp_pa: 2386.020303465005
    power_w: 10.239501723237456
    stuck: false
  - slip: 0.15662240603892444
    egp_pa: 2364.142400416188
    power_w: 10.633727931611302
    stuck: false
  - slip: 0.1544169824649762
    egp_pa: 2346.545815693506
    power_w: 11.025441149324875
    stuck: false
  - slip: 0.15229773896131682
    egp_pa: 2333.0442835037775
    power_w: 11.420825581051453
    stuck: false
  - slip: 0.15016452000232397
    egp_pa: 2323.50275776362
    power_w: 11.81344416480986
    stuck: false
  - slip: 0.1480801199864704
    egp_pa: 2317.8239547220733
    power_w: 12.207728043916648
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.3251652219746634
    egp_pa: 2465.075138182786
    power_w: 16.18891759637236
    stuck: false
  - slip: 0.32212936067358394
    egp_pa: 2428.5699730454007
    power_w: 16.951371558262174
    stuck: false
  - slip: 0.31902175352022294
    egp_pa: 2397.228710587289
    power_w: 17.713086054044474
    stuck: false
  - slip: 0.31588074921393455
    egp_pa: 2370.6938320142563
    power_w: 18.475383745764994
    stuck: false
  - slip: 0.3126779684783932
    egp_pa: 2348.67659221109
    power_w: 19.23713365337588
    stuck: false
  - slip: 0.30939035888605076
    egp_pa: 2330.9445684011275
    power_w: 19.997234390002635
    stuck: false
  - slip: 0.30596778255052215
    egp_pa: 2317.3156040435674
    power_w: 20.751573633434155
    stuck: false
  - slip: 0.30279980232286047
    egp_pa: 2307.615618352735
    power_w: 21.51479038061974
    stuck: false
  - slip: 0.29948904491128997
    egp_pa: 2301.7851648865685
    power_w: 22.273705701995986
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009875459918093
    egp_pa: 2442.708499670897
    power_w: 22.595121343537144
    stuck: false
  - slip: 0.4987645181710063
    egp_pa: 2405.5926546981073
    power_w: 23.738830591842248
    stuck: false
  - slip: 0.49614849140827205
    egp_pa: 2373.702329681383
    power_w: 24.87798973433315
    stuck: false
  - slip: 0.4930061855782945
    egp_pa: 2346.684777960107
    power_w: 26.00979720247189
    stuck: false
  - slip: 0.4898645653597642
    egp_pa: 2324.191935762909
    power_w: 27.146988014853083
    stuck: false
  - slip: 0.4863892489573191
    egp_pa: 2306.007716564281
    power_w: 28.275464687793942
    stuck: false
  - slip: 0.48282118586323813
    egp_pa: 2291.9295098718753
    power_w: 29.40551053386979
    stuck: false
  - slip: 0.4789206823601353
    egp_pa: 2281.8286185041134
    power_w: 30.531539301064207
    stuck: false
  - slip: 0.4751345361289083
    egp_pa: 2275.5610020407476
    power_w: 31.659940957806164
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6758464786183868
    egp_pa: 2423.803501710377
    power_w: 27.69156720039315
    stuck: true
  - slip: 0.6872688195930756
    egp_pa: 2381.9451404344222
    power_w: 29.410077928859437
    stuck: true
  - slip: 0.693864127176988
    egp_pa: 2346.2659592451737
    power_w: 31.055565579266034
    stuck: true
  - slip: 0.6936214180276985
    egp_pa: 2318.0213619618457
    power_w: 32.585435016448756
    stuck: true
  - slip: 0.692270540431548
    egp_pa: 2294.4833256473457
    power_w: 34.106111491965024
    stuck: true
  - slip: 0.6898792086225779
    egp_pa: 2275.360587640501
    power_w: 35.613780674437166
    stuck: true
  - slip: 0.6871301675030125
    egp_pa: 2260.3843022249976
    power_w: 37.116448160420966
    stuck: true
  - slip: 0.6839904806128217
    egp_pa: 2249.4033027616697
    power_w: 38.61674147932384
    stuck: true
  - slip: 0.6803971445166578
    egp_pa: 2242.315964239991
    power_w: 40.11183844389061
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.669160090074174
    egp_pa: 2498.2391367314594
    power_w: 28.641084259744275
    stuck: true
  - slip: 0.6796986846364246
    egp_pa: 2461.1552030276334
    power_w: 30.407191166863043
    stuck: true
  - slip: 0.689192210496019
    egp_pa: 2433.0152455916977
    power_w: 32.19031763589935
    stuck: true
  - slip: 0.6988508074482334
    egp_pa: 2404.386160549935
    power_w: 33.99311666224614
    stuck: true
  - slip: 0.7079648362698704
    egp_pa: 2380.090468161394
    power_w: 35.8445076324032
    stuck: true
  - slip: 0.7154142606907344
    egp_pa: 2364.6975616589184
    power_w: 37.647575152579904
    stuck: true
  - slip: 0.7245754509968757
    egp_pa: 2347.789337257122
    power_w: 39.604447514359045
    stuck: true
  - slip: 0.7317434100771748
    egp_pa: 2331.810826230063
    power_w: 41.46758580038617
    stuck: true
  - slip: 0.7375600703544367
    egp_pa: 2337.4480738119432
    power_w: 43.30577313942421
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6079136603449262
    egp_pa: 2929.5459267402757
    power_w: 30.016595745404725
    stuck: true
  - slip: 0.6126127996818443
    egp_pa: 2928.799203674729
    power_w: 31.916708660723582
    stuck: true
  - slip: 0.6184177661299456
    egp_pa: 2927.669692690645
    power_w: 33.83625045749266
    stuck: true
  - slip: 0.623631702880563
    egp_pa: 2929.3424256810536
    power_w: 35.69164969825686
    stuck: true
  - slip: 0.6269020483435433
    egp_pa: 2946.656492235961
    power_w: 37.67209184836483
    stuck: true
  - slip: 0.6331359161153697
    egp_pa: 2942.1724005924166
    power_w: 39.510799603938935
    stuck: true
  - slip: 0.6361762004137254
    egp_pa: 2956.25171568386
    power_w: 41.43772259744688
    stuck: true
  - slip: 0.637015221846675
    egp_pa: 2999.216292654908
    power_w: 43.492625856775646
    stuck: true
  - slip: 0.6464054702165942
    egp_pa: 2984.66073264922
    power_w: 45.30957286029757
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028744409627283075
    egp_pa: 2486.3523743927303
    power_w: 1.7514504598363636
    stuck: false
  - slip: 0.027709771028187027
    egp_pa: 2449.8520300551745
    power_w: 1.7888168906117385
    stuck: false
  - slip: 0.026695171791063118
    egp_pa: 2418.518269437258
    power_w: 1.821206233169083
    stuck: false
  - slip: 0.025725255673904504
    egp_pa: 2391.995241743842
    power_w: 1.852980327481323
    stuck: false
  - slip: 0.02488200018867547
    egp_pa: 2369.994342997218
    power_w: 1.8879660471346313
    stuck: false
  - slip: 0.02420960862034717
    egp_pa: 2352.2832725739254
    power_w: 1.9320447430133023
    stuck: false
  - slip: 0.023426205950139667
    egp_pa: 2338.67809994965
    power_w: 1.965256136282458
    stuck: false
  - slip: 0.022766812724916152
    egp_pa: 2329.0402725725717
    power_w: 2.006479524185905
    stuck: false
  - slip: 0.02213041039042248
    egp_pa: 2323.273185758437
    power_w: 2.0454365581295635
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.049162922171953415
    egp_pa: 2494.0549036094517
    power_w: 2.685473778493489
    stuck: false
  - slip: 0.04724455378258097
    egp_pa: 2457.1806022951437
    power_w: 2.7267352494773514
    stuck: false
  - slip: 0.04559425391075054
    egp_pa: 2425.522630306811
    power_w: 2.772790819906003
    stuck: false
  - slip: 0.04391791063993489
    egp_pa: 2398.6778642590148
    power_w: 2.8188160839773384
    stuck: false
  - slip: 0.042673488034889275
    egp_pa: 2376.4294922832805
    power_w: 2.8738091950260976
    stuck: false
  - slip: 0.041372530087619326
    egp_pa: 2358.4637559833604
    power_w: 2.9276391576323784
    stuck: false
  - slip: 0.04008165053833071
    egp_pa: 2344.649568067733
    power_w: 2.9748397824516157
    stuck: false
  - slip: 0.03904722382224952
    egp_pa: 2334.822842577694
    power_w: 3.031174504684854
    stuck: false
  - slip: 0.03809315493288185
    egp_pa: 2328.8942783905136
    power_w: 3.096789406132008
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08626170691633034
    egp_pa: 2506.5990736457334
    power_w: 4.38327444138531
    stuck: false
  - slip: 0.08294680243991187
    egp_pa: 2469.1163007052733
    power_w: 4.4446843092262815
    stuck: false
  - slip: 0.07970154350239045
    egp_pa: 2436.97962822481
    power_w: 4.4912781250959934
    stuck: false
  - slip: 0.07681106919106992
    egp_pa: 2409.672612711565
    power_w: 4.55646596407678
    stuck: false
  - slip: 0.07435720345790582
    egp_pa: 2387.1042978309156
    power_w: 4.624582489129712
    stuck: false
  - slip: 0.07205585686706127
    egp_pa: 2368.8008470220198
    power_w: 4.701303307408156
    stuck: false
  - slip: 0.069740099139271
    egp_pa: 2354.7030497997293
    power_w: 4.764982141531468
    stuck: false
  - slip: 0.0676971808146185
    egp_pa: 2344.5100633820525
    power_w: 4.8477023054587525
    stuck: false
  - slip: 0.06587864954424355
    egp_pa: 2338.4029987214985
    power_w: 4.925211998787603
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.1498114430102999
    egp_pa: 2545.2951450474447
    power_w: 7.112112571785758
    stuck: false
  - slip: 0.14333535276271545
    egp_pa: 2507.2647271661076
    power_w: 7.17902805901478
    stuck: false
  - slip: 0.13679613890949674
    egp_pa: 2476.2920958388854
    power_w: 7.215789409996617
    stuck: false
  - slip: 0.13160484020928945
    egp_pa: 2450.8071305021217
    power_w: 7.284781864017707
    stuck: false
  - slip: 0.12760229426032038
    egp_pa: 2430.2884135231434
    power_w: 7.391804107296956
    stuck: false
  - slip: 0.12270232842072404
    egp_pa: 2409.9551172010047
    power_w: 7.466327542251598
    stuck: false
  - slip: 0.11830688430691975
    egp_pa: 2398.497867798412
    power_w: 7.534577392785356
    stuck: false
  - slip: 0.11536257500614529
    egp_pa: 2389.5162307987416
    power_w: 7.6535732130113825
    stuck: false
  - slip: 0.11250684418320801
    egp_pa: 2383.9945960475957
    power_w: 7.763461225577362
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808016622
    egp_pa: 2483.658346159477
    power_w: 0.772476520611369
    stuck: false
  - slip: 0.008050176565041693
    egp_pa: 2447.2912556595425
    power_w: 0.7879172817412015
    stuck: false
  - slip: 0.007775648235642039
    egp_pa: 2416.0758058193087
    power_w: 0.8035895103964723
    stuck: false
  - slip: 0.007522117721025069
    egp_pa: 2389.659501660279
    power_w: 0.8195210838133997
    stuck: false
  - slip: 0.007287460565495366
    egp_pa: 2367.754289426602
    power_w: 0.8357406954893731
    stuck: false
  - slip: 0.007069835553887007
    egp_pa: 2350.128326846196
    power_w: 0.8522781063818601
    stuck: false
  - slip: 0.006867639872455692
    egp_pa: 2336.599627473974
    power_w: 0.8691644044531055
    stuck: false
  - slip: 0.006679472582971309
    egp_pa: 2327.031242314464
    power_w: 0.8864322798400218
    stuck: false
  - slip: 0.006504104592196501
    egp_pa: 2321.327734256062
    power_w: 0.9041163118748944
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11909129966830305
    egp_pa: 2479.9194870234855
    power_w: 8.425891453767182
    stuck: false
  - slip: 0.11780144250402437
    egp_pa: 2443.5871160604024
    power_w: 8.803095942164344
    stuck: false
  - slip: 0.11656625409341043
    egp_pa: 2412.404202407484
    power_w: 9.182017096734901
    stuck: false
  - slip: 0.11535057404682729
    egp_pa: 2386.021155647255
    power_w: 9.56188007309142
    stuck: false
  - slip: 0.11411106380124265
    egp_pa: 2364.1524324467305
    power_w: 9.939128121950741
    stuck: false
  - slip: 0.11295117590323406
    egp_pa: 2346.5560486240747
    power_w: 10.318901676159077
    stuck: false
  - slip: 0.11172797480954748
    egp_pa: 2333.0645469925307
    power_w: 10.694602982960033
    stuck: false
  - slip: 0.11058735280350403
    egp_pa: 2323.525716012092
    power_w: 11.073870115301407
    stuck: false
  - slip: 0.10946338312553396
    egp_pa: 2317.850733043366
    power_w: 11.452695489606995
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.2534675885981213
    egp_pa: 2464.56246231059
    power_w: 15.687162413087659
    stuck: false
  - slip: 0.2517355266646495
    egp_pa: 2428.1206469801264
    power_w: 16.430441572969862
    stuck: false
  - slip: 0.24997245625346332
    egp_pa: 2396.8408734064083
    power_w: 17.17453605746763
    stuck: false
  - slip: 0.24812777159401245
    egp_pa: 2370.3650648753032
    power_w: 17.9120270879865
    stuck: false
  - slip: 0.24638982118897057
    egp_pa: 2348.389044311845
    power_w: 18.65510094970843
    stuck: false
  - slip: 0.2445888562349636
    egp_pa: 2330.696958853663
    power_w: 19.395379178830044
    stuck: false
  - slip: 0.2428493155865298
    egp_pa: 2317.0858547879006
    power_w: 20.1362762214155
    stuck: false
  - slip: 0.2410219059052882
    egp_pa: 2307.4392025945913
    power_w: 20.872305029880543
    stuck: false
  - slip: 0.23923042290714366
    egp_pa: 2301.6454070071486
    power_w: 21.60755157965466
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.42417898226641143
    egp_pa: 2440.370618995193
    power_w: 22.34622887684235
    stuck: false
  - slip: 0.4232938269280644
    egp_pa: 2403.503733773763
    power_w: 23.45460108054646
    stuck: false
  - slip: 0.42200550519829066
    egp_pa: 2371.8586304263827
    power_w: 24.555067768769092
    stuck: false
  - slip: 0.42094368632521784
    egp_pa: 2344.991147269766
    power_w: 25.663551927098155
    stuck: false
  - slip: 0.41945643691966245
    egp_pa: 2322.690809280606
    power_w: 26.75873095050278
    stuck: false
  - slip: 0.41785097949246275
    egp_pa: 2304.6813943033444
    power_w: 27.854734857307882
    stuck: false
  - slip: 0.4163935035658029
    egp_pa: 2290.73382134055
    power_w: 28.952957297727654
    stuck: false
  - slip: 0.4147711089344333
    egp_pa: 2280.755725300443
    power_w: 30.049117716753972
    stuck: false
  - slip: 0.41350567905873614
    egp_pa: 2274.5773851347913
    power_w: 31.1493653891481
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6632347333377714
    egp_pa: 2411.1897332526214
    power_w: 28.128971394188284
    stuck: true
  - slip: 0.6662799688208186
    egp_pa: 2373.485667033553
    power_w: 29.58913544666717
    stuck: true
  - slip: 0.6692234797021318
    egp_pa: 2340.988662015824
    power_w: 31.05247009335894
    stuck: true
  - slip: 0.6710285192670528
    egp_pa: 2313.7730595398134
    power_w: 32.50277693962984
    stuck: true
  - slip: 0.6724403749635126
    egp_pa: 2290.357815125163
    power_w: 33.94854590131179
    stuck: true
  - slip: 0.6747543632687191
    egp_pa: 2273.269213948416
    power_w: 35.402725859044565
    stuck: true
  - slip: 0.6757072185097464
    egp_pa: 2258.277082029527
    power_w: 36.840282637732614
    stuck: true
  - slip: 0.6773005103154058
    egp_pa: 2248.4526283734217
    power_w: 38.280960006769206
    stuck: true
  - slip: 0.6784311421735758
    egp_pa: 2241.651346991611
    power_w: 39.710578319836316
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6683488994227194
    egp_pa: 2498.1358917530947
    power_w: 28.921589304382117
    stuck: true
  - slip: 0.6796992333501173
    egp_pa: 2459.018689742544
    power_w: 30.531272231341045
    stuck: true
  - slip: 0.6900853834412538
    egp_pa: 2427.4615911530123
    power_w: 32.126369876200705
    stuck: true
  - slip: 0.6987374349578208
    egp_pa: 2410.428663262257
    power_w: 33.72711609565513
    stuck: true
  - slip: 0.7067140478629415
    egp_pa: 2398.2069801858893
    power_w: 35.282665807236675
    stuck: true
  - slip: 0.7151278817768619
    egp_pa: 2380.887537122021
    power_w: 36.85461669669429
    stuck: true
  - slip: 0.7218186841793354
    egp_pa: 2373.450156073074
    power_w: 38.3928051231679
    stuck: true
  - slip: 0.7294903245231028
    egp_pa: 2366.150887971414
    power_w: 39.95591940118881
    stuck: true
  - slip: 0.7353914912801186
    egp_pa: 2370.0842768500142
    power_w: 41.49871773189184
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5927189505228901
    egp_pa: 3016.8500335996564
    power_w: 29.24460595381704
    stuck: true
  - slip: 0.5986950578889854
    egp_pa: 3008.232724374943
    power_w: 30.836835897182148
    stuck: true
  - slip: 0.6052491749324543
    egp_pa: 2999.263257637084
    power_w: 32.33021080927175
    stuck: true
  - slip: 0.6115593445368471
    egp_pa: 2987.5827847689584
    power_w: 33.86557551022179
    stuck: true
  - slip: 0.6161657876966151
    egp_pa: 2988.564210713734
    power_w: 35.37185794061174
    stuck: true
  - slip: 0.6232042878107528
    egp_pa: 2984.4493339411624
    power_w: 36.87361718069774
    stuck: true
  - slip: 0.6279270002777063
    egp_pa: 2993.54908404525
    power_w: 38.4697084062084
    stuck: true
  - slip: 0.63139564554215
    egp_pa: 3007.785136395475
    power_w: 39.91762387728601
    stuck: true
  - slip: 0.6355514200179683
    egp_pa: 3017.8753926547492
    power_w: 41.39798987487174
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013321445144289526
    egp_pa: 2486.378720450122
    power_w: 1.0389890155886063
    stuck: false
  - slip: 0.012926423354191127
    egp_pa: 2449.8790588954826
    power_w: 1.0625651965731995
    stuck: false
  - slip: 0.012495480566431296
    egp_pa: 2418.54551232353
    power_w: 1.0819690363078391
    stuck: false
  - slip: 0.012126599014225775
    egp_pa: 2392.0190227980556
    power_w: 1.1050997025782952
    stuck: false
  - slip: 0.011785034526658682
    egp_pa: 2370.015689299787
    power_w: 1.128766204285784
    stuck: false
  - slip: 0.011531078528545515
    egp_pa: 2352.303226360845
    power_w: 1.156614051157552
    stuck: false
  - slip: 0.011196783708374245
    egp_pa: 2338.694752053538
    power_w: 1.176966434838713
    stuck: false
  - slip: 0.010899886573386268
    egp_pa: 2329.0537629339024
    power_w: 1.1987778087433056
    stuck: false
  - slip: 0.010693749778436365
    egp_pa: 2323.2882918780597
    power_w: 1.2270825377350152
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028168215336415826
    egp_pa: 2493.955893074111
    power_w: 1.8776826045400654
    stuck: false
  - slip: 0.027190674047517665
    egp_pa: 2457.0650500637917
    power_w: 1.9165135444762906
    stuck: false
  - slip: 0.02650435355217175
    egp_pa: 2425.407521721971
    power_w: 1.9569316689989171
    stuck: false
  - slip: 0.025767531410968127
    egp_pa: 2398.5857827717136
    power_w: 2.0009758870943473
    stuck: false
  - slip: 0.025091713626739485
    egp_pa: 2376.313452689403
    power_w: 2.0357416960685955
    stuck: false
  - slip: 0.024510289348231535
    egp_pa: 2358.3531768243565
    power_w: 2.0894111418533208
    stuck: false
  - slip: 0.02381861947948048
    egp_pa: 2344.523185146689
    power_w: 2.122432496635498
    stuck: false
  - slip: 0.023434288852786686
    egp_pa: 2334.704847653125
    power_w: 2.174605063414531
    stuck: false
  - slip: 0.022889858780919106
    egp_pa: 2328.7557558115086
    power_w: 2.219098725683811
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05514989125454173
    egp_pa: 2507.886410162606
    power_w: 3.3821452581233897
    stuck: false
  - slip: 0.0532019076397461
    egp_pa: 2472.1633018942994
    power_w: 3.4449507953969567
    stuck: false
  - slip: 0.05157721387793416
    egp_pa: 2441.6151628472976
    power_w: 3.5072755283758377
    stuck: false
  - slip: 0.05020110509695122
    egp_pa: 2414.747058231571
    power_w: 3.581582644847061
    stuck: false
  - slip: 0.04912985910275841
    egp_pa: 2393.7226858630243
    power_w: 3.653803665936798
    stuck: false
  - slip: 0.04739174252031588
    egp_pa: 2375.4635625101832
    power_w: 3.71670445468722
    stuck: false
  - slip: 0.04697538684128708
    egp_pa: 2363.346782529113
    power_w: 3.806399554787544
    stuck: false
  - slip: 0.04545201908775326
    egp_pa: 2353.4618686657086
    power_w: 3.8730451800324586
    stuck: false
  - slip: 0.044808532725942346
    egp_pa: 2348.6424198757136
    power_w: 3.9629887799067225
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10095017474462864
    egp_pa: 2558.1193153516983
    power_w: 5.740178685142936
    stuck: false
  - slip: 0.09784497165282725
    egp_pa: 2522.6776688341765
    power_w: 5.826594900558928
    stuck: false
  - slip: 0.09449527016506337
    egp_pa: 2489.937188620309
    power_w: 5.92427133188756
    stuck: false
  - slip: 0.09161121054684412
    egp_pa: 2463.54058412312
    power_w: 6.011320582356658
    stuck: false
  - slip: 0.08912737413598458
    egp_pa: 2441.4733117787778
    power_w: 6.115662028311695
    stuck: false
  - slip: 0.0869507428789947
    egp_pa: 2423.592889072199
    power_w: 6.216491246616757
    stuck: false
  - slip: 0.08516749036969103
    egp_pa: 2410.2808399929736
    power_w: 6.343078003574605
    stuck: false
  - slip: 0.0830836645518328
    egp_pa: 2402.229872996052
    power_w: 6.442498668941441
    stuck: false
  - slip: 0.08176574488675918
    egp_pa: 2397.6294334501963
    power_w: 6.578477873947729
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.0038814268483499856
    egp_pa: 2483.6583245601605
    power_w: 2.5863392206761313
    stuck: false
  - slip: 0.003977638556453752
    egp_pa: 2447.291235930307
    power_w: 2.6118386636539803
    stuck: false
  - slip: 0.004062436441462601
    egp_pa: 2416.0757875599847
    power_w: 2.6367836961877886
    stuck: false
  - slip: 0.004137690835868921
    egp_pa: 2389.6594847772753
    power_w: 2.661199944058292
    stuck: false
  - slip: 0.004204952785472979
    egp_pa: 2367.75427372008
    power_w: 2.685111510991681
    stuck: false
  - slip: 0.004265516500718346
    egp_pa: 2350.1283118091155
    power_w: 2.708541049280862
    stuck: false
  - slip: 0.004320465059811472
    egp_pa: 2336.599613275657
    power_w: 2.7315098409967513
    stuck: false
  - slip: 0.004370714705588118
    egp_pa: 2327.031228859199
    power_w: 2.7540378764898263
    stuck: false
  - slip: 0.004417042308877606
    egp_pa: 2321.3277213812094
    power_w: 2.7761439390097644
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05635166713095625
    egp_pa: 2479.955777092745
    power_w: 10.443094834873325
    stuck: false
  - slip: 0.056505844768229306
    egp_pa: 2443.627178630792
    power_w: 10.829937618258041
    stuck: false
  - slip: 0.0567022364669306
    egp_pa: 2412.443789357444
    power_w: 11.219895856795052
    stuck: false
  - slip: 0.05686400010319706
    egp_pa: 2386.064563840994
    power_w: 11.606700472145251
    stuck: false
  - slip: 0.057054931588183505
    egp_pa: 2364.1921062715983
    power_w: 11.994929422377634
    stuck: false
  - slip: 0.05722353781340143
    egp_pa: 2346.600897242026
    power_w: 12.379545931167566
    stuck: false
  - slip: 0.05738518353369706
    egp_pa: 2333.107250668333
    power_w: 12.762685570502974
    stuck: false
  - slip: 0.057579273754324735
    egp_pa: 2323.5699759642753
    power_w: 13.14785432079729
    stuck: false
  - slip: 0.05777009681227808
    egp_pa: 2317.89696034328
    power_w: 13.530203946722835
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.117570345657753
    egp_pa: 2464.224113838432
    power_w: 18.061914178441718
    stuck: false
  - slip: 0.11812081052875738
    egp_pa: 2427.8315509518598
    power_w: 18.812115122427336
    stuck: false
  - slip: 0.11865813859987283
    egp_pa: 2396.594735567479
    power_w: 19.56077041583298
    stuck: false
  - slip: 0.11917399527505125
    egp_pa: 2370.1604588374157
    power_w: 20.306868269125594
    stuck: false
  - slip: 0.11974605453613618
    egp_pa: 2348.2204370330796
    power_w: 21.055518806036634
    stuck: false
  - slip: 0.12032353043808686
    egp_pa: 2330.5569727476045
    power_w: 21.799259876780475
    stuck: false
  - slip: 0.12088629813149464
    egp_pa: 2316.9852746716188
    power_w: 22.54275196946065
    stuck: false
  - slip: 0.12154870917136634
    egp_pa: 2307.3451726471585
    power_w: 23.288599490346964
    stuck: false
  - slip: 0.12214512965664072
    egp_pa: 2301.5779800499627
    power_w: 24.025704299957575
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19133176815594566
    egp_pa: 2438.064600633072
    power_w: 25.33730363545823
    stuck: false
  - slip: 0.1927637822849734
    egp_pa: 2401.4449748438365
    power_w: 26.446537860039182
    stuck: false
  - slip: 0.19414299522845424
    egp_pa: 2370.0063065035374
    power_w: 27.5480358554514
    stuck: false
  - slip: 0.1955191820005413
    egp_pa: 2343.368635450438
    power_w: 28.64534347380424
    stuck: false
  - slip: 0.19699729553887213
    egp_pa: 2321.2133708837655
    power_w: 29.74786232301343
    stuck: false
  - slip: 0.1984159851121299
    egp_pa: 2303.343492625551
    power_w: 30.844219887455814
    stuck: false
  - slip: 0.19990159839837965
    egp_pa: 2289.5498895840587
    power_w: 31.936129021974075
    stuck: false
  - slip: 0.20161636702691935
    egp_pa: 2279.6453789473785
    power_w: 33.03668660185184
    stuck: false
  - slip: 0.20324080067461403
    egp_pa: 2273.6075483960467
    power_w: 34.12750673759998
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.2826204137351757
    egp_pa: 2403.440589495975
    power_w: 32.16957535316978
    stuck: false
  - slip: 0.2855989545497899
    egp_pa: 2366.3707107548985
    power_w: 33.62020111057296
    stuck: false
  - slip: 0.2885391973242753
    egp_pa: 2334.506415380406
    power_w: 35.06597661830883
    stuck: false
  - slip: 0.2914525682240743
    egp_pa: 2307.4680652186544
    power_w: 36.507713674977374
    stuck: false
  - slip: 0.29430775418003496
    egp_pa: 2284.962299965368
    power_w: 37.943011231085684
    stuck: false
  - slip: 0.2976290395106
    egp_pa: 2266.6261998042983
    power_w: 39.388824774599186
    stuck: false
  - slip: 0.30055223084663435
    egp_pa: 2252.4811823546847
    power_w: 40.81049059995972
    stuck: false
  - slip: 0.30388294162494034
    egp_pa: 2242.159006311834
    power_w: 42.24958537140238
    stuck: false
  - slip: 0.30736337271717074
    egp_pa: 2235.6402202945947
    power_w: 43.684771080478356
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.40095384221394953
    egp_pa: 2362.5702573389804
    power_w: 38.46273877038392
    stuck: false
  - slip: 0.4062847572079081
    egp_pa: 2324.7772094620955
    power_w: 40.23961767141327
    stuck: false
  - slip: 0.4115881626187692
    egp_pa: 2292.238258399537
    power_w: 42.011541151230354
    stuck: false
  - slip: 0.4164837803823422
    egp_pa: 2264.623079088013
    power_w: 43.76966696913053
    stuck: false
  - slip: 0.42216385614640206
    egp_pa: 2241.3789515461526
    power_w: 45.54696852348716
    stuck: false
  - slip: 0.42772583445722984
    egp_pa: 2222.4708117322048
    power_w: 47.30853976473954
    stuck: false
  - slip: 0.43307739536714607
    egp_pa: 2207.679428466567
    power_w: 49.062550695793576
    stuck: false
  - slip: 0.43868278170332653
    egp_pa: 2196.7983221826066
    power_w: 50.809534984661184
    stuck: false
  - slip: 0.44495575829356965
    egp_pa: 2189.585669895251
    power_w: 52.57333395441897
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826577857902066
    egp_pa: 2317.9021457298722
    power_w: 44.13423430335981
    stuck: false
  - slip: 0.5928181271431984
    egp_pa: 2278.994433517031
    power_w: 46.23085103616174
    stuck: false
  - slip: 0.6023334462027808
    egp_pa: 2245.5892333647244
    power_w: 48.298815524426864
    stuck: false
  - slip: 0.6129002647440016
    egp_pa: 2216.9487462688885
    power_w: 50.37962929466838
    stuck: false
  - slip: 0.6238667561854481
    egp_pa: 2192.927474944331
    power_w: 52.443343326213856
    stuck: false
  - slip: 0.6364539413866872
    egp_pa: 2173.077915129936
    power_w: 54.52636837027045
    stuck: false
  - slip: 0.5842383346914352
    egp_pa: 2620.085174848694
    power_w: 56.696828388949676
    stuck: true
  - slip: 0.576455314108514
    egp_pa: 2651.283119207046
    power_w: 58.75366116619009
    stuck: true
  - slip: 0.5734249085094624
    egp_pa: 2676.347534251095
    power_w: 60.81953036369511
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.007365293362391665
    egp_pa: 2486.803486307283
    power_w: 2.8671163235667647
    stuck: false
  - slip: 0.007415468541283165
    egp_pa: 2450.2740778343796
    power_w: 2.9032496811629596
    stuck: false
  - slip: 0.007435856212541426
    egp_pa: 2418.9118182650473
    power_w: 2.9353812954309237
    stuck: false
  - slip: 0.007420700863092024
    egp_pa: 2392.3606000719756
    power_w: 2.9619003157570467
    stuck: false
  - slip: 0.007443493421384547
    egp_pa: 2370.334052403182
    power_w: 2.9967482146368583
    stuck: false
  - slip: 0.007480328633586777
    egp_pa: 2352.6007888209483
    power_w: 3.030771561002065
    stuck: false
  - slip: 0.007476797824237769
    egp_pa: 2338.9703874644847
    power_w: 3.0585064727700826
    stuck: false
  - slip: 0.007498699459120993
    egp_pa: 2329.3165271161165
    power_w: 3.088633046523738
    stuck: false
  - slip: 0.007524181775990328
    egp_pa: 2323.5336804796757
    power_w: 3.119804392534019
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.016568153625650395
    egp_pa: 2495.2105438133176
    power_w: 3.6890407133415097
    stuck: false
  - slip: 0.016413601306192075
    egp_pa: 2458.2136577602905
    power_w: 3.7456968791026157
    stuck: false
  - slip: 0.016339896277777852
    egp_pa: 2426.464796294124
    power_w: 3.7995547900843674
    stuck: false
  - slip: 0.016199712240455133
    egp_pa: 2399.535867798755
    power_w: 3.8525565596996016
    stuck: false
  - slip: 0.01616701990310319
    egp_pa: 2377.2012337515157
    power_w: 3.908046485407534
    stuck: false
  - slip: 0.016067229310630583
    egp_pa: 2359.1634797527786
    power_w: 3.9649572310262817
    stuck: false
  - slip: 0.016010671929963763
    egp_pa: 2345.270645279069
    power_w: 4.020896946517828
    stuck: false
  - slip: 0.01593807297747182
    egp_pa: 2335.3640450915577
    power_w: 4.080506359918884
    stuck: false
  - slip: 0.015907490360413112
    egp_pa: 2329.377708581475
    power_w: 4.131236389151137
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03147036408891332
    egp_pa: 2507.5649884469094
    power_w: 5.056674458605077
    stuck: false
  - slip: 0.03122206954338702
    egp_pa: 2469.9281152420303
    power_w: 5.144389085012927
    stuck: false
  - slip: 0.030845511729836645
    egp_pa: 2437.5596410268704
    power_w: 5.235579304150434
    stuck: false
  - slip: 0.030723033039944194
    egp_pa: 2410.1242238609325
    power_w: 5.334578990740897
    stuck: false
  - slip: 0.030554014797926392
    egp_pa: 2387.305850892899
    power_w: 5.427547153488587
    stuck: false
  - slip: 0.030308953080025607
    egp_pa: 2368.842496405616
    power_w: 5.530316703727424
    stuck: false
  - slip: 0.0302160359808465
    egp_pa: 2354.5702448831753
    power_w: 5.617718414566326
    stuck: false
  - slip: 0.030164699126986595
    egp_pa: 2344.3394510647013
    power_w: 5.729197024263206
    stuck: false
  - slip: 0.02992925053972587
    egp_pa: 2338.002558391837
    power_w: 5.821647391054734
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05307686236228235
    egp_pa: 2522.9131659267214
    power_w: 6.994896003080079
    stuck: false
  - slip: 0.0527472524750345
    egp_pa: 2484.454776893555
    power_w: 7.14171110537269
    stuck: false
  - slip: 0.05203909841859555
    egp_pa: 2451.33647156243
    power_w: 7.2880141137112675
    stuck: false
  - slip: 0.0515504287816945
    egp_pa: 2423.349033807019
    power_w: 7.427959835871254
    stuck: false
  - slip: 0.05109256371296766
    egp_pa: 2400.031933082898
    power_w: 7.564260140773877
    stuck: false
  - slip: 0.0510158765566262
    egp_pa: 2381.3145591124576
    power_w: 7.728431104763781
    stuck: false
  - slip: 0.05060653275085006
    egp_pa: 2366.440303475495
    power_w: 7.892357006031082
    stuck: false
  - slip: 0.050536113596868715
    egp_pa: 2356.203068745606
    power_w: 8.043931387648895
    stuck: false
  - slip: 0.050551630572966376
    egp_pa: 2349.6545936046678
    power_w: 8.204112546020927
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
