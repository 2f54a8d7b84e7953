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
  - slip: 0.007898297722259208
    egp_pa: 2367.7542289117614
    power_w: 5.432743162835029
    stuck: false
  - slip: 0.007576741712912766
    egp_pa: 2350.128265846651
    power_w: 5.532584744347653
    stuck: false
  - slip: 0.007269545479366583
    egp_pa: 2336.5995658762845
    power_w: 5.633800739112075
    stuck: false
  - slip: 0.006974969987728318
    egp_pa: 2327.0311797858326
    power_w: 5.73654902384511
    stuck: false
  - slip: 0.006691424722868725
    egp_pa: 2321.327670578309
    power_w: 5.8409969969571485
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 5.0
  metrics:
  - slip: 0.06528497267049074
    egp_pa: 2479.9392490839177
    power_w: 12.966611165968619
    stuck: false
  - slip: 0.06425829393659081
    egp_pa: 2443.6043416955767
    power_w: 13.430585945354185
    stuck: false
  - slip: 0.06326454629235255
    egp_pa: 2412.4226977317985
    power_w: 13.895010364110552
    stuck: false
  - slip: 0.06229651270936389
    egp_pa: 2386.0418518613687
    power_w: 14.359648351576237
    stuck: false
  - slip: 0.0613685388944723
    egp_pa: 2364.1707156196303
    power_w: 14.825694647454785
    stuck: false
  - slip: 0.06044684353050831
    egp_pa: 2346.5807055764367
    power_w: 15.290687202192311
    stuck: false
  - slip: 0.059591908401346094
    egp_pa: 2333.081979347899
    power_w: 15.7601402391609
    stuck: false
  - slip: 0.05873367592670516
    egp_pa: 2323.54567191798
    power_w: 16.228351915867247
    stuck: false
  - slip: 0.05790485626790761
    egp_pa: 2317.8715601145564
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
  - slip: 0.12732299233192365
    egp_pa: 2396.586398925607
    power_w: 22.293523836226168
    stuck: false
  - slip: 0.12590472834957664
    egp_pa: 2370.1381490220347
    power_w: 23.12476669736329
    stuck: false
  - slip: 0.12455977013395897
    egp_pa: 2348.1904059348813
    power_w: 23.958312831003095
    stuck: false
  - slip: 0.12320468919437093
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
    egp_pa: 2301.521314245636
    power_w: 27.29397288860195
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
  - slip: 0.2049915603097605
    egp_pa: 2370.016531095523
    power_w: 30.324665589091246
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
  - slip: 0.19925053678942764
    egp_pa: 2289.4372507327166
    power_w: 35.09875964648091
    stuck: false
  - slip: 0.19798181631746
    egp_pa: 2279.5425000684936
    power_w: 36.29371933098717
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
  - slip: 0.30316366097673747
    egp_pa: 2366.519698325721
    power_w: 36.32577909319263
    stuck: false
  - slip: 0.3020555016171262
    egp_pa: 2334.5391292637596
    power_w: 37.877534249487
    stuck: false
  - slip: 0.30099775945660967
    egp_pa: 2307.3843747977508
    power_w: 39.428695712836074
    stuck: false
  - slip: 0.29994570547287003
    egp_pa: 2284.7726240599413
    power_w: 40.97414911808044
    stuck: false
  - slip: 0.2988784108561333
    egp_pa: 2266.4435469851387
    power_w: 42.51849708664923
    stuck: false
  - slip: 0.29799578133366483
    egp_pa: 2252.1790633864
    power_w: 44.06299153792528
    stuck: false
  - slip: 0.29727153790474037
    egp_pa: 2241.8141530308635
    power_w: 45.61312975697747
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
  - slip: 0.4304125144618136
    egp_pa: 2363.073445148407
    power_w: 41.076764527360936
    stuck: false
  - slip: 0.4303798905066433
    egp_pa: 2324.9969093425
    power_w: 42.979739733232364
    stuck: false
  - slip: 0.4301120278820753
    egp_pa: 2292.2421872914174
    power_w: 44.87434163645345
    stuck: false
  - slip: 0.4298798029693968
    egp_pa: 2264.37527632543
    power_w: 46.76614664591902
    stuck: false
  - slip: 0.42976997737055095
    egp_pa: 2241.0372767164395
    power_w: 48.6577038338251
    stuck: false
  - slip: 0.4296632839893008
    egp_pa: 2222.033268070385
    power_w: 50.53986360287425
    stuck: false
  - slip: 0.4298367695900911
    egp_pa: 2207.0775713017138
    power_w: 52.428656987022805
    stuck: false
  - slip: 0.4304010547203358
    egp_pa: 2196.003446296965
    power_w: 54.31999000710755
    stuck: false
  - slip: 0.4309018124503868
    egp_pa: 2188.774327085684
    power_w: 56.20225561014098
    stuck: false
  winner_radius_m: 0.13
- soil: dry_sand
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6366194206284558
    egp_pa: 2318.7408412963355
    power_w: 46.833317273253805
    stuck: true
  - slip: 0.640119068030774
    egp_pa: 2279.429637943709
    power_w: 49.07290626685731
    stuck: true
  - slip: 0.6439039018724847
    egp_pa: 2245.566959466886
    power_w: 51.30496492478481
    stuck: true
  - slip: 0.6502969291639299
    egp_pa: 2216.46590983865
    power_w: 53.55451504007656
    stuck: true
  - slip: 0.659072179411729
    egp_pa: 2192.1919879167767
    power_w: 55.77400719912782
    stuck: true
  - slip: 0.6270209356761739
    egp_pa: 2554.539049297347
    power_w: 57.498889423961565
    stuck: true
  - slip: 0.6038724333891158
    egp_pa: 2647.7007531533072
    power_w: 59.729860009470016
    stuck: true
  - slip: 0.5922166882228286
    egp_pa: 2712.540816314062
    power_w: 61.92078286057589
    stuck: true
  - slip: 0.5738242985773065
    egp_pa: 2768.452591879922
    power_w: 63.983511265505534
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
  - slip: 0.012202907395215389
    egp_pa: 2418.953613061156
    power_w: 5.543639952646235
    stuck: false
  - slip: 0.011759620735203953
    egp_pa: 2392.4140516358125
    power_w: 5.649449581151915
    stuck: false
  - slip: 0.011320961979777404
    egp_pa: 2370.394517215636
    power_w: 5.7541925902120905
    stuck: false
  - slip: 0.010957207225307108
    egp_pa: 2352.6675775291556
    power_w: 5.867109665213543
    stuck: false
  - slip: 0.010556472828275787
    egp_pa: 2339.046832169593
    power_w: 5.974341354695609
    stuck: false
  - slip: 0.010211642153693183
    egp_pa: 2329.3953013169335
    power_w: 6.087173052015624
    stuck: false
  - slip: 0.009853081987877392
    egp_pa: 2323.6174796591
    power_w: 6.199640511008175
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
  - slip: 0.021534133733956833
    egp_pa: 2426.6503050101296
    power_w: 6.4475228470517525
    stuck: false
  - slip: 0.02081796504396556
    egp_pa: 2399.757253428336
    power_w: 6.5705249018231955
    stuck: false
  - slip: 0.020206205046585685
    egp_pa: 2377.418923367193
    power_w: 6.703382553216157
    stuck: false
  - slip: 0.019645393033608263
    egp_pa: 2359.4148681761862
    power_w: 6.838152121249335
    stuck: false
  - slip: 0.019195953112248705
    egp_pa: 2345.545030764738
    power_w: 6.980003123832108
    stuck: false
  - slip: 0.01862614378971589
    egp_pa: 2335.6534222510077
    power_w: 7.115642549958063
    stuck: false
  - slip: 0.018197166499326792
    egp_pa: 2329.676571655413
    power_w: 7.261353398923087
    stuck: false
  winner_radius_m: 0.17
- soil: dry_sand
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03878026461106199
    egp_pa: 2507.949439344497
    power_w: 7.614806045364006
    stuck: false
  - slip: 0.03760588160371445
    egp_pa: 2470.3394002753876
    power_w: 7.777214524462115
    stuck: false
  - slip: 0.03670659614129885
    egp_pa: 2438.0607423471006
    power_w: 7.947415227285097
    stuck: false
  - slip: 0.03564213004972331
    egp_pa: 2410.6054581667026
    power_w: 8.113444558416354
    stuck: false
  - slip: 0.034794797472359716
    egp_pa: 2387.8199967081036
    power_w: 8.28332369592059
    stuck: false
  - slip: 0.03398661027146013
    egp_pa: 2369.3800479423676
    power_w: 8.467464466744948
    stuck: false
  - slip: 0.03314371198692281
    egp_pa: 2355.108198425817
    power_w: 8.642434458695291
    stuck: false
  - slip: 0.032463968825286744
    egp_pa: 2344.855827165994
    power_w: 8.829729679728937
    stuck: false
  - slip: 0.03179842858416893
    egp_pa: 2338.57750566198
    power_w: 9.014182032554611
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
  - slip: 0.0600989170830637
    egp_pa: 2485.329583991791
    power_w: 9.87510036917358
    stuck: false
  - slip: 0.058411537611470034
    egp_pa: 2452.226133635018
    power_w: 10.084476652488197
    stuck: false
  - slip: 0.05699999620119988
    egp_pa: 2424.1426513632
    power_w: 10.296660359582365
    stuck: false
  - slip: 0.055699271626781184
    egp_pa: 2400.734499320559
    power_w: 10.52744069636457
    stuck: false
  - slip: 0.054740480922065814
    egp_pa: 2381.828127956276
    power_w: 10.768960802674371
    stuck: false
  - slip: 0.053727284406284305
    egp_pa: 2367.1382107066647
    power_w: 11.008146127568052
    stuck: false
  - slip: 0.052603794665283476
    egp_pa: 2356.409895961453
    power_w: 11.255373041639027
    stuck: false
  - slip: 0.0514863710340066
    egp_pa: 2349.7078406553196
    power_w: 11.487789192614771
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: flat
  metrics:
  - slip: 0.02187238262488411
    egp_pa: 2483.6583482509195
    power_w: 1.4613204595578302
    stuck: false
  - slip: 0.021055338519916793
    egp_pa: 2447.2912573888593
    power_w: 1.4907858836982102
    stuck: false
  - slip: 0.020299153256399673
    egp_pa: 2416.075807214075
    power_w: 1.5206283403741359
    stuck: false
  - slip: 0.019597339545789003
    egp_pa: 2389.659502547991
    power_w: 1.5508998152186186
    stuck: false
  - slip: 0.01894428378933609
    egp_pa: 2367.7542900253034
    power_w: 1.5816539395274485
    stuck: false
  - slip: 0.018335106904931148
    egp_pa: 2350.1283271704606
    power_w: 1.6129464714562491
    stuck: false
  - slip: 0.01776554350128726
    egp_pa: 2336.59962753627
    power_w: 1.644835803549039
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
  - slip: 0.1656098422059053
    egp_pa: 2479.9369933164407
    power_w: 9.060759694267084
    stuck: false
  - slip: 0.16333745325397162
    egp_pa: 2443.595061293744
    power_w: 9.454874998019353
    stuck: false
  - slip: 0.16104623149191732
    egp_pa: 2412.4076633288596
    power_w: 9.84658991151659
    stuck: false
  - slip: 0.15880340189241135
    egp_pa: 2386.02030346501
    power_w: 10.239501723237534
    stuck: false
  - slip: 0.15662240603892633
    egp_pa: 2364.1424004161886
    power_w: 10.63372793161134
    stuck: false
  - slip: 0.15441698246497745
    egp_pa: 2346.5458156934997
    power_w: 11.025441149324976
    stuck: false
  - slip: 0.15229773896131846
    egp_pa: 2333.044283503778
    power_w: 11.420825581051515
    stuck: false
  - slip: 0.15016452000232547
    egp_pa: 2323.502757763625
    power_w: 11.813444164809926
    stuck: false
  - slip: 0.14808011998647183
    egp_pa: 2317.8239547220724
    power_w: 12.20772804391672
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 10.0
  metrics:
  - slip: 0.32516522197466485
    egp_pa: 2465.075138182784
    power_w: 16.188917596372423
    stuck: false
  - slip: 0.3221293606735855
    egp_pa: 2428.5699730454016
    power_w: 16.95137155826227
    stuck: false
  - slip: 0.3190217535202261
    egp_pa: 2397.228710587278
    power_w: 17.7130860540445
    stuck: false
  - slip: 0.3158807492139364
    egp_pa: 2370.6938320142544
    power_w: 18.47538374576502
    stuck: false
  - slip: 0.3126779684783933
    egp_pa: 2348.676592211091
    power_w: 19.237133653375913
    stuck: false
  - slip: 0.30939035888605176
    egp_pa: 2330.9445684011275
    power_w: 19.997234390002678
    stuck: false
  - slip: 0.30596778255052426
    egp_pa: 2317.3156040435624
    power_w: 20.751573633434187
    stuck: false
  - slip: 0.3027998023228605
    egp_pa: 2307.6156183527396
    power_w: 21.51479038061975
    stuck: false
  - slip: 0.2994890449112902
    egp_pa: 2301.7851648865726
    power_w: 22.273705701995983
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.5009875459918157
    egp_pa: 2442.708499670893
    power_w: 22.595121343537176
    stuck: false
  - slip: 0.4987645181710046
    egp_pa: 2405.592654698118
    power_w: 23.738830591842348
    stuck: false
  - slip: 0.4961484914082755
    egp_pa: 2373.702329681384
    power_w: 24.877989734333212
    stuck: false
  - slip: 0.49300618557829967
    egp_pa: 2346.6847779601057
    power_w: 26.009797202471894
    stuck: false
  - slip: 0.48986456535976464
    egp_pa: 2324.191935762902
    power_w: 27.146988014853186
    stuck: false
  - slip: 0.48638924895731833
    egp_pa: 2306.007716564275
    power_w: 28.27546468779402
    stuck: false
  - slip: 0.4828211858632397
    egp_pa: 2291.9295098718776
    power_w: 29.405510533869837
    stuck: false
  - slip: 0.4789206823601386
    egp_pa: 2281.82861850411
    power_w: 30.531539301064345
    stuck: false
  - slip: 0.475134536128909
    egp_pa: 2275.561002040751
    power_w: 31.659940957806185
    stuck: false
  winner_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6758464786183868
    egp_pa: 2423.803501710378
    power_w: 27.69156720039311
    stuck: true
  - slip: 0.6872688195930755
    egp_pa: 2381.945140434419
    power_w: 29.41007792885959
    stuck: true
  - slip: 0.693864127176994
    egp_pa: 2346.265959245178
    power_w: 31.05556557926608
    stuck: true
  - slip: 0.6936214180277012
    egp_pa: 2318.0213619618416
    power_w: 32.58543501644877
    stuck: true
  - slip: 0.69227054043155
    egp_pa: 2294.48332564734
    power_w: 34.10611149196511
    stuck: true
  - slip: 0.6898792086225836
    egp_pa: 2275.360587640492
    power_w: 35.61378067443729
    stuck: true
  - slip: 0.6871301675030228
    egp_pa: 2260.3843022250044
    power_w: 37.11644816042092
    stuck: true
  - slip: 0.6839904806128229
    egp_pa: 2249.403302761665
    power_w: 38.616741479323764
    stuck: true
  - slip: 0.6803971445166636
    egp_pa: 2242.3159642399955
    power_w: 40.11183844389065
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6691600900741755
    egp_pa: 2498.2391367314867
    power_w: 28.641084259743444
    stuck: true
  - slip: 0.6796986846364219
    egp_pa: 2461.1552030276175
    power_w: 30.407191166864095
    stuck: true
  - slip: 0.6891922104960085
    egp_pa: 2433.0152455916227
    power_w: 32.190317635901394
    stuck: true
  - slip: 0.6988508074482099
    egp_pa: 2404.3861605498505
    power_w: 33.993116662251474
    stuck: true
  - slip: 0.707964836269876
    egp_pa: 2380.0904681613447
    power_w: 35.844507632402795
    stuck: true
  - slip: 0.7154142606907387
    egp_pa: 2364.6975616588784
    power_w: 37.64757515258189
    stuck: true
  - slip: 0.724575450996895
    egp_pa: 2347.7893372572303
    power_w: 39.604447514353275
    stuck: true
  - slip: 0.7317434100772363
    egp_pa: 2331.8108262305086
    power_w: 41.46758580036116
    stuck: true
  - slip: 0.7375600703544393
    egp_pa: 2337.4480738119582
    power_w: 43.305773139420324
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: sandy_loam
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.6079136603450065
    egp_pa: 2929.5459267404653
    power_w: 30.016595745398682
    stuck: true
  - slip: 0.6126127996818976
    egp_pa: 2928.7992036749015
    power_w: 31.9167086607195
    stuck: true
  - slip: 0.6184177661299995
    egp_pa: 2927.669692690731
    power_w: 33.83625045748969
    stuck: true
  - slip: 0.6236317028770264
    egp_pa: 2929.3424256549497
    power_w: 35.6916496984826
    stuck: true
  - slip: 0.6269020483435456
    egp_pa: 2946.65649223606
    power_w: 37.67209184836424
    stuck: true
  - slip: 0.6331359161156035
    egp_pa: 2942.172400593767
    power_w: 39.51079960391164
    stuck: true
  - slip: 0.6361762004137512
    egp_pa: 2956.251715683814
    power_w: 41.43772259744336
    stuck: true
  - slip: 0.6370152218459054
    egp_pa: 2999.216292650385
    power_w: 43.492625856880196
    stuck: true
  - slip: 0.6464054702165597
    egp_pa: 2984.6607326486983
    power_w: 45.309572860304996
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
    power_w: 1.7888168906118476
    stuck: false
  - slip: 0.026695171791065193
    egp_pa: 2418.51826943726
    power_w: 1.8212062331691932
    stuck: false
  - slip: 0.025725255673906128
    egp_pa: 2391.9952417438435
    power_w: 1.8529803274814238
    stuck: false
  - slip: 0.024882000188677214
    egp_pa: 2369.9943429972195
    power_w: 1.8879660471347446
    stuck: false
  - slip: 0.02420960862034836
    egp_pa: 2352.2832725739204
    power_w: 1.9320447430133765
    stuck: false
  - slip: 0.02342620595014092
    egp_pa: 2338.6780999496527
    power_w: 1.965256136282532
    stuck: false
  - slip: 0.022766812724917665
    egp_pa: 2329.040272572574
    power_w: 2.0064795241860076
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
  - slip: 0.04916292217195625
    egp_pa: 2494.0549036094435
    power_w: 2.685473778493668
    stuck: false
  - slip: 0.04724455378258491
    egp_pa: 2457.180602295134
    power_w: 2.726735249477559
    stuck: false
  - slip: 0.04559425391075431
    egp_pa: 2425.52263030682
    power_w: 2.7727908199062195
    stuck: false
  - slip: 0.043917910639938024
    egp_pa: 2398.6778642590143
    power_w: 2.8188160839774903
    stuck: false
  - slip: 0.0426734880348916
    egp_pa: 2376.429492283273
    power_w: 2.873809195026235
    stuck: false
  - slip: 0.041372530087622296
    egp_pa: 2358.463755983356
    power_w: 2.9276391576325294
    stuck: false
  - slip: 0.04008165053833188
    egp_pa: 2344.649568067734
    power_w: 2.974839782451715
    stuck: false
  - slip: 0.03904722382225042
    egp_pa: 2334.822842577697
    power_w: 3.0311745046849783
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
  - slip: 0.0862617069163348
    egp_pa: 2506.5990736457406
    power_w: 4.383274441385688
    stuck: false
  - slip: 0.08294680243991616
    egp_pa: 2469.11630070528
    power_w: 4.444684309226705
    stuck: false
  - slip: 0.07970154350239445
    egp_pa: 2436.9796282247967
    power_w: 4.4912781250962395
    stuck: false
  - slip: 0.07681106919107393
    egp_pa: 2409.672612711561
    power_w: 4.556465964077135
    stuck: false
  - slip: 0.07435720345790904
    egp_pa: 2387.104297830905
    power_w: 4.624582489130128
    stuck: false
  - slip: 0.07205585686706581
    egp_pa: 2368.8008470220248
    power_w: 4.701303307408507
    stuck: false
  - slip: 0.06974009913927443
    egp_pa: 2354.7030497997284
    power_w: 4.764982141531785
    stuck: false
  - slip: 0.06769718081462239
    egp_pa: 2344.5100633820525
    power_w: 4.847702305459104
    stuck: false
  - slip: 0.06587864954424551
    egp_pa: 2338.4029987215013
    power_w: 4.925211998787881
    stuck: false
  winner_radius_m: 0.17
- soil: sandy_loam
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.149811443010316
    egp_pa: 2545.2951450474507
    power_w: 7.112112571786301
    stuck: false
  - slip: 0.14333535276274773
    egp_pa: 2507.2647271661144
    power_w: 7.179028059016035
    stuck: false
  - slip: 0.13679613890951087
    egp_pa: 2476.292095838892
    power_w: 7.215789409997363
    stuck: false
  - slip: 0.13160484020929458
    egp_pa: 2450.8071305021062
    power_w: 7.284781864018008
    stuck: false
  - slip: 0.12760229426033257
    egp_pa: 2430.2884135231457
    power_w: 7.391804107297679
    stuck: false
  - slip: 0.12270232842072476
    egp_pa: 2409.9551172009938
    power_w: 7.466327542251607
    stuck: false
  - slip: 0.11830688430693807
    egp_pa: 2398.4978677984
    power_w: 7.5345773927860575
    stuck: false
  - slip: 0.11536257500615431
    egp_pa: 2389.5162307987375
    power_w: 7.6535732130119
    stuck: false
  - slip: 0.11250684418321594
    egp_pa: 2383.994596047577
    power_w: 7.763461225577727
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
  - slip: 0.007775648235642006
    egp_pa: 2416.0758058194324
    power_w: 0.8035895103964721
    stuck: false
  - slip: 0.007522117721025262
    egp_pa: 2389.6595016602655
    power_w: 0.8195210838134134
    stuck: false
  - slip: 0.00728746056549504
    egp_pa: 2367.754289426613
    power_w: 0.8357406954894107
    stuck: false
  - slip: 0.0070698355538870335
    egp_pa: 2350.128326846221
    power_w: 0.8522781063818604
    stuck: false
  - slip: 0.0068676398724550934
    egp_pa: 2336.599627474091
    power_w: 0.8691644044530863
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
  - slip: 0.11909129966830499
    egp_pa: 2479.919487023484
    power_w: 8.425891453767267
    stuck: false
  - slip: 0.11780144250402602
    egp_pa: 2443.5871160603965
    power_w: 8.803095942164427
    stuck: false
  - slip: 0.11656625409341165
    egp_pa: 2412.4042024074824
    power_w: 9.182017096734947
    stuck: false
  - slip: 0.11535057404682865
    egp_pa: 2386.0211556472486
    power_w: 9.561880073091498
    stuck: false
  - slip: 0.11411106380124351
    egp_pa: 2364.1524324467287
    power_w: 9.939128121950805
    stuck: false
  - slip: 0.11295117590323578
    egp_pa: 2346.5560486240825
    power_w: 10.318901676159161
    stuck: false
  - slip: 0.11172797480954881
    egp_pa: 2333.0645469925316
    power_w: 10.69460298296011
    stuck: false
  - slip: 0.11058735280350589
    egp_pa: 2323.52571601209
    power_w: 11.073870115301464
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
  - slip: 0.2534675885981224
    egp_pa: 2464.562462310601
    power_w: 15.68716241308773
    stuck: false
  - slip: 0.25173552666464943
    egp_pa: 2428.1206469801236
    power_w: 16.430441572969947
    stuck: false
  - slip: 0.24997245625346368
    egp_pa: 2396.840873406413
    power_w: 17.174536057467634
    stuck: false
  - slip: 0.24812777159401453
    egp_pa: 2370.3650648753023
    power_w: 17.91202708798655
    stuck: false
  - slip: 0.24638982118897168
    egp_pa: 2348.389044311844
    power_w: 18.655100949708462
    stuck: false
  - slip: 0.24458885623496518
    egp_pa: 2330.696958853657
    power_w: 19.395379178830026
    stuck: false
  - slip: 0.2428493155865301
    egp_pa: 2317.085854787898
    power_w: 20.136276221415567
    stuck: false
  - slip: 0.24102190590529016
    egp_pa: 2307.439202594601
    power_w: 20.872305029880593
    stuck: false
  - slip: 0.23923042290714366
    egp_pa: 2301.6454070071604
    power_w: 21.607551579654693
    stuck: false
  winner_radius_m: 0.14500000000000002
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 15.0
  metrics:
  - slip: 0.424178982266417
    egp_pa: 2440.3706189951977
    power_w: 22.346228876842474
    stuck: false
  - slip: 0.4232938269280703
    egp_pa: 2403.503733773763
    power_w: 23.454601080546503
    stuck: false
  - slip: 0.4220055051982922
    egp_pa: 2371.858630426382
    power_w: 24.55506776876915
    stuck: false
  - slip: 0.42094368632522
    egp_pa: 2344.991147269765
    power_w: 25.66355192709822
    stuck: false
  - slip: 0.41945643691966383
    egp_pa: 2322.6908092806098
    power_w: 26.7587309505029
    stuck: false
  - slip: 0.4178509794924609
    egp_pa: 2304.6813943033503
    power_w: 27.854734857307932
    stuck: false
  - slip: 0.41639350356579924
    egp_pa: 2290.73382134056
    power_w: 28.95295729772772
    stuck: false
  - slip: 0.41477110893443303
    egp_pa: 2280.7557253004406
    power_w: 30.04911771675404
    stuck: false
  - slip: 0.4135056790587357
    egp_pa: 2274.577385134791
    power_w: 31.149365389148308
    stuck: false
  winner_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 20.0
  metrics:
  - slip: 0.6632347333377787
    egp_pa: 2411.18973325263
    power_w: 28.12897139418835
    stuck: true
  - slip: 0.6662799688208171
    egp_pa: 2373.485667033555
    power_w: 29.589135446667164
    stuck: true
  - slip: 0.6692234797021289
    egp_pa: 2340.9886620158322
    power_w: 31.052470093359084
    stuck: true
  - slip: 0.6710285192670621
    egp_pa: 2313.7730595398098
    power_w: 32.50277693962984
    stuck: true
  - slip: 0.6724403749635085
    egp_pa: 2290.3578151251763
    power_w: 33.948545901311824
    stuck: true
  - slip: 0.6747543632687121
    egp_pa: 2273.2692139484107
    power_w: 35.402725859044565
    stuck: true
  - slip: 0.6757072185097565
    egp_pa: 2258.277082029524
    power_w: 36.84028263773274
    stuck: true
  - slip: 0.6773005103154105
    egp_pa: 2248.4526283734167
    power_w: 38.28096000676932
    stuck: true
  - slip: 0.6784311421735763
    egp_pa: 2241.651346991609
    power_w: 39.710578319836294
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.6683488994227055
    egp_pa: 2498.1358917530274
    power_w: 28.92158930438378
    stuck: true
  - slip: 0.6796992333501
    egp_pa: 2459.018689742508
    power_w: 30.531272231344644
    stuck: true
  - slip: 0.6900853834412558
    egp_pa: 2427.461591153069
    power_w: 32.126369876200286
    stuck: true
  - slip: 0.6987374349578171
    egp_pa: 2410.4286632623343
    power_w: 33.72711609565568
    stuck: true
  - slip: 0.7067140478629268
    egp_pa: 2398.206980185868
    power_w: 35.28266580724018
    stuck: true
  - slip: 0.7151278817768022
    egp_pa: 2380.887537121775
    power_w: 36.85461669671288
    stuck: true
  - slip: 0.7218186841793445
    egp_pa: 2373.4501560731455
    power_w: 38.3928051231672
    stuck: true
  - slip: 0.7294903245230562
    egp_pa: 2366.1508879713633
    power_w: 39.95591940120704
    stuck: true
  - slip: 0.7353914912800122
    egp_pa: 2370.084276849962
    power_w: 41.49871773192393
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5927189505226544
    egp_pa: 3016.8500335995336
    power_w: 29.244605953825662
    stuck: true
  - slip: 0.5986950578890451
    egp_pa: 3008.232724374919
    power_w: 30.836835897181885
    stuck: true
  - slip: 0.605249174932508
    egp_pa: 2999.263257636986
    power_w: 32.330210809275734
    stuck: true
  - slip: 0.6115593445368847
    egp_pa: 2987.582784768974
    power_w: 33.86557551022214
    stuck: true
  - slip: 0.6161657876965788
    egp_pa: 2988.5642107138383
    power_w: 35.371857940612855
    stuck: true
  - slip: 0.6232042878107302
    egp_pa: 2984.449333941218
    power_w: 36.87361718069745
    stuck: true
  - slip: 0.6279270002778631
    egp_pa: 2993.549084045292
    power_w: 38.46970840620817
    stuck: true
  - slip: 0.6313956455422493
    egp_pa: 3007.785136395545
    power_w: 39.91762387728521
    stuck: true
  - slip: 0.6355514200177692
    egp_pa: 3017.87539265458
    power_w: 41.39798987488441
    stuck: true
  winner_radius_m: null
  beyond_reach: true
  least_bad_radius_m: 0.13
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.013321445144290997
    egp_pa: 2486.378720450122
    power_w: 1.0389890155886967
    stuck: false
  - slip: 0.012926423354192529
    egp_pa: 2449.8790588954803
    power_w: 1.0625651965733036
    stuck: false
  - slip: 0.012495480566432534
    egp_pa: 2418.545512323535
    power_w: 1.0819690363079326
    stuck: false
  - slip: 0.012126599014226936
    egp_pa: 2392.01902279806
    power_w: 1.1050997025783962
    stuck: false
  - slip: 0.011785034526659502
    egp_pa: 2370.0156892997925
    power_w: 1.1287662042858624
    stuck: false
  - slip: 0.011531078528546629
    egp_pa: 2352.303226360855
    power_w: 1.1566140511576257
    stuck: false
  - slip: 0.011196783708375483
    egp_pa: 2338.694752053547
    power_w: 1.1769664348388273
    stuck: false
  - slip: 0.010899886573387063
    egp_pa: 2329.053762933901
    power_w: 1.1987778087433623
    stuck: false
  - slip: 0.010693749778436956
    egp_pa: 2323.2882918780538
    power_w: 1.2270825377350734
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.1
  metrics:
  - slip: 0.028168215336418282
    egp_pa: 2493.9558930741027
    power_w: 1.877682604540207
    stuck: false
  - slip: 0.027190674047519986
    egp_pa: 2457.0650500637803
    power_w: 1.9165135444764185
    stuck: false
  - slip: 0.02650435355217348
    egp_pa: 2425.407521721977
    power_w: 1.956931668999042
    stuck: false
  - slip: 0.025767531410970115
    egp_pa: 2398.585782771719
    power_w: 2.000975887094444
    stuck: false
  - slip: 0.025091713626741338
    egp_pa: 2376.313452689407
    power_w: 2.0357416960687473
    stuck: false
  - slip: 0.024510289348233513
    egp_pa: 2358.3531768243624
    power_w: 2.0894111418535064
    stuck: false
  - slip: 0.023818619479481967
    egp_pa: 2344.5231851466883
    power_w: 2.12243249663566
    stuck: false
  - slip: 0.023434288852788237
    egp_pa: 2334.7048476531245
    power_w: 2.1746050634146417
    stuck: false
  - slip: 0.02288985878092122
    egp_pa: 2328.7557558115222
    power_w: 2.2190987256840007
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.05514989125454469
    egp_pa: 2507.886410162617
    power_w: 3.382145258123637
    stuck: false
  - slip: 0.05320190763974817
    egp_pa: 2472.1633018942825
    power_w: 3.4449507953971263
    stuck: false
  - slip: 0.051577213877938566
    egp_pa: 2441.615162847279
    power_w: 3.507275528376119
    stuck: false
  - slip: 0.050201105096954836
    egp_pa: 2414.747058231554
    power_w: 3.58158264484737
    stuck: false
  - slip: 0.04912985910276335
    egp_pa: 2393.7226858630274
    power_w: 3.653803665937194
    stuck: false
  - slip: 0.04739174252031967
    egp_pa: 2375.4635625101655
    power_w: 3.7167044546874877
    stuck: false
  - slip: 0.04697538684128974
    egp_pa: 2363.346782529108
    power_w: 3.806399554787879
    stuck: false
  - slip: 0.045452019087757846
    egp_pa: 2353.461868665716
    power_w: 3.8730451800328716
    stuck: false
  - slip: 0.04480853272594485
    egp_pa: 2348.6424198757154
    power_w: 3.962988779906884
    stuck: false
  winner_radius_m: 0.17
- soil: clayey_soil
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.10095017474463885
    egp_pa: 2558.1193153516792
    power_w: 5.740178685143428
    stuck: false
  - slip: 0.09784497165283629
    egp_pa: 2522.6776688342024
    power_w: 5.826594900559505
    stuck: false
  - slip: 0.09449527016506902
    egp_pa: 2489.937188620307
    power_w: 5.924271331887927
    stuck: false
  - slip: 0.0916112105468511
    egp_pa: 2463.5405841230913
    power_w: 6.011320582357133
    stuck: false
  - slip: 0.08912737413599602
    egp_pa: 2441.4733117787887
    power_w: 6.115662028312125
    stuck: false
  - slip: 0.0869507428790015
    egp_pa: 2423.592889072175
    power_w: 6.216491246617154
    stuck: false
  - slip: 0.08516749036969601
    egp_pa: 2410.280839992982
    power_w: 6.343078003574868
    stuck: false
  - slip: 0.08308366455184131
    egp_pa: 2402.2298729960844
    power_w: 6.4424986689419885
    stuck: false
  - slip: 0.08176574488676332
    egp_pa: 2397.6294334502018
    power_w: 6.5784778739479775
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
  - slip: 0.003977638556453864
    egp_pa: 2447.291235930334
    power_w: 2.6118386636540025
    stuck: false
  - slip: 0.004062436441462464
    egp_pa: 2416.0757875598774
    power_w: 2.636783696187667
    stuck: false
  - slip: 0.00413769083586854
    egp_pa: 2389.6594847772203
    power_w: 2.6611999440581826
    stuck: false
  - slip: 0.004204952785472816
    egp_pa: 2367.7542737199824
    power_w: 2.6851115109917347
    stuck: false
  - slip: 0.004265516500718263
    egp_pa: 2350.1283118091364
    power_w: 2.7085410492808353
    stuck: false
  - slip: 0.004320465059812306
    egp_pa: 2336.599613275645
    power_w: 2.731509840997057
    stuck: false
  - slip: 0.004370714705587856
    egp_pa: 2327.0312288593077
    power_w: 2.75403787648992
    stuck: false
  - slip: 0.004417042308877936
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
  - slip: 0.057054931588184095
    egp_pa: 2364.1921062715983
    power_w: 11.994929422377684
    stuck: false
  - slip: 0.05722353781340169
    egp_pa: 2346.600897242023
    power_w: 12.379545931167605
    stuck: false
  - slip: 0.05738518353369768
    egp_pa: 2333.107250668336
    power_w: 12.76268557050302
    stuck: false
  - slip: 0.0575792737543252
    egp_pa: 2323.5699759642753
    power_w: 13.14785432079735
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
  - slip: 0.11757034565775376
    egp_pa: 2464.2241138384325
    power_w: 18.06191417844176
    stuck: false
  - slip: 0.11812081052875793
    egp_pa: 2427.8315509518625
    power_w: 18.812115122427365
    stuck: false
  - slip: 0.11865813859987305
    egp_pa: 2396.594735567481
    power_w: 19.560770415833026
    stuck: false
  - slip: 0.11917399527505186
    egp_pa: 2370.1604588374153
    power_w: 20.306868269125648
    stuck: false
  - slip: 0.1197460545361367
    egp_pa: 2348.220437033077
    power_w: 21.05551880603667
    stuck: false
  - slip: 0.12032353043808736
    egp_pa: 2330.5569727476054
    power_w: 21.799259876780507
    stuck: false
  - slip: 0.12088629813149455
    egp_pa: 2316.985274671619
    power_w: 22.5427519694607
    stuck: false
  - slip: 0.12154870917136773
    egp_pa: 2307.3451726471576
    power_w: 23.28859949034699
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
  - slip: 0.19133176815594752
    egp_pa: 2438.0646006330753
    power_w: 25.337303635458262
    stuck: false
  - slip: 0.19276378228497357
    egp_pa: 2401.444974843835
    power_w: 26.446537860039246
    stuck: false
  - slip: 0.1941429952284569
    egp_pa: 2370.0063065035333
    power_w: 27.548035855451424
    stuck: false
  - slip: 0.19551918200054205
    egp_pa: 2343.368635450437
    power_w: 28.64534347380421
    stuck: false
  - slip: 0.19699729553887277
    egp_pa: 2321.213370883767
    power_w: 29.74786232301347
    stuck: false
  - slip: 0.19841598511213024
    egp_pa: 2303.34349262555
    power_w: 30.844219887455836
    stuck: false
  - slip: 0.19990159839838384
    egp_pa: 2289.5498895840597
    power_w: 31.936129021974182
    stuck: false
  - slip: 0.20161636702691985
    egp_pa: 2279.645378947378
    power_w: 33.03668660185186
    stuck: false
  - slip: 0.20324080067461314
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
  - slip: 0.28559895454978834
    egp_pa: 2366.370710754901
    power_w: 33.62020111057301
    stuck: false
  - slip: 0.28853919732427546
    egp_pa: 2334.5064153804033
    power_w: 35.06597661830891
    stuck: false
  - slip: 0.2914525682240752
    egp_pa: 2307.468065218653
    power_w: 36.50771367497726
    stuck: false
  - slip: 0.29430775418003496
    egp_pa: 2284.9622999653684
    power_w: 37.94301123108572
    stuck: false
  - slip: 0.2976290395106003
    egp_pa: 2266.626199804301
    power_w: 39.38882477459922
    stuck: false
  - slip: 0.3005522308466342
    egp_pa: 2252.481182354684
    power_w: 40.81049059995976
    stuck: false
  - slip: 0.3038829416249371
    egp_pa: 2242.159006311839
    power_w: 42.24958537140246
    stuck: false
  - slip: 0.30736337271717107
    egp_pa: 2235.640220294597
    power_w: 43.684771080478356
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 25.0
  metrics:
  - slip: 0.4009538422139511
    egp_pa: 2362.5702573389754
    power_w: 38.46273877038406
    stuck: false
  - slip: 0.4062847572079094
    egp_pa: 2324.7772094620973
    power_w: 40.23961767141332
    stuck: false
  - slip: 0.41158816261877007
    egp_pa: 2292.238258399537
    power_w: 42.011541151230425
    stuck: false
  - slip: 0.41648378038234934
    egp_pa: 2264.6230790880095
    power_w: 43.76966696913057
    stuck: false
  - slip: 0.422163856146405
    egp_pa: 2241.3789515461526
    power_w: 45.546968523487195
    stuck: false
  - slip: 0.4277258344572261
    egp_pa: 2222.4708117322066
    power_w: 47.30853976473964
    stuck: false
  - slip: 0.4330773953671508
    egp_pa: 2207.679428466562
    power_w: 49.06255069579366
    stuck: false
  - slip: 0.4386827817033237
    egp_pa: 2196.798322182602
    power_w: 50.80953498466128
    stuck: false
  - slip: 0.44495575829357364
    egp_pa: 2189.585669895244
    power_w: 52.573333954418956
    stuck: false
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: slope
    slope_deg: 30.0
  metrics:
  - slip: 0.5826577857902158
    egp_pa: 2317.9021457298713
    power_w: 44.134234303359875
    stuck: false
  - slip: 0.592818127143195
    egp_pa: 2278.9944335170335
    power_w: 46.230851036161766
    stuck: false
  - slip: 0.60233344620278
    egp_pa: 2245.5892333647253
    power_w: 48.298815524426836
    stuck: false
  - slip: 0.6129002647439887
    egp_pa: 2216.9487462688785
    power_w: 50.37962929466838
    stuck: false
  - slip: 0.6238667561854521
    egp_pa: 2192.927474944335
    power_w: 52.44334332621395
    stuck: false
  - slip: 0.6364539413866974
    egp_pa: 2173.0779151299303
    power_w: 54.5263683702705
    stuck: false
  - slip: 0.5842383346911943
    egp_pa: 2620.0851748486916
    power_w: 56.69682838894963
    stuck: true
  - slip: 0.576455314108508
    egp_pa: 2651.283119207051
    power_w: 58.75366116619019
    stuck: true
  - slip: 0.573424908509396
    egp_pa: 2676.347534251094
    power_w: 60.81953036369514
    stuck: true
  winner_radius_m: 0.13
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.05
  metrics:
  - slip: 0.007365293362392242
    egp_pa: 2486.80348630728
    power_w: 2.8671163235668318
    stuck: false
  - slip: 0.007415468541283746
    egp_pa: 2450.27407783438
    power_w: 2.9032496811630244
    stuck: false
  - slip: 0.007435856212542028
    egp_pa: 2418.911818265049
    power_w: 2.9353812954310015
    stuck: false
  - slip: 0.007420700863092545
    egp_pa: 2392.360600071976
    power_w: 2.9619003157571036
    stuck: false
  - slip: 0.0074434934213850066
    egp_pa: 2370.3340524031796
    power_w: 2.9967482146369253
    stuck: false
  - slip: 0.007480328633587227
    egp_pa: 2352.600788820949
    power_w: 3.030771561002118
    stuck: false
  - slip: 0.007476797824238164
    egp_pa: 2338.9703874644865
    power_w: 3.0585064727701456
    stuck: false
  - slip: 0.007498699459121443
    egp_pa: 2329.3165271161233
    power_w: 3.0886330465238077
    stuck: false
  - slip: 0.007524181775990634
    egp_pa: 2323.533680479677
    power_w: 3.119804392534066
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
  - slip: 0.016339896277778602
    egp_pa: 2426.464796294123
    power_w: 3.799554790084443
    stuck: false
  - slip: 0.01619971224045583
    egp_pa: 2399.5358677987574
    power_w: 3.852556559699687
    stuck: false
  - slip: 0.016167019903103905
    egp_pa: 2377.201233751512
    power_w: 3.908046485407622
    stuck: false
  - slip: 0.016067229310631197
    egp_pa: 2359.1634797527727
    power_w: 3.964957231026358
    stuck: false
  - slip: 0.016010671929964266
    egp_pa: 2345.2706452790667
    power_w: 4.020896946517901
    stuck: false
  - slip: 0.015938072977472236
    egp_pa: 2335.3640450915636
    power_w: 4.080506359918943
    stuck: false
  - slip: 0.015907490360413463
    egp_pa: 2329.377708581474
    power_w: 4.131236389151188
    stuck: false
  winner_radius_m: 0.165
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.15
  metrics:
  - slip: 0.03147036408891424
    egp_pa: 2507.564988446908
    power_w: 5.056674458605192
    stuck: false
  - slip: 0.031222069543388093
    egp_pa: 2469.9281152420253
    power_w: 5.144389085013094
    stuck: false
  - slip: 0.030845511729837363
    egp_pa: 2437.5596410268668
    power_w: 5.235579304150495
    stuck: false
  - slip: 0.030723033039945252
    egp_pa: 2410.124223860934
    power_w: 5.33457899074096
    stuck: false
  - slip: 0.03055401479792701
    egp_pa: 2387.305850892902
    power_w: 5.427547153488702
    stuck: false
  - slip: 0.030308953080026364
    egp_pa: 2368.8424964056103
    power_w: 5.530316703727519
    stuck: false
  - slip: 0.030216035980847145
    egp_pa: 2354.570244883172
    power_w: 5.617718414566395
    stuck: false
  - slip: 0.030164699126987226
    egp_pa: 2344.339451064699
    power_w: 5.729197024263291
    stuck: false
  - slip: 0.02992925053972685
    egp_pa: 2338.002558391838
    power_w: 5.8216473910548086
    stuck: false
  winner_radius_m: 0.17
- soil: mars_simulant
  terrain:
    kind: obstacle
    height_m: 0.2
  metrics:
  - slip: 0.05307686236228379
    egp_pa: 2522.9131659267214
    power_w: 6.994896003080205
    stuck: false
  - slip: 0.05274725247503532
    egp_pa: 2484.4547768935504
    power_w: 7.141711105372808
    stuck: false
  - slip: 0.052039098418596275
    egp_pa: 2451.33647156243
    power_w: 7.288014113711407
    stuck: false
  - slip: 0.05155042878169519
    egp_pa: 2423.3490338070205
    power_w: 7.427959835871436
    stuck: false
  - slip: 0.051092563712968164
    egp_pa: 2400.0319330828956
    power_w: 7.564260140774003
    stuck: false
  - slip: 0.05101587655662685
    egp_pa: 2381.314559112455
    power_w: 7.7284311047639465
    stuck: false
  - slip: 0.05060653275085028
    egp_pa: 2366.440303475497
    power_w: 7.892357006031181
    stuck: false
  - slip: 0.05053611359686947
    egp_pa: 2356.2030687456017
    power_w: 8.043931387648962
    stuck: false
  - slip: 0.05055163057296607
    egp_pa: 2349.6545936046673
    power_w: 8.204112546021019
    stuck: false
  winner_radius_m: 0.16
soil_match_threshold: 0.15
