<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType><minHitRate>9.95e-01</minHitRate><maxFalseAlarm>5.0e-01</maxFalseAlarm>
    <weightTrimRate>9.5e-01</weightTrimRate><maxDepth>1</maxDepth><maxWeakCount>2</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount><featSize>1</featSize><mode>BASIC</mode></featureParams>
  <stageNum>1</stageNum>
  <stages>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-1.25</stageThreshold>
      <weakClassifiers>
        <_><internalNodes>0 -1 0 1.5e-02</internalNodes><leafValues>-0.8 0.7</leafValues></_>
        <_><internalNodes>0 -1 7 -3.0e-03</internalNodes><leafValues>0.6 -0.9</leafValues></_></weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>6 4 12 9 -1.</_><_>6 7 12 3 3.</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 2 4 8 -1.</_><_>4 2 2 8 2.</_></rects><tilted>1</tilted></_>
  </features>
</cascade>
</opencv_storage>
