<robot name="r">
<link name="base"/>
<link name="l1"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l2"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="l3"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="c" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/><dynamics damping="0.1" friction="0.2"/></joint>
<joint name="p" type="prismatic"><parent link="l1"/><child link="l2"/><axis xyz="1 0 0"/><limit lower="0" upper="1" effort="10" velocity="1"/></joint>
<joint name="m" type="prismatic"><parent link="l1"/><child link="l3"/><axis xyz="-1 0 0"/><mimic joint="p" multiplier="1"/><limit lower="0" upper="1" effort="10" velocity="1"/></joint>
</robot>
