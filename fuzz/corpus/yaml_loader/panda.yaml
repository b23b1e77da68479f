# Generated from panda.urdf and panda.srdf by urdf_to_yaml (gafro_ros).
name: panda
links:
  - name: panda_link0
    inertial:
      origin: {xyz: [-0.041018, -0.00014, 0.049974], rpy: [0, 0, 0]}
      mass: 0.629769
      inertia: [0.00315, 8.2904e-07, 0.00015, 0.00388, 8.2299e-06, 0.004285]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0.07], rpy: [0, 0, 0]}
        length: 0.14
        radius: 0.09
      - type: box
        origin: {xyz: [-0.075, 0, 0.06], rpy: [0, 0, 0]}
        size: [0.15, 0.18, 0.12]
  - name: panda_link1
    inertial:
      origin: {xyz: [0.003875, 0.002081, -0.04762], rpy: [0, 0, 0]}
      mass: 4.970684
      inertia: [0.70337, -0.000139, 0.006772, 0.70661, 0.019169, 0.009117]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, -0.188], rpy: [0, 0, 0]}
        length: 0.01
        radius: 0.062
      - type: cylinder
        origin: {xyz: [0, 0, -0.0915], rpy: [0, 0, 0]}
        length: 0.183
        radius: 0.06
  - name: panda_link2
    inertial:
      origin: {xyz: [-0.003141, -0.02872, 0.003495], rpy: [0, 0, 0]}
      mass: 0.646926
      inertia: [0.007962, -0.003925, 0.010254, 0.02811, 0.000704, 0.025995]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        length: 0.13
        radius: 0.065
      - type: cylinder
        origin: {xyz: [0, -0.058, 0], rpy: [1.5707963267948966, 0, 0]}
        length: 0.116
        radius: 0.06
  - name: panda_link3
    inertial:
      origin: {xyz: [0.027518, 0.039252, -0.066502], rpy: [0, 0, 0]}
      mass: 3.228604
      inertia: [0.037242, -0.004761, -0.011396, 0.036155, -0.012805, 0.01083]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, -0.2], rpy: [0, 0, 0]}
        length: 0.01
        radius: 0.062
      - type: cylinder
        origin: {xyz: [0, 0, -0.0975], rpy: [0, 0, 0]}
        length: 0.195
        radius: 0.06
      - type: cylinder
        origin: {xyz: [0, 0, 0], rpy: [1.5707963267948966, 0, 0]}
        length: 0.12
        radius: 0.06
      - type: box
        origin: {xyz: [0.04125, 0, 0], rpy: [0, 0, 0]}
        size: [0.0825, 0.12, 0.12]
  - name: panda_link4
    inertial:
      origin: {xyz: [-0.05317, 0.104419, 0.027454], rpy: [0, 0, 0]}
      mass: 3.587895
      inertia: [0.025853, 0.007796, -0.001332, 0.019552, 0.008641, 0.028323]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        length: 0.13
        radius: 0.065
      - type: box
        origin: {xyz: [-0.04125, 0, 0], rpy: [0, 0, 0]}
        size: [0.0825, 0.12, 0.12]
      - type: cylinder
        origin: {xyz: [-0.0825, 0, 0], rpy: [0, 0, 0]}
        length: 0.12
        radius: 0.06
      - type: cylinder
        origin: {xyz: [-0.0825, 0.05, 0], rpy: [1.5707963267948966, 0, 0]}
        length: 0.1
        radius: 0.06
  - name: panda_link5
    inertial:
      origin: {xyz: [-0.011953, 0.041065, -0.038437], rpy: [0, 0, 0]}
      mass: 1.225946
      inertia: [0.035549, -0.002117, -0.004037, 0.029474, 0.000229, 0.008627]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, -0.279], rpy: [0, 0, 0]}
        length: 0.01
        radius: 0.062
      - type: cylinder
        origin: {xyz: [0, 0, -0.217], rpy: [0, 0, 0]}
        length: 0.114
        radius: 0.06
      - type: cylinder
        origin: {xyz: [-0.015, 0, -0.115], rpy: [0, 0, 0]}
        length: 0.17
        radius: 0.045
  - name: panda_link6
    inertial:
      origin: {xyz: [0.060149, -0.014117, -0.010517], rpy: [0, 0, 0]}
      mass: 1.666555
      inertia: [0.001964, 0.000109, -0.001158, 0.004354, 0.000341, 0.005433]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        length: 0.13
        radius: 0.06
      - type: box
        origin: {xyz: [0.044, 0, 0], rpy: [0, 0, 0]}
        size: [0.088, 0.1, 0.1]
      - type: cylinder
        origin: {xyz: [0.088, 0, 0], rpy: [1.5707963267948966, 0, 0]}
        length: 0.1
        radius: 0.05
  - name: panda_link7
    inertial:
      origin: {xyz: [0.010517, -0.004252, 0.061597], rpy: [0, 0, 0]}
      mass: 0.735522
      inertia: [0.012516, -0.000428, -0.001196, 0.010027, -0.000741, 0.004815]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0.054], rpy: [0, 0, 0]}
        length: 0.008
        radius: 0.052
      - type: cylinder
        origin: {xyz: [0, 0, 0.0775], rpy: [0, 0, 0]}
        length: 0.039
        radius: 0.05
      - type: cylinder
        origin: {xyz: [0, 0, 0.102], rpy: [0, 0, 0]}
        length: 0.01
        radius: 0.04
  - name: panda_link8
  - name: panda_hand
    inertial:
      origin: {xyz: [-0.01, 0, 0.03], rpy: [0, 0, 0]}
      mass: 0.96
      inertia: [0.001, 0, 0, 0.0025, 0, 0.0017]
    visual:
      - type: cylinder
        origin: {xyz: [0, 0, 0.0042], rpy: [0, 0, 0]}
        length: 0.0084
        radius: 0.04
      - type: box
        origin: {xyz: [0, 0, 0.0334], rpy: [0, 0, 0]}
        size: [0.06, 0.2, 0.05]
  - name: panda_hand_tcp
  - name: panda_leftfinger
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 0.015
      inertia: [2.375e-06, 0, 0, 2.375e-06, 0, 7.5e-07]
    visual:
      - type: box
        origin: {xyz: [0, 0.0185, 0.011], rpy: [0, 0, 0]}
        size: [0.022, 0.015, 0.02]
      - type: box
        origin: {xyz: [0, 0.0068, 0.0022], rpy: [0, 0, 0]}
        size: [0.022, 0.0088, 0.0038]
      - type: box
        origin: {xyz: [0, 0.0159, 0.02835], rpy: [0.523598775598299, 0, 0]}
        size: [0.0175, 0.007, 0.0235]
      - type: box
        origin: {xyz: [0, 0.00758, 0.04525], rpy: [0, 0, 0]}
        size: [0.0175, 0.0152, 0.0185]
  - name: panda_rightfinger
    inertial:
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      mass: 0.015
      inertia: [2.375e-06, 0, 0, 2.375e-06, 0, 7.5e-07]
    visual:
      - type: box
        origin: {xyz: [0, -0.0185, 0.011], rpy: [0, 0, 0]}
        size: [0.022, 0.015, 0.02]
      - type: box
        origin: {xyz: [0, -0.0068, 0.0022], rpy: [0, 0, 0]}
        size: [0.022, 0.0088, 0.0038]
      - type: box
        origin: {xyz: [0, -0.0159, 0.02835], rpy: [-0.523598775598299, 0, 0]}
        size: [0.0175, 0.007, 0.0235]
      - type: box
        origin: {xyz: [0, -0.00758, 0.04525], rpy: [0, 0, 0]}
        size: [0.0175, 0.0152, 0.0185]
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
    type: prismatic
    parent: panda_hand
    child: panda_leftfinger
    origin: {xyz: [0, 0, 0.0584], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: 0, upper: 0.04, velocity: 0.2, effort: 100}
  - name: panda_finger_joint2
    type: prismatic
    parent: panda_hand
    child: panda_rightfinger
    origin: {xyz: [0, 0, 0.0584], rpy: [0, 0, 0]}
    axis: [0, -1, 0]
    limits: {lower: 0, upper: 0.04, velocity: 0.2, effort: 100}
    mimic: {joint: panda_finger_joint1, multiplier: 1, offset: 0}
  - name: panda_hand_joint
    type: fixed
    parent: panda_link8
    child: panda_hand
    origin: {xyz: [0, 0, 0], rpy: [0, 0, -0.785398163397448]}
configurations:
  ready: {panda_joint1: 0, panda_joint2: -0.785398163397448, panda_joint3: 0, panda_joint4: -2.356194490192345, panda_joint5: 0, panda_joint6: 1.5707963267948966, panda_joint7: 0.785398163397448}
