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
  - slip: 0.009370133756081738
    egp_pa: 2483.6582849020506
    power_w: 5.044227469102536
    stuck: false
  - slip: 0.008969484849476734
    egp_pa: 2447.291195045481
    power_w: 5.140002477086386
    stuck: false
  - slip: 0.008592394936253448
    egp_pa: 2416.0757455207145
    power_w: 5.2365916230255305
    stuck: false
  - slip: 0.008236135012447854
    egp_pa: 2389.6594413855405
    power_w: 5.33412632680327
    stuck: false
  - slip: 0.007898297722339423
    egp_pa: 2367.754228911772
    power_w: 5.432743162847611
    stuck: false
  - slip: 0.007576741713195543
    egp_pa: 2350.1282658467117
    power_w: 5.5325847443944145
    stuck: false
  - slip: 0.00726954547988801
    egp_pa: 2336.599565876292
    power_w: 5.633800739202689
    stuck: false
  - slip: 0.006974969988510891
    egp_pa: 2327.0311797858226
    power_w: 5.736549023987932
    stuck: false
  - slip: 0.0066914247237484445
    egp_pa: 2321.3276705782946
    power_w: 5.84099699712594
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06528403136281076
    egp_pa: 2479.939127229333
    power_w: 12.966607592343625
    stuck: false
  - slip: 0.06425720133255204
    egp_pa: 2443.604204105693
    power_w: 13.430581692835094
    stuck: false
  - slip: 0.06326336089415564
    egp_pa: 2412.42254891539
    power_w: 13.895005637197793
    stuck: false
  - slip: 0.06229521780382896
    egp_pa: 2386.0416918948135
    power_w: 14.35964307140944
    stuck: false
  - slip: 0.06136719448718058
    egp_pa: 2364.1705506829435
    power_w: 14.825689054619264
    stuck: false
  - slip: 0.06044535237779364
    egp_pa: 2346.5805232321513
    power_w: 15.29068087679837
    stuck: false
  - slip: 0.059590407242199654
    egp_pa: 2333.0817929886216
    power_w: 15.760133735165265
    stuck: false
  - slip: 0.05873203513918527
    egp_pa: 2323.545474168562
    power_w: 16.228344710266917
    stuck: false
  - slip: 0.0579031145586861
    egp_pa: 2317.871350723959
    power_w: 16.698555515427728
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.130266998115342
    egp_pa: 2464.2350008037365
    power_w: 20.631974562375955
    stuck: false
  - slip: 0.12878388262402976
    egp_pa: 2427.8292255809233
    power_w: 21.463296250918297
    stuck: false
  - slip: 0.12731814625941626
    egp_pa: 2396.585364352575
    power_w: 22.293496268589944
    stuck: false
  - slip: 0.12589969505761175
    egp_pa: 2370.137082349885
    power_w: 23.124737497388754
    stuck: false
  - slip: 0.12455461867869687
    egp_pa: 2348.189322160299
    power_w: 23.95828239785924
    stuck: false
  - slip: 0.12319910378124821
    egp_pa: 2330.5245310586665
    power_w: 24.788577495123455
    stuck: false
  - slip: 0.12196626140334484
    egp_pa: 2316.931689871199
    power_w: 25.625599800657863
    stuck: false
  - slip: 0.1207056391924946
    egp_pa: 2307.30243466242
    power_w: 26.458589847326827
    stuck: false
  - slip: 0.11949774788835314
    egp_pa: 2301.5199806452147
    power_w: 27.29393370865418
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.20826148460126906
    egp_pa: 2438.121675729996
    power_w: 27.93911765941695
    stuck: false
  - slip: 0.20658605841542554
    egp_pa: 2401.488735202182
    power_w: 29.130405289522674
    stuck: false
  - slip: 0.20498283978244822
    egp_pa: 2370.014278997881
    power_w: 30.324603291055876
    stuck: false
  - slip: 0.20351020814054235
    egp_pa: 2343.3263732731803
    power_w: 31.518609006827425
    stuck: false
  - slip: 0.20192858643391629
    egp_pa: 2321.182450635196
    power_w: 32.70758049546697
    stuck: false
  - slip: 0.20062006743537608
    egp_pa: 2303.248631034879
    power_w: 33.90712835814551
    stuck: false
  - slip: 0.19924017796730323
    egp_pa: 2289.43461572373
    power_w: 35.09868185278238
    stuck: false
  - slip: 0.19799853758126226
    egp_pa: 2279.5262996372876
    power_w: 36.295396371340686
    stuck: false
  - slip: 0.19666892965065216
    egp_pa: 2273.4956845774823
    power_w: 37.48498046843191
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.30457901146826644
    egp_pa: 2403.630962556541
    power_w: 34.779938145336544
    stuck: false
  - slip: 0.3031507398593815
    egp_pa: 2366.516342004799
    power_w: 36.32567276265874
    stuck: false
  - slip: 0.3020418084765269
    egp_pa: 2334.5355986177574
    power_w: 37.877419509451144
    stuck: false
  - slip: 0.3009836656488054
    egp_pa: 2307.380752270231
    power_w: 39.428575773969065
    stuck: false
  - slip: 0.29993021939010384
    egp_pa: 2284.7686798328887
    power_w: 40.97401562513996
    stuck: false
  - slip: 0.2988632396017765
    egp_pa: 2266.4396595776952
    power_w: 42.51836524347766
    stuck: false
  - slip: 0.29797993345624985
    egp_pa: 2252.174982683464
    power_w: 44.06285181825915
    stuck: false
  - slip: 0.2972563639304678
    egp_pa: 2241.8102581051935
    power_w: 45.61299706155237
    stuck: false
  - slip: 0.29648104311777923
    egp_pa: 2235.302869266869
    power_w: 47.153672053735775
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.43039669073085846
    egp_pa: 2363.0699254664023
    power_w: 41.07662336114994
    stuck: false
  - slip: 0.43036205585019055
    egp_pa: 2324.992983246139
    power_w: 42.97957767234793
    stuck: false
  - slip: 0.430093059338496
    egp_pa: 2292.238012314031
    power_w: 44.8741661459307
    stuck: false
  - slip: 0.4298603574243498
    egp_pa: 2264.371082319548
    power_w: 46.76596597746769
    stuck: false
  - slip: 0.42975058857073273
    egp_pa: 2241.0329848160377
    power_w: 48.65751966737338
    stuck: false
  - slip: 0.4296422557879653
    egp_pa: 2222.0285675116056
    power_w: 50.53966115592574
    stuck: false
  - slip: 0.42981697119848866
    egp_pa: 2207.073113182714
    power_w: 52.428465626087224
    stuck: false
  - slip: 0.4303801915655521
    egp_pa: 2195.998791286744
    power_w: 54.31978800649036
    stuck: false
  - slip: 0.430880361388612
    egp_pa: 2188.769444413366
    power_w: 56.20204517393288
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6361044299728073
    egp_pa: 2318.737369950592
    power_w: 46.8230192379544
    stuck: true
  - slip: 0.6400963193316588
    egp_pa: 2279.4260938674133
    power_w: 49.07269969201531
    stuck: true
  - slip: 0.6438839563393285
    egp_pa: 2245.5637947366404
    power_w: 51.30477904039249
    stuck: true
  - slip: 0.6502745536601767
    egp_pa: 2216.4624548022302
    power_w: 53.55430605589588
    stuck: true
  - slip: 0.659046315722664
    egp_pa: 2192.1881103668966
    power_w: 55.77376548426965
    stuck: true
  - slip: 1.0
    egp_pa: 2359.8420237017413
    power_w: 51.25857210708859
    stuck: true
  - slip: 1.0
    egp_pa: 2382.1407027375662
    power_w: 49.19601673361057
    stuck: true
  - slip: 1.0
    egp_pa: 2388.9035451201416
    power_w: 48.660361457526555
    stuck: true
  - slip: 1.0
    egp_pa: 2392.9131161254227
    power_w: 48.7775610483258
    stuck: true
  winner_radius_m: null
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.01304596923831614
    egp_pa: 2486.8296390912
    power_w: 5.336580708034292
    stuck: false
  - slip: 0.012538201699338149
    egp_pa: 2450.3066378641065
    power_w: 5.439383342027552
    stuck: false
  - slip: 0.012051102889942945
    egp_pa: 2418.950408410587
    power_w: 5.542283167527819
    stuck: false
  - slip: 0.011623793379767216
    egp_pa: 2392.409482388311
    power_w: 5.6494656632306794
    stuck: false
  - slip: 0.011191981029853533
    egp_pa: 2370.3899478769144
    power_w: 5.754193238967809
    stuck: false
  - slip: 0.010830715098974174
    egp_pa: 2352.664619077588
    power_w: 5.865885062056271
    stuck: false
  - slip: 0.010453432457445089
    egp_pa: 2339.0451049566304
    power_w: 5.974779973607303
    stuck: false
  - slip: 0.010097238141824371
    egp_pa: 2329.392659153785
    power_w: 6.086040546050896
    stuck: false
  - slip: 0.009763460543991409
    egp_pa: 2323.6141100794257
    power_w: 6.201337668111568
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.022589458000924777
    egp_pa: 2495.321235036034
    power_w: 6.187610322511466
    stuck: false
  - slip: 0.02182176073049895
    egp_pa: 2458.3638510364194
    power_w: 6.312157125626021
    stuck: false
  - slip: 0.02121970895252362
    egp_pa: 2426.637478803843
    power_w: 6.445275160509015
    stuck: false
  - slip: 0.020528092273270262
    egp_pa: 2399.745659180855
    power_w: 6.568697313239997
    stuck: false
  - slip: 0.019937321084816145
    egp_pa: 2377.4082324273563
    power_w: 6.7017505877986965
    stuck: false
  - slip: 0.01939534733625625
    egp_pa: 2359.4036160286128
    power_w: 6.83654776120422
    stuck: false
  - slip: 0.01890881173847533
    egp_pa: 2345.5247245133273
    power_w: 6.977953901112649
    stuck: false
  - slip: 0.018366732639783532
    egp_pa: 2335.6418962871007
    power_w: 7.112075089855944
    stuck: false
  - slip: 0.017950080497683225
    egp_pa: 2329.664809462811
    power_w: 7.257892941112445
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03811233975604628
    egp_pa: 2507.887457740413
    power_w: 7.613868751630489
    stuck: false
  - slip: 0.03702193562245857
    egp_pa: 2470.2870570254554
    power_w: 7.77356654336099
    stuck: false
  - slip: 0.03605103021114587
    egp_pa: 2437.993339402962
    power_w: 7.94391466692974
    stuck: false
  - slip: 0.03513705325962052
    egp_pa: 2410.5567918793017
    power_w: 8.11051066170829
    stuck: false
  - slip: 0.034197970599455625
    egp_pa: 2387.755435413213
    power_w: 8.280213250155004
    stuck: false
  - slip: 0.03353434413763396
    egp_pa: 2369.334873657374
    power_w: 8.464787931458053
    stuck: false
  - slip: 0.03272099539677963
    egp_pa: 2355.0624547285584
    power_w: 8.639988443775916
    stuck: false
  - slip: 0.032115968329963544
    egp_pa: 2344.8373974623555
    power_w: 8.82670865454824
    stuck: false
  - slip: 0.031412016523741614
    egp_pa: 2338.5356093316846
    power_w: 9.011993870436056
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.060512713724744295
    egp_pa: 2523.622053881971
    power_w: 9.64203080210659
    stuck: false
  - slip: 0.05911358340365871
    egp_pa: 2485.2236416993333
    power_w: 9.869662016859888
    stuck: false
  - slip: 0.05771552091781653
    egp_pa: 2452.1485365778626
    power_w: 10.081559946040874
    stuck: false
  - slip: 0.05602925392596899
    egp_pa: 2424.0019330063137
    power_w: 10.292272567000747
    stuck: false
  - slip: 0.05500004828343898
    egp_pa: 2400.6542640529356
    power_w: 10.522676153323903
    stuck: false
  - slip: 0.05394971524253619
    egp_pa: 2381.725302228194
    power_w: 10.76482295092292
    stuck: false
  - slip: 0.053099968329865695
    egp_pa: 2367.0674413575266
    power_w: 11.003870487736323
    stuck: false
  - slip: 0.05202036702003183
    egp_pa: 2356.3359852462154
    power_w: 11.251263549509256
    stuck: false
  - slip: 0.05092626074287162
    egp_pa: 2349.638729699831
    power_w: 11.48396116659246
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.02187238262488411
    egp_pa: 2483.658348250882
    power_w: 1.4613204595578166
    stuck: false
  - slip: 0.021055338519917085
    egp_pa: 2447.2912573888693
    power_w: 1.4907858836982162
    stuck: false
  - slip: 0.020299153256396946
    egp_pa: 2416.075807214043
    power_w: 1.5206283403739316
    stuck: false
  - slip: 0.01959733954578842
    egp_pa: 2389.6595025480538
    power_w: 1.5508998152185651
    stuck: false
  - slip: 0.01894428378933418
    egp_pa: 2367.7542900252893
    power_w: 1.5816539395273101
    stuck: false
  - slip: 0.01833510690493161
    egp_pa: 2350.1283271704488
    power_w: 1.61294647145622
    stuck: false
  - slip: 0.01776554350128784
    egp_pa: 2336.5996275362963
    power_w: 1.6448358035490465
    stuck: false
  - slip: 0.017231847070895066
    egp_pa: 2327.031242124374
    power_w: 1.677383506032194
    stuck: false
  - slip: 0.016730711236433594
    egp_pa: 2321.327733820552
    power_w: 1.7106549182919597
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16560962528775697
    egp_pa: 2479.936980543098
    power_w: 9.060759321014004
    stuck: false
  - slip: 0.16333724576941683
    egp_pa: 2443.595049159704
    power_w: 9.454874625663056
    stuck: false
  - slip: 0.16104599900812655
    egp_pa: 2412.4076497108226
    power_w: 9.846589480806307
    stuck: false
  - slip: 0.15880315497938027
    egp_pa: 2386.0202890311907
    power_w: 10.239501248554593
    stuck: false
  - slip: 0.15662216214140778
    egp_pa: 2364.142386053741
    power_w: 10.633727442444926
    stuck: false
  - slip: 0.15441669842514075
    egp_pa: 2346.5457989030197
    power_w: 11.025440560368564
    stuck: false
  - slip: 0.1522974561806016
    egp_pa: 2333.0442669578288
    power_w: 11.420824969553868
    stuck: false
  - slip: 0.15016421648863493
    egp_pa: 2323.5027397653944
    power_w: 11.81344348839119
    stuck: false
  - slip: 0.14807979993261103
    egp_pa: 2317.823935436198
    power_w: 12.207727303655846
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.32516410779700095
    egp_pa: 2465.0750231457423
    power_w: 16.188913865361176
    stuck: false
  - slip: 0.3221280485828761
    egp_pa: 2428.5698541302677
    power_w: 16.95136707634321
    stuck: false
  - slip: 0.3190203831482203
    egp_pa: 2397.2285855479427
    power_w: 17.71308120114879
    stuck: false
  - slip: 0.3158793330752919
    egp_pa: 2370.693701629461
    power_w: 18.47537851528932
    stuck: false
  - slip: 0.31267659332072495
    egp_pa: 2348.6764656343985
    power_w: 19.237128400565275
    stuck: false
  - slip: 0.30938902983822664
    egp_pa: 2330.9444454237428
    power_w: 19.99722916833162
    stuck: false
  - slip: 0.3059663505731924
    egp_pa: 2317.3154695182016
    power_w: 20.75156791869355
    stuck: false
  - slip: 0.3027982902131044
    egp_pa: 2307.6154756397777
    power_w: 21.51478402868114
    stuck: false
  - slip: 0.29948748493797
    egp_pa: 2301.785016043282
    power_w: 22.27369894502539
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009837228359358
    egp_pa: 2442.708156220053
    power_w: 22.595102062636336
    stuck: false
  - slip: 0.49876097485914267
    egp_pa: 2405.5923329395814
    power_w: 23.73881215070008
    stuck: false
  - slip: 0.49614477449225625
    egp_pa: 2373.7019901236013
    power_w: 24.877969759228687
    stuck: false
  - slip: 0.4930025485242607
    egp_pa: 2346.6844355545345
    power_w: 26.009777240131427
    stuck: false
  - slip: 0.48986091395339
    egp_pa: 2324.19159469067
    power_w: 27.146967293196916
    stuck: false
  - slip: 0.4863853439313242
    egp_pa: 2306.00733992376
    power_w: 28.275441844362327
    stuck: false
  - slip: 0.4828169427352715
    egp_pa: 2291.9291039149416
    power_w: 29.40548508955963
    stuck: false
  - slip: 0.47891704467436264
    egp_pa: 2281.828242819655
    power_w: 30.5315168105949
    stuck: false
  - slip: 0.4751307611170779
    egp_pa: 2275.5606160424195
    power_w: 31.659916978399032
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6592874312040791
    egp_pa: 2438.1054622661345
    power_w: 27.38281533177665
    stuck: true
  - slip: 0.6692560491650227
    egp_pa: 2396.4025121363707
    power_w: 29.06071004742202
    stuck: true
  - slip: 0.6782723239754413
    egp_pa: 2356.471903562778
    power_w: 30.73015660293052
    stuck: true
  - slip: 0.6887263781966145
    egp_pa: 2319.5738155166996
    power_w: 32.471526904196516
    stuck: true
  - slip: 0.6922611236476793
    egp_pa: 2294.482642148435
    power_w: 34.10604224672816
    stuck: true
  - slip: 0.6898704407504593
    egp_pa: 2275.359928375617
    power_w: 35.61371482310975
    stuck: true
  - slip: 0.6871211093781245
    egp_pa: 2260.3835941060697
    power_w: 37.11637827945721
    stuck: true
  - slip: 0.6839813872993085
    egp_pa: 2249.402562903623
    power_w: 38.61666927437716
    stuck: true
  - slip: 0.6803883597606292
    egp_pa: 2242.315211158492
    power_w: 40.11176650330738
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.65388998651246
    egp_pa: 2518.731616573375
    power_w: 28.345757737157943
    stuck: true
  - slip: 0.6607612704534424
    egp_pa: 2489.8734749840114
    power_w: 30.003441077095363
    stuck: true
  - slip: 0.6682494921082558
    egp_pa: 2472.3321927234447
    power_w: 31.79843642182849
    stuck: true
  - slip: 0.6777276644092215
    egp_pa: 2444.7291369016584
    power_w: 33.60123062061332
    stuck: true
  - slip: 0.680068553937415
    egp_pa: 2440.4841663302927
    power_w: 35.208209416700825
    stuck: true
  - slip: 0.6994754972301364
    egp_pa: 2377.969434391691
    power_w: 37.28909110841094
    stuck: true
  - slip: 0.7057327336652323
    egp_pa: 2369.247283649383
    power_w: 39.04600003818905
    stuck: true
  - slip: 0.6853701421342233
    egp_pa: 2455.0490458117342
    power_w: 40.24390361158731
    stuck: true
  - slip: 0.7079295651180146
    egp_pa: 2403.6738822152497
    power_w: 42.544193993875936
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 2618.184563768401
    power_w: 24.888916259341464
    stuck: true
  - slip: 1.0
    egp_pa: 2576.9884640692026
    power_w: 25.71878868273219
    stuck: true
  - slip: 1.0
    egp_pa: 2543.3159910632103
    power_w: 26.594868141046476
    stuck: true
  - slip: 1.0
    egp_pa: 2512.05778338395
    power_w: 27.548345826505972
    stuck: true
  - slip: 1.0
    egp_pa: 2489.9015425883445
    power_w: 28.418170965617456
    stuck: true
  - slip: 1.0
    egp_pa: 2472.29101624028
    power_w: 29.141726010781145
    stuck: true
  - slip: 1.0
    egp_pa: 2461.538108904469
    power_w: 30.078293825029853
    stuck: true
  - slip: 1.0
    egp_pa: 2447.345108728936
    power_w: 31.11788338437645
    stuck: true
  - slip: 1.0
    egp_pa: 2441.313437685658
    power_w: 32.043998230989274
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028692908742404006
    egp_pa: 2486.3522838177464
    power_w: 1.7512607268069584
    stuck: false
  - slip: 0.027662213785092826
    egp_pa: 2449.8519134633952
    power_w: 1.7886264006575665
    stuck: false
  - slip: 0.026650478768343377
    egp_pa: 2418.518217222158
    power_w: 1.821041878298842
    stuck: false
  - slip: 0.025682564714147888
    egp_pa: 2391.9951192636954
    power_w: 1.8527780914144487
    stuck: false
  - slip: 0.024841294284513395
    egp_pa: 2369.9941708965216
    power_w: 1.887666256368643
    stuck: false
  - slip: 0.024171920654504086
    egp_pa: 2352.2832231643733
    power_w: 1.9318751915306827
    stuck: false
  - slip: 0.023390525733740886
    egp_pa: 2338.6779607488675
    power_w: 1.9651181739994659
    stuck: false
  - slip: 0.022732660100014634
    egp_pa: 2329.040171973606
    power_w: 2.006320828050435
    stuck: false
  - slip: 0.022097844333693873
    egp_pa: 2323.273079438839
    power_w: 2.0452714198912196
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.049042881218233504
    egp_pa: 2494.0547221446673
    power_w: 2.6845945728674407
    stuck: false
  - slip: 0.04713210555328087
    egp_pa: 2457.1800734574203
    power_w: 2.725910990232894
    stuck: false
  - slip: 0.045580005809510195
    egp_pa: 2425.517987031769
    power_w: 2.7758949665092
    stuck: false
  - slip: 0.04391049381078008
    egp_pa: 2398.6734551667864
    power_w: 2.8220869626604332
    stuck: false
  - slip: 0.04258071482994139
    egp_pa: 2376.4286996440774
    power_w: 2.872936780898859
    stuck: false
  - slip: 0.04128517450359628
    egp_pa: 2358.4631753953113
    power_w: 2.9268131127694033
    stuck: false
  - slip: 0.039998476384511795
    egp_pa: 2344.6487112173486
    power_w: 2.974001697047409
    stuck: false
  - slip: 0.038968165641239255
    egp_pa: 2334.8216925491133
    power_w: 3.0303499371018594
    stuck: false
  - slip: 0.03801733980919661
    egp_pa: 2328.893379258633
    power_w: 3.0959906541080833
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08622731290182262
    egp_pa: 2506.588552072117
    power_w: 4.3861144026313355
    stuck: false
  - slip: 0.08277984947917391
    egp_pa: 2469.1136242681846
    power_w: 4.442280359125513
    stuck: false
  - slip: 0.07954383212050341
    egp_pa: 2436.9774842775555
    power_w: 4.4891946261474684
    stuck: false
  - slip: 0.07665756713153637
    egp_pa: 2409.6711748067623
    power_w: 4.554548113659834
    stuck: false
  - slip: 0.07419971295854821
    egp_pa: 2387.1016625992097
    power_w: 4.62236122457738
    stuck: false
  - slip: 0.07192183206778444
    egp_pa: 2368.796396710182
    power_w: 4.699372045313824
    stuck: false
  - slip: 0.06959938196118122
    egp_pa: 2354.700171128963
    power_w: 4.7628763829930545
    stuck: false
  - slip: 0.06770279648453172
    egp_pa: 2344.553410700553
    power_w: 4.851223654128665
    stuck: false
  - slip: 0.0657507840663865
    egp_pa: 2338.402085857426
    power_w: 4.923388400099983
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.14939418869598234
    egp_pa: 2543.8020122646044
    power_w: 7.116696878228412
    stuck: false
  - slip: 0.1431619164041464
    egp_pa: 2507.293425850989
    power_w: 7.180218527448545
    stuck: false
  - slip: 0.13711294006610245
    egp_pa: 2477.7787859740247
    power_w: 7.219531258449448
    stuck: false
  - slip: 0.13099018560309175
    egp_pa: 2449.220044557715
    power_w: 7.288643405565688
    stuck: false
  - slip: 0.1270907960360161
    egp_pa: 2428.84008275927
    power_w: 7.390796778641712
    stuck: false
  - slip: 0.12237341839921163
    egp_pa: 2410.043898216981
    power_w: 7.462241042160402
    stuck: false
  - slip: 0.11848487717705003
    egp_pa: 2399.9766483381604
    power_w: 7.533234637733516
    stuck: false
  - slip: 0.11539920085673826
    egp_pa: 2387.8283439836164
    power_w: 7.665816968363184
    stuck: false
  - slip: 0.11249369991792034
    egp_pa: 2384.008662931552
    power_w: 7.765764038145463
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348165808014405
    egp_pa: 2483.658346159481
    power_w: 0.7724765206112187
    stuck: false
  - slip: 0.008050176565041447
    egp_pa: 2447.2912556595466
    power_w: 0.7879172817411809
    stuck: false
  - slip: 0.007775648235641862
    egp_pa: 2416.0758058193087
    power_w: 0.8035895103964595
    stuck: false
  - slip: 0.00752211772102486
    egp_pa: 2389.659501660282
    power_w: 0.81952108381338
    stuck: false
  - slip: 0.007287460553597352
    egp_pa: 2367.7542894266603
    power_w: 0.8357406943957695
    stuck: false
  - slip: 0.007069835550949314
    egp_pa: 2350.128326846207
    power_w: 0.8522781060982835
    stuck: false
  - slip: 0.006867639880611839
    egp_pa: 2336.5996274739523
    power_w: 0.8691644052796612
    stuck: false
  - slip: 0.00667947257316814
    egp_pa: 2327.0312423145115
    power_w: 0.8864322787978395
    stuck: false
  - slip: 0.006504104592196986
    egp_pa: 2321.327734256061
    power_w: 0.9041163118749316
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11909110914726095
    egp_pa: 2479.9194726544233
    power_w: 8.425891012932201
    stuck: false
  - slip: 0.11780123714140228
    egp_pa: 2443.587100641645
    power_w: 8.803095448086662
    stuck: false
  - slip: 0.11656604201750942
    egp_pa: 2412.404186453683
    power_w: 9.18201656043566
    stuck: false
  - slip: 0.11535035572362036
    egp_pa: 2386.0211394932417
    power_w: 9.561879493111562
    stuck: false
  - slip: 0.11411084508868503
    egp_pa: 2364.1524162447113
    power_w: 9.939127520784094
    stuck: false
  - slip: 0.11295094195964743
    egp_pa: 2346.5560312977905
    power_w: 10.318900997154934
    stuck: false
  - slip: 0.11172774653419792
    egp_pa: 2333.064529974002
    power_w: 10.694602311817913
    stuck: false
  - slip: 0.11058711472996442
    egp_pa: 2323.5256983136687
    power_w: 11.073869379301541
    stuck: false
  - slip: 0.10946313691286629
    egp_pa: 2317.8507148132644
    power_w: 11.452694699435634
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.25346684492312416
    egp_pa: 2464.5623703926826
    power_w: 15.687159061922841
    stuck: false
  - slip: 0.2517347209723106
    egp_pa: 2428.120548427262
    power_w: 16.43043777545307
    stuck: false
  - slip: 0.2499717088720508
    egp_pa: 2396.840784115847
    power_w: 17.174532419632477
    stuck: false
  - slip: 0.24812694870008056
    egp_pa: 2370.364965266054
    power_w: 17.91202294131241
    stuck: false
  - slip: 0.2463890199353763
    egp_pa: 2348.3889469259498
    power_w: 18.655096715594166
    stuck: false
  - slip: 0.24458808599700096
    egp_pa: 2330.696864407672
    power_w: 19.3953749768122
    stuck: false
  - slip: 0.2428485107718311
    egp_pa: 2317.0857536903636
    power_w: 20.13627158337023
    stuck: false
  - slip: 0.24102106522884162
    egp_pa: 2307.4390992057583
    power_w: 20.872300131694736
    stuck: false
  - slip: 0.23922955700755674
    egp_pa: 2301.6452994109286
    power_w: 21.607546478596912
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.42417719559752715
    egp_pa: 2440.3703895384547
    power_w: 22.346217379490096
    stuck: false
  - slip: 0.42329189240484083
    egp_pa: 2403.5034915607025
    power_w: 23.454588167326158
    stuck: false
  - slip: 0.42200359201268084
    egp_pa: 2371.8583855242687
    power_w: 24.555054518453023
    stuck: false
  - slip: 0.4209418114496189
    egp_pa: 2344.9909058269177
    power_w: 25.66353820096905
    stuck: false
  - slip: 0.41945443340555505
    egp_pa: 2322.6905444694926
    power_w: 26.758715773546037
    stuck: false
  - slip: 0.41789401738511645
    egp_pa: 2304.67094243768
    power_w: 27.858720646154296
    stuck: false
  - slip: 0.416391485923917
    egp_pa: 2290.7335537715185
    power_w: 28.9529411320019
    stuck: false
  - slip: 0.4147692097568329
    egp_pa: 2280.75547517563
    power_w: 30.04910217064228
    stuck: false
  - slip: 0.4135037485981825
    egp_pa: 2274.5771307629093
    power_w: 31.149348964707258
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6496939365978222
    egp_pa: 2419.993069866921
    power_w: 27.921601039014398
    stuck: true
  - slip: 0.6617948280644655
    egp_pa: 2373.484073154457
    power_w: 29.506507577744987
    stuck: true
  - slip: 0.6692188137734197
    egp_pa: 2340.9884091081503
    power_w: 31.052432422536107
    stuck: true
  - slip: 0.671023640385426
    egp_pa: 2313.772787636666
    power_w: 32.50273728690217
    stuck: true
  - slip: 0.6724361810104806
    egp_pa: 2290.3575616758767
    power_w: 33.948509853146405
    stuck: true
  - slip: 0.6747493249723361
    egp_pa: 2273.2690170920237
    power_w: 35.40268360621197
    stuck: true
  - slip: 0.6757030982474138
    egp_pa: 2258.276902462607
    power_w: 36.840246057468576
    stuck: true
  - slip: 0.6772961607436652
    egp_pa: 2248.452470599855
    power_w: 38.28092116034033
    stuck: true
  - slip: 0.678426836725846
    egp_pa: 2241.651187304106
    power_w: 39.710538991729365
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6490191569719741
    egp_pa: 2521.5981280133924
    power_w: 28.664362285313167
    stuck: true
  - slip: 0.6561198510093067
    egp_pa: 2495.8626241200204
    power_w: 30.18067787776627
    stuck: true
  - slip: 0.6650030073823486
    egp_pa: 2466.0621728378137
    power_w: 31.74614694205519
    stuck: true
  - slip: 0.6720398094324853
    egp_pa: 2445.8174996425905
    power_w: 33.279248327805774
    stuck: true
  - slip: 0.6813440966263032
    egp_pa: 2429.6555258570197
    power_w: 34.886422757164375
    stuck: true
  - slip: 0.6908846134976163
    egp_pa: 2412.9523254620717
    power_w: 36.49438984368342
    stuck: true
  - slip: 0.7030929256539663
    egp_pa: 2380.0816456170623
    power_w: 38.135011848261186
    stuck: true
  - slip: 0.7013468129915074
    egp_pa: 2402.8834723084783
    power_w: 39.47590949216099
    stuck: true
  - slip: 0.6904514300636729
    egp_pa: 2449.355059621049
    power_w: 40.621892811266775
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 2657.9339934236323
    power_w: 24.616875202681967
    stuck: true
  - slip: 1.0
    egp_pa: 2617.424311785763
    power_w: 25.53388111980686
    stuck: true
  - slip: 1.0
    egp_pa: 2577.281583235745
    power_w: 26.31194158273672
    stuck: true
  - slip: 1.0
    egp_pa: 2548.3679630201505
    power_w: 27.168555459227385
    stuck: true
  - slip: 1.0
    egp_pa: 2520.890605990883
    power_w: 28.04217897577875
    stuck: true
  - slip: 1.0
    egp_pa: 2498.089686497816
    power_w: 28.806776648164202
    stuck: true
  - slip: 1.0
    egp_pa: 2484.98203819506
    power_w: 29.624114831302784
    stuck: true
  - slip: 1.0
    egp_pa: 2475.9814345800864
    power_w: 30.558535153459076
    stuck: true
  - slip: 1.0
    egp_pa: 2464.739017194686
    power_w: 31.475298296724244
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013335227945831798
    egp_pa: 2486.3776159942977
    power_w: 1.041049800461308
    stuck: false
  - slip: 0.012905125283575292
    egp_pa: 2449.878952696394
    power_w: 1.0624346824064792
    stuck: false
  - slip: 0.012475484385644033
    egp_pa: 2418.5454048193474
    power_w: 1.0818414809658814
    stuck: false
  - slip: 0.01210806950074166
    egp_pa: 2392.018898843105
    power_w: 1.1049966677599543
    stuck: false
  - slip: 0.011767487541848932
    egp_pa: 2370.015601810019
    power_w: 1.1286815716956455
    stuck: false
  - slip: 0.011514662665270315
    egp_pa: 2352.303085467224
    power_w: 1.1565110342748732
    stuck: false
  - slip: 0.011180787922403653
    egp_pa: 2338.6946145375823
    power_w: 1.1768297487093624
    stuck: false
  - slip: 0.010884673336722368
    egp_pa: 2329.0536440134947
    power_w: 1.1986813653478152
    stuck: false
  - slip: 0.010679170302747884
    egp_pa: 2323.288160572593
    power_w: 1.2269807702621467
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028112951107747086
    egp_pa: 2493.955150346131
    power_w: 1.877068404035373
    stuck: false
  - slip: 0.027221803879003095
    egp_pa: 2457.0606367602595
    power_w: 1.9200836760049296
    stuck: false
  - slip: 0.026457929268103312
    egp_pa: 2425.4068771489624
    power_w: 1.9564151205255886
    stuck: false
  - slip: 0.025803641073113087
    egp_pa: 2398.581617342825
    power_w: 2.0048537745877377
    stuck: false
  - slip: 0.025050804874112504
    egp_pa: 2376.312515661206
    power_w: 2.0351788295343516
    stuck: false
  - slip: 0.02447192815271411
    egp_pa: 2358.352417573255
    power_w: 2.088912129275565
    stuck: false
  - slip: 0.02378131482991075
    egp_pa: 2344.522393918488
    power_w: 2.121920541853627
    stuck: false
  - slip: 0.023398060788160518
    egp_pa: 2334.703943864787
    power_w: 2.1741087506204604
    stuck: false
  - slip: 0.022855718546028178
    egp_pa: 2328.7548282233433
    power_w: 2.218586753236741
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05505496796149273
    egp_pa: 2507.885733435333
    power_w: 3.3807141826558955
    stuck: false
  - slip: 0.05311585547599041
    egp_pa: 2472.1614081635457
    power_w: 3.4433860096965736
    stuck: false
  - slip: 0.05169585645562014
    egp_pa: 2442.0144170653875
    power_w: 3.5116270060385113
    stuck: false
  - slip: 0.05012565713324051
    egp_pa: 2414.7474396288344
    power_w: 3.580017485786521
    stuck: false
  - slip: 0.04889698298111029
    egp_pa: 2392.895433981684
    power_w: 3.6523049290667644
    stuck: false
  - slip: 0.04731594422166165
    egp_pa: 2375.4636711131157
    power_w: 3.715288594502936
    stuck: false
  - slip: 0.04690751673854613
    egp_pa: 2363.348505637088
    power_w: 3.804949174210077
    stuck: false
  - slip: 0.0455761497713742
    egp_pa: 2353.9054450633325
    power_w: 3.877966024658112
    stuck: false
  - slip: 0.044748293940713134
    egp_pa: 2348.6449074493057
    power_w: 3.9617660105206256
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10089399043169851
    egp_pa: 2558.7007091697606
    power_w: 5.737310124177338
    stuck: false
  - slip: 0.09787102038426583
    egp_pa: 2523.082629065606
    power_w: 5.83021478691476
    stuck: false
  - slip: 0.09443562945059301
    egp_pa: 2490.3018214319663
    power_w: 5.921542305478049
    stuck: false
  - slip: 0.09147350244653484
    egp_pa: 2463.5735786182277
    power_w: 6.008407643111479
    stuck: false
  - slip: 0.08906006013894734
    egp_pa: 2441.9853333515553
    power_w: 6.112848352459197
    stuck: false
  - slip: 0.08683195077226842
    egp_pa: 2423.5424759402267
    power_w: 6.213651321727632
    stuck: false
  - slip: 0.08529458592043215
    egp_pa: 2411.324453588803
    power_w: 6.341502613595646
    stuck: false
  - slip: 0.0829290599850397
    egp_pa: 2403.260652814319
    power_w: 6.440912939505706
    stuck: false
  - slip: 0.08157125615935319
    egp_pa: 2397.716458664924
    power_w: 6.575322345796254
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.0038814268482542016
    egp_pa: 2483.6583245601637
    power_w: 2.5863392206627664
    stuck: false
  - slip: 0.003977638556351934
    egp_pa: 2447.2912359303114
    power_w: 2.6118386636390563
    stuck: false
  - slip: 0.004062436441358467
    egp_pa: 2416.075787559989
    power_w: 2.6367836961717974
    stuck: false
  - slip: 0.004137690835766043
    egp_pa: 2389.659484777279
    power_w: 2.6611999440417495
    stuck: false
  - slip: 0.004204952785374204
    egp_pa: 2367.754273720082
    power_w: 2.685111510975216
    stuck: false
  - slip: 0.004265516500627055
    egp_pa: 2350.128311809118
    power_w: 2.708541049264904
    stuck: false
  - slip: 0.0043204650597313205
    egp_pa: 2336.5996132756623
    power_w: 2.731509840982219
    stuck: false
  - slip: 0.004370714705520064
    egp_pa: 2327.0312288592027
    power_w: 2.754037876476994
    stuck: false
  - slip: 0.004417042308825274
    egp_pa: 2321.327721381206
    power_w: 2.77614393899949
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.056349871528958484
    egp_pa: 2479.955540347312
    power_w: 10.443087914378605
    stuck: false
  - slip: 0.05650411826864014
    egp_pa: 2443.626954424721
    power_w: 10.82993078858935
    stuck: false
  - slip: 0.056700566106214746
    egp_pa: 2412.4435774368753
    power_w: 11.219889058274141
    stuck: false
  - slip: 0.056862400880055834
    egp_pa: 2386.064364422032
    power_w: 11.60669380583156
    stuck: false
  - slip: 0.05705340174760159
    egp_pa: 2364.191919101835
    power_w: 11.994922879920528
    stuck: false
  - slip: 0.05722203176019203
    egp_pa: 2346.6007150422106
    power_w: 12.379539336897965
    stuck: false
  - slip: 0.05738369214940151
    egp_pa: 2333.107073021654
    power_w: 12.762678904293876
    stuck: false
  - slip: 0.05757787803479177
    egp_pa: 2323.5698115536497
    power_w: 13.147847963214875
    stuck: false
  - slip: 0.05776873237428783
    egp_pa: 2317.896801410017
    power_w: 13.530197613038984
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.11756470411866837
    egp_pa: 2464.2228588961134
    power_w: 18.061879370462453
    stuck: false
  - slip: 0.11811534080796056
    egp_pa: 2427.8303591655103
    power_w: 18.812080349070264
    stuck: false
  - slip: 0.11865289190861594
    egp_pa: 2396.5936050478945
    power_w: 19.560736079366492
    stuck: false
  - slip: 0.1191690132729305
    egp_pa: 2370.1593976830086
    power_w: 20.306834813667088
    stuck: false
  - slip: 0.11974128635470817
    egp_pa: 2348.2194536896295
    power_w: 21.055486163895633
    stuck: false
  - slip: 0.12031884899073068
    egp_pa: 2330.5560194108325
    power_w: 21.799227028582113
    stuck: false
  - slip: 0.12088190741574512
    egp_pa: 2316.9843925765945
    power_w: 22.542720643710574
    stuck: false
  - slip: 0.12154441039669124
    egp_pa: 2307.3443210667137
    power_w: 23.288568003215538
    stuck: false
  - slip: 0.12214097419925536
    egp_pa: 2301.577162138257
    power_w: 24.0256734185663
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19132318528053113
    egp_pa: 2438.062319992876
    power_w: 25.3372319535875
    stuck: false
  - slip: 0.19275576156030194
    egp_pa: 2401.442892548259
    power_w: 26.44646900566348
    stuck: false
  - slip: 0.19413536460527156
    egp_pa: 2370.0042906361505
    power_w: 27.547967383923055
    stuck: false
  - slip: 0.19551123216524705
    egp_pa: 2343.3666387748685
    power_w: 28.645271452338967
    stuck: false
  - slip: 0.19698968514840964
    egp_pa: 2321.2115012426825
    power_w: 29.74779202983199
    stuck: false
  - slip: 0.19840882099003418
    egp_pa: 2303.341751918102
    power_w: 30.844152182246184
    stuck: false
  - slip: 0.19989452322050064
    egp_pa: 2289.548187439122
    power_w: 31.936060798467388
    stuck: false
  - slip: 0.20160933126212877
    egp_pa: 2279.6437174199095
    power_w: 33.03661711884113
    stuck: false
  - slip: 0.20323390239757844
    egp_pa: 2273.6059465239136
    power_w: 34.12743789732296
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.28261099426057057
    egp_pa: 2403.438161859622
    power_w: 32.169479848546025
    stuck: false
  - slip: 0.28558905000275825
    egp_pa: 2366.36822175725
    power_w: 33.62009832213606
    stuck: false
  - slip: 0.288529218130887
    egp_pa: 2334.5039568285897
    power_w: 35.06587073096067
    stuck: false
  - slip: 0.2914427407271791
    egp_pa: 2307.4657079747585
    power_w: 36.50760772698664
    stuck: false
  - slip: 0.2942984767706593
    egp_pa: 2284.9600273802257
    power_w: 37.942907867928014
    stuck: false
  - slip: 0.29761909404819287
    egp_pa: 2266.623865022335
    power_w: 39.38871277653776
    stuck: false
  - slip: 0.30054227929495375
    egp_pa: 2252.478848490715
    power_w: 40.81037634522608
    stuck: false
  - slip: 0.3038737138029121
    egp_pa: 2242.1568670556853
    power_w: 42.24947773125861
    stuck: false
  - slip: 0.3073540094857791
    egp_pa: 2235.6380906798927
    power_w: 43.68466032755806
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.40094058326376497
    egp_pa: 2362.567439645096
    power_w: 38.46259439011651
    stuck: false
  - slip: 0.4062705860473672
    egp_pa: 2324.774287495746
    power_w: 40.239460318817066
    stuck: false
  - slip: 0.4115740684108422
    egp_pa: 2292.2353857117346
    power_w: 42.01138022027003
    stuck: false
  - slip: 0.4169094195494761
    egp_pa: 2264.525242472364
    power_w: 43.782904409706994
    stuck: false
  - slip: 0.4221501766787443
    egp_pa: 2241.3762474632094
    power_w: 45.54680554001415
    stuck: false
  - slip: 0.4277114028714848
    egp_pa: 2222.4680122662107
    power_w: 47.30836491753165
    stuck: false
  - slip: 0.4330641811110982
    egp_pa: 2207.6768537971984
    power_w: 49.062386097018035
    stuck: false
  - slip: 0.43866972437954804
    egp_pa: 2196.7957845050532
    power_w: 50.80936843430122
    stuck: false
  - slip: 0.4449423864546053
    egp_pa: 2189.5831524453056
    power_w: 52.57316235749855
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826403058742629
    egp_pa: 2317.8995639396194
    power_w: 44.13405309227823
    stuck: false
  - slip: 0.592801505555566
    egp_pa: 2278.9920702576414
    power_w: 46.230675572205314
    stuck: false
  - slip: 0.6023170170110116
    egp_pa: 2245.5869449291445
    power_w: 48.29863641631656
    stuck: false
  - slip: 0.6128839651813601
    egp_pa: 2216.9466107897015
    power_w: 50.37944790502922
    stuck: false
  - slip: 0.6238490830870332
    egp_pa: 2192.925471308776
    power_w: 52.44314825126041
    stuck: false
  - slip: 0.6364364086473199
    egp_pa: 2173.0760573210227
    power_w: 54.52617636767511
    stuck: false
  - slip: 1.0
    egp_pa: 2432.2404170049713
    power_w: 45.97896467951326
    stuck: true
  - slip: 1.0
    egp_pa: 2431.548988538126
    power_w: 45.008811441826886
    stuck: true
  - slip: 1.0
    egp_pa: 2432.298408861585
    power_w: 44.897655899655255
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.0072616140388753955
    egp_pa: 2486.801480486393
    power_w: 2.866267801383447
    stuck: false
  - slip: 0.0073211840831931
    egp_pa: 2450.27209724099
    power_w: 2.9023843593058847
    stuck: false
  - slip: 0.007349429430411002
    egp_pa: 2418.9099263770536
    power_w: 2.9345631988586165
    stuck: false
  - slip: 0.007359867892607637
    egp_pa: 2392.359363294934
    power_w: 2.9631004885660537
    stuck: false
  - slip: 0.00738877311002292
    egp_pa: 2370.332932034518
    power_w: 2.9980517902346238
    stuck: false
  - slip: 0.0074118322202536835
    egp_pa: 2352.5993674585056
    power_w: 3.030039886529309
    stuck: false
  - slip: 0.007413522024762517
    egp_pa: 2338.9690755458246
    power_w: 3.0579072493977053
    stuck: false
  - slip: 0.007438854420780708
    egp_pa: 2329.315125098318
    power_w: 3.0879353938286584
    stuck: false
  - slip: 0.007467963247180738
    egp_pa: 2323.5324112806334
    power_w: 3.119132310675843
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.016374630344845726
    egp_pa: 2495.2024601578873
    power_w: 3.6885178338957076
    stuck: false
  - slip: 0.01624162090707924
    egp_pa: 2458.2059762435574
    power_w: 3.7455943295316465
    stuck: false
  - slip: 0.016176327236462635
    egp_pa: 2426.450062890319
    power_w: 3.802681125178841
    stuck: false
  - slip: 0.016018881253588507
    egp_pa: 2399.527843832476
    power_w: 3.8496496710862944
    stuck: false
  - slip: 0.015999439653846856
    egp_pa: 2377.1935289608105
    power_w: 3.905141410090598
    stuck: false
  - slip: 0.015912977463515398
    egp_pa: 2359.156120419416
    power_w: 3.9624269045045204
    stuck: false
  - slip: 0.015846642438203475
    egp_pa: 2345.254971753763
    power_w: 4.021207246355303
    stuck: false
  - slip: 0.015805290297581064
    egp_pa: 2335.357946152006
    power_w: 4.07829750698479
    stuck: false
  - slip: 0.015803884840139913
    egp_pa: 2329.364407233087
    power_w: 4.135841670488803
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.031406484908070686
    egp_pa: 2507.5943412082747
    power_w: 5.0661667949498534
    stuck: false
  - slip: 0.030939943602773107
    egp_pa: 2469.9128214366547
    power_w: 5.142547403559193
    stuck: false
  - slip: 0.030550423470598064
    egp_pa: 2437.520790216703
    power_w: 5.236840437724591
    stuck: false
  - slip: 0.030497748552885257
    egp_pa: 2410.112433762533
    power_w: 5.3333598895234475
    stuck: false
  - slip: 0.03035614529088389
    egp_pa: 2387.292413476263
    power_w: 5.426569616977377
    stuck: false
  - slip: 0.030067455194379315
    egp_pa: 2368.8100876844173
    power_w: 5.532842176730542
    stuck: false
  - slip: 0.029978954739297608
    egp_pa: 2354.5552551622795
    power_w: 5.613059790927158
    stuck: false
  - slip: 0.029934995877865054
    egp_pa: 2344.32861066156
    power_w: 5.72491272711447
    stuck: false
  - slip: 0.029799673501954976
    egp_pa: 2337.995249667608
    power_w: 5.822043472852544
    stuck: false
  winner_radius_m: 0.16
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05263270052209296
    egp_pa: 2522.878860849059
    power_w: 6.990096924956411
    stuck: false
  - slip: 0.052344995296097034
    egp_pa: 2484.4286585531936
    power_w: 7.1374912540439555
    stuck: false
  - slip: 0.05166743883608174
    egp_pa: 2451.368105438159
    power_w: 7.284487979192401
    stuck: false
  - slip: 0.051123233042162076
    egp_pa: 2423.2956585069987
    power_w: 7.4272448215181885
    stuck: false
  - slip: 0.05111555375534169
    egp_pa: 2400.017279262203
    power_w: 7.58422219206351
    stuck: false
  - slip: 0.0506830768474173
    egp_pa: 2381.2413013334435
    power_w: 7.728628358341884
    stuck: false
  - slip: 0.05029574298537264
    egp_pa: 2366.353337886674
    power_w: 7.8931189940774855
    stuck: false
  - slip: 0.050270222762766346
    egp_pa: 2356.1055239571397
    power_w: 8.04496840971306
    stuck: false
  - slip: 0.049945787031330215
    egp_pa: 2349.41312518811
    power_w: 8.208773525190134
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
