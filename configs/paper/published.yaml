# Table I of the paper (Moll, Chamzas, Kingston, Kavraki, "HyperPlan: A Framework
# for Motion Planning Algorithm Selection and Parameter Optimization"), transcribed
# as published, and the convergence result printed in its text. Loss values; N/A
# as printed (a loss over 600, or a test case that timed out) is null here.
# The order of `rows` is the paper's; `key` names the config file <key>.yaml in
# this folder. `planner` is the planner of the printed configuration (OMPL name).
columns: [optimized, baseline, octomap, baseline_octomap, within_class, across_classes]
rows:
  # FETCH, L_q
  - {key: fetch-L_q-box,    configuration: "BKPIECE, shoulder proj., range=1.17",  planner: BKPIECE1,  values: [0.17, 0.27, 0.30, 1.51, 0.12, 2.51]}
  - {key: fetch-L_q-shelf,  configuration: "LBKPIECE, shoulder proj., range=2.01", planner: LBKPIECE1, values: [1.21, 51.21, 43.03, 282.70, 2.51, 2.25]}
  - {key: fetch-L_q-table,  configuration: "LBKPIECE, shoulder proj., range=1.02", planner: LBKPIECE1, values: [0.07, 0.82, 0.35, 24.00, 0.09, 0.53]}
  - {key: fetch-L_q-tall,   configuration: "LBKPIECE, shoulder proj., range=1.28", planner: LBKPIECE1, values: [1.57, 64.14, 6.06, 353.24, 2.36, 0.79]}
  - {key: fetch-L_q-narrow, configuration: "LBKPIECE, shoulder proj., range=327",  planner: LBKPIECE1, values: [11.91, 495.04, 356.29, 572.84, 9.84, 7.20]}
  - {key: fetch-L_q-mixed,  configuration: "LBKPIECE, shoulder proj., range=1.03", planner: LBKPIECE1, values: [0.13, 3.19, 0.57, 33.67, 0.29, 0.70]}
  # BAXTER, L_q
  - {key: baxter-L_q-box,    configuration: "RRTconnect, no intermediate states, range=2.35",   planner: RRTConnect, values: [0.10, 0.15, 0.22, 0.37, 0.12, 18.82]}
  - {key: baxter-L_q-shelf,  configuration: "LBKPIECE, shoulder projection, range=341",         planner: LBKPIECE1,  values: [4.99, 52.47, 33.04, 334.98, 4.59, 16.18]}
  - {key: baxter-L_q-table,  configuration: "RRTconnect, keep intermediate states, range=1.93", planner: RRTConnect, values: [0.25, 0.95, 4.28, 245.52, 0.28, 26.42]}
  - {key: baxter-L_q-tall,   configuration: "RRTconnect, no intermediate states, range=2.45",   planner: RRTConnect, values: [2.70, 18.85, 8.69, 153.25, 3.70, 22.14]}
  - {key: baxter-L_q-narrow, configuration: "RRTconnect, no intermediate states, range=344",    planner: RRTConnect, values: [null, 512.55, 487.74, 487.87, 598.67, 142.15]}
  - {key: baxter-L_q-mixed,  configuration: "LBKPIECE, shoulder proj., range=1.18",             planner: LBKPIECE1,  values: [0.38, 7.87, 0.88, 80.40, 0.38, 2.00]}
  # FETCH, D_q
  - {key: fetch-D_q-box,    configuration: "SBL, shoulder proj., range=1.02",      planner: SBL,       values: [2.83, 3.86, 3.41, 5.98, 2.78, 3.41]}
  - {key: fetch-D_q-shelf,  configuration: "LBKPIECE, shoulder proj., range=1.37", planner: LBKPIECE1, values: [3.57, 76.30, 10.99, null, 3.79, 3.81]}
  - {key: fetch-D_q-table,  configuration: "LBKPIECE, shoulder proj., range=1.14", planner: LBKPIECE1, values: [2.55, 3.79, 3.50, 27.82, 2.63, 3.68]}
  - {key: fetch-D_q-tall,   configuration: "LBKPIECE, shoulder proj., range=260",  planner: LBKPIECE1, values: [26.73, 55.33, 87.62, null, 27.79, 10.40]}
  - {key: fetch-D_q-narrow, configuration: "LBKPIECE, shoulder proj., range=373",  planner: LBKPIECE1, values: [20.11, 137.45, 103.05, null, 12.23, 13.39]}
  - {key: fetch-D_q-mixed,  configuration: "LBKPIECE, shoulder proj., range=1.06", planner: LBKPIECE1, values: [2.76, 6.12, 3.75, 40.46, 2.98, 3.54]}
  # BAXTER, D_q
  - {key: baxter-D_q-box,    configuration: "RRTConnect, keep intermediate states, range=1.57", planner: RRTConnect, values: [1.47, 1.81, 1.96, 2.33, 1.74, null]}
  - {key: baxter-D_q-shelf,  configuration: "LBKPIECE, shoulder proj., range=401",              planner: LBKPIECE1,  values: [7.93, 75.03, 35.05, null, 6.80, null]}
  - {key: baxter-D_q-table,  configuration: "RRTConnect, no intermediate states, range=3.52",   planner: RRTConnect, values: [2.66, 3.27, 15.40, 122.69, 2.75, null]}
  - {key: baxter-D_q-tall,   configuration: "LBKPIECE, shoulder proj., range=3.81",             planner: LBKPIECE1,  values: [5.10, 25.06, 12.11, 149.65, 6.58, null]}
  - {key: baxter-D_q-narrow, configuration: "LBKPIECE, shoulder proj., range=29.6",             planner: LBKPIECE1,  values: [68.88, null, 45.44, null, null, 18.51]}
  - {key: baxter-D_q-mixed,  configuration: "LBKPIECE, shoulder proj., range=1.36",             planner: LBKPIECE1,  values: [2.52, 6.36, 3.16, 52.44, 2.64, 7.57]}
  # Convergence (section IV, in the text): Fetch, three Box instances, C_q;
  # baseline N/A (default RRT* solved too few within five minutes); across
  # classes not reported.
  - {key: fetch-C_q-box, configuration: "AIT*, 1347 samples per batch, k-nearest", planner: AITstar, values: [2.01, null, 2.26, null, 2.30, null],
     not_reported: [across_classes]}
