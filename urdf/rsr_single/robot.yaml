closed_loop: [[closedloop1_A, closedloop1_B], [closedloop2_A, closedloop2_B], [closedloop3_A, closedloop3_B]]
type: [3d, 3d, 3d]
name_mot: [l1_input_1, l1_input_2, l1_input_3]
rsrkit:
  design:
    layers: 1
    coupled: true
    legs_per_layer: 3
    parameters:
      base_radius: 0.04497
      link_length: 0.03924
      platform_radius: 0.04497
      home_input: 0.7853981633974483
      link_radius: 0.003
      knee_radius: 0.005
      platform_thickness: 0.004
      density: 2700.0
      input_limits:
      - 0.0
      - 3.141592653589793
      passive_limits:
      - -3.141592653589793
      - 3.141592653589793
      effort: 5.0
      velocity: 10.0
  home:
    l1_input_1: 0.7853981633974483
    l1_passive_1: -0.7853981633974483
    l1_input_2: 0.7853981633974483
    l1_passive_2: -0.7853981633974483
    l1_input_3: 0.7853981633974483
    l1_passive_3: -0.7853981633974483
