<!-- A MuJoCo model (MJCF) of a 4-axis arm, read by scara as MuJoCo's
     compiler reads it: `scara-cli info examples/arm.xml`.
     Angles in degrees (MJCF's default); the links' inertias from their
     geoms (aluminium, 2700 kg/m³); the wrist a body of two joints. -->
<mujoco model="arm">
  <compiler angle="degree" eulerseq="xyz"/>
  <option gravity="0 0 -9.81"/>
  <default>
    <joint damping="0.5" armature="0.02" frictionloss="0.1"/>
    <geom density="2700"/>
    <default class="wrist">
      <joint damping="0.05" armature="0.002" frictionloss="0.01" range="-120 120"/>
    </default>
  </default>
  <worldbody>
    <body name="pedestal" pos="0 0 0.1">
      <joint name="waist" axis="0 0 1" range="-170 170"/>
      <geom type="cylinder" size="0.06 0.05"/>
      <body name="upper_arm" pos="0 0 0.08" euler="0 -90 0">
        <joint name="shoulder" axis="0 1 0" range="-90 90"/>
        <geom type="capsule" fromto="0 0 0 0.35 0 0" size="0.04"/>
        <body name="forearm" pos="0.35 0 0">
          <joint name="elbow" axis="0 1 0" range="-150 150"/>
          <geom type="box" size="0.15 0.03 0.025" pos="0.15 0 0"/>
          <body name="hand" pos="0.3 0 0" childclass="wrist">
            <joint name="wrist_pitch" axis="0 1 0"/>
            <joint name="wrist_roll" axis="1 0 0" pos="0.02 0 0"/>
            <inertial pos="0.04 0 0" mass="0.4" diaginertia="4e-4 3e-4 3e-4"/>
            <site name="tool" pos="0.1 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="waist" gear="100" ctrlrange="-1 1"/>
    <motor joint="shoulder" gear="120" ctrlrange="-1 1"/>
    <motor joint="elbow" gear="80" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
