# Wheel look-up table made by `wheel-reconfig table build`; do not edit by hand
# (the fingerprint ties it to the model and rover configuration that made it).
format: wheel-reconfig-table/1
fingerprint: ef15f3fc4d6f8ec2b46caeb399f419f9ef38d87e6e580fb6e8253079b367758b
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
    dt_s: 0.002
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
  - slip: 0.00937018958201818
    egp_pa: 2483.6583181493993
    power_w: 5.0442185592613145
    stuck: false
  - slip: 0.008969539284116694
    egp_pa: 2447.2912279872035
    power_w: 5.139993429858771
    stuck: false
  - slip: 0.008592448060386018
    egp_pa: 2416.075778345567
    power_w: 5.236582435454712
    stuck: false
  - slip: 0.008236186899805356
    egp_pa: 2389.659474260373
    power_w: 5.334116995882812
    stuck: false
  - slip: 0.007898348440808703
    egp_pa: 2367.7542619883125
    power_w: 5.432733685485006
    stuck: false
  - slip: 0.007576791325817339
    egp_pa: 2350.128299264339
    power_w: 5.532575117381824
    stuck: false
  - slip: 0.007269594294183425
    egp_pa: 2336.599599651023
    power_w: 5.633790958931563
    stuck: false
  - slip: 0.006975017824681569
    egp_pa: 2327.0312141548334
    power_w: 5.73653908716444
    stuck: false
  - slip: 0.006691471634053723
    egp_pa: 2321.3277056669176
    power_w: 5.8409869000156
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06532141264703509
    egp_pa: 2479.5095989555034
    power_w: 12.967576421951359
    stuck: false
  - slip: 0.06428665569579424
    egp_pa: 2443.167321287079
    power_w: 13.431323074328759
    stuck: false
  - slip: 0.06328409059940988
    egp_pa: 2411.9769302947725
    power_w: 13.895143668539887
    stuck: false
  - slip: 0.062321349581795395
    egp_pa: 2385.58514504476
    power_w: 14.360240332610706
    stuck: false
  - slip: 0.061390167500211514
    egp_pa: 2363.702892071767
    power_w: 14.825917662737208
    stuck: false
  - slip: 0.0604861079601404
    egp_pa: 2346.0994920199537
    power_w: 15.292587553285461
    stuck: false
  - slip: 0.05960989812445936
    egp_pa: 2332.5911586832053
    power_w: 15.760326878845428
    stuck: false
  - slip: 0.058761035035618976
    egp_pa: 2323.040641141208
    power_w: 16.229310824838286
    stuck: false
  - slip: 0.057933745196687814
    egp_pa: 2317.352934607259
    power_w: 16.699656793067895
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.1303383348751832
    egp_pa: 2463.4526048993566
    power_w: 20.633549023895725
    stuck: false
  - slip: 0.12884823395746547
    egp_pa: 2427.0335096987073
    power_w: 21.465064286006864
    stuck: false
  - slip: 0.1273913141036134
    egp_pa: 2395.7685242440975
    power_w: 22.29580580100171
    stuck: false
  - slip: 0.12598547815716257
    egp_pa: 2369.3002339747127
    power_w: 23.127862177574457
    stuck: false
  - slip: 0.12461587691579994
    egp_pa: 2347.338670003829
    power_w: 23.959870725877636
    stuck: false
  - slip: 0.12327951135373609
    egp_pa: 2329.648947719391
    power_w: 24.791882666288625
    stuck: false
  - slip: 0.12200314635922056
    egp_pa: 2316.043328328471
    power_w: 25.62578752447856
    stuck: false
  - slip: 0.12074060724441597
    egp_pa: 2306.3900123693716
    power_w: 26.458914873755482
    stuck: false
  - slip: 0.11953849520196085
    egp_pa: 2300.5812559732353
    power_w: 27.295246882028145
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.20831668106932286
    egp_pa: 2437.075037670335
    power_w: 27.938856881104705
    stuck: false
  - slip: 0.20668384470142576
    egp_pa: 2400.408170525755
    power_w: 29.133068756170967
    stuck: false
  - slip: 0.20510627158437722
    egp_pa: 2368.9024070263445
    power_w: 30.327152862172113
    stuck: false
  - slip: 0.20359632829612553
    egp_pa: 2342.1959164751524
    power_w: 31.521333093301866
    stuck: false
  - slip: 0.20208572793546334
    egp_pa: 2320.0089467874386
    power_w: 32.71327810231479
    stuck: false
  - slip: 0.20067965763601214
    egp_pa: 2302.0747011885715
    power_w: 33.90708033022237
    stuck: false
  - slip: 0.19933815616397213
    egp_pa: 2288.218550977121
    power_w: 35.10157935327281
    stuck: false
  - slip: 0.19801820633333866
    egp_pa: 2278.3025384751995
    power_w: 36.29504974312891
    stuck: false
  - slip: 0.1968029429474383
    egp_pa: 2272.2084456657294
    power_w: 37.49078129640442
    stuck: false
  winner_radius_m: 0.155
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.30471283577197883
    egp_pa: 2402.354991540247
    power_w: 34.78314456390779
    stuck: false
  - slip: 0.30345679951883975
    egp_pa: 2365.1742949385193
    power_w: 36.33277052497504
    stuck: false
  - slip: 0.30219099315763537
    egp_pa: 2333.2040411692174
    power_w: 37.8798827415172
    stuck: false
  - slip: 0.3010586250226153
    egp_pa: 2306.042650363817
    power_w: 39.42780765695284
    stuck: false
  - slip: 0.30004584643310134
    egp_pa: 2283.384277077254
    power_w: 40.97715300258058
    stuck: false
  - slip: 0.29902013407252787
    egp_pa: 2265.019464857733
    power_w: 42.5214415166394
    stuck: false
  - slip: 0.29814332554389983
    egp_pa: 2250.7122650628658
    power_w: 44.067724553977925
    stuck: false
  - slip: 0.29740366889260944
    egp_pa: 2240.3126030287385
    power_w: 45.61573294609429
    stuck: false
  - slip: 0.2967464206347845
    egp_pa: 2233.744906918209
    power_w: 47.161516665367664
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.4308138729345361
    egp_pa: 2361.586230149796
    power_w: 41.083686868290116
    stuck: false
  - slip: 0.4305376770503922
    egp_pa: 2323.531074614342
    power_w: 42.98130823807132
    stuck: false
  - slip: 0.4302293920067246
    egp_pa: 2290.7545592685724
    power_w: 44.87554864087155
    stuck: false
  - slip: 0.4300198674836084
    egp_pa: 2262.8405015870917
    power_w: 46.76913888925904
    stuck: false
  - slip: 0.42987430358999834
    egp_pa: 2239.4914078686415
    power_w: 48.65723733495633
    stuck: false
  - slip: 0.4300400998954226
    egp_pa: 2220.384478850537
    power_w: 50.55126877158703
    stuck: false
  - slip: 0.43019623013644587
    egp_pa: 2205.3904926289456
    power_w: 52.43779755534566
    stuck: false
  - slip: 0.4305806585446925
    egp_pa: 2194.3191072496106
    power_w: 54.32333158614449
    stuck: false
  - slip: 0.4311935759605408
    egp_pa: 2187.024769429442
    power_w: 56.21136586422
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6364626497737551
    egp_pa: 2317.1704217051624
    power_w: 46.82569347710082
    stuck: true
  - slip: 0.6404578870344978
    egp_pa: 2277.819313561571
    power_w: 49.07834577943391
    stuck: true
  - slip: 0.6447614444440797
    egp_pa: 2243.8439585596916
    power_w: 51.31771961143545
    stuck: true
  - slip: 0.6504502096293975
    egp_pa: 2214.8367193330505
    power_w: 53.551887004336685
    stuck: true
  - slip: 0.6593540316979566
    egp_pa: 2190.4573016313952
    power_w: 55.77965339510687
    stuck: true
  - slip: 1.0
    egp_pa: 2362.6736648935153
    power_w: 51.19838233414369
    stuck: true
  - slip: 1.0
    egp_pa: 2383.247894150985
    power_w: 49.16129764123994
    stuck: true
  - slip: 1.0
    egp_pa: 2390.696872675753
    power_w: 48.65998621826183
    stuck: true
  - slip: 1.0
    egp_pa: 2395.6566638932736
    power_w: 48.741972430949325
    stuck: true
  winner_radius_m: null
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.01301162584949378
    egp_pa: 2486.91831967788
    power_w: 5.335291201768499
    stuck: false
  - slip: 0.012508137855063939
    egp_pa: 2450.398589064817
    power_w: 5.438358319737141
    stuck: false
  - slip: 0.012028202548049255
    egp_pa: 2419.046549248387
    power_w: 5.541715061518358
    stuck: false
  - slip: 0.011594428984957154
    egp_pa: 2392.506472078929
    power_w: 5.648320642621986
    stuck: false
  - slip: 0.011180629857895143
    egp_pa: 2370.4919698353783
    power_w: 5.754887640594491
    stuck: false
  - slip: 0.010786075458578783
    egp_pa: 2352.7658434054856
    power_w: 5.863378921363203
    stuck: false
  - slip: 0.010420145343272206
    egp_pa: 2339.1482672620564
    power_w: 5.97417492469254
    stuck: false
  - slip: 0.010066396242520462
    egp_pa: 2329.5000678064616
    power_w: 6.086021653989246
    stuck: false
  - slip: 0.009726489174469303
    egp_pa: 2323.723177228208
    power_w: 6.19978476758231
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.0225366970868886
    egp_pa: 2495.6681845360413
    power_w: 6.1895044111611295
    stuck: false
  - slip: 0.021803111238135265
    egp_pa: 2458.7283668002106
    power_w: 6.314504664661999
    stuck: false
  - slip: 0.02110982181030596
    egp_pa: 2426.993581167516
    power_w: 6.442634355385778
    stuck: false
  - slip: 0.02045623012760213
    egp_pa: 2400.112912111297
    power_w: 6.571919683373437
    stuck: false
  - slip: 0.01985826451611396
    egp_pa: 2377.7935262023343
    power_w: 6.7023362045112105
    stuck: false
  - slip: 0.019301259871081767
    egp_pa: 2359.790586207342
    power_w: 6.836853598980559
    stuck: false
  - slip: 0.018787465927796756
    egp_pa: 2345.926710626093
    power_w: 6.973825195259559
    stuck: false
  - slip: 0.018291019772304743
    egp_pa: 2336.052400155341
    power_w: 7.114009819301051
    stuck: false
  - slip: 0.017848387377443372
    egp_pa: 2330.077343618747
    power_w: 7.25802132580453
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03803899889907401
    egp_pa: 2508.6457386822444
    power_w: 7.614639878319133
    stuck: false
  - slip: 0.036892757086748995
    egp_pa: 2471.053017413605
    power_w: 7.773468527114309
    stuck: false
  - slip: 0.03592803703867472
    egp_pa: 2438.752744458768
    power_w: 7.9412409701669775
    stuck: false
  - slip: 0.0349697597729979
    egp_pa: 2411.3427110160387
    power_w: 8.110970990909047
    stuck: false
  - slip: 0.03410503066322591
    egp_pa: 2388.5643461611135
    power_w: 8.279752887797699
    stuck: false
  - slip: 0.03331151436959609
    egp_pa: 2370.1426020751023
    power_w: 8.4584354844222
    stuck: false
  - slip: 0.03256332653584209
    egp_pa: 2355.9086048814374
    power_w: 8.639557457043434
    stuck: false
  - slip: 0.031941635309039436
    egp_pa: 2345.7235527610355
    power_w: 8.823657249279808
    stuck: false
  - slip: 0.03127185999822387
    egp_pa: 2339.4307684020027
    power_w: 9.012274366153434
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.060522011442892966
    egp_pa: 2524.8295868670284
    power_w: 9.65221130197596
    stuck: false
  - slip: 0.05883049137928872
    egp_pa: 2486.4107306423957
    power_w: 9.858979442243093
    stuck: false
  - slip: 0.05728063091270761
    egp_pa: 2453.357474897652
    power_w: 10.07251623437313
    stuck: false
  - slip: 0.056012292881690816
    egp_pa: 2425.3268752728654
    power_w: 10.295968798050481
    stuck: false
  - slip: 0.05478188946486026
    egp_pa: 2401.9606679847707
    power_w: 10.526474008998573
    stuck: false
  - slip: 0.05366845536492918
    egp_pa: 2383.0346076044493
    power_w: 10.759011415600607
    stuck: false
  - slip: 0.05260734645448406
    egp_pa: 2368.3198316641838
    power_w: 10.991787596880794
    stuck: false
  - slip: 0.051708837036338016
    egp_pa: 2357.7033536116282
    power_w: 11.24021450884912
    stuck: false
  - slip: 0.05088142189906395
    egp_pa: 2351.07164434407
    power_w: 11.490621582947615
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021872393540885614
    egp_pa: 2483.6583459466774
    power_w: 1.4613186565216363
    stuck: false
  - slip: 0.021055348864343792
    egp_pa: 2447.2912554197715
    power_w: 1.4907840474599852
    stuck: false
  - slip: 0.02029916306423252
    egp_pa: 2416.0758055540064
    power_w: 1.5206264705993922
    stuck: false
  - slip: 0.01959734794881832
    egp_pa: 2389.6595013710294
    power_w: 1.5508979116205333
    stuck: false
  - slip: 0.018944291726282116
    egp_pa: 2367.7542891147154
    power_w: 1.581652001586952
    stuck: false
  - slip: 0.018335114143362575
    egp_pa: 2350.128326567887
    power_w: 1.6129444987154744
    stuck: false
  - slip: 0.01776555015172156
    egp_pa: 2336.599627207936
    power_w: 1.6448337954647658
    stuck: false
  - slip: 0.01723185327469969
    egp_pa: 2327.0312420363152
    power_w: 1.6773814620022502
    stuck: false
  - slip: 0.016730717079433747
    egp_pa: 2321.3277339516476
    power_w: 1.7106528376522252
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.16569272798092882
    egp_pa: 2479.521486758346
    power_w: 9.062098832753865
    stuck: false
  - slip: 0.1633955961447053
    egp_pa: 2443.1703906291923
    power_w: 9.455093065748775
    stuck: false
  - slip: 0.16113582877819155
    egp_pa: 2411.971735900606
    power_w: 9.848304900755313
    stuck: false
  - slip: 0.15892312896199778
    egp_pa: 2385.57201470992
    power_w: 10.242407850908503
    stuck: false
  - slip: 0.15670591895713895
    egp_pa: 2363.684638696527
    power_w: 10.635048164399715
    stuck: false
  - slip: 0.15450913948572864
    egp_pa: 2346.077042629807
    power_w: 11.027707194910674
    stuck: false
  - slip: 0.15237201302119752
    egp_pa: 2332.563230839089
    power_w: 11.421695593481022
    stuck: false
  - slip: 0.15024882327513045
    egp_pa: 2323.009334049821
    power_w: 11.815726810929679
    stuck: false
  - slip: 0.14814638953750953
    egp_pa: 2317.3181565433447
    power_w: 12.20929448953079
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.3252953974693689
    egp_pa: 2464.3408658152584
    power_w: 16.18986557857694
    stuck: false
  - slip: 0.32227099363243084
    egp_pa: 2427.817851227271
    power_w: 16.95323107344795
    stuck: false
  - slip: 0.31918510059301375
    egp_pa: 2396.456724582639
    power_w: 17.715862600224586
    stuck: false
  - slip: 0.3159998784353355
    egp_pa: 2369.907044249143
    power_w: 18.47679472715706
    stuck: false
  - slip: 0.31276775153813957
    egp_pa: 2347.872977156573
    power_w: 19.2376466854438
    stuck: false
  - slip: 0.30949009167573666
    egp_pa: 2330.1178314006233
    power_w: 19.996906828048928
    stuck: false
  - slip: 0.3062079431607864
    egp_pa: 2316.4550631718153
    power_w: 20.75704176409391
    stuck: false
  - slip: 0.30291676943871476
    egp_pa: 2306.744496494388
    power_w: 21.516906988780754
    stuck: false
  - slip: 0.29957010580697463
    egp_pa: 2300.8934334305527
    power_w: 22.274832860744986
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5012403032247593
    egp_pa: 2441.7185939911296
    power_w: 22.598117800695874
    stuck: false
  - slip: 0.49889896303244846
    egp_pa: 2404.5922468798976
    power_w: 23.73733928520717
    stuck: false
  - slip: 0.49626329951505466
    egp_pa: 2372.6800960142837
    power_w: 24.87650256287146
    stuck: false
  - slip: 0.4933998420946444
    egp_pa: 2345.608775210141
    power_w: 26.015938050541344
    stuck: false
  - slip: 0.4901044931412318
    egp_pa: 2323.104043488017
    power_w: 27.148521471565097
    stuck: false
  - slip: 0.4866434076196428
    egp_pa: 2304.895464495711
    power_w: 28.279588275412635
    stuck: false
  - slip: 0.48307695169857556
    egp_pa: 2290.784771073515
    power_w: 29.410637632322526
    stuck: false
  - slip: 0.47932243192064933
    egp_pa: 2280.640720114338
    power_w: 30.539971100072925
    stuck: false
  - slip: 0.47537868689472923
    egp_pa: 2274.359384140436
    power_w: 31.66421185650642
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6594022620439804
    egp_pa: 2435.70327411638
    power_w: 27.361409513962535
    stuck: true
  - slip: 0.6697531751697771
    egp_pa: 2393.0533165292354
    power_w: 29.042952327270427
    stuck: true
  - slip: 0.6792694535679725
    egp_pa: 2354.5874814254885
    power_w: 30.739756458366138
    stuck: true
  - slip: 0.6889681570997034
    egp_pa: 2318.199354617542
    power_w: 32.47018822342331
    stuck: true
  - slip: 0.6924611152057722
    egp_pa: 2293.195427669464
    power_w: 34.106501302040975
    stuck: true
  - slip: 0.6903571717972113
    egp_pa: 2274.002167223325
    power_w: 35.61919065974998
    stuck: true
  - slip: 0.6877243040554424
    egp_pa: 2258.9764876680547
    power_w: 37.12676683632015
    stuck: true
  - slip: 0.6844910024999219
    egp_pa: 2247.9742618630107
    power_w: 38.625818569229324
    stuck: true
  - slip: 0.6810561619827243
    egp_pa: 2240.8317647083754
    power_w: 40.125882622961875
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6542848911347905
    egp_pa: 2511.344236964601
    power_w: 28.256575168036598
    stuck: true
  - slip: 0.6628722975676199
    egp_pa: 2477.031124393641
    power_w: 29.950280766055904
    stuck: true
  - slip: 0.6638473125626326
    egp_pa: 2472.096035694935
    power_w: 31.549561338426862
    stuck: true
  - slip: 0.6787305209368264
    egp_pa: 2432.9382047593595
    power_w: 33.46830294361963
    stuck: true
  - slip: 0.6896236393060091
    egp_pa: 2399.650041982597
    power_w: 35.31408056095775
    stuck: true
  - slip: 0.7018620610794799
    egp_pa: 2359.6376357710483
    power_w: 37.19051572521953
    stuck: true
  - slip: 0.7048607583896932
    egp_pa: 2364.9612392061013
    power_w: 38.90300039323691
    stuck: true
  - slip: 0.693802742717967
    egp_pa: 2422.5941707201314
    power_w: 40.308825619849465
    stuck: true
  - slip: 0.7154466517399746
    egp_pa: 2363.2231339380714
    power_w: 42.537024852067574
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 2614.0872958405494
    power_w: 24.856579951704425
    stuck: true
  - slip: 1.0
    egp_pa: 2574.91667909999
    power_w: 25.74441950740845
    stuck: true
  - slip: 1.0
    egp_pa: 2540.998626283077
    power_w: 26.617519950386683
    stuck: true
  - slip: 1.0
    egp_pa: 2513.058095984319
    power_w: 27.50798877579861
    stuck: true
  - slip: 1.0
    egp_pa: 2489.212982991113
    power_w: 28.4336434186818
    stuck: true
  - slip: 1.0
    egp_pa: 2471.1339290117767
    power_w: 29.299178974474803
    stuck: true
  - slip: 1.0
    egp_pa: 2457.7393536132595
    power_w: 30.160366941617244
    stuck: true
  - slip: 1.0
    egp_pa: 2446.8002498221076
    power_w: 31.10806152971256
    stuck: true
  - slip: 1.0
    egp_pa: 2440.8232240011866
    power_w: 31.98063321241453
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.028661271356296095
    egp_pa: 2486.4094468781923
    power_w: 1.7525829416053131
    stuck: false
  - slip: 0.02758020177677922
    egp_pa: 2449.9127266805053
    power_w: 1.7856895321637147
    stuck: false
  - slip: 0.026598612017193938
    egp_pa: 2418.583067962475
    power_w: 1.8199087782402863
    stuck: false
  - slip: 0.025687359744283034
    egp_pa: 2392.0637073677576
    power_w: 1.8553359070927005
    stuck: false
  - slip: 0.024864276782334428
    egp_pa: 2370.065564941831
    power_w: 1.8924095260867646
    stuck: false
  - slip: 0.024085277408955014
    egp_pa: 2352.3582642163956
    power_w: 1.9281646119791063
    stuck: false
  - slip: 0.02338548237899935
    egp_pa: 2338.755723260504
    power_w: 1.967870263135103
    stuck: false
  - slip: 0.022718454836553086
    egp_pa: 2329.1195872232006
    power_w: 2.007811719823077
    stuck: false
  - slip: 0.022098059841745316
    egp_pa: 2323.359469874524
    power_w: 2.0468917813423273
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.04886720694449939
    egp_pa: 2494.2685546355106
    power_w: 2.6794703770051664
    stuck: false
  - slip: 0.047047576536764245
    egp_pa: 2457.4066235362548
    power_w: 2.7262564599963333
    stuck: false
  - slip: 0.045340066637472955
    egp_pa: 2425.74902848183
    power_w: 2.7713297187902004
    stuck: false
  - slip: 0.043792172679081844
    egp_pa: 2398.9374000204725
    power_w: 2.819499313660846
    stuck: false
  - slip: 0.0423198602261528
    egp_pa: 2376.672993228959
    power_w: 2.868229062893529
    stuck: false
  - slip: 0.04105102022751572
    egp_pa: 2358.7325482296633
    power_w: 2.922411189211285
    stuck: false
  - slip: 0.039855398930020956
    egp_pa: 2344.923126620964
    power_w: 2.9751529130758425
    stuck: false
  - slip: 0.03876261506022589
    egp_pa: 2335.1031445916706
    power_w: 3.0328537962315556
    stuck: false
  - slip: 0.037841936818173966
    egp_pa: 2329.18960965882
    power_w: 3.0930719588928897
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.08583886315445634
    egp_pa: 2507.0010838685666
    power_w: 4.380447336895715
    stuck: false
  - slip: 0.08221722886777245
    egp_pa: 2469.5205534918364
    power_w: 4.427928241766669
    stuck: false
  - slip: 0.07909137054212627
    egp_pa: 2437.341282027242
    power_w: 4.489331118283074
    stuck: false
  - slip: 0.07630042440503079
    egp_pa: 2410.064693704728
    power_w: 4.555343097459817
    stuck: false
  - slip: 0.07367873025475062
    egp_pa: 2387.3880789029604
    power_w: 4.61942475449238
    stuck: false
  - slip: 0.07124493346954769
    egp_pa: 2369.0643799153845
    power_w: 4.691670193308791
    stuck: false
  - slip: 0.06927637580973461
    egp_pa: 2354.9650907433897
    power_w: 4.772369246667593
    stuck: false
  - slip: 0.06736050282732882
    egp_pa: 2344.8716778278026
    power_w: 4.85094467470526
    stuck: false
  - slip: 0.06560497398608195
    egp_pa: 2338.7293061271685
    power_w: 4.931178592498744
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.148884454798176
    egp_pa: 2542.6877761968826
    power_w: 7.111627397576747
    stuck: false
  - slip: 0.14223451736639758
    egp_pa: 2505.156668358761
    power_w: 7.16166169082472
    stuck: false
  - slip: 0.13620833939372537
    egp_pa: 2475.0662219727596
    power_w: 7.2274083722878855
    stuck: false
  - slip: 0.13076907440017538
    egp_pa: 2448.5899036745873
    power_w: 7.29110564086894
    stuck: false
  - slip: 0.12612510700866755
    egp_pa: 2426.6937519244234
    power_w: 7.370495839742499
    stuck: false
  - slip: 0.12197731753320262
    egp_pa: 2408.523535784568
    power_w: 7.471436462513654
    stuck: false
  - slip: 0.1180988206481282
    egp_pa: 2395.6160475961497
    power_w: 7.556361116498978
    stuck: false
  - slip: 0.11461109654116518
    egp_pa: 2385.6342488160203
    power_w: 7.661446600979714
    stuck: false
  - slip: 0.1113577600328891
    egp_pa: 2381.0714371610165
    power_w: 7.756138343656934
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008348167827745672
    egp_pa: 2483.6583451048737
    power_w: 0.7724757942920684
    stuck: false
  - slip: 0.008050178466368069
    egp_pa: 2447.2912547127025
    power_w: 0.787916541768887
    stuck: false
  - slip: 0.0077756500170751445
    egp_pa: 2416.0758049721026
    power_w: 0.8035887567199301
    stuck: false
  - slip: 0.007522119382247453
    egp_pa: 2389.659500906203
    power_w: 0.819520316362197
    stuck: false
  - slip: 0.007287462095700261
    egp_pa: 2367.7542887602203
    power_w: 0.8357399130794928
    stuck: false
  - slip: 0.007069836975767876
    egp_pa: 2350.128326261511
    power_w: 0.8522773108058137
    stuck: false
  - slip: 0.006867641047432815
    egp_pa: 2336.599626993224
    power_w: 0.869163595895202
    stuck: false
  - slip: 0.006679473603074179
    egp_pa: 2327.0312419115776
    power_w: 0.8864314551506951
    stuck: false
  - slip: 0.00650410552376357
    egp_pa: 2321.3277339212277
    power_w: 0.9041154737796535
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.11914376355031144
    egp_pa: 2479.4970718314185
    power_w: 8.42646520232324
    stuck: false
  - slip: 0.11789657066789662
    egp_pa: 2443.152481056907
    power_w: 8.806234902646313
    stuck: false
  - slip: 0.11664248117592517
    egp_pa: 2411.960928917284
    power_w: 9.184500483015684
    stuck: false
  - slip: 0.11540423688048122
    egp_pa: 2385.568671170209
    power_w: 9.562601038881908
    stuck: false
  - slip: 0.1141824633018732
    egp_pa: 2363.687156890431
    power_w: 9.940683584329497
    stuck: false
  - slip: 0.11298873735786343
    egp_pa: 2346.082594931411
    power_w: 10.319156680807094
    stuck: false
  - slip: 0.11179889575114689
    egp_pa: 2332.575217848274
    power_w: 10.696815601971638
    stuck: false
  - slip: 0.11064181823457764
    egp_pa: 2323.0253454972403
    power_w: 11.07503079545298
    stuck: false
  - slip: 0.10951389739645628
    egp_pa: 2317.3370284252314
    power_w: 11.453538668552747
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.253595706722463
    egp_pa: 2463.8065148463957
    power_w: 15.690591008628989
    stuck: false
  - slip: 0.25188775037940586
    egp_pa: 2427.345203119274
    power_w: 16.434085498919806
    stuck: false
  - slip: 0.25010326603637334
    egp_pa: 2396.047702851819
    power_w: 17.175958979194107
    stuck: false
  - slip: 0.24833589488341787
    egp_pa: 2369.5461308839917
    power_w: 17.918253218624727
    stuck: false
  - slip: 0.24650157476996268
    egp_pa: 2347.5607529389868
    power_w: 18.656897104794076
    stuck: false
  - slip: 0.24473867033630378
    egp_pa: 2329.841865705677
    power_w: 19.39928844022244
    stuck: false
  - slip: 0.24293476586348242
    egp_pa: 2316.2185725032086
    power_w: 20.137844388250066
    stuck: false
  - slip: 0.24115755725145274
    egp_pa: 2306.5430747828786
    power_w: 20.875929563329322
    stuck: false
  - slip: 0.23940347178005697
    egp_pa: 2300.719293921815
    power_w: 21.614160365594735
    stuck: false
  winner_radius_m: 0.15000000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.42456346051033006
    egp_pa: 2439.3278758522015
    power_w: 22.351517280150244
    stuck: false
  - slip: 0.42352044613802503
    egp_pa: 2402.461589006423
    power_w: 23.455896463502533
    stuck: false
  - slip: 0.4223346588876306
    egp_pa: 2370.7784830827263
    power_w: 24.561030444189385
    stuck: false
  - slip: 0.4210219321743652
    egp_pa: 2343.918765549029
    power_w: 25.66276060915896
    stuck: false
  - slip: 0.4196130752458329
    egp_pa: 2321.5815011024956
    power_w: 26.76380758883862
    stuck: false
  - slip: 0.4181835008734429
    egp_pa: 2303.5192972957957
    power_w: 27.863611347135247
    stuck: false
  - slip: 0.41657883994087624
    egp_pa: 2289.566842215334
    power_w: 28.957354962414843
    stuck: false
  - slip: 0.41505112927441773
    egp_pa: 2279.5463154727004
    power_w: 30.053313641589448
    stuck: false
  - slip: 0.41356628288004876
    egp_pa: 2273.361990915243
    power_w: 31.148310894853353
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6498599152064505
    egp_pa: 2418.0074682644663
    power_w: 27.92096129273412
    stuck: true
  - slip: 0.6623426883348719
    egp_pa: 2372.067260954051
    power_w: 29.51500120242834
    stuck: true
  - slip: 0.6695654567705905
    egp_pa: 2339.5120297605886
    power_w: 31.060149589690674
    stuck: true
  - slip: 0.6714964982011442
    egp_pa: 2311.9009493109193
    power_w: 32.51209902107176
    stuck: true
  - slip: 0.6732646870361744
    egp_pa: 2288.8301779428502
    power_w: 33.963637146709736
    stuck: true
  - slip: 0.674798039702185
    egp_pa: 2271.039300340979
    power_w: 35.40643555985828
    stuck: true
  - slip: 0.6764517365926291
    egp_pa: 2256.847669312334
    power_w: 36.85241456568173
    stuck: true
  - slip: 0.6778332183131625
    egp_pa: 2246.643568927543
    power_w: 38.28868879672929
    stuck: true
  - slip: 0.6791677571787756
    egp_pa: 2240.285512678343
    power_w: 39.72241659854019
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6519172516563226
    egp_pa: 2505.3592614723007
    power_w: 28.62262505510349
    stuck: true
  - slip: 0.6587377734598152
    egp_pa: 2479.4208919146854
    power_w: 30.141612322001237
    stuck: true
  - slip: 0.667061074696544
    egp_pa: 2451.3538267317613
    power_w: 31.679017122242026
    stuck: true
  - slip: 0.6737726178053993
    egp_pa: 2431.3310835157804
    power_w: 33.21147386142535
    stuck: true
  - slip: 0.6847406513407474
    egp_pa: 2406.7432906048875
    power_w: 34.83564743591733
    stuck: true
  - slip: 0.6950227594513878
    egp_pa: 2386.647776575125
    power_w: 36.448803750724885
    stuck: true
  - slip: 0.7060129304391177
    egp_pa: 2359.5544764616634
    power_w: 38.05101059999639
    stuck: true
  - slip: 0.707391607195336
    egp_pa: 2373.4946957099096
    power_w: 39.48556698708031
    stuck: true
  - slip: 0.6890491089842161
    egp_pa: 2443.823859742155
    power_w: 40.50308003000611
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 2656.759525055304
    power_w: 24.68396563710902
    stuck: true
  - slip: 1.0
    egp_pa: 2610.209558887121
    power_w: 25.489337413538234
    stuck: true
  - slip: 1.0
    egp_pa: 2574.4468645345714
    power_w: 26.31575913605696
    stuck: true
  - slip: 1.0
    egp_pa: 2543.7501241387695
    power_w: 27.144229738884366
    stuck: true
  - slip: 1.0
    egp_pa: 2517.6271280964584
    power_w: 28.05391556563394
    stuck: true
  - slip: 1.0
    egp_pa: 2497.937239946547
    power_w: 28.879812044080822
    stuck: true
  - slip: 1.0
    egp_pa: 2481.0227649772523
    power_w: 29.755386197942773
    stuck: true
  - slip: 1.0
    egp_pa: 2468.911097449607
    power_w: 30.657246201907522
    stuck: true
  - slip: 1.0
    egp_pa: 2463.6135427062823
    power_w: 31.470593810219764
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013289879409228397
    egp_pa: 2486.4523255055847
    power_w: 1.0395536989996266
    stuck: false
  - slip: 0.012864816716388157
    egp_pa: 2449.9542974604233
    power_w: 1.0620967083787787
    stuck: false
  - slip: 0.012440015347940427
    egp_pa: 2418.6207324918482
    power_w: 1.0826597737952748
    stuck: false
  - slip: 0.012069726501267787
    egp_pa: 2392.0991822852666
    power_w: 1.1053197646598258
    stuck: false
  - slip: 0.011736923239456451
    egp_pa: 2370.0997811896436
    power_w: 1.1285454327114388
    stuck: false
  - slip: 0.0114127450156371
    egp_pa: 2352.389174279105
    power_w: 1.1505845457165054
    stuck: false
  - slip: 0.011148840741984661
    egp_pa: 2338.7848328083774
    power_w: 1.1774650625376508
    stuck: false
  - slip: 0.01086375229270019
    egp_pa: 2329.147696091573
    power_w: 1.2002963710725685
    stuck: false
  - slip: 0.010635336727103121
    egp_pa: 2323.3843318928434
    power_w: 1.2274613490690771
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.02793530192490679
    egp_pa: 2494.2048939683173
    power_w: 1.8766369595431118
    stuck: false
  - slip: 0.0270855062271021
    egp_pa: 2457.3444061462883
    power_w: 1.9157611932946927
    stuck: false
  - slip: 0.02620249142333744
    egp_pa: 2425.6814031337467
    power_w: 1.9526078497898756
    stuck: false
  - slip: 0.025545684925839918
    egp_pa: 2398.8744475861963
    power_w: 1.9976315214734712
    stuck: false
  - slip: 0.024840743196919386
    egp_pa: 2376.616141708884
    power_w: 2.035633596461677
    stuck: false
  - slip: 0.024288140260517233
    egp_pa: 2358.6748904043625
    power_w: 2.084077270650945
    stuck: false
  - slip: 0.023721162930222143
    egp_pa: 2344.8593375655105
    power_w: 2.128486497377314
    stuck: false
  - slip: 0.023232700016371774
    egp_pa: 2335.044346448015
    power_w: 2.1740108714013724
    stuck: false
  - slip: 0.02278413108410818
    egp_pa: 2329.115581404218
    power_w: 2.2235558784351523
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.054663260546979696
    egp_pa: 2507.7463957046225
    power_w: 3.3798497387004267
    stuck: false
  - slip: 0.052861187564679224
    egp_pa: 2472.5998976645783
    power_w: 3.4422065509103073
    stuck: false
  - slip: 0.051238607116001554
    egp_pa: 2440.9184533613593
    power_w: 3.51012384273981
    stuck: false
  - slip: 0.04967069188755371
    egp_pa: 2414.133569631398
    power_w: 3.574482604089078
    stuck: false
  - slip: 0.048372251622525654
    egp_pa: 2392.1564302679494
    power_w: 3.647387435869279
    stuck: false
  - slip: 0.04715988991759117
    egp_pa: 2374.867681448777
    power_w: 3.7221854552346727
    stuck: false
  - slip: 0.046158621720597044
    egp_pa: 2362.046496153526
    power_w: 3.7926558669147212
    stuck: false
  - slip: 0.04528826579385383
    egp_pa: 2352.4601977009743
    power_w: 3.8808702304514435
    stuck: false
  - slip: 0.04438177040202465
    egp_pa: 2347.3130144770216
    power_w: 3.9594371182558517
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10043136295363636
    egp_pa: 2554.4865331737838
    power_w: 5.740486497187232
    stuck: false
  - slip: 0.09709435529741355
    egp_pa: 2518.7404288999846
    power_w: 5.825379184769361
    stuck: false
  - slip: 0.09398027685693976
    egp_pa: 2487.389338945076
    power_w: 5.914195698970025
    stuck: false
  - slip: 0.09125947831052927
    egp_pa: 2460.3716748418433
    power_w: 6.014480392752634
    stuck: false
  - slip: 0.08893606231723211
    egp_pa: 2438.9537033703764
    power_w: 6.1233513620020465
    stuck: false
  - slip: 0.08658518937816632
    egp_pa: 2421.267060474258
    power_w: 6.228304057907396
    stuck: false
  - slip: 0.08452034178445306
    egp_pa: 2407.7321279317052
    power_w: 6.334856884516983
    stuck: false
  - slip: 0.08284451732262578
    egp_pa: 2398.4471763660713
    power_w: 6.45882198595821
    stuck: false
  - slip: 0.08125333818362988
    egp_pa: 2393.423599955908
    power_w: 6.575689827823538
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.003881450261779307
    egp_pa: 2483.6583358357325
    power_w: 2.586336314174123
    stuck: false
  - slip: 0.003977661471523514
    egp_pa: 2447.2912462083036
    power_w: 2.611835736897048
    stuck: false
  - slip: 0.004062458557791385
    egp_pa: 2416.0757971164594
    power_w: 2.636780749384267
    stuck: false
  - slip: 0.004137712543888072
    egp_pa: 2389.659493601147
    power_w: 2.6611969769246144
    stuck: false
  - slip: 0.004204974093049686
    egp_pa: 2367.7542819243417
    power_w: 2.68510852357178
    stuck: false
  - slip: 0.004265536431962852
    egp_pa: 2350.128319825389
    power_w: 2.708538042320558
    stuck: false
  - slip: 0.0043204845185103235
    egp_pa: 2336.599620873325
    power_w: 2.7315068139696637
    stuck: false
  - slip: 0.004370733773599353
    egp_pa: 2327.03123607931
    power_w: 2.7540348294424017
    stuck: false
  - slip: 0.004417060824239369
    egp_pa: 2321.327728339762
    power_w: 2.7761408721750604
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.05636821190067139
    egp_pa: 2479.5261435961734
    power_w: 10.443040305756938
    stuck: false
  - slip: 0.05654304693234572
    egp_pa: 2443.185270074463
    power_w: 10.831747713095286
    stuck: false
  - slip: 0.05672573182351281
    egp_pa: 2411.9943985908917
    power_w: 11.220802956201638
    stuck: false
  - slip: 0.05689050692735448
    egp_pa: 2385.6043794638445
    power_w: 11.60756577321804
    stuck: false
  - slip: 0.05706935126495741
    egp_pa: 2363.722681414529
    power_w: 11.994619432645603
    stuck: false
  - slip: 0.05724452835374983
    egp_pa: 2346.119348843459
    power_w: 12.380275897740486
    stuck: false
  - slip: 0.05742247008811977
    egp_pa: 2332.6119459639003
    power_w: 12.764931618665734
    stuck: false
  - slip: 0.05761214519300478
    egp_pa: 2323.061686852607
    power_w: 13.14902394408783
    stuck: false
  - slip: 0.05780244657462747
    egp_pa: 2317.3751370849604
    power_w: 13.531568616343904
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.11763748186497745
    egp_pa: 2463.4347266877453
    power_w: 18.064289438425554
    stuck: false
  - slip: 0.11817665153194236
    egp_pa: 2427.0284134943013
    power_w: 18.814322020245815
    stuck: false
  - slip: 0.11869839696198474
    egp_pa: 2395.7781210095027
    power_w: 19.562370829746655
    stuck: false
  - slip: 0.11925915813607553
    egp_pa: 2369.3151740170038
    power_w: 20.31115801534841
    stuck: false
  - slip: 0.11981429316284035
    egp_pa: 2347.361440958025
    power_w: 21.05770373071062
    stuck: false
  - slip: 0.12036900074615176
    egp_pa: 2329.680043576606
    power_w: 21.801864243211348
    stuck: false
  - slip: 0.12096753772592576
    egp_pa: 2316.0801406999667
    power_w: 22.546353568291178
    stuck: false
  - slip: 0.1215756742406242
    egp_pa: 2306.430595658915
    power_w: 23.28785582708877
    stuck: false
  - slip: 0.12222841207110806
    egp_pa: 2300.6259851067152
    power_w: 24.030610190867545
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.19144193881667285
    egp_pa: 2436.9897477445493
    power_w: 25.34090966434008
    stuck: false
  - slip: 0.19286276975194339
    egp_pa: 2400.352463908655
    power_w: 26.448362863523528
    stuck: false
  - slip: 0.19420352949206698
    egp_pa: 2368.8973263134203
    power_w: 27.548382740557503
    stuck: false
  - slip: 0.1956223167718161
    egp_pa: 2342.226874458187
    power_w: 28.64945303964429
    stuck: false
  - slip: 0.19707099883387266
    egp_pa: 2320.053365865291
    power_w: 29.75003062122165
    stuck: false
  - slip: 0.198510019209882
    egp_pa: 2302.1567201577573
    power_w: 30.845015289381887
    stuck: false
  - slip: 0.20006421889853987
    egp_pa: 2288.3151507171783
    power_w: 31.942541287124207
    stuck: false
  - slip: 0.20165577029980483
    egp_pa: 2278.408374286175
    power_w: 33.03773492744764
    stuck: false
  - slip: 0.20328416200134933
    egp_pa: 2272.336437712212
    power_w: 34.12917863853478
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.2828183490205897
    egp_pa: 2402.1338513757705
    power_w: 32.174555649027006
    stuck: false
  - slip: 0.2857086506382639
    egp_pa: 2365.0660335249813
    power_w: 33.621780841104
    stuck: false
  - slip: 0.2885984041700465
    egp_pa: 2333.185048662662
    power_w: 35.06665915875762
    stuck: false
  - slip: 0.2915695099669681
    egp_pa: 2306.1041703160536
    power_w: 36.51009407311532
    stuck: false
  - slip: 0.29459216867178467
    egp_pa: 2283.5268735317427
    power_w: 37.951889894165376
    stuck: false
  - slip: 0.2976239524949312
    egp_pa: 2265.2308217337472
    power_w: 39.38674627711915
    stuck: false
  - slip: 0.3007742136453074
    egp_pa: 2250.984641015749
    power_w: 40.82163061704852
    stuck: false
  - slip: 0.30411532061368635
    egp_pa: 2240.6391441600817
    power_w: 42.25607188552014
    stuck: false
  - slip: 0.30742956709430386
    egp_pa: 2234.1269079505314
    power_w: 43.68319845741503
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.40123247519339916
    egp_pa: 2361.1036122476403
    power_w: 38.46839137393156
    stuck: false
  - slip: 0.4063538638192901
    egp_pa: 2323.326270015572
    power_w: 40.24215735034018
    stuck: false
  - slip: 0.4117022317473021
    egp_pa: 2290.7356872127075
    power_w: 42.01615534386359
    stuck: false
  - slip: 0.4170095621097163
    egp_pa: 2263.0093040490556
    power_w: 43.78499371780043
    stuck: false
  - slip: 0.4222388394922419
    egp_pa: 2239.8359772019253
    power_w: 45.54695237121031
    stuck: false
  - slip: 0.42787785155120667
    egp_pa: 2220.8686288698964
    power_w: 47.31368073411253
    stuck: false
  - slip: 0.43334000158928204
    egp_pa: 2206.0249617063564
    power_w: 49.06808118688671
    stuck: false
  - slip: 0.4391211375180732
    egp_pa: 2195.048920159467
    power_w: 50.82534676858111
    stuck: false
  - slip: 0.445036832623031
    egp_pa: 2187.868931837072
    power_w: 52.57689564578048
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5831076169119597
    egp_pa: 2316.3119335173656
    power_w: 44.14401548626638
    stuck: false
  - slip: 0.5930685656406763
    egp_pa: 2277.4201719613907
    power_w: 46.2312245014369
    stuck: false
  - slip: 0.6032578693821571
    egp_pa: 2243.8398921723096
    power_w: 48.31553162280959
    stuck: false
  - slip: 0.6137210808641761
    egp_pa: 2215.1649827844526
    power_w: 50.39345786979801
    stuck: false
  - slip: 0.6244487505057962
    egp_pa: 2191.100315200433
    power_w: 52.461757366954544
    stuck: false
  - slip: 0.6367200008024131
    egp_pa: 2171.2693972492248
    power_w: 54.52930309174623
    stuck: false
  - slip: 1.0
    egp_pa: 2434.164258670082
    power_w: 45.968608932712854
    stuck: true
  - slip: 1.0
    egp_pa: 2434.640031777014
    power_w: 44.987181373475124
    stuck: true
  - slip: 1.0
    egp_pa: 2434.486420814763
    power_w: 44.859538941877545
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.0072614307208457435
    egp_pa: 2486.8956233233293
    power_w: 2.8683938202873605
    stuck: false
  - slip: 0.007276271104059344
    egp_pa: 2450.364648953598
    power_w: 2.8992901316018522
    stuck: false
  - slip: 0.0073059235278713774
    egp_pa: 2419.0047774433324
    power_w: 2.9320877827153806
    stuck: false
  - slip: 0.0073329218983920535
    egp_pa: 2392.458132858442
    power_w: 2.9638481902073393
    stuck: false
  - slip: 0.007347526516132749
    egp_pa: 2370.4348352367706
    power_w: 2.9950067101659608
    stuck: false
  - slip: 0.007369549988115058
    egp_pa: 2352.7015239365437
    power_w: 3.0268198726952713
    stuck: false
  - slip: 0.007395235113443396
    egp_pa: 2339.078466961796
    power_w: 3.0587664944426884
    stuck: false
  - slip: 0.0074114369885131095
    egp_pa: 2329.4236302395443
    power_w: 3.088807280839395
    stuck: false
  - slip: 0.007429684028347167
    egp_pa: 2323.6425453573424
    power_w: 3.119380709135188
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.01628103418396062
    egp_pa: 2495.5545711983536
    power_w: 3.689856770131423
    stuck: false
  - slip: 0.01615461912892601
    egp_pa: 2458.5751468766944
    power_w: 3.7439215265940744
    stuck: false
  - slip: 0.016056073128344787
    egp_pa: 2426.8172946156983
    power_w: 3.7985811601008885
    stuck: false
  - slip: 0.015955572269765874
    egp_pa: 2399.914471370854
    power_w: 3.8522252359461584
    stuck: false
  - slip: 0.015901988283587288
    egp_pa: 2377.572045462333
    power_w: 3.9106764324672056
    stuck: false
  - slip: 0.0158172879836839
    egp_pa: 2359.5541203438897
    power_w: 3.96271949690761
    stuck: false
  - slip: 0.015776830014314607
    egp_pa: 2345.6680082367225
    power_w: 4.022672708385542
    stuck: false
  - slip: 0.01574845095258556
    egp_pa: 2335.7868689389807
    power_w: 4.077485945851272
    stuck: false
  - slip: 0.01573182307503149
    egp_pa: 2329.804476417882
    power_w: 4.1355704722625
    stuck: false
  winner_radius_m: 0.16
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.031088676125324188
    egp_pa: 2508.3242623565925
    power_w: 5.055753173432979
    stuck: false
  - slip: 0.030756453424579847
    egp_pa: 2470.6821979143037
    power_w: 5.145260199611502
    stuck: false
  - slip: 0.030517051327987443
    egp_pa: 2438.340478791351
    power_w: 5.2375146763141345
    stuck: false
  - slip: 0.030285666364210272
    egp_pa: 2410.907587944034
    power_w: 5.333315233013597
    stuck: false
  - slip: 0.030099968413406675
    egp_pa: 2388.091533388205
    power_w: 5.42945882072276
    stuck: false
  - slip: 0.029864356413199525
    egp_pa: 2369.6326648711283
    power_w: 5.521767807553717
    stuck: false
  - slip: 0.02972923473540059
    egp_pa: 2355.3799646733687
    power_w: 5.621209935334818
    stuck: false
  - slip: 0.02969781938570554
    egp_pa: 2345.176070018732
    power_w: 5.725956429322725
    stuck: false
  - slip: 0.02956588795362802
    egp_pa: 2338.8826080386048
    power_w: 5.82107825039453
    stuck: false
  winner_radius_m: 0.16
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.052497612249395954
    egp_pa: 2524.0797634022483
    power_w: 6.994225362020133
    stuck: false
  - slip: 0.051879214642010764
    egp_pa: 2485.612869010565
    power_w: 7.131025366650421
    stuck: false
  - slip: 0.05145147438539768
    egp_pa: 2452.543891726777
    power_w: 7.279612556903099
    stuck: false
  - slip: 0.05092912264406246
    egp_pa: 2424.455661004153
    power_w: 7.422813158023428
    stuck: false
  - slip: 0.05055351673672389
    egp_pa: 2401.0795335991966
    power_w: 7.5758093784664124
    stuck: false
  - slip: 0.050206404618454215
    egp_pa: 2382.1744986368253
    power_w: 7.724759955298177
    stuck: false
  - slip: 0.05010193379415275
    egp_pa: 2367.5651878443678
    power_w: 7.887473831528686
    stuck: false
  - slip: 0.049785133785283396
    egp_pa: 2356.9729671902337
    power_w: 8.041987240918449
    stuck: false
  - slip: 0.04977301020757933
    egp_pa: 2350.42403555674
    power_w: 8.201903395154387
    stuck: false
  winner_radius_m: 0.165
soil_match_threshold: 0.15
