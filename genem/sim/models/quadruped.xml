<!-- Quadruped: a box body posed by its free joint (height, pitch, roll, yaw), and legs made of
     mocap thigh and shin capsules placed each frame by two-link IK between the hip sites and the feet.
     Geoms named light* are the body LEDs. -->
<body name="robot">
  <freejoint name="robot_root"/>
  <geom name="body" type="box" size="0.42 0.15 0.085" rgba="0.95 0.76 0.12 1"/>
  <geom name="belly" type="box" size="0.36 0.12 0.02" pos="0 0 -0.09" rgba="0.15 0.15 0.17 1"/>
  <geom name="face" type="box" size="0.04 0.13 0.065" pos="0.44 0 0" rgba="0.12 0.12 0.14 1"/>
  <geom name="eye_l" type="sphere" size="0.024" pos="0.48 0.06 0.015" material="eye" rgba="0.45 0.85 1 1"/>
  <geom name="eye_r" type="sphere" size="0.024" pos="0.48 -0.06 0.015" material="eye" rgba="0.45 0.85 1 1"/>
  <geom name="light_top" type="box" size="0.22 0.07 0.006" pos="0.05 0 0.088" material="light" rgba="0.25 0.25 0.25 1"/>
  <geom name="light_left" type="box" size="0.3 0.005 0.025" pos="0 0.152 0.02" material="light" rgba="0.25 0.25 0.25 1"/>
  <geom name="light_right" type="box" size="0.3 0.005 0.025" pos="0 -0.152 0.02" material="light" rgba="0.25 0.25 0.25 1"/>
  <geom name="hip_fl" type="sphere" size="0.06" pos="0.34 0.13 -0.06" rgba="0.15 0.15 0.17 1"/>
  <geom name="hip_fr" type="sphere" size="0.06" pos="0.34 -0.13 -0.06" rgba="0.15 0.15 0.17 1"/>
  <geom name="hip_hl" type="sphere" size="0.06" pos="-0.34 0.13 -0.06" rgba="0.15 0.15 0.17 1"/>
  <geom name="hip_hr" type="sphere" size="0.06" pos="-0.34 -0.13 -0.06" rgba="0.15 0.15 0.17 1"/>
  <site name="hip_fl" pos="0.34 0.13 -0.06"/>
  <site name="hip_fr" pos="0.34 -0.13 -0.06"/>
  <site name="hip_hl" pos="-0.34 0.13 -0.06"/>
  <site name="hip_hr" pos="-0.34 -0.13 -0.06"/>
</body>
<!-- Segment capsules lie along their body's z axis; their length is 2 * half-length (size[1]). -->
<body name="thigh_fl" mocap="true"><geom type="capsule" size="0.045 0.15" rgba="0.2 0.2 0.22 1"/></body>
<body name="shin_fl" mocap="true"><geom type="capsule" size="0.035 0.15" rgba="0.28 0.28 0.3 1"/></body>
<body name="thigh_fr" mocap="true"><geom type="capsule" size="0.045 0.15" rgba="0.2 0.2 0.22 1"/></body>
<body name="shin_fr" mocap="true"><geom type="capsule" size="0.035 0.15" rgba="0.28 0.28 0.3 1"/></body>
<body name="thigh_hl" mocap="true"><geom type="capsule" size="0.045 0.15" rgba="0.2 0.2 0.22 1"/></body>
<body name="shin_hl" mocap="true"><geom type="capsule" size="0.035 0.15" rgba="0.28 0.28 0.3 1"/></body>
<body name="thigh_hr" mocap="true"><geom type="capsule" size="0.045 0.15" rgba="0.2 0.2 0.22 1"/></body>
<body name="shin_hr" mocap="true"><geom type="capsule" size="0.035 0.15" rgba="0.28 0.28 0.3 1"/></body>
