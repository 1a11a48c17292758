<robot name="r">
<link name="base"/>
<link name="l1"><inertial><mass value="1e300"/><origin xyz="1e10 0 0"/><inertia ixx="1e308" ixy="1e308" ixz="0" iyy="1e308" iyz="0" izz="1e308"/></inertial></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>
