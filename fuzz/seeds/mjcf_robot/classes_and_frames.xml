<mujoco model="classes">
  <compiler angle="radian" eulerseq="zYx" autolimits="true" boundmass="0.01" boundinertia="1e-6"/>
  <option gravity="0 0 -9.81"/>
  <default>
    <joint damping="0.1"/>
    <geom density="1000"/>
    <default class="light">
      <geom density="300" type="box" size="0.05 0.04 0.03"/>
      <default class="spring"><joint stiffness="2" armature="0.01"/></default>
    </default>
  </default>
  <worldbody>
    <site name="origin" pos="0 0 0"/>
    <body name="a" pos="0 0 0.2" quat="0.9 0.1 0.2 0.3" childclass="light">
      <joint name="j1" axis="0 0 1" range="-2 2"/>
      <geom pos="0.1 0 0"/>
      <frame pos="0.2 0 0" zaxis="0 1 1">
        <body name="b" xyaxes="0 1 0 -1 0 0">
          <joint name="j2" class="spring" type="slide" axis="1 0 0" range="-0.1 0.3" ref="0.05"/>
          <joint name="j3" axis="0 1 0" pos="0.05 0 0"/>
          <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.02"/>
          <geom type="ellipsoid" size="0.03 0.02 0.01" axisangle="1 0 0 0.5"/>
          <site name="tip" pos="0.2 0 0" euler="0.1 0.2 0.3"/>
        </body>
      </frame>
    </body>
  </worldbody>
  <actuator>
    <motor joint="j1" gear="50" forcerange="-2 2"/>
    <position joint="j3" kp="10"/>
  </actuator>
</mujoco>
