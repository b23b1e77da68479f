# Generated from panda.urdf by urdf_to_yaml (gafro_ros).
name: panda
links:
  - name: panda_link0
    inertial:
      origin: {xyz: [-0.041018, -0.00014, 0.049974], rpy: [0, 0, 0]}
      mass: 0.629769
      inertia: [0.00315, 8.2904e-07, 0.00015, 0.00388, 8.2299e-06, 0.004285]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link0.dae
  - name: panda_link1
    inertial:
      origin: {xyz: [0.003875, 0.002081, -0.04762], rpy: [0, 0, 0]}
      mass: 4.970684
      inertia: [0.70337, -0.000139, 0.006772, 0.70661, 0.019169, 0.009117]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link1.dae
  - name: panda_link2
    inertial:
      origin: {xyz: [-0.003141, -0.02872, 0.003495], rpy: [0, 0, 0]}
      mass: 0.646926
      inertia: [0.007962, -0.003925, 0.010254, 0.02811, 0.000704, 0.025995]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link2.dae
  - name: panda_link3
    inertial:
      origin: {xyz: [0.027518, 0.039252, -0.066502], rpy: [0, 0, 0]}
      mass: 3.228604
      inertia: [0.037242, -0.004761, -0.011396, 0.036155, -0.012805, 0.01083]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link3.dae
  - name: panda_link4
    inertial:
      origin: {xyz: [-0.05317, 0.104419, 0.027454], rpy: [0, 0, 0]}
      mass: 3.587895
      inertia: [0.025853, 0.007796, -0.001332, 0.019552, 0.008641, 0.028323]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link4.dae
  - name: panda_link5
    inertial:
      origin: {xyz: [-0.011953, 0.041065, -0.038437], rpy: [0, 0, 0]}
      mass: 1.225946
      inertia: [0.035549, -0.002117, -0.004037, 0.029474, 0.000229, 0.008627]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link5.dae
  - name: panda_link6
    inertial:
      origin: {xyz: [0.060149, -0.014117, -0.010517], rpy: [0, 0, 0]}
      mass: 1.666555
      inertia: [0.001964, 0.000109, -0.001158, 0.004354, 0.000341, 0.005433]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link6.dae
  - name: panda_link7
    inertial:
      origin: {xyz: [0.010517, -0.004252, 0.061597], rpy: [0, 0, 0]}
      mass: 0.735522
      inertia: [0.012516, -0.000428, -0.001196, 0.010027, -0.000741, 0.004815]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/link7.dae
  - name: panda_link8
  - name: panda_hand
    inertial:
      origin: {xyz: [-0.01, 0, 0.03], rpy: [0, 0, 0]}
      mass: 0.96
      inertia: [0.001, 0, 0, 0.0025, 0, 0.0017]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/hand.dae
  - name: panda_hand_tcp
  - name: panda_leftfinger
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 0.015
      inertia: [2.375e-06, 0, 0, 2.375e-06, 0, 7.5e-07]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        filename: meshes/visual/finger.dae
  - name: panda_rightfinger
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 0.015
      inertia: [2.375e-06, 0, 0, 2.375e-06, 0, 7.5e-07]
    visual:
      - type: mesh
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 3.141592653589793]}
        filename: meshes/visual/finger.dae
joints:
  - name: panda_joint1
    type: revolute
    parent: panda_link0
    child: panda_link1
    origin: {xyz: [0, 0, 0.333], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.9671, upper: 2.9671, velocity: 2.5, effort: 87}
  - name: panda_joint2
    type: revolute
    parent: panda_link1
    child: panda_link2
    origin: {xyz: [0, 0, 0], rpy: [-1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -1.8326, upper: 1.8326, velocity: 2.5, effort: 87}
  - name: panda_joint3
    type: revolute
    parent: panda_link2
    child: panda_link3
    origin: {xyz: [0, -0.316, 0], rpy: [1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.9671, upper: 2.9671, velocity: 2.5, effort: 87}
  - name: panda_joint4
    type: revolute
    parent: panda_link3
    child: panda_link4
    origin: {xyz: [0.0825, 0, 0], rpy: [1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -3.1416, upper: -0.4, velocity: 2.5, effort: 87}
  - name: panda_joint5
    type: revolute
    parent: panda_link4
    child: panda_link5
    origin: {xyz: [-0.0825, 0.384, 0], rpy: [-1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.9671, upper: 2.9671, velocity: 3, effort: 12}
  - name: panda_joint6
    type: revolute
    parent: panda_link5
    child: panda_link6
    origin: {xyz: [0, 0, 0], rpy: [1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -0.0873, upper: 3.8223, velocity: 3, effort: 12}
  - name: panda_joint7
    type: revolute
    parent: panda_link6
    child: panda_link7
    origin: {xyz: [0.088, 0, 0], rpy: [1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.9671, upper: 2.9671, velocity: 3, effort: 12}
  - name: panda_joint8
    type: fixed
    parent: panda_link7
    child: panda_link8
    origin: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
  - name: panda_hand_tcp_joint
    type: fixed
    parent: panda_hand
    child: panda_hand_tcp
    origin: {xyz: [0, 0, 0.1034], rpy: [0, 0, 0]}
  - name: panda_finger_joint1
    type: fixed
    parent: panda_hand
    child: panda_leftfinger
    origin: {xyz: [0, 0, 0.0584], rpy: [0, 0, 0]}
  - name: panda_finger_joint2
    type: fixed
    parent: panda_hand
    child: panda_rightfinger
    origin: {xyz: [0, 0, 0.0584], rpy: [0, 0, 0]}
  - name: flange_joint
    type: fixed
    parent: panda_link8
    child: panda_hand
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
