<!-- Mobile robot: wheeled base, torso, and a head on pan (+ left) and tilt (+ down) hinges.
     Geoms named light* are the light strip, coloured each frame from light_r/g/b. -->
<body name="robot">
  <freejoint name="robot_root"/>
  <geom name="bumper" type="cylinder" size="0.305 0.035" pos="0 0 0.05" rgba="0.12 0.12 0.14 1"/>
  <geom name="base" type="cylinder" size="0.3 0.12" pos="0 0 0.2" rgba="0.3 0.33 0.38 1"/>
  <geom name="base_front" type="box" size="0.03 0.1 0.012" pos="0.26 0 0.325" rgba="0.1 0.1 0.12 1"/>
  <geom name="torso" type="cylinder" size="0.11 0.33" pos="0 0 0.65" rgba="0.9 0.9 0.88 1"/>
  <body name="neck" pos="0 0 0.98">
    <joint name="head_pan" type="hinge" axis="0 0 1"/>
    <geom name="neck" type="cylinder" size="0.05 0.06" pos="0 0 0.04" rgba="0.25 0.25 0.28 1"/>
    <body name="head" pos="0 0 0.19">
      <joint name="head_tilt" type="hinge" axis="0 1 0"/>
      <geom name="head" type="box" size="0.12 0.16 0.1" rgba="0.94 0.94 0.92 1"/>
      <geom name="face" type="box" size="0.006 0.14 0.055" pos="0.12 0 -0.02" rgba="0.07 0.08 0.11 1"/>
      <geom name="eye_l" type="sphere" size="0.028" pos="0.12 0.06 -0.02" material="eye" rgba="0.45 0.85 1 1"/>
      <geom name="eye_r" type="sphere" size="0.028" pos="0.12 -0.06 -0.02" material="eye" rgba="0.45 0.85 1 1"/>
      <geom name="light_strip" type="box" size="0.127 0.167 0.03" pos="0 0 0.058" material="light"
            rgba="0.25 0.25 0.25 1"/>
    </body>
  </body>
</body>
