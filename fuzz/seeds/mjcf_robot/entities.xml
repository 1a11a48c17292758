<?xml version="1.0"?>
<!DOCTYPE mujoco [
  <!ENTITY mass "<inertial pos='0 0 0.1' mass='1' diaginertia='0.01 0.01 0.01'/>">
]>
<mujoco model="entities">
  <worldbody>
    <body name="a"><joint name="j1" axis="0 1 0"/>&mass;
      <body name="b" pos="0 0 0.5"><joint name="j2" axis="1 0 0" limited="true" range="-90 90"/>&mass;</body>
    </body>
  </worldbody>
</mujoco>
