# Wheel look-up table made by `wheel-reconfig table build`; do not edit by hand
# (the fingerprint ties it to the model and rover configuration that made it).
format: wheel-reconfig-table/1
fingerprint: 217e0267fdf11676c581b256922196c9fd9e587dc233f90a730a41a930b24d0a
model: steady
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
  width_m: 0.21999999999999997
- radius_m: 0.135
  width_m: 0.21499999999999997
- radius_m: 0.14
  width_m: 0.20999999999999996
- radius_m: 0.14500000000000002
  width_m: 0.20499999999999996
- radius_m: 0.15000000000000002
  width_m: 0.19999999999999996
- radius_m: 0.155
  width_m: 0.19499999999999998
- radius_m: 0.16
  width_m: 0.18999999999999997
- radius_m: 0.165
  width_m: 0.18499999999999997
- radius_m: 0.17
  width_m: 0.17999999999999997
cells:
- soil: dry_sand
  terrain:
    kind: flat
  metrics:
  - slip: 0.00933244196792453
    egp_pa: 2483.5153846153853
    power_w: 5.064211456837796
    stuck: false
  - slip: 0.008931084329313782
    egp_pa: 2447.1503875968997
    power_w: 5.1603732416374015
    stuck: false
  - slip: 0.008553255669652163
    egp_pa: 2415.936734693878
    power_w: 5.257372760319868
    stuck: false
  - slip: 0.008196226552184301
    egp_pa: 2389.5219512195126
    power_w: 5.355342582393121
    stuck: false
  - slip: 0.007857588445147534
    egp_pa: 2367.6180000000004
    power_w: 5.454420628166744
    stuck: false
  - slip: 0.0075351981685825705
    egp_pa: 2349.993052109182
    power_w: 5.554751063079195
    stuck: false
  - slip: 0.007227132045269768
    egp_pa: 2336.465131578948
    power_w: 5.6564853278892
    stuck: false
  - slip: 0.0069316475736232504
    egp_pa: 2326.897297297298
    power_w: 5.7597833136515675
    stuck: false
  - slip: 0.006647150933436448
    egp_pa: 2321.1941176470596
    power_w: 5.86481469768276
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.0792178053107996
    egp_pa: 2474.064858783129
    power_w: 14.98636074301345
    stuck: false
  - slip: 0.07736160474343405
    egp_pa: 2437.8382415571914
    power_w: 15.453300866379521
    stuck: false
  - slip: 0.07561388475419849
    egp_pa: 2406.7433660271254
    power_w: 15.921273259935603
    stuck: false
  - slip: 0.0739635624691053
    egp_pa: 2380.4290987787213
    power_w: 16.39040112711865
    stuck: false
  - slip: 0.07240092046881973
    egp_pa: 2358.608498706583
    power_w: 16.86081500859443
    stuck: false
  - slip: 0.07091738126629003
    egp_pa: 2341.050619063606
    power_w: 17.332653432178716
    stuck: false
  - slip: 0.06950532313443353
    egp_pa: 2327.5741763551805
    power_w: 17.806063752411816
    stuck: false
  - slip: 0.06815792836118327
    egp_pa: 2318.04275057158
    power_w: 18.28120320830884
    stuck: false
  - slip: 0.06686905657033206
    egp_pa: 2312.361273241748
    power_w: 18.758240132391037
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.16151592484656965
    egp_pa: 2445.7852054943273
    power_w: 24.79299731336519
    stuck: false
  - slip: 0.15795327567017112
    egp_pa: 2409.972674492257
    power_w: 25.62679040445971
    stuck: false
  - slip: 0.15460471216061714
    egp_pa: 2379.2332271135288
    power_w: 26.461817204940274
    stuck: false
  - slip: 0.15144870862777415
    egp_pa: 2353.219743553835
    power_w: 27.298188504629124
    stuck: false
  - slip: 0.14846644733297212
    egp_pa: 2331.6485625712585
    power_w: 28.136024615782034
    stuck: false
  - slip: 0.1456413715343899
    egp_pa: 2314.2913772419442
    power_w: 28.975455720312127
    stuck: false
  - slip: 0.1429588220131794
    egp_pa: 2300.9689762216367
    power_w: 29.816622479702588
    stuck: false
  - slip: 0.1404057386667503
    egp_pa: 2291.546498841532
    power_w: 30.659676891500894
    stuck: false
  - slip: 0.13797041317890116
    egp_pa: 2285.9299633051555
    power_w: 31.50478339049573
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.262770871939434
    egp_pa: 2398.8916499862294
    power_w: 34.414626263468435
    stuck: false
  - slip: 0.2571121883536609
    egp_pa: 2363.765760193149
    power_w: 35.60851316547051
    stuck: false
  - slip: 0.2518080816615377
    egp_pa: 2333.6156867212976
    power_w: 36.80385424342468
    stuck: false
  - slip: 0.24682301707400225
    egp_pa: 2308.1009651675745
    power_w: 38.00074382132506
    stuck: false
  - slip: 0.242126042413464
    egp_pa: 2286.943372986872
    power_w: 39.199288338676794
    stuck: false
  - slip: 0.23769002614082982
    egp_pa: 2269.918980632131
    power_w: 40.39960630017292
    stuck: false
  - slip: 0.23349104049826838
    egp_pa: 2256.852012815992
    power_w: 41.60182857330943
    stuck: false
  - slip: 0.22950785743294805
    egp_pa: 2247.610194581692
    power_w: 42.8060989992121
    stuck: false
  - slip: 0.22572153286843583
    egp_pa: 2242.101346065561
    power_w: 44.01257530110833
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.39461371281052693
    egp_pa: 2333.741080531355
    power_w: 43.79020189405978
    stuck: false
  - slip: 0.38621800837288844
    egp_pa: 2299.569161178182
    power_w: 45.334582973566256
    stuck: false
  - slip: 0.3783819150731235
    egp_pa: 2270.2379218774404
    power_w: 46.88069039851288
    stuck: false
  - slip: 0.37104918067998605
    egp_pa: 2245.4161447669217
    power_w: 48.42859535696792
    stuck: false
  - slip: 0.3641710785371388
    egp_pa: 2224.8331634398915
    power_w: 49.97838475112317
    stuck: false
  - slip: 0.35770513546873917
    egp_pa: 2208.2711299651532
    power_w: 51.530160346748985
    stuck: false
  - slip: 0.35161411865171743
    egp_pa: 2195.559042868314
    power_w: 53.08403929820052
    stuck: false
  - slip: 0.3458651965404419
    egp_pa: 2186.5682195969453
    power_w: 54.64015348269217
    stuck: false
  - slip: 0.34042926658922684
    egp_pa: 2181.2089837646
    power_w: 56.19865066094049
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.5807691218350232
    egp_pa: 2250.8293323022444
    power_w: 52.877600421900766
    stuck: false
  - slip: 0.5684592622327721
    egp_pa: 2217.8714523288263
    power_w: 54.75991930927758
    stuck: false
  - slip: 0.5570532291112046
    egp_pa: 2189.5822756409584
    power_w: 56.64438537847106
    stuck: false
  - slip: 0.5464591816853193
    egp_pa: 2165.642351685254
    power_w: 58.531031914154525
    stuck: false
  - slip: 0.5365983537647643
    egp_pa: 2145.7906301281396
    power_w: 60.41991450274742
    stuck: false
  - slip: 0.5274027874875306
    egp_pa: 2129.8170026085754
    power_w: 62.31110924691873
    stuck: false
  - slip: 0.5188135335836
    egp_pa: 2117.5565428896116
    power_w: 64.20471172457361
    stuck: false
  - slip: 0.5107792088938269
    egp_pa: 2108.885140175076
    power_w: 66.10083656336296
    stuck: false
  - slip: 0.5032548304800045
    egp_pa: 2103.7163040471955
    power_w: 67.99961754758135
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.8813044992347921
    egp_pa: 2150.7874137664044
    power_w: 61.69150343864875
    stuck: false
  - slip: 0.8624265014229687
    egp_pa: 2119.2944025398506
    power_w: 63.89551201065365
    stuck: false
  - slip: 0.8451904624790759
    egp_pa: 2092.262586180924
    power_w: 66.10261892894451
    stuck: false
  - slip: 0.8294246406288083
    egp_pa: 2069.3867126566583
    power_w: 68.31276973183685
    stuck: false
  - slip: 0.8149849418806212
    egp_pa: 2050.4173344573055
    power_w: 70.5259515444384
    stuck: false
  - slip: 0.8017498602098362
    egp_pa: 2035.1536818434797
    power_w: 72.7421878025583
    stuck: false
  - slip: 0.7896165718866609
    egp_pa: 2023.43815900392
    power_w: 74.96153467725729
    stuck: false
  - slip: 0.7784978957612054
    egp_pa: 2015.1521714568114
    power_w: 77.1840788274241
    stuck: false
  - slip: 0.7683199141385151
    egp_pa: 2010.2130729973585
    power_w: 79.40993623264106
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.0771998370885262
    egp_pa: 2472.978126767915
    power_w: 14.55562851974343
    stuck: false
  - slip: 0.07538619049136126
    egp_pa: 2436.767422069332
    power_w: 15.006504796165686
    stuck: false
  - slip: 0.07367898333707666
    egp_pa: 2405.686204951101
    power_w: 15.458405588068757
    stuck: false
  - slip: 0.07206732884817577
    egp_pa: 2379.3834962342257
    power_w: 15.91145420447092
    stuck: false
  - slip: 0.07054168434709435
    egp_pa: 2357.5724808520786
    power_w: 16.365781306487513
    stuck: false
  - slip: 0.06909362836778525
    egp_pa: 2340.0223135008227
    power_w: 16.821525450967194
    stuck: false
  - slip: 0.06771567946779991
    egp_pa: 2326.5517903145515
    power_w: 17.27883396655043
    stuck: false
  - slip: 0.06640114670682223
    egp_pa: 2317.0245512059746
    power_w: 17.737863994391454
    stuck: false
  - slip: 0.06514400481292817
    egp_pa: 2311.345569462823
    power_w: 18.19878367379554
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.15862201317452046
    egp_pa: 2442.5274194056265
    power_w: 23.69647466702513
    stuck: false
  - slip: 0.15512077351992193
    egp_pa: 2406.7625906977055
    power_w: 24.48932311668295
    stuck: false
  - slip: 0.15183293490179176
    egp_pa: 2376.064088265337
    power_w: 25.283389172251063
    stuck: false
  - slip: 0.14873700685536523
    egp_pa: 2350.085254667819
    power_w: 26.078783710348375
    stuck: false
  - slip: 0.145814222761405
    egp_pa: 2328.54280650003
    power_w: 26.875626975964153
    stuck: false
  - slip: 0.1430480888797909
    egp_pa: 2311.2087409429582
    power_w: 27.674048973500906
    stuck: false
  - slip: 0.1404240178769267
    egp_pa: 2297.904085361872
    power_w: 28.474190078140424
    stuck: false
  - slip: 0.1379290283545249
    egp_pa: 2288.494158722389
    power_w: 29.27620189172866
    stuck: false
  - slip: 0.1355514961371701
    egp_pa: 2282.8851044117946
    power_w: 30.080248341282186
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.26079364441427977
    egp_pa: 2395.27756390963
    power_w: 32.25004969314004
    stuck: false
  - slip: 0.25517283643945216
    egp_pa: 2360.2045935509186
    power_w: 33.362788650407154
    stuck: false
  - slip: 0.2499164467115614
    egp_pa: 2330.099943122973
    power_w: 34.476965017975594
    stuck: false
  - slip: 0.24498780736192183
    egp_pa: 2304.623661154429
    power_w: 35.592672373475644
    stuck: false
  - slip: 0.24035507976081097
    egp_pa: 2283.497944260513
    power_w: 36.71001644842698
    stuck: false
  - slip: 0.23599044319720555
    egp_pa: 2266.499200258574
    power_w: 37.8291149916833
    stuck: false
  - slip: 0.23186944212006613
    egp_pa: 2253.4519186781386
    power_w: 38.9500981473987
    stuck: false
  - slip: 0.22797045438665925
    egp_pa: 2244.224023843257
    power_w: 40.07310904546843
    stuck: false
  - slip: 0.2242742519911581
    egp_pa: 2238.723474765209
    power_w: 41.19830452011252
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.39821041274149366
    egp_pa: 2335.409509207477
    power_w: 40.084454402661834
    stuck: false
  - slip: 0.3897008397018319
    egp_pa: 2301.2131598047836
    power_w: 41.48894113068691
    stuck: false
  - slip: 0.3818030072319984
    egp_pa: 2271.860951133804
    power_w: 42.8951834934601
    stuck: false
  - slip: 0.37445470420110827
    egp_pa: 2247.021428539406
    power_w: 44.30324731908219
    stuck: false
  - slip: 0.36760251571590496
    egp_pa: 2226.423732111128
    power_w: 45.71321562471368
    stuck: false
  - slip: 0.3612002965146895
    egp_pa: 2209.849858174817
    power_w: 47.12518747107474
    stuck: false
  - slip: 0.3552079629776123
    egp_pa: 2197.128683004403
    power_w: 48.539277671749566
    stuck: false
  - slip: 0.3495905232518078
    egp_pa: 2188.131432050249
    power_w: 49.955616888535815
    stuck: false
  - slip: 0.3443172920027509
    egp_pa: 2182.768364814832
    power_w: 51.37435208098949
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.021864334996560302
    egp_pa: 2483.5153846153853
    power_w: 1.4614809853567863
    stuck: false
  - slip: 0.02104707923749945
    egp_pa: 2447.1503875968997
    power_w: 1.4909516840302786
    stuck: false
  - slip: 0.020290689782566367
    egp_pa: 2415.936734693878
    power_w: 1.520800621010153
    stuck: false
  - slip: 0.01958867705768254
    egp_pa: 2389.5219512195126
    power_w: 1.5510798398966017
    stuck: false
  - slip: 0.01893542803467352
    egp_pa: 2367.6180000000004
    power_w: 1.5818430405752082
    stuck: false
  - slip: 0.01832606159876706
    egp_pa: 2349.993052109182
    power_w: 1.613146061855133
    stuck: false
  - slip: 0.01775631132611243
    egp_pa: 2336.465131578948
    power_w: 1.6450473897619133
    stuck: false
  - slip: 0.017222429745022354
    egp_pa: 2326.897297297298
    power_w: 1.6776087023393416
    stuck: false
  - slip: 0.016721109563515607
    egp_pa: 2321.1941176470596
    power_w: 1.710895462856783
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.20790488340232977
    egp_pa: 2474.064858783129
    power_w: 11.226825949859602
    stuck: false
  - slip: 0.20335519878971975
    egp_pa: 2437.8382415571914
    power_w: 11.627591749180752
    stuck: false
  - slip: 0.19902369190517022
    egp_pa: 2406.7433660271254
    power_w: 12.028790413312095
    stuck: false
  - slip: 0.1948888488587038
    egp_pa: 2380.4290987787213
    power_w: 12.43047193353489
    stuck: false
  - slip: 0.19093168392339263
    egp_pa: 2358.608498706583
    power_w: 12.83268842882741
    stuck: false
  - slip: 0.18713534068309334
    egp_pa: 2341.050619063606
    power_w: 13.23549458141602
    stuck: false
  - slip: 0.18348476408731615
    egp_pa: 2327.5741763551805
    power_w: 13.638948110038541
    stuck: false
  - slip: 0.17996642851596653
    egp_pa: 2318.04275057158
    power_w: 14.04311028984965
    stuck: false
  - slip: 0.17656811036920667
    egp_pa: 2312.361273241748
    power_w: 14.448046529544726
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.43157381902506614
    egp_pa: 2445.7852054943273
    power_w: 20.91959493368205
    stuck: false
  - slip: 0.4226076020627215
    egp_pa: 2409.972674492257
    power_w: 21.688441711650626
    stuck: false
  - slip: 0.4140549976444265
    egp_pa: 2379.2332271135288
    power_w: 22.457784786147386
    stuck: false
  - slip: 0.40587581177438603
    egp_pa: 2353.219743553835
    power_w: 23.227670622717298
    stuck: false
  - slip: 0.39803446616932586
    egp_pa: 2331.6485625712585
    power_w: 23.998148405465514
    stuck: false
  - slip: 0.3904992753892504
    egp_pa: 2314.2913772419442
    power_w: 24.769270398817312
    stuck: false
  - slip: 0.38324185098697516
    egp_pa: 2300.9689762216367
    power_w: 25.541092362898127
    stuck: false
  - slip: 0.3762366060820589
    egp_pa: 2291.546498841532
    power_w: 26.313674028617626
    stuck: false
  - slip: 0.3694603399580748
    egp_pa: 2285.9299633051555
    power_w: 27.087079648014125
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.7149372444950013
    egp_pa: 2398.8916499862294
    power_w: 30.47492721595283
    stuck: false
  - slip: 0.7004955013630181
    egp_pa: 2363.765760193149
    power_w: 31.605800881930364
    stuck: false
  - slip: 0.6867280398732943
    egp_pa: 2333.6156867212976
    power_w: 32.737254371909444
    stuck: false
  - slip: 0.6735697672143688
    egp_pa: 2308.1009651675745
    power_w: 33.8693284089143
    stuck: false
  - slip: 0.6609630671433387
    egp_pa: 2286.943372986872
    power_w: 35.00206728290786
    stuck: false
  - slip: 0.648856627812027
    egp_pa: 2269.918980632131
    power_w: 36.13551909112465
    stuck: false
  - slip: 0.6372044759294287
    egp_pa: 2256.852012815992
    power_w: 37.26973605649111
    stuck: false
  - slip: 0.6259651739159494
    egp_pa: 2247.610194581692
    power_w: 38.404774925211484
    stuck: false
  - slip: 0.6151011466485181
    egp_pa: 2242.101346065561
    power_w: 39.5406974481224
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.20287471980239735
    egp_pa: 2472.978126767915
    power_w: 10.806136454717137
    stuck: false
  - slip: 0.19843124587391037
    egp_pa: 2436.767422069332
    power_w: 11.190872652974566
    stuck: false
  - slip: 0.19420215668077365
    egp_pa: 2405.686204951101
    power_w: 11.57604003844612
    stuck: false
  - slip: 0.19016629933433707
    egp_pa: 2379.3834962342257
    power_w: 11.961688576543427
    stuck: false
  - slip: 0.1863050118666641
    egp_pa: 2357.5724808520786
    power_w: 12.347870349155922
    stuck: false
  - slip: 0.18260172991446136
    egp_pa: 2340.0223135008227
    power_w: 12.734639990181833
    stuck: false
  - slip: 0.17904166340927744
    egp_pa: 2326.5517903145515
    power_w: 13.12205515855533
    stuck: false
  - slip: 0.17561152855783962
    egp_pa: 2317.0245512059746
    power_w: 13.510177057680806
    stuck: false
  - slip: 0.17229932376232887
    egp_pa: 2311.345569462823
    power_w: 13.899071011880837
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.42608621894304827
    egp_pa: 2442.5274194056265
    power_w: 19.850732194965502
    stuck: false
  - slip: 0.4172630191371823
    egp_pa: 2406.7625906977055
    power_w: 20.578740835079206
    stuck: false
  - slip: 0.40885232983295466
    egp_pa: 2376.064088265337
    power_w: 21.307244743662743
    stuck: false
  - slip: 0.4008140657445548
    egp_pa: 2350.085254667819
    power_w: 22.036290165252538
    stuck: false
  - slip: 0.39311276472988904
    egp_pa: 2328.54280650003
    power_w: 22.76592595176467
    stuck: false
  - slip: 0.3857168648360848
    egp_pa: 2311.2087409429582
    power_w: 23.49620407984282
    stuck: false
  - slip: 0.3785981056856914
    egp_pa: 2297.904085361872
    power_w: 24.227180021352503
    stuck: false
  - slip: 0.37173103167746074
    egp_pa: 2288.494158722389
    power_w: 24.958913213354414
    stuck: false
  - slip: 0.3650925755874075
    egp_pa: 2282.8851044117946
    power_w: 25.691467596404546
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.6680135487603651
    egp_pa: 1815.8875423558538
    power_w: 17.91098865616848
    stuck: true
  - slip: 0.659515568517811
    egp_pa: 1789.2983190827704
    power_w: 18.571386118643346
    stuck: true
  - slip: 0.6514200747149084
    egp_pa: 1766.4756364414086
    power_w: 19.23218598827264
    stuck: true
  - slip: 0.6436881307145322
    egp_pa: 1747.161773301175
    power_w: 19.893420721582643
    stuck: true
  - slip: 0.6362853057974326
    egp_pa: 1731.1461237125804
    power_w: 20.55512514963487
    stuck: true
  - slip: 0.6291809670360544
    egp_pa: 1718.2591798636038
    power_w: 21.217336697423345
    stuck: true
  - slip: 0.6223476963793146
    egp_pa: 1708.3678852426783
    power_w: 21.8800956539226
    stuck: true
  - slip: 0.615760804873931
    egp_pa: 1701.372111756836
    power_w: 22.54344543042987
    stuck: true
  - slip: 0.6093979325531663
    egp_pa: 1697.2020820711573
    power_w: 23.207433138863482
    stuck: true
  winner_radius_m: null
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.759793464063192
    egp_pa: 1213.831777401047
    power_w: 11.406402165150322
    stuck: true
  - slip: 0.7544856437951238
    egp_pa: 1196.0581854838913
    power_w: 11.826472414224455
    stuck: true
  - slip: 0.7494279675069885
    egp_pa: 1180.8023412812904
    power_w: 12.24680482284839
    stuck: true
  - slip: 0.7445962047107416
    egp_pa: 1167.8919708551705
    power_w: 12.667421438194848
    stuck: true
  - slip: 0.7399689257424056
    egp_pa: 1157.1862944556647
    power_w: 13.088345859644974
    stuck: true
  - slip: 0.7355270608081069
    egp_pa: 1148.572004422496
    power_w: 13.509603358144929
    stuck: true
  - slip: 0.7312535379116525
    egp_pa: 1141.9601590023008
    power_w: 13.931221063813446
    stuck: true
  - slip: 0.7271329821025592
    egp_pa: 1137.283827474855
    power_w: 14.353228187117029
    stuck: true
  - slip: 0.7231514634653442
    egp_pa: 1134.496367113397
    power_w: 14.775656277040213
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.008343263907743922
    egp_pa: 2483.5153846153853
    power_w: 0.772177445912476
    stuck: false
  - slip: 0.008045239268107603
    egp_pa: 2447.1503875968997
    power_w: 0.787612753057715
    stuck: false
  - slip: 0.007770676385783102
    egp_pa: 2415.936734693878
    power_w: 0.8032797288916669
    stuck: false
  - slip: 0.0075171118148353
    egp_pa: 2389.5219512195126
    power_w: 0.8192062522057029
    stuck: false
  - slip: 0.007282420792326179
    egp_pa: 2367.6180000000004
    power_w: 0.8354210203588508
    stuck: false
  - slip: 0.007064761826068833
    egp_pa: 2349.993052109182
    power_w: 0.8519538005613754
    stuck: false
  - slip: 0.006862531848752837
    egp_pa: 2336.465131578948
    power_w: 0.8688356896824416
    stuck: false
  - slip: 0.0066743296705518785
    egp_pa: 2326.897297297298
    power_w: 0.8860993880530259
    stuck: false
  - slip: 0.00649892600254004
    egp_pa: 2321.1941176470596
    power_w: 0.9037794930150795
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.14965991664485745
    egp_pa: 2474.064858783129
    power_w: 10.475510806917555
    stuck: false
  - slip: 0.14680873288526228
    egp_pa: 2437.8382415571914
    power_w: 10.862364697797759
    stuck: false
  - slip: 0.144107983262791
    egp_pa: 2406.7433660271254
    power_w: 11.249484342378608
    stuck: false
  - slip: 0.1415441947960652
    egp_pa: 2380.4290987787213
    power_w: 11.636896772021274
    stuck: false
  - slip: 0.13910552048033442
    egp_pa: 2358.608498706583
    power_w: 12.024630114506351
    stuck: false
  - slip: 0.13678149573834408
    egp_pa: 2341.050619063606
    power_w: 12.412713823759944
    stuck: false
  - slip: 0.1345628384059522
    egp_pa: 2327.5741763551805
    power_w: 12.80117892455209
    stuck: false
  - slip: 0.13244128342363995
    egp_pa: 2318.04275057158
    power_w: 13.190058276799178
    stuck: false
  - slip: 0.1304094454273331
    egp_pa: 2312.361273241748
    power_w: 13.579386864606548
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.3321828804255463
    egp_pa: 2445.7852054943273
    power_w: 20.105133564025763
    stuck: false
  - slip: 0.3261864168611202
    egp_pa: 2409.972674492257
    power_w: 20.86042343093972
    stuck: false
  - slip: 0.32051977992951836
    egp_pa: 2379.2332271135288
    power_w: 21.616020470998365
    stuck: false
  - slip: 0.31515461116177423
    egp_pa: 2353.219743553835
    power_w: 22.37195023100631
    stuck: false
  - slip: 0.31006604109775754
    egp_pa: 2331.6485625712585
    power_w: 23.128239927749945
    stuck: false
  - slip: 0.30523217419160065
    egp_pa: 2314.2913772419442
    power_w: 23.88491837164176
    stuck: false
  - slip: 0.300633672693718
    egp_pa: 2300.9689762216367
    power_w: 24.64201625340749
    stuck: false
  - slip: 0.29625341301366076
    egp_pa: 2291.546498841532
    power_w: 25.39956639424595
    stuck: false
  - slip: 0.29207620172269455
    egp_pa: 2285.9299633051555
    power_w: 26.157604027431404
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5883574888768558
    egp_pa: 2398.8916499862294
    power_w: 29.594559506008963
    stuck: false
  - slip: 0.5782905433485847
    egp_pa: 2363.765760193149
    power_w: 30.71254637845132
    stuck: false
  - slip: 0.5688426024476995
    egp_pa: 2333.6156867212976
    power_w: 31.830902689881455
    stuck: false
  - slip: 0.5599634100119781
    egp_pa: 2308.1009651675745
    power_w: 32.949652364057016
    stuck: false
  - slip: 0.5516093208313507
    egp_pa: 2286.943372986872
    power_w: 34.06882139132392
    stuck: false
  - slip: 0.5437423711328558
    egp_pa: 2269.918980632131
    power_w: 35.1884379851937
    stuck: false
  - slip: 0.5363295261026639
    egp_pa: 2256.852012815992
    power_w: 36.3085327784746
    stuck: false
  - slip: 0.5293420702508049
    egp_pa: 2247.610194581692
    power_w: 37.42913906051584
    stuck: false
  - slip: 0.5227551192665593
    egp_pa: 2242.101346065561
    power_w: 38.550293269352935
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 0.9408847244987764
    egp_pa: 2224.8331634398915
    power_w: 44.78246469624169
    stuck: false
  - slip: 0.92972274098549
    egp_pa: 2208.2711299651532
    power_w: 46.25700954877972
    stuck: false
  - slip: 0.9194910833391764
    egp_pa: 2195.559042868314
    power_w: 47.7321720338049
    stuck: false
  - slip: 0.9101506638499244
    egp_pa: 2186.5682195969453
    power_w: 49.207990818865284
    stuck: false
  - slip: 0.901671263320771
    egp_pa: 2181.2089837646
    power_w: 50.684509293122574
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  - slip: 1.0
    egp_pa: 0.0
    power_w: 0.0
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.14676705639152293
    egp_pa: 2472.978126767915
    power_w: 10.057375781586405
    stuck: false
  - slip: 0.14397908996068368
    egp_pa: 2436.767422069332
    power_w: 10.428212766594942
    stuck: false
  - slip: 0.14134005303059383
    egp_pa: 2405.686204951101
    power_w: 10.799314570887848
    stuck: false
  - slip: 0.1388366488318271
    egp_pa: 2379.3834962342257
    power_w: 11.170708223528472
    stuck: false
  - slip: 0.13645719322913852
    egp_pa: 2357.5724808520786
    power_w: 11.542421791059056
    stuck: false
  - slip: 0.13419137587643903
    egp_pa: 2340.0223135008227
    power_w: 11.914484760819093
    stuck: false
  - slip: 0.1320300597630749
    egp_pa: 2326.5517903145515
    power_w: 12.286928183084182
    stuck: false
  - slip: 0.1299651175319773
    egp_pa: 2317.0245512059746
    power_w: 12.659784850647029
    stuck: false
  - slip: 0.12798929689813665
    egp_pa: 2311.345569462823
    power_w: 13.033089716902424
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.33474583236171357
    egp_pa: 2442.5274194056265
    power_w: 19.04215120890484
    stuck: false
  - slip: 0.3287986867738753
    egp_pa: 2406.7625906977055
    power_w: 19.756663313603212
    stuck: false
  - slip: 0.3231939793255243
    egp_pa: 2376.064088265337
    power_w: 20.471483868565137
    stuck: false
  - slip: 0.31790284026103943
    egp_pa: 2350.085254667819
    power_w: 21.186638554146104
    stuck: false
  - slip: 0.31290004929542076
    egp_pa: 2328.54280650003
    power_w: 21.90215458320575
    stuck: false
  - slip: 0.3081635057485029
    egp_pa: 2311.2087409429582
    power_w: 22.61806073648804
    stuck: false
  - slip: 0.3036738039169457
    egp_pa: 2297.904085361872
    power_w: 23.334387805696064
    stuck: false
  - slip: 0.2994138802473839
    egp_pa: 2288.494158722389
    power_w: 24.05116876806178
    stuck: false
  - slip: 0.29536872193158276
    egp_pa: 2282.8851044117946
    power_w: 24.76843890412477
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.595336293521833
    egp_pa: 1815.8875423558538
    power_w: 17.283302294708193
    stuck: true
  - slip: 0.5894678556475348
    egp_pa: 1789.2983190827704
    power_w: 17.933836494769317
    stuck: true
  - slip: 0.5839724817682094
    egp_pa: 1766.4756364414086
    power_w: 18.584628006090774
    stuck: true
  - slip: 0.5788204737623124
    egp_pa: 1747.161773301175
    power_w: 19.23569558054828
    stuck: true
  - slip: 0.5739861729262168
    egp_pa: 1731.1461237125804
    power_w: 19.887059406742715
    stuck: true
  - slip: 0.5694474017089146
    egp_pa: 1718.2591798636038
    power_w: 20.538741083924496
    stuck: true
  - slip: 0.5651850227968926
    egp_pa: 1708.3678852426783
    power_w: 21.190764002249516
    stuck: true
  - slip: 0.5611825796488454
    egp_pa: 1701.372111756836
    power_w: 21.84315340064437
    stuck: true
  - slip: 0.5574260140206507
    egp_pa: 1697.2020820711573
    power_w: 22.495936619041323
    stuck: true
  winner_radius_m: null
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.7113916183921515
    egp_pa: 1213.831777401047
    power_w: 10.991726488478877
    stuck: true
  - slip: 0.7077471925158176
    egp_pa: 1196.0581854838913
    power_w: 11.40516577207374
    stuck: true
  - slip: 0.7043268517022484
    egp_pa: 1180.8023412812904
    power_w: 11.818770980919316
    stuck: true
  - slip: 0.7011123798559109
    egp_pa: 1167.8919708551705
    power_w: 12.232554696628428
    stuck: true
  - slip: 0.6980879702376009
    egp_pa: 1157.1862944556647
    power_w: 12.646530364487038
    stuck: true
  - slip: 0.6952398875603536
    egp_pa: 1148.572004422496
    power_w: 13.060712386078261
    stuck: true
  - slip: 0.692556194905686
    egp_pa: 1141.9601590023008
    power_w: 13.475116227537569
    stuck: true
  - slip: 0.690026533004593
    egp_pa: 1137.283827474855
    power_w: 13.88975854483899
    stuck: true
  - slip: 0.6876419424799393
    egp_pa: 1134.496367113397
    power_w: 14.304657328152695
    stuck: true
  winner_radius_m: null
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.003867901200739415
    egp_pa: 2483.5153846153853
    power_w: 2.5906085494196986
    stuck: false
  - slip: 0.00396404942728615
    egp_pa: 2447.1503875968997
    power_w: 2.616046283273235
    stuck: false
  - slip: 0.004048778601688456
    egp_pa: 2415.936734693878
    power_w: 2.640932315364438
    stuck: false
  - slip: 0.004123961385389302
    egp_pa: 2389.5219512195126
    power_w: 2.6652920353125467
    stuck: false
  - slip: 0.004191149586847813
    egp_pa: 2367.6180000000004
    power_w: 2.689149341668923
    stuck: false
  - slip: 0.0042516372106707855
    egp_pa: 2349.993052109182
    power_w: 2.712526707233934
    stuck: false
  - slip: 0.004306509718170795
    egp_pa: 2336.465131578948
    power_w: 2.735445253997497
    stuck: false
  - slip: 0.00435668282817997
    egp_pa: 2326.897297297298
    power_w: 2.757924832258084
    stuck: false
  - slip: 0.004402933311633132
    egp_pa: 2321.1941176470596
    power_w: 2.7799841003902515
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06914090022327957
    egp_pa: 2474.064858783129
    power_w: 12.389221169522756
    stuck: false
  - slip: 0.0687577149220719
    egp_pa: 2437.8382415571914
    power_w: 12.784166570189
    stuck: false
  - slip: 0.0684178984530871
    egp_pa: 2406.7433660271254
    power_w: 13.178683092837431
    stuck: false
  - slip: 0.06811932454139064
    egp_pa: 2380.4290987787213
    power_w: 13.572785747079564
    stuck: false
  - slip: 0.06786008219517943
    egp_pa: 2358.608498706583
    power_w: 13.966489404109296
    stuck: false
  - slip: 0.06763845918478179
    egp_pa: 2341.050619063606
    power_w: 14.359808649629002
    stuck: false
  - slip: 0.06745292634701307
    egp_pa: 2327.5741763551805
    power_w: 14.752757683101962
    stuck: false
  - slip: 0.06730212312602961
    egp_pa: 2318.04275057158
    power_w: 15.145350269885455
    stuck: false
  - slip: 0.06718484419186649
    egp_pa: 2312.361273241748
    power_w: 15.537599685727045
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.1461345717281579
    egp_pa: 2445.7852054943273
    power_w: 22.08917982102254
    stuck: false
  - slip: 0.14525299692285915
    egp_pa: 2409.972674492257
    power_w: 22.8506637155552
    stuck: false
  - slip: 0.1444826343708918
    egp_pa: 2379.2332271135288
    power_w: 23.611852160194488
    stuck: false
  - slip: 0.14381666873306304
    egp_pa: 2353.219743553835
    power_w: 24.372749617507935
    stuck: false
  - slip: 0.14324916014851027
    egp_pa: 2331.6485625712585
    power_w: 25.133361814278643
    stuck: false
  - slip: 0.14277493064540678
    egp_pa: 2314.2913772419442
    power_w: 25.893695377655916
    stuck: false
  - slip: 0.14238946957056925
    egp_pa: 2300.9689762216367
    power_w: 26.65375756248079
    stuck: false
  - slip: 0.14208885454683934
    egp_pa: 2291.546498841532
    power_w: 27.413556046752518
    stuck: false
  - slip: 0.1418696851961464
    egp_pa: 2285.9299633051555
    power_w: 28.173098778367134
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.24128369505302386
    egp_pa: 2398.8916499862294
    power_w: 31.618297684993024
    stuck: false
  - slip: 0.23989197040898766
    egp_pa: 2363.765760193149
    power_w: 32.7406541265039
    stuck: false
  - slip: 0.2387019133387812
    egp_pa: 2333.6156867212976
    power_w: 33.862861509555415
    stuck: false
  - slip: 0.23770095408881553
    egp_pa: 2308.1009651675745
    power_w: 34.98491390302706
    stuck: false
  - slip: 0.23687827856617166
    egp_pa: 2286.943372986872
    power_w: 36.1068080986491
    stuck: false
  - slip: 0.2362245880848968
    egp_pa: 2269.918980632131
    power_w: 37.228543029006815
    stuck: false
  - slip: 0.23573190262211308
    egp_pa: 2256.852012815992
    power_w: 38.3501193190083
    stuck: false
  - slip: 0.2353933989837635
    egp_pa: 2247.610194581692
    power_w: 39.47153893872856
    stuck: false
  - slip: 0.23520327723727033
    egp_pa: 2242.101346065561
    power_w: 40.59280493392153
    stuck: false
  winner_radius_m: 0.14
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.3659637550407283
    egp_pa: 2333.741080531355
    power_w: 40.909129264028834
    stuck: false
  - slip: 0.36409115336331777
    egp_pa: 2299.569161178182
    power_w: 42.38409037664722
    stuck: false
  - slip: 0.3625535041640623
    egp_pa: 2270.2379218774404
    power_w: 43.85907200531463
    stuck: false
  - slip: 0.36133085183518715
    egp_pa: 2245.4161447669217
    power_w: 45.33405835869465
    stuck: false
  - slip: 0.36040631151280084
    egp_pa: 2224.8331634398915
    power_w: 46.809037975262555
    stuck: false
  - slip: 0.3597656492363722
    egp_pa: 2208.2711299651532
    power_w: 48.28400291971542
    stuck: false
  - slip: 0.35939694273758555
    egp_pa: 2195.559042868314
    power_w: 49.758948158478916
    stuck: false
  - slip: 0.35929030433951253
    egp_pa: 2186.5682195969453
    power_w: 51.23387086502018
    stuck: false
  - slip: 0.3594376666451555
    egp_pa: 2181.2089837646
    power_w: 52.70877081857385
    stuck: false
  winner_radius_m: 0.135
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.5431711455758067
    egp_pa: 2250.8293323022444
    power_w: 49.90401314528354
    stuck: false
  - slip: 0.5410116458974943
    egp_pa: 2217.8714523288263
    power_w: 51.720925722778375
    stuck: false
  - slip: 0.5394152368967317
    egp_pa: 2189.5822756409584
    power_w: 53.5380866912013
    stuck: false
  - slip: 0.5383523410926729
    egp_pa: 2165.642351685254
    power_w: 55.35547187035834
    stuck: false
  - slip: 0.5377988200351065
    egp_pa: 2145.7906301281396
    power_w: 57.17306357920205
    stuck: false
  - slip: 0.5377352752537871
    egp_pa: 2129.8170026085754
    power_w: 58.990849598549914
    stuck: false
  - slip: 0.5381464984031099
    egp_pa: 2117.5565428896116
    power_w: 60.80882237401721
    stuck: false
  - slip: 0.5390210411869399
    egp_pa: 2108.885140175076
    power_w: 62.62697840626271
    stuck: false
  - slip: 0.5403508831536786
    egp_pa: 2103.7163040471955
    power_w: 64.44531778969758
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.8299116677015501
    egp_pa: 2150.7874137664044
    power_w: 58.5717990921826
    stuck: false
  - slip: 0.8284027359882801
    egp_pa: 2119.2944025398506
    power_w: 60.718334588600754
    stuck: false
  - slip: 0.8279620290805728
    egp_pa: 2092.262586180924
    power_w: 62.865549531275605
    stuck: false
  - slip: 0.8285508732463037
    egp_pa: 2069.3867126566583
    power_w: 65.01341894986511
    stuck: false
  - slip: 0.8301421797562201
    egp_pa: 2050.4173344573055
    power_w: 67.16192941182541
    stuck: false
  - slip: 0.8327193384155122
    egp_pa: 2035.1536818434797
    power_w: 69.3110778147198
    stuck: false
  - slip: 0.8362754558100798
    egp_pa: 2023.43815900392
    power_w: 71.46087057839839
    stuck: false
  - slip: 0.8408128857510551
    egp_pa: 2015.1521714568114
    power_w: 73.61132317207024
    stuck: false
  - slip: 0.8463430182573611
    egp_pa: 2010.2130729973585
    power_w: 75.76245993480407
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.06726486073193642
    egp_pa: 2472.978126767915
    power_w: 11.965086188557422
    stuck: false
  - slip: 0.06690050302976462
    egp_pa: 2436.767422069332
    power_w: 12.344096783425828
    stuck: false
  - slip: 0.06657817517911133
    egp_pa: 2405.686204951101
    power_w: 12.722674102175048
    stuck: false
  - slip: 0.06629586796160816
    egp_pa: 2379.3834962342257
    power_w: 13.100833581528775
    stuck: false
  - slip: 0.06605177403803122
    egp_pa: 2357.5724808520786
    power_w: 13.4785904662202
    stuck: false
  - slip: 0.06584427347925909
    egp_pa: 2340.0223135008227
    power_w: 13.855959670537487
    stuck: false
  - slip: 0.06567191978852122
    egp_pa: 2326.5517903145515
    power_w: 14.232955688170062
    stuck: false
  - slip: 0.06553342678067618
    egp_pa: 2317.0245512059746
    power_w: 14.609592536513158
    stuck: false
  - slip: 0.06542765661262748
    egp_pa: 2311.345569462823
    power_w: 14.985883748685563
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.14354368515008417
    egp_pa: 2442.5274194056265
    power_w: 21.00894669073211
    stuck: false
  - slip: 0.14271011578087195
    egp_pa: 2406.7625906977055
    power_w: 21.729874790267523
    stuck: false
  - slip: 0.14198734967219723
    egp_pa: 2376.064088265337
    power_w: 22.45049742428131
    stuck: false
  - slip: 0.1413687404305215
    egp_pa: 2350.085254667819
    power_w: 23.17082016377183
    stuck: false
  - slip: 0.1408485131123491
    egp_pa: 2328.54280650003
    power_w: 23.890849750833592
    stuck: false
  - slip: 0.14042165169438983
    egp_pa: 2311.2087409429582
    power_w: 24.61059371904652
    stuck: false
  - slip: 0.14008380582089128
    egp_pa: 2297.904085361872
    power_w: 25.33006013910822
    stuck: false
  - slip: 0.13983121304050694
    egp_pa: 2288.494158722389
    power_w: 26.0492574294233
    stuck: false
  - slip: 0.13966063378056873
    egp_pa: 2282.8851044117946
    power_w: 26.768194215476697
    stuck: false
  winner_radius_m: 0.14
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.23987586027221428
    egp_pa: 2395.27756390963
    power_w: 29.480325584180008
    stuck: false
  - slip: 0.23860152568886392
    egp_pa: 2360.2045935509186
    power_w: 30.522276806483717
    stuck: false
  - slip: 0.23753583596111363
    egp_pa: 2330.099943122973
    power_w: 31.56406276915431
    stuck: false
  - slip: 0.23666639096212974
    egp_pa: 2304.623661154429
    power_w: 32.60567998981771
    stuck: false
  - slip: 0.23598262308460266
    egp_pa: 2283.497944260513
    power_w: 33.647127490429924
    stuck: false
  - slip: 0.235475551144906
    egp_pa: 2266.499200258574
    power_w: 34.688406259128946
    stuck: false
  - slip: 0.23513758023332293
    egp_pa: 2253.4519186781386
    power_w: 35.72951883800451
    stuck: false
  - slip: 0.23496233789204765
    egp_pa: 2244.224023843257
    power_w: 36.77046894930561
    stuck: false
  - slip: 0.234944542874316
    egp_pa: 2238.723474765209
    power_w: 37.81126146874308
    stuck: false
  winner_radius_m: 0.14
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.3703793336486253
    egp_pa: 2335.409509207477
    power_w: 37.233757930433406
    stuck: false
  - slip: 0.3688328412336262
    egp_pa: 2301.2131598047836
    power_w: 38.57004470590838
    stuck: false
  - slip: 0.3676587366016129
    egp_pa: 2271.860951133804
    power_w: 39.906342838947175
    stuck: false
  - slip: 0.3668375675806011
    egp_pa: 2247.021428539406
    power_w: 41.242641432054384
    stuck: false
  - slip: 0.3663534244066146
    egp_pa: 2226.423732111128
    power_w: 42.57893382057566
    stuck: false
  - slip: 0.36619349472524676
    egp_pa: 2209.849858174817
    power_w: 43.915216841588254
    stuck: false
  - slip: 0.3663477141849919
    egp_pa: 2197.128683004403
    power_w: 45.251490278730635
    stuck: false
  - slip: 0.3668084942620766
    egp_pa: 2188.131432050249
    power_w: 46.58775644345662
    stuck: false
  - slip: 0.3675705136976339
    egp_pa: 2182.768364814832
    power_w: 47.92401986386262
    stuck: false
  winner_radius_m: 0.135
soil_match_threshold: 0.15
