%YAML:1.0
---
tag: pilsim_gesture_detector
feature_version: 1
feature_size: 304
classes:
   - pointing
   - give_me
   - grasp
   - release
   - thumb_up
   - thumb_down
classifier:
   format: 3
   is_classifier: 1
   var_all: 305
   var_count: 304
   ord_var_count: 304
   cat_var_count: 1
   training_params:
      use_surrogates: 0
      max_categories: 6
      regression_accuracy: 0.
      max_depth: 14
      min_sample_count: 2
      cross_validation_folds: 0
      nactive_vars: 0
   global_var_idx: 1
   var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
       17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32,
       33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
       49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64,
       65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80,
       81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96,
       97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110,
       111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123,
       124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136,
       137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149,
       150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161, 162,
       163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175,
       176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188,
       189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201,
       202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214,
       215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227,
       228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240,
       241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253,
       254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266,
       267, 268, 269, 270, 271, 272, 273, 274, 275, 276, 277, 278, 279,
       280, 281, 282, 283, 284, 285, 286, 287, 288, 289, 290, 291, 292,
       293, 294, 295, 296, 297, 298, 299, 300, 301, 302, 303 ]
   var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 ]
   cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
   class_labels: [ 0, 1, 2, 3, 4, 5 ]
   missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0. ]
   oob_error: 0.
   ntrees: 60
   trees:
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:289, quality:4.0059204101562500e+02,
                      le:5.9031766653060913e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:295, quality:4.0383642578125000e+02,
                      le:2.1355313062667847e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:300, quality:3.6012109375000000e+02,
                      le:7.4685966968536377e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:41, quality:3.8081686401367188e+02,
                      le:3.7951514124870300e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:298, quality:217., le:9.9692368507385254e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:211, quality:1.9010000610351562e+02,
                      le:-6.2218584120273590e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:67, quality:20., le:2.2893128395080566e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:184., le:1.9049184322357178e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:3.6453982543945312e+02,
                      le:3.0457221437245607e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:43, quality:226., le:1.9756098091602325e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:295, quality:3.9543023681640625e+02,
                      le:2.5125211477279663e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:4.1377960205078125e+02,
                      le:2.0536024570465088e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.0760098266601562e+02,
                      le:1.6545830965042114e+00 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:293, quality:3.4032128906250000e+02,
                      le:3.5975521802902222e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:291, quality:2.1916647338867188e+02,
                      le:9.1860687732696533e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:100, quality:26., le:1.5992629528045654e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:295, quality:201., le:-4.8995143175125122e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:78, quality:174., le:3.3938293457031250e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:78, quality:381., le:2.4863765239715576e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:41, quality:3.4695080566406250e+02,
                      le:2.0410059019923210e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:186, quality:3.1611718750000000e+02,
                      le:6.8285642191767693e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:211, quality:3.5807736206054688e+02,
                      le:4.6589247882366180e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:299, quality:1.7966667175292969e+02,
                      le:5.6044685840606689e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:299, quality:3., le:6.8708813190460205e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:271, quality:1.3901428222656250e+02,
                      le:3.1916567683219910e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:55, quality:140., le:2.2810454368591309e+00 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:92, quality:3.6839477539062500e+02,
                      le:2.4265855550765991e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:78, quality:3.5096142578125000e+02,
                      le:2.1548478603363037e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:299, quality:2.1973529052734375e+02,
                      le:5.5130386352539062e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:272., le:1.1590505391359329e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:301, quality:4.0458895874023438e+02,
                      le:1.1657238006591797e+00 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:3.9948553466796875e+02,
                      le:2.0208730697631836e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:301, quality:3.4275317382812500e+02,
                      le:6.9750523567199707e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:206, quality:3.1272171020507812e+02,
                      le:-2.1922843530774117e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:233, quality:3.9010385131835938e+02,
                      le:1.6111788153648376e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:222, quality:2.3008108520507812e+02,
                      le:-3.6116230487823486e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:90, quality:188., le:2.3810057640075684e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:303, quality:257., le:8.1591302156448364e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:3.9353649902343750e+02,
                      le:1.5520933866500854e+00 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:246, quality:3.8010659790039062e+02,
                      le:6.5103775262832642e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:51, quality:3.5259274291992188e+02,
                      le:2.7994883060455322e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:289, quality:1.8453334045410156e+02,
                      le:5.8865594863891602e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:234, quality:15., le:1.6584877669811249e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:207, quality:206., le:-6.8478740751743317e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:207, quality:3.8736779785156250e+02,
                      le:-1.4772586524486542e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:196, quality:188., le:5.6638121604919434e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:4.0906304931640625e+02,
                      le:3.3189918994903564e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:294, quality:2.1803619384765625e+02,
                      le:6.0893625020980835e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:2.1713558959960938e+02,
                      le:-1.5817300975322723e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:289, quality:59., le:4.3377518653869629e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:296, quality:3.9470437622070312e+02,
                      le:2.6679301261901855e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:79, quality:4.0810620117187500e+02,
                      le:2.8204336166381836e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:78, quality:3.7928427124023438e+02,
                      le:2.1440238952636719e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:3.8265917968750000e+02,
                      le:5.5130386352539062e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:209., le:2.1325435638427734e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:78, quality:3.7548513793945312e+02,
                      le:3.1252083778381348e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:297, quality:2.0001020812988281e+02,
                      le:7.1718680858612061e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:300, quality:196., le:6.6356217861175537e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:303, quality:223., le:8.8551449775695801e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:54, quality:4.0746624755859375e+02,
                      le:1.6545830965042114e+00 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:209, quality:427., le:2.9934957623481750e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:91, quality:3.9241320800781250e+02,
                      le:1.7506494522094727e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:88, quality:2.9978247070312500e+02,
                      le:1.1386275291442871e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:300, quality:2.9178262329101562e+02,
                      le:8.0821883678436279e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:293, quality:207., le:1.2654647231101990e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:235, quality:1.9266871643066406e+02,
                      le:4.8833319544792175e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:7.2666664123535156e+01,
                      le:3.2736239433288574e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:296, quality:21., le:-5.3794123232364655e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:42, quality:175., le:1.3767867088317871e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:187, quality:207., le:1.5978068113327026e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:55, quality:3.6390527343750000e+02,
                      le:1.5220377445220947e+00 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:295, quality:3.8024169921875000e+02,
                      le:2.5547844171524048e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:41, quality:3.5935995483398438e+02,
                      le:3.9634081721305847e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:80, quality:3.3933605957031250e+02,
                      le:1.0106681287288666e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:2.3367442321777344e+02,
                      le:3.0919857025146484e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:207, quality:43., le:-1.5713042020797729e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:126, quality:1.9511999511718750e+02,
                      le:8.6872585117816925e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:295, quality:1.9604040527343750e+02,
                      le:-4.6136689186096191e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:244, quality:198., le:3.9012578129768372e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:75, quality:396., le:3.4115139394998550e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:233, quality:189., le:-7.6621401309967041e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:297, quality:4.0367501831054688e+02,
                      le:5.9184646606445312e-01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:63, quality:4.0119750976562500e+02,
                      le:4.8246434330940247e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:98, quality:2.4554411315917969e+02,
                      le:3.8297872990369797e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:76, quality:3.5455694580078125e+02,
                      le:1.6695866584777832e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:286., le:5.6216281652450562e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:114, quality:2.3887719726562500e+02,
                      le:4.9292560666799545e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:235, quality:228., le:3.5756778717041016e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:289, quality:397., le:5.6440913677215576e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:103, quality:3.8043811035156250e+02,
                      le:2.3009368777275085e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:79, quality:3.8697482299804688e+02,
                      le:2.4667825698852539e+00 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:208, quality:3.6782546997070312e+02,
                      le:5.5704466998577118e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:89, quality:2.1108531188964844e+02,
                      le:2.2692728042602539e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:42, quality:211., le:5.6668412685394287e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:55, quality:3.3309573364257812e+02,
                      le:1.4890439510345459e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:76, quality:188., le:1.8955552577972412e+00 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:3.8064517211914062e+02,
                      le:1.6348190307617188e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:233, quality:248., le:4.0230613201856613e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:301, quality:4.1105978393554688e+02,
                      le:1.1657165288925171e+00 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:77, quality:3.6993032836914062e+02,
                      le:3.1800165176391602e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:220, quality:3.2127090454101562e+02,
                      le:-1.7877431213855743e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:186, quality:2.1547572326660156e+02,
                      le:5.2173995971679688e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:198, quality:206., le:7.2317051887512207e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:207, quality:1.8901205444335938e+02,
                      le:-2.4035791866481304e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:166., le:1.2581154108047485e+00 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:197, quality:3.5301040649414062e+02,
                      le:-2.2911494597792625e-03 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:209, quality:3.3018411254882812e+02,
                      le:2.7634125947952271e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:291, quality:2.0304338073730469e+02,
                      le:9.7280108928680420e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:234, quality:2.1153334045410156e+02,
                      le:2.3409929871559143e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:199, quality:15., le:-2.5498020648956299e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:303, quality:20., le:1.5735735893249512e+00 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:63, quality:4.0127490234375000e+02,
                      le:1.8585762381553650e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:199, quality:3.2126986694335938e+02,
                      le:-9.2981755733489990e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:42, quality:150., le:1.6908334493637085e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:233, quality:3.4758767700195312e+02,
                      le:1.5244859457015991e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:2.1500961303710938e+02,
                      le:3.0062303543090820e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:210, quality:208., le:-2.5289058685302734e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:295, quality:2.3552459716796875e+02,
                      le:9.4562701880931854e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:64, quality:61., le:1.4988586902618408e+00 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:79, quality:3.9442749023437500e+02,
                      le:1.5313479900360107e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:299, quality:393., le:4.9223062396049500e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:3.8568957519531250e+02,
                      le:5.5504990741610527e-03 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:3.1444128417968750e+02,
                      le:-1.8731904029846191e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:90, quality:330., le:2.5635023117065430e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:246, quality:1.9640589904785156e+02,
                      le:-6.0042455792427063e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:91, quality:49., le:2.1787383556365967e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:89, quality:2.0997979736328125e+02,
                      le:2.3622329235076904e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:91, quality:54., le:1.9263827800750732e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:222, quality:198., le:-2.2206772863864899e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:296, quality:3.8003158569335938e+02,
                      le:1.1064167320728302e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:246, quality:2.5606826782226562e+02,
                      le:7.2587467730045319e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:78, quality:293., le:2.5524411201477051e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:77, quality:4.0814163208007812e+02,
                      le:1.8063553571701050e+00 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:64, quality:2.1600926208496094e+02,
                      le:6.4064723253250122e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:28, quality:216., le:7.9769557341933250e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:303, quality:4.0156015014648438e+02,
                      le:8.1591302156448364e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:289, quality:3.3625189208984375e+02,
                      le:4.4592231512069702e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:244, quality:2.6756439208984375e+02,
                      le:7.2011888027191162e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:124, quality:1.3631715393066406e+02,
                      le:1.4876033179461956e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:77, quality:2.2349674987792969e+02,
                      le:3.2208604812622070e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:42, quality:75., le:1.9781429767608643e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:196, quality:2.3203703308105469e+02,
                      le:5.5479343980550766e-02 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:67, quality:54., le:2.3453302383422852e+00 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:197, quality:138., le:6.0063451528549194e-03 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:78, quality:3.0570550537109375e+02,
                      le:2.1548478603363037e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:88, quality:206., le:4.9116969108581543e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:271, quality:1.0380412292480469e+02,
                      le:4.9545392394065857e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:89, quality:9.3086959838867188e+01,
                      le:2.5845866203308105e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:299, quality:92., le:6.1533451080322266e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:299, quality:4.1931423950195312e+02,
                      le:9.1461384296417236e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:4.0115344238281250e+02,
                      le:2.0723555088043213e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:288, quality:3.9597222900390625e+02,
                      le:5.9941089153289795e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:90, quality:215., le:3.0656669139862061e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:289, quality:3.6888949584960938e+02,
                      le:5.5973792076110840e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:222, quality:2.7485183715820312e+02,
                      le:-8.3011656999588013e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:293, quality:243., le:1.9555045664310455e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:209, quality:3.6521749877929688e+02,
                      le:5.0500866025686264e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:90, quality:3.6983474731445312e+02,
                      le:2.7887375354766846e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:301, quality:3.8575756835937500e+02,
                      le:6.7414575815200806e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:233, quality:202., le:2.4250075221061707e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:66, quality:2.0858143615722656e+02,
                      le:1.8316247463226318e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:102, quality:14., le:6.6516625881195068e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:67, quality:1.9804347229003906e+02,
                      le:1.3827998638153076e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:247, quality:46., le:9.4427764415740967e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:197, quality:3.3612048339843750e+02,
                      le:1.0915710777044296e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:41, quality:1.6090908813476562e+02,
                      le:2.4492718279361725e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:299, quality:11., le:5.6215351819992065e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:293, quality:3.5464346313476562e+02,
                      le:4.9569770693778992e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:41, quality:2.1697674560546875e+02,
                      le:1.1142857372760773e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:43., le:1.6664500236511230e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:301, quality:4.1472024536132812e+02,
                      le:1.1657165288925171e+00 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:67, quality:3.5927041625976562e+02,
                      le:1.0864498615264893e+00 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:67, quality:3.4962811279296875e+02,
                      le:2.6554512977600098e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:3.9616857910156250e+02,
                      le:2.0246229171752930e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:300, quality:3.5549163818359375e+02,
                      le:6.9060099124908447e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:88, quality:1.8692016601562500e+02,
                      le:1.4836575984954834e+00 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:204., le:1.6698541641235352e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:208, quality:21., le:3.0956947803497314e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:245, quality:2.0168420410156250e+02,
                      le:3.4821251034736633e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:245, quality:19., le:8.2731974124908447e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:63, quality:174., le:5.0828731060028076e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:89, quality:3.9394644165039062e+02,
                      le:2.6128115653991699e+00 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:299, quality:3.9671136474609375e+02,
                      le:9.1941750049591064e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:210, quality:3.5897933959960938e+02,
                      le:4.9595552682876587e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:208, quality:3.1335238647460938e+02,
                      le:-2.3031152784824371e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:127, quality:2.1963681030273438e+02,
                      le:2.3166023194789886e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:201., le:1.9774277210235596e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:55, quality:156., le:1.4336168766021729e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:300, quality:5., le:6.4028573036193848e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:195., le:2.1401741504669189e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:90, quality:3.7713595581054688e+02,
                      le:2.8132934570312500e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:294, quality:1.9776470947265625e+02,
                      le:7.9573154449462891e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:199, quality:17., le:9.8395991325378418e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:199, quality:2.0303030395507812e+02,
                      le:3.8210488855838776e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:232, quality:66., le:1.2091843038797379e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:300, quality:3.8933276367187500e+02,
                      le:4.7173750400543213e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:64, quality:202., le:1.7196769714355469e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:80, quality:3.8101550292968750e+02,
                      le:4.4036972522735596e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:289, quality:3.4125534057617188e+02,
                      le:4.5154032111167908e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:232, quality:2.5782666015625000e+02,
                      le:-8.2676351070404053e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:77., le:-2.1549671888351440e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:67, quality:3.7933480834960938e+02,
                      le:1.4619400501251221e+00 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:198, quality:1.9966233825683594e+02,
                      le:2.0256028510630131e-03 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:40, quality:198., le:5.0923377275466919e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:232, quality:14., le:4.6175852417945862e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:297, quality:2.0703959655761719e+02,
                      le:7.9384672641754150e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:207, quality:202., le:-3.0655745416879654e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:299, quality:2.8051132202148438e+02,
                      le:6.5139627456665039e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:76, quality:1.9650000000000000e+02,
                      le:8.0416995286941528e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:246, quality:4., le:5.8234059810638428e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:220, quality:9.4183670043945312e+01,
                      le:-2.0148661732673645e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:300, quality:98., le:7.3752450942993164e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:223, quality:1.9604145812988281e+02,
                      le:-2.5847348570823669e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:293, quality:193., le:7.2921943664550781e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:80, quality:3.9953948974609375e+02,
                      le:1.3589224219322205e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:220, quality:3.7850469970703125e+02,
                      le:-2.0171675086021423e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:290, quality:2.1500981140136719e+02,
                      le:3.7303698062896729e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:186, quality:204., le:5.9130328893661499e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:295, quality:3.8063610839843750e+02,
                      le:1.7599225044250488e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:55, quality:2.9659133911132812e+02,
                      le:1.3313379287719727e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:303, quality:2.2627722167968750e+02,
                      le:1.6483817100524902e+00 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:303, quality:1.9804040527343750e+02,
                      le:1.1549707651138306e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:295, quality:198., le:-3.5923689603805542e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:132., le:3.3434538841247559e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:197, quality:3.4889599609375000e+02,
                      le:8.3969497680664062e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:162, quality:1.9342253112792969e+02,
                      le:4.8163225874304771e-03 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:67, quality:1.3486486816406250e+02,
                      le:1.2990052700042725e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:208, quality:37., le:-4.9999088048934937e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:79, quality:4.0187646484375000e+02,
                      le:2.0861525535583496e+00 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:89, quality:3.9495831298828125e+02,
                      le:2.5157561302185059e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:63, quality:376., le:2.1866384148597717e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:90, quality:4.0315643310546875e+02,
                      le:2.7887375354766846e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:219., le:5.9740602970123291e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:65, quality:194., le:4.4276061058044434e+00 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:212, quality:3.8621377563476562e+02,
                      le:2.0844575762748718e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:111, quality:205., le:3.6875799298286438e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:292, quality:2.0401020812988281e+02,
                      le:2.6719534397125244e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:79, quality:196., le:2.5442447662353516e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:74, quality:3.5017642211914062e+02,
                      le:1.0606953874230385e-02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:29, quality:3.7026992797851562e+02,
                      le:2.7127820998430252e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:3.6599139404296875e+02,
                      le:2.0436093807220459e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:31, quality:208., le:2.4523161351680756e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:234, quality:3.0206613159179688e+02,
                      le:6.9731697440147400e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:297, quality:2.2102127075195312e+02,
                      le:8.5900890827178955e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:63, quality:94., le:8.6716961860656738e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:301, quality:3.3620980834960938e+02,
                      le:6.9160866737365723e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:208, quality:1.9060000610351562e+02,
                      le:1.2957648932933807e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:199, quality:5., le:-1.8473856151103973e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:244, quality:1.5366667175292969e+02,
                      le:3.2042077183723450e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:91, quality:3., le:1.2662506103515625e+00 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:113, quality:219., le:5.7667315006256104e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:89, quality:4.0272375488281250e+02,
                      le:2.6131744384765625e+00 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:212, quality:3.8426391601562500e+02,
                      le:2.5856071710586548e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:63, quality:3.8426550292968750e+02,
                      le:1.4137396216392517e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:296, quality:1.9219999694824219e+02,
                      le:1.4327213168144226e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:186, quality:10., le:-1.5496687032282352e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:298, quality:384., le:9.5813059806823730e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:198., le:1.8114708662033081e+00 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:232, quality:2.6670269775390625e+02,
                      le:3.5383793711662292e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:76, quality:3.2714633178710938e+02,
                      le:1.5326890945434570e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:123., le:4.2610171437263489e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:3.9044784545898438e+02,
                      le:1.8833409994840622e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:51, quality:3.8579718017578125e+02,
                      le:7.7319587580859661e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:78, quality:3.8373117065429688e+02,
                      le:3.2185711860656738e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:89, quality:1.9367106628417969e+02,
                      le:2.6419115066528320e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:63, quality:1.9566667175292969e+02,
                      le:1.0092179775238037e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:299, quality:3., le:4.2421352863311768e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:199, quality:5., le:2.4385255575180054e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:100, quality:2.7662820434570312e+02,
                      le:5.2391178905963898e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:235, quality:2.7409417724609375e+02,
                      le:3.5642969608306885e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:298, quality:93., le:9.6972680091857910e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:294, quality:1.9533332824707031e+02,
                      le:8.3418744802474976e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:99, quality:6., le:9.0161001682281494e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:78, quality:1.1904081726074219e+02,
                      le:3.6514558792114258e+00 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:235, quality:49., le:6.0133904218673706e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:3.1969097900390625e+02,
                      le:4.6106558293104172e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:39, quality:2.2708955383300781e+02,
                      le:2.4050381779670715e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:295, quality:201., le:-4.2734342813491821e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:2.0433332824707031e+02,
                      le:2.2291021421551704e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:213, quality:6., le:-9.1515496373176575e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:42, quality:4.0910009765625000e+02,
                      le:1.3505475521087646e+00 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:288, quality:4.0840567016601562e+02,
                      le:6.1064684391021729e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:81, quality:3.8519381713867188e+02,
                      le:5.6562725454568863e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:78, quality:3.9194149780273438e+02,
                      le:2.1283960342407227e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:299, quality:3.6811822509765625e+02,
                      le:5.0531911849975586e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:91, quality:1.9903979492187500e+02,
                      le:1.9634102582931519e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:209, quality:199., le:-2.6736307144165039e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:209, quality:4., le:-2.9047524929046631e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:80, quality:4.0254632568359375e+02,
                      le:1.3589224219322205e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:3.8901153564453125e+02,
                      le:3.2312588691711426e+00 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:298, quality:3.7554443359375000e+02,
                      le:1.0043178796768188e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:90, quality:1.6755555725097656e+02,
                      le:3.0784931182861328e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:223, quality:63., le:8.7228715419769287e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:3.9909045410156250e+02,
                      le:6.0125887393951416e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:42, quality:199., le:8.8066059350967407e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:51, quality:4.0401052856445312e+02,
                      le:2.6200819015502930e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:65, quality:190., le:9.6204954385757446e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:4.0591357421875000e+02,
                      le:2.0208730697631836e+00 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:301, quality:421., le:1.0482383966445923e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:223, quality:3.6761715698242188e+02,
                      le:-2.1527071297168732e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:3.1078976440429688e+02,
                      le:-1.9393357634544373e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:295, quality:3.0606298828125000e+02,
                      le:1.1912502348423004e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:301, quality:127., le:6.4807784557342529e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:78, quality:2.6212759399414062e+02,
                      le:3.0957593917846680e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:211, quality:84., le:4.4439208507537842e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:290, quality:2.0035821533203125e+02,
                      le:1.2475734949111938e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:295, quality:201., le:2.0511072874069214e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:92, quality:4.1564334106445312e+02,
                      le:2.8917655348777771e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:3.8124200439453125e+02,
                      le:2.2521133422851562e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:299, quality:194., le:4.0597841143608093e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:3.8221618652343750e+02,
                      le:5.3733944892883301e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:303, quality:3.9201068115234375e+02,
                      le:1.1053735017776489e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:303, quality:187., le:8.5537350177764893e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:89, quality:3.7136734008789062e+02,
                      le:2.6134462356567383e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:63, quality:196., le:5.5000263452529907e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:41, quality:229., le:4.8926338553428650e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:4.0612072753906250e+02,
                      le:4.8004847019910812e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:3.9348388671875000e+02,
                      le:4.8062801361083984e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:298, quality:3.9095962524414062e+02,
                      le:9.4138860702514648e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:77, quality:2.0114692687988281e+02,
                      le:3.7026300430297852e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:76, quality:48., le:1.6374108791351318e+00 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:171., le:1.9143521785736084e+00 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:3.1599108886718750e+02,
                      le:2.9218225479125977e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:233, quality:1.6579389953613281e+02,
                      le:3.3139020204544067e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:298, quality:1.1105084991455078e+02,
                      le:1.0203101634979248e+00 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:1.1616666412353516e+02,
                      le:3.1311349868774414e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:67, quality:12., le:1.8330023288726807e+00 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:67, quality:1.7812500000000000e+02,
                      le:1.5654724836349487e+00 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:301, quality:16., le:6.3514995574951172e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:381., le:2.0747363567352295e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:91, quality:212., le:7.4059343338012695e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:295, quality:4.0575750732421875e+02,
                      le:1.7643535137176514e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:289, quality:3.8430639648437500e+02,
                      le:5.7000851631164551e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:245, quality:3.7102572631835938e+02,
                      le:3.1876710057258606e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:51, quality:3.6398306274414062e+02,
                      le:1.3829519972205162e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:90, quality:1.9242611694335938e+02,
                      le:2.6735618114471436e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:301, quality:194., le:5.9727764129638672e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:6., le:2.5980772972106934e+00 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:43, quality:193., le:1.8430034816265106e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:89, quality:201., le:2.3683185577392578e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:39, quality:420., le:3.6382012069225311e-02 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:291, quality:4.1230255126953125e+02,
                      le:4.0623933076858521e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:236, quality:3.8913366699218750e+02,
                      le:-2.6091664039995521e-05 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:90, quality:3.8782620239257812e+02,
                      le:2.6880993843078613e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:3.8712149047851562e+02,
                      le:6.6926825046539307e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:161, quality:2.1200947570800781e+02,
                      le:-5.4328627884387970e-02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:207, quality:211., le:-1.7964173853397369e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:303, quality:3.8636364746093750e+02,
                      le:1.4173977375030518e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:234, quality:1.9601036071777344e+02,
                      le:4.7780633904039860e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:245, quality:193., le:5.8967632055282593e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:81, quality:4.0022576904296875e+02,
                      le:5.6562725454568863e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:289, quality:3.9149386596679688e+02,
                      le:5.8425438404083252e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:4.1321725463867188e+02,
                      le:1.9918934106826782e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:295, quality:3.9899026489257812e+02,
                      le:1.3891057670116425e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:234, quality:3.5422131347656250e+02,
                      le:6.7702606320381165e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:102, quality:2.4900900268554688e+02,
                      le:5.2143943309783936e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:245, quality:222., le:-2.7732759714126587e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:245, quality:1.5657142639160156e+02,
                      le:3.3482554554939270e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:292, quality:14., le:1.8105323612689972e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:222, quality:3.9378448486328125e+02,
                      le:-3.4114250540733337e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:187, quality:202., le:5.8687668293714523e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:90, quality:3.9288122558593750e+02,
                      le:2.7866985797882080e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:296, quality:3.6988168334960938e+02,
                      le:2.5464576482772827e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:3.9521429443359375e+02,
                      le:3.3449792861938477e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:2.0173539733886719e+02,
                      le:1.0933265835046768e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:302, quality:2.0712440490722656e+02,
                      le:1.0643308162689209e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:66, quality:2.0251014709472656e+02,
                      le:3.2850122451782227e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:210, quality:197., le:-4.5425242185592651e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:235, quality:12., le:1.8844267725944519e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:290, quality:9., le:2.0057405531406403e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:234, quality:3.9706964111328125e+02,
                      le:1.0819131135940552e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:76, quality:1.9966667175292969e+02,
                      le:7.9484879970550537e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:233, quality:3., le:-5.9424626827239990e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:246, quality:4.0142694091796875e+02,
                      le:1.2949154376983643e+00 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:63, quality:3.9203659057617188e+02,
                      le:1.8585762381553650e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:43, quality:3.6119897460937500e+02,
                      le:9.6618356183171272e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:89, quality:2.1860377502441406e+02,
                      le:2.1271712779998779e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:199, quality:2.0608695983886719e+02,
                      le:3.2282465696334839e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:78, quality:207., le:4.3894023895263672e+00 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:41, quality:182., le:7.5282310135662556e-03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:92, quality:3.8230749511718750e+02,
                      le:3.4886866807937622e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:208, quality:3.7713793945312500e+02,
                      le:1.4132472872734070e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:63, quality:182., le:2.5849800109863281e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:298, quality:205., le:8.9770615100860596e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:87, quality:208., le:6.1353385448455811e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:31, quality:4.0031661987304688e+02,
                      le:4.8582996241748333e-03 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:79, quality:3.9516302490234375e+02,
                      le:2.1024029254913330e+00 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:209, quality:3.2042092895507812e+02,
                      le:-1.6692122817039490e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:210, quality:1.6125610351562500e+02,
                      le:-4.9773551523685455e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:78, quality:1.6201249694824219e+02,
                      le:3.1912629604339600e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:208, quality:160., le:2.3289468884468079e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:232, quality:2.3455158996582031e+02,
                      le:7.7992287697270513e-04 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:42, quality:1.7134799194335938e+02,
                      le:2.9067866504192352e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:211, quality:5.2044445037841797e+01,
                      le:-2.8590101748704910e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:45., le:6.5697336196899414e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:81, quality:1.4122068786621094e+02,
                      le:5.5329948663711548e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.4157142639160156e+02,
                      le:3.0256505012512207e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:187, quality:7., le:-1.4877258241176605e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:294, quality:1.6461143493652344e+02,
                      le:7.7076601982116699e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:175., le:3.0794329643249512e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:294, quality:4.0314678955078125e+02,
                      le:5.3129088878631592e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:40, quality:2.1639999389648438e+02,
                      le:1.7999999225139618e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:5., le:-3.7689983844757080e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:31, quality:4.1429183959960938e+02,
                      le:4.8582996241748333e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:3.7354214477539062e+02,
                      le:1.0856453329324722e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:288, quality:3.9069668579101562e+02,
                      le:5.9941089153289795e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:234, quality:213., le:2.4826796352863312e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:300, quality:3.5473913574218750e+02,
                      le:5.9115803241729736e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:212, quality:201., le:2.4236325919628143e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:78, quality:3.6737280273437500e+02,
                      le:2.1767797470092773e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:244, quality:199., le:-1.6862135380506516e-02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:41, quality:1.8003572082519531e+02,
                      le:9.9106097221374512e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:185, quality:56., le:1.7927287518978119e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:79, quality:4.0515560913085938e+02,
                      le:2.0840153694152832e+00 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:225, quality:3.8127795410156250e+02,
                      le:-5.4929321631789207e-03 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:234, quality:3.3471209716796875e+02,
                      le:6.7689135670661926e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:297, quality:2.4361538696289062e+02,
                      le:8.2827925682067871e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:64, quality:52., le:1.5324814319610596e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:297, quality:3.3504544067382812e+02,
                      le:7.9047656059265137e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:288, quality:176., le:5.9432768821716309e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:294, quality:4.2003652954101562e+02,
                      le:5.3251236677169800e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:76, quality:219., le:4.8561954498291016e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:297, quality:3.9815322875976562e+02,
                      le:6.0339617729187012e-01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:298, quality:3.8401855468750000e+02,
                      le:9.4366931915283203e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:91, quality:3.4495376586914062e+02,
                      le:1.2190803289413452e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:209, quality:173., le:-2.0240181684494019e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:4.1234545898437500e+02,
                      le:2.0973695814609528e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:209, quality:4.3213912963867188e+02,
                      le:2.7319064736366272e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:63, quality:2.2217678833007812e+02,
                      le:7.0726913399994373e-03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:66, quality:181., le:3.5305886268615723e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:3.8848056030273438e+02,
                      le:3.4504316747188568e-02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:208, quality:3.4325613403320312e+02,
                      le:4.3303631246089935e-02 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:235, quality:3.0607955932617188e+02,
                      le:3.6502802371978760e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:2.0917021179199219e+02,
                      le:2.0725889205932617e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:224, quality:47., le:-1.5809957683086395e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:90, quality:175., le:2.3254556655883789e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:288, quality:3.9156512451171875e+02,
                      le:6.0501325130462646e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:303, quality:3.5817001342773438e+02,
                      le:7.8953313827514648e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:209, quality:1.6979432678222656e+02,
                      le:-1.9857102632522583e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:75, quality:12., le:5.6962024420499802e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:75, quality:1.7343595886230469e+02,
                      le:8.1846803426742554e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:1.7601148986816406e+02,
                      le:3.8598341941833496e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:78, quality:174., le:1.6898847818374634e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:295, quality:10., le:3.1366862356662750e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:103, quality:193., le:1.4156340062618256e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:290, quality:3.9759500122070312e+02,
                      le:1.1548277735710144e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:233, quality:3.7007656860351562e+02,
                      le:-5.4410213232040405e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:258, quality:1.8464077758789062e+02,
                      le:1.5296307206153870e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:79, quality:206., le:2.4657332897186279e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:66, quality:3.8769091796875000e+02,
                      le:3.2769136428833008e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:298, quality:3.9220559692382812e+02,
                      le:1.0075556039810181e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:303, quality:2.1660000610351562e+02,
                      le:1.3316912651062012e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:187, quality:5., le:9.1488078236579895e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:62, quality:1.8501075744628906e+02,
                      le:4.7149461507797241e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:246, quality:186., le:1.6274764537811279e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:208, quality:3.6715576171875000e+02,
                      le:5.5215153843164444e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:292, quality:172., le:5.1233512163162231e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:199, quality:2.1103912353515625e+02,
                      le:-4.3095037341117859e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:296, quality:9., le:-4.5897340774536133e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:185, quality:2.0519876098632812e+02,
                      le:4.4483342766761780e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:234, quality:161., le:2.2664541006088257e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:223, quality:4.0144274902343750e+02,
                      le:-2.1278172731399536e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:42, quality:2.1350000000000000e+02,
                      le:5.4413542151451111e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:303, quality:4., le:1.3401515483856201e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:3.8853280639648438e+02,
                      le:7.0975399017333984e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:234, quality:388., le:1.1253875494003296e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:78, quality:3.9324230957031250e+02,
                      le:2.1440238952636719e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:288, quality:377., le:8.4402269124984741e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:220., le:8.7536340951919556e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:91, quality:4.0897976684570312e+02,
                      le:1.8384591341018677e+00 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:42, quality:3.9307693481445312e+02,
                      le:1.3767867088317871e+00 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:3.8873983764648438e+02,
                      le:2.5125211477279663e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:211, quality:3.8507772827148438e+02,
                      le:3.2444107532501221e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:208, quality:2.2778103637695312e+02,
                      le:4.4813293218612671e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:43, quality:2.7402197265625000e+02,
                      le:1.9210908561944962e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:293, quality:1.7690908813476562e+02,
                      le:4.5353853702545166e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:103, quality:11., le:5.5168271064758301e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:91., le:3.5341982841491699e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:196, quality:1.9707408142089844e+02,
                      le:5.1860511302947998e-04 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:87, quality:26., le:9.9722994491457939e-03 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:79, quality:220., le:1.7963817119598389e+00 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:206, quality:3.9223062133789062e+02,
                      le:-2.5562627241015434e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:55, quality:3.6332156372070312e+02,
                      le:1.3000192642211914e+00 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:245, quality:3.0999765014648438e+02,
                      le:2.6159650087356567e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:296, quality:3.3496224975585938e+02,
                      le:2.0906999707221985e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:211, quality:1.9208541870117188e+02,
                      le:1.2875291705131531e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:127, quality:1.9262385559082031e+02,
                      le:2.3166023194789886e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:298, quality:2.0824160766601562e+02,
                      le:9.2064476013183594e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:103, quality:191., le:4.9541285634040833e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:296, quality:27., le:-5.3578250110149384e-02 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:290, quality:6.2375000000000000e+01,
                      le:2.6950153708457947e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:1.4285714149475098e+01,
                      le:1.9988894462585449e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:271, quality:7., le:6.4183674752712250e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:298, quality:2.7931838989257812e+02,
                      le:9.4794356822967529e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:292, quality:171., le:2.9027238488197327e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:88, quality:1.2050000000000000e+02,
                      le:9.9101710319519043e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:183, quality:4., le:2.1817411482334137e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:301, quality:1.9037544250488281e+02,
                      le:6.6237378120422363e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:300, quality:6., le:5.8653450012207031e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:234, quality:190., le:-9.2615205049514771e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:288, quality:4.0256115722656250e+02,
                      le:7.0286267995834351e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:246, quality:3.8084204101562500e+02,
                      le:1.2489273548126221e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:210, quality:2.1015286254882812e+02,
                      le:-2.0278275012969971e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:292, quality:14., le:9.7968846559524536e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:200., le:6.0313737392425537e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:89, quality:195., le:3.9050252437591553e+00 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:290, quality:3.9278665161132812e+02,
                      le:8.4312707185745239e-02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:75, quality:2.0100994873046875e+02,
                      le:1.1046333238482475e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:233, quality:201., le:-7.5608372688293457e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:3.9609381103515625e+02,
                      le:2.0246229171752930e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:207, quality:208., le:1.1222141981124878e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.7409136962890625e+02,
                      le:1.7757809162139893e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:211, quality:197., le:2.8935420513153076e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:4.0083468627929688e+02,
                      le:1.6933587193489075e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:297, quality:4.1682604980468750e+02,
                      le:8.0527102947235107e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:220., le:1.9787055253982544e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:199, quality:2.8662252807617188e+02,
                      le:1.6456496715545654e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:40, quality:1.8239057922363281e+02,
                      le:9.3603739514946938e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:235, quality:2.9502380371093750e+02,
                      le:2.6269435882568359e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:196, quality:84., le:1.0328643023967743e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:88, quality:3.8254135131835938e+02,
                      le:1.1547942161560059e+00 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:42, quality:373., le:2.3936171084642410e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:68, quality:200., le:9.7423923015594482e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:293, quality:4.0860403442382812e+02,
                      le:9.0465074777603149e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:80, quality:3.9825064086914062e+02,
                      le:3.1299674510955811e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:63, quality:4.0399655151367188e+02,
                      le:4.2428094148635864e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:3.9298132324218750e+02,
                      le:5.3733944892883301e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:375., le:1.0384292900562286e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:4.0393728637695312e+02,
                      le:6.0063207149505615e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:234, quality:206., le:2.3086741566658020e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:212, quality:4.0055957031250000e+02,
                      le:2.5980189442634583e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:92, quality:3.8440963745117188e+02,
                      le:2.1789741516113281e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:3.8584051513671875e+02,
                      le:2.1355313062667847e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:88, quality:2.8546170043945312e+02,
                      le:6.6205412149429321e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:63, quality:247., le:4.8207718133926392e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:63, quality:148., le:9.8323708772659302e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:41, quality:224., le:4.4041040539741516e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:295, quality:4.0130371093750000e+02,
                      le:2.5125211477279663e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:3.8933441162109375e+02,
                      le:6.6355109214782715e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:3.8619952392578125e+02,
                      le:8.6304116249084473e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:55, quality:3.9480645751953125e+02,
                      le:7.2902679443359375e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:91, quality:217., le:1.2078511714935303e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:77, quality:404., le:2.4906980991363525e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:295, quality:4.0074749755859375e+02,
                      le:1.8066166341304779e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:212, quality:3.8784933471679688e+02,
                      le:2.2622287273406982e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:210, quality:3.6793078613281250e+02,
                      le:5.5504990741610527e-03 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:89, quality:3.7303570556640625e+02,
                      le:2.5260598659515381e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:79, quality:224., le:2.2767777442932129e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:79, quality:199., le:2.6742427349090576e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:75, quality:400., le:3.4340221434831619e-02 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:303, quality:4.1232080078125000e+02,
                      le:8.1591302156448364e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:3.8907043457031250e+02,
                      le:1.5836663246154785e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:79, quality:3.9821771240234375e+02,
                      le:2.0977132320404053e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:3.7482025146484375e+02,
                      le:3.2701253890991211e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:293, quality:1.8054396057128906e+02,
                      le:5.6990310549736023e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:4., le:1.4850189685821533e+00 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:196, quality:1.7810256958007812e+02,
                      le:4.2373079061508179e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:290, quality:78., le:2.9920774698257446e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:2.9658374023437500e+02,
                      le:3.4539296627044678e+00 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:186, quality:1.4063085937500000e+02,
                      le:6.8285642191767693e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.3727272987365723e+01,
                      le:3.1094350814819336e+00 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:11., le:3.2987852096557617e+00 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:290, quality:1.3601470947265625e+02,
                      le:3.4973520040512085e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:52, quality:136., le:6.5572875738143921e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:244, quality:1.9116363525390625e+02,
                      le:3.2473227381706238e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:100, quality:208., le:9.5262485742568970e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:92, quality:4.1611767578125000e+02,
                      le:2.8917655348777771e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:3.7405480957031250e+02,
                      le:1.6223151683807373e+00 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:43, quality:3.3821392822265625e+02,
                      le:1.9210908561944962e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:199, quality:2.6062841796875000e+02,
                      le:1.1494072526693344e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:289, quality:2.2925640869140625e+02,
                      le:4.4933992624282837e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:214., le:2.4206566810607910e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:87, quality:40., le:5.9080962091684341e-02 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:289, quality:1.8894338989257812e+02,
                      le:4.4604545831680298e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:233, quality:53., le:9.4729468226432800e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:3.0206503295898438e+02,
                      le:3.1743652820587158e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:87, quality:123., le:2.1186441183090210e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:207, quality:224., le:-9.3346744775772095e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:289, quality:4.0454479980468750e+02,
                      le:5.7000851631164551e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:90, quality:3.8985971069335938e+02,
                      le:2.7881140708923340e+00 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:42, quality:3.5791021728515625e+02,
                      le:5.3915120661258698e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:228., le:5.6216281652450562e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:42, quality:1.5644047546386719e+02,
                      le:1.9281693696975708e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:297, quality:1.6457142639160156e+02,
                      le:8.3936059474945068e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:79, quality:7., le:2.0474841594696045e+00 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:293, quality:3.8604101562500000e+02,
                      le:2.0665694773197174e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:88, quality:195., le:2.5363621115684509e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:209, quality:412., le:3.0161771178245544e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:92, quality:3.9314370727539062e+02,
                      le:3.4886866807937622e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:51, quality:3.8277264404296875e+02,
                      le:4.8396445810794830e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:3.8342929077148438e+02,
                      le:1.7965719699859619e+00 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:303, quality:3.7001019287109375e+02,
                      le:1.0929026603698730e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:258, quality:196., le:2.5404134392738342e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:296, quality:3.1875238037109375e+02,
                      le:7.8978523612022400e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:298, quality:165., le:9.4282960891723633e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:252., le:6.1081910133361816e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:299, quality:2.1800975036621094e+02,
                      le:4.9054604768753052e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:209, quality:2.0303846740722656e+02,
                      le:-2.1185538172721863e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:104, quality:52., le:4.6075087040662766e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:212, quality:4.0750482177734375e+02,
                      le:2.5856071710586548e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:3.7786550903320312e+02,
                      le:5.3824551403522491e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:294, quality:3.6053015136718750e+02,
                      le:8.0693030357360840e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:207, quality:2.1708999633789062e+02,
                      le:-8.3006978034973145e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:76, quality:200., le:1.6895539760589600e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:300, quality:3.4513867187500000e+02,
                      le:7.4685966968536377e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:2.8216873168945312e+02,
                      le:2.6859545707702637e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:67, quality:1.4183636474609375e+02,
                      le:1.3312890529632568e+00 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:290, quality:1.5533784484863281e+02,
                      le:3.0934822559356689e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:220, quality:148., le:-4.2222138494253159e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:222, quality:1.7668817138671875e+02,
                      le:2.4409119039773941e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:298, quality:1.8401116943359375e+02,
                      le:8.1786358356475830e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:197, quality:179., le:4.7016364336013794e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:298, quality:2.0304020690917969e+02,
                      le:9.6775639057159424e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:299, quality:199., le:9.3492686748504639e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:299, quality:220., le:5.3634774684906006e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:222, quality:3.9485195922851562e+02,
                      le:-3.3270043134689331e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:291, quality:210., le:5.5532407760620117e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:51, quality:3.8789981079101562e+02,
                      le:4.7256447374820709e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:300, quality:3.8481713867187500e+02,
                      le:7.1716833114624023e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:196, quality:3.7967660522460938e+02,
                      le:5.5479343980550766e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.9049743652343750e+02,
                      le:7.6153844594955444e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:200, quality:195., le:-1.3467660546302795e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:288, quality:6., le:8.3593034744262695e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:90, quality:199., le:2.9726166725158691e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:300, quality:3.8608612060546875e+02,
                      le:7.9594945907592773e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:295, quality:2.0329507446289062e+02,
                      le:-1.0429202020168304e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:235, quality:61., le:-3.7301814556121826e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:42, quality:4.1325405883789062e+02,
                      le:1.4237132072448730e+00 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:51, quality:3.8210119628906250e+02,
                      le:5.0198256969451904e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:212, quality:3.4671612548828125e+02,
                      le:2.2622287273406982e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:297, quality:3.7551486206054688e+02,
                      le:8.7450873851776123e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:297, quality:1.9036000061035156e+02,
                      le:8.2634758949279785e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:78, quality:200., le:1.9939922094345093e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:90, quality:4.0556594848632812e+02,
                      le:2.3926033973693848e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:301, quality:2.1757142639160156e+02,
                      le:1.1771429777145386e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:247, quality:14., le:-1.3009908795356750e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:245, quality:213., le:-8.1162363290786743e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:77, quality:3.9679653930664062e+02,
                      le:1.8063553571701050e+00 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:289, quality:198., le:6.3339138031005859e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:288, quality:3.9739462280273438e+02,
                      le:7.0845401287078857e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:288, quality:3.7801065063476562e+02,
                      le:5.9941089153289795e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:223, quality:188., le:2.6986029744148254e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:207, quality:3.6540878295898438e+02,
                      le:-2.4035791866481304e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:62, quality:3.2721154785156250e+02,
                      le:1.4574898406863213e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:298, quality:202., le:9.4669866561889648e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:209, quality:148., le:2.3526632785797119e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:2.7003921508789062e+02,
                      le:1.6728813648223877e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:299, quality:51., le:7.2288745641708374e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:213, quality:3.8034481811523438e+02,
                      le:-1.5979444142431021e-03 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:291, quality:3.8422946166992188e+02,
                      le:3.4014096856117249e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:293, quality:4.0530218505859375e+02,
                      le:9.5205515623092651e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:196, quality:217., le:4.5128372311592102e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:90, quality:3.7818157958984375e+02,
                      le:2.7873220443725586e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:77, quality:3.5793579101562500e+02,
                      le:3.3189918994903564e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:51, quality:2.0786231994628906e+02,
                      le:2.4889190495014191e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:185, quality:191., le:9.4356775283813477e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:66, quality:27., le:1.5094393491744995e+00 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:77, quality:203., le:3.6182985305786133e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:77, quality:3.8882464599609375e+02,
                      le:1.8408019542694092e+00 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:297, quality:1.9560000610351562e+02,
                      le:5.9183388948440552e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:288, quality:5., le:8.3460366725921631e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:289, quality:4.0154678344726562e+02,
                      le:5.7116627693176270e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:184, quality:3.5900250244140625e+02,
                      le:1.0462033003568649e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:293, quality:3.6468777465820312e+02,
                      le:9.5205515623092651e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:76, quality:198., le:1.6895539760589600e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:299, quality:3.2300958251953125e+02,
                      le:5.3733944892883301e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:294, quality:209., le:7.1518498659133911e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:299, quality:2.7203738403320312e+02,
                      le:6.6871094703674316e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:244, quality:214., le:4.1504448652267456e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:203., le:1.1197511851787567e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:89, quality:3.9361166381835938e+02,
                      le:2.7471084594726562e+00 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:294, quality:3.9948135375976562e+02,
                      le:5.3129088878631592e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:80, quality:4.0609091186523438e+02,
                      le:2.7313613891601562e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:221, quality:2.9847161865234375e+02,
                      le:-2.2195234894752502e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:288, quality:1.7751887512207031e+02,
                      le:8.1407082080841064e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:298, quality:2.0807765197753906e+02,
                      le:9.0283131599426270e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:300, quality:182., le:6.3898384571075439e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:196, quality:2.8666666030883789e+01,
                      le:3.9393410086631775e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:296, quality:3., le:3.7811845541000366e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:185, quality:1.5539215087890625e+02,
                      le:2.1952036023139954e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:55, quality:51., le:7.1345221996307373e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:303, quality:129., le:1.1963949203491211e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:207, quality:32., le:-5.4254788905382156e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:234, quality:3.8208822631835938e+02,
                      le:1.3749071955680847e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:221, quality:204., le:-3.0272656679153442e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
