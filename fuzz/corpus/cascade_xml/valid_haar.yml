%YAML:1.0
---
cascade:
   stageType: BOOST
   featureType: HAAR
   height: 24
   width: 24
   featureParams: { maxCatCount: 0, featSize: 1, mode: CORE }
   stages:
      - { maxWeakCount: 1, stageThreshold: -1.0, weakClassifiers: [ { internalNodes: [ 0, -1, 0, 1.5e-02 ], leafValues: [ -0.8, 0.7 ] } ] }
   features:
      - { rects: [ [ 6, 4, 12, 9, -1. ], [ 6, 7, 12, 3, 3. ] ], tilted: 0 }
