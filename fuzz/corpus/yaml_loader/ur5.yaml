# Generated from ur5.urdf by urdf_to_yaml (gafro_ros).
name: ur5
links:
  - name: base_link
  - name: base_link_inertia
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 4
      inertia: [0.00443333156, 0, 0, 0.00443333156, 0, 0.0072]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 3.141592653589793]}
        filename: meshes/ur5/visual/base.obj
  - name: shoulder_link
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 3.7
      inertia: [0.01497235234439, 0, 0, 0.01497235234439, 0, 0.01040625]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 3.141592653589793]}
        filename: meshes/ur5/visual/shoulder.obj
  - name: upper_arm_link
    inertial:
      origin: {xyz: [-0.2125, 0, 0.136], rpy: [0, 0, 0]}
      mass: 8.393
      inertia: [0.0151074, 0, 0, 0.1338857818623325, 0, 0.1338857818623325]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0.13585], rpy: [1.5707963267948966, 0, -1.5707963267948966]}
        filename: meshes/ur5/visual/upperarm.obj
  - name: forearm_link
    inertial:
      origin: {xyz: [-0.196125, 0, 0.0165], rpy: [0, 0, 0]}
      mass: 2.275
      inertia: [0.004095, 0, 0, 0.0312167910289036, 0, 0.0312167910289036]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0.0165], rpy: [1.5707963267948966, 0, -1.5707963267948966]}
        filename: meshes/ur5/visual/forearm.obj
  - name: wrist_1_link
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 1.219
      inertia: [0.0020138887777775, 0, 0, 0.0020138887777775, 0, 0.0021942]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, -0.093], rpy: [1.5707963267948966, 0, 0]}
        filename: meshes/ur5/visual/wrist1.obj
  - name: wrist_2_link
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 1.219
      inertia: [0.0018310388509175, 0, 0, 0.0018310388509175, 0, 0.0021942]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, -0.095], rpy: [0, 0, 0]}
        filename: meshes/ur5/visual/wrist2.obj
  - name: wrist_3_link
    inertial:
      origin: {xyz: [0, 0, -0.01525], rpy: [0, 0, 0]}
      mass: 0.1879
      inertia: [8.062472608343e-05, 0, 0, 8.062472608343e-05, 0, 0.0001321171875]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, -0.0818], rpy: [1.5707963267948966, 0, 0]}
        filename: meshes/ur5/visual/wrist3.obj
joints:
  - name: base_link-base_link_inertia
    type: fixed
    parent: base_link
    child: base_link_inertia
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 3.141592653589793]}
  - name: shoulder_pan_joint
    type: revolute
    parent: base_link_inertia
    child: shoulder_link
    origin: {xyz: [0, 0, 0.089159], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530717959, upper: 6.28318530717959, velocity: 3.141592653589793, effort: 150}
  - name: shoulder_lift_joint
    type: revolute
    parent: shoulder_link
    child: upper_arm_link
    origin: {xyz: [0, 0, 0], rpy: [1.570796327, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530717959, upper: 6.28318530717959, velocity: 3.141592653589793, effort: 150}
  - name: elbow_joint
    type: revolute
    parent: upper_arm_link
    child: forearm_link
    origin: {xyz: [-0.425, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -3.141592653589793, upper: 3.141592653589793, velocity: 3.141592653589793, effort: 150}
  - name: wrist_1_joint
    type: revolute
    parent: forearm_link
    child: wrist_1_link
    origin: {xyz: [-0.39225, 0, 0.10915], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530717959, upper: 6.28318530717959, velocity: 3.141592653589793, effort: 28}
  - name: wrist_2_joint
    type: revolute
    parent: wrist_1_link
    child: wrist_2_link
    origin: {xyz: [0, -0.09465, -1.9413033680582e-11], rpy: [1.570796327, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530717959, upper: 6.28318530717959, velocity: 3.141592653589793, effort: 28}
  - name: wrist_3_joint
    type: revolute
    parent: wrist_2_link
    child: wrist_3_link
    origin: {xyz: [0, 0.0823, -1.68800112776424e-11], rpy: [-1.570796327, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530717959, upper: 6.28318530717959, velocity: 3.141592653589793, effort: 28}
