<!-- The scene around one robot: floor, walls and people. genem.sim.render.mjcf fills in the
     placeholders below with wall boxes, the robot fragment and one person fragment per person.
     Everything is posed kinematically (qpos / mocap, then mj_forward); nothing collides or falls. -->
<mujoco model="genem_$name">
  <compiler angle="radian"/>
  <option>
    <flag contact="disable" gravity="disable"/>
  </option>
  <visual>
    <!-- Shadows and multisampling cost several times the frame time on software GL (llvmpipe). -->
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.42 0.42 0.42" diffuse="0.5 0.5 0.5" specular="0.05 0.05 0.05"/>
    <rgba haze="0.85 0.88 0.92 1"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.93 0.95 0.98" rgb2="0.72 0.78 0.86" width="16" height="16"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.84 0.84 0.82" rgb2="0.70 0.72 0.74" width="64" height="64"/>
    <!-- texuniform: the repeat is per metre, so each checker square is 1 m. -->
    <material name="floor" texture="floor" texrepeat="0.5 0.5" texuniform="true"/>
    <material name="light" emission="1" rgba="0.5 0.5 0.5 1"/>
    <material name="eye" emission="0.7"/>
    <material name="wall" rgba="0.55 0.5 0.62 0.55"/>
  </asset>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <light directional="true" pos="0 0 6" dir="0.25 0.35 -1" diffuse="0.55 0.55 0.55" castshadow="false"/>
    <!-- The third size is the spacing of the grid the plane is drawn with: 0.1 m made 360k quads and
         tripled the frame time; the 1 m squares come from the texture, not from this grid. -->
    <geom name="floor" type="plane" size="30 30 3" material="floor"/>
$walls
$robot
$people
  </worldbody>
</mujoco>
