<!-- A person: legs that swing when walking, torso, head with a nose (heading), and a right arm that
     raises to wave. The name prefix and shirt colour are filled in per person. -->
<body name="$id">
  <freejoint name="${id}_root"/>
  <body name="${id}_leg_l" pos="0 0.09 0.9">
    <joint name="${id}_leg_l" type="hinge" axis="0 1 0"/>
    <geom type="capsule" fromto="0 0 0 0 0 -0.83" size="0.065" rgba="0.22 0.24 0.32 1"/>
  </body>
  <body name="${id}_leg_r" pos="0 -0.09 0.9">
    <joint name="${id}_leg_r" type="hinge" axis="0 1 0"/>
    <geom type="capsule" fromto="0 0 0 0 0 -0.83" size="0.065" rgba="0.22 0.24 0.32 1"/>
  </body>
  <geom type="capsule" fromto="0 0 0.98 0 0 1.36" size="0.16" rgba="$shirt"/>
  <geom type="sphere" size="0.115" pos="0 0 1.63" rgba="0.93 0.76 0.62 1"/>
  <geom type="sphere" size="0.03" pos="0.11 0 1.63" rgba="0.85 0.62 0.5 1"/>
  <geom type="capsule" fromto="0 0.22 1.44 0 0.23 0.9" size="0.045" rgba="$shirt"/>
  <body name="${id}_arm_r" pos="0 -0.22 1.44">
    <joint name="${id}_arm_r" type="hinge" axis="1 0 0"/>
    <geom type="capsule" fromto="0 0 0 0 -0.01 -0.54" size="0.045" rgba="$shirt"/>
    <geom type="sphere" size="0.05" pos="0 -0.01 -0.6" rgba="0.93 0.76 0.62 1"/>
  </body>
</body>
