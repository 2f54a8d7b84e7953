# Wheel look-up table made by `wheel-reconfig table build`; do not edit by hand
# (the fingerprint ties it to the model and rover configuration that made it).
format: wheel-reconfig-table/1
fingerprint: 5209c0cfa6d9445efd96bffbeb400c6e0da2e014e759e2ad327a09dfa543f590
model: plant
made_by: wheel-reconfig 0.1.0 (model version 1)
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
  - slip: 0.009370133756081743
    egp_pa: 2483.6582849020506
    power_w: 5.044227469102534
    stuck: false
  - slip: 0.008969484849476746
    egp_pa: 2447.2911950454804
    power_w: 5.140002477086387
    stuck: false
  - slip: 0.008592394936253436
    egp_pa: 2416.075745520715
    power_w: 5.236591623025529
    stuck: false
  - slip: 0.008236135012447852
    egp_pa: 2389.6594413855405
    power_w: 5.334126326803269
    stuck: false
  - slip: 0.007898297722339428
    egp_pa: 2367.754228911771
    power_w: 5.432743162847612
    stuck: false
  - slip: 0.007576741713195564
    egp_pa: 2350.128265846703
    power_w: 5.532584744394414
    stuck: false
  - slip: 0.007269545479887988
    egp_pa: 2336.5995658762913
    power_w: 5.633800739202689
    stuck: false
  - slip: 0.006974969988510889
    egp_pa: 2327.031179785823
    power_w: 5.736549023987935
    stuck: false
  - slip: 0.006691424723748455
    egp_pa: 2321.3276705782946
    power_w: 5.840996997125938
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.0652840313628108
    egp_pa: 2479.939127229333
    power_w: 12.966607592343626
    stuck: false
  - slip: 0.06425720133255199
    egp_pa: 2443.604204105692
    power_w: 13.430581692835059
    stuck: false
  - slip: 0.06326336089415562
    egp_pa: 2412.4225489153914
    power_w: 13.895005637197793
    stuck: false
  - slip: 0.06229521780382915
    egp_pa: 2386.0416918948135
    power_w: 14.359643071409428
    stuck: false
  - slip: 0.06136719448718058
    egp_pa: 2364.170550682946
    power_w: 14.825689054619257
    stuck: false
  - slip: 0.0604453523777936
    egp_pa: 2346.580523232152
    power_w: 15.290680876798382
    stuck: false
  - slip: 0.059590407242199626
    egp_pa: 2333.081792988625
    power_w: 15.760133735165264
    stuck: false
  - slip: 0.0587320351391851
    egp_pa: 2323.545474168561
    power_w: 16.228344710266914
    stuck: false
  - slip: 0.057903114558686186
    egp_pa: 2317.871350723961
    power_w: 16.698555515427717
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.13026699811534195
    egp_pa: 2464.2350008037356
    power_w: 20.63197456237595
    stuck: false
  - slip: 0.1287838826240295
    egp_pa: 2427.829225580922
    power_w: 21.46329625091829
    stuck: false
  - slip: 0.12731814625941623
    egp_pa: 2396.5853643525757
    power_w: 22.293496268589955
    stuck: false
  - slip: 0.12589969505761164
    egp_pa: 2370.137082349886
    power_w: 23.12473749738876
    stuck: false
  - slip: 0.12455461867869688
    egp_pa: 2348.1893221602986
    power_w: 23.95828239785924
    stuck: false
  - slip: 0.12319910378124815
    egp_pa: 2330.524531058667
    power_w: 24.788577495123455
    stuck: false
  - slip: 0.12196626140334482
    egp_pa: 2316.931689871199
    power_w: 25.62559980065786
    stuck: false
  - slip: 0.12070563919249457
    egp_pa: 2307.302434662425
    power_w: 26.45858984732684
    stuck: false
  - slip: 0.11949774788835309
    egp_pa: 2301.5199806452147
    power_w: 27.29393370865418
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.20826148460126861
    egp_pa: 2438.121675729998
    power_w: 27.93911765941698
    stuck: false
  - slip: 0.20658605841542568
    egp_pa: 2401.4887352021838
    power_w: 29.130405289522685
    stuck: false
  - slip: 0.20498283978244813
    egp_pa: 2370.0142789978804
    power_w: 30.324603291055915
    stuck: false
  - slip: 0.2035102081405424
    egp_pa: 2343.3263732731816
    power_w: 31.51860900682741
    stuck: false
  - slip: 0.20192858643391623
    egp_pa: 2321.1824506351977
    power_w: 32.70758049546696
    stuck: false
  - slip: 0.20062006743537622
    egp_pa: 2303.2486310348763
    power_w: 33.90712835814561
    stuck: false
  - slip: 0.19924017796730328
    egp_pa: 2289.434615723729
    power_w: 35.09868185278238
    stuck: false
  - slip: 0.19799853758126237
    egp_pa: 2279.5262996372885
    power_w: 36.29539637134071
    stuck: false
  - slip: 0.19666892965065289
    egp_pa: 2273.495684577483
    power_w: 37.48498046843191
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.30457901146826444
    egp_pa: 2403.6309625565414
    power_w: 34.77993814533652
    stuck: false
  - slip: 0.3031507398593822
    egp_pa: 2366.516342004798
    power_w: 36.32567276265876
    stuck: false
  - slip: 0.3020418084765269
    egp_pa: 2334.535598617759
    power_w: 37.87741950945114
    stuck: false
  - slip: 0.300983665648807
    egp_pa: 2307.3807522702373
    power_w: 39.428575773969065
    stuck: false
  - slip: 0.2999302193901041
    egp_pa: 2284.768679832885
    power_w: 40.97401562514
    stuck: false
  - slip: 0.2988632396017768
    egp_pa: 2266.439659577694
    power_w: 42.51836524347762
    stuck: false
  - slip: 0.2979799334562498
    egp_pa: 2252.1749826834607
    power_w: 44.06285181825916
    stuck: false
  - slip: 0.2972563639304678
    egp_pa: 2241.810258105193
    power_w: 45.61299706155242
    stuck: false
  - slip: 0.29648104311778084
    egp_pa: 2235.302869266867
    power_w: 47.15367205373578
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.43039669073086223
    egp_pa: 2363.0699254664014
    power_w: 41.07662336114992
    stuck: false
  - slip: 0.4303620558501904
    egp_pa: 2324.9929832461344
    power_w: 42.97957767234793
    stuck: false
  - slip: 0.43009305933849734
    egp_pa: 2292.2380123140324
    power_w: 44.874166145930715
    stuck: false
  - slip: 0.42986035742434975
    egp_pa: 2264.3710823195483
    power_w: 46.76596597746767
    stuck: false
  - slip: 0.429750588570732
    egp_pa: 2241.032984816036
    power_w: 48.657519667373386
    stuck: false
  - slip: 0.42964225578796617
    egp_pa: 2222.0285675116033
    power_w: 50.53966115592573
    stuck: false
  - slip: 0.42981697119848866
    egp_pa: 2207.073113182712
    power_w: 52.428465626087146
    stuck: false
  - slip: 0.4303801915655461
    egp_pa: 2195.998791286745
    power_w: 54.319788006490455
    stuck: false
  - slip: 0.4308803613886112
    egp_pa: 2188.7694444133685
    power_w: 56.202045173932866
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6361044299728046
    egp_pa: 2318.73736995059
    power_w: 46.823019237954355
    stuck: true
  - slip: 0.6400963193316573
    egp_pa: 2279.426093867415
    power_w: 49.072699692015284
    stuck: true
  - slip: 0.643883956339336
    egp_pa: 2245.5637947366413
    power_w: 51.30477904039259
    stuck: true
  - slip: 0.6502745536601853
    egp_pa: 2216.462454802229
    power_w: 53.55430605589568
    stuck: true
  - slip: 0.6590463157226424
    egp_pa: 2192.188110366895
    power_w: 55.77376548426965
    stuck: true
  - slip: 1.0
    egp_pa: 2359.842023701765
    power_w: 51.25857210708907
    stuck: true
  - slip: 1.0
    egp_pa: 2382.14070273754
    power_w: 49.19601673360942
    stuck: true
  - slip: 1.0
    egp_pa: 2388.903545120122
    power_w: 48.66036145752618
    stuck: true
  - slip: 1.0
    egp_pa: 2392.913116125368
    power_w: 48.777561048325225
    stuck: true
  winner_radius_m: null
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013045969238316156
    egp_pa: 2486.8296390912024
    power_w: 5.336580708034285
    stuck: false
  - slip: 0.01253820169933823
    egp_pa: 2450.3066378641047
    power_w: 5.439383342027561
    stuck: false
  - slip: 0.012051102889943023
    egp_pa: 2418.9504084105874
    power_w: 5.542283167527828
    stuck: false
  - slip: 0.011623793379767202
    egp_pa: 2392.409482388311
    power_w: 5.649465663230672
    stuck: false
  - slip: 0.011191981029853497
    egp_pa: 2370.3899478769154
    power_w: 5.754193238967812
    stuck: false
  - slip: 0.010830715098974172
    egp_pa: 2352.6646190775896
    power_w: 5.865885062056263
    stuck: false
  - slip: 0.010453432457445073
    egp_pa: 2339.0451049566313
    power_w: 5.974779973607303
    stuck: false
  - slip: 0.010097238141824314
    egp_pa: 2329.3926591537856
    power_w: 6.086040546050926
    stuck: false
  - slip: 0.00976346054399144
    egp_pa: 2323.6141100794257
    power_w: 6.201337668111579
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.022589458000924895
    egp_pa: 2495.3212350360363
    power_w: 6.187610322511473
    stuck: false
  - slip: 0.02182176073049899
    egp_pa: 2458.363851036419
    power_w: 6.312157125626027
    stuck: false
  - slip: 0.021219708952523664
    egp_pa: 2426.637478803843
    power_w: 6.445275160509029
    stuck: false
  - slip: 0.020528092273270248
    egp_pa: 2399.7456591808545
    power_w: 6.568697313239984
    stuck: false
  - slip: 0.019937321084816294
    egp_pa: 2377.4082324273554
    power_w: 6.701750587798715
    stuck: false
  - slip: 0.01939534733625635
    egp_pa: 2359.4036160286078
    power_w: 6.836547761204217
    stuck: false
  - slip: 0.018908811738475282
    egp_pa: 2345.5247245133282
    power_w: 6.977953901112636
    stuck: false
  - slip: 0.018366732639783615
    egp_pa: 2335.641896287101
    power_w: 7.112075089855938
    stuck: false
  - slip: 0.017950080497683173
    egp_pa: 2329.664809462814
    power_w: 7.257892941112411
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.038112339756046276
    egp_pa: 2507.887457740412
    power_w: 7.61386875163048
    stuck: false
  - slip: 0.037021935622458646
    egp_pa: 2470.2870570254527
    power_w: 7.773566543360992
    stuck: false
  - slip: 0.03605103021114603
    egp_pa: 2437.9933394029645
    power_w: 7.943914666929767
    stuck: false
  - slip: 0.035137053259620445
    egp_pa: 2410.5567918793017
    power_w: 8.11051066170828
    stuck: false
  - slip: 0.03419797059945564
    egp_pa: 2387.7554354132158
    power_w: 8.280213250154988
    stuck: false
  - slip: 0.03353434413763373
    egp_pa: 2369.3348736573753
    power_w: 8.464787931458027
    stuck: false
  - slip: 0.03272099539677955
    egp_pa: 2355.0624547285593
    power_w: 8.639988443775906
    stuck: false
  - slip: 0.03211596832996344
    egp_pa: 2344.837397462354
    power_w: 8.82670865454823
    stuck: false
  - slip: 0.03141201652374173
    egp_pa: 2338.535609331686
    power_w: 9.011993870436099
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.06051271372474428
    egp_pa: 2523.6220538819694
    power_w: 9.64203080210659
    stuck: false
  - slip: 0.059113583403658715
    egp_pa: 2485.223641699335
    power_w: 9.869662016859891
    stuck: false
  - slip: 0.05771552091781659
    egp_pa: 2452.148536577863
    power_w: 10.081559946040878
    stuck: false
  - slip: 0.056029253925969504
    egp_pa: 2424.0019330063087
    power_w: 10.29227256700074
    stuck: false
  - slip: 0.05500004828343902
    egp_pa: 2400.654264052937
    power_w: 10.522676153323893
    stuck: false
  - slip: 0.05394971524253594
    egp_pa: 2381.725302228193
    power_w: 10.764822950922916
    stuck: false
  - slip: 0.05309996832986574
    egp_pa: 2367.0674413575302
    power_w: 11.003870487736323
    stuck: false
  - slip: 0.052020367020031905
    egp_pa: 2356.335985246214
    power_w: 11.25126354950925
    stuck: false
  - slip: 0.05092626074287154
    egp_pa: 2349.638729699833
    power_w: 11.48396116659247
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021872382624884126
    egp_pa: 2483.6583482508827
    power_w: 1.4613204595578182
    stuck: false
  - slip: 0.02105533851991719
    egp_pa: 2447.291257388869
    power_w: 1.4907858836982228
    stuck: false
  - slip: 0.020299153256397404
    egp_pa: 2416.075807214048
    power_w: 1.5206283403739564
    stuck: false
  - slip: 0.019597339545788316
    egp_pa: 2389.6595025480497
    power_w: 1.5508998152185598
    stuck: false
  - slip: 0.018944283789337373
    egp_pa: 2367.754290025291
    power_w: 1.5816539395274878
    stuck: false
  - slip: 0.018335106904931533
    egp_pa: 2350.12832717045
    power_w: 1.6129464714562123
    stuck: false
  - slip: 0.017765543501287773
    egp_pa: 2336.5996275362927
    power_w: 1.6448358035490422
    stuck: false
  - slip: 0.017231847070895045
    egp_pa: 2327.031242124374
    power_w: 1.6773835060321924
    stuck: false
  - slip: 0.01673071123643362
    egp_pa: 2321.327733820551
    power_w: 1.7106549182919586
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16560962528775702
    egp_pa: 2479.9369805430897
    power_w: 9.060759321013999
    stuck: false
  - slip: 0.1633372457694168
    egp_pa: 2443.595049159705
    power_w: 9.454874625663058
    stuck: false
  - slip: 0.16104599900812525
    egp_pa: 2412.4076497108226
    power_w: 9.846589480806315
    stuck: false
  - slip: 0.15880315497938066
    egp_pa: 2386.0202890311944
    power_w: 10.239501248554598
    stuck: false
  - slip: 0.1566221621414087
    egp_pa: 2364.14238605374
    power_w: 10.63372744244491
    stuck: false
  - slip: 0.15441669842514083
    egp_pa: 2346.5457989030165
    power_w: 11.025440560368555
    stuck: false
  - slip: 0.15229745618060203
    egp_pa: 2333.0442669578333
    power_w: 11.420824969553859
    stuck: false
  - slip: 0.15016421648863484
    egp_pa: 2323.5027397653967
    power_w: 11.813443488391199
    stuck: false
  - slip: 0.14807979993261133
    egp_pa: 2317.8239354361976
    power_w: 12.207727303655835
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.32516410779699995
    egp_pa: 2465.075023145745
    power_w: 16.18891386536122
    stuck: false
  - slip: 0.322128048582876
    egp_pa: 2428.5698541302727
    power_w: 16.951367076343168
    stuck: false
  - slip: 0.3190203831482201
    egp_pa: 2397.2285855479413
    power_w: 17.71308120114878
    stuck: false
  - slip: 0.31587933307529176
    egp_pa: 2370.6937016294683
    power_w: 18.475378515289336
    stuck: false
  - slip: 0.3126765933207229
    egp_pa: 2348.6764656344008
    power_w: 19.237128400565283
    stuck: false
  - slip: 0.30938902983822564
    egp_pa: 2330.944445423747
    power_w: 19.997229168331657
    stuck: false
  - slip: 0.3059663505731928
    egp_pa: 2317.3154695182034
    power_w: 20.75156791869356
    stuck: false
  - slip: 0.30279829021310595
    egp_pa: 2307.6154756397777
    power_w: 21.51478402868114
    stuck: false
  - slip: 0.2994874849379687
    egp_pa: 2301.7850160432777
    power_w: 22.273698945025377
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009837228359334
    egp_pa: 2442.708156220043
    power_w: 22.59510206263638
    stuck: false
  - slip: 0.4987609748591424
    egp_pa: 2405.5923329395823
    power_w: 23.73881215070015
    stuck: false
  - slip: 0.4961447744922551
    egp_pa: 2373.7019901235967
    power_w: 24.877969759228726
    stuck: false
  - slip: 0.4930025485242622
    egp_pa: 2346.6844355545327
    power_w: 26.00977724013141
    stuck: false
  - slip: 0.48986091395338716
    egp_pa: 2324.1915946906647
    power_w: 27.14696729319698
    stuck: false
  - slip: 0.4863853439313239
    egp_pa: 2306.0073399237526
    power_w: 28.27544184436231
    stuck: false
  - slip: 0.4828169427352713
    egp_pa: 2291.92910391494
    power_w: 29.405485089559583
    stuck: false
  - slip: 0.47891704467436386
    egp_pa: 2281.8282428196576
    power_w: 30.53151681059486
    stuck: false
  - slip: 0.47513076111707964
    egp_pa: 2275.560616042424
    power_w: 31.659916978399032
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6592874312040852
    egp_pa: 2438.1054622661204
    power_w: 27.38281533177686
    stuck: true
  - slip: 0.6692560491650171
    egp_pa: 2396.402512136368
    power_w: 29.060710047422873
    stuck: true
  - slip: 0.6782723239754542
    egp_pa: 2356.471903562769
    power_w: 30.730156602932208
    stuck: true
  - slip: 0.6887263781966468
    egp_pa: 2319.573815516679
    power_w: 32.47152690419751
    stuck: true
  - slip: 0.6922611236476744
    egp_pa: 2294.482642148434
    power_w: 34.10604224672816
    stuck: true
  - slip: 0.6898704407504553
    egp_pa: 2275.3599283756193
    power_w: 35.61371482310979
    stuck: true
  - slip: 0.6871211093781162
    egp_pa: 2260.383594106079
    power_w: 37.11637827945727
    stuck: true
  - slip: 0.683981387299312
    egp_pa: 2249.4025629036214
    power_w: 38.61666927437708
    stuck: true
  - slip: 0.6803883597606242
    egp_pa: 2242.315211158502
    power_w: 40.11176650330749
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6538899865124669
    egp_pa: 2518.7316165734187
    power_w: 28.345757737156866
    stuck: true
  - slip: 0.6607612704534426
    egp_pa: 2489.8734749840282
    power_w: 30.003441077094863
    stuck: true
  - slip: 0.668249492108231
    egp_pa: 2472.332192723281
    power_w: 31.79843642183576
    stuck: true
  - slip: 0.6777276644092732
    egp_pa: 2444.7291369013947
    power_w: 33.60123062062734
    stuck: true
  - slip: 0.6800685539377019
    egp_pa: 2440.4841663309217
    power_w: 35.20820941665832
    stuck: true
  - slip: 0.699475497230126
    egp_pa: 2377.969434392075
    power_w: 37.289091108387254
    stuck: true
  - slip: 0.7057327336651955
    egp_pa: 2369.2472836493266
    power_w: 39.04600003819309
    stuck: true
  - slip: 0.6853701421301027
    egp_pa: 2455.049045769523
    power_w: 40.24390361398178
    stuck: true
  - slip: 0.7079295651179139
    egp_pa: 2403.6738822148877
    power_w: 42.54419399389555
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 2618.1845637684473
    power_w: 24.888916259342416
    stuck: true
  - slip: 1.0
    egp_pa: 2576.9884640692203
    power_w: 25.718788682732487
    stuck: true
  - slip: 1.0
    egp_pa: 2543.315991063259
    power_w: 26.594868141047705
    stuck: true
  - slip: 1.0
    egp_pa: 2512.057783383971
    power_w: 27.548345826507514
    stuck: true
  - slip: 1.0
    egp_pa: 2489.9015425883586
    power_w: 28.418170965617765
    stuck: true
  - slip: 1.0
    egp_pa: 2472.291016240315
    power_w: 29.141726010781838
    stuck: true
  - slip: 1.0
    egp_pa: 2461.5381089045304
    power_w: 30.078293825030688
    stuck: true
  - slip: 1.0
    egp_pa: 2447.345108728941
    power_w: 31.117883384375258
    stuck: true
  - slip: 1.0
    egp_pa: 2441.313437685645
    power_w: 32.043998230989665
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028692908742404082
    egp_pa: 2486.3522838177505
    power_w: 1.7512607268069575
    stuck: false
  - slip: 0.027662213785092746
    egp_pa: 2449.8519134633916
    power_w: 1.7886264006575607
    stuck: false
  - slip: 0.02665047876834326
    egp_pa: 2418.5182172221544
    power_w: 1.821041878298836
    stuck: false
  - slip: 0.025682564714147652
    egp_pa: 2391.9951192636895
    power_w: 1.8527780914144276
    stuck: false
  - slip: 0.02484129428451326
    egp_pa: 2369.994170896528
    power_w: 1.8876662563686388
    stuck: false
  - slip: 0.024171920654503815
    egp_pa: 2352.283223164367
    power_w: 1.9318751915306784
    stuck: false
  - slip: 0.023390525733741004
    egp_pa: 2338.6779607488675
    power_w: 1.9651181739994683
    stuck: false
  - slip: 0.022732660100014623
    egp_pa: 2329.0401719736033
    power_w: 2.00632082805043
    stuck: false
  - slip: 0.022097844333693873
    egp_pa: 2323.2730794388403
    power_w: 2.0452714198912143
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.04904288121823441
    egp_pa: 2494.054722144664
    power_w: 2.6845945728674847
    stuck: false
  - slip: 0.047132105553280956
    egp_pa: 2457.180073457427
    power_w: 2.725910990232897
    stuck: false
  - slip: 0.045580005809510854
    egp_pa: 2425.517987031766
    power_w: 2.775894966509265
    stuck: false
  - slip: 0.043910493810780056
    egp_pa: 2398.673455166782
    power_w: 2.822086962660416
    stuck: false
  - slip: 0.04258071482994097
    egp_pa: 2376.4286996440837
    power_w: 2.872936780898862
    stuck: false
  - slip: 0.04128517450359584
    egp_pa: 2358.463175395312
    power_w: 2.9268131127693695
    stuck: false
  - slip: 0.03999847638451214
    egp_pa: 2344.648711217352
    power_w: 2.9740016970474303
    stuck: false
  - slip: 0.03896816564123901
    egp_pa: 2334.821692549112
    power_w: 3.030349937101827
    stuck: false
  - slip: 0.0380173398091968
    egp_pa: 2328.8933792586245
    power_w: 3.0959906541080735
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08622731290182373
    egp_pa: 2506.5885520721163
    power_w: 4.386114402631379
    stuck: false
  - slip: 0.08277984947917394
    egp_pa: 2469.1136242681914
    power_w: 4.442280359125535
    stuck: false
  - slip: 0.0795438321205031
    egp_pa: 2436.977484277555
    power_w: 4.4891946261474684
    stuck: false
  - slip: 0.07665756713153575
    egp_pa: 2409.6711748067582
    power_w: 4.554548113659777
    stuck: false
  - slip: 0.07419971295854844
    egp_pa: 2387.101662599213
    power_w: 4.622361224577418
    stuck: false
  - slip: 0.0719218320677863
    egp_pa: 2368.796396710167
    power_w: 4.6993720453138685
    stuck: false
  - slip: 0.06959938196118164
    egp_pa: 2354.700171128972
    power_w: 4.762876382993117
    stuck: false
  - slip: 0.0677027964845318
    egp_pa: 2344.5534107005533
    power_w: 4.85122365412865
    stuck: false
  - slip: 0.06575078406638597
    egp_pa: 2338.4020858574386
    power_w: 4.923388400099983
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.14939418869598423
    egp_pa: 2543.802012264605
    power_w: 7.116696878228476
    stuck: false
  - slip: 0.14316191640414
    egp_pa: 2507.2934258509863
    power_w: 7.18021852744822
    stuck: false
  - slip: 0.13711294006609986
    egp_pa: 2477.7787859740174
    power_w: 7.219531258449426
    stuck: false
  - slip: 0.13099018560309533
    egp_pa: 2449.2200445577146
    power_w: 7.288643405565803
    stuck: false
  - slip: 0.1270907960360209
    egp_pa: 2428.8400827592736
    power_w: 7.390796778641997
    stuck: false
  - slip: 0.12237341839920661
    egp_pa: 2410.043898216988
    power_w: 7.462241042160183
    stuck: false
  - slip: 0.11848487717705114
    egp_pa: 2399.976648338167
    power_w: 7.533234637733562
    stuck: false
  - slip: 0.11539920085673701
    egp_pa: 2387.828343983622
    power_w: 7.6658169683631145
    stuck: false
  - slip: 0.11249369991792091
    egp_pa: 2384.008662931558
    power_w: 7.765764038145437
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808016507
    egp_pa: 2483.6583461594764
    power_w: 0.7724765206113597
    stuck: false
  - slip: 0.008050176565041542
    egp_pa: 2447.2912556595425
    power_w: 0.7879172817411904
    stuck: false
  - slip: 0.007775648235641853
    egp_pa: 2416.07580581931
    power_w: 0.803589510396456
    stuck: false
  - slip: 0.007522117721024902
    egp_pa: 2389.659501660271
    power_w: 0.8195210838133867
    stuck: false
  - slip: 0.007287460553597291
    egp_pa: 2367.7542894266603
    power_w: 0.8357406943957638
    stuck: false
  - slip: 0.007069835550949498
    egp_pa: 2350.1283268461934
    power_w: 0.8522781060982704
    stuck: false
  - slip: 0.0068676398806131675
    egp_pa: 2336.599627473941
    power_w: 0.869164405279756
    stuck: false
  - slip: 0.006679472573168092
    egp_pa: 2327.0312423145106
    power_w: 0.8864322787978338
    stuck: false
  - slip: 0.006504104592196971
    egp_pa: 2321.3277342560627
    power_w: 0.904116311874926
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.1190911091472611
    egp_pa: 2479.919472654416
    power_w: 8.425891012932212
    stuck: false
  - slip: 0.11780123714140207
    egp_pa: 2443.587100641645
    power_w: 8.803095448086665
    stuck: false
  - slip: 0.11656604201750902
    egp_pa: 2412.404186453692
    power_w: 9.182016560435653
    stuck: false
  - slip: 0.11535035572362014
    egp_pa: 2386.0211394932458
    power_w: 9.561879493111567
    stuck: false
  - slip: 0.11411084508868502
    egp_pa: 2364.1524162447104
    power_w: 9.939127520784098
    stuck: false
  - slip: 0.11295094195964707
    egp_pa: 2346.5560312977864
    power_w: 10.31890099715493
    stuck: false
  - slip: 0.11172774653419737
    egp_pa: 2333.064529974009
    power_w: 10.694602311817915
    stuck: false
  - slip: 0.11058711472996424
    egp_pa: 2323.525698313667
    power_w: 11.073869379301557
    stuck: false
  - slip: 0.1094631369128669
    egp_pa: 2317.85071481326
    power_w: 11.452694699435629
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.2534668449231235
    egp_pa: 2464.5623703926826
    power_w: 15.687159061922884
    stuck: false
  - slip: 0.2517347209723097
    egp_pa: 2428.1205484272714
    power_w: 16.430437775453075
    stuck: false
  - slip: 0.24997170887205092
    egp_pa: 2396.8407841158405
    power_w: 17.17453241963248
    stuck: false
  - slip: 0.24812694870008214
    egp_pa: 2370.3649652660583
    power_w: 17.912022941312333
    stuck: false
  - slip: 0.24638901993537532
    egp_pa: 2348.3889469259607
    power_w: 18.655096715594183
    stuck: false
  - slip: 0.24458808599699958
    egp_pa: 2330.6968644076755
    power_w: 19.395374976812242
    stuck: false
  - slip: 0.2428485107718316
    egp_pa: 2317.085753690362
    power_w: 20.136271583370252
    stuck: false
  - slip: 0.24102106522884167
    egp_pa: 2307.439099205756
    power_w: 20.872300131694782
    stuck: false
  - slip: 0.2392295570075574
    egp_pa: 2301.645299410937
    power_w: 21.607546478596937
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.42417719559752776
    egp_pa: 2440.3703895384497
    power_w: 22.346217379490067
    stuck: false
  - slip: 0.42329189240483744
    egp_pa: 2403.5034915606957
    power_w: 23.45458816732619
    stuck: false
  - slip: 0.4220035920126805
    egp_pa: 2371.858385524258
    power_w: 24.555054518453005
    stuck: false
  - slip: 0.4209418114496209
    egp_pa: 2344.990905826905
    power_w: 25.66353820096905
    stuck: false
  - slip: 0.4194544334055534
    egp_pa: 2322.6905444695094
    power_w: 26.758715773546037
    stuck: false
  - slip: 0.4178940173851173
    egp_pa: 2304.670942437681
    power_w: 27.85872064615438
    stuck: false
  - slip: 0.416391485923915
    egp_pa: 2290.7335537715194
    power_w: 28.95294113200193
    stuck: false
  - slip: 0.4147692097568287
    egp_pa: 2280.755475175636
    power_w: 30.049102170642357
    stuck: false
  - slip: 0.413503748598184
    egp_pa: 2274.5771307629143
    power_w: 31.149348964707247
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.649693936597917
    egp_pa: 2419.9930698669423
    power_w: 27.921601039013076
    stuck: true
  - slip: 0.6617948280644632
    egp_pa: 2373.4840731544564
    power_w: 29.50650757774497
    stuck: true
  - slip: 0.6692188137734153
    egp_pa: 2340.9884091081526
    power_w: 31.052432422536192
    stuck: true
  - slip: 0.6710236403854255
    egp_pa: 2313.772787636662
    power_w: 32.50273728690204
    stuck: true
  - slip: 0.6724361810104935
    egp_pa: 2290.35756167588
    power_w: 33.948509853146405
    stuck: true
  - slip: 0.6747493249723341
    egp_pa: 2273.2690170920205
    power_w: 35.40268360621185
    stuck: true
  - slip: 0.6757030982474235
    egp_pa: 2258.2769024626095
    power_w: 36.84024605746854
    stuck: true
  - slip: 0.6772961607436754
    egp_pa: 2248.452470599869
    power_w: 38.2809211603403
    stuck: true
  - slip: 0.6784268367258494
    egp_pa: 2241.6511873041054
    power_w: 39.71053899172931
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6490191569720261
    egp_pa: 2521.5981280134856
    power_w: 28.664362285306083
    stuck: true
  - slip: 0.6561198510093065
    egp_pa: 2495.8626241200077
    power_w: 30.18067787776615
    stuck: true
  - slip: 0.6650030073823426
    egp_pa: 2466.0621728377714
    power_w: 31.74614694205809
    stuck: true
  - slip: 0.6720398094324279
    egp_pa: 2445.817499642518
    power_w: 33.279248327821996
    stuck: true
  - slip: 0.6813440966262716
    egp_pa: 2429.655525856975
    power_w: 34.88642275717069
    stuck: true
  - slip: 0.6908846134977228
    egp_pa: 2412.9523254636097
    power_w: 36.49438984354068
    stuck: true
  - slip: 0.703092925653907
    egp_pa: 2380.081645617321
    power_w: 38.13501184822739
    stuck: true
  - slip: 0.7013468129919479
    egp_pa: 2402.883472308866
    power_w: 39.47590949206076
    stuck: true
  - slip: 0.6904514300716662
    egp_pa: 2449.3550596352316
    power_w: 40.62189280980986
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 2657.9339934237464
    power_w: 24.616875202683335
    stuck: true
  - slip: 1.0
    egp_pa: 2617.42431178578
    power_w: 25.533881119806875
    stuck: true
  - slip: 1.0
    egp_pa: 2577.281583235713
    power_w: 26.31194158273669
    stuck: true
  - slip: 1.0
    egp_pa: 2548.3679630201154
    power_w: 27.168555459229065
    stuck: true
  - slip: 1.0
    egp_pa: 2520.8906059909336
    power_w: 28.042178975782026
    stuck: true
  - slip: 1.0
    egp_pa: 2498.089686497755
    power_w: 28.806776648162565
    stuck: true
  - slip: 1.0
    egp_pa: 2484.982038195047
    power_w: 29.62411483130457
    stuck: true
  - slip: 1.0
    egp_pa: 2475.9814345799423
    power_w: 30.558535153462124
    stuck: true
  - slip: 1.0
    egp_pa: 2464.73901719481
    power_w: 31.475298296719437
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.01333522794583176
    egp_pa: 2486.3776159943
    power_w: 1.041049800461301
    stuck: false
  - slip: 0.012905125283575165
    egp_pa: 2449.878952696391
    power_w: 1.0624346824064754
    stuck: false
  - slip: 0.012475484385643906
    egp_pa: 2418.5454048193487
    power_w: 1.0818414809658787
    stuck: false
  - slip: 0.012108069500741489
    egp_pa: 2392.0188988430996
    power_w: 1.104996667759944
    stuck: false
  - slip: 0.011767487541849133
    egp_pa: 2370.0156018100115
    power_w: 1.128681571695648
    stuck: false
  - slip: 0.011514662665270342
    egp_pa: 2352.303085467222
    power_w: 1.1565110342748854
    stuck: false
  - slip: 0.011180787922403623
    egp_pa: 2338.694614537591
    power_w: 1.1768297487093735
    stuck: false
  - slip: 0.010884673336722392
    egp_pa: 2329.0536440134906
    power_w: 1.1986813653478208
    stuck: false
  - slip: 0.010679170302747931
    egp_pa: 2323.2881605725984
    power_w: 1.2269807702621516
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.02811295110774723
    egp_pa: 2493.955150346127
    power_w: 1.877068404035375
    stuck: false
  - slip: 0.02722180387900273
    egp_pa: 2457.0606367602554
    power_w: 1.9200836760048925
    stuck: false
  - slip: 0.026457929268102597
    egp_pa: 2425.406877148953
    power_w: 1.9564151205255638
    stuck: false
  - slip: 0.025803641073112615
    egp_pa: 2398.581617342827
    power_w: 2.004853774587711
    stuck: false
  - slip: 0.025050804874111012
    egp_pa: 2376.3125156611927
    power_w: 2.0351788295342854
    stuck: false
  - slip: 0.024471928152713537
    egp_pa: 2358.352417573247
    power_w: 2.0889121292755624
    stuck: false
  - slip: 0.023781314829910357
    egp_pa: 2344.522393918495
    power_w: 2.121920541853575
    stuck: false
  - slip: 0.023398060788160948
    egp_pa: 2334.7039438647907
    power_w: 2.1741087506204986
    stuck: false
  - slip: 0.022855718546028424
    egp_pa: 2328.754828223338
    power_w: 2.2185867532367403
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05505496796149099
    egp_pa: 2507.8857334353283
    power_w: 3.3807141826557965
    stuck: false
  - slip: 0.053115855475993734
    egp_pa: 2472.161408163549
    power_w: 3.443386009696815
    stuck: false
  - slip: 0.051695856455622635
    egp_pa: 2442.0144170653743
    power_w: 3.5116270060385966
    stuck: false
  - slip: 0.05012565713324028
    egp_pa: 2414.747439628819
    power_w: 3.580017485786544
    stuck: false
  - slip: 0.048896982981111996
    egp_pa: 2392.8954339816646
    power_w: 3.6523049290667906
    stuck: false
  - slip: 0.04731594422166219
    egp_pa: 2375.463671113105
    power_w: 3.715288594503027
    stuck: false
  - slip: 0.046907516738544396
    egp_pa: 2363.3485056371023
    power_w: 3.8049491742100656
    stuck: false
  - slip: 0.045576149771376674
    egp_pa: 2353.9054450633266
    power_w: 3.8779660246582575
    stuck: false
  - slip: 0.0447482939407104
    egp_pa: 2348.6449074493094
    power_w: 3.9617660105204706
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10089399043169868
    egp_pa: 2558.700709169746
    power_w: 5.7373101241774105
    stuck: false
  - slip: 0.09787102038427149
    egp_pa: 2523.082629065634
    power_w: 5.830214786914892
    stuck: false
  - slip: 0.09443562945060242
    egp_pa: 2490.301821431962
    power_w: 5.92154230547821
    stuck: false
  - slip: 0.09147350244653828
    egp_pa: 2463.573578618236
    power_w: 6.008407643111672
    stuck: false
  - slip: 0.08906006013894263
    egp_pa: 2441.9853333516016
    power_w: 6.112848352459071
    stuck: false
  - slip: 0.08683195077227195
    egp_pa: 2423.5424759402417
    power_w: 6.213651321727957
    stuck: false
  - slip: 0.08529458592042714
    egp_pa: 2411.3244535887916
    power_w: 6.341502613595561
    stuck: false
  - slip: 0.08292905998503348
    egp_pa: 2403.2606528143356
    power_w: 6.440912939505725
    stuck: false
  - slip: 0.08157125615935422
    egp_pa: 2397.716458664916
    power_w: 6.575322345796342
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.003881426848254202
    egp_pa: 2483.6583245601637
    power_w: 2.5863392206627656
    stuck: false
  - slip: 0.003977638556351941
    egp_pa: 2447.291235930313
    power_w: 2.611838663639057
    stuck: false
  - slip: 0.004062436441358459
    egp_pa: 2416.0757875599875
    power_w: 2.636783696171787
    stuck: false
  - slip: 0.0041376908357660235
    egp_pa: 2389.6594847772794
    power_w: 2.661199944041745
    stuck: false
  - slip: 0.004204952785374245
    egp_pa: 2367.75427372008
    power_w: 2.6851115109751738
    stuck: false
  - slip: 0.004265516500627083
    egp_pa: 2350.1283118091187
    power_w: 2.708541049264881
    stuck: false
  - slip: 0.004320465059731305
    egp_pa: 2336.5996132756623
    power_w: 2.7315098409822163
    stuck: false
  - slip: 0.00437071470552008
    egp_pa: 2327.0312288592027
    power_w: 2.7540378764769944
    stuck: false
  - slip: 0.004417042308825266
    egp_pa: 2321.3277213812057
    power_w: 2.776143938999487
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05634987152895854
    egp_pa: 2479.955540347311
    power_w: 10.443087914378603
    stuck: false
  - slip: 0.05650411826864012
    egp_pa: 2443.6269544247225
    power_w: 10.829930788589346
    stuck: false
  - slip: 0.056700566106214934
    egp_pa: 2412.4435774368762
    power_w: 11.219889058274134
    stuck: false
  - slip: 0.05686240088005582
    egp_pa: 2386.064364422033
    power_w: 11.606693805831545
    stuck: false
  - slip: 0.057053401747601505
    egp_pa: 2364.191919101836
    power_w: 11.994922879920525
    stuck: false
  - slip: 0.0572220317601921
    egp_pa: 2346.60071504221
    power_w: 12.379539336897961
    stuck: false
  - slip: 0.057383692149401526
    egp_pa: 2333.107073021653
    power_w: 12.762678904293882
    stuck: false
  - slip: 0.057577878034791814
    egp_pa: 2323.5698115536497
    power_w: 13.147847963214852
    stuck: false
  - slip: 0.05776873237428822
    egp_pa: 2317.8968014100155
    power_w: 13.530197613038965
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.11756470411866841
    egp_pa: 2464.2228588961125
    power_w: 18.061879370462467
    stuck: false
  - slip: 0.1181153408079606
    egp_pa: 2427.830359165512
    power_w: 18.812080349070264
    stuck: false
  - slip: 0.11865289190861555
    egp_pa: 2396.593605047892
    power_w: 19.5607360793665
    stuck: false
  - slip: 0.11916901327293065
    egp_pa: 2370.159397683009
    power_w: 20.306834813667095
    stuck: false
  - slip: 0.1197412863547082
    egp_pa: 2348.219453689627
    power_w: 21.055486163895615
    stuck: false
  - slip: 0.12031884899073274
    egp_pa: 2330.5560194108316
    power_w: 21.799227028582106
    stuck: false
  - slip: 0.1208819074157453
    egp_pa: 2316.984392576594
    power_w: 22.542720643710574
    stuck: false
  - slip: 0.12154441039668941
    egp_pa: 2307.344321066715
    power_w: 23.288568003215534
    stuck: false
  - slip: 0.12214097419925514
    egp_pa: 2301.577162138256
    power_w: 24.025673418566306
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19132318528053072
    egp_pa: 2438.0623199928777
    power_w: 25.337231953587548
    stuck: false
  - slip: 0.19275576156030197
    egp_pa: 2401.4428925482625
    power_w: 26.446469005663467
    stuck: false
  - slip: 0.19413536460527137
    egp_pa: 2370.0042906361487
    power_w: 27.547967383923073
    stuck: false
  - slip: 0.19551123216524666
    egp_pa: 2343.3666387748694
    power_w: 28.645271452338896
    stuck: false
  - slip: 0.19698968514841
    egp_pa: 2321.2115012426816
    power_w: 29.74779202983199
    stuck: false
  - slip: 0.198408820990034
    egp_pa: 2303.3417519181003
    power_w: 30.84415218224617
    stuck: false
  - slip: 0.1998945232205008
    egp_pa: 2289.548187439123
    power_w: 31.936060798467356
    stuck: false
  - slip: 0.20160933126212857
    egp_pa: 2279.643717419908
    power_w: 33.036617118841114
    stuck: false
  - slip: 0.20323390239757858
    egp_pa: 2273.605946523911
    power_w: 34.127437897323
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.2826109942605693
    egp_pa: 2403.438161859622
    power_w: 32.16947984854604
    stuck: false
  - slip: 0.2855890500027583
    egp_pa: 2366.3682217572464
    power_w: 33.62009832213599
    stuck: false
  - slip: 0.28852921813088866
    egp_pa: 2334.5039568285915
    power_w: 35.065870730960626
    stuck: false
  - slip: 0.2914427407271794
    egp_pa: 2307.4657079747603
    power_w: 36.50760772698655
    stuck: false
  - slip: 0.2942984767706592
    egp_pa: 2284.9600273802257
    power_w: 37.942907867928064
    stuck: false
  - slip: 0.2976190940481931
    egp_pa: 2266.6238650223363
    power_w: 39.38871277653776
    stuck: false
  - slip: 0.3005422792949535
    egp_pa: 2252.4788484907153
    power_w: 40.81037634522612
    stuck: false
  - slip: 0.3038737138029135
    egp_pa: 2242.1568670556835
    power_w: 42.24947773125859
    stuck: false
  - slip: 0.3073540094857797
    egp_pa: 2235.6380906798886
    power_w: 43.68466032755806
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.40094058326377
    egp_pa: 2362.5674396450954
    power_w: 38.46259439011654
    stuck: false
  - slip: 0.4062705860473704
    egp_pa: 2324.774287495747
    power_w: 40.239460318817024
    stuck: false
  - slip: 0.41157406841084015
    egp_pa: 2292.2353857117364
    power_w: 42.01138022027007
    stuck: false
  - slip: 0.4169094195494784
    egp_pa: 2264.5252424723612
    power_w: 43.78290440970702
    stuck: false
  - slip: 0.4221501766787428
    egp_pa: 2241.376247463211
    power_w: 45.546805540014105
    stuck: false
  - slip: 0.4277114028714799
    egp_pa: 2222.4680122662153
    power_w: 47.308364917531684
    stuck: false
  - slip: 0.4330641811111006
    egp_pa: 2207.676853797199
    power_w: 49.06238609701806
    stuck: false
  - slip: 0.4386697243795461
    egp_pa: 2196.795784505048
    power_w: 50.80936843430121
    stuck: false
  - slip: 0.4449423864546011
    egp_pa: 2189.583152445306
    power_w: 52.57316235749846
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826403058742539
    egp_pa: 2317.899563939621
    power_w: 44.13405309227825
    stuck: false
  - slip: 0.5928015055555672
    egp_pa: 2278.992070257644
    power_w: 46.230675572205286
    stuck: false
  - slip: 0.6023170170110087
    egp_pa: 2245.5869449291417
    power_w: 48.2986364163166
    stuck: false
  - slip: 0.612883965181385
    egp_pa: 2216.9466107896887
    power_w: 50.37944790502912
    stuck: false
  - slip: 0.6238490830870291
    egp_pa: 2192.9254713087785
    power_w: 52.443148251260425
    stuck: false
  - slip: 0.6364364086473264
    egp_pa: 2173.0760573210277
    power_w: 54.52617636767504
    stuck: false
  - slip: 1.0
    egp_pa: 2432.2404170050327
    power_w: 45.978964679515286
    stuck: true
  - slip: 1.0
    egp_pa: 2431.5489885381007
    power_w: 45.008811441821486
    stuck: true
  - slip: 1.0
    egp_pa: 2432.298408861504
    power_w: 44.89765589965152
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.007261614038875462
    egp_pa: 2486.8014804863915
    power_w: 2.8662678013834464
    stuck: false
  - slip: 0.007321184083193062
    egp_pa: 2450.2720972409884
    power_w: 2.9023843593058816
    stuck: false
  - slip: 0.007349429430410982
    egp_pa: 2418.9099263770545
    power_w: 2.9345631988586223
    stuck: false
  - slip: 0.00735986789260763
    egp_pa: 2392.359363294933
    power_w: 2.963100488566049
    stuck: false
  - slip: 0.007388773110022888
    egp_pa: 2370.3329320345188
    power_w: 2.9980517902346286
    stuck: false
  - slip: 0.007411832220253697
    egp_pa: 2352.599367458507
    power_w: 3.0300398865293072
    stuck: false
  - slip: 0.007413522024762538
    egp_pa: 2338.9690755458246
    power_w: 3.0579072493977018
    stuck: false
  - slip: 0.0074388544207807245
    egp_pa: 2329.31512509832
    power_w: 3.0879353938286593
    stuck: false
  - slip: 0.0074679632471807015
    egp_pa: 2323.5324112806334
    power_w: 3.119132310675854
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.016374630344845875
    egp_pa: 2495.2024601578896
    power_w: 3.688517833895716
    stuck: false
  - slip: 0.01624162090707935
    egp_pa: 2458.205976243559
    power_w: 3.745594329531658
    stuck: false
  - slip: 0.01617632723646262
    egp_pa: 2426.4500628903193
    power_w: 3.802681125178837
    stuck: false
  - slip: 0.016018881253588458
    egp_pa: 2399.5278438324767
    power_w: 3.8496496710862944
    stuck: false
  - slip: 0.015999439653846773
    egp_pa: 2377.1935289608095
    power_w: 3.9051414100905943
    stuck: false
  - slip: 0.015912977463515342
    egp_pa: 2359.1561204194154
    power_w: 3.9624269045045053
    stuck: false
  - slip: 0.015846642438203516
    egp_pa: 2345.254971753763
    power_w: 4.021207246355296
    stuck: false
  - slip: 0.01580529029758108
    egp_pa: 2335.357946152005
    power_w: 4.078297506984774
    stuck: false
  - slip: 0.015803884840139917
    egp_pa: 2329.3644072330894
    power_w: 4.135841670488804
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03140648490807068
    egp_pa: 2507.594341208275
    power_w: 5.0661667949498534
    stuck: false
  - slip: 0.03093994360277309
    egp_pa: 2469.9128214366565
    power_w: 5.14254740355918
    stuck: false
  - slip: 0.03055042347059782
    egp_pa: 2437.5207902167035
    power_w: 5.236840437724627
    stuck: false
  - slip: 0.030497748552884927
    egp_pa: 2410.112433762534
    power_w: 5.33335988952345
    stuck: false
  - slip: 0.030356145290883763
    egp_pa: 2387.2924134762584
    power_w: 5.426569616977374
    stuck: false
  - slip: 0.030067455194379294
    egp_pa: 2368.8100876844164
    power_w: 5.532842176730543
    stuck: false
  - slip: 0.02997895473929707
    egp_pa: 2354.5552551622854
    power_w: 5.613059790927146
    stuck: false
  - slip: 0.029934995877865102
    egp_pa: 2344.3286106615587
    power_w: 5.724912727114485
    stuck: false
  - slip: 0.02979967350195482
    egp_pa: 2337.9952496676083
    power_w: 5.822043472852551
    stuck: false
  winner_radius_m: 0.16
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05263270052209287
    egp_pa: 2522.878860849057
    power_w: 6.990096924956397
    stuck: false
  - slip: 0.052344995296097076
    egp_pa: 2484.428658553192
    power_w: 7.137491254043939
    stuck: false
  - slip: 0.05166743883608177
    egp_pa: 2451.368105438157
    power_w: 7.284487979192446
    stuck: false
  - slip: 0.05112323304216241
    egp_pa: 2423.2956585070006
    power_w: 7.427244821518213
    stuck: false
  - slip: 0.05111555375534138
    egp_pa: 2400.017279262203
    power_w: 7.584222192063502
    stuck: false
  - slip: 0.05068307684741714
    egp_pa: 2381.2413013334412
    power_w: 7.728628358341868
    stuck: false
  - slip: 0.0502957429853729
    egp_pa: 2366.3533378866755
    power_w: 7.89311899407747
    stuck: false
  - slip: 0.050270222762766215
    egp_pa: 2356.1055239571388
    power_w: 8.044968409713048
    stuck: false
  - slip: 0.04994578703133038
    egp_pa: 2349.41312518811
    power_w: 8.208773525190141
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
