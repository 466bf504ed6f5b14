<!-- Reachy Mini on a small round table: a foot, a body that turns (body_yaw), a head on the Stewart platform
     (head_z slide, then head_yaw / head_pitch / head_roll: yaw relative to the body, + pitch looks down, + roll
     tilts to its right shoulder) and two antennas whose hinges take the SDK's angles (left + and right - swing out).
     Joints are named as the trajectory channels, so rendering copies each channel into its joint.
     Sizes follow pollen-robotics/reachy_mini's MJCF and data sheet (about 28 cm tall, 16 cm across the head);
     the shapes are simple primitives, not its meshes. -->
<body name="robot" pos="0 0 0.75">
  <freejoint name="robot_root"/>
  <geom name="table_top" type="cylinder" size="0.32 0.015" pos="0 0 -0.015" rgba="0.62 0.47 0.33 1"/>
  <geom name="table_leg" type="cylinder" size="0.035 0.36" pos="0 0 -0.39" rgba="0.35 0.3 0.27 1"/>
  <geom name="table_foot" type="cylinder" size="0.2 0.012" pos="0 0 -0.738" rgba="0.35 0.3 0.27 1"/>
  <geom name="foot" type="cylinder" size="0.08 0.012" pos="0 0 0.012" rgba="0.2 0.2 0.22 1"/>
  <body name="torso" pos="0 0 0.024">
    <joint name="body_yaw" type="hinge" axis="0 0 1"/>
    <geom name="body" type="cylinder" size="0.07 0.05" pos="0 0 0.05" rgba="0.95 0.95 0.93 1"/>
    <geom name="body_top" type="cylinder" size="0.062 0.008" pos="0 0 0.108" rgba="0.22 0.22 0.25 1"/>
    <geom name="speaker" type="cylinder" size="0.025 0.003" pos="0.068 0 0.05" euler="0 1.5708 0"
          rgba="0.3 0.3 0.33 1"/>
    <body name="platform" pos="0 0 0.116">
      <joint name="head_z" type="slide" axis="0 0 1"/>
      <geom name="stewart_rod_1" type="capsule" size="0.004" fromto="0.03 0.02 0 0.02 0.01 0.045" rgba="0.5 0.5 0.55 1"/>
      <geom name="stewart_rod_2" type="capsule" size="0.004" fromto="-0.03 0.02 0 -0.02 0.01 0.045" rgba="0.5 0.5 0.55 1"/>
      <geom name="stewart_rod_3" type="capsule" size="0.004" fromto="0 -0.035 0 0 -0.02 0.045" rgba="0.5 0.5 0.55 1"/>
      <body name="head_turn" pos="0 0 0.05">
        <joint name="head_yaw" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
        <body name="head_nod">
          <joint name="head_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
          <body name="head" pos="0 0 0.045">
            <joint name="head_roll" type="hinge" axis="1 0 0"/>
            <geom name="head_shell" type="ellipsoid" size="0.065 0.085 0.055" rgba="0.96 0.96 0.94 1"/>
            <geom name="face" type="box" size="0.004 0.07 0.028" pos="0.058 0 0.004" rgba="0.08 0.09 0.12 1"/>
            <geom name="eye_left" type="cylinder" size="0.02 0.006" pos="0.062 0.032 0.006" euler="0 1.5708 0"
                  material="eye" rgba="0.15 0.2 0.3 1"/>
            <geom name="eye_right" type="cylinder" size="0.02 0.006" pos="0.062 -0.032 0.006" euler="0 1.5708 0"
                  material="eye" rgba="0.15 0.2 0.3 1"/>
            <body name="antenna_left_link" pos="-0.015 0.035 0.05">
              <joint name="antenna_left" type="hinge" axis="-1 0 0"/>
              <geom name="antenna_left" type="capsule" size="0.003" fromto="0 0 0 0 0 0.11" rgba="0.15 0.15 0.17 1"/>
              <geom name="antenna_left_tip" type="sphere" size="0.007" pos="0 0 0.112" rgba="0.15 0.15 0.17 1"/>
            </body>
            <body name="antenna_right_link" pos="-0.015 -0.035 0.05">
              <joint name="antenna_right" type="hinge" axis="-1 0 0"/>
              <geom name="antenna_right" type="capsule" size="0.003" fromto="0 0 0 0 0 0.11" rgba="0.15 0.15 0.17 1"/>
              <geom name="antenna_right_tip" type="sphere" size="0.007" pos="0 0 0.112" rgba="0.15 0.15 0.17 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</body>
