%YAML:1.0
---
format: horopter-jet-model
version: 1
layout:
   width: 40
   height: 30
   reference_width: 160
   grid_step: 6
   frequency_setgrid_offset_x: 3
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
         LWfYOICZTz1IABo/af8PPbpEMTrmz886+yjrOyzRzzrtRTE6Zv8PPfzxSj8AJhs9
         RGckPJzBrzzuYmU9lMGvPGRnJDz7JRs9rfRiPRm9UDsF9YM4JdvCO4+lGz2b1cI7
         NsqDOEG9UDs+g20/o5wzPTO4NTwvqJc9CQixPg+olz0YuTU8f5wzPWqxNzpMyCw4
         FLzHN46dUzxuSMo94Z5TPLE1zzeu0Sw4AQl3PqpJJDymcTw7OQMsPlh5bz9IAyw+
         V288O2hHJDyIBjI+KWskPBWSPDmrJ6I6i8ijPGcqojoygTw5ImskPKFMdz+JVzs9
         nj89POV7vjyttTI+Q3y+PKk/PTxwVzs9OPY4P/RDLT1wPVg6Wie9Ok6r8jq6J706
         2j1YOvJDLT3SyC8/EmAGPRN7DjyN+2o81r5cPJn7ajwVew48EWAGPTgc/z7gYO48
         47wPOk46fTqK5Vo7bzp9Ohu+DzreYO48dgRdP4SEJz0neS480OqXPLb5ojzN67cPMke6T7hvtw8
         9D04OH3GvjOMyvQ3s2ieOKJh8DdmtUg9HQZjP2a1SD3zDPA36WaeOCF6ijJfnLYz
         Bkc4OOC83DyvHOk+37zcPAlCODgq+60zYtiUNY4sRDaYgjo42IxIPfAGYz/UjEg9
         cWk6OCGpQjblaew2dcu4Ni8zOzg/4dw8w0PpPj3h3Dz2LDs49UK5NrS44jkZsZM6
         QaUGOm19ST0N+2I/bH1JPeGiBjpFsZM6
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgODn7OtsCBTrtAX45WOwPPbGFGT9c7A89
         x/19OTYFBToYC9E8GsBHPN84tDuDoCs9jLxLP4igKz14OLQ7IsBHPF1YCzSCXroz
         INMlOFl6Dj0JuBg/YnoOPZvuJThpNQ80jPVWORObyjiKBB44SKJCPURZTD9IokI9
         7NIdOAGWyjgrvH8zZwukM5PoJThgeQ498rYYP215Dj312iU4RL8VNCH2ATd2BHo2
         zSp1OEp7Qj1hWkw/RXtCPXkedTh1gHg2gJrhN4IN7jaUiyg4DYwOPVjLGD8JjA49
         hp8oOJVv7TZ/Ekc7KN+8OnEFMTr0XUM9v0hMP/hdQz1/AjE6DN68Ooo+Nz0C24g+
         o0QjO7PDqDve4Bw9hcCoOyZEIzsJ24g+B1d2PGnxAD+mF409s0YNPiDXCz+0Rg0+
         iBeNPWfxAD8DWdw5AOghO4Tz0zeERG07lRaCPahCbTunatM3xeYhO1h/6zq6rnM9
         yRb6O/iQbT2Cr30/xpBtPZYU+jtxrnM9FIT5M6y7MDUrz4U2HdNqOzBegT3g02o7
         qimUNrYVDjWNjHU3zRL3OVnsWji2qoY9tl9+P6mqhj3fu1o4kxn3Ob26ujSjN6Y0
         6l2QNkHNajtuXYE9btpqO0TvijZD3gw1y2UeNY9klzdM0Kk4Co+GPTBgfj8Bj4Y9
         2G+pOPptmDfj3bI25t4POO2tijaH/Go73HaBPY77ajtuIZI2d0gQOHj/XzkRY+Y7
         U6B1Oh00hz3tWX4/YjSHPXeJdTqqZOY7o2cUPP/tWz3BRvs5l65AOxGTdz1erkA7
         RVH7OVruWz0ZDQU8V5mKPl3NEz3qSZc9T0ZpP8RJlz0uzRM9W5mKPtDNAj8GHyA9
         JJ/OO2sJaTy9cNU9tglpPHufzjv6HiA9GQMdP2u+9j2HlWg9I/P1Pf9uCD8r8/U9
         gJVoPW6+9j3OQ587RdC/OWYniDhP1SU81SszPlzVJTzQJIg4TLW/ORbxlz0mB2w8
         vKrQO/NWUT2xjno/DFdRPVyq0DvyBmw8F5mUNPZJITT7czE3phckPPUmMj5+FyQ8
         nu4yN5C1YDOKMBw6bj7vOPSqNjhaS209GTJ7P1VLbT0mHDc4SVDvOIYJEzS3nf8z
         GNsyN8cVJDwJJTI+GRYkPK57MzdEqxg0Asu8N6LOkzaD1Y046xptPY4yez/eGm09
         CLmNOKNlljYGqY84v9CpNgALNTfiNCQ8h0cyPkE1JDxPyzQ3X9+sNtyoEDz5Hd86
         R+VMOpo9bj0HLHs/qT1uPVTlTDpJH986NKLYPWOMAzxuoKI61AAIPCDQk4yLbAg8
         R56iOs+MAzwfbK0+xpaHPS4e+TzLpYY9+7NoP7+lhj0pHvk8t5aHPZLKOj84mGU9
         6DQYPGYrkDzzCzI9cyuQPM80GDxEmGU9yFgXPyUH7j0JJmQ9k/7MPfYHcj6U/sw9
         CiZkPSoH7j13KbU9kQCePbhEQD07Pcc9Eh80Pzk9xz25REA9kwCePRYxtD28cdw9
         OBmNPVaNED5DJR4/Vo0QPjYZjT26cdw9Mz4GOvxP5jksHJo5iZMsPeUKOD+Ckyw9
         qBuaOQ5S5jkbP9Q76lUAPGgVmjsgwhU9jcEwPyXCFT1IFZo77FUAPDFRLjOnRcwz
         mWdJOKUEKz1DRDc/oQQrPRVmSTio9Kgzs35aOLFNgji2KAc46QEqPet3MT/oASo9
         +D0HOEpPgjhrxyQzgG+1M0R1STi3Ays9RkM3P78DKz2vhUk4TfafMwbcAzY7wyA2
         h81ROCngKT0yeTE/JuApPdrWUThX2yA2+R/zNnyGzjbKjUw4pRQrPepVNz+lFCs9
         zI5MOAz8zTYZTko6gOhyOmx5Fzq0oCo9O2QxP7mgKj3xehc66OdyOqRzQDyzhiY8
         TyLCO4MrFT1+azo/hysVPSoiwjuXhiY8PlL/PPNmGz2k4ME82gpLPUUELT/VCks9
         r+DBPPFmGz2FNEo6xOKhOa9aWjmYe9A8xHAOP5Z70DwuXVo53OShOYDR+TuAYig8
         dMqROzfsQD2px1M/POxAPWTKkTuKYig8lWQ4M4ElZTN1bA44pDPOPPiQDT+oM848
         fVkOOJBVnDNUWIA4y5+qOCZm/zfllVo9IDlUP+WVWj0MeP83fKOqOLLFNDPeX04z
         p2oOOB0yzjzmjw0/JTLOPABvDjiRJ5QzyM0bNj3yUTbAKkY4B2paPTI6VD8Ealo9
         FzxGOL2PUTarhDU3DIiQNkKjEDhUT848YKQNP2ZPzjx0pRA4HRaRNqKxbTpBEp86
         /BEPOgFrWz07KlQ/BmtbPbATDzpXEp86
   decision_functions:
      -
         sv_count: 4
         rho: 7.1856728348635261e-03
         alpha: !!binary |
          ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ  ZCAgICAgICAgICAgICAgICAgICAgICAgPd4fs9Uw6z+R5/87JFrSP/hoGGFbK+m/
            G9IO4Bhl1r8=
         index: !!binary |
            aSAgICAgICAgICAgICAgICAgICAgICAgAAAAAAEAAAACAAAAAwAAAA==
