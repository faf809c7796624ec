%YAML:1.0
---
format: horopter-jet-model
version: 1
layout:
   width: 40
   height: 30
   reference_width: 160
   grid_step: 6
   grid_offset_x: 3
   grid_offset_y: 3
   frequencies: 5
   orientations: 8
   sigma: 6.2831853071795862e+00
   frequency_set: wiskott
   high_frequency: drop
   description: "window 40x30 reference_width 160 grid 6 offset 3,3 ellipse inscribed points 27 sigma 6.2831853071795862 set wiskott high drop kernels 3:0:2.2214414690791831 3:1:2.2214414690791831 3:2:2.2214414690791831 3:3:2.2214414690791831 3:4:2.2214414690791831 3:5:2.2214414690791831 3:6:2.2214414690791831 3:7:2.2214414690791831 4:0:1.5707963267948966 4:1:1.5707963267948966 4:2:1.5707963267948966 4:3:1.5707963267948966 4:4:1.5707963267948966 4:5:1.5707963267948966 4:6:1.5707963267948966 4:7:1.5707963267948966"
classes:
   - a
   - b
classifier: svm
rho: 4.
c: 10.
svm:
   format: 3
   svmType: C_SVC
   kernel:
      type: RBF
      gamma: 7.4074074074074070e-02
   C: 10.
   term_criteria: { epsilon:9.9999999999999995e-07, iterations:100000 }
   var_count: 432
   class_count: 2
   class_labels: !!opencv-matrix
      rows: 2
      cols: 1
      dt: i
      data: !!binary |
         MWkgICAgICAgICAgICAgICAgICAgICAgAAAAAAEAAAA=
   sv_total: 4
   support_vectors:
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0P94PKFeBzvj7oM6F1a6PRPOEj8FVro9
         sfCDOvJdBztp7m8+Do9XPRxKzDz/+iI+Hng8PwP7Ij78Scw8C49XPXgunTicGi43
         9IIeOT9dnj3RTRU/KV2ePbd/HjmpoCw310jDPIFKmjuTzyU72agQPkmCRz/QqBA+
         l88lO7xKmjsvGbE9TFxBPHJOqztVmAw92BAMP1qYDD2OTqs7V1xBPOyC4j4Q3Ms9
         JOdAPfebuT2UgSw/9Ju5PSbnQD0Q3Ms9TOEzPwE0xz0IHkA9a1egPVDhyj1vV6A9
         CB5APQE0xz11Zx0/RfMOPg/7jT3b1989KlDQPdvX3z0P+409RPMOPkN8GT9E0w89
         Zjx9OUHFADpiHRI7FskAOmk9fTlD0w89KrdLP2iAKz09cbM7NoJDPILB/zxMgkM8
         73CzO2CAKz18Wmw9ldxZO7BkwzfrTvw6ihxKPBxX/DooscM31NlZO9QfeT+Udk89
         A0LPO31HMD3gP04+60cwPRFAzztcdk89J5+aOkFzkThtcWQ3luLdO1OsVD0xzt07
         T3tuN3cJkjhjytE+KaOZPNQJLjuM4iE+deRhP+vhIT5vDi476KKZPBW6Mj4tbCU8
         n8CHOMRqyjmlB807rmDKOfe7hzgnbCU8pQ16P0OaUD09EtA7aHFVPP61yD0wcVU8
         jBLQOz+aUD2wVjg/8A0tPRxxmjkdauo56MYWOsFu6jn0cJo57Q0tPa9yMD8piRQ9
         r4KbO5CxAjzdHfY7mLECPLeCmzspiRQ9T8X9Pn+j7Tyr7Uw5VZ2cOWHChzqfnpw5
         6u5MOX+j7TzSbl0/L9I4PaoRvjssqyg8O101PDqrKDyTEb47NNI4Pc+3GD8Nag49
         kGQlOLPlQjQE3Y41NgMtNDxcJTgQag493FhMP9v2Qj0EVMU4Zw2DOanSXDoQDYM5
         NWfFON72Qj2cqm89JdFbO729fTaiTgE1rBnDNrmTjDWt+Xo27dZbO3mrfj9KWXA9
         OtTnOMzVcDpkfLU709xwOnpT6DhaWXA9Bso6O7CMKzl6YLs2F7OfNuO+cDjJqkA2
         rY3hNluCLDkb334/mYZTPfPO5TgzdQM8mDdsPV1sAzyJ5OQ4w4pTPQEYMj4cCiQ8
         iVoyNyIuHjQAAEg2e7A+NMamMjdICiQ8LDJ7P/x8bT0DI+U4eUSPOciNLTtnTY85
         Bh/lOBB9bT3tkzc/yIErPanGSTjGwxg0CqKUNPDxLjRBw0k4yYErPXkmMT85ASk9
         jzKrOPNdLzlos1Q5AV8vOXkzqzg5ASk9WCH8PgD26jwgjgU4l4LXM6aVCDW7V8oz
         o4sFOAT26jzdyl0/+MtRPfzD0DjPy2E5eVycObnIYTn8x9A49ctRPbZg1D5Qr9U8
         2+UXOKSvTzQBzN817LzwNLV9Fzh2r9U8aQVoP5qZTz14Ptg4sBTcOZ3/5zoFDdw5
         LWfYOIC