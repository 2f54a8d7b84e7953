# Wheel look-up table made by `wheel-reconfig table build`; do not edit by hand
# (the fingerprint ties it to the model and rover configuration that made it).
format: wheel-reconfig-table/1
fingerprint: 405dc24a1ffd5f14c86dabf1e64da5f0af8bb777a1a42d8ef935e708ec76e853
model: plant
made_by: wheel-reconfig 0.1.0 (model version 1)
rover:
  geometry:
    design_radius_m: 0.375
    wheelbase_rear_m: 1.125
    wheelbase_front_m: 1.125
    bogie_pivot_m:
    - 0.9375
    - 1.125
    rocker_pivot_m:
    - 1.375
    - 1.25
    chassis_cg_m:
    - 1.5
    - 1.25
    chassis_gyration_m: 1.25
  masses:
    link_density_kg_per_m: 62.5
    wheel_kg: 31.25
    motor_kg: 31.25
    chassis_kg: 468.75
  gravity_mps2: 3.711
  wheel_spin_inertia_kgm2: 2.197
  contact:
    damping_n_s_per_m: 14800.0
    rest_speed_mps: 0.005
    shear_damping_n_s_per_m: 2960.0
  joints:
    bogie_deg:
    - -30.0
    - 30.0
    stop_stiffness_nm_per_rad: 195300.0
    stop_damping_nm_s_per_rad: 2470.0
  motor:
    voltage_v: 24.0
    stall_torque_nm: 1172.0
    no_load_speed_rpm: 31.6
    stall_current_a: 247.0
    no_load_current_a: 0.0
    law: thesis
  actuator:
    radius_min_m: 0.325
    radius_max_m: 0.425
    rate_mps: 0.016
    coupling_m:
    - - 0.325
      - 0.55
    - - 0.425
      - 0.45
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
  - 0.125
  - 0.25
  - 0.375
  - 0.5
  candidates:
    count: 9
    radius_min_m: 0.325
    radius_max_m: 0.425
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
- radius_m: 0.325
  width_m: 0.55
- radius_m: 0.3375
  width_m: 0.5375
- radius_m: 0.35
  width_m: 0.525
- radius_m: 0.3625
  width_m: 0.5125000000000001
- radius_m: 0.375
  width_m: 0.5
- radius_m: 0.3875
  width_m: 0.4875
- radius_m: 0.4
  width_m: 0.475
- radius_m: 0.4125
  width_m: 0.4625
- radius_m: 0.425
  width_m: 0.45
cells:
- soil: dry_sand
  terrain:
    kind: flat
  metrics:
  - slip: 0.005254582188255291
    egp_pa: 6209.145493098212
    power_w: 119.59820055033451
    stuck: false
  - slip: 0.005110029950947058
    egp_pa: 6118.227781759299
    power_w: 121.91658704893246
    stuck: false
  - slip: 0.004988639643789931
    egp_pa: 6040.189169587452
    power_w: 124.25167652551144
    stuck: false
  - slip: 0.004887972328379528
    egp_pa: 5974.148419458525
    power_w: 126.60684525275849
    stuck: false
  - slip: 0.004806012022676829
    egp_pa: 5919.385397240243
    power_w: 128.98555462873335
    stuck: false
  - slip: 0.00474109443438401
    egp_pa: 5875.320497454399
    power_w: 131.39137812044723
    stuck: false
  - slip: 0.004691851109443835
    egp_pa: 5841.498754654147
    power_w: 133.82803012095775
    stuck: false
  - slip: 0.0046571636068038135
    egp_pa: 5817.577795471594
    power_w: 136.29939711661495
    stuck: false
  - slip: 0.004636131405123412
    egp_pa: 5803.31902772729
    power_w: 138.80957190521715
    stuck: false
  winner_radius_m: 0.4125
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.030462741842415462
    egp_pa: 6197.236304414672
    power_w: 346.0259083422942
    stuck: false
  - slip: 0.029945522382477715
    egp_pa: 6106.750552997765
    power_w: 357.3278516293094
    stuck: false
  - slip: 0.02944345869232709
    egp_pa: 6029.11393980276
    power_w: 368.6664204412813
    stuck: false
  - slip: 0.028942772201041512
    egp_pa: 5963.455003141623
    power_w: 380.01084711634945
    stuck: false
  - slip: 0.028454824874739475
    egp_pa: 5909.049267520072
    power_w: 391.3952806623299
    stuck: false
  - slip: 0.027966111745723162
    egp_pa: 5865.326021276752
    power_w: 402.7876935826793
    stuck: false
  - slip: 0.027475676115781267
    egp_pa: 5831.832119165964
    power_w: 414.18872251280334
    stuck: false
  - slip: 0.026994521266958005
    egp_pa: 5808.220412217471
    power_w: 425.6356606707503
    stuck: false
  - slip: 0.026509522268734403
    egp_pa: 5794.260361540423
    power_w: 437.0949844249969
    stuck: false
  winner_radius_m: 0.425
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.07639368193002473
    egp_pa: 6142.999352345923
    power_w: 567.3670605793844
    stuck: false
  - slip: 0.07523692742047351
    egp_pa: 6053.2971163619695
    power_w: 587.6522957399927
    stuck: false
  - slip: 0.07411539940649524
    egp_pa: 5976.3662182188955
    power_w: 607.9345778350847
    stuck: false
  - slip: 0.07306106819786796
    egp_pa: 5911.305226721682
    power_w: 628.2865080672102
    stuck: false
  - slip: 0.0720297301374619
    egp_pa: 5857.430771350999
    power_w: 648.6307010872674
    stuck: false
  - slip: 0.07101654551742272
    egp_pa: 5814.169226744674
    power_w: 668.9631591005854
    stuck: false
  - slip: 0.07005416819820338
    egp_pa: 5781.042847817744
    power_w: 689.3638017792804
    stuck: false
  - slip: 0.06910119134034585
    egp_pa: 5757.741547563347
    power_w: 709.7500555051366
    stuck: false
  - slip: 0.06819013030050679
    egp_pa: 5744.002773637317
    power_w: 730.2066019395488
    stuck: false
  winner_radius_m: 0.425
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.1394449022724108
    egp_pa: 6048.267284454482
    power_w: 781.3882008671277
    stuck: false
  - slip: 0.13784872682686966
    egp_pa: 5959.575899800723
    power_w: 810.5837773311745
    stuck: false
  - slip: 0.13634210484600964
    egp_pa: 5883.52071136645
    power_w: 839.7742226795068
    stuck: false
  - slip: 0.13482523355842382
    egp_pa: 5819.304240822854
    power_w: 868.8152635783472
    stuck: false
  - slip: 0.1335436716780927
    egp_pa: 5766.01686622819
    power_w: 898.0969523019983
    stuck: false
  - slip: 0.1322299460674451
    egp_pa: 5723.293234538801
    power_w: 927.2093332441545
    stuck: false
  - slip: 0.1310435279717022
    egp_pa: 5690.554323804823
    power_w: 956.4213712817511
    stuck: false
  - slip: 0.12997334157487703
    egp_pa: 5667.46657590836
    power_w: 985.7354971645758
    stuck: false
  - slip: 0.12892980177705016
    egp_pa: 5653.861362397668
    power_w: 1015.0025401589904
    stuck: false
  winner_radius_m: 0.425
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.23208833227995476
    egp_pa: 5915.222907576728
    power_w: 986.1990382473462
    stuck: false
  - slip: 0.23019911073513277
    egp_pa: 5827.765912456553
    power_w: 1023.9766494779369
    stuck: false
  - slip: 0.22852553966982822
    egp_pa: 5752.765951849538
    power_w: 1061.7390658934885
    stuck: false
  - slip: 0.22704053169408941
    egp_pa: 5689.367516944196
    power_w: 1099.4674614656199
    stuck: false
  - slip: 0.2258966034066555
    egp_pa: 5636.747158579535
    power_w: 1137.3524028281433
    stuck: false
  - slip: 0.22489410315467837
    egp_pa: 5594.46985736606
    power_w: 1175.1792839777659
    stuck: false
  - slip: 0.22401770262529222
    egp_pa: 5562.092879920322
    power_w: 1212.9309246200369
    stuck: false
  - slip: 0.22342256261258062
    egp_pa: 5539.16241049589
    power_w: 1250.8175582457325
    stuck: false
  - slip: 0.22292595115763492
    egp_pa: 5525.567612900544
    power_w: 1288.6084152665821
    stuck: false
  winner_radius_m: 0.3625
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.3865742070431506
    egp_pa: 5746.209791910294
    power_w: 1180.4662344216383
    stuck: false
  - slip: 0.3833599269479806
    egp_pa: 5660.115089084626
    power_w: 1226.4944829669657
    stuck: false
  - slip: 0.3810770501890038
    egp_pa: 5586.052613298878
    power_w: 1272.7789358177574
    stuck: false
  - slip: 0.3788711560219819
    egp_pa: 5523.6013693028135
    power_w: 1318.734869734621
    stuck: false
  - slip: 0.3774613654781061
    egp_pa: 5471.653348649794
    power_w: 1364.9049886277314
    stuck: false
  - slip: 0.37641894528718584
    egp_pa: 5429.860581458763
    power_w: 1410.9793050574608
    stuck: false
  - slip: 0.3760627767649054
    egp_pa: 5397.585931552433
    power_w: 1457.2454374505216
    stuck: false
  - slip: 0.37599982310425734
    egp_pa: 5374.699969267992
    power_w: 1503.3779259755472
    stuck: false
  - slip: 0.37655049417932734
    egp_pa: 5360.773960112628
    power_w: 1549.6832065001754
    stuck: false
  winner_radius_m: 0.3625
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.8136709255807332
    egp_pa: 6449.04024967481
    power_w: 1320.1265987122192
    stuck: true
  - slip: 0.8194251210455307
    egp_pa: 6250.558479742706
    power_w: 1369.420457450345
    stuck: true
  - slip: 0.8285501605918636
    egp_pa: 6031.7474814288735
    power_w: 1430.558442961685
    stuck: true
  - slip: 0.8297572917564057
    egp_pa: 5862.339033028582
    power_w: 1489.4839345895566
    stuck: true
  - slip: 0.8298286510249149
    egp_pa: 5735.159261580257
    power_w: 1547.781906282798
    stuck: true
  - slip: 0.8271789791746619
    egp_pa: 5698.5521169154545
    power_w: 1596.8570131377758
    stuck: true
  - slip: 0.7393765103113675
    egp_pa: 6563.122047115896
    power_w: 1632.991281709393
    stuck: true
  - slip: 0.6497876951071799
    egp_pa: 7269.926316586213
    power_w: 1657.8378142342656
    stuck: true
  - slip: 0.5977912676417206
    egp_pa: 7811.308692222471
    power_w: 1710.3569947763674
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.425
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.125
  metrics:
  - slip: 0.004526676455755628
    egp_pa: 6213.3503626177235
    power_w: 123.57100511145859
    stuck: false
  - slip: 0.004427504822934987
    egp_pa: 6122.12914110226
    power_w: 126.44650069725273
    stuck: false
  - slip: 0.004362150600253339
    egp_pa: 6043.697750469779
    power_w: 129.36748851981238
    stuck: false
  - slip: 0.004299121163825276
    egp_pa: 5977.2948482101
    power_w: 132.34862823933472
    stuck: false
  - slip: 0.00427434504859737
    egp_pa: 5922.1734523935365
    power_w: 135.30728785894593
    stuck: false
  - slip: 0.004206233933252871
    egp_pa: 5877.88602607369
    power_w: 138.40777766425663
    stuck: false
  - slip: 0.004200653028409556
    egp_pa: 5843.726442948214
    power_w: 141.49817930096725
    stuck: false
  - slip: 0.004237386512891596
    egp_pa: 5819.375971368072
    power_w: 144.60385501361912
    stuck: false
  - slip: 0.004219782102081916
    egp_pa: 5804.897849936072
    power_w: 147.8575600863145
    stuck: false
  winner_radius_m: 0.3875
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.25
  metrics:
  - slip: 0.008944940072400787
    egp_pa: 6229.263128947527
    power_w: 151.58295823022718
    stuck: false
  - slip: 0.009015931924351387
    egp_pa: 6136.127187431066
    power_w: 155.56268837566188
    stuck: false
  - slip: 0.00902519113518805
    egp_pa: 6056.253188488873
    power_w: 159.52537186735242
    stuck: false
  - slip: 0.008805221261344929
    egp_pa: 5993.6394863044225
    power_w: 163.70807448103045
    stuck: false
  - slip: 0.008777987888149628
    egp_pa: 5940.470593930663
    power_w: 167.9126763715717
    stuck: false
  - slip: 0.008486432017906678
    egp_pa: 5897.9834076621955
    power_w: 172.30871720985843
    stuck: false
  - slip: 0.00834350404980992
    egp_pa: 5864.243366584617
    power_w: 176.63491781508122
    stuck: false
  - slip: 0.008128357247907335
    egp_pa: 5841.236093215662
    power_w: 181.17857837591637
    stuck: false
  - slip: 0.008017265637306719
    egp_pa: 5828.074205328382
    power_w: 185.8978012399653
    stuck: false
  winner_radius_m: 0.425
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.375
  metrics:
  - slip: 0.020600054790629492
    egp_pa: 6311.256864018119
    power_w: 181.9652887809478
    stuck: false
  - slip: 0.020316810559407796
    egp_pa: 6219.4060603572925
    power_w: 187.2847691313779
    stuck: false
  - slip: 0.020121045931803017
    egp_pa: 6136.547420999994
    power_w: 192.5314110995026
    stuck: false
  - slip: 0.019643859982266778
    egp_pa: 6066.884095467176
    power_w: 198.06093133942727
    stuck: false
  - slip: 0.019627067079160804
    egp_pa: 6009.102471231104
    power_w: 203.66864107244868
    stuck: false
  - slip: 0.01939106640660243
    egp_pa: 5963.063098378058
    power_w: 209.693411778402
    stuck: false
  - slip: 0.019148938253368702
    egp_pa: 5928.199475974801
    power_w: 215.7966742813519
    stuck: false
  - slip: 0.01913640634992981
    egp_pa: 5900.030397623465
    power_w: 221.77100044144512
    stuck: false
  - slip: 0.018692801716235843
    egp_pa: 5884.3139290492345
    power_w: 228.3585051471088
    stuck: false
  winner_radius_m: 0.425
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.5
  metrics:
  - slip: 0.034519721576355133
    egp_pa: 6433.770652841588
    power_w: 224.45717632641913
    stuck: false
  - slip: 0.03419460092156473
    egp_pa: 6331.762305047503
    power_w: 231.46541020128893
    stuck: false
  - slip: 0.034023379426196244
    egp_pa: 6240.846414791947
    power_w: 238.27534335111827
    stuck: false
  - slip: 0.03333296735279965
    egp_pa: 6164.678365310923
    power_w: 245.51990223969074
    stuck: false
  - slip: 0.03295604859745389
    egp_pa: 6105.485209882576
    power_w: 253.28329750479688
    stuck: false
  - slip: 0.03247781650323589
    egp_pa: 6050.578179882612
    power_w: 260.45476250782855
    stuck: false
  - slip: 0.037161599384722806
    egp_pa: 6081.987349161198
    power_w: 269.08029071015574
    stuck: false
  - slip: 0.041978290903623754
    egp_pa: 6101.487395280022
    power_w: 277.5460139322071
    stuck: false
  - slip: 0.041517682776264934
    egp_pa: 6091.148451395507
    power_w: 283.80641279598575
    stuck: false
  winner_radius_m: 0.3875
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.007444732554218708
    egp_pa: 6209.145856972071
    power_w: 40.4684719992017
    stuck: false
  - slip: 0.0071539553520453105
    egp_pa: 6118.22813052922
    power_w: 41.29321516910023
    stuck: false
  - slip: 0.006881123960607752
    egp_pa: 6040.18950569698
    power_w: 42.12850986834827
    stuck: false
  - slip: 0.006624340549612619
    egp_pa: 5974.148745032469
    power_w: 42.97584525059852
    stuck: false
  - slip: 0.006381936006757192
    egp_pa: 5919.385714148957
    power_w: 43.83675651049832
    stuck: false
  - slip: 0.0061524328001189114
    egp_pa: 5875.320807513744
    power_w: 44.71283909917433
    stuck: false
  - slip: 0.005934515431449821
    egp_pa: 5841.499058719783
    power_w: 45.60576363387069
    stuck: false
  - slip: 0.005727003602030924
    egp_pa: 5817.578095425288
    power_w: 46.51729184917846
    stuck: false
  - slip: 0.00552883173253938
    egp_pa: 5803.319324848777
    power_w: 47.449293925476475
    stuck: false
  winner_radius_m: 0.425
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.08137264238129664
    egp_pa: 6197.585812797944
    power_w: 262.1613331339744
    stuck: false
  - slip: 0.0797701971089874
    egp_pa: 6107.067879076942
    power_w: 271.9345311392955
    stuck: false
  - slip: 0.07819336503099748
    egp_pa: 6029.416802580353
    power_w: 281.6631907823742
    stuck: false
  - slip: 0.07668820938546315
    egp_pa: 5963.736694106024
    power_w: 291.42995517124683
    stuck: false
  - slip: 0.07522137831220903
    egp_pa: 5909.318521860063
    power_w: 301.1895577797553
    stuck: false
  - slip: 0.0737870630298022
    egp_pa: 5865.584780616121
    power_w: 310.939061874031
    stuck: false
  - slip: 0.07240622193128433
    egp_pa: 5832.074044916562
    power_w: 320.724882718447
    stuck: false
  - slip: 0.07107339656782345
    egp_pa: 5808.445935126033
    power_w: 330.5485826520936
    stuck: false
  - slip: 0.0697332736083152
    egp_pa: 5794.479546616438
    power_w: 340.30764756001383
    stuck: false
  winner_radius_m: 0.425
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.17293601812006634
    egp_pa: 6145.056769130433
    power_w: 477.87381371307936
    stuck: false
  - slip: 0.17003957989916496
    egp_pa: 6055.185751549668
    power_w: 496.58801690663665
    stuck: false
  - slip: 0.16715215002861172
    egp_pa: 5978.134627450105
    power_w: 515.1999228009835
    stuck: false
  - slip: 0.16442638937185589
    egp_pa: 5912.9560065729365
    power_w: 533.8952557669086
    stuck: false
  - slip: 0.16176395405872282
    egp_pa: 5858.973953112879
    power_w: 552.5692860545257
    stuck: false
  - slip: 0.1591527148901127
    egp_pa: 5815.614534754583
    power_w: 571.2131122688913
    stuck: false
  - slip: 0.15666268640592548
    egp_pa: 5782.392616401528
    power_w: 589.930514300904
    stuck: false
  - slip: 0.15420208477207076
    egp_pa: 5759.005257757969
    power_w: 608.6070821400671
    stuck: false
  - slip: 0.1517624036713117
    egp_pa: 5745.216823317049
    power_w: 627.2344874558496
    stuck: false
  winner_radius_m: 0.425
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.2924441509185915
    egp_pa: 6054.355437984145
    power_w: 684.8952452870408
    stuck: false
  - slip: 0.2883053977878886
    egp_pa: 5965.2128591429855
    power_w: 712.4520250247854
    stuck: false
  - slip: 0.2841425120636431
    egp_pa: 5888.8254844393805
    power_w: 739.8454609556711
    stuck: false
  - slip: 0.2802954432035935
    egp_pa: 5824.149459963803
    power_w: 767.3882433316536
    stuck: false
  - slip: 0.2765546744732953
    egp_pa: 5770.566498119643
    power_w: 794.9020048254943
    stuck: false
  - slip: 0.2728986817240449
    egp_pa: 5727.506641297825
    power_w: 822.3701138672875
    stuck: false
  - slip: 0.26930824757673405
    egp_pa: 5694.522872188309
    power_w: 849.7762566511019
    stuck: false
  - slip: 0.26576868790446834
    egp_pa: 5671.278498638656
    power_w: 877.1046935224965
    stuck: false
  - slip: 0.2624359290502882
    egp_pa: 5657.457314600465
    power_w: 904.5412276988634
    stuck: false
  winner_radius_m: 0.425
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.46023325902787965
    egp_pa: 5928.5116784025295
    power_w: 880.5878442279106
    stuck: false
  - slip: 0.45451352772099324
    egp_pa: 5840.014094468792
    power_w: 916.8128412467993
    stuck: false
  - slip: 0.4487122992919193
    egp_pa: 5764.2048604455085
    power_w: 952.8119696398953
    stuck: false
  - slip: 0.4431502091282577
    egp_pa: 5700.054407809267
    power_w: 988.7921743292054
    stuck: false
  - slip: 0.438129036221159
    egp_pa: 5646.701833694756
    power_w: 1024.9940702736822
    stuck: false
  - slip: 0.4329198651128485
    egp_pa: 5603.902776978744
    power_w: 1060.8660765440802
    stuck: false
  - slip: 0.4281767682335005
    egp_pa: 5570.895821506577
    power_w: 1096.924821985575
    stuck: false
  - slip: 0.4238604719967982
    egp_pa: 5547.350629467028
    power_w: 1133.1703962757692
    stuck: false
  - slip: 0.4192870323900589
    egp_pa: 5533.342066986957
    power_w: 1168.9999388951817
    stuck: false
  winner_radius_m: 0.425
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.7451388486257144
    egp_pa: 5770.1423618769895
    power_w: 1061.3670029233194
    stuck: false
  - slip: 0.7356275897488013
    egp_pa: 5682.078379612787
    power_w: 1106.0115424732098
    stuck: false
  - slip: 0.7258688927060121
    egp_pa: 5606.643352727023
    power_w: 1150.3788059100896
    stuck: false
  - slip: 0.7165200127688326
    egp_pa: 5542.708506543133
    power_w: 1194.7561195556696
    stuck: false
  - slip: 0.7074988035351962
    egp_pa: 5489.57709359474
    power_w: 1239.105862822973
    stuck: false
  - slip: 0.6987417217378914
    egp_pa: 5446.6868301191
    power_w: 1283.390576115498
    stuck: false
  - slip: 0.6908596681559779
    egp_pa: 5413.3426619445945
    power_w: 1327.969518071966
    stuck: false
  - slip: 0.6824698384238724
    egp_pa: 5389.7173593628095
    power_w: 1372.024131160732
    stuck: false
  - slip: 0.6748540296549219
    egp_pa: 5375.071435723459
    power_w: 1416.3225454369656
    stuck: false
  winner_radius_m: 0.425
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.755998461385356
    egp_pa: 8116.800159717613
    power_w: 1122.8409306077547
    stuck: true
  - slip: 0.7648575614736469
    egp_pa: 8034.572830184058
    power_w: 1173.2176808546988
    stuck: true
  - slip: 0.7758290753414266
    egp_pa: 8030.005437886683
    power_w: 1224.6441793509337
    stuck: true
  - slip: 0.7778612790871153
    egp_pa: 8096.90465752216
    power_w: 1272.8409931170481
    stuck: true
  - slip: 0.7828921015327636
    egp_pa: 8148.61828020932
    power_w: 1322.3316564527663
    stuck: true
  - slip: 0.7942576735885757
    egp_pa: 8205.997904294372
    power_w: 1371.7919309514537
    stuck: true
  - slip: 1.0
    egp_pa: 8519.826958835469
    power_w: 1350.8398316539883
    stuck: true
  - slip: 1.0
    egp_pa: 8012.48849777232
    power_w: 1361.9709576955586
    stuck: true
  - slip: 1.0
    egp_pa: 7875.431726028514
    power_w: 1401.381150334029
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.325
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.125
  metrics:
  - slip: 0.0071431568836087
    egp_pa: 6218.154222860086
    power_w: 38.929050181303
    stuck: false
  - slip: 0.007029555115537208
    egp_pa: 6126.7134819023695
    power_w: 40.1799514573153
    stuck: false
  - slip: 0.00688042415446772
    egp_pa: 6047.9512645900695
    power_w: 41.485103421914836
    stuck: false
  - slip: 0.00674581373935242
    egp_pa: 5981.335884759008
    power_w: 42.80006287123484
    stuck: false
  - slip: 0.006756895928008582
    egp_pa: 5926.156154937733
    power_w: 44.330886672327765
    stuck: false
  - slip: 0.006643232992875309
    egp_pa: 5881.454002332152
    power_w: 45.80385342082734
    stuck: false
  - slip: 0.006633919584567015
    egp_pa: 5847.34840252637
    power_w: 47.359429038735726
    stuck: false
  - slip: 0.006507804312935201
    egp_pa: 5822.815263150321
    power_w: 48.89156483214689
    stuck: false
  - slip: 0.006562411555958179
    egp_pa: 5808.219494899707
    power_w: 50.670809197354075
    stuck: false
  winner_radius_m: 0.3625
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.25
  metrics:
  - slip: 0.012164627718674353
    egp_pa: 6277.891253175061
    power_w: 57.040182321779334
    stuck: false
  - slip: 0.011958745891252877
    egp_pa: 6185.713268351207
    power_w: 59.509451560064406
    stuck: false
  - slip: 0.012091669678883366
    egp_pa: 6106.055596710972
    power_w: 61.99590273268767
    stuck: false
  - slip: 0.012309888884063876
    egp_pa: 6037.961786167396
    power_w: 64.70752042220636
    stuck: false
  - slip: 0.012514950190760763
    egp_pa: 5982.09801150161
    power_w: 67.45756360247762
    stuck: false
  - slip: 0.012545036162350927
    egp_pa: 5936.722914779286
    power_w: 70.20080520392088
    stuck: false
  - slip: 0.01271679768127759
    egp_pa: 5902.500937401132
    power_w: 73.11993322437799
    stuck: false
  - slip: 0.012886173452926917
    egp_pa: 5877.651238151735
    power_w: 76.16116248950269
    stuck: false
  - slip: 0.012729201622154296
    egp_pa: 5863.398651549971
    power_w: 79.05028774095297
    stuck: false
  winner_radius_m: 0.3375
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.375
  metrics:
  - slip: 0.017697505072899137
    egp_pa: 6380.76874451103
    power_w: 75.85743457252273
    stuck: false
  - slip: 0.018267501070535555
    egp_pa: 6282.29755351545
    power_w: 79.58930223494652
    stuck: false
  - slip: 0.018580941637112783
    egp_pa: 6198.00281670319
    power_w: 83.51328825435357
    stuck: false
  - slip: 0.018932752109385092
    egp_pa: 6125.420827269467
    power_w: 87.53792204440194
    stuck: false
  - slip: 0.019375712911805367
    egp_pa: 6066.286476854748
    power_w: 92.08772656287344
    stuck: false
  - slip: 0.020189145570322375
    egp_pa: 6016.065070443341
    power_w: 96.33781084524935
    stuck: false
  - slip: 0.0205856548482614
    egp_pa: 5979.302466569832
    power_w: 100.97188983339791
    stuck: false
  - slip: 0.020921372328385215
    egp_pa: 5952.289019824175
    power_w: 105.70980432647454
    stuck: false
  - slip: 0.02095080140727867
    egp_pa: 5934.722240484802
    power_w: 110.20915400643415
    stuck: false
  winner_radius_m: 0.325
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.5
  metrics:
  - slip: 0.032063404262472846
    egp_pa: 6692.8362677616415
    power_w: 110.02557688949658
    stuck: false
  - slip: 0.03157875424780538
    egp_pa: 6563.630145992998
    power_w: 113.071045137693
    stuck: false
  - slip: 0.031676538539240934
    egp_pa: 6452.015577811064
    power_w: 116.9315273927576
    stuck: false
  - slip: 0.031445431950778445
    egp_pa: 6368.4941824197
    power_w: 122.32305307001018
    stuck: false
  - slip: 0.033146090717057174
    egp_pa: 6292.64220788857
    power_w: 130.55147263188798
    stuck: false
  - slip: 0.03454891625947947
    egp_pa: 6241.3463464355345
    power_w: 141.4172984586616
    stuck: false
  - slip: 0.03689501167445245
    egp_pa: 6196.5902648954525
    power_w: 154.22811770538846
    stuck: false
  - slip: 0.038875649181217324
    egp_pa: 6171.869116921939
    power_w: 162.06459745291139
    stuck: false
  - slip: 0.046141594656781144
    egp_pa: 6226.8220380008615
    power_w: 164.8204197716662
    stuck: false
  winner_radius_m: 0.3375
- soil: clayey_soil
  terrain:
    kind: flat
  metrics:
  - slip: 0.0029133190103397774
    egp_pa: 6209.145863621601
    power_w: 24.58027984326393
    stuck: false
  - slip: 0.002800825018380556
    egp_pa: 6118.22813742101
    power_w: 25.084859928389463
    stuck: false
  - slip: 0.0026948548656117958
    egp_pa: 6040.189512850815
    power_w: 25.59798192918357
    stuck: false
  - slip: 0.0025947180221363667
    egp_pa: 5974.14875246631
    power_w: 26.120624777675346
    stuck: false
  - slip: 0.002499799955848781
    egp_pa: 5919.385721880663
    power_w: 26.653804892841737
    stuck: false
  - slip: 0.0024095500691252458
    egp_pa: 5875.320815413311
    power_w: 27.198585549524637
    stuck: false
  - slip: 0.0023234711811138103
    egp_pa: 5841.499067186704
    power_w: 27.756086782435613
    stuck: false
  - slip: 0.0022411122577017306
    egp_pa: 5817.578104243753
    power_w: 28.327496025728323
    stuck: false
  - slip: 0.00216205856936574
    egp_pa: 5803.319334227346
    power_w: 28.91407977064182
    stuck: false
  winner_radius_m: 0.425
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06469154427233227
    egp_pa: 6197.540472258263
    power_w: 246.40184216698702
    stuck: false
  - slip: 0.06352900604081857
    egp_pa: 6107.037344410384
    power_w: 255.84194651359857
    stuck: false
  - slip: 0.06240575093020473
    egp_pa: 6029.391842501018
    power_w: 265.2753586495693
    stuck: false
  - slip: 0.06133896646747764
    egp_pa: 5963.717183338753
    power_w: 274.7450737664014
    stuck: false
  - slip: 0.06027868441157431
    egp_pa: 5909.312053495027
    power_w: 284.15473830470756
    stuck: false
  - slip: 0.0592877815381583
    egp_pa: 5865.5747351951695
    power_w: 293.6460708231158
    stuck: false
  - slip: 0.05829525369246782
    egp_pa: 5832.076367024208
    power_w: 303.0697637402915
    stuck: false
  - slip: 0.057342007415131714
    egp_pa: 5808.460360498354
    power_w: 312.52381966829023
    stuck: false
  - slip: 0.0564245416322946
    egp_pa: 5794.489841158821
    power_w: 322.0092298639541
    stuck: false
  winner_radius_m: 0.425
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.15620560269468134
    egp_pa: 6144.746135268925
    power_w: 462.0009150152945
    stuck: false
  - slip: 0.15383789097836467
    egp_pa: 6054.935610837898
    power_w: 480.33455642511143
    stuck: false
  - slip: 0.15156248742052333
    egp_pa: 5977.904889291687
    power_w: 498.65363677208313
    stuck: false
  - slip: 0.14936488705391407
    egp_pa: 5912.781006588515
    power_w: 516.9478944493945
    stuck: false
  - slip: 0.1473163559726402
    egp_pa: 5858.8161999116055
    power_w: 535.3168783414543
    stuck: false
  - slip: 0.14523712206604214
    egp_pa: 5815.506806130918
    power_w: 553.5345497241253
    stuck: false
  - slip: 0.143367764693316
    egp_pa: 5782.299585700386
    power_w: 571.9306737663397
    stuck: false
  - slip: 0.14144916583035272
    egp_pa: 5758.959252671412
    power_w: 590.1556210661957
    stuck: false
  - slip: 0.13963899958407106
    egp_pa: 5745.182610863785
    power_w: 608.4367873782566
    stuck: false
  winner_radius_m: 0.425
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.32319815574042726
    egp_pa: 6053.670296418872
    power_w: 667.0016812245694
    stuck: false
  - slip: 0.31918370956454967
    egp_pa: 5964.664958953524
    power_w: 694.0019235196775
    stuck: false
  - slip: 0.31540210258503715
    egp_pa: 5888.318975934073
    power_w: 720.9845745330265
    stuck: false
  - slip: 0.31181580509699103
    egp_pa: 5823.767044703106
    power_w: 747.9309499986841
    stuck: false
  - slip: 0.30839239749215647
    egp_pa: 5770.301969297008
    power_w: 774.8225942817488
    stuck: false
  - slip: 0.3051047175762897
    egp_pa: 5727.354812124538
    power_w: 801.6411401637126
    stuck: false
  - slip: 0.3021837051291021
    egp_pa: 5694.396903150691
    power_w: 828.5656370042036
    stuck: false
  - slip: 0.29935150611277467
    egp_pa: 5671.175963583021
    power_w: 855.3923417477447
    stuck: false
  - slip: 0.2968427062413753
    egp_pa: 5657.377047946543
    power_w: 882.312383700329
    stuck: false
  winner_radius_m: 0.425
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.8396042379787532
    egp_pa: 5964.402901226285
    power_w: 837.014820841546
    stuck: true
  - slip: 0.8506959328850255
    egp_pa: 5890.150977363933
    power_w: 873.4636817970493
    stuck: true
  - slip: 0.8621826566917602
    egp_pa: 5774.015587670685
    power_w: 908.8760862847219
    stuck: true
  - slip: 0.8581628242668965
    egp_pa: 5699.794732763983
    power_w: 942.712141450985
    stuck: true
  - slip: 0.8540261729298139
    egp_pa: 5646.6517654320805
    power_w: 976.3905123168091
    stuck: true
  - slip: 0.850597553945997
    egp_pa: 5603.896521222883
    power_w: 1009.8480849449276
    stuck: true
  - slip: 0.8477615767593342
    egp_pa: 5571.085616891023
    power_w: 1043.0457233720504
    stuck: true
  - slip: 0.8467462389971566
    egp_pa: 5547.730744815213
    power_w: 1076.2339840052005
    stuck: true
  - slip: 0.8461502790308003
    egp_pa: 5533.7547912133
    power_w: 1109.0956191291612
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.325
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.8460245779466341
    egp_pa: 6280.561527223081
    power_w: 848.2588023775443
    stuck: true
  - slip: 0.8489258265379696
    egp_pa: 6247.989965566487
    power_w: 881.3359596295971
    stuck: true
  - slip: 0.8528573792704569
    egp_pa: 6205.428081769502
    power_w: 915.2234548702514
    stuck: true
  - slip: 0.8549219736248815
    egp_pa: 6224.044484823531
    power_w: 947.3930460821502
    stuck: true
  - slip: 0.8594231247454956
    egp_pa: 6190.077014979051
    power_w: 982.5257236388552
    stuck: true
  - slip: 0.8660713161641799
    egp_pa: 6057.151475883369
    power_w: 1018.4886383045974
    stuck: true
  - slip: 0.8651633949332583
    egp_pa: 6133.410711834478
    power_w: 1047.994689675563
    stuck: true
  - slip: 0.8570573778448733
    egp_pa: 6416.313256260699
    power_w: 1070.6736067324134
    stuck: true
  - slip: 0.8664815100913194
    egp_pa: 6245.344626931031
    power_w: 1108.6553001503996
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.325
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.7207469900740472
    egp_pa: 8665.154586438655
    power_w: 827.6398974898775
    stuck: true
  - slip: 0.7291670159102273
    egp_pa: 8576.656222353178
    power_w: 861.1965173743571
    stuck: true
  - slip: 0.7340663806352073
    egp_pa: 8502.070212146153
    power_w: 894.5740126129103
    stuck: true
  - slip: 0.7388858674320957
    egp_pa: 8452.624083709696
    power_w: 925.1619188802619
    stuck: true
  - slip: 0.744838580067866
    egp_pa: 8442.680717340272
    power_w: 957.808851309542
    stuck: true
  - slip: 0.7510130272713863
    egp_pa: 8438.831545859875
    power_w: 989.7842283735987
    stuck: true
  - slip: 0.7563979739107562
    egp_pa: 8436.099960509882
    power_w: 1021.1117963293693
    stuck: true
  - slip: 0.761087244689552
    egp_pa: 8470.589956224547
    power_w: 1050.8044044844353
    stuck: true
  - slip: 0.7682089411266909
    egp_pa: 8529.869428324257
    power_w: 1082.3228040502645
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.325
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.125
  metrics:
  - slip: 0.005347876981573014
    egp_pa: 6217.982994498072
    power_w: 23.32561121366027
    stuck: false
  - slip: 0.0052173154915211096
    egp_pa: 6126.469569213243
    power_w: 24.266371021428288
    stuck: false
  - slip: 0.005149528091987773
    egp_pa: 6047.873585785942
    power_w: 25.36970211144744
    stuck: false
  - slip: 0.005060827616379893
    egp_pa: 5981.300340984188
    power_w: 26.429822860208514
    stuck: false
  - slip: 0.004964363812066149
    egp_pa: 5926.029516928165
    power_w: 27.508566353686764
    stuck: false
  - slip: 0.004893455214458606
    egp_pa: 5881.5896343082
    power_w: 28.6316178748064
    stuck: false
  - slip: 0.004820186827197599
    egp_pa: 5847.301288291792
    power_w: 29.817407263314294
    stuck: false
  - slip: 0.0047050742748906025
    egp_pa: 5822.913143415401
    power_w: 30.916957658059026
    stuck: false
  - slip: 0.004684768162298768
    egp_pa: 5808.347835336012
    power_w: 32.254006427576975
    stuck: false
  winner_radius_m: 0.4125
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.25
  metrics:
  - slip: 0.010569535682130848
    egp_pa: 6282.017192367889
    power_w: 40.81263087507025
    stuck: false
  - slip: 0.010683256877766422
    egp_pa: 6190.693705070179
    power_w: 42.77616986506293
    stuck: false
  - slip: 0.01062451254581692
    egp_pa: 6110.401033469979
    power_w: 44.779339470862695
    stuck: false
  - slip: 0.01062346973236522
    egp_pa: 6042.818739052165
    power_w: 46.89416268211591
    stuck: false
  - slip: 0.010708609080123221
    egp_pa: 5987.145038397239
    power_w: 49.168336470384176
    stuck: false
  - slip: 0.010781049452897823
    egp_pa: 5942.25903398647
    power_w: 51.526793421184394
    stuck: false
  - slip: 0.010751553595051427
    egp_pa: 5907.427915435759
    power_w: 53.80427468049267
    stuck: false
  - slip: 0.010800218039890288
    egp_pa: 5882.812424778098
    power_w: 56.266030809771884
    stuck: false
  - slip: 0.010758043316723262
    egp_pa: 5867.835996132712
    power_w: 58.637618671340434
    stuck: false
  winner_radius_m: 0.325
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.375
  metrics:
  - slip: 0.013954541742089143
    egp_pa: 6390.540650687551
    power_w: 57.325931619745006
    stuck: false
  - slip: 0.014501993243566658
    egp_pa: 6300.860007310529
    power_w: 60.779813428389765
    stuck: false
  - slip: 0.014662243775586002
    egp_pa: 6214.431196160118
    power_w: 64.03873035268421
    stuck: false
  - slip: 0.01492717028929716
    egp_pa: 6143.622369405753
    power_w: 67.43938641077106
    stuck: false
  - slip: 0.015641597614167696
    egp_pa: 6085.522458526308
    power_w: 71.00564383080999
    stuck: false
  - slip: 0.015991821898824855
    egp_pa: 6039.667559003469
    power_w: 74.72392864837849
    stuck: false
  - slip: 0.016352853936953342
    egp_pa: 6000.929173171068
    power_w: 78.22161649635447
    stuck: false
  - slip: 0.016765250034728254
    egp_pa: 5975.292992647585
    power_w: 82.17804622536192
    stuck: false
  - slip: 0.01728876097293733
    egp_pa: 5960.325445680246
    power_w: 85.86434937074071
    stuck: false
  winner_radius_m: 0.325
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.5
  metrics:
  - slip: 0.026218902733735436
    egp_pa: 6760.914751602524
    power_w: 90.15877556900385
    stuck: false
  - slip: 0.025615381077997785
    egp_pa: 6637.543701776701
    power_w: 91.6698032632959
    stuck: false
  - slip: 0.026290168209325237
    egp_pa: 6527.87372285022
    power_w: 94.3002919746746
    stuck: false
  - slip: 0.026790915868251875
    egp_pa: 6434.293146522257
    power_w: 98.57832631496402
    stuck: false
  - slip: 0.02873056409756193
    egp_pa: 6369.237193214678
    power_w: 105.8552226675491
    stuck: false
  - slip: 0.03190674593899839
    egp_pa: 6329.517093238393
    power_w: 116.87258377115936
    stuck: false
  - slip: 0.03628950596804984
    egp_pa: 6301.439439494932
    power_w: 131.5383659755786
    stuck: false
  - slip: 0.03544124903731682
    egp_pa: 6266.049993632863
    power_w: 131.76108013587978
    stuck: false
  - slip: 0.036965788293326494
    egp_pa: 6249.663870321851
    power_w: 131.50611719787975
    stuck: false
  winner_radius_m: 0.3375
- soil: mars_simulant
  terrain:
    kind: flat
  metrics:
  - slip: 0.026245910391459498
    egp_pa: 6209.143344463437
    power_w: 108.23565993322259
    stuck: false
  - slip: 0.024741778224636926
    egp_pa: 6118.225889598615
    power_w: 109.24070479246863
    stuck: false
  - slip: 0.023369767976411434
    egp_pa: 6040.1874961427075
    power_w: 110.22690904327905
    stuck: false
  - slip: 0.022114070615370945
    egp_pa: 5974.146934456906
    power_w: 111.19487627255876
    stuck: false
  - slip: 0.020961224177349348
    egp_pa: 5919.384075438274
    power_w: 112.14521263151782
    stuck: false
  - slip: 0.019899698821044847
    egp_pa: 5875.319317873893
    power_w: 113.07851652086183
    stuck: false
  - slip: 0.01891957662515351
    egp_pa: 5841.497699201151
    power_w: 113.99537764982867
    stuck: false
  - slip: 0.018012280290237444
    egp_pa: 5817.576849595368
    power_w: 114.89637039612035
    stuck: false
  - slip: 0.017170360993457992
    egp_pa: 5803.318178529141
    power_w: 115.78205286454582
    stuck: false
  winner_radius_m: 0.425
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.009487271321710775
    egp_pa: 6197.112599645595
    power_w: 338.8286376187267
    stuck: false
  - slip: 0.008051492549103197
    egp_pa: 6106.644972053176
    power_w: 348.72092072928984
    stuck: false
  - slip: 0.006794552976709727
    egp_pa: 6029.03135817238
    power_w: 358.5856487077218
    stuck: false
  - slip: 0.006287110749380993
    egp_pa: 5963.387732744411
    power_w: 368.45149846223404
    stuck: false
  - slip: 0.005820096029121325
    egp_pa: 5909.002368226063
    power_w: 378.28467746987184
    stuck: false
  - slip: 0.0053900394656126215
    egp_pa: 5865.297910224409
    power_w: 388.0816696031077
    stuck: false
  - slip: 0.0050360946807691135
    egp_pa: 5831.815636419557
    power_w: 397.87431848772917
    stuck: false
  - slip: 0.005300702300082414
    egp_pa: 5808.220632085556
    power_w: 407.6260015262613
    stuck: false
  - slip: 0.00554776031891389
    egp_pa: 5794.270504976313
    power_w: 417.37083660808355
    stuck: false
  winner_radius_m: 0.4
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.019764703264834243
    egp_pa: 6141.669350129475
    power_w: 565.4064479505574
    stuck: false
  - slip: 0.02022244644099222
    egp_pa: 6052.107345829174
    power_w: 584.134889275954
    stuck: false
  - slip: 0.020657486358176907
    egp_pa: 5975.302903006074
    power_w: 602.8288640643768
    stuck: false
  - slip: 0.021068454523532305
    egp_pa: 5910.3616437217515
    power_w: 621.5519428123673
    stuck: false
  - slip: 0.021466052798910677
    egp_pa: 5856.59530614675
    power_w: 640.228042118056
    stuck: false
  - slip: 0.02184727356640274
    egp_pa: 5813.408411539476
    power_w: 658.9260384894556
    stuck: false
  - slip: 0.02222205688624146
    egp_pa: 5780.375583085866
    power_w: 677.565258656174
    stuck: false
  - slip: 0.02259313665100698
    egp_pa: 5757.159189652808
    power_w: 696.1374481241335
    stuck: false
  - slip: 0.022953163657313824
    egp_pa: 5743.502098942159
    power_w: 714.7190544767806
    stuck: false
  winner_radius_m: 0.325
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.045512568894990196
    egp_pa: 6044.200651614255
    power_w: 785.9323683988831
    stuck: false
  - slip: 0.047255709581709736
    egp_pa: 5955.939284255109
    power_w: 813.3565788731489
    stuck: false
  - slip: 0.048940497878405875
    egp_pa: 5880.22065318096
    power_w: 840.8559453225719
    stuck: false
  - slip: 0.05049250380217526
    egp_pa: 5816.295399974248
    power_w: 868.1856325067171
    stuck: false
  - slip: 0.052054480317048256
    egp_pa: 5763.295211309844
    power_w: 895.6945207409938
    stuck: false
  - slip: 0.053505692873547804
    egp_pa: 5720.819277429463
    power_w: 923.0040312370332
    stuck: false
  - slip: 0.05498498864511328
    egp_pa: 5688.261594585322
    power_w: 950.4895970626822
    stuck: false
  - slip: 0.05636992309292099
    egp_pa: 5665.45148161091
    power_w: 977.7464491435405
    stuck: false
  - slip: 0.057796946041302096
    egp_pa: 5651.995924876745
    power_w: 1005.176862518156
    stuck: false
  winner_radius_m: 0.325
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.09601745717745097
    egp_pa: 5906.739834099715
    power_w: 998.6054380093485
    stuck: false
  - slip: 0.0987572954771176
    egp_pa: 5820.099497484112
    power_w: 1034.4926778173594
    stuck: false
  - slip: 0.10154256655004475
    egp_pa: 5745.740898829195
    power_w: 1070.4988043333874
    stuck: false
  - slip: 0.10429917272585203
    egp_pa: 5682.920647020425
    power_w: 1106.4404597120242
    stuck: false
  - slip: 0.1070381083984377
    egp_pa: 5630.94611525108
    power_w: 1142.2943757917824
    stuck: false
  - slip: 0.10985565284610531
    egp_pa: 5589.158659116461
    power_w: 1178.231057583831
    stuck: false
  - slip: 0.11267474709973191
    egp_pa: 5557.224808891459
    power_w: 1214.0474285041387
    stuck: false
  - slip: 0.11559027999807965
    egp_pa: 5534.714402729472
    power_w: 1249.9276634324463
    stuck: false
  - slip: 0.11861120957902516
    egp_pa: 5521.399533997099
    power_w: 1285.8695332888299
    stuck: false
  winner_radius_m: 0.325
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.1779979277753276
    egp_pa: 5731.631475004588
    power_w: 1202.3822137258207
    stuck: false
  - slip: 0.18317172812711904
    egp_pa: 5646.686384164215
    power_w: 1246.6697664649041
    stuck: false
  - slip: 0.18826514459729715
    egp_pa: 5574.044009946377
    power_w: 1290.6576681557415
    stuck: false
  - slip: 0.19383246586123115
    egp_pa: 5512.3568066451735
    power_w: 1335.0322398585704
    stuck: false
  - slip: 0.19933158280205374
    egp_pa: 5461.456269567867
    power_w: 1379.0389782597279
    stuck: false
  - slip: 0.2051346486848067
    egp_pa: 5420.456320964846
    power_w: 1423.1532984356077
    stuck: false
  - slip: 0.21124869168065133
    egp_pa: 5388.929836331475
    power_w: 1467.3704205559811
    stuck: false
  - slip: 0.2174962044085432
    egp_pa: 5366.720968411602
    power_w: 1511.395915495535
    stuck: false
  - slip: 0.22406809176320555
    egp_pa: 5353.43775985578
    power_w: 1555.4948009627865
    stuck: false
  winner_radius_m: 0.325
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.3446138593883667
    egp_pa: 5521.732865307156
    power_w: 1397.688089837567
    stuck: false
  - slip: 0.3556317091558136
    egp_pa: 5438.973081999365
    power_w: 1450.002567043339
    stuck: false
  - slip: 0.36917264162705726
    egp_pa: 5368.135869259785
    power_w: 1502.1729010267024
    stuck: false
  - slip: 0.5756363323265118
    egp_pa: 6656.560232810008
    power_w: 1553.2228111021125
    stuck: true
  - slip: 0.6722625529018335
    egp_pa: 6869.350863958473
    power_w: 1623.6782716258815
    stuck: true
  - slip: 0.7208905689020607
    egp_pa: 7067.869334239234
    power_w: 1689.2986729933484
    stuck: true
  - slip: 0.6608148618049086
    egp_pa: 7755.16061143163
    power_w: 1725.8408071706806
    stuck: true
  - slip: 0.6259099282670982
    egp_pa: 7996.649788432646
    power_w: 1762.336134739017
    stuck: true
  - slip: 0.6165187480815255
    egp_pa: 8096.821398149338
    power_w: 1812.6717984680151
    stuck: true
  winner_radius_m: 0.325
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.125
  metrics:
  - slip: 0.024014837516171002
    egp_pa: 6208.84829798071
    power_w: 116.60166312374943
    stuck: false
  - slip: 0.022521132578719367
    egp_pa: 6117.96681997763
    power_w: 118.08499017283017
    stuck: false
  - slip: 0.021185128406460616
    egp_pa: 6039.934934456388
    power_w: 119.53309378408596
    stuck: false
  - slip: 0.02000193175935579
    egp_pa: 5973.8580281070035
    power_w: 120.92166917650036
    stuck: false
  - slip: 0.01884400556645728
    egp_pa: 5919.049640782249
    power_w: 122.3979801462518
    stuck: false
  - slip: 0.017768920122223378
    egp_pa: 5874.978630942876
    power_w: 123.91314241895552
    stuck: false
  - slip: 0.01684739161376639
    egp_pa: 5841.096114797755
    power_w: 125.35589496858935
    stuck: false
  - slip: 0.015908837654363597
    egp_pa: 5817.14242187312
    power_w: 126.90715409038731
    stuck: false
  - slip: 0.015085204021822443
    egp_pa: 5802.832886696929
    power_w: 128.4161530904013
    stuck: false
  winner_radius_m: 0.425
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.25
  metrics:
  - slip: 0.013034808869470385
    egp_pa: 6204.604365753927
    power_w: 153.08801985307923
    stuck: false
  - slip: 0.011745025379435163
    egp_pa: 6113.278635702019
    power_w: 155.44201867889583
    stuck: false
  - slip: 0.010986944212817734
    egp_pa: 6034.556150493894
    power_w: 157.73908217527514
    stuck: false
  - slip: 0.01051272121660036
    egp_pa: 5968.675580037209
    power_w: 160.2158738240946
    stuck: false
  - slip: 0.010126805777755982
    egp_pa: 5913.663787033851
    power_w: 162.68580792552655
    stuck: false
  - slip: 0.00978102759475984
    egp_pa: 5869.640163925307
    power_w: 165.12352693933335
    stuck: false
  - slip: 0.009378338076299116
    egp_pa: 5835.623864328903
    power_w: 167.63412885341103
    stuck: false
  - slip: 0.00923174219153962
    egp_pa: 5810.922330223852
    power_w: 170.1529391922188
    stuck: false
  - slip: 0.008967242980877576
    egp_pa: 5796.52160753464
    power_w: 172.93251121510363
    stuck: false
  winner_radius_m: 0.425
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.375
  metrics:
  - slip: 0.010250871210971587
    egp_pa: 6252.7100923205735
    power_w: 192.14481927794148
    stuck: false
  - slip: 0.010715168300760301
    egp_pa: 6156.231671117923
    power_w: 195.19761603613227
    stuck: false
  - slip: 0.011159872464047328
    egp_pa: 6074.692123780482
    power_w: 198.60776469545692
    stuck: false
  - slip: 0.0115555987378237
    egp_pa: 6004.627334315426
    power_w: 202.04895169940124
    stuck: false
  - slip: 0.011994771259977298
    egp_pa: 5945.722641009257
    power_w: 205.6031533647021
    stuck: false
  - slip: 0.011664594313007967
    egp_pa: 5907.502523615969
    power_w: 209.5242821819645
    stuck: false
  - slip: 0.0115019446376982
    egp_pa: 5879.077321452964
    power_w: 213.77210570734502
    stuck: false
  - slip: 0.011473821233401885
    egp_pa: 5857.907142821303
    power_w: 218.06146353951914
    stuck: false
  - slip: 0.011416624618998852
    egp_pa: 5846.36668944352
    power_w: 222.23664110125492
    stuck: false
  winner_radius_m: 0.325
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.5
  metrics:
  - slip: 0.01848859505160318
    egp_pa: 6378.073763243084
    power_w: 243.00027921515206
    stuck: false
  - slip: 0.019027977792587088
    egp_pa: 6272.483464865163
    power_w: 247.25645931315307
    stuck: false
  - slip: 0.019031496834969176
    egp_pa: 6186.0532839741245
    power_w: 252.0976609953122
    stuck: false
  - slip: 0.01904781919409144
    egp_pa: 6184.260838788038
    power_w: 257.74384835176454
    stuck: false
  - slip: 0.021095900962723884
    egp_pa: 6136.919309024766
    power_w: 262.0698602287807
    stuck: false
  - slip: 0.021048742719377372
    egp_pa: 6109.43000125612
    power_w: 265.91343441961203
    stuck: false
  - slip: 0.021121575559808963
    egp_pa: 6078.459797090536
    power_w: 269.67048739346694
    stuck: false
  - slip: 0.02146138569882279
    egp_pa: 6060.121348912146
    power_w: 273.9890971809524
    stuck: false
  - slip: 0.02146236081607006
    egp_pa: 6048.638459926467
    power_w: 278.13521280460003
    stuck: false
  winner_radius_m: 0.325
soil_match_threshold: 0.15
