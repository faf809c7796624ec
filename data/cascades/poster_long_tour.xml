<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9800000000000000e-01</minHitRate>
    <maxFalseAlarm>4.0000000000000002e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>7</stageNum>
  <stages>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.2251583337783813e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.7484843730926514e-02</internalNodes>
          <leafValues>
            3.3610013127326965e-01 -2.3840273916721344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 8.6313441395759583e-02</internalNodes>
          <leafValues>
            8.4016121923923492e-02 -8.4585374593734741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.3009347021579742e-03</internalNodes>
          <leafValues>
            2.5869181752204895e-01 -2.5872641801834106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 1.3672001659870148e-03</internalNodes>
          <leafValues>
            -1.6524721682071686e-01 3.8656339049339294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -4.8919691471382976e-04</internalNodes>
          <leafValues>
            3.9818555116653442e-01 -2.5449895858764648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -6.4764633774757385e-02</internalNodes>
          <leafValues>
            4.0529772639274597e-01 -1.4883947372436523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 6.2746934592723846e-02</internalNodes>
          <leafValues>
            -1.9352845847606659e-01 4.2777913808822632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.9558058120310307e-03</internalNodes>
          <leafValues>
            2.1908248960971832e-01 -3.0524376034736633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.0146188326179981e-03</internalNodes>
          <leafValues>
            -1.8892249464988708e-01 3.4311062097549438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.3364662416279316e-02</internalNodes>
          <leafValues>
            -7.6295417547225952e-01 1.1242803186178207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 4.7115152701735497e-03</internalNodes>
          <leafValues>
            -1.5168845653533936e-01 4.6535173058509827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -8.4981508553028107e-03</internalNodes>
          <leafValues>
            -6.5378838777542114e-01 1.0406984388828278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -6.4864312298595905e-04</internalNodes>
          <leafValues>
            4.0218487381935120e-01 -1.6801933944225311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -2.6465184055268764e-03</internalNodes>
          <leafValues>
            -6.2074923515319824e-01 9.0886063873767853e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 3.7340156733989716e-02</internalNodes>
          <leafValues>
            -1.4012509584426880e-01 4.3433651328086853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -4.5551113784313202e-02</internalNodes>
          <leafValues>
            3.0714055895805359e-01 -2.1337872743606567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -7.0822499692440033e-03</internalNodes>
          <leafValues>
            -7.9592144489288330e-01 7.4562028050422668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 2.0789767149835825e-03</internalNodes>
          <leafValues>
            -1.7819306254386902e-01 3.5621082782745361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.1803816258907318e-01</internalNodes>
          <leafValues>
            6.4712949097156525e-02 -9.3308734893798828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -1.7856057733297348e-02</internalNodes>
          <leafValues>
            -7.4363327026367188e-01 5.4724037647247314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 1.9495877204462886e-03</internalNodes>
          <leafValues>
            -1.1687551438808441e-01 5.3339117765426636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.0598638802766800e-02</internalNodes>
          <leafValues>
            3.1494861841201782e-01 -1.7239695787429810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.3297493569552898e-02</internalNodes>
          <leafValues>
            -6.7524975538253784e-01 7.6565772294998169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 5.1662174519151449e-04</internalNodes>
          <leafValues>
            -1.4196245372295380e-01 4.2742830514907837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -4.5823417603969574e-03</internalNodes>
          <leafValues>
            -6.4166784286499023e-01 8.9073643088340759e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 6.0957423411309719e-03</internalNodes>
          <leafValues>
            -1.5721881389617920e-01 3.8878375291824341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 2.7494970709085464e-02</internalNodes>
          <leafValues>
            -1.0289433598518372e-01 5.1207756996154785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -2.7830079197883606e-02</internalNodes>
          <leafValues>
            -7.5555670261383057e-01 8.0771140754222870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.4422222971916199e-02</internalNodes>
          <leafValues>
            1.1063487082719803e-01 -4.5883160829544067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 6.8164346739649773e-03</internalNodes>
          <leafValues>
            -2.8153800964355469e-01 1.9871713221073151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.4729592502117157e-02</internalNodes>
          <leafValues>
            4.2076566815376282e-01 -1.3891495764255524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 3.3669624826870859e-04</internalNodes>
          <leafValues>
            -2.3681078851222992e-01 2.2227348387241364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 6.0971580445766449e-02</internalNodes>
          <leafValues>
            -1.1508674174547195e-01 4.8317486047744751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.4858092181384563e-03</internalNodes>
          <leafValues>
            1.5701447427272797e-01 -4.0660580992698669e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.1832863092422485e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 33 5.5439427495002747e-02</internalNodes>
          <leafValues>
            7.4398942291736603e-02 -8.3648443222045898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -8.2701250910758972e-02</internalNodes>
          <leafValues>
            3.8089147210121155e-01 -1.8790608644485474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.9214946553111076e-03</internalNodes>
          <leafValues>
            -2.1690049767494202e-01 2.3235601186752319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 7.8504476696252823e-03</internalNodes>
          <leafValues>
            -1.3103485107421875e-01 5.3571707010269165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.6919804513454437e-03</internalNodes>
          <leafValues>
            2.0371581614017487e-01 -2.6210898160934448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.3726169019937515e-02</internalNodes>
          <leafValues>
            -1.8121123313903809e-01 3.8372355699539185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -2.8973482549190521e-02</internalNodes>
          <leafValues>
            -6.2687665224075317e-01 1.3984449207782745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -4.8461193218827248e-03</internalNodes>
          <leafValues>
            -5.4775506258010864e-01 5.1840528845787048e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.1089956387877464e-02</internalNodes>
          <leafValues>
            -8.7306118011474609e-01 7.6055921614170074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 6.6012623719871044e-03</internalNodes>
          <leafValues>
            1.2096753716468811e-01 -3.9530563354492188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -4.7130614519119263e-02</internalNodes>
          <leafValues>
            5.2573883533477783e-01 -1.1869161576032639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 3.8338662125170231e-03</internalNodes>
          <leafValues>
            -1.0082326084375381e-01 5.3972560167312622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -9.5643419772386551e-03</internalNodes>
          <leafValues>
            -4.5136502385139465e-01 1.0232265293598175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 5.7776593603193760e-03</internalNodes>
          <leafValues>
            -6.6460296511650085e-02 7.4958348274230957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 6.0662388568744063e-04</internalNodes>
          <leafValues>
            -1.2561550736427307e-01 4.0082347393035889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.2349139153957367e-01</internalNodes>
          <leafValues>
            6.0419410467147827e-01 -6.6179558634757996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -5.6209739297628403e-02</internalNodes>
          <leafValues>
            3.0896565318107605e-01 -1.8064518272876740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 2.5546946562826633e-03</internalNodes>
          <leafValues>
            -1.2596093118190765e-01 4.4671002030372620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -7.6362490653991699e-03</internalNodes>
          <leafValues>
            -4.5202249288558960e-01 1.1775710433721542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -5.1104007288813591e-03</internalNodes>
          <leafValues>
            2.3277568817138672e-01 -2.2154600918292999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 8.0068232491612434e-03</internalNodes>
          <leafValues>
            -1.7984592914581299e-01 3.2092419266700745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 8.4049701690673828e-02</internalNodes>
          <leafValues>
            -9.1595515608787537e-02 5.5616158246994019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 3.6069244146347046e-02</internalNodes>
          <leafValues>
            -1.2211818248033524e-01 4.4904845952987671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -4.5305704697966576e-03</internalNodes>
          <leafValues>
            3.2479527592658997e-01 -1.6082194447517395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.7347158864140511e-03</internalNodes>
          <leafValues>
            1.3133481144905090e-01 -3.9548474550247192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 1.9437069073319435e-02</internalNodes>
          <leafValues>
            -1.2993273138999939e-01 4.1590788960456848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -5.2935980260372162e-02</internalNodes>
          <leafValues>
            3.9004474878311157e-01 -1.2533380091190338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 4.8028798773884773e-03</internalNodes>
          <leafValues>
            -1.9185408949851990e-01 2.7325624227523804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 4.7971135936677456e-03</internalNodes>
          <leafValues>
            -1.6702893376350403e-01 3.3493062853813171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.0112907737493515e-02</internalNodes>
          <leafValues>
            -6.4933484792709351e-01 8.5633315145969391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -4.0566870011389256e-03</internalNodes>
          <leafValues>
            6.2952786684036255e-01 -8.8516533374786377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -1.1889098677784204e-03</internalNodes>
          <leafValues>
            3.0117374658584595e-01 -1.6638189554214478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -1.9184295088052750e-02</internalNodes>
          <leafValues>
            -5.8152788877487183e-01 9.7905784845352173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 8.6270570755004883e-02</internalNodes>
          <leafValues>
            5.9365253895521164e-02 -7.5535720586776733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 1.1700285598635674e-02</internalNodes>
          <leafValues>
            5.1387503743171692e-02 -7.3271781206130981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 1.7373240552842617e-03</internalNodes>
          <leafValues>
            -2.4082840979099274e-01 2.0831990242004395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 5.9424699284136295e-03</internalNodes>
          <leafValues>
            -1.2265861779451370e-01 4.0649053454399109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 2.1216548047959805e-03</internalNodes>
          <leafValues>
            1.1234510689973831e-01 -4.8116609454154968e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.1549199819564819e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 69 -2.7933638542890549e-02</internalNodes>
          <leafValues>
            3.7114438414573669e-01 -1.4999729394912720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 7.2866775095462799e-02</internalNodes>
          <leafValues>
            -2.0010660588741302e-01 3.0975121259689331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -2.7677528560161591e-03</internalNodes>
          <leafValues>
            -5.0137472152709961e-01 7.7218532562255859e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -5.7847857475280762e-02</internalNodes>
          <leafValues>
            5.8137351274490356e-01 -5.0438988953828812e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 1.0396421886980534e-02</internalNodes>
          <leafValues>
            -1.7909382283687592e-01 3.1990507245063782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 3.6871479824185371e-03</internalNodes>
          <leafValues>
            -2.1153318881988525e-01 2.5423568487167358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 4.4094268232584000e-03</internalNodes>
          <leafValues>
            -1.8654228746891022e-01 3.3325061202049255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -4.1563268750905991e-03</internalNodes>
          <leafValues>
            -7.3319453001022339e-01 8.2315839827060699e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -3.9061971008777618e-02</internalNodes>
          <leafValues>
            -8.9312297105789185e-01 6.2694430351257324e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 2.2030554711818695e-02</internalNodes>
          <leafValues>
            -1.5742103755474091e-01 3.2898104190826416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 2.3689582943916321e-02</internalNodes>
          <leafValues>
            7.0172466337680817e-02 -6.2886619567871094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 3.3517993986606598e-02</internalNodes>
          <leafValues>
            -1.4321006834506989e-01 3.5705614089965820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 2.8192009776830673e-03</internalNodes>
          <leafValues>
            1.0115617513656616e-01 -5.6805741786956787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -1.4421313535422087e-03</internalNodes>
          <leafValues>
            -4.4158482551574707e-01 1.1513374745845795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -4.6999808400869370e-03</internalNodes>
          <leafValues>
            4.4676363468170166e-01 -1.4135140180587769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 2.9649483039975166e-03</internalNodes>
          <leafValues>
            -1.8228618800640106e-01 3.0699202418327332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 1.4097416773438454e-02</internalNodes>
          <leafValues>
            -2.2364918887615204e-01 2.5254505872726440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -1.4084512367844582e-02</internalNodes>
          <leafValues>
            4.4677704572677612e-01 -1.3349354267120361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -5.0217560492455959e-03</internalNodes>
          <leafValues>
            -5.0092560052871704e-01 1.0140258818864822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -4.9095079302787781e-03</internalNodes>
          <leafValues>
            2.6463744044303894e-01 -2.2025047242641449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -1.5345877036452293e-02</internalNodes>
          <leafValues>
            -5.7133507728576660e-01 9.2093229293823242e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -2.8087642043828964e-02</internalNodes>
          <leafValues>
            -7.7222001552581787e-01 5.2576292306184769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.8582731485366821e-02</internalNodes>
          <leafValues>
            6.8810917437076569e-02 -5.3994220495223999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 3.6134056746959686e-02</internalNodes>
          <leafValues>
            -1.7443676292896271e-01 2.8643479943275452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 2.5632325559854507e-03</internalNodes>
          <leafValues>
            -1.4640192687511444e-01 3.2198947668075562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -6.9030215963721275e-03</internalNodes>
          <leafValues>
            -7.9505133628845215e-01 5.2588474005460739e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.0936600156128407e-02</internalNodes>
          <leafValues>
            4.4320959597826004e-02 -8.2175248861312866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.1722831986844540e-03</internalNodes>
          <leafValues>
            -1.6598771512508392e-01 2.9361426830291748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.0478847473859787e-01</internalNodes>
          <leafValues>
            7.2528086602687836e-02 -7.5651907920837402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 7.7095776796340942e-03</internalNodes>
          <leafValues>
            -1.2815921008586884e-01 3.7083601951599121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -9.7682019695639610e-03</internalNodes>
          <leafValues>
            -5.7407760620117188e-01 8.9821018278598785e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -3.5898938775062561e-02</internalNodes>
          <leafValues>
            -7.1861362457275391e-01 5.7870313525199890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 1.6319192945957184e-02</internalNodes>
          <leafValues>
            -1.4708265662193298e-01 3.2878053188323975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.0730681940913200e-02</internalNodes>
          <leafValues>
            7.5292773544788361e-02 -6.4326184988021851e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -8.5626328364014626e-03</internalNodes>
          <leafValues>
            -6.7524164915084839e-01 6.0269661247730255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -5.7035922072827816e-03</internalNodes>
          <leafValues>
            5.1811391115188599e-01 -9.0453825891017914e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 4.7218278050422668e-03</internalNodes>
          <leafValues>
            -1.0216622054576874e-01 4.1820025444030762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -2.7996962890028954e-03</internalNodes>
          <leafValues>
            -3.9980468153953552e-01 1.1528384685516357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -1.3928983360528946e-02</internalNodes>
          <leafValues>
            -5.9555655717849731e-01 6.7894704639911652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.2337539345026016e-02</internalNodes>
          <leafValues>
            6.6719882190227509e-02 -6.1771970987319946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.0832055471837521e-02</internalNodes>
          <leafValues>
            2.1672759950160980e-01 -1.9354245066642761e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.2689993381500244e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 109 4.7171849757432938e-02</internalNodes>
          <leafValues>
            -2.2787392139434814e-01 4.3851765990257263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -2.0893162116408348e-02</internalNodes>
          <leafValues>
            4.1022664308547974e-01 -1.9975627958774567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 2.7621723711490631e-02</internalNodes>
          <leafValues>
            -2.5877237319946289e-01 2.5736290216445923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.4199235010892153e-03</internalNodes>
          <leafValues>
            -6.6074019670486450e-01 9.6514083445072174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 6.6313352435827255e-03</internalNodes>
          <leafValues>
            -2.0618933439254761e-01 2.7669370174407959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 8.2180742174386978e-03</internalNodes>
          <leafValues>
            -2.3696690797805786e-01 2.2953569889068604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -8.1295944750308990e-02</internalNodes>
          <leafValues>
            3.2529807090759277e-01 -1.9416213035583496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.3671305961906910e-02</internalNodes>
          <leafValues>
            7.2107866406440735e-02 -7.4012094736099243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 4.0383860468864441e-02</internalNodes>
          <leafValues>
            -1.4297747611999512e-01 4.7200632095336914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -4.1909046471118927e-02</internalNodes>
          <leafValues>
            4.1162824630737305e-01 -1.5239173173904419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 3.9473049342632294e-02</internalNodes>
          <leafValues>
            -6.9624371826648712e-02 7.0304346084594727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -2.0274384878575802e-03</internalNodes>
          <leafValues>
            -5.0119733810424805e-01 1.1473608762025833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.1494739446789026e-03</internalNodes>
          <leafValues>
            2.2537833452224731e-01 -2.2716084122657776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -7.9716444015502930e-03</internalNodes>
          <leafValues>
            3.8806596398353577e-01 -1.5878646075725555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -8.0269966274499893e-03</internalNodes>
          <leafValues>
            -5.6175816059112549e-01 1.1176951229572296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 1.0403399355709553e-03</internalNodes>
          <leafValues>
            7.8733339905738831e-02 -5.4616570472717285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -3.6282226443290710e-02</internalNodes>
          <leafValues>
            5.6597965955734253e-01 -8.7905220687389374e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 1.3481594622135162e-01</internalNodes>
          <leafValues>
            6.7208178341388702e-02 -8.1171166896820068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -2.8117513284087181e-03</internalNodes>
          <leafValues>
            -6.4294821023941040e-01 6.5375261008739471e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 1.6873972490429878e-03</internalNodes>
          <leafValues>
            9.1469831764698029e-02 -5.3701853752136230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 3.1782970763742924e-03</internalNodes>
          <leafValues>
            -1.7071381211280823e-01 2.7140104770660400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 1.6476973891258240e-02</internalNodes>
          <leafValues>
            8.0833993852138519e-02 -5.8755522966384888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -9.8011046648025513e-02</internalNodes>
          <leafValues>
            6.4693683385848999e-01 -7.8472405672073364e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 2.5195337831974030e-02</internalNodes>
          <leafValues>
            -2.3628811538219452e-01 2.5552362203598022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 2.9141153208911419e-03</internalNodes>
          <leafValues>
            -1.9610980153083801e-01 2.7826914191246033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 1.1635217815637589e-02</internalNodes>
          <leafValues>
            8.3032265305519104e-02 -5.5714166164398193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 2.0395655184984207e-02</internalNodes>
          <leafValues>
            -1.0403612256050110e-01 4.4831067323684692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -4.1618142277002335e-03</internalNodes>
          <leafValues>
            -4.5192873477935791e-01 1.0422355681657791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -2.0102433860301971e-02</internalNodes>
          <leafValues>
            -5.1802128553390503e-01 8.0689392983913422e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 4.3220864608883858e-03</internalNodes>
          <leafValues>
            -1.4376552402973175e-01 3.0685135722160339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -9.4454750418663025e-02</internalNodes>
          <leafValues>
            3.9360189437866211e-01 -1.1479560285806656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 2.7088709175586700e-02</internalNodes>
          <leafValues>
            -8.0004483461380005e-02 6.1712497472763062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 1.9866731017827988e-03</internalNodes>
          <leafValues>
            -3.0497848987579346e-01 1.6273924708366394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 5.5940966121852398e-03</internalNodes>
          <leafValues>
            -1.2861178815364838e-01 3.7967091798782349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 2.2031608968973160e-02</internalNodes>
          <leafValues>
            -1.7175008356571198e-01 3.0397054553031921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -2.3752879351377487e-02</internalNodes>
          <leafValues>
            4.5355325937271118e-01 -1.1331024765968323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -3.1568195670843124e-02</internalNodes>
          <leafValues>
            3.2501202821731567e-01 -1.5115641057491302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -5.4774144664406776e-03</internalNodes>
          <leafValues>
            -8.0899339914321899e-01 6.6983982920646667e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.3098386526107788e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 145 -4.0578875690698624e-02</internalNodes>
          <leafValues>
            4.7640198469161987e-01 -2.7584356069564819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 6.1028644442558289e-02</internalNodes>
          <leafValues>
            -2.0178396999835968e-01 4.3205863237380981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -6.0192268341779709e-02</internalNodes>
          <leafValues>
            6.5505307912826538e-01 -1.3061790168285370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 2.2690746933221817e-02</internalNodes>
          <leafValues>
            -2.7289196848869324e-01 2.9972082376480103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -7.0795439183712006e-02</internalNodes>
          <leafValues>
            5.3764039278030396e-01 -1.1159496009349823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 4.7075316309928894e-02</internalNodes>
          <leafValues>
            -1.2429088354110718e-01 5.3713661432266235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -7.4318371713161469e-02</internalNodes>
          <leafValues>
            4.2717710137367249e-01 -1.4974138140678406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 4.9619402736425400e-02</internalNodes>
          <leafValues>
            -1.4583693444728851e-01 5.0406104326248169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.4579067006707191e-02</internalNodes>
          <leafValues>
            6.2057870626449585e-01 -8.5963778197765350e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -2.5435746647417545e-03</internalNodes>
          <leafValues>
            -6.9920951128005981e-01 1.0211201012134552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 4.9967290833592415e-03</internalNodes>
          <leafValues>
            1.1710012704133987e-01 -5.5267053842544556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -8.8311694562435150e-03</internalNodes>
          <leafValues>
            -7.3453557491302490e-01 6.8294979631900787e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -1.4800438657402992e-03</internalNodes>
          <leafValues>
            -4.4864112138748169e-01 1.0761071741580963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -2.1265111863613129e-03</internalNodes>
          <leafValues>
            2.6976135373115540e-01 -2.0876809954643250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 1.5752151608467102e-02</internalNodes>
          <leafValues>
            -1.2952442467212677e-01 4.1384151577949524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 3.5022762604057789e-03</internalNodes>
          <leafValues>
            7.7045500278472900e-02 -7.8749948740005493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 3.1101908534765244e-02</internalNodes>
          <leafValues>
            7.8889459371566772e-02 -5.9802538156509399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1.3531177304685116e-02</internalNodes>
          <leafValues>
            2.7813372015953064e-01 -1.7954979836940765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 1.3539368286728859e-02</internalNodes>
          <leafValues>
            1.2152859568595886e-01 -4.8656046390533447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -1.8335117492824793e-03</internalNodes>
          <leafValues>
            -7.0735591650009155e-01 5.5804748088121414e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 4.4386135414242744e-03</internalNodes>
          <leafValues>
            -1.2993764877319336e-01 3.5673967003822327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -2.8869714587926865e-02</internalNodes>
          <leafValues>
            -6.0575920343399048e-01 7.4333682656288147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -1.5087587758898735e-02</internalNodes>
          <leafValues>
            -6.5097218751907349e-01 6.1452314257621765e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -1.6325708478689194e-02</internalNodes>
          <leafValues>
            -8.0916291475296021e-01 4.8662893474102020e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 2.9550045728683472e-02</internalNodes>
          <leafValues>
            -1.6430483758449554e-01 2.9296776652336121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 7.4186235666275024e-02</internalNodes>
          <leafValues>
            5.7854916900396347e-02 -8.3814001083374023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 1.7831739038228989e-02</internalNodes>
          <leafValues>
            -1.7536562681198120e-01 3.2479169964790344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 1.4833148568868637e-02</internalNodes>
          <leafValues>
            -1.2973813712596893e-01 4.7738286852836609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 2.0365405362099409e-04</internalNodes>
          <leafValues>
            -2.9592245817184448e-01 1.8407420814037323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -5.7467706501483917e-03</internalNodes>
          <leafValues>
            -7.4110531806945801e-01 5.9474498033523560e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -9.3506410717964172e-02</internalNodes>
          <leafValues>
            5.6217461824417114e-01 -8.5310406982898712e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 5.9184967540204525e-03</internalNodes>
          <leafValues>
            7.1397662162780762e-02 -6.8940496444702148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 5.1393304020166397e-03</internalNodes>
          <leafValues>
            -2.1147467195987701e-01 2.2478112578392029e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.2271175384521484e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 178 -4.3829515576362610e-02</internalNodes>
          <leafValues>
            4.0328964591026306e-01 -2.4849897623062134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -3.0052483081817627e-02</internalNodes>
          <leafValues>
            5.4345881938934326e-01 -1.6051141917705536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 4.5029222965240479e-02</internalNodes>
          <leafValues>
            -2.5027933716773987e-01 3.5843020677566528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 6.4165383577346802e-02</internalNodes>
          <leafValues>
            -1.9717019796371460e-01 4.3530115485191345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 8.3823010325431824e-02</internalNodes>
          <leafValues>
            -1.1506681144237518e-01 7.9842621088027954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 1.0808361694216728e-02</internalNodes>
          <leafValues>
            -1.3760596513748169e-01 4.7199451923370361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -4.1532598435878754e-02</internalNodes>
          <leafValues>
            4.4508445262908936e-01 -1.6869747638702393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 4.4673979282379150e-03</internalNodes>
          <leafValues>
            1.5014861524105072e-01 -5.0409871339797974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -3.7413738667964935e-02</internalNodes>
          <leafValues>
            4.6648648381233215e-01 -1.6177949309349060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -3.4201648086309433e-03</internalNodes>
          <leafValues>
            -5.1220142841339111e-01 1.6207748651504517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 3.5612010397017002e-03</internalNodes>
          <leafValues>
            -2.6840773224830627e-01 2.4343122541904449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1.2486515333876014e-03</internalNodes>
          <leafValues>
            -3.8551706075668335e-01 1.8518738448619843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -4.5660296455025673e-03</internalNodes>
          <leafValues>
            2.4190518260002136e-01 -2.4413776397705078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 1.1605046689510345e-02</internalNodes>
          <leafValues>
            -1.9257853925228119e-01 3.7340095639228821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 2.7843457646667957e-03</internalNodes>
          <leafValues>
            1.1213831603527069e-01 -5.1608026027679443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -7.6551316305994987e-04</internalNodes>
          <leafValues>
            -4.6507441997528076e-01 1.3452433049678802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -3.3075898885726929e-02</internalNodes>
          <leafValues>
            4.4086205959320068e-01 -1.4363661408424377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 4.9703200347721577e-03</internalNodes>
          <leafValues>
            -1.4126999676227570e-01 3.9445364475250244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 6.5726283937692642e-03</internalNodes>
          <leafValues>
            -2.5213491916656494e-01 2.3845933377742767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -1.7399061471223831e-02</internalNodes>
          <leafValues>
            5.6477361917495728e-01 -1.1484168469905853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -1.2689451687037945e-02</internalNodes>
          <leafValues>
            -7.1117413043975830e-01 8.8407211005687714e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -5.4034538567066193e-02</internalNodes>
          <leafValues>
            -8.1214362382888794e-01 5.6727290153503418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 3.6188781261444092e-02</internalNodes>
          <leafValues>
            -1.3121640682220459e-01 4.4096359610557556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -1.4896014705300331e-02</internalNodes>
          <leafValues>
            4.5192179083824158e-01 -1.2708739936351776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -3.8192896172404289e-03</internalNodes>
          <leafValues>
            -7.2410970926284790e-01 8.7918989360332489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -3.4941524267196655e-02</internalNodes>
          <leafValues>
            5.3104078769683838e-01 -1.2151519954204559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -1.2326388619840145e-02</internalNodes>
          <leafValues>
            -5.8842760324478149e-01 1.0514802485704422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.6423007473349571e-03</internalNodes>
          <leafValues>
            1.5600809454917908e-01 -3.2877621054649353e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.1764302253723145e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 206 -6.2540033832192421e-03</internalNodes>
          <leafValues>
            -6.7814612388610840e-01 1.1152278631925583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 6.1423443257808685e-02</internalNodes>
          <leafValues>
            -1.9841633737087250e-01 3.9390933513641357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 2.5448802858591080e-02</internalNodes>
          <leafValues>
            -1.6520632803440094e-01 3.8100156188011169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 1.4626611024141312e-02</internalNodes>
          <leafValues>
            -2.3465676605701447e-01 3.0022665858268738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 2.5014500133693218e-03</internalNodes>
          <leafValues>
            9.1361902654170990e-02 -6.4837521314620972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 1.4077179366722703e-03</internalNodes>
          <leafValues>
            -3.1994375586509705e-01 2.1376079320907593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.0224359482526779e-01</internalNodes>
          <leafValues>
            -6.9315618276596069e-01 9.9131859838962555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 5.2225667983293533e-02</internalNodes>
          <leafValues>
            -1.0516330599784851e-01 6.8858367204666138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 3.5781264305114746e-02</internalNodes>
          <leafValues>
            -2.1338339149951935e-01 3.5664778947830200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -3.1016407534480095e-02</internalNodes>
          <leafValues>
            6.1986881494522095e-01 -8.5466735064983368e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 3.8434617221355438e-02</internalNodes>
          <leafValues>
            -1.3002279400825500e-01 4.3143695592880249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 1.2922935187816620e-02</internalNodes>
          <leafValues>
            1.4131204783916473e-01 -4.4470638036727905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -5.9054329991340637e-02</internalNodes>
          <leafValues>
            5.0108373165130615e-01 -1.3156661391258240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -6.4175844192504883e-02</internalNodes>
          <leafValues>
            5.0402241945266724e-01 -1.1343849450349808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -2.0111072808504105e-02</internalNodes>
          <leafValues>
            3.8873639702796936e-01 -1.3414308428764343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -2.2590425796806812e-03</internalNodes>
          <leafValues>
            3.8655561208724976e-01 -1.4201770722866058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -8.1709269434213638e-03</internalNodes>
          <leafValues>
            4.3622297048568726e-01 -1.4951501786708832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -2.7003018185496330e-03</internalNodes>
          <leafValues>
            2.0401740074157715e-01 -2.6927495002746582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 1.0196086950600147e-02</internalNodes>
          <leafValues>
            -2.4092087149620056e-01 2.7845856547355652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 4.9715846776962280e-02</internalNodes>
          <leafValues>
            -8.7864249944686890e-02 6.7432594299316406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -8.0780617892742157e-02</internalNodes>
          <leafValues>
            3.4763672947883606e-01 -1.7934650182723999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -3.1844656914472580e-03</internalNodes>
          <leafValues>
            3.4421536326408386e-01 -1.7132276296615601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 3.0319672077894211e-03</internalNodes>
          <leafValues>
            -1.5895454585552216e-01 3.6365777254104614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 5.5189475417137146e-02</internalNodes>
          <leafValues>
            -9.5569655299186707e-02 5.8028095960617065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -4.3246310204267502e-02</internalNodes>
          <leafValues>
            3.9321237802505493e-01 -1.4049501717090607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 7.3460660874843597e-02</internalNodes>
          <leafValues>
            7.9984441399574280e-02 -7.5736910104751587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 4.1695505380630493e-02</internalNodes>
          <leafValues>
            -1.3772714138031006e-01 3.9797538518905640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 2.1306917071342468e-02</internalNodes>
          <leafValues>
            -2.0361953973770142e-01 2.4153313040733337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 6.5054642036557198e-03</internalNodes>
          <leafValues>
            1.1349585652351379e-01 -4.8286938667297363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -6.0468334704637527e-03</internalNodes>
          <leafValues>
            4.0014144778251648e-01 -1.3302746415138245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -8.4521584212779999e-03</internalNodes>
          <leafValues>
            -7.0289963483810425e-01 8.6073897778987885e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 3.0555129051208496e-03</internalNodes>
          <leafValues>
            1.0633350908756256e-01 -4.4641137123107910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 4.6984367072582245e-03</internalNodes>
          <leafValues>
            8.9756138622760773e-02 -4.9652445316314697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 1.4585758326575160e-03</internalNodes>
          <leafValues>
            -1.5554864704608917e-01 3.2084751129150391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -4.6571344137191772e-03</internalNodes>
          <leafValues>
            5.6678372621536255e-01 -7.6474562287330627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.9415784627199173e-03</internalNodes>
          <leafValues>
            -5.1439338922500610e-01 9.9583268165588379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -2.8679542243480682e-02</internalNodes>
          <leafValues>
            6.5032196044921875e-01 -7.8080080449581146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 4.1284680366516113e-02</internalNodes>
          <leafValues>
            -1.0287287831306458e-01 4.5077630877494812e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          15 12 9 3 -1.</_>
        <_>
          18 12 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 14 9 -1.</_>
        <_>
          13 14 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 10 3 -1.</_>
        <_>
          4 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 1 -1.</_>
        <_>
          10 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 19 6 -1.</_>
        <_>
          5 3 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 13 10 -1.</_>
        <_>
          7 5 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 6 5 -1.</_>
        <_>
          12 10 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 6 1 -1.</_>
        <_>
          12 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 20 6 4 -1.</_>
        <_>
          16 20 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 3 5 -1.</_>
        <_>
          14 13 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 6 3 -1.</_>
        <_>
          13 2 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 2 1 -1.</_>
        <_>
          13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 19 1 4 -1.</_>
        <_>
          23 21 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 16 6 -1.</_>
        <_>
          5 3 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 15 9 -1.</_>
        <_>
          8 3 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 6 3 -1.</_>
        <_>
          1 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 5 3 -1.</_>
        <_>
          11 5 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 6 15 -1.</_>
        <_>
          2 9 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 13 4 6 -1.</_>
        <_>
          19 15 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 3 1 -1.</_>
        <_>
          3 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 16 -1.</_>
        <_>
          2 2 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 6 4 -1.</_>
        <_>
          12 19 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 2 2 -1.</_>
        <_>
          16 10 1 1 2.</_>
        <_>
          17 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 21 4 2 -1.</_>
        <_>
          14 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 7 -1.</_>
        <_>
          18 7 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 6 10 -1.</_>
        <_>
          20 5 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 19 4 -1.</_>
        <_>
          3 8 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 16 -1.</_>
        <_>
          0 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 9 -1.</_>
        <_>
          13 11 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 6 7 -1.</_>
        <_>
          20 12 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 8 1 -1.</_>
        <_>
          10 8 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 16 9 -1.</_>
        <_>
          3 4 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 6 -1.</_>
        <_>
          1 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 10 9 -1.</_>
        <_>
          14 9 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 17 9 -1.</_>
        <_>
          4 3 17 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 6 8 -1.</_>
        <_>
          7 5 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 3 5 -1.</_>
        <_>
          5 10 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 10 4 -1.</_>
        <_>
          15 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 11 6 -1.</_>
        <_>
          8 3 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 8 10 -1.</_>
        <_>
          15 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 23 8 1 -1.</_>
        <_>
          19 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 7 3 -1.</_>
        <_>
          2 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 22 10 2 -1.</_>
        <_>
          19 22 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 6 6 -1.</_>
        <_>
          20 7 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 3 4 -1.</_>
        <_>
          20 9 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 15 -1.</_>
        <_>
          0 9 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 4 -1.</_>
        <_>
          9 9 1 2 2.</_>
        <_>
          10 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 2 2 -1.</_>
        <_>
          17 10 1 1 2.</_>
        <_>
          18 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 20 8 -1.</_>
        <_>
          2 20 20 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 21 -1.</_>
        <_>
          4 0 4 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 4 -1.</_>
        <_>
          17 11 1 2 2.</_>
        <_>
          18 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 1 14 -1.</_>
        <_>
          0 16 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 6 -1.</_>
        <_>
          7 7 3 3 2.</_>
        <_>
          10 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 9 3 -1.</_>
        <_>
          10 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 15 8 -1.</_>
        <_>
          2 4 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 14 4 -1.</_>
        <_>
          17 5 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 2 7 -1.</_>
        <_>
          1 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 6 7 -1.</_>
        <_>
          19 6 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 9 8 -1.</_>
        <_>
          18 4 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 10 3 -1.</_>
        <_>
          6 13 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 5 -1.</_>
        <_>
          18 7 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 1 -1.</_>
        <_>
          4 0 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 2 9 -1.</_>
        <_>
          7 5 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 8 -1.</_>
        <_>
          7 0 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 12 18 -1.</_>
        <_>
          4 4 6 9 2.</_>
        <_>
          10 13 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 13 2 -1.</_>
        <_>
          1 12 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 10 3 -1.</_>
        <_>
          3 12 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 8 3 -1.</_>
        <_>
          8 14 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 7 1 4 -1.</_>
        <_>
          23 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 20 4 -1.</_>
        <_>
          2 19 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 21 8 -1.</_>
        <_>
          3 20 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 1 -1.</_>
        <_>
          10 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 9 6 -1.</_>
        <_>
          3 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 6 8 -1.</_>
        <_>
          4 9 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 6 6 -1.</_>
        <_>
          7 8 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 2 7 -1.</_>
        <_>
          9 10 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 4 -1.</_>
        <_>
          8 0 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 7 9 -1.</_>
        <_>
          15 9 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 14 6 -1.</_>
        <_>
          7 19 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 3 10 -1.</_>
        <_>
          0 18 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 6 8 -1.</_>
        <_>
          21 9 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 23 4 1 -1.</_>
        <_>
          22 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 6 -1.</_>
        <_>
          7 11 1 3 2.</_>
        <_>
          8 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 6 9 -1.</_>
        <_>
          6 6 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 4 8 -1.</_>
        <_>
          9 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 6 8 -1.</_>
        <_>
          9 9 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 3 6 -1.</_>
        <_>
          3 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 4 4 -1.</_>
        <_>
          11 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 20 12 2 -1.</_>
        <_>
          10 20 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 9 6 -1.</_>
        <_>
          14 10 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 5 12 -1.</_>
        <_>
          18 11 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 8 9 -1.</_>
        <_>
          8 10 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 12 2 -1.</_>
        <_>
          6 13 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 1 6 -1.</_>
        <_>
          0 20 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 10 2 -1.</_>
        <_>
          4 13 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 3 4 -1.</_>
        <_>
          19 10 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 24 -1.</_>
        <_>
          12 12 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 3 6 -1.</_>
        <_>
          17 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 4 4 -1.</_>
        <_>
          19 1 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 8 13 -1.</_>
        <_>
          13 8 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 13 6 -1.</_>
        <_>
          3 18 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 6 2 -1.</_>
        <_>
          21 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 6 3 -1.</_>
        <_>
          3 13 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 2 6 -1.</_>
        <_>
          18 6 1 3 2.</_>
        <_>
          19 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 11 3 6 -1.</_>
        <_>
          20 11 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 4 2 -1.</_>
        <_>
          22 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 9 8 -1.</_>
        <_>
          3 10 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 5 6 -1.</_>
        <_>
          14 9 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 9 -1.</_>
        <_>
          7 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 6 18 -1.</_>
        <_>
          21 3 3 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 4 13 -1.</_>
        <_>
          20 6 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 12 14 -1.</_>
        <_>
          10 4 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 1 -1.</_>
        <_>
          9 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 9 9 -1.</_>
        <_>
          11 6 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 11 10 -1.</_>
        <_>
          10 12 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 12 -1.</_>
        <_>
          5 4 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 4 12 -1.</_>
        <_>
          6 13 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 9 6 -1.</_>
        <_>
          4 8 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 9 7 -1.</_>
        <_>
          5 9 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 6 -1.</_>
        <_>
          6 9 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 4 1 -1.</_>
        <_>
          19 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 8 2 -1.</_>
        <_>
          10 11 4 1 2.</_>
        <_>
          14 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 6 -1.</_>
        <_>
          9 8 2 3 2.</_>
        <_>
          11 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 6 3 -1.</_>
        <_>
          17 0 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 6 5 -1.</_>
        <_>
          18 8 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 24 8 -1.</_>
        <_>
          12 16 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 20 2 3 -1.</_>
        <_>
          6 20 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 11 -1.</_>
        <_>
          9 3 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 4 9 -1.</_>
        <_>
          19 11 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 16 6 -1.</_>
        <_>
          2 21 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 17 6 -1.</_>
        <_>
          5 21 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 10 -1.</_>
        <_>
          10 10 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 10 1 14 -1.</_>
        <_>
          23 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 4 12 -1.</_>
        <_>
          18 6 2 6 2.</_>
        <_>
          20 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 14 1 8 -1.</_>
        <_>
          23 18 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 16 2 -1.</_>
        <_>
          15 14 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 13 3 -1.</_>
        <_>
          5 18 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 12 15 -1.</_>
        <_>
          18 4 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 13 4 6 -1.</_>
        <_>
          22 13 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 8 9 -1.</_>
        <_>
          2 9 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 9 2 -1.</_>
        <_>
          9 13 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 8 6 -1.</_>
        <_>
          9 11 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 6 15 -1.</_>
        <_>
          9 10 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 10 6 -1.</_>
        <_>
          10 18 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 2 -1.</_>
        <_>
          3 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 15 -1.</_>
        <_>
          3 4 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 5 24 -1.</_>
        <_>
          5 8 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 6 9 -1.</_>
        <_>
          19 4 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 10 6 -1.</_>
        <_>
          8 12 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 17 6 -1.</_>
        <_>
          5 4 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 12 -1.</_>
        <_>
          4 8 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 15 9 -1.</_>
        <_>
          7 18 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 16 6 -1.</_>
        <_>
          3 19 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 2 -1.</_>
        <_>
          6 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 3 2 -1.</_>
        <_>
          12 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 8 1 -1.</_>
        <_>
          4 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 16 1 -1.</_>
        <_>
          11 15 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 23 4 1 -1.</_>
        <_>
          4 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 2 8 -1.</_>
        <_>
          12 10 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 4 12 -1.</_>
        <_>
          19 5 2 6 2.</_>
        <_>
          21 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 20 2 3 -1.</_>
        <_>
          15 20 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 10 9 -1.</_>
        <_>
          14 8 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 9 3 -1.</_>
        <_>
          4 9 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 11 3 9 -1.</_>
        <_>
          21 14 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 3 1 -1.</_>
        <_>
          16 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 3 5 -1.</_>
        <_>
          20 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 18 2 -1.</_>
        <_>
          9 1 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 4 6 -1.</_>
        <_>
          1 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 5 6 -1.</_>
        <_>
          2 11 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 6 10 -1.</_>
        <_>
          5 7 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 14 7 -1.</_>
        <_>
          11 4 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 12 6 -1.</_>
        <_>
          13 6 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 10 4 -1.</_>
        <_>
          10 15 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 6 2 -1.</_>
        <_>
          6 11 3 1 2.</_>
        <_>
          9 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 3 3 -1.</_>
        <_>
          21 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 8 15 -1.</_>
        <_>
          5 6 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 21 4 2 -1.</_>
        <_>
          8 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 8 3 -1.</_>
        <_>
          9 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 16 -1.</_>
        <_>
          3 5 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 13 4 -1.</_>
        <_>
          6 19 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 12 8 -1.</_>
        <_>
          15 6 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 17 8 -1.</_>
        <_>
          4 20 17 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 12 -1.</_>
        <_>
          3 8 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 6 2 -1.</_>
        <_>
          9 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 6 -1.</_>
        <_>
          8 3 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 16 1 8 -1.</_>
        <_>
          23 20 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 13 6 -1.</_>
        <_>
          9 5 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 22 6 1 -1.</_>
        <_>
          19 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 6 6 -1.</_>
        <_>
          13 5 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 1 10 -1.</_>
        <_>
          15 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 10 5 -1.</_>
        <_>
          14 10 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 9 3 -1.</_>
        <_>
          6 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 4 -1.</_>
        <_>
          6 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 1 -1.</_>
        <_>
          6 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 6 6 -1.</_>
        <_>
          19 7 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 7 -1.</_>
        <_>
          5 11 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 4 9 -1.</_>
        <_>
          13 12 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 6 4 -1.</_>
        <_>
          17 6 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 3 16 -1.</_>
        <_>
          11 8 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 10 17 -1.</_>
        <_>
          13 7 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 6 9 -1.</_>
        <_>
          18 4 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 4 14 -1.</_>
        <_>
          19 6 2 7 2.</_>
        <_>
          21 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 3 2 -1.</_>
        <_>
          20 0 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 6 6 -1.</_>
        <_>
          4 12 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 4 6 -1.</_>
        <_>
          0 18 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 9 4 -1.</_>
        <_>
          12 11 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 21 6 2 -1.</_>
        <_>
          8 21 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 6 19 -1.</_>
        <_>
          21 3 3 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 12 6 -1.</_>
        <_>
          9 12 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 5 8 -1.</_>
        <_>
          6 7 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 4 -1.</_>
        <_>
          14 0 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 6 8 -1.</_>
        <_>
          16 7 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 22 -1.</_>
        <_>
          12 1 4 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 7 -1.</_>
        <_>
          3 11 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 12 10 -1.</_>
        <_>
          9 5 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 6 6 -1.</_>
        <_>
          3 15 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 13 6 -1.</_>
        <_>
          4 2 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 3 -1.</_>
        <_>
          10 2 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 10 6 -1.</_>
        <_>
          6 18 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 8 10 -1.</_>
        <_>
          20 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 6 5 -1.</_>
        <_>
          4 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 2 2 -1.</_>
        <_>
          11 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 6 3 -1.</_>
        <_>
          8 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 10 5 -1.</_>
        <_>
          15 10 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 14 9 -1.</_>
        <_>
          13 5 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 17 4 -1.</_>
        <_>
          6 4 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 20 10 -1.</_>
        <_>
          3 5 20 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 7 3 -1.</_>
        <_>
          12 13 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 6 2 -1.</_>
        <_>
          10 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 11 6 -1.</_>
        <_>
          8 19 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 8 8 -1.</_>
        <_>
          18 6 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 15 -1.</_>
        <_>
          12 4 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 17 6 -1.</_>
        <_>
          3 17 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 11 8 -1.</_>
        <_>
          1 20 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 2 6 -1.</_>
        <_>
          0 20 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 4 -1.</_>
        <_>
          16 7 2 2 2.</_>
        <_>
          18 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 1 -1.</_>
        <_>
          3 0 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 1 8 -1.</_>
        <_>
          0 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 1 8 -1.</_>
        <_>
          0 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 2 -1.</_>
        <_>
          8 10 2 1 2.</_>
        <_>
          10 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 21 3 2 -1.</_>
        <_>
          17 21 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 3 -1.</_>
        <_>
          6 11 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 9 7 -1.</_>
        <_>
          5 7 3 7 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
