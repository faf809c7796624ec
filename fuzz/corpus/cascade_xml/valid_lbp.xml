<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType><minHitRate>9.95e-01</minHitRate><maxFalseAlarm>5.0e-01</maxFalseAlarm>
    <weightTrimRate>9.5e-01</weightTrimRate><maxDepth>1</maxDepth><maxWeakCount>2</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>256</maxCatCount><featSize>1</featSize></featureParams>
  <stageNum>1</stageNum>
  <stages>
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>-0.75</stageThreshold>
      <weakClassifiers>
        <_><internalNodes>0 -1 0 -67130709 -21569 -1426120013 -1275125205 -21585 -16385 587145899 -24005</internalNodes><leafValues>-0.65 0.88</leafValues></_></weakClassifiers></_>
  </stages>
  <features>
    <_><rect>0 0 3 5</rect></_>
  </features>
</cascade>
</opencv_storage>
