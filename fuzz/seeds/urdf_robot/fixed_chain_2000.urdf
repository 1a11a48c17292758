<robot name="r">
<link name="base"/>
<link name="l1"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
<link name="f0"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj0" type="fixed"><parent link="l1"/><child link="f0"/></joint>
<link name="f1"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1" type="fixed"><parent link="f0"/><child link="f1"/></joint>
<link name="f2"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj2" type="fixed"><parent link="f1"/><child link="f2"/></joint>
<link name="f3"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj3" type="fixed"><parent link="f2"/><child link="f3"/></joint>
<link name="f4"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj4" type="fixed"><parent link="f3"/><child link="f4"/></joint>
<link name="f5"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj5" type="fixed"><parent link="f4"/><child link="f5"/></joint>
<link name="f6"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj6" type="fixed"><parent link="f5"/><child link="f6"/></joint>
<link name="f7"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj7" type="fixed"><parent link="f6"/><child link="f7"/></joint>
<link name="f8"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj8" type="fixed"><parent link="f7"/><child link="f8"/></joint>
<link name="f9"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj9" type="fixed"><parent link="f8"/><child link="f9"/></joint>
<link name="f10"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj10" type="fixed"><parent link="f9"/><child link="f10"/></joint>
<link name="f11"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj11" type="fixed"><parent link="f10"/><child link="f11"/></joint>
<link name="f12"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj12" type="fixed"><parent link="f11"/><child link="f12"/></joint>
<link name="f13"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj13" type="fixed"><parent link="f12"/><child link="f13"/></joint>
<link name="f14"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj14" type="fixed"><parent link="f13"/><child link="f14"/></joint>
<link name="f15"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj15" type="fixed"><parent link="f14"/><child link="f15"/></joint>
<link name="f16"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj16" type="fixed"><parent link="f15"/><child link="f16"/></joint>
<link name="f17"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj17" type="fixed"><parent link="f16"/><child link="f17"/></joint>
<link name="f18"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj18" type="fixed"><parent link="f17"/><child link="f18"/></joint>
<link name="f19"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj19" type="fixed"><parent link="f18"/><child link="f19"/></joint>
<link name="f20"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj20" type="fixed"><parent link="f19"/><child link="f20"/></joint>
<link name="f21"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj21" type="fixed"><parent link="f20"/><child link="f21"/></joint>
<link name="f22"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj22" type="fixed"><parent link="f21"/><child link="f22"/></joint>
<link name="f23"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj23" type="fixed"><parent link="f22"/><child link="f23"/></joint>
<link name="f24"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj24" type="fixed"><parent link="f23"/><child link="f24"/></joint>
<link name="f25"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj25" type="fixed"><parent link="f24"/><child link="f25"/></joint>
<link name="f26"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj26" type="fixed"><parent link="f25"/><child link="f26"/></joint>
<link name="f27"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj27" type="fixed"><parent link="f26"/><child link="f27"/></joint>
<link name="f28"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj28" type="fixed"><parent link="f27"/><child link="f28"/></joint>
<link name="f29"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj29" type="fixed"><parent link="f28"/><child link="f29"/></joint>
<link name="f30"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj30" type="fixed"><parent link="f29"/><child link="f30"/></joint>
<link name="f31"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj31" type="fixed"><parent link="f30"/><child link="f31"/></joint>
<link name="f32"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj32" type="fixed"><parent link="f31"/><child link="f32"/></joint>
<link name="f33"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj33" type="fixed"><parent link="f32"/><child link="f33"/></joint>
<link name="f34"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj34" type="fixed"><parent link="f33"/><child link="f34"/></joint>
<link name="f35"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj35" type="fixed"><parent link="f34"/><child link="f35"/></joint>
<link name="f36"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj36" type="fixed"><parent link="f35"/><child link="f36"/></joint>
<link name="f37"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj37" type="fixed"><parent link="f36"/><child link="f37"/></joint>
<link name="f38"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj38" type="fixed"><parent link="f37"/><child link="f38"/></joint>
<link name="f39"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj39" type="fixed"><parent link="f38"/><child link="f39"/></joint>
<link name="f40"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj40" type="fixed"><parent link="f39"/><child link="f40"/></joint>
<link name="f41"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj41" type="fixed"><parent link="f40"/><child link="f41"/></joint>
<link name="f42"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj42" type="fixed"><parent link="f41"/><child link="f42"/></joint>
<link name="f43"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj43" type="fixed"><parent link="f42"/><child link="f43"/></joint>
<link name="f44"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj44" type="fixed"><parent link="f43"/><child link="f44"/></joint>
<link name="f45"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj45" type="fixed"><parent link="f44"/><child link="f45"/></joint>
<link name="f46"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj46" type="fixed"><parent link="f45"/><child link="f46"/></joint>
<link name="f47"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj47" type="fixed"><parent link="f46"/><child link="f47"/></joint>
<link name="f48"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj48" type="fixed"><parent link="f47"/><child link="f48"/></joint>
<link name="f49"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj49" type="fixed"><parent link="f48"/><child link="f49"/></joint>
<link name="f50"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj50" type="fixed"><parent link="f49"/><child link="f50"/></joint>
<link name="f51"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj51" type="fixed"><parent link="f50"/><child link="f51"/></joint>
<link name="f52"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj52" type="fixed"><parent link="f51"/><child link="f52"/></joint>
<link name="f53"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj53" type="fixed"><parent link="f52"/><child link="f53"/></joint>
<link name="f54"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj54" type="fixed"><parent link="f53"/><child link="f54"/></joint>
<link name="f55"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj55" type="fixed"><parent link="f54"/><child link="f55"/></joint>
<link name="f56"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj56" type="fixed"><parent link="f55"/><child link="f56"/></joint>
<link name="f57"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj57" type="fixed"><parent link="f56"/><child link="f57"/></joint>
<link name="f58"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj58" type="fixed"><parent link="f57"/><child link="f58"/></joint>
<link name="f59"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj59" type="fixed"><parent link="f58"/><child link="f59"/></joint>
<link name="f60"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj60" type="fixed"><parent link="f59"/><child link="f60"/></joint>
<link name="f61"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj61" type="fixed"><parent link="f60"/><child link="f61"/></joint>
<link name="f62"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj62" type="fixed"><parent link="f61"/><child link="f62"/></joint>
<link name="f63"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj63" type="fixed"><parent link="f62"/><child link="f63"/></joint>
<link name="f64"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj64" type="fixed"><parent link="f63"/><child link="f64"/></joint>
<link name="f65"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj65" type="fixed"><parent link="f64"/><child link="f65"/></joint>
<link name="f66"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj66" type="fixed"><parent link="f65"/><child link="f66"/></joint>
<link name="f67"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj67" type="fixed"><parent link="f66"/><child link="f67"/></joint>
<link name="f68"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj68" type="fixed"><parent link="f67"/><child link="f68"/></joint>
<link name="f69"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj69" type="fixed"><parent link="f68"/><child link="f69"/></joint>
<link name="f70"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj70" type="fixed"><parent link="f69"/><child link="f70"/></joint>
<link name="f71"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj71" type="fixed"><parent link="f70"/><child link="f71"/></joint>
<link name="f72"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj72" type="fixed"><parent link="f71"/><child link="f72"/></joint>
<link name="f73"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj73" type="fixed"><parent link="f72"/><child link="f73"/></joint>
<link name="f74"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj74" type="fixed"><parent link="f73"/><child link="f74"/></joint>
<link name="f75"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj75" type="fixed"><parent link="f74"/><child link="f75"/></joint>
<link name="f76"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj76" type="fixed"><parent link="f75"/><child link="f76"/></joint>
<link name="f77"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj77" type="fixed"><parent link="f76"/><child link="f77"/></joint>
<link name="f78"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj78" type="fixed"><parent link="f77"/><child link="f78"/></joint>
<link name="f79"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj79" type="fixed"><parent link="f78"/><child link="f79"/></joint>
<link name="f80"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj80" type="fixed"><parent link="f79"/><child link="f80"/></joint>
<link name="f81"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj81" type="fixed"><parent link="f80"/><child link="f81"/></joint>
<link name="f82"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj82" type="fixed"><parent link="f81"/><child link="f82"/></joint>
<link name="f83"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj83" type="fixed"><parent link="f82"/><child link="f83"/></joint>
<link name="f84"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj84" type="fixed"><parent link="f83"/><child link="f84"/></joint>
<link name="f85"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj85" type="fixed"><parent link="f84"/><child link="f85"/></joint>
<link name="f86"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj86" type="fixed"><parent link="f85"/><child link="f86"/></joint>
<link name="f87"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj87" type="fixed"><parent link="f86"/><child link="f87"/></joint>
<link name="f88"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj88" type="fixed"><parent link="f87"/><child link="f88"/></joint>
<link name="f89"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj89" type="fixed"><parent link="f88"/><child link="f89"/></joint>
<link name="f90"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj90" type="fixed"><parent link="f89"/><child link="f90"/></joint>
<link name="f91"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj91" type="fixed"><parent link="f90"/><child link="f91"/></joint>
<link name="f92"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj92" type="fixed"><parent link="f91"/><child link="f92"/></joint>
<link name="f93"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj93" type="fixed"><parent link="f92"/><child link="f93"/></joint>
<link name="f94"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj94" type="fixed"><parent link="f93"/><child link="f94"/></joint>
<link name="f95"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj95" type="fixed"><parent link="f94"/><child link="f95"/></joint>
<link name="f96"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj96" type="fixed"><parent link="f95"/><child link="f96"/></joint>
<link name="f97"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj97" type="fixed"><parent link="f96"/><child link="f97"/></joint>
<link name="f98"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj98" type="fixed"><parent link="f97"/><child link="f98"/></joint>
<link name="f99"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj99" type="fixed"><parent link="f98"/><child link="f99"/></joint>
<link name="f100"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj100" type="fixed"><parent link="f99"/><child link="f100"/></joint>
<link name="f101"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj101" type="fixed"><parent link="f100"/><child link="f101"/></joint>
<link name="f102"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj102" type="fixed"><parent link="f101"/><child link="f102"/></joint>
<link name="f103"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj103" type="fixed"><parent link="f102"/><child link="f103"/></joint>
<link name="f104"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj104" type="fixed"><parent link="f103"/><child link="f104"/></joint>
<link name="f105"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj105" type="fixed"><parent link="f104"/><child link="f105"/></joint>
<link name="f106"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj106" type="fixed"><parent link="f105"/><child link="f106"/></joint>
<link name="f107"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj107" type="fixed"><parent link="f106"/><child link="f107"/></joint>
<link name="f108"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj108" type="fixed"><parent link="f107"/><child link="f108"/></joint>
<link name="f109"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj109" type="fixed"><parent link="f108"/><child link="f109"/></joint>
<link name="f110"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj110" type="fixed"><parent link="f109"/><child link="f110"/></joint>
<link name="f111"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj111" type="fixed"><parent link="f110"/><child link="f111"/></joint>
<link name="f112"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj112" type="fixed"><parent link="f111"/><child link="f112"/></joint>
<link name="f113"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj113" type="fixed"><parent link="f112"/><child link="f113"/></joint>
<link name="f114"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj114" type="fixed"><parent link="f113"/><child link="f114"/></joint>
<link name="f115"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj115" type="fixed"><parent link="f114"/><child link="f115"/></joint>
<link name="f116"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj116" type="fixed"><parent link="f115"/><child link="f116"/></joint>
<link name="f117"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj117" type="fixed"><parent link="f116"/><child link="f117"/></joint>
<link name="f118"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj118" type="fixed"><parent link="f117"/><child link="f118"/></joint>
<link name="f119"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj119" type="fixed"><parent link="f118"/><child link="f119"/></joint>
<link name="f120"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj120" type="fixed"><parent link="f119"/><child link="f120"/></joint>
<link name="f121"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj121" type="fixed"><parent link="f120"/><child link="f121"/></joint>
<link name="f122"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj122" type="fixed"><parent link="f121"/><child link="f122"/></joint>
<link name="f123"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj123" type="fixed"><parent link="f122"/><child link="f123"/></joint>
<link name="f124"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj124" type="fixed"><parent link="f123"/><child link="f124"/></joint>
<link name="f125"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj125" type="fixed"><parent link="f124"/><child link="f125"/></joint>
<link name="f126"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj126" type="fixed"><parent link="f125"/><child link="f126"/></joint>
<link name="f127"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj127" type="fixed"><parent link="f126"/><child link="f127"/></joint>
<link name="f128"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj128" type="fixed"><parent link="f127"/><child link="f128"/></joint>
<link name="f129"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj129" type="fixed"><parent link="f128"/><child link="f129"/></joint>
<link name="f130"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj130" type="fixed"><parent link="f129"/><child link="f130"/></joint>
<link name="f131"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj131" type="fixed"><parent link="f130"/><child link="f131"/></joint>
<link name="f132"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj132" type="fixed"><parent link="f131"/><child link="f132"/></joint>
<link name="f133"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj133" type="fixed"><parent link="f132"/><child link="f133"/></joint>
<link name="f134"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj134" type="fixed"><parent link="f133"/><child link="f134"/></joint>
<link name="f135"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj135" type="fixed"><parent link="f134"/><child link="f135"/></joint>
<link name="f136"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj136" type="fixed"><parent link="f135"/><child link="f136"/></joint>
<link name="f137"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj137" type="fixed"><parent link="f136"/><child link="f137"/></joint>
<link name="f138"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj138" type="fixed"><parent link="f137"/><child link="f138"/></joint>
<link name="f139"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj139" type="fixed"><parent link="f138"/><child link="f139"/></joint>
<link name="f140"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj140" type="fixed"><parent link="f139"/><child link="f140"/></joint>
<link name="f141"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj141" type="fixed"><parent link="f140"/><child link="f141"/></joint>
<link name="f142"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj142" type="fixed"><parent link="f141"/><child link="f142"/></joint>
<link name="f143"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj143" type="fixed"><parent link="f142"/><child link="f143"/></joint>
<link name="f144"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj144" type="fixed"><parent link="f143"/><child link="f144"/></joint>
<link name="f145"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj145" type="fixed"><parent link="f144"/><child link="f145"/></joint>
<link name="f146"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj146" type="fixed"><parent link="f145"/><child link="f146"/></joint>
<link name="f147"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj147" type="fixed"><parent link="f146"/><child link="f147"/></joint>
<link name="f148"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj148" type="fixed"><parent link="f147"/><child link="f148"/></joint>
<link name="f149"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj149" type="fixed"><parent link="f148"/><child link="f149"/></joint>
<link name="f150"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj150" type="fixed"><parent link="f149"/><child link="f150"/></joint>
<link name="f151"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj151" type="fixed"><parent link="f150"/><child link="f151"/></joint>
<link name="f152"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj152" type="fixed"><parent link="f151"/><child link="f152"/></joint>
<link name="f153"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj153" type="fixed"><parent link="f152"/><child link="f153"/></joint>
<link name="f154"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj154" type="fixed"><parent link="f153"/><child link="f154"/></joint>
<link name="f155"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj155" type="fixed"><parent link="f154"/><child link="f155"/></joint>
<link name="f156"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj156" type="fixed"><parent link="f155"/><child link="f156"/></joint>
<link name="f157"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj157" type="fixed"><parent link="f156"/><child link="f157"/></joint>
<link name="f158"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj158" type="fixed"><parent link="f157"/><child link="f158"/></joint>
<link name="f159"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj159" type="fixed"><parent link="f158"/><child link="f159"/></joint>
<link name="f160"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj160" type="fixed"><parent link="f159"/><child link="f160"/></joint>
<link name="f161"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj161" type="fixed"><parent link="f160"/><child link="f161"/></joint>
<link name="f162"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj162" type="fixed"><parent link="f161"/><child link="f162"/></joint>
<link name="f163"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj163" type="fixed"><parent link="f162"/><child link="f163"/></joint>
<link name="f164"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj164" type="fixed"><parent link="f163"/><child link="f164"/></joint>
<link name="f165"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj165" type="fixed"><parent link="f164"/><child link="f165"/></joint>
<link name="f166"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj166" type="fixed"><parent link="f165"/><child link="f166"/></joint>
<link name="f167"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj167" type="fixed"><parent link="f166"/><child link="f167"/></joint>
<link name="f168"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj168" type="fixed"><parent link="f167"/><child link="f168"/></joint>
<link name="f169"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj169" type="fixed"><parent link="f168"/><child link="f169"/></joint>
<link name="f170"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj170" type="fixed"><parent link="f169"/><child link="f170"/></joint>
<link name="f171"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj171" type="fixed"><parent link="f170"/><child link="f171"/></joint>
<link name="f172"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj172" type="fixed"><parent link="f171"/><child link="f172"/></joint>
<link name="f173"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj173" type="fixed"><parent link="f172"/><child link="f173"/></joint>
<link name="f174"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj174" type="fixed"><parent link="f173"/><child link="f174"/></joint>
<link name="f175"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj175" type="fixed"><parent link="f174"/><child link="f175"/></joint>
<link name="f176"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj176" type="fixed"><parent link="f175"/><child link="f176"/></joint>
<link name="f177"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj177" type="fixed"><parent link="f176"/><child link="f177"/></joint>
<link name="f178"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj178" type="fixed"><parent link="f177"/><child link="f178"/></joint>
<link name="f179"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj179" type="fixed"><parent link="f178"/><child link="f179"/></joint>
<link name="f180"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj180" type="fixed"><parent link="f179"/><child link="f180"/></joint>
<link name="f181"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj181" type="fixed"><parent link="f180"/><child link="f181"/></joint>
<link name="f182"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj182" type="fixed"><parent link="f181"/><child link="f182"/></joint>
<link name="f183"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj183" type="fixed"><parent link="f182"/><child link="f183"/></joint>
<link name="f184"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj184" type="fixed"><parent link="f183"/><child link="f184"/></joint>
<link name="f185"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj185" type="fixed"><parent link="f184"/><child link="f185"/></joint>
<link name="f186"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj186" type="fixed"><parent link="f185"/><child link="f186"/></joint>
<link name="f187"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj187" type="fixed"><parent link="f186"/><child link="f187"/></joint>
<link name="f188"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj188" type="fixed"><parent link="f187"/><child link="f188"/></joint>
<link name="f189"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj189" type="fixed"><parent link="f188"/><child link="f189"/></joint>
<link name="f190"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj190" type="fixed"><parent link="f189"/><child link="f190"/></joint>
<link name="f191"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj191" type="fixed"><parent link="f190"/><child link="f191"/></joint>
<link name="f192"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj192" type="fixed"><parent link="f191"/><child link="f192"/></joint>
<link name="f193"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj193" type="fixed"><parent link="f192"/><child link="f193"/></joint>
<link name="f194"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj194" type="fixed"><parent link="f193"/><child link="f194"/></joint>
<link name="f195"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj195" type="fixed"><parent link="f194"/><child link="f195"/></joint>
<link name="f196"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj196" type="fixed"><parent link="f195"/><child link="f196"/></joint>
<link name="f197"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj197" type="fixed"><parent link="f196"/><child link="f197"/></joint>
<link name="f198"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj198" type="fixed"><parent link="f197"/><child link="f198"/></joint>
<link name="f199"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj199" type="fixed"><parent link="f198"/><child link="f199"/></joint>
<link name="f200"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj200" type="fixed"><parent link="f199"/><child link="f200"/></joint>
<link name="f201"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj201" type="fixed"><parent link="f200"/><child link="f201"/></joint>
<link name="f202"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj202" type="fixed"><parent link="f201"/><child link="f202"/></joint>
<link name="f203"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj203" type="fixed"><parent link="f202"/><child link="f203"/></joint>
<link name="f204"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj204" type="fixed"><parent link="f203"/><child link="f204"/></joint>
<link name="f205"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj205" type="fixed"><parent link="f204"/><child link="f205"/></joint>
<link name="f206"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj206" type="fixed"><parent link="f205"/><child link="f206"/></joint>
<link name="f207"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj207" type="fixed"><parent link="f206"/><child link="f207"/></joint>
<link name="f208"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj208" type="fixed"><parent link="f207"/><child link="f208"/></joint>
<link name="f209"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj209" type="fixed"><parent link="f208"/><child link="f209"/></joint>
<link name="f210"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj210" type="fixed"><parent link="f209"/><child link="f210"/></joint>
<link name="f211"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj211" type="fixed"><parent link="f210"/><child link="f211"/></joint>
<link name="f212"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj212" type="fixed"><parent link="f211"/><child link="f212"/></joint>
<link name="f213"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj213" type="fixed"><parent link="f212"/><child link="f213"/></joint>
<link name="f214"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj214" type="fixed"><parent link="f213"/><child link="f214"/></joint>
<link name="f215"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj215" type="fixed"><parent link="f214"/><child link="f215"/></joint>
<link name="f216"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj216" type="fixed"><parent link="f215"/><child link="f216"/></joint>
<link name="f217"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj217" type="fixed"><parent link="f216"/><child link="f217"/></joint>
<link name="f218"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj218" type="fixed"><parent link="f217"/><child link="f218"/></joint>
<link name="f219"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj219" type="fixed"><parent link="f218"/><child link="f219"/></joint>
<link name="f220"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj220" type="fixed"><parent link="f219"/><child link="f220"/></joint>
<link name="f221"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj221" type="fixed"><parent link="f220"/><child link="f221"/></joint>
<link name="f222"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj222" type="fixed"><parent link="f221"/><child link="f222"/></joint>
<link name="f223"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj223" type="fixed"><parent link="f222"/><child link="f223"/></joint>
<link name="f224"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj224" type="fixed"><parent link="f223"/><child link="f224"/></joint>
<link name="f225"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj225" type="fixed"><parent link="f224"/><child link="f225"/></joint>
<link name="f226"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj226" type="fixed"><parent link="f225"/><child link="f226"/></joint>
<link name="f227"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj227" type="fixed"><parent link="f226"/><child link="f227"/></joint>
<link name="f228"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj228" type="fixed"><parent link="f227"/><child link="f228"/></joint>
<link name="f229"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj229" type="fixed"><parent link="f228"/><child link="f229"/></joint>
<link name="f230"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj230" type="fixed"><parent link="f229"/><child link="f230"/></joint>
<link name="f231"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj231" type="fixed"><parent link="f230"/><child link="f231"/></joint>
<link name="f232"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj232" type="fixed"><parent link="f231"/><child link="f232"/></joint>
<link name="f233"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj233" type="fixed"><parent link="f232"/><child link="f233"/></joint>
<link name="f234"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj234" type="fixed"><parent link="f233"/><child link="f234"/></joint>
<link name="f235"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj235" type="fixed"><parent link="f234"/><child link="f235"/></joint>
<link name="f236"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj236" type="fixed"><parent link="f235"/><child link="f236"/></joint>
<link name="f237"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj237" type="fixed"><parent link="f236"/><child link="f237"/></joint>
<link name="f238"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj238" type="fixed"><parent link="f237"/><child link="f238"/></joint>
<link name="f239"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj239" type="fixed"><parent link="f238"/><child link="f239"/></joint>
<link name="f240"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj240" type="fixed"><parent link="f239"/><child link="f240"/></joint>
<link name="f241"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj241" type="fixed"><parent link="f240"/><child link="f241"/></joint>
<link name="f242"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj242" type="fixed"><parent link="f241"/><child link="f242"/></joint>
<link name="f243"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj243" type="fixed"><parent link="f242"/><child link="f243"/></joint>
<link name="f244"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj244" type="fixed"><parent link="f243"/><child link="f244"/></joint>
<link name="f245"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj245" type="fixed"><parent link="f244"/><child link="f245"/></joint>
<link name="f246"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj246" type="fixed"><parent link="f245"/><child link="f246"/></joint>
<link name="f247"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj247" type="fixed"><parent link="f246"/><child link="f247"/></joint>
<link name="f248"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj248" type="fixed"><parent link="f247"/><child link="f248"/></joint>
<link name="f249"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj249" type="fixed"><parent link="f248"/><child link="f249"/></joint>
<link name="f250"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj250" type="fixed"><parent link="f249"/><child link="f250"/></joint>
<link name="f251"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj251" type="fixed"><parent link="f250"/><child link="f251"/></joint>
<link name="f252"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj252" type="fixed"><parent link="f251"/><child link="f252"/></joint>
<link name="f253"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj253" type="fixed"><parent link="f252"/><child link="f253"/></joint>
<link name="f254"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj254" type="fixed"><parent link="f253"/><child link="f254"/></joint>
<link name="f255"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj255" type="fixed"><parent link="f254"/><child link="f255"/></joint>
<link name="f256"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj256" type="fixed"><parent link="f255"/><child link="f256"/></joint>
<link name="f257"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj257" type="fixed"><parent link="f256"/><child link="f257"/></joint>
<link name="f258"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj258" type="fixed"><parent link="f257"/><child link="f258"/></joint>
<link name="f259"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj259" type="fixed"><parent link="f258"/><child link="f259"/></joint>
<link name="f260"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj260" type="fixed"><parent link="f259"/><child link="f260"/></joint>
<link name="f261"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj261" type="fixed"><parent link="f260"/><child link="f261"/></joint>
<link name="f262"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj262" type="fixed"><parent link="f261"/><child link="f262"/></joint>
<link name="f263"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj263" type="fixed"><parent link="f262"/><child link="f263"/></joint>
<link name="f264"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj264" type="fixed"><parent link="f263"/><child link="f264"/></joint>
<link name="f265"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj265" type="fixed"><parent link="f264"/><child link="f265"/></joint>
<link name="f266"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj266" type="fixed"><parent link="f265"/><child link="f266"/></joint>
<link name="f267"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj267" type="fixed"><parent link="f266"/><child link="f267"/></joint>
<link name="f268"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj268" type="fixed"><parent link="f267"/><child link="f268"/></joint>
<link name="f269"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj269" type="fixed"><parent link="f268"/><child link="f269"/></joint>
<link name="f270"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj270" type="fixed"><parent link="f269"/><child link="f270"/></joint>
<link name="f271"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj271" type="fixed"><parent link="f270"/><child link="f271"/></joint>
<link name="f272"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj272" type="fixed"><parent link="f271"/><child link="f272"/></joint>
<link name="f273"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj273" type="fixed"><parent link="f272"/><child link="f273"/></joint>
<link name="f274"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj274" type="fixed"><parent link="f273"/><child link="f274"/></joint>
<link name="f275"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj275" type="fixed"><parent link="f274"/><child link="f275"/></joint>
<link name="f276"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj276" type="fixed"><parent link="f275"/><child link="f276"/></joint>
<link name="f277"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj277" type="fixed"><parent link="f276"/><child link="f277"/></joint>
<link name="f278"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj278" type="fixed"><parent link="f277"/><child link="f278"/></joint>
<link name="f279"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj279" type="fixed"><parent link="f278"/><child link="f279"/></joint>
<link name="f280"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj280" type="fixed"><parent link="f279"/><child link="f280"/></joint>
<link name="f281"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj281" type="fixed"><parent link="f280"/><child link="f281"/></joint>
<link name="f282"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj282" type="fixed"><parent link="f281"/><child link="f282"/></joint>
<link name="f283"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj283" type="fixed"><parent link="f282"/><child link="f283"/></joint>
<link name="f284"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj284" type="fixed"><parent link="f283"/><child link="f284"/></joint>
<link name="f285"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj285" type="fixed"><parent link="f284"/><child link="f285"/></joint>
<link name="f286"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj286" type="fixed"><parent link="f285"/><child link="f286"/></joint>
<link name="f287"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj287" type="fixed"><parent link="f286"/><child link="f287"/></joint>
<link name="f288"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj288" type="fixed"><parent link="f287"/><child link="f288"/></joint>
<link name="f289"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj289" type="fixed"><parent link="f288"/><child link="f289"/></joint>
<link name="f290"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj290" type="fixed"><parent link="f289"/><child link="f290"/></joint>
<link name="f291"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj291" type="fixed"><parent link="f290"/><child link="f291"/></joint>
<link name="f292"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj292" type="fixed"><parent link="f291"/><child link="f292"/></joint>
<link name="f293"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj293" type="fixed"><parent link="f292"/><child link="f293"/></joint>
<link name="f294"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj294" type="fixed"><parent link="f293"/><child link="f294"/></joint>
<link name="f295"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj295" type="fixed"><parent link="f294"/><child link="f295"/></joint>
<link name="f296"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj296" type="fixed"><parent link="f295"/><child link="f296"/></joint>
<link name="f297"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj297" type="fixed"><parent link="f296"/><child link="f297"/></joint>
<link name="f298"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj298" type="fixed"><parent link="f297"/><child link="f298"/></joint>
<link name="f299"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj299" type="fixed"><parent link="f298"/><child link="f299"/></joint>
<link name="f300"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj300" type="fixed"><parent link="f299"/><child link="f300"/></joint>
<link name="f301"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj301" type="fixed"><parent link="f300"/><child link="f301"/></joint>
<link name="f302"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj302" type="fixed"><parent link="f301"/><child link="f302"/></joint>
<link name="f303"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj303" type="fixed"><parent link="f302"/><child link="f303"/></joint>
<link name="f304"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj304" type="fixed"><parent link="f303"/><child link="f304"/></joint>
<link name="f305"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj305" type="fixed"><parent link="f304"/><child link="f305"/></joint>
<link name="f306"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj306" type="fixed"><parent link="f305"/><child link="f306"/></joint>
<link name="f307"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj307" type="fixed"><parent link="f306"/><child link="f307"/></joint>
<link name="f308"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj308" type="fixed"><parent link="f307"/><child link="f308"/></joint>
<link name="f309"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj309" type="fixed"><parent link="f308"/><child link="f309"/></joint>
<link name="f310"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj310" type="fixed"><parent link="f309"/><child link="f310"/></joint>
<link name="f311"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj311" type="fixed"><parent link="f310"/><child link="f311"/></joint>
<link name="f312"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj312" type="fixed"><parent link="f311"/><child link="f312"/></joint>
<link name="f313"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj313" type="fixed"><parent link="f312"/><child link="f313"/></joint>
<link name="f314"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj314" type="fixed"><parent link="f313"/><child link="f314"/></joint>
<link name="f315"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj315" type="fixed"><parent link="f314"/><child link="f315"/></joint>
<link name="f316"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj316" type="fixed"><parent link="f315"/><child link="f316"/></joint>
<link name="f317"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj317" type="fixed"><parent link="f316"/><child link="f317"/></joint>
<link name="f318"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj318" type="fixed"><parent link="f317"/><child link="f318"/></joint>
<link name="f319"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj319" type="fixed"><parent link="f318"/><child link="f319"/></joint>
<link name="f320"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj320" type="fixed"><parent link="f319"/><child link="f320"/></joint>
<link name="f321"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj321" type="fixed"><parent link="f320"/><child link="f321"/></joint>
<link name="f322"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj322" type="fixed"><parent link="f321"/><child link="f322"/></joint>
<link name="f323"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj323" type="fixed"><parent link="f322"/><child link="f323"/></joint>
<link name="f324"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj324" type="fixed"><parent link="f323"/><child link="f324"/></joint>
<link name="f325"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj325" type="fixed"><parent link="f324"/><child link="f325"/></joint>
<link name="f326"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj326" type="fixed"><parent link="f325"/><child link="f326"/></joint>
<link name="f327"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj327" type="fixed"><parent link="f326"/><child link="f327"/></joint>
<link name="f328"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj328" type="fixed"><parent link="f327"/><child link="f328"/></joint>
<link name="f329"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj329" type="fixed"><parent link="f328"/><child link="f329"/></joint>
<link name="f330"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj330" type="fixed"><parent link="f329"/><child link="f330"/></joint>
<link name="f331"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj331" type="fixed"><parent link="f330"/><child link="f331"/></joint>
<link name="f332"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj332" type="fixed"><parent link="f331"/><child link="f332"/></joint>
<link name="f333"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj333" type="fixed"><parent link="f332"/><child link="f333"/></joint>
<link name="f334"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj334" type="fixed"><parent link="f333"/><child link="f334"/></joint>
<link name="f335"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj335" type="fixed"><parent link="f334"/><child link="f335"/></joint>
<link name="f336"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj336" type="fixed"><parent link="f335"/><child link="f336"/></joint>
<link name="f337"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj337" type="fixed"><parent link="f336"/><child link="f337"/></joint>
<link name="f338"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj338" type="fixed"><parent link="f337"/><child link="f338"/></joint>
<link name="f339"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj339" type="fixed"><parent link="f338"/><child link="f339"/></joint>
<link name="f340"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj340" type="fixed"><parent link="f339"/><child link="f340"/></joint>
<link name="f341"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj341" type="fixed"><parent link="f340"/><child link="f341"/></joint>
<link name="f342"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj342" type="fixed"><parent link="f341"/><child link="f342"/></joint>
<link name="f343"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj343" type="fixed"><parent link="f342"/><child link="f343"/></joint>
<link name="f344"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj344" type="fixed"><parent link="f343"/><child link="f344"/></joint>
<link name="f345"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj345" type="fixed"><parent link="f344"/><child link="f345"/></joint>
<link name="f346"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj346" type="fixed"><parent link="f345"/><child link="f346"/></joint>
<link name="f347"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj347" type="fixed"><parent link="f346"/><child link="f347"/></joint>
<link name="f348"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj348" type="fixed"><parent link="f347"/><child link="f348"/></joint>
<link name="f349"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj349" type="fixed"><parent link="f348"/><child link="f349"/></joint>
<link name="f350"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj350" type="fixed"><parent link="f349"/><child link="f350"/></joint>
<link name="f351"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj351" type="fixed"><parent link="f350"/><child link="f351"/></joint>
<link name="f352"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj352" type="fixed"><parent link="f351"/><child link="f352"/></joint>
<link name="f353"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj353" type="fixed"><parent link="f352"/><child link="f353"/></joint>
<link name="f354"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj354" type="fixed"><parent link="f353"/><child link="f354"/></joint>
<link name="f355"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj355" type="fixed"><parent link="f354"/><child link="f355"/></joint>
<link name="f356"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj356" type="fixed"><parent link="f355"/><child link="f356"/></joint>
<link name="f357"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj357" type="fixed"><parent link="f356"/><child link="f357"/></joint>
<link name="f358"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj358" type="fixed"><parent link="f357"/><child link="f358"/></joint>
<link name="f359"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj359" type="fixed"><parent link="f358"/><child link="f359"/></joint>
<link name="f360"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj360" type="fixed"><parent link="f359"/><child link="f360"/></joint>
<link name="f361"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj361" type="fixed"><parent link="f360"/><child link="f361"/></joint>
<link name="f362"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj362" type="fixed"><parent link="f361"/><child link="f362"/></joint>
<link name="f363"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj363" type="fixed"><parent link="f362"/><child link="f363"/></joint>
<link name="f364"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj364" type="fixed"><parent link="f363"/><child link="f364"/></joint>
<link name="f365"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj365" type="fixed"><parent link="f364"/><child link="f365"/></joint>
<link name="f366"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj366" type="fixed"><parent link="f365"/><child link="f366"/></joint>
<link name="f367"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj367" type="fixed"><parent link="f366"/><child link="f367"/></joint>
<link name="f368"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj368" type="fixed"><parent link="f367"/><child link="f368"/></joint>
<link name="f369"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj369" type="fixed"><parent link="f368"/><child link="f369"/></joint>
<link name="f370"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj370" type="fixed"><parent link="f369"/><child link="f370"/></joint>
<link name="f371"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj371" type="fixed"><parent link="f370"/><child link="f371"/></joint>
<link name="f372"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj372" type="fixed"><parent link="f371"/><child link="f372"/></joint>
<link name="f373"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj373" type="fixed"><parent link="f372"/><child link="f373"/></joint>
<link name="f374"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj374" type="fixed"><parent link="f373"/><child link="f374"/></joint>
<link name="f375"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj375" type="fixed"><parent link="f374"/><child link="f375"/></joint>
<link name="f376"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj376" type="fixed"><parent link="f375"/><child link="f376"/></joint>
<link name="f377"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj377" type="fixed"><parent link="f376"/><child link="f377"/></joint>
<link name="f378"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj378" type="fixed"><parent link="f377"/><child link="f378"/></joint>
<link name="f379"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj379" type="fixed"><parent link="f378"/><child link="f379"/></joint>
<link name="f380"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj380" type="fixed"><parent link="f379"/><child link="f380"/></joint>
<link name="f381"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj381" type="fixed"><parent link="f380"/><child link="f381"/></joint>
<link name="f382"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj382" type="fixed"><parent link="f381"/><child link="f382"/></joint>
<link name="f383"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj383" type="fixed"><parent link="f382"/><child link="f383"/></joint>
<link name="f384"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj384" type="fixed"><parent link="f383"/><child link="f384"/></joint>
<link name="f385"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj385" type="fixed"><parent link="f384"/><child link="f385"/></joint>
<link name="f386"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj386" type="fixed"><parent link="f385"/><child link="f386"/></joint>
<link name="f387"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj387" type="fixed"><parent link="f386"/><child link="f387"/></joint>
<link name="f388"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj388" type="fixed"><parent link="f387"/><child link="f388"/></joint>
<link name="f389"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj389" type="fixed"><parent link="f388"/><child link="f389"/></joint>
<link name="f390"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj390" type="fixed"><parent link="f389"/><child link="f390"/></joint>
<link name="f391"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj391" type="fixed"><parent link="f390"/><child link="f391"/></joint>
<link name="f392"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj392" type="fixed"><parent link="f391"/><child link="f392"/></joint>
<link name="f393"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj393" type="fixed"><parent link="f392"/><child link="f393"/></joint>
<link name="f394"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj394" type="fixed"><parent link="f393"/><child link="f394"/></joint>
<link name="f395"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj395" type="fixed"><parent link="f394"/><child link="f395"/></joint>
<link name="f396"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj396" type="fixed"><parent link="f395"/><child link="f396"/></joint>
<link name="f397"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj397" type="fixed"><parent link="f396"/><child link="f397"/></joint>
<link name="f398"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj398" type="fixed"><parent link="f397"/><child link="f398"/></joint>
<link name="f399"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj399" type="fixed"><parent link="f398"/><child link="f399"/></joint>
<link name="f400"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj400" type="fixed"><parent link="f399"/><child link="f400"/></joint>
<link name="f401"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj401" type="fixed"><parent link="f400"/><child link="f401"/></joint>
<link name="f402"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj402" type="fixed"><parent link="f401"/><child link="f402"/></joint>
<link name="f403"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj403" type="fixed"><parent link="f402"/><child link="f403"/></joint>
<link name="f404"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj404" type="fixed"><parent link="f403"/><child link="f404"/></joint>
<link name="f405"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj405" type="fixed"><parent link="f404"/><child link="f405"/></joint>
<link name="f406"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj406" type="fixed"><parent link="f405"/><child link="f406"/></joint>
<link name="f407"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj407" type="fixed"><parent link="f406"/><child link="f407"/></joint>
<link name="f408"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj408" type="fixed"><parent link="f407"/><child link="f408"/></joint>
<link name="f409"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj409" type="fixed"><parent link="f408"/><child link="f409"/></joint>
<link name="f410"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj410" type="fixed"><parent link="f409"/><child link="f410"/></joint>
<link name="f411"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj411" type="fixed"><parent link="f410"/><child link="f411"/></joint>
<link name="f412"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj412" type="fixed"><parent link="f411"/><child link="f412"/></joint>
<link name="f413"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj413" type="fixed"><parent link="f412"/><child link="f413"/></joint>
<link name="f414"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj414" type="fixed"><parent link="f413"/><child link="f414"/></joint>
<link name="f415"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj415" type="fixed"><parent link="f414"/><child link="f415"/></joint>
<link name="f416"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj416" type="fixed"><parent link="f415"/><child link="f416"/></joint>
<link name="f417"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj417" type="fixed"><parent link="f416"/><child link="f417"/></joint>
<link name="f418"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj418" type="fixed"><parent link="f417"/><child link="f418"/></joint>
<link name="f419"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj419" type="fixed"><parent link="f418"/><child link="f419"/></joint>
<link name="f420"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj420" type="fixed"><parent link="f419"/><child link="f420"/></joint>
<link name="f421"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj421" type="fixed"><parent link="f420"/><child link="f421"/></joint>
<link name="f422"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj422" type="fixed"><parent link="f421"/><child link="f422"/></joint>
<link name="f423"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj423" type="fixed"><parent link="f422"/><child link="f423"/></joint>
<link name="f424"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj424" type="fixed"><parent link="f423"/><child link="f424"/></joint>
<link name="f425"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj425" type="fixed"><parent link="f424"/><child link="f425"/></joint>
<link name="f426"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj426" type="fixed"><parent link="f425"/><child link="f426"/></joint>
<link name="f427"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj427" type="fixed"><parent link="f426"/><child link="f427"/></joint>
<link name="f428"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj428" type="fixed"><parent link="f427"/><child link="f428"/></joint>
<link name="f429"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj429" type="fixed"><parent link="f428"/><child link="f429"/></joint>
<link name="f430"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj430" type="fixed"><parent link="f429"/><child link="f430"/></joint>
<link name="f431"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj431" type="fixed"><parent link="f430"/><child link="f431"/></joint>
<link name="f432"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj432" type="fixed"><parent link="f431"/><child link="f432"/></joint>
<link name="f433"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj433" type="fixed"><parent link="f432"/><child link="f433"/></joint>
<link name="f434"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj434" type="fixed"><parent link="f433"/><child link="f434"/></joint>
<link name="f435"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj435" type="fixed"><parent link="f434"/><child link="f435"/></joint>
<link name="f436"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj436" type="fixed"><parent link="f435"/><child link="f436"/></joint>
<link name="f437"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj437" type="fixed"><parent link="f436"/><child link="f437"/></joint>
<link name="f438"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj438" type="fixed"><parent link="f437"/><child link="f438"/></joint>
<link name="f439"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj439" type="fixed"><parent link="f438"/><child link="f439"/></joint>
<link name="f440"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj440" type="fixed"><parent link="f439"/><child link="f440"/></joint>
<link name="f441"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj441" type="fixed"><parent link="f440"/><child link="f441"/></joint>
<link name="f442"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj442" type="fixed"><parent link="f441"/><child link="f442"/></joint>
<link name="f443"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj443" type="fixed"><parent link="f442"/><child link="f443"/></joint>
<link name="f444"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj444" type="fixed"><parent link="f443"/><child link="f444"/></joint>
<link name="f445"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj445" type="fixed"><parent link="f444"/><child link="f445"/></joint>
<link name="f446"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj446" type="fixed"><parent link="f445"/><child link="f446"/></joint>
<link name="f447"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj447" type="fixed"><parent link="f446"/><child link="f447"/></joint>
<link name="f448"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj448" type="fixed"><parent link="f447"/><child link="f448"/></joint>
<link name="f449"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj449" type="fixed"><parent link="f448"/><child link="f449"/></joint>
<link name="f450"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj450" type="fixed"><parent link="f449"/><child link="f450"/></joint>
<link name="f451"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj451" type="fixed"><parent link="f450"/><child link="f451"/></joint>
<link name="f452"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj452" type="fixed"><parent link="f451"/><child link="f452"/></joint>
<link name="f453"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj453" type="fixed"><parent link="f452"/><child link="f453"/></joint>
<link name="f454"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj454" type="fixed"><parent link="f453"/><child link="f454"/></joint>
<link name="f455"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj455" type="fixed"><parent link="f454"/><child link="f455"/></joint>
<link name="f456"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj456" type="fixed"><parent link="f455"/><child link="f456"/></joint>
<link name="f457"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj457" type="fixed"><parent link="f456"/><child link="f457"/></joint>
<link name="f458"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj458" type="fixed"><parent link="f457"/><child link="f458"/></joint>
<link name="f459"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj459" type="fixed"><parent link="f458"/><child link="f459"/></joint>
<link name="f460"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj460" type="fixed"><parent link="f459"/><child link="f460"/></joint>
<link name="f461"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj461" type="fixed"><parent link="f460"/><child link="f461"/></joint>
<link name="f462"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj462" type="fixed"><parent link="f461"/><child link="f462"/></joint>
<link name="f463"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj463" type="fixed"><parent link="f462"/><child link="f463"/></joint>
<link name="f464"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj464" type="fixed"><parent link="f463"/><child link="f464"/></joint>
<link name="f465"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj465" type="fixed"><parent link="f464"/><child link="f465"/></joint>
<link name="f466"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj466" type="fixed"><parent link="f465"/><child link="f466"/></joint>
<link name="f467"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj467" type="fixed"><parent link="f466"/><child link="f467"/></joint>
<link name="f468"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj468" type="fixed"><parent link="f467"/><child link="f468"/></joint>
<link name="f469"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj469" type="fixed"><parent link="f468"/><child link="f469"/></joint>
<link name="f470"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj470" type="fixed"><parent link="f469"/><child link="f470"/></joint>
<link name="f471"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj471" type="fixed"><parent link="f470"/><child link="f471"/></joint>
<link name="f472"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj472" type="fixed"><parent link="f471"/><child link="f472"/></joint>
<link name="f473"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj473" type="fixed"><parent link="f472"/><child link="f473"/></joint>
<link name="f474"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj474" type="fixed"><parent link="f473"/><child link="f474"/></joint>
<link name="f475"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj475" type="fixed"><parent link="f474"/><child link="f475"/></joint>
<link name="f476"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj476" type="fixed"><parent link="f475"/><child link="f476"/></joint>
<link name="f477"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj477" type="fixed"><parent link="f476"/><child link="f477"/></joint>
<link name="f478"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj478" type="fixed"><parent link="f477"/><child link="f478"/></joint>
<link name="f479"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj479" type="fixed"><parent link="f478"/><child link="f479"/></joint>
<link name="f480"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj480" type="fixed"><parent link="f479"/><child link="f480"/></joint>
<link name="f481"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj481" type="fixed"><parent link="f480"/><child link="f481"/></joint>
<link name="f482"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj482" type="fixed"><parent link="f481"/><child link="f482"/></joint>
<link name="f483"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj483" type="fixed"><parent link="f482"/><child link="f483"/></joint>
<link name="f484"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj484" type="fixed"><parent link="f483"/><child link="f484"/></joint>
<link name="f485"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj485" type="fixed"><parent link="f484"/><child link="f485"/></joint>
<link name="f486"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj486" type="fixed"><parent link="f485"/><child link="f486"/></joint>
<link name="f487"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj487" type="fixed"><parent link="f486"/><child link="f487"/></joint>
<link name="f488"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj488" type="fixed"><parent link="f487"/><child link="f488"/></joint>
<link name="f489"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj489" type="fixed"><parent link="f488"/><child link="f489"/></joint>
<link name="f490"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj490" type="fixed"><parent link="f489"/><child link="f490"/></joint>
<link name="f491"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj491" type="fixed"><parent link="f490"/><child link="f491"/></joint>
<link name="f492"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj492" type="fixed"><parent link="f491"/><child link="f492"/></joint>
<link name="f493"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj493" type="fixed"><parent link="f492"/><child link="f493"/></joint>
<link name="f494"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj494" type="fixed"><parent link="f493"/><child link="f494"/></joint>
<link name="f495"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj495" type="fixed"><parent link="f494"/><child link="f495"/></joint>
<link name="f496"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj496" type="fixed"><parent link="f495"/><child link="f496"/></joint>
<link name="f497"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj497" type="fixed"><parent link="f496"/><child link="f497"/></joint>
<link name="f498"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj498" type="fixed"><parent link="f497"/><child link="f498"/></joint>
<link name="f499"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj499" type="fixed"><parent link="f498"/><child link="f499"/></joint>
<link name="f500"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj500" type="fixed"><parent link="f499"/><child link="f500"/></joint>
<link name="f501"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj501" type="fixed"><parent link="f500"/><child link="f501"/></joint>
<link name="f502"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj502" type="fixed"><parent link="f501"/><child link="f502"/></joint>
<link name="f503"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj503" type="fixed"><parent link="f502"/><child link="f503"/></joint>
<link name="f504"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj504" type="fixed"><parent link="f503"/><child link="f504"/></joint>
<link name="f505"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj505" type="fixed"><parent link="f504"/><child link="f505"/></joint>
<link name="f506"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj506" type="fixed"><parent link="f505"/><child link="f506"/></joint>
<link name="f507"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj507" type="fixed"><parent link="f506"/><child link="f507"/></joint>
<link name="f508"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj508" type="fixed"><parent link="f507"/><child link="f508"/></joint>
<link name="f509"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj509" type="fixed"><parent link="f508"/><child link="f509"/></joint>
<link name="f510"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj510" type="fixed"><parent link="f509"/><child link="f510"/></joint>
<link name="f511"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj511" type="fixed"><parent link="f510"/><child link="f511"/></joint>
<link name="f512"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj512" type="fixed"><parent link="f511"/><child link="f512"/></joint>
<link name="f513"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj513" type="fixed"><parent link="f512"/><child link="f513"/></joint>
<link name="f514"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj514" type="fixed"><parent link="f513"/><child link="f514"/></joint>
<link name="f515"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj515" type="fixed"><parent link="f514"/><child link="f515"/></joint>
<link name="f516"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj516" type="fixed"><parent link="f515"/><child link="f516"/></joint>
<link name="f517"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj517" type="fixed"><parent link="f516"/><child link="f517"/></joint>
<link name="f518"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj518" type="fixed"><parent link="f517"/><child link="f518"/></joint>
<link name="f519"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj519" type="fixed"><parent link="f518"/><child link="f519"/></joint>
<link name="f520"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj520" type="fixed"><parent link="f519"/><child link="f520"/></joint>
<link name="f521"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj521" type="fixed"><parent link="f520"/><child link="f521"/></joint>
<link name="f522"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj522" type="fixed"><parent link="f521"/><child link="f522"/></joint>
<link name="f523"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj523" type="fixed"><parent link="f522"/><child link="f523"/></joint>
<link name="f524"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj524" type="fixed"><parent link="f523"/><child link="f524"/></joint>
<link name="f525"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj525" type="fixed"><parent link="f524"/><child link="f525"/></joint>
<link name="f526"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj526" type="fixed"><parent link="f525"/><child link="f526"/></joint>
<link name="f527"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj527" type="fixed"><parent link="f526"/><child link="f527"/></joint>
<link name="f528"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj528" type="fixed"><parent link="f527"/><child link="f528"/></joint>
<link name="f529"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj529" type="fixed"><parent link="f528"/><child link="f529"/></joint>
<link name="f530"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj530" type="fixed"><parent link="f529"/><child link="f530"/></joint>
<link name="f531"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj531" type="fixed"><parent link="f530"/><child link="f531"/></joint>
<link name="f532"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj532" type="fixed"><parent link="f531"/><child link="f532"/></joint>
<link name="f533"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj533" type="fixed"><parent link="f532"/><child link="f533"/></joint>
<link name="f534"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj534" type="fixed"><parent link="f533"/><child link="f534"/></joint>
<link name="f535"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj535" type="fixed"><parent link="f534"/><child link="f535"/></joint>
<link name="f536"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj536" type="fixed"><parent link="f535"/><child link="f536"/></joint>
<link name="f537"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj537" type="fixed"><parent link="f536"/><child link="f537"/></joint>
<link name="f538"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj538" type="fixed"><parent link="f537"/><child link="f538"/></joint>
<link name="f539"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj539" type="fixed"><parent link="f538"/><child link="f539"/></joint>
<link name="f540"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj540" type="fixed"><parent link="f539"/><child link="f540"/></joint>
<link name="f541"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj541" type="fixed"><parent link="f540"/><child link="f541"/></joint>
<link name="f542"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj542" type="fixed"><parent link="f541"/><child link="f542"/></joint>
<link name="f543"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj543" type="fixed"><parent link="f542"/><child link="f543"/></joint>
<link name="f544"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj544" type="fixed"><parent link="f543"/><child link="f544"/></joint>
<link name="f545"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj545" type="fixed"><parent link="f544"/><child link="f545"/></joint>
<link name="f546"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj546" type="fixed"><parent link="f545"/><child link="f546"/></joint>
<link name="f547"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj547" type="fixed"><parent link="f546"/><child link="f547"/></joint>
<link name="f548"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj548" type="fixed"><parent link="f547"/><child link="f548"/></joint>
<link name="f549"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj549" type="fixed"><parent link="f548"/><child link="f549"/></joint>
<link name="f550"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj550" type="fixed"><parent link="f549"/><child link="f550"/></joint>
<link name="f551"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj551" type="fixed"><parent link="f550"/><child link="f551"/></joint>
<link name="f552"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj552" type="fixed"><parent link="f551"/><child link="f552"/></joint>
<link name="f553"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj553" type="fixed"><parent link="f552"/><child link="f553"/></joint>
<link name="f554"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj554" type="fixed"><parent link="f553"/><child link="f554"/></joint>
<link name="f555"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj555" type="fixed"><parent link="f554"/><child link="f555"/></joint>
<link name="f556"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj556" type="fixed"><parent link="f555"/><child link="f556"/></joint>
<link name="f557"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj557" type="fixed"><parent link="f556"/><child link="f557"/></joint>
<link name="f558"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj558" type="fixed"><parent link="f557"/><child link="f558"/></joint>
<link name="f559"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj559" type="fixed"><parent link="f558"/><child link="f559"/></joint>
<link name="f560"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj560" type="fixed"><parent link="f559"/><child link="f560"/></joint>
<link name="f561"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj561" type="fixed"><parent link="f560"/><child link="f561"/></joint>
<link name="f562"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj562" type="fixed"><parent link="f561"/><child link="f562"/></joint>
<link name="f563"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj563" type="fixed"><parent link="f562"/><child link="f563"/></joint>
<link name="f564"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj564" type="fixed"><parent link="f563"/><child link="f564"/></joint>
<link name="f565"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj565" type="fixed"><parent link="f564"/><child link="f565"/></joint>
<link name="f566"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj566" type="fixed"><parent link="f565"/><child link="f566"/></joint>
<link name="f567"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj567" type="fixed"><parent link="f566"/><child link="f567"/></joint>
<link name="f568"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj568" type="fixed"><parent link="f567"/><child link="f568"/></joint>
<link name="f569"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj569" type="fixed"><parent link="f568"/><child link="f569"/></joint>
<link name="f570"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj570" type="fixed"><parent link="f569"/><child link="f570"/></joint>
<link name="f571"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj571" type="fixed"><parent link="f570"/><child link="f571"/></joint>
<link name="f572"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj572" type="fixed"><parent link="f571"/><child link="f572"/></joint>
<link name="f573"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj573" type="fixed"><parent link="f572"/><child link="f573"/></joint>
<link name="f574"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj574" type="fixed"><parent link="f573"/><child link="f574"/></joint>
<link name="f575"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj575" type="fixed"><parent link="f574"/><child link="f575"/></joint>
<link name="f576"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj576" type="fixed"><parent link="f575"/><child link="f576"/></joint>
<link name="f577"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj577" type="fixed"><parent link="f576"/><child link="f577"/></joint>
<link name="f578"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj578" type="fixed"><parent link="f577"/><child link="f578"/></joint>
<link name="f579"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj579" type="fixed"><parent link="f578"/><child link="f579"/></joint>
<link name="f580"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj580" type="fixed"><parent link="f579"/><child link="f580"/></joint>
<link name="f581"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj581" type="fixed"><parent link="f580"/><child link="f581"/></joint>
<link name="f582"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj582" type="fixed"><parent link="f581"/><child link="f582"/></joint>
<link name="f583"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj583" type="fixed"><parent link="f582"/><child link="f583"/></joint>
<link name="f584"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj584" type="fixed"><parent link="f583"/><child link="f584"/></joint>
<link name="f585"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj585" type="fixed"><parent link="f584"/><child link="f585"/></joint>
<link name="f586"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj586" type="fixed"><parent link="f585"/><child link="f586"/></joint>
<link name="f587"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj587" type="fixed"><parent link="f586"/><child link="f587"/></joint>
<link name="f588"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj588" type="fixed"><parent link="f587"/><child link="f588"/></joint>
<link name="f589"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj589" type="fixed"><parent link="f588"/><child link="f589"/></joint>
<link name="f590"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj590" type="fixed"><parent link="f589"/><child link="f590"/></joint>
<link name="f591"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj591" type="fixed"><parent link="f590"/><child link="f591"/></joint>
<link name="f592"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj592" type="fixed"><parent link="f591"/><child link="f592"/></joint>
<link name="f593"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj593" type="fixed"><parent link="f592"/><child link="f593"/></joint>
<link name="f594"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj594" type="fixed"><parent link="f593"/><child link="f594"/></joint>
<link name="f595"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj595" type="fixed"><parent link="f594"/><child link="f595"/></joint>
<link name="f596"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj596" type="fixed"><parent link="f595"/><child link="f596"/></joint>
<link name="f597"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj597" type="fixed"><parent link="f596"/><child link="f597"/></joint>
<link name="f598"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj598" type="fixed"><parent link="f597"/><child link="f598"/></joint>
<link name="f599"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj599" type="fixed"><parent link="f598"/><child link="f599"/></joint>
<link name="f600"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj600" type="fixed"><parent link="f599"/><child link="f600"/></joint>
<link name="f601"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj601" type="fixed"><parent link="f600"/><child link="f601"/></joint>
<link name="f602"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj602" type="fixed"><parent link="f601"/><child link="f602"/></joint>
<link name="f603"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj603" type="fixed"><parent link="f602"/><child link="f603"/></joint>
<link name="f604"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj604" type="fixed"><parent link="f603"/><child link="f604"/></joint>
<link name="f605"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj605" type="fixed"><parent link="f604"/><child link="f605"/></joint>
<link name="f606"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj606" type="fixed"><parent link="f605"/><child link="f606"/></joint>
<link name="f607"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj607" type="fixed"><parent link="f606"/><child link="f607"/></joint>
<link name="f608"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj608" type="fixed"><parent link="f607"/><child link="f608"/></joint>
<link name="f609"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj609" type="fixed"><parent link="f608"/><child link="f609"/></joint>
<link name="f610"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj610" type="fixed"><parent link="f609"/><child link="f610"/></joint>
<link name="f611"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj611" type="fixed"><parent link="f610"/><child link="f611"/></joint>
<link name="f612"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj612" type="fixed"><parent link="f611"/><child link="f612"/></joint>
<link name="f613"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj613" type="fixed"><parent link="f612"/><child link="f613"/></joint>
<link name="f614"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj614" type="fixed"><parent link="f613"/><child link="f614"/></joint>
<link name="f615"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj615" type="fixed"><parent link="f614"/><child link="f615"/></joint>
<link name="f616"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj616" type="fixed"><parent link="f615"/><child link="f616"/></joint>
<link name="f617"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj617" type="fixed"><parent link="f616"/><child link="f617"/></joint>
<link name="f618"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj618" type="fixed"><parent link="f617"/><child link="f618"/></joint>
<link name="f619"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj619" type="fixed"><parent link="f618"/><child link="f619"/></joint>
<link name="f620"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj620" type="fixed"><parent link="f619"/><child link="f620"/></joint>
<link name="f621"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj621" type="fixed"><parent link="f620"/><child link="f621"/></joint>
<link name="f622"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj622" type="fixed"><parent link="f621"/><child link="f622"/></joint>
<link name="f623"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj623" type="fixed"><parent link="f622"/><child link="f623"/></joint>
<link name="f624"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj624" type="fixed"><parent link="f623"/><child link="f624"/></joint>
<link name="f625"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj625" type="fixed"><parent link="f624"/><child link="f625"/></joint>
<link name="f626"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj626" type="fixed"><parent link="f625"/><child link="f626"/></joint>
<link name="f627"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj627" type="fixed"><parent link="f626"/><child link="f627"/></joint>
<link name="f628"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj628" type="fixed"><parent link="f627"/><child link="f628"/></joint>
<link name="f629"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj629" type="fixed"><parent link="f628"/><child link="f629"/></joint>
<link name="f630"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj630" type="fixed"><parent link="f629"/><child link="f630"/></joint>
<link name="f631"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj631" type="fixed"><parent link="f630"/><child link="f631"/></joint>
<link name="f632"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj632" type="fixed"><parent link="f631"/><child link="f632"/></joint>
<link name="f633"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj633" type="fixed"><parent link="f632"/><child link="f633"/></joint>
<link name="f634"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj634" type="fixed"><parent link="f633"/><child link="f634"/></joint>
<link name="f635"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj635" type="fixed"><parent link="f634"/><child link="f635"/></joint>
<link name="f636"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj636" type="fixed"><parent link="f635"/><child link="f636"/></joint>
<link name="f637"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj637" type="fixed"><parent link="f636"/><child link="f637"/></joint>
<link name="f638"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj638" type="fixed"><parent link="f637"/><child link="f638"/></joint>
<link name="f639"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj639" type="fixed"><parent link="f638"/><child link="f639"/></joint>
<link name="f640"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj640" type="fixed"><parent link="f639"/><child link="f640"/></joint>
<link name="f641"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj641" type="fixed"><parent link="f640"/><child link="f641"/></joint>
<link name="f642"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj642" type="fixed"><parent link="f641"/><child link="f642"/></joint>
<link name="f643"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj643" type="fixed"><parent link="f642"/><child link="f643"/></joint>
<link name="f644"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj644" type="fixed"><parent link="f643"/><child link="f644"/></joint>
<link name="f645"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj645" type="fixed"><parent link="f644"/><child link="f645"/></joint>
<link name="f646"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj646" type="fixed"><parent link="f645"/><child link="f646"/></joint>
<link name="f647"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj647" type="fixed"><parent link="f646"/><child link="f647"/></joint>
<link name="f648"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj648" type="fixed"><parent link="f647"/><child link="f648"/></joint>
<link name="f649"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj649" type="fixed"><parent link="f648"/><child link="f649"/></joint>
<link name="f650"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj650" type="fixed"><parent link="f649"/><child link="f650"/></joint>
<link name="f651"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj651" type="fixed"><parent link="f650"/><child link="f651"/></joint>
<link name="f652"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj652" type="fixed"><parent link="f651"/><child link="f652"/></joint>
<link name="f653"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj653" type="fixed"><parent link="f652"/><child link="f653"/></joint>
<link name="f654"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj654" type="fixed"><parent link="f653"/><child link="f654"/></joint>
<link name="f655"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj655" type="fixed"><parent link="f654"/><child link="f655"/></joint>
<link name="f656"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj656" type="fixed"><parent link="f655"/><child link="f656"/></joint>
<link name="f657"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj657" type="fixed"><parent link="f656"/><child link="f657"/></joint>
<link name="f658"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj658" type="fixed"><parent link="f657"/><child link="f658"/></joint>
<link name="f659"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj659" type="fixed"><parent link="f658"/><child link="f659"/></joint>
<link name="f660"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj660" type="fixed"><parent link="f659"/><child link="f660"/></joint>
<link name="f661"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj661" type="fixed"><parent link="f660"/><child link="f661"/></joint>
<link name="f662"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj662" type="fixed"><parent link="f661"/><child link="f662"/></joint>
<link name="f663"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj663" type="fixed"><parent link="f662"/><child link="f663"/></joint>
<link name="f664"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj664" type="fixed"><parent link="f663"/><child link="f664"/></joint>
<link name="f665"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj665" type="fixed"><parent link="f664"/><child link="f665"/></joint>
<link name="f666"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj666" type="fixed"><parent link="f665"/><child link="f666"/></joint>
<link name="f667"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj667" type="fixed"><parent link="f666"/><child link="f667"/></joint>
<link name="f668"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj668" type="fixed"><parent link="f667"/><child link="f668"/></joint>
<link name="f669"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj669" type="fixed"><parent link="f668"/><child link="f669"/></joint>
<link name="f670"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj670" type="fixed"><parent link="f669"/><child link="f670"/></joint>
<link name="f671"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj671" type="fixed"><parent link="f670"/><child link="f671"/></joint>
<link name="f672"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj672" type="fixed"><parent link="f671"/><child link="f672"/></joint>
<link name="f673"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj673" type="fixed"><parent link="f672"/><child link="f673"/></joint>
<link name="f674"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj674" type="fixed"><parent link="f673"/><child link="f674"/></joint>
<link name="f675"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj675" type="fixed"><parent link="f674"/><child link="f675"/></joint>
<link name="f676"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj676" type="fixed"><parent link="f675"/><child link="f676"/></joint>
<link name="f677"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj677" type="fixed"><parent link="f676"/><child link="f677"/></joint>
<link name="f678"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj678" type="fixed"><parent link="f677"/><child link="f678"/></joint>
<link name="f679"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj679" type="fixed"><parent link="f678"/><child link="f679"/></joint>
<link name="f680"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj680" type="fixed"><parent link="f679"/><child link="f680"/></joint>
<link name="f681"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj681" type="fixed"><parent link="f680"/><child link="f681"/></joint>
<link name="f682"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj682" type="fixed"><parent link="f681"/><child link="f682"/></joint>
<link name="f683"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj683" type="fixed"><parent link="f682"/><child link="f683"/></joint>
<link name="f684"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj684" type="fixed"><parent link="f683"/><child link="f684"/></joint>
<link name="f685"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj685" type="fixed"><parent link="f684"/><child link="f685"/></joint>
<link name="f686"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj686" type="fixed"><parent link="f685"/><child link="f686"/></joint>
<link name="f687"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj687" type="fixed"><parent link="f686"/><child link="f687"/></joint>
<link name="f688"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj688" type="fixed"><parent link="f687"/><child link="f688"/></joint>
<link name="f689"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj689" type="fixed"><parent link="f688"/><child link="f689"/></joint>
<link name="f690"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj690" type="fixed"><parent link="f689"/><child link="f690"/></joint>
<link name="f691"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj691" type="fixed"><parent link="f690"/><child link="f691"/></joint>
<link name="f692"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj692" type="fixed"><parent link="f691"/><child link="f692"/></joint>
<link name="f693"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj693" type="fixed"><parent link="f692"/><child link="f693"/></joint>
<link name="f694"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj694" type="fixed"><parent link="f693"/><child link="f694"/></joint>
<link name="f695"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj695" type="fixed"><parent link="f694"/><child link="f695"/></joint>
<link name="f696"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj696" type="fixed"><parent link="f695"/><child link="f696"/></joint>
<link name="f697"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj697" type="fixed"><parent link="f696"/><child link="f697"/></joint>
<link name="f698"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj698" type="fixed"><parent link="f697"/><child link="f698"/></joint>
<link name="f699"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj699" type="fixed"><parent link="f698"/><child link="f699"/></joint>
<link name="f700"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj700" type="fixed"><parent link="f699"/><child link="f700"/></joint>
<link name="f701"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj701" type="fixed"><parent link="f700"/><child link="f701"/></joint>
<link name="f702"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj702" type="fixed"><parent link="f701"/><child link="f702"/></joint>
<link name="f703"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj703" type="fixed"><parent link="f702"/><child link="f703"/></joint>
<link name="f704"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj704" type="fixed"><parent link="f703"/><child link="f704"/></joint>
<link name="f705"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj705" type="fixed"><parent link="f704"/><child link="f705"/></joint>
<link name="f706"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj706" type="fixed"><parent link="f705"/><child link="f706"/></joint>
<link name="f707"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj707" type="fixed"><parent link="f706"/><child link="f707"/></joint>
<link name="f708"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj708" type="fixed"><parent link="f707"/><child link="f708"/></joint>
<link name="f709"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj709" type="fixed"><parent link="f708"/><child link="f709"/></joint>
<link name="f710"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj710" type="fixed"><parent link="f709"/><child link="f710"/></joint>
<link name="f711"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj711" type="fixed"><parent link="f710"/><child link="f711"/></joint>
<link name="f712"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj712" type="fixed"><parent link="f711"/><child link="f712"/></joint>
<link name="f713"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj713" type="fixed"><parent link="f712"/><child link="f713"/></joint>
<link name="f714"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj714" type="fixed"><parent link="f713"/><child link="f714"/></joint>
<link name="f715"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj715" type="fixed"><parent link="f714"/><child link="f715"/></joint>
<link name="f716"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj716" type="fixed"><parent link="f715"/><child link="f716"/></joint>
<link name="f717"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj717" type="fixed"><parent link="f716"/><child link="f717"/></joint>
<link name="f718"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj718" type="fixed"><parent link="f717"/><child link="f718"/></joint>
<link name="f719"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj719" type="fixed"><parent link="f718"/><child link="f719"/></joint>
<link name="f720"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj720" type="fixed"><parent link="f719"/><child link="f720"/></joint>
<link name="f721"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj721" type="fixed"><parent link="f720"/><child link="f721"/></joint>
<link name="f722"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj722" type="fixed"><parent link="f721"/><child link="f722"/></joint>
<link name="f723"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj723" type="fixed"><parent link="f722"/><child link="f723"/></joint>
<link name="f724"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj724" type="fixed"><parent link="f723"/><child link="f724"/></joint>
<link name="f725"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj725" type="fixed"><parent link="f724"/><child link="f725"/></joint>
<link name="f726"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj726" type="fixed"><parent link="f725"/><child link="f726"/></joint>
<link name="f727"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj727" type="fixed"><parent link="f726"/><child link="f727"/></joint>
<link name="f728"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj728" type="fixed"><parent link="f727"/><child link="f728"/></joint>
<link name="f729"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj729" type="fixed"><parent link="f728"/><child link="f729"/></joint>
<link name="f730"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj730" type="fixed"><parent link="f729"/><child link="f730"/></joint>
<link name="f731"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj731" type="fixed"><parent link="f730"/><child link="f731"/></joint>
<link name="f732"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj732" type="fixed"><parent link="f731"/><child link="f732"/></joint>
<link name="f733"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj733" type="fixed"><parent link="f732"/><child link="f733"/></joint>
<link name="f734"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj734" type="fixed"><parent link="f733"/><child link="f734"/></joint>
<link name="f735"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj735" type="fixed"><parent link="f734"/><child link="f735"/></joint>
<link name="f736"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj736" type="fixed"><parent link="f735"/><child link="f736"/></joint>
<link name="f737"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj737" type="fixed"><parent link="f736"/><child link="f737"/></joint>
<link name="f738"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj738" type="fixed"><parent link="f737"/><child link="f738"/></joint>
<link name="f739"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj739" type="fixed"><parent link="f738"/><child link="f739"/></joint>
<link name="f740"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj740" type="fixed"><parent link="f739"/><child link="f740"/></joint>
<link name="f741"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj741" type="fixed"><parent link="f740"/><child link="f741"/></joint>
<link name="f742"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj742" type="fixed"><parent link="f741"/><child link="f742"/></joint>
<link name="f743"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj743" type="fixed"><parent link="f742"/><child link="f743"/></joint>
<link name="f744"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj744" type="fixed"><parent link="f743"/><child link="f744"/></joint>
<link name="f745"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj745" type="fixed"><parent link="f744"/><child link="f745"/></joint>
<link name="f746"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj746" type="fixed"><parent link="f745"/><child link="f746"/></joint>
<link name="f747"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj747" type="fixed"><parent link="f746"/><child link="f747"/></joint>
<link name="f748"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj748" type="fixed"><parent link="f747"/><child link="f748"/></joint>
<link name="f749"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj749" type="fixed"><parent link="f748"/><child link="f749"/></joint>
<link name="f750"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj750" type="fixed"><parent link="f749"/><child link="f750"/></joint>
<link name="f751"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj751" type="fixed"><parent link="f750"/><child link="f751"/></joint>
<link name="f752"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj752" type="fixed"><parent link="f751"/><child link="f752"/></joint>
<link name="f753"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj753" type="fixed"><parent link="f752"/><child link="f753"/></joint>
<link name="f754"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj754" type="fixed"><parent link="f753"/><child link="f754"/></joint>
<link name="f755"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj755" type="fixed"><parent link="f754"/><child link="f755"/></joint>
<link name="f756"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj756" type="fixed"><parent link="f755"/><child link="f756"/></joint>
<link name="f757"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj757" type="fixed"><parent link="f756"/><child link="f757"/></joint>
<link name="f758"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj758" type="fixed"><parent link="f757"/><child link="f758"/></joint>
<link name="f759"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj759" type="fixed"><parent link="f758"/><child link="f759"/></joint>
<link name="f760"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj760" type="fixed"><parent link="f759"/><child link="f760"/></joint>
<link name="f761"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj761" type="fixed"><parent link="f760"/><child link="f761"/></joint>
<link name="f762"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj762" type="fixed"><parent link="f761"/><child link="f762"/></joint>
<link name="f763"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj763" type="fixed"><parent link="f762"/><child link="f763"/></joint>
<link name="f764"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj764" type="fixed"><parent link="f763"/><child link="f764"/></joint>
<link name="f765"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj765" type="fixed"><parent link="f764"/><child link="f765"/></joint>
<link name="f766"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj766" type="fixed"><parent link="f765"/><child link="f766"/></joint>
<link name="f767"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj767" type="fixed"><parent link="f766"/><child link="f767"/></joint>
<link name="f768"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj768" type="fixed"><parent link="f767"/><child link="f768"/></joint>
<link name="f769"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj769" type="fixed"><parent link="f768"/><child link="f769"/></joint>
<link name="f770"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj770" type="fixed"><parent link="f769"/><child link="f770"/></joint>
<link name="f771"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj771" type="fixed"><parent link="f770"/><child link="f771"/></joint>
<link name="f772"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj772" type="fixed"><parent link="f771"/><child link="f772"/></joint>
<link name="f773"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj773" type="fixed"><parent link="f772"/><child link="f773"/></joint>
<link name="f774"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj774" type="fixed"><parent link="f773"/><child link="f774"/></joint>
<link name="f775"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj775" type="fixed"><parent link="f774"/><child link="f775"/></joint>
<link name="f776"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj776" type="fixed"><parent link="f775"/><child link="f776"/></joint>
<link name="f777"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj777" type="fixed"><parent link="f776"/><child link="f777"/></joint>
<link name="f778"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj778" type="fixed"><parent link="f777"/><child link="f778"/></joint>
<link name="f779"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj779" type="fixed"><parent link="f778"/><child link="f779"/></joint>
<link name="f780"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj780" type="fixed"><parent link="f779"/><child link="f780"/></joint>
<link name="f781"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj781" type="fixed"><parent link="f780"/><child link="f781"/></joint>
<link name="f782"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj782" type="fixed"><parent link="f781"/><child link="f782"/></joint>
<link name="f783"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj783" type="fixed"><parent link="f782"/><child link="f783"/></joint>
<link name="f784"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj784" type="fixed"><parent link="f783"/><child link="f784"/></joint>
<link name="f785"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj785" type="fixed"><parent link="f784"/><child link="f785"/></joint>
<link name="f786"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj786" type="fixed"><parent link="f785"/><child link="f786"/></joint>
<link name="f787"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj787" type="fixed"><parent link="f786"/><child link="f787"/></joint>
<link name="f788"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj788" type="fixed"><parent link="f787"/><child link="f788"/></joint>
<link name="f789"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj789" type="fixed"><parent link="f788"/><child link="f789"/></joint>
<link name="f790"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj790" type="fixed"><parent link="f789"/><child link="f790"/></joint>
<link name="f791"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj791" type="fixed"><parent link="f790"/><child link="f791"/></joint>
<link name="f792"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj792" type="fixed"><parent link="f791"/><child link="f792"/></joint>
<link name="f793"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj793" type="fixed"><parent link="f792"/><child link="f793"/></joint>
<link name="f794"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj794" type="fixed"><parent link="f793"/><child link="f794"/></joint>
<link name="f795"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj795" type="fixed"><parent link="f794"/><child link="f795"/></joint>
<link name="f796"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj796" type="fixed"><parent link="f795"/><child link="f796"/></joint>
<link name="f797"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj797" type="fixed"><parent link="f796"/><child link="f797"/></joint>
<link name="f798"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj798" type="fixed"><parent link="f797"/><child link="f798"/></joint>
<link name="f799"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj799" type="fixed"><parent link="f798"/><child link="f799"/></joint>
<link name="f800"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj800" type="fixed"><parent link="f799"/><child link="f800"/></joint>
<link name="f801"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj801" type="fixed"><parent link="f800"/><child link="f801"/></joint>
<link name="f802"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj802" type="fixed"><parent link="f801"/><child link="f802"/></joint>
<link name="f803"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj803" type="fixed"><parent link="f802"/><child link="f803"/></joint>
<link name="f804"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj804" type="fixed"><parent link="f803"/><child link="f804"/></joint>
<link name="f805"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj805" type="fixed"><parent link="f804"/><child link="f805"/></joint>
<link name="f806"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj806" type="fixed"><parent link="f805"/><child link="f806"/></joint>
<link name="f807"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj807" type="fixed"><parent link="f806"/><child link="f807"/></joint>
<link name="f808"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj808" type="fixed"><parent link="f807"/><child link="f808"/></joint>
<link name="f809"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj809" type="fixed"><parent link="f808"/><child link="f809"/></joint>
<link name="f810"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj810" type="fixed"><parent link="f809"/><child link="f810"/></joint>
<link name="f811"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj811" type="fixed"><parent link="f810"/><child link="f811"/></joint>
<link name="f812"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj812" type="fixed"><parent link="f811"/><child link="f812"/></joint>
<link name="f813"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj813" type="fixed"><parent link="f812"/><child link="f813"/></joint>
<link name="f814"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj814" type="fixed"><parent link="f813"/><child link="f814"/></joint>
<link name="f815"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj815" type="fixed"><parent link="f814"/><child link="f815"/></joint>
<link name="f816"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj816" type="fixed"><parent link="f815"/><child link="f816"/></joint>
<link name="f817"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj817" type="fixed"><parent link="f816"/><child link="f817"/></joint>
<link name="f818"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj818" type="fixed"><parent link="f817"/><child link="f818"/></joint>
<link name="f819"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj819" type="fixed"><parent link="f818"/><child link="f819"/></joint>
<link name="f820"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj820" type="fixed"><parent link="f819"/><child link="f820"/></joint>
<link name="f821"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj821" type="fixed"><parent link="f820"/><child link="f821"/></joint>
<link name="f822"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj822" type="fixed"><parent link="f821"/><child link="f822"/></joint>
<link name="f823"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj823" type="fixed"><parent link="f822"/><child link="f823"/></joint>
<link name="f824"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj824" type="fixed"><parent link="f823"/><child link="f824"/></joint>
<link name="f825"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj825" type="fixed"><parent link="f824"/><child link="f825"/></joint>
<link name="f826"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj826" type="fixed"><parent link="f825"/><child link="f826"/></joint>
<link name="f827"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj827" type="fixed"><parent link="f826"/><child link="f827"/></joint>
<link name="f828"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj828" type="fixed"><parent link="f827"/><child link="f828"/></joint>
<link name="f829"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj829" type="fixed"><parent link="f828"/><child link="f829"/></joint>
<link name="f830"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj830" type="fixed"><parent link="f829"/><child link="f830"/></joint>
<link name="f831"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj831" type="fixed"><parent link="f830"/><child link="f831"/></joint>
<link name="f832"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj832" type="fixed"><parent link="f831"/><child link="f832"/></joint>
<link name="f833"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj833" type="fixed"><parent link="f832"/><child link="f833"/></joint>
<link name="f834"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj834" type="fixed"><parent link="f833"/><child link="f834"/></joint>
<link name="f835"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj835" type="fixed"><parent link="f834"/><child link="f835"/></joint>
<link name="f836"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj836" type="fixed"><parent link="f835"/><child link="f836"/></joint>
<link name="f837"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj837" type="fixed"><parent link="f836"/><child link="f837"/></joint>
<link name="f838"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj838" type="fixed"><parent link="f837"/><child link="f838"/></joint>
<link name="f839"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj839" type="fixed"><parent link="f838"/><child link="f839"/></joint>
<link name="f840"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj840" type="fixed"><parent link="f839"/><child link="f840"/></joint>
<link name="f841"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj841" type="fixed"><parent link="f840"/><child link="f841"/></joint>
<link name="f842"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj842" type="fixed"><parent link="f841"/><child link="f842"/></joint>
<link name="f843"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj843" type="fixed"><parent link="f842"/><child link="f843"/></joint>
<link name="f844"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj844" type="fixed"><parent link="f843"/><child link="f844"/></joint>
<link name="f845"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj845" type="fixed"><parent link="f844"/><child link="f845"/></joint>
<link name="f846"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj846" type="fixed"><parent link="f845"/><child link="f846"/></joint>
<link name="f847"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj847" type="fixed"><parent link="f846"/><child link="f847"/></joint>
<link name="f848"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj848" type="fixed"><parent link="f847"/><child link="f848"/></joint>
<link name="f849"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj849" type="fixed"><parent link="f848"/><child link="f849"/></joint>
<link name="f850"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj850" type="fixed"><parent link="f849"/><child link="f850"/></joint>
<link name="f851"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj851" type="fixed"><parent link="f850"/><child link="f851"/></joint>
<link name="f852"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj852" type="fixed"><parent link="f851"/><child link="f852"/></joint>
<link name="f853"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj853" type="fixed"><parent link="f852"/><child link="f853"/></joint>
<link name="f854"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj854" type="fixed"><parent link="f853"/><child link="f854"/></joint>
<link name="f855"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj855" type="fixed"><parent link="f854"/><child link="f855"/></joint>
<link name="f856"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj856" type="fixed"><parent link="f855"/><child link="f856"/></joint>
<link name="f857"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj857" type="fixed"><parent link="f856"/><child link="f857"/></joint>
<link name="f858"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj858" type="fixed"><parent link="f857"/><child link="f858"/></joint>
<link name="f859"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj859" type="fixed"><parent link="f858"/><child link="f859"/></joint>
<link name="f860"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj860" type="fixed"><parent link="f859"/><child link="f860"/></joint>
<link name="f861"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj861" type="fixed"><parent link="f860"/><child link="f861"/></joint>
<link name="f862"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj862" type="fixed"><parent link="f861"/><child link="f862"/></joint>
<link name="f863"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj863" type="fixed"><parent link="f862"/><child link="f863"/></joint>
<link name="f864"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj864" type="fixed"><parent link="f863"/><child link="f864"/></joint>
<link name="f865"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj865" type="fixed"><parent link="f864"/><child link="f865"/></joint>
<link name="f866"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj866" type="fixed"><parent link="f865"/><child link="f866"/></joint>
<link name="f867"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj867" type="fixed"><parent link="f866"/><child link="f867"/></joint>
<link name="f868"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj868" type="fixed"><parent link="f867"/><child link="f868"/></joint>
<link name="f869"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj869" type="fixed"><parent link="f868"/><child link="f869"/></joint>
<link name="f870"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj870" type="fixed"><parent link="f869"/><child link="f870"/></joint>
<link name="f871"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj871" type="fixed"><parent link="f870"/><child link="f871"/></joint>
<link name="f872"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj872" type="fixed"><parent link="f871"/><child link="f872"/></joint>
<link name="f873"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj873" type="fixed"><parent link="f872"/><child link="f873"/></joint>
<link name="f874"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj874" type="fixed"><parent link="f873"/><child link="f874"/></joint>
<link name="f875"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj875" type="fixed"><parent link="f874"/><child link="f875"/></joint>
<link name="f876"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj876" type="fixed"><parent link="f875"/><child link="f876"/></joint>
<link name="f877"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj877" type="fixed"><parent link="f876"/><child link="f877"/></joint>
<link name="f878"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj878" type="fixed"><parent link="f877"/><child link="f878"/></joint>
<link name="f879"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj879" type="fixed"><parent link="f878"/><child link="f879"/></joint>
<link name="f880"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj880" type="fixed"><parent link="f879"/><child link="f880"/></joint>
<link name="f881"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj881" type="fixed"><parent link="f880"/><child link="f881"/></joint>
<link name="f882"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj882" type="fixed"><parent link="f881"/><child link="f882"/></joint>
<link name="f883"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj883" type="fixed"><parent link="f882"/><child link="f883"/></joint>
<link name="f884"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj884" type="fixed"><parent link="f883"/><child link="f884"/></joint>
<link name="f885"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj885" type="fixed"><parent link="f884"/><child link="f885"/></joint>
<link name="f886"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj886" type="fixed"><parent link="f885"/><child link="f886"/></joint>
<link name="f887"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj887" type="fixed"><parent link="f886"/><child link="f887"/></joint>
<link name="f888"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj888" type="fixed"><parent link="f887"/><child link="f888"/></joint>
<link name="f889"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj889" type="fixed"><parent link="f888"/><child link="f889"/></joint>
<link name="f890"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj890" type="fixed"><parent link="f889"/><child link="f890"/></joint>
<link name="f891"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj891" type="fixed"><parent link="f890"/><child link="f891"/></joint>
<link name="f892"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj892" type="fixed"><parent link="f891"/><child link="f892"/></joint>
<link name="f893"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj893" type="fixed"><parent link="f892"/><child link="f893"/></joint>
<link name="f894"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj894" type="fixed"><parent link="f893"/><child link="f894"/></joint>
<link name="f895"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj895" type="fixed"><parent link="f894"/><child link="f895"/></joint>
<link name="f896"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj896" type="fixed"><parent link="f895"/><child link="f896"/></joint>
<link name="f897"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj897" type="fixed"><parent link="f896"/><child link="f897"/></joint>
<link name="f898"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj898" type="fixed"><parent link="f897"/><child link="f898"/></joint>
<link name="f899"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj899" type="fixed"><parent link="f898"/><child link="f899"/></joint>
<link name="f900"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj900" type="fixed"><parent link="f899"/><child link="f900"/></joint>
<link name="f901"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj901" type="fixed"><parent link="f900"/><child link="f901"/></joint>
<link name="f902"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj902" type="fixed"><parent link="f901"/><child link="f902"/></joint>
<link name="f903"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj903" type="fixed"><parent link="f902"/><child link="f903"/></joint>
<link name="f904"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj904" type="fixed"><parent link="f903"/><child link="f904"/></joint>
<link name="f905"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj905" type="fixed"><parent link="f904"/><child link="f905"/></joint>
<link name="f906"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj906" type="fixed"><parent link="f905"/><child link="f906"/></joint>
<link name="f907"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj907" type="fixed"><parent link="f906"/><child link="f907"/></joint>
<link name="f908"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj908" type="fixed"><parent link="f907"/><child link="f908"/></joint>
<link name="f909"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj909" type="fixed"><parent link="f908"/><child link="f909"/></joint>
<link name="f910"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj910" type="fixed"><parent link="f909"/><child link="f910"/></joint>
<link name="f911"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj911" type="fixed"><parent link="f910"/><child link="f911"/></joint>
<link name="f912"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj912" type="fixed"><parent link="f911"/><child link="f912"/></joint>
<link name="f913"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj913" type="fixed"><parent link="f912"/><child link="f913"/></joint>
<link name="f914"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj914" type="fixed"><parent link="f913"/><child link="f914"/></joint>
<link name="f915"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj915" type="fixed"><parent link="f914"/><child link="f915"/></joint>
<link name="f916"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj916" type="fixed"><parent link="f915"/><child link="f916"/></joint>
<link name="f917"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj917" type="fixed"><parent link="f916"/><child link="f917"/></joint>
<link name="f918"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj918" type="fixed"><parent link="f917"/><child link="f918"/></joint>
<link name="f919"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj919" type="fixed"><parent link="f918"/><child link="f919"/></joint>
<link name="f920"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj920" type="fixed"><parent link="f919"/><child link="f920"/></joint>
<link name="f921"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj921" type="fixed"><parent link="f920"/><child link="f921"/></joint>
<link name="f922"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj922" type="fixed"><parent link="f921"/><child link="f922"/></joint>
<link name="f923"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj923" type="fixed"><parent link="f922"/><child link="f923"/></joint>
<link name="f924"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj924" type="fixed"><parent link="f923"/><child link="f924"/></joint>
<link name="f925"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj925" type="fixed"><parent link="f924"/><child link="f925"/></joint>
<link name="f926"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj926" type="fixed"><parent link="f925"/><child link="f926"/></joint>
<link name="f927"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj927" type="fixed"><parent link="f926"/><child link="f927"/></joint>
<link name="f928"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj928" type="fixed"><parent link="f927"/><child link="f928"/></joint>
<link name="f929"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj929" type="fixed"><parent link="f928"/><child link="f929"/></joint>
<link name="f930"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj930" type="fixed"><parent link="f929"/><child link="f930"/></joint>
<link name="f931"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj931" type="fixed"><parent link="f930"/><child link="f931"/></joint>
<link name="f932"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj932" type="fixed"><parent link="f931"/><child link="f932"/></joint>
<link name="f933"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj933" type="fixed"><parent link="f932"/><child link="f933"/></joint>
<link name="f934"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj934" type="fixed"><parent link="f933"/><child link="f934"/></joint>
<link name="f935"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj935" type="fixed"><parent link="f934"/><child link="f935"/></joint>
<link name="f936"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj936" type="fixed"><parent link="f935"/><child link="f936"/></joint>
<link name="f937"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj937" type="fixed"><parent link="f936"/><child link="f937"/></joint>
<link name="f938"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj938" type="fixed"><parent link="f937"/><child link="f938"/></joint>
<link name="f939"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj939" type="fixed"><parent link="f938"/><child link="f939"/></joint>
<link name="f940"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj940" type="fixed"><parent link="f939"/><child link="f940"/></joint>
<link name="f941"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj941" type="fixed"><parent link="f940"/><child link="f941"/></joint>
<link name="f942"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj942" type="fixed"><parent link="f941"/><child link="f942"/></joint>
<link name="f943"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj943" type="fixed"><parent link="f942"/><child link="f943"/></joint>
<link name="f944"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj944" type="fixed"><parent link="f943"/><child link="f944"/></joint>
<link name="f945"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj945" type="fixed"><parent link="f944"/><child link="f945"/></joint>
<link name="f946"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj946" type="fixed"><parent link="f945"/><child link="f946"/></joint>
<link name="f947"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj947" type="fixed"><parent link="f946"/><child link="f947"/></joint>
<link name="f948"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj948" type="fixed"><parent link="f947"/><child link="f948"/></joint>
<link name="f949"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj949" type="fixed"><parent link="f948"/><child link="f949"/></joint>
<link name="f950"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj950" type="fixed"><parent link="f949"/><child link="f950"/></joint>
<link name="f951"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj951" type="fixed"><parent link="f950"/><child link="f951"/></joint>
<link name="f952"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj952" type="fixed"><parent link="f951"/><child link="f952"/></joint>
<link name="f953"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj953" type="fixed"><parent link="f952"/><child link="f953"/></joint>
<link name="f954"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj954" type="fixed"><parent link="f953"/><child link="f954"/></joint>
<link name="f955"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj955" type="fixed"><parent link="f954"/><child link="f955"/></joint>
<link name="f956"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj956" type="fixed"><parent link="f955"/><child link="f956"/></joint>
<link name="f957"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj957" type="fixed"><parent link="f956"/><child link="f957"/></joint>
<link name="f958"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj958" type="fixed"><parent link="f957"/><child link="f958"/></joint>
<link name="f959"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj959" type="fixed"><parent link="f958"/><child link="f959"/></joint>
<link name="f960"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj960" type="fixed"><parent link="f959"/><child link="f960"/></joint>
<link name="f961"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj961" type="fixed"><parent link="f960"/><child link="f961"/></joint>
<link name="f962"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj962" type="fixed"><parent link="f961"/><child link="f962"/></joint>
<link name="f963"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj963" type="fixed"><parent link="f962"/><child link="f963"/></joint>
<link name="f964"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj964" type="fixed"><parent link="f963"/><child link="f964"/></joint>
<link name="f965"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj965" type="fixed"><parent link="f964"/><child link="f965"/></joint>
<link name="f966"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj966" type="fixed"><parent link="f965"/><child link="f966"/></joint>
<link name="f967"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj967" type="fixed"><parent link="f966"/><child link="f967"/></joint>
<link name="f968"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj968" type="fixed"><parent link="f967"/><child link="f968"/></joint>
<link name="f969"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj969" type="fixed"><parent link="f968"/><child link="f969"/></joint>
<link name="f970"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj970" type="fixed"><parent link="f969"/><child link="f970"/></joint>
<link name="f971"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj971" type="fixed"><parent link="f970"/><child link="f971"/></joint>
<link name="f972"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj972" type="fixed"><parent link="f971"/><child link="f972"/></joint>
<link name="f973"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj973" type="fixed"><parent link="f972"/><child link="f973"/></joint>
<link name="f974"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj974" type="fixed"><parent link="f973"/><child link="f974"/></joint>
<link name="f975"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj975" type="fixed"><parent link="f974"/><child link="f975"/></joint>
<link name="f976"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj976" type="fixed"><parent link="f975"/><child link="f976"/></joint>
<link name="f977"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj977" type="fixed"><parent link="f976"/><child link="f977"/></joint>
<link name="f978"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj978" type="fixed"><parent link="f977"/><child link="f978"/></joint>
<link name="f979"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj979" type="fixed"><parent link="f978"/><child link="f979"/></joint>
<link name="f980"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj980" type="fixed"><parent link="f979"/><child link="f980"/></joint>
<link name="f981"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj981" type="fixed"><parent link="f980"/><child link="f981"/></joint>
<link name="f982"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj982" type="fixed"><parent link="f981"/><child link="f982"/></joint>
<link name="f983"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj983" type="fixed"><parent link="f982"/><child link="f983"/></joint>
<link name="f984"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj984" type="fixed"><parent link="f983"/><child link="f984"/></joint>
<link name="f985"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj985" type="fixed"><parent link="f984"/><child link="f985"/></joint>
<link name="f986"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj986" type="fixed"><parent link="f985"/><child link="f986"/></joint>
<link name="f987"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj987" type="fixed"><parent link="f986"/><child link="f987"/></joint>
<link name="f988"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj988" type="fixed"><parent link="f987"/><child link="f988"/></joint>
<link name="f989"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj989" type="fixed"><parent link="f988"/><child link="f989"/></joint>
<link name="f990"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj990" type="fixed"><parent link="f989"/><child link="f990"/></joint>
<link name="f991"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj991" type="fixed"><parent link="f990"/><child link="f991"/></joint>
<link name="f992"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj992" type="fixed"><parent link="f991"/><child link="f992"/></joint>
<link name="f993"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj993" type="fixed"><parent link="f992"/><child link="f993"/></joint>
<link name="f994"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj994" type="fixed"><parent link="f993"/><child link="f994"/></joint>
<link name="f995"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj995" type="fixed"><parent link="f994"/><child link="f995"/></joint>
<link name="f996"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj996" type="fixed"><parent link="f995"/><child link="f996"/></joint>
<link name="f997"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj997" type="fixed"><parent link="f996"/><child link="f997"/></joint>
<link name="f998"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj998" type="fixed"><parent link="f997"/><child link="f998"/></joint>
<link name="f999"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj999" type="fixed"><parent link="f998"/><child link="f999"/></joint>
<link name="f1000"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1000" type="fixed"><parent link="f999"/><child link="f1000"/></joint>
<link name="f1001"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1001" type="fixed"><parent link="f1000"/><child link="f1001"/></joint>
<link name="f1002"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1002" type="fixed"><parent link="f1001"/><child link="f1002"/></joint>
<link name="f1003"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1003" type="fixed"><parent link="f1002"/><child link="f1003"/></joint>
<link name="f1004"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1004" type="fixed"><parent link="f1003"/><child link="f1004"/></joint>
<link name="f1005"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1005" type="fixed"><parent link="f1004"/><child link="f1005"/></joint>
<link name="f1006"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1006" type="fixed"><parent link="f1005"/><child link="f1006"/></joint>
<link name="f1007"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1007" type="fixed"><parent link="f1006"/><child link="f1007"/></joint>
<link name="f1008"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1008" type="fixed"><parent link="f1007"/><child link="f1008"/></joint>
<link name="f1009"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1009" type="fixed"><parent link="f1008"/><child link="f1009"/></joint>
<link name="f1010"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1010" type="fixed"><parent link="f1009"/><child link="f1010"/></joint>
<link name="f1011"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1011" type="fixed"><parent link="f1010"/><child link="f1011"/></joint>
<link name="f1012"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1012" type="fixed"><parent link="f1011"/><child link="f1012"/></joint>
<link name="f1013"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1013" type="fixed"><parent link="f1012"/><child link="f1013"/></joint>
<link name="f1014"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1014" type="fixed"><parent link="f1013"/><child link="f1014"/></joint>
<link name="f1015"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1015" type="fixed"><parent link="f1014"/><child link="f1015"/></joint>
<link name="f1016"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1016" type="fixed"><parent link="f1015"/><child link="f1016"/></joint>
<link name="f1017"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1017" type="fixed"><parent link="f1016"/><child link="f1017"/></joint>
<link name="f1018"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1018" type="fixed"><parent link="f1017"/><child link="f1018"/></joint>
<link name="f1019"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1019" type="fixed"><parent link="f1018"/><child link="f1019"/></joint>
<link name="f1020"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1020" type="fixed"><parent link="f1019"/><child link="f1020"/></joint>
<link name="f1021"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1021" type="fixed"><parent link="f1020"/><child link="f1021"/></joint>
<link name="f1022"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1022" type="fixed"><parent link="f1021"/><child link="f1022"/></joint>
<link name="f1023"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1023" type="fixed"><parent link="f1022"/><child link="f1023"/></joint>
<link name="f1024"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1024" type="fixed"><parent link="f1023"/><child link="f1024"/></joint>
<link name="f1025"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1025" type="fixed"><parent link="f1024"/><child link="f1025"/></joint>
<link name="f1026"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1026" type="fixed"><parent link="f1025"/><child link="f1026"/></joint>
<link name="f1027"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1027" type="fixed"><parent link="f1026"/><child link="f1027"/></joint>
<link name="f1028"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1028" type="fixed"><parent link="f1027"/><child link="f1028"/></joint>
<link name="f1029"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1029" type="fixed"><parent link="f1028"/><child link="f1029"/></joint>
<link name="f1030"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1030" type="fixed"><parent link="f1029"/><child link="f1030"/></joint>
<link name="f1031"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1031" type="fixed"><parent link="f1030"/><child link="f1031"/></joint>
<link name="f1032"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1032" type="fixed"><parent link="f1031"/><child link="f1032"/></joint>
<link name="f1033"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1033" type="fixed"><parent link="f1032"/><child link="f1033"/></joint>
<link name="f1034"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1034" type="fixed"><parent link="f1033"/><child link="f1034"/></joint>
<link name="f1035"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1035" type="fixed"><parent link="f1034"/><child link="f1035"/></joint>
<link name="f1036"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1036" type="fixed"><parent link="f1035"/><child link="f1036"/></joint>
<link name="f1037"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1037" type="fixed"><parent link="f1036"/><child link="f1037"/></joint>
<link name="f1038"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1038" type="fixed"><parent link="f1037"/><child link="f1038"/></joint>
<link name="f1039"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1039" type="fixed"><parent link="f1038"/><child link="f1039"/></joint>
<link name="f1040"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1040" type="fixed"><parent link="f1039"/><child link="f1040"/></joint>
<link name="f1041"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1041" type="fixed"><parent link="f1040"/><child link="f1041"/></joint>
<link name="f1042"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1042" type="fixed"><parent link="f1041"/><child link="f1042"/></joint>
<link name="f1043"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1043" type="fixed"><parent link="f1042"/><child link="f1043"/></joint>
<link name="f1044"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1044" type="fixed"><parent link="f1043"/><child link="f1044"/></joint>
<link name="f1045"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1045" type="fixed"><parent link="f1044"/><child link="f1045"/></joint>
<link name="f1046"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1046" type="fixed"><parent link="f1045"/><child link="f1046"/></joint>
<link name="f1047"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1047" type="fixed"><parent link="f1046"/><child link="f1047"/></joint>
<link name="f1048"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1048" type="fixed"><parent link="f1047"/><child link="f1048"/></joint>
<link name="f1049"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1049" type="fixed"><parent link="f1048"/><child link="f1049"/></joint>
<link name="f1050"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1050" type="fixed"><parent link="f1049"/><child link="f1050"/></joint>
<link name="f1051"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1051" type="fixed"><parent link="f1050"/><child link="f1051"/></joint>
<link name="f1052"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1052" type="fixed"><parent link="f1051"/><child link="f1052"/></joint>
<link name="f1053"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1053" type="fixed"><parent link="f1052"/><child link="f1053"/></joint>
<link name="f1054"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1054" type="fixed"><parent link="f1053"/><child link="f1054"/></joint>
<link name="f1055"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1055" type="fixed"><parent link="f1054"/><child link="f1055"/></joint>
<link name="f1056"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1056" type="fixed"><parent link="f1055"/><child link="f1056"/></joint>
<link name="f1057"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1057" type="fixed"><parent link="f1056"/><child link="f1057"/></joint>
<link name="f1058"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1058" type="fixed"><parent link="f1057"/><child link="f1058"/></joint>
<link name="f1059"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1059" type="fixed"><parent link="f1058"/><child link="f1059"/></joint>
<link name="f1060"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1060" type="fixed"><parent link="f1059"/><child link="f1060"/></joint>
<link name="f1061"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1061" type="fixed"><parent link="f1060"/><child link="f1061"/></joint>
<link name="f1062"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1062" type="fixed"><parent link="f1061"/><child link="f1062"/></joint>
<link name="f1063"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1063" type="fixed"><parent link="f1062"/><child link="f1063"/></joint>
<link name="f1064"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1064" type="fixed"><parent link="f1063"/><child link="f1064"/></joint>
<link name="f1065"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1065" type="fixed"><parent link="f1064"/><child link="f1065"/></joint>
<link name="f1066"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1066" type="fixed"><parent link="f1065"/><child link="f1066"/></joint>
<link name="f1067"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1067" type="fixed"><parent link="f1066"/><child link="f1067"/></joint>
<link name="f1068"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1068" type="fixed"><parent link="f1067"/><child link="f1068"/></joint>
<link name="f1069"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1069" type="fixed"><parent link="f1068"/><child link="f1069"/></joint>
<link name="f1070"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1070" type="fixed"><parent link="f1069"/><child link="f1070"/></joint>
<link name="f1071"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1071" type="fixed"><parent link="f1070"/><child link="f1071"/></joint>
<link name="f1072"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1072" type="fixed"><parent link="f1071"/><child link="f1072"/></joint>
<link name="f1073"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1073" type="fixed"><parent link="f1072"/><child link="f1073"/></joint>
<link name="f1074"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1074" type="fixed"><parent link="f1073"/><child link="f1074"/></joint>
<link name="f1075"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1075" type="fixed"><parent link="f1074"/><child link="f1075"/></joint>
<link name="f1076"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1076" type="fixed"><parent link="f1075"/><child link="f1076"/></joint>
<link name="f1077"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1077" type="fixed"><parent link="f1076"/><child link="f1077"/></joint>
<link name="f1078"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1078" type="fixed"><parent link="f1077"/><child link="f1078"/></joint>
<link name="f1079"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1079" type="fixed"><parent link="f1078"/><child link="f1079"/></joint>
<link name="f1080"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1080" type="fixed"><parent link="f1079"/><child link="f1080"/></joint>
<link name="f1081"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1081" type="fixed"><parent link="f1080"/><child link="f1081"/></joint>
<link name="f1082"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1082" type="fixed"><parent link="f1081"/><child link="f1082"/></joint>
<link name="f1083"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1083" type="fixed"><parent link="f1082"/><child link="f1083"/></joint>
<link name="f1084"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1084" type="fixed"><parent link="f1083"/><child link="f1084"/></joint>
<link name="f1085"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1085" type="fixed"><parent link="f1084"/><child link="f1085"/></joint>
<link name="f1086"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1086" type="fixed"><parent link="f1085"/><child link="f1086"/></joint>
<link name="f1087"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1087" type="fixed"><parent link="f1086"/><child link="f1087"/></joint>
<link name="f1088"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1088" type="fixed"><parent link="f1087"/><child link="f1088"/></joint>
<link name="f1089"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1089" type="fixed"><parent link="f1088"/><child link="f1089"/></joint>
<link name="f1090"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1090" type="fixed"><parent link="f1089"/><child link="f1090"/></joint>
<link name="f1091"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1091" type="fixed"><parent link="f1090"/><child link="f1091"/></joint>
<link name="f1092"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1092" type="fixed"><parent link="f1091"/><child link="f1092"/></joint>
<link name="f1093"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1093" type="fixed"><parent link="f1092"/><child link="f1093"/></joint>
<link name="f1094"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1094" type="fixed"><parent link="f1093"/><child link="f1094"/></joint>
<link name="f1095"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1095" type="fixed"><parent link="f1094"/><child link="f1095"/></joint>
<link name="f1096"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1096" type="fixed"><parent link="f1095"/><child link="f1096"/></joint>
<link name="f1097"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1097" type="fixed"><parent link="f1096"/><child link="f1097"/></joint>
<link name="f1098"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1098" type="fixed"><parent link="f1097"/><child link="f1098"/></joint>
<link name="f1099"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1099" type="fixed"><parent link="f1098"/><child link="f1099"/></joint>
<link name="f1100"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1100" type="fixed"><parent link="f1099"/><child link="f1100"/></joint>
<link name="f1101"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1101" type="fixed"><parent link="f1100"/><child link="f1101"/></joint>
<link name="f1102"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1102" type="fixed"><parent link="f1101"/><child link="f1102"/></joint>
<link name="f1103"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1103" type="fixed"><parent link="f1102"/><child link="f1103"/></joint>
<link name="f1104"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1104" type="fixed"><parent link="f1103"/><child link="f1104"/></joint>
<link name="f1105"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1105" type="fixed"><parent link="f1104"/><child link="f1105"/></joint>
<link name="f1106"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1106" type="fixed"><parent link="f1105"/><child link="f1106"/></joint>
<link name="f1107"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1107" type="fixed"><parent link="f1106"/><child link="f1107"/></joint>
<link name="f1108"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1108" type="fixed"><parent link="f1107"/><child link="f1108"/></joint>
<link name="f1109"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1109" type="fixed"><parent link="f1108"/><child link="f1109"/></joint>
<link name="f1110"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1110" type="fixed"><parent link="f1109"/><child link="f1110"/></joint>
<link name="f1111"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1111" type="fixed"><parent link="f1110"/><child link="f1111"/></joint>
<link name="f1112"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1112" type="fixed"><parent link="f1111"/><child link="f1112"/></joint>
<link name="f1113"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1113" type="fixed"><parent link="f1112"/><child link="f1113"/></joint>
<link name="f1114"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1114" type="fixed"><parent link="f1113"/><child link="f1114"/></joint>
<link name="f1115"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1115" type="fixed"><parent link="f1114"/><child link="f1115"/></joint>
<link name="f1116"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1116" type="fixed"><parent link="f1115"/><child link="f1116"/></joint>
<link name="f1117"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1117" type="fixed"><parent link="f1116"/><child link="f1117"/></joint>
<link name="f1118"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1118" type="fixed"><parent link="f1117"/><child link="f1118"/></joint>
<link name="f1119"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1119" type="fixed"><parent link="f1118"/><child link="f1119"/></joint>
<link name="f1120"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1120" type="fixed"><parent link="f1119"/><child link="f1120"/></joint>
<link name="f1121"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1121" type="fixed"><parent link="f1120"/><child link="f1121"/></joint>
<link name="f1122"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1122" type="fixed"><parent link="f1121"/><child link="f1122"/></joint>
<link name="f1123"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1123" type="fixed"><parent link="f1122"/><child link="f1123"/></joint>
<link name="f1124"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1124" type="fixed"><parent link="f1123"/><child link="f1124"/></joint>
<link name="f1125"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1125" type="fixed"><parent link="f1124"/><child link="f1125"/></joint>
<link name="f1126"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1126" type="fixed"><parent link="f1125"/><child link="f1126"/></joint>
<link name="f1127"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1127" type="fixed"><parent link="f1126"/><child link="f1127"/></joint>
<link name="f1128"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1128" type="fixed"><parent link="f1127"/><child link="f1128"/></joint>
<link name="f1129"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1129" type="fixed"><parent link="f1128"/><child link="f1129"/></joint>
<link name="f1130"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1130" type="fixed"><parent link="f1129"/><child link="f1130"/></joint>
<link name="f1131"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1131" type="fixed"><parent link="f1130"/><child link="f1131"/></joint>
<link name="f1132"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1132" type="fixed"><parent link="f1131"/><child link="f1132"/></joint>
<link name="f1133"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1133" type="fixed"><parent link="f1132"/><child link="f1133"/></joint>
<link name="f1134"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1134" type="fixed"><parent link="f1133"/><child link="f1134"/></joint>
<link name="f1135"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1135" type="fixed"><parent link="f1134"/><child link="f1135"/></joint>
<link name="f1136"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1136" type="fixed"><parent link="f1135"/><child link="f1136"/></joint>
<link name="f1137"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1137" type="fixed"><parent link="f1136"/><child link="f1137"/></joint>
<link name="f1138"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1138" type="fixed"><parent link="f1137"/><child link="f1138"/></joint>
<link name="f1139"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1139" type="fixed"><parent link="f1138"/><child link="f1139"/></joint>
<link name="f1140"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1140" type="fixed"><parent link="f1139"/><child link="f1140"/></joint>
<link name="f1141"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1141" type="fixed"><parent link="f1140"/><child link="f1141"/></joint>
<link name="f1142"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1142" type="fixed"><parent link="f1141"/><child link="f1142"/></joint>
<link name="f1143"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1143" type="fixed"><parent link="f1142"/><child link="f1143"/></joint>
<link name="f1144"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1144" type="fixed"><parent link="f1143"/><child link="f1144"/></joint>
<link name="f1145"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1145" type="fixed"><parent link="f1144"/><child link="f1145"/></joint>
<link name="f1146"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1146" type="fixed"><parent link="f1145"/><child link="f1146"/></joint>
<link name="f1147"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1147" type="fixed"><parent link="f1146"/><child link="f1147"/></joint>
<link name="f1148"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1148" type="fixed"><parent link="f1147"/><child link="f1148"/></joint>
<link name="f1149"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1149" type="fixed"><parent link="f1148"/><child link="f1149"/></joint>
<link name="f1150"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1150" type="fixed"><parent link="f1149"/><child link="f1150"/></joint>
<link name="f1151"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1151" type="fixed"><parent link="f1150"/><child link="f1151"/></joint>
<link name="f1152"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1152" type="fixed"><parent link="f1151"/><child link="f1152"/></joint>
<link name="f1153"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1153" type="fixed"><parent link="f1152"/><child link="f1153"/></joint>
<link name="f1154"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1154" type="fixed"><parent link="f1153"/><child link="f1154"/></joint>
<link name="f1155"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1155" type="fixed"><parent link="f1154"/><child link="f1155"/></joint>
<link name="f1156"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1156" type="fixed"><parent link="f1155"/><child link="f1156"/></joint>
<link name="f1157"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1157" type="fixed"><parent link="f1156"/><child link="f1157"/></joint>
<link name="f1158"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1158" type="fixed"><parent link="f1157"/><child link="f1158"/></joint>
<link name="f1159"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1159" type="fixed"><parent link="f1158"/><child link="f1159"/></joint>
<link name="f1160"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1160" type="fixed"><parent link="f1159"/><child link="f1160"/></joint>
<link name="f1161"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1161" type="fixed"><parent link="f1160"/><child link="f1161"/></joint>
<link name="f1162"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1162" type="fixed"><parent link="f1161"/><child link="f1162"/></joint>
<link name="f1163"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1163" type="fixed"><parent link="f1162"/><child link="f1163"/></joint>
<link name="f1164"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1164" type="fixed"><parent link="f1163"/><child link="f1164"/></joint>
<link name="f1165"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1165" type="fixed"><parent link="f1164"/><child link="f1165"/></joint>
<link name="f1166"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1166" type="fixed"><parent link="f1165"/><child link="f1166"/></joint>
<link name="f1167"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1167" type="fixed"><parent link="f1166"/><child link="f1167"/></joint>
<link name="f1168"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1168" type="fixed"><parent link="f1167"/><child link="f1168"/></joint>
<link name="f1169"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1169" type="fixed"><parent link="f1168"/><child link="f1169"/></joint>
<link name="f1170"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1170" type="fixed"><parent link="f1169"/><child link="f1170"/></joint>
<link name="f1171"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1171" type="fixed"><parent link="f1170"/><child link="f1171"/></joint>
<link name="f1172"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1172" type="fixed"><parent link="f1171"/><child link="f1172"/></joint>
<link name="f1173"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1173" type="fixed"><parent link="f1172"/><child link="f1173"/></joint>
<link name="f1174"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1174" type="fixed"><parent link="f1173"/><child link="f1174"/></joint>
<link name="f1175"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1175" type="fixed"><parent link="f1174"/><child link="f1175"/></joint>
<link name="f1176"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1176" type="fixed"><parent link="f1175"/><child link="f1176"/></joint>
<link name="f1177"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1177" type="fixed"><parent link="f1176"/><child link="f1177"/></joint>
<link name="f1178"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1178" type="fixed"><parent link="f1177"/><child link="f1178"/></joint>
<link name="f1179"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1179" type="fixed"><parent link="f1178"/><child link="f1179"/></joint>
<link name="f1180"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1180" type="fixed"><parent link="f1179"/><child link="f1180"/></joint>
<link name="f1181"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1181" type="fixed"><parent link="f1180"/><child link="f1181"/></joint>
<link name="f1182"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1182" type="fixed"><parent link="f1181"/><child link="f1182"/></joint>
<link name="f1183"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1183" type="fixed"><parent link="f1182"/><child link="f1183"/></joint>
<link name="f1184"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1184" type="fixed"><parent link="f1183"/><child link="f1184"/></joint>
<link name="f1185"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1185" type="fixed"><parent link="f1184"/><child link="f1185"/></joint>
<link name="f1186"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1186" type="fixed"><parent link="f1185"/><child link="f1186"/></joint>
<link name="f1187"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1187" type="fixed"><parent link="f1186"/><child link="f1187"/></joint>
<link name="f1188"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1188" type="fixed"><parent link="f1187"/><child link="f1188"/></joint>
<link name="f1189"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1189" type="fixed"><parent link="f1188"/><child link="f1189"/></joint>
<link name="f1190"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1190" type="fixed"><parent link="f1189"/><child link="f1190"/></joint>
<link name="f1191"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1191" type="fixed"><parent link="f1190"/><child link="f1191"/></joint>
<link name="f1192"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1192" type="fixed"><parent link="f1191"/><child link="f1192"/></joint>
<link name="f1193"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1193" type="fixed"><parent link="f1192"/><child link="f1193"/></joint>
<link name="f1194"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1194" type="fixed"><parent link="f1193"/><child link="f1194"/></joint>
<link name="f1195"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1195" type="fixed"><parent link="f1194"/><child link="f1195"/></joint>
<link name="f1196"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1196" type="fixed"><parent link="f1195"/><child link="f1196"/></joint>
<link name="f1197"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1197" type="fixed"><parent link="f1196"/><child link="f1197"/></joint>
<link name="f1198"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1198" type="fixed"><parent link="f1197"/><child link="f1198"/></joint>
<link name="f1199"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1199" type="fixed"><parent link="f1198"/><child link="f1199"/></joint>
<link name="f1200"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1200" type="fixed"><parent link="f1199"/><child link="f1200"/></joint>
<link name="f1201"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1201" type="fixed"><parent link="f1200"/><child link="f1201"/></joint>
<link name="f1202"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1202" type="fixed"><parent link="f1201"/><child link="f1202"/></joint>
<link name="f1203"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1203" type="fixed"><parent link="f1202"/><child link="f1203"/></joint>
<link name="f1204"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1204" type="fixed"><parent link="f1203"/><child link="f1204"/></joint>
<link name="f1205"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1205" type="fixed"><parent link="f1204"/><child link="f1205"/></joint>
<link name="f1206"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1206" type="fixed"><parent link="f1205"/><child link="f1206"/></joint>
<link name="f1207"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1207" type="fixed"><parent link="f1206"/><child link="f1207"/></joint>
<link name="f1208"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1208" type="fixed"><parent link="f1207"/><child link="f1208"/></joint>
<link name="f1209"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1209" type="fixed"><parent link="f1208"/><child link="f1209"/></joint>
<link name="f1210"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1210" type="fixed"><parent link="f1209"/><child link="f1210"/></joint>
<link name="f1211"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1211" type="fixed"><parent link="f1210"/><child link="f1211"/></joint>
<link name="f1212"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1212" type="fixed"><parent link="f1211"/><child link="f1212"/></joint>
<link name="f1213"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1213" type="fixed"><parent link="f1212"/><child link="f1213"/></joint>
<link name="f1214"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1214" type="fixed"><parent link="f1213"/><child link="f1214"/></joint>
<link name="f1215"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1215" type="fixed"><parent link="f1214"/><child link="f1215"/></joint>
<link name="f1216"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1216" type="fixed"><parent link="f1215"/><child link="f1216"/></joint>
<link name="f1217"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1217" type="fixed"><parent link="f1216"/><child link="f1217"/></joint>
<link name="f1218"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1218" type="fixed"><parent link="f1217"/><child link="f1218"/></joint>
<link name="f1219"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1219" type="fixed"><parent link="f1218"/><child link="f1219"/></joint>
<link name="f1220"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1220" type="fixed"><parent link="f1219"/><child link="f1220"/></joint>
<link name="f1221"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1221" type="fixed"><parent link="f1220"/><child link="f1221"/></joint>
<link name="f1222"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1222" type="fixed"><parent link="f1221"/><child link="f1222"/></joint>
<link name="f1223"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1223" type="fixed"><parent link="f1222"/><child link="f1223"/></joint>
<link name="f1224"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1224" type="fixed"><parent link="f1223"/><child link="f1224"/></joint>
<link name="f1225"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1225" type="fixed"><parent link="f1224"/><child link="f1225"/></joint>
<link name="f1226"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1226" type="fixed"><parent link="f1225"/><child link="f1226"/></joint>
<link name="f1227"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1227" type="fixed"><parent link="f1226"/><child link="f1227"/></joint>
<link name="f1228"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1228" type="fixed"><parent link="f1227"/><child link="f1228"/></joint>
<link name="f1229"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1229" type="fixed"><parent link="f1228"/><child link="f1229"/></joint>
<link name="f1230"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1230" type="fixed"><parent link="f1229"/><child link="f1230"/></joint>
<link name="f1231"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1231" type="fixed"><parent link="f1230"/><child link="f1231"/></joint>
<link name="f1232"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1232" type="fixed"><parent link="f1231"/><child link="f1232"/></joint>
<link name="f1233"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1233" type="fixed"><parent link="f1232"/><child link="f1233"/></joint>
<link name="f1234"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1234" type="fixed"><parent link="f1233"/><child link="f1234"/></joint>
<link name="f1235"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1235" type="fixed"><parent link="f1234"/><child link="f1235"/></joint>
<link name="f1236"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1236" type="fixed"><parent link="f1235"/><child link="f1236"/></joint>
<link name="f1237"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1237" type="fixed"><parent link="f1236"/><child link="f1237"/></joint>
<link name="f1238"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1238" type="fixed"><parent link="f1237"/><child link="f1238"/></joint>
<link name="f1239"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1239" type="fixed"><parent link="f1238"/><child link="f1239"/></joint>
<link name="f1240"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1240" type="fixed"><parent link="f1239"/><child link="f1240"/></joint>
<link name="f1241"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1241" type="fixed"><parent link="f1240"/><child link="f1241"/></joint>
<link name="f1242"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1242" type="fixed"><parent link="f1241"/><child link="f1242"/></joint>
<link name="f1243"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1243" type="fixed"><parent link="f1242"/><child link="f1243"/></joint>
<link name="f1244"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1244" type="fixed"><parent link="f1243"/><child link="f1244"/></joint>
<link name="f1245"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1245" type="fixed"><parent link="f1244"/><child link="f1245"/></joint>
<link name="f1246"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1246" type="fixed"><parent link="f1245"/><child link="f1246"/></joint>
<link name="f1247"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1247" type="fixed"><parent link="f1246"/><child link="f1247"/></joint>
<link name="f1248"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1248" type="fixed"><parent link="f1247"/><child link="f1248"/></joint>
<link name="f1249"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1249" type="fixed"><parent link="f1248"/><child link="f1249"/></joint>
<link name="f1250"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1250" type="fixed"><parent link="f1249"/><child link="f1250"/></joint>
<link name="f1251"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1251" type="fixed"><parent link="f1250"/><child link="f1251"/></joint>
<link name="f1252"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1252" type="fixed"><parent link="f1251"/><child link="f1252"/></joint>
<link name="f1253"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1253" type="fixed"><parent link="f1252"/><child link="f1253"/></joint>
<link name="f1254"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1254" type="fixed"><parent link="f1253"/><child link="f1254"/></joint>
<link name="f1255"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1255" type="fixed"><parent link="f1254"/><child link="f1255"/></joint>
<link name="f1256"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1256" type="fixed"><parent link="f1255"/><child link="f1256"/></joint>
<link name="f1257"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1257" type="fixed"><parent link="f1256"/><child link="f1257"/></joint>
<link name="f1258"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1258" type="fixed"><parent link="f1257"/><child link="f1258"/></joint>
<link name="f1259"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1259" type="fixed"><parent link="f1258"/><child link="f1259"/></joint>
<link name="f1260"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1260" type="fixed"><parent link="f1259"/><child link="f1260"/></joint>
<link name="f1261"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1261" type="fixed"><parent link="f1260"/><child link="f1261"/></joint>
<link name="f1262"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1262" type="fixed"><parent link="f1261"/><child link="f1262"/></joint>
<link name="f1263"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1263" type="fixed"><parent link="f1262"/><child link="f1263"/></joint>
<link name="f1264"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1264" type="fixed"><parent link="f1263"/><child link="f1264"/></joint>
<link name="f1265"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1265" type="fixed"><parent link="f1264"/><child link="f1265"/></joint>
<link name="f1266"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1266" type="fixed"><parent link="f1265"/><child link="f1266"/></joint>
<link name="f1267"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1267" type="fixed"><parent link="f1266"/><child link="f1267"/></joint>
<link name="f1268"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1268" type="fixed"><parent link="f1267"/><child link="f1268"/></joint>
<link name="f1269"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1269" type="fixed"><parent link="f1268"/><child link="f1269"/></joint>
<link name="f1270"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1270" type="fixed"><parent link="f1269"/><child link="f1270"/></joint>
<link name="f1271"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1271" type="fixed"><parent link="f1270"/><child link="f1271"/></joint>
<link name="f1272"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1272" type="fixed"><parent link="f1271"/><child link="f1272"/></joint>
<link name="f1273"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1273" type="fixed"><parent link="f1272"/><child link="f1273"/></joint>
<link name="f1274"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1274" type="fixed"><parent link="f1273"/><child link="f1274"/></joint>
<link name="f1275"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1275" type="fixed"><parent link="f1274"/><child link="f1275"/></joint>
<link name="f1276"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1276" type="fixed"><parent link="f1275"/><child link="f1276"/></joint>
<link name="f1277"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1277" type="fixed"><parent link="f1276"/><child link="f1277"/></joint>
<link name="f1278"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1278" type="fixed"><parent link="f1277"/><child link="f1278"/></joint>
<link name="f1279"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1279" type="fixed"><parent link="f1278"/><child link="f1279"/></joint>
<link name="f1280"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1280" type="fixed"><parent link="f1279"/><child link="f1280"/></joint>
<link name="f1281"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1281" type="fixed"><parent link="f1280"/><child link="f1281"/></joint>
<link name="f1282"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1282" type="fixed"><parent link="f1281"/><child link="f1282"/></joint>
<link name="f1283"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1283" type="fixed"><parent link="f1282"/><child link="f1283"/></joint>
<link name="f1284"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1284" type="fixed"><parent link="f1283"/><child link="f1284"/></joint>
<link name="f1285"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1285" type="fixed"><parent link="f1284"/><child link="f1285"/></joint>
<link name="f1286"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1286" type="fixed"><parent link="f1285"/><child link="f1286"/></joint>
<link name="f1287"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1287" type="fixed"><parent link="f1286"/><child link="f1287"/></joint>
<link name="f1288"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1288" type="fixed"><parent link="f1287"/><child link="f1288"/></joint>
<link name="f1289"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1289" type="fixed"><parent link="f1288"/><child link="f1289"/></joint>
<link name="f1290"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1290" type="fixed"><parent link="f1289"/><child link="f1290"/></joint>
<link name="f1291"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1291" type="fixed"><parent link="f1290"/><child link="f1291"/></joint>
<link name="f1292"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1292" type="fixed"><parent link="f1291"/><child link="f1292"/></joint>
<link name="f1293"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1293" type="fixed"><parent link="f1292"/><child link="f1293"/></joint>
<link name="f1294"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1294" type="fixed"><parent link="f1293"/><child link="f1294"/></joint>
<link name="f1295"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1295" type="fixed"><parent link="f1294"/><child link="f1295"/></joint>
<link name="f1296"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1296" type="fixed"><parent link="f1295"/><child link="f1296"/></joint>
<link name="f1297"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1297" type="fixed"><parent link="f1296"/><child link="f1297"/></joint>
<link name="f1298"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1298" type="fixed"><parent link="f1297"/><child link="f1298"/></joint>
<link name="f1299"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1299" type="fixed"><parent link="f1298"/><child link="f1299"/></joint>
<link name="f1300"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1300" type="fixed"><parent link="f1299"/><child link="f1300"/></joint>
<link name="f1301"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1301" type="fixed"><parent link="f1300"/><child link="f1301"/></joint>
<link name="f1302"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1302" type="fixed"><parent link="f1301"/><child link="f1302"/></joint>
<link name="f1303"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1303" type="fixed"><parent link="f1302"/><child link="f1303"/></joint>
<link name="f1304"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1304" type="fixed"><parent link="f1303"/><child link="f1304"/></joint>
<link name="f1305"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1305" type="fixed"><parent link="f1304"/><child link="f1305"/></joint>
<link name="f1306"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1306" type="fixed"><parent link="f1305"/><child link="f1306"/></joint>
<link name="f1307"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1307" type="fixed"><parent link="f1306"/><child link="f1307"/></joint>
<link name="f1308"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1308" type="fixed"><parent link="f1307"/><child link="f1308"/></joint>
<link name="f1309"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1309" type="fixed"><parent link="f1308"/><child link="f1309"/></joint>
<link name="f1310"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1310" type="fixed"><parent link="f1309"/><child link="f1310"/></joint>
<link name="f1311"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1311" type="fixed"><parent link="f1310"/><child link="f1311"/></joint>
<link name="f1312"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1312" type="fixed"><parent link="f1311"/><child link="f1312"/></joint>
<link name="f1313"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1313" type="fixed"><parent link="f1312"/><child link="f1313"/></joint>
<link name="f1314"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1314" type="fixed"><parent link="f1313"/><child link="f1314"/></joint>
<link name="f1315"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1315" type="fixed"><parent link="f1314"/><child link="f1315"/></joint>
<link name="f1316"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1316" type="fixed"><parent link="f1315"/><child link="f1316"/></joint>
<link name="f1317"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1317" type="fixed"><parent link="f1316"/><child link="f1317"/></joint>
<link name="f1318"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1318" type="fixed"><parent link="f1317"/><child link="f1318"/></joint>
<link name="f1319"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1319" type="fixed"><parent link="f1318"/><child link="f1319"/></joint>
<link name="f1320"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1320" type="fixed"><parent link="f1319"/><child link="f1320"/></joint>
<link name="f1321"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1321" type="fixed"><parent link="f1320"/><child link="f1321"/></joint>
<link name="f1322"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1322" type="fixed"><parent link="f1321"/><child link="f1322"/></joint>
<link name="f1323"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1323" type="fixed"><parent link="f1322"/><child link="f1323"/></joint>
<link name="f1324"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1324" type="fixed"><parent link="f1323"/><child link="f1324"/></joint>
<link name="f1325"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1325" type="fixed"><parent link="f1324"/><child link="f1325"/></joint>
<link name="f1326"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1326" type="fixed"><parent link="f1325"/><child link="f1326"/></joint>
<link name="f1327"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1327" type="fixed"><parent link="f1326"/><child link="f1327"/></joint>
<link name="f1328"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1328" type="fixed"><parent link="f1327"/><child link="f1328"/></joint>
<link name="f1329"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1329" type="fixed"><parent link="f1328"/><child link="f1329"/></joint>
<link name="f1330"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1330" type="fixed"><parent link="f1329"/><child link="f1330"/></joint>
<link name="f1331"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1331" type="fixed"><parent link="f1330"/><child link="f1331"/></joint>
<link name="f1332"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1332" type="fixed"><parent link="f1331"/><child link="f1332"/></joint>
<link name="f1333"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1333" type="fixed"><parent link="f1332"/><child link="f1333"/></joint>
<link name="f1334"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1334" type="fixed"><parent link="f1333"/><child link="f1334"/></joint>
<link name="f1335"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1335" type="fixed"><parent link="f1334"/><child link="f1335"/></joint>
<link name="f1336"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1336" type="fixed"><parent link="f1335"/><child link="f1336"/></joint>
<link name="f1337"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1337" type="fixed"><parent link="f1336"/><child link="f1337"/></joint>
<link name="f1338"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1338" type="fixed"><parent link="f1337"/><child link="f1338"/></joint>
<link name="f1339"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1339" type="fixed"><parent link="f1338"/><child link="f1339"/></joint>
<link name="f1340"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1340" type="fixed"><parent link="f1339"/><child link="f1340"/></joint>
<link name="f1341"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1341" type="fixed"><parent link="f1340"/><child link="f1341"/></joint>
<link name="f1342"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1342" type="fixed"><parent link="f1341"/><child link="f1342"/></joint>
<link name="f1343"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1343" type="fixed"><parent link="f1342"/><child link="f1343"/></joint>
<link name="f1344"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1344" type="fixed"><parent link="f1343"/><child link="f1344"/></joint>
<link name="f1345"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1345" type="fixed"><parent link="f1344"/><child link="f1345"/></joint>
<link name="f1346"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1346" type="fixed"><parent link="f1345"/><child link="f1346"/></joint>
<link name="f1347"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1347" type="fixed"><parent link="f1346"/><child link="f1347"/></joint>
<link name="f1348"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1348" type="fixed"><parent link="f1347"/><child link="f1348"/></joint>
<link name="f1349"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1349" type="fixed"><parent link="f1348"/><child link="f1349"/></joint>
<link name="f1350"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1350" type="fixed"><parent link="f1349"/><child link="f1350"/></joint>
<link name="f1351"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1351" type="fixed"><parent link="f1350"/><child link="f1351"/></joint>
<link name="f1352"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1352" type="fixed"><parent link="f1351"/><child link="f1352"/></joint>
<link name="f1353"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1353" type="fixed"><parent link="f1352"/><child link="f1353"/></joint>
<link name="f1354"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1354" type="fixed"><parent link="f1353"/><child link="f1354"/></joint>
<link name="f1355"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1355" type="fixed"><parent link="f1354"/><child link="f1355"/></joint>
<link name="f1356"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1356" type="fixed"><parent link="f1355"/><child link="f1356"/></joint>
<link name="f1357"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1357" type="fixed"><parent link="f1356"/><child link="f1357"/></joint>
<link name="f1358"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1358" type="fixed"><parent link="f1357"/><child link="f1358"/></joint>
<link name="f1359"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1359" type="fixed"><parent link="f1358"/><child link="f1359"/></joint>
<link name="f1360"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1360" type="fixed"><parent link="f1359"/><child link="f1360"/></joint>
<link name="f1361"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1361" type="fixed"><parent link="f1360"/><child link="f1361"/></joint>
<link name="f1362"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1362" type="fixed"><parent link="f1361"/><child link="f1362"/></joint>
<link name="f1363"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1363" type="fixed"><parent link="f1362"/><child link="f1363"/></joint>
<link name="f1364"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1364" type="fixed"><parent link="f1363"/><child link="f1364"/></joint>
<link name="f1365"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1365" type="fixed"><parent link="f1364"/><child link="f1365"/></joint>
<link name="f1366"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1366" type="fixed"><parent link="f1365"/><child link="f1366"/></joint>
<link name="f1367"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1367" type="fixed"><parent link="f1366"/><child link="f1367"/></joint>
<link name="f1368"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1368" type="fixed"><parent link="f1367"/><child link="f1368"/></joint>
<link name="f1369"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1369" type="fixed"><parent link="f1368"/><child link="f1369"/></joint>
<link name="f1370"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1370" type="fixed"><parent link="f1369"/><child link="f1370"/></joint>
<link name="f1371"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1371" type="fixed"><parent link="f1370"/><child link="f1371"/></joint>
<link name="f1372"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1372" type="fixed"><parent link="f1371"/><child link="f1372"/></joint>
<link name="f1373"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1373" type="fixed"><parent link="f1372"/><child link="f1373"/></joint>
<link name="f1374"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1374" type="fixed"><parent link="f1373"/><child link="f1374"/></joint>
<link name="f1375"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1375" type="fixed"><parent link="f1374"/><child link="f1375"/></joint>
<link name="f1376"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1376" type="fixed"><parent link="f1375"/><child link="f1376"/></joint>
<link name="f1377"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1377" type="fixed"><parent link="f1376"/><child link="f1377"/></joint>
<link name="f1378"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1378" type="fixed"><parent link="f1377"/><child link="f1378"/></joint>
<link name="f1379"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1379" type="fixed"><parent link="f1378"/><child link="f1379"/></joint>
<link name="f1380"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1380" type="fixed"><parent link="f1379"/><child link="f1380"/></joint>
<link name="f1381"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1381" type="fixed"><parent link="f1380"/><child link="f1381"/></joint>
<link name="f1382"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1382" type="fixed"><parent link="f1381"/><child link="f1382"/></joint>
<link name="f1383"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1383" type="fixed"><parent link="f1382"/><child link="f1383"/></joint>
<link name="f1384"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1384" type="fixed"><parent link="f1383"/><child link="f1384"/></joint>
<link name="f1385"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1385" type="fixed"><parent link="f1384"/><child link="f1385"/></joint>
<link name="f1386"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1386" type="fixed"><parent link="f1385"/><child link="f1386"/></joint>
<link name="f1387"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1387" type="fixed"><parent link="f1386"/><child link="f1387"/></joint>
<link name="f1388"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1388" type="fixed"><parent link="f1387"/><child link="f1388"/></joint>
<link name="f1389"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1389" type="fixed"><parent link="f1388"/><child link="f1389"/></joint>
<link name="f1390"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1390" type="fixed"><parent link="f1389"/><child link="f1390"/></joint>
<link name="f1391"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1391" type="fixed"><parent link="f1390"/><child link="f1391"/></joint>
<link name="f1392"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1392" type="fixed"><parent link="f1391"/><child link="f1392"/></joint>
<link name="f1393"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1393" type="fixed"><parent link="f1392"/><child link="f1393"/></joint>
<link name="f1394"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1394" type="fixed"><parent link="f1393"/><child link="f1394"/></joint>
<link name="f1395"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1395" type="fixed"><parent link="f1394"/><child link="f1395"/></joint>
<link name="f1396"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1396" type="fixed"><parent link="f1395"/><child link="f1396"/></joint>
<link name="f1397"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1397" type="fixed"><parent link="f1396"/><child link="f1397"/></joint>
<link name="f1398"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1398" type="fixed"><parent link="f1397"/><child link="f1398"/></joint>
<link name="f1399"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1399" type="fixed"><parent link="f1398"/><child link="f1399"/></joint>
<link name="f1400"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1400" type="fixed"><parent link="f1399"/><child link="f1400"/></joint>
<link name="f1401"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1401" type="fixed"><parent link="f1400"/><child link="f1401"/></joint>
<link name="f1402"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1402" type="fixed"><parent link="f1401"/><child link="f1402"/></joint>
<link name="f1403"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1403" type="fixed"><parent link="f1402"/><child link="f1403"/></joint>
<link name="f1404"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1404" type="fixed"><parent link="f1403"/><child link="f1404"/></joint>
<link name="f1405"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1405" type="fixed"><parent link="f1404"/><child link="f1405"/></joint>
<link name="f1406"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1406" type="fixed"><parent link="f1405"/><child link="f1406"/></joint>
<link name="f1407"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1407" type="fixed"><parent link="f1406"/><child link="f1407"/></joint>
<link name="f1408"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1408" type="fixed"><parent link="f1407"/><child link="f1408"/></joint>
<link name="f1409"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1409" type="fixed"><parent link="f1408"/><child link="f1409"/></joint>
<link name="f1410"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1410" type="fixed"><parent link="f1409"/><child link="f1410"/></joint>
<link name="f1411"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1411" type="fixed"><parent link="f1410"/><child link="f1411"/></joint>
<link name="f1412"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1412" type="fixed"><parent link="f1411"/><child link="f1412"/></joint>
<link name="f1413"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1413" type="fixed"><parent link="f1412"/><child link="f1413"/></joint>
<link name="f1414"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1414" type="fixed"><parent link="f1413"/><child link="f1414"/></joint>
<link name="f1415"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1415" type="fixed"><parent link="f1414"/><child link="f1415"/></joint>
<link name="f1416"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1416" type="fixed"><parent link="f1415"/><child link="f1416"/></joint>
<link name="f1417"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1417" type="fixed"><parent link="f1416"/><child link="f1417"/></joint>
<link name="f1418"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1418" type="fixed"><parent link="f1417"/><child link="f1418"/></joint>
<link name="f1419"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1419" type="fixed"><parent link="f1418"/><child link="f1419"/></joint>
<link name="f1420"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1420" type="fixed"><parent link="f1419"/><child link="f1420"/></joint>
<link name="f1421"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1421" type="fixed"><parent link="f1420"/><child link="f1421"/></joint>
<link name="f1422"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1422" type="fixed"><parent link="f1421"/><child link="f1422"/></joint>
<link name="f1423"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1423" type="fixed"><parent link="f1422"/><child link="f1423"/></joint>
<link name="f1424"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1424" type="fixed"><parent link="f1423"/><child link="f1424"/></joint>
<link name="f1425"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1425" type="fixed"><parent link="f1424"/><child link="f1425"/></joint>
<link name="f1426"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1426" type="fixed"><parent link="f1425"/><child link="f1426"/></joint>
<link name="f1427"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1427" type="fixed"><parent link="f1426"/><child link="f1427"/></joint>
<link name="f1428"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1428" type="fixed"><parent link="f1427"/><child link="f1428"/></joint>
<link name="f1429"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1429" type="fixed"><parent link="f1428"/><child link="f1429"/></joint>
<link name="f1430"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1430" type="fixed"><parent link="f1429"/><child link="f1430"/></joint>
<link name="f1431"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1431" type="fixed"><parent link="f1430"/><child link="f1431"/></joint>
<link name="f1432"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1432" type="fixed"><parent link="f1431"/><child link="f1432"/></joint>
<link name="f1433"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1433" type="fixed"><parent link="f1432"/><child link="f1433"/></joint>
<link name="f1434"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1434" type="fixed"><parent link="f1433"/><child link="f1434"/></joint>
<link name="f1435"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1435" type="fixed"><parent link="f1434"/><child link="f1435"/></joint>
<link name="f1436"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1436" type="fixed"><parent link="f1435"/><child link="f1436"/></joint>
<link name="f1437"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1437" type="fixed"><parent link="f1436"/><child link="f1437"/></joint>
<link name="f1438"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1438" type="fixed"><parent link="f1437"/><child link="f1438"/></joint>
<link name="f1439"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1439" type="fixed"><parent link="f1438"/><child link="f1439"/></joint>
<link name="f1440"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1440" type="fixed"><parent link="f1439"/><child link="f1440"/></joint>
<link name="f1441"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1441" type="fixed"><parent link="f1440"/><child link="f1441"/></joint>
<link name="f1442"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1442" type="fixed"><parent link="f1441"/><child link="f1442"/></joint>
<link name="f1443"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1443" type="fixed"><parent link="f1442"/><child link="f1443"/></joint>
<link name="f1444"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1444" type="fixed"><parent link="f1443"/><child link="f1444"/></joint>
<link name="f1445"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1445" type="fixed"><parent link="f1444"/><child link="f1445"/></joint>
<link name="f1446"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1446" type="fixed"><parent link="f1445"/><child link="f1446"/></joint>
<link name="f1447"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1447" type="fixed"><parent link="f1446"/><child link="f1447"/></joint>
<link name="f1448"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1448" type="fixed"><parent link="f1447"/><child link="f1448"/></joint>
<link name="f1449"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1449" type="fixed"><parent link="f1448"/><child link="f1449"/></joint>
<link name="f1450"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1450" type="fixed"><parent link="f1449"/><child link="f1450"/></joint>
<link name="f1451"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1451" type="fixed"><parent link="f1450"/><child link="f1451"/></joint>
<link name="f1452"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1452" type="fixed"><parent link="f1451"/><child link="f1452"/></joint>
<link name="f1453"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1453" type="fixed"><parent link="f1452"/><child link="f1453"/></joint>
<link name="f1454"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1454" type="fixed"><parent link="f1453"/><child link="f1454"/></joint>
<link name="f1455"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1455" type="fixed"><parent link="f1454"/><child link="f1455"/></joint>
<link name="f1456"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1456" type="fixed"><parent link="f1455"/><child link="f1456"/></joint>
<link name="f1457"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1457" type="fixed"><parent link="f1456"/><child link="f1457"/></joint>
<link name="f1458"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1458" type="fixed"><parent link="f1457"/><child link="f1458"/></joint>
<link name="f1459"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1459" type="fixed"><parent link="f1458"/><child link="f1459"/></joint>
<link name="f1460"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1460" type="fixed"><parent link="f1459"/><child link="f1460"/></joint>
<link name="f1461"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1461" type="fixed"><parent link="f1460"/><child link="f1461"/></joint>
<link name="f1462"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1462" type="fixed"><parent link="f1461"/><child link="f1462"/></joint>
<link name="f1463"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1463" type="fixed"><parent link="f1462"/><child link="f1463"/></joint>
<link name="f1464"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1464" type="fixed"><parent link="f1463"/><child link="f1464"/></joint>
<link name="f1465"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1465" type="fixed"><parent link="f1464"/><child link="f1465"/></joint>
<link name="f1466"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1466" type="fixed"><parent link="f1465"/><child link="f1466"/></joint>
<link name="f1467"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1467" type="fixed"><parent link="f1466"/><child link="f1467"/></joint>
<link name="f1468"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1468" type="fixed"><parent link="f1467"/><child link="f1468"/></joint>
<link name="f1469"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1469" type="fixed"><parent link="f1468"/><child link="f1469"/></joint>
<link name="f1470"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1470" type="fixed"><parent link="f1469"/><child link="f1470"/></joint>
<link name="f1471"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1471" type="fixed"><parent link="f1470"/><child link="f1471"/></joint>
<link name="f1472"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1472" type="fixed"><parent link="f1471"/><child link="f1472"/></joint>
<link name="f1473"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1473" type="fixed"><parent link="f1472"/><child link="f1473"/></joint>
<link name="f1474"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1474" type="fixed"><parent link="f1473"/><child link="f1474"/></joint>
<link name="f1475"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1475" type="fixed"><parent link="f1474"/><child link="f1475"/></joint>
<link name="f1476"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1476" type="fixed"><parent link="f1475"/><child link="f1476"/></joint>
<link name="f1477"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1477" type="fixed"><parent link="f1476"/><child link="f1477"/></joint>
<link name="f1478"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1478" type="fixed"><parent link="f1477"/><child link="f1478"/></joint>
<link name="f1479"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1479" type="fixed"><parent link="f1478"/><child link="f1479"/></joint>
<link name="f1480"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1480" type="fixed"><parent link="f1479"/><child link="f1480"/></joint>
<link name="f1481"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1481" type="fixed"><parent link="f1480"/><child link="f1481"/></joint>
<link name="f1482"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1482" type="fixed"><parent link="f1481"/><child link="f1482"/></joint>
<link name="f1483"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1483" type="fixed"><parent link="f1482"/><child link="f1483"/></joint>
<link name="f1484"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1484" type="fixed"><parent link="f1483"/><child link="f1484"/></joint>
<link name="f1485"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1485" type="fixed"><parent link="f1484"/><child link="f1485"/></joint>
<link name="f1486"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1486" type="fixed"><parent link="f1485"/><child link="f1486"/></joint>
<link name="f1487"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1487" type="fixed"><parent link="f1486"/><child link="f1487"/></joint>
<link name="f1488"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1488" type="fixed"><parent link="f1487"/><child link="f1488"/></joint>
<link name="f1489"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1489" type="fixed"><parent link="f1488"/><child link="f1489"/></joint>
<link name="f1490"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1490" type="fixed"><parent link="f1489"/><child link="f1490"/></joint>
<link name="f1491"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1491" type="fixed"><parent link="f1490"/><child link="f1491"/></joint>
<link name="f1492"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1492" type="fixed"><parent link="f1491"/><child link="f1492"/></joint>
<link name="f1493"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1493" type="fixed"><parent link="f1492"/><child link="f1493"/></joint>
<link name="f1494"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1494" type="fixed"><parent link="f1493"/><child link="f1494"/></joint>
<link name="f1495"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1495" type="fixed"><parent link="f1494"/><child link="f1495"/></joint>
<link name="f1496"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1496" type="fixed"><parent link="f1495"/><child link="f1496"/></joint>
<link name="f1497"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1497" type="fixed"><parent link="f1496"/><child link="f1497"/></joint>
<link name="f1498"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1498" type="fixed"><parent link="f1497"/><child link="f1498"/></joint>
<link name="f1499"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1499" type="fixed"><parent link="f1498"/><child link="f1499"/></joint>
<link name="f1500"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1500" type="fixed"><parent link="f1499"/><child link="f1500"/></joint>
<link name="f1501"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1501" type="fixed"><parent link="f1500"/><child link="f1501"/></joint>
<link name="f1502"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1502" type="fixed"><parent link="f1501"/><child link="f1502"/></joint>
<link name="f1503"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1503" type="fixed"><parent link="f1502"/><child link="f1503"/></joint>
<link name="f1504"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1504" type="fixed"><parent link="f1503"/><child link="f1504"/></joint>
<link name="f1505"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1505" type="fixed"><parent link="f1504"/><child link="f1505"/></joint>
<link name="f1506"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1506" type="fixed"><parent link="f1505"/><child link="f1506"/></joint>
<link name="f1507"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1507" type="fixed"><parent link="f1506"/><child link="f1507"/></joint>
<link name="f1508"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1508" type="fixed"><parent link="f1507"/><child link="f1508"/></joint>
<link name="f1509"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1509" type="fixed"><parent link="f1508"/><child link="f1509"/></joint>
<link name="f1510"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1510" type="fixed"><parent link="f1509"/><child link="f1510"/></joint>
<link name="f1511"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1511" type="fixed"><parent link="f1510"/><child link="f1511"/></joint>
<link name="f1512"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1512" type="fixed"><parent link="f1511"/><child link="f1512"/></joint>
<link name="f1513"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1513" type="fixed"><parent link="f1512"/><child link="f1513"/></joint>
<link name="f1514"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1514" type="fixed"><parent link="f1513"/><child link="f1514"/></joint>
<link name="f1515"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1515" type="fixed"><parent link="f1514"/><child link="f1515"/></joint>
<link name="f1516"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1516" type="fixed"><parent link="f1515"/><child link="f1516"/></joint>
<link name="f1517"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1517" type="fixed"><parent link="f1516"/><child link="f1517"/></joint>
<link name="f1518"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1518" type="fixed"><parent link="f1517"/><child link="f1518"/></joint>
<link name="f1519"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1519" type="fixed"><parent link="f1518"/><child link="f1519"/></joint>
<link name="f1520"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1520" type="fixed"><parent link="f1519"/><child link="f1520"/></joint>
<link name="f1521"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1521" type="fixed"><parent link="f1520"/><child link="f1521"/></joint>
<link name="f1522"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1522" type="fixed"><parent link="f1521"/><child link="f1522"/></joint>
<link name="f1523"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1523" type="fixed"><parent link="f1522"/><child link="f1523"/></joint>
<link name="f1524"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1524" type="fixed"><parent link="f1523"/><child link="f1524"/></joint>
<link name="f1525"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1525" type="fixed"><parent link="f1524"/><child link="f1525"/></joint>
<link name="f1526"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1526" type="fixed"><parent link="f1525"/><child link="f1526"/></joint>
<link name="f1527"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1527" type="fixed"><parent link="f1526"/><child link="f1527"/></joint>
<link name="f1528"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1528" type="fixed"><parent link="f1527"/><child link="f1528"/></joint>
<link name="f1529"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1529" type="fixed"><parent link="f1528"/><child link="f1529"/></joint>
<link name="f1530"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1530" type="fixed"><parent link="f1529"/><child link="f1530"/></joint>
<link name="f1531"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1531" type="fixed"><parent link="f1530"/><child link="f1531"/></joint>
<link name="f1532"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1532" type="fixed"><parent link="f1531"/><child link="f1532"/></joint>
<link name="f1533"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1533" type="fixed"><parent link="f1532"/><child link="f1533"/></joint>
<link name="f1534"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1534" type="fixed"><parent link="f1533"/><child link="f1534"/></joint>
<link name="f1535"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1535" type="fixed"><parent link="f1534"/><child link="f1535"/></joint>
<link name="f1536"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1536" type="fixed"><parent link="f1535"/><child link="f1536"/></joint>
<link name="f1537"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1537" type="fixed"><parent link="f1536"/><child link="f1537"/></joint>
<link name="f1538"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1538" type="fixed"><parent link="f1537"/><child link="f1538"/></joint>
<link name="f1539"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1539" type="fixed"><parent link="f1538"/><child link="f1539"/></joint>
<link name="f1540"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1540" type="fixed"><parent link="f1539"/><child link="f1540"/></joint>
<link name="f1541"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1541" type="fixed"><parent link="f1540"/><child link="f1541"/></joint>
<link name="f1542"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1542" type="fixed"><parent link="f1541"/><child link="f1542"/></joint>
<link name="f1543"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1543" type="fixed"><parent link="f1542"/><child link="f1543"/></joint>
<link name="f1544"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1544" type="fixed"><parent link="f1543"/><child link="f1544"/></joint>
<link name="f1545"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1545" type="fixed"><parent link="f1544"/><child link="f1545"/></joint>
<link name="f1546"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1546" type="fixed"><parent link="f1545"/><child link="f1546"/></joint>
<link name="f1547"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1547" type="fixed"><parent link="f1546"/><child link="f1547"/></joint>
<link name="f1548"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1548" type="fixed"><parent link="f1547"/><child link="f1548"/></joint>
<link name="f1549"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1549" type="fixed"><parent link="f1548"/><child link="f1549"/></joint>
<link name="f1550"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1550" type="fixed"><parent link="f1549"/><child link="f1550"/></joint>
<link name="f1551"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1551" type="fixed"><parent link="f1550"/><child link="f1551"/></joint>
<link name="f1552"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1552" type="fixed"><parent link="f1551"/><child link="f1552"/></joint>
<link name="f1553"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1553" type="fixed"><parent link="f1552"/><child link="f1553"/></joint>
<link name="f1554"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1554" type="fixed"><parent link="f1553"/><child link="f1554"/></joint>
<link name="f1555"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1555" type="fixed"><parent link="f1554"/><child link="f1555"/></joint>
<link name="f1556"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1556" type="fixed"><parent link="f1555"/><child link="f1556"/></joint>
<link name="f1557"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1557" type="fixed"><parent link="f1556"/><child link="f1557"/></joint>
<link name="f1558"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1558" type="fixed"><parent link="f1557"/><child link="f1558"/></joint>
<link name="f1559"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1559" type="fixed"><parent link="f1558"/><child link="f1559"/></joint>
<link name="f1560"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1560" type="fixed"><parent link="f1559"/><child link="f1560"/></joint>
<link name="f1561"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1561" type="fixed"><parent link="f1560"/><child link="f1561"/></joint>
<link name="f1562"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1562" type="fixed"><parent link="f1561"/><child link="f1562"/></joint>
<link name="f1563"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1563" type="fixed"><parent link="f1562"/><child link="f1563"/></joint>
<link name="f1564"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1564" type="fixed"><parent link="f1563"/><child link="f1564"/></joint>
<link name="f1565"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1565" type="fixed"><parent link="f1564"/><child link="f1565"/></joint>
<link name="f1566"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1566" type="fixed"><parent link="f1565"/><child link="f1566"/></joint>
<link name="f1567"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1567" type="fixed"><parent link="f1566"/><child link="f1567"/></joint>
<link name="f1568"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1568" type="fixed"><parent link="f1567"/><child link="f1568"/></joint>
<link name="f1569"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1569" type="fixed"><parent link="f1568"/><child link="f1569"/></joint>
<link name="f1570"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1570" type="fixed"><parent link="f1569"/><child link="f1570"/></joint>
<link name="f1571"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1571" type="fixed"><parent link="f1570"/><child link="f1571"/></joint>
<link name="f1572"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1572" type="fixed"><parent link="f1571"/><child link="f1572"/></joint>
<link name="f1573"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1573" type="fixed"><parent link="f1572"/><child link="f1573"/></joint>
<link name="f1574"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1574" type="fixed"><parent link="f1573"/><child link="f1574"/></joint>
<link name="f1575"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1575" type="fixed"><parent link="f1574"/><child link="f1575"/></joint>
<link name="f1576"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1576" type="fixed"><parent link="f1575"/><child link="f1576"/></joint>
<link name="f1577"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1577" type="fixed"><parent link="f1576"/><child link="f1577"/></joint>
<link name="f1578"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1578" type="fixed"><parent link="f1577"/><child link="f1578"/></joint>
<link name="f1579"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1579" type="fixed"><parent link="f1578"/><child link="f1579"/></joint>
<link name="f1580"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1580" type="fixed"><parent link="f1579"/><child link="f1580"/></joint>
<link name="f1581"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1581" type="fixed"><parent link="f1580"/><child link="f1581"/></joint>
<link name="f1582"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1582" type="fixed"><parent link="f1581"/><child link="f1582"/></joint>
<link name="f1583"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1583" type="fixed"><parent link="f1582"/><child link="f1583"/></joint>
<link name="f1584"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1584" type="fixed"><parent link="f1583"/><child link="f1584"/></joint>
<link name="f1585"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1585" type="fixed"><parent link="f1584"/><child link="f1585"/></joint>
<link name="f1586"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1586" type="fixed"><parent link="f1585"/><child link="f1586"/></joint>
<link name="f1587"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1587" type="fixed"><parent link="f1586"/><child link="f1587"/></joint>
<link name="f1588"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1588" type="fixed"><parent link="f1587"/><child link="f1588"/></joint>
<link name="f1589"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1589" type="fixed"><parent link="f1588"/><child link="f1589"/></joint>
<link name="f1590"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1590" type="fixed"><parent link="f1589"/><child link="f1590"/></joint>
<link name="f1591"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1591" type="fixed"><parent link="f1590"/><child link="f1591"/></joint>
<link name="f1592"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1592" type="fixed"><parent link="f1591"/><child link="f1592"/></joint>
<link name="f1593"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1593" type="fixed"><parent link="f1592"/><child link="f1593"/></joint>
<link name="f1594"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1594" type="fixed"><parent link="f1593"/><child link="f1594"/></joint>
<link name="f1595"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1595" type="fixed"><parent link="f1594"/><child link="f1595"/></joint>
<link name="f1596"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1596" type="fixed"><parent link="f1595"/><child link="f1596"/></joint>
<link name="f1597"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1597" type="fixed"><parent link="f1596"/><child link="f1597"/></joint>
<link name="f1598"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1598" type="fixed"><parent link="f1597"/><child link="f1598"/></joint>
<link name="f1599"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1599" type="fixed"><parent link="f1598"/><child link="f1599"/></joint>
<link name="f1600"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1600" type="fixed"><parent link="f1599"/><child link="f1600"/></joint>
<link name="f1601"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1601" type="fixed"><parent link="f1600"/><child link="f1601"/></joint>
<link name="f1602"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1602" type="fixed"><parent link="f1601"/><child link="f1602"/></joint>
<link name="f1603"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1603" type="fixed"><parent link="f1602"/><child link="f1603"/></joint>
<link name="f1604"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1604" type="fixed"><parent link="f1603"/><child link="f1604"/></joint>
<link name="f1605"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1605" type="fixed"><parent link="f1604"/><child link="f1605"/></joint>
<link name="f1606"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1606" type="fixed"><parent link="f1605"/><child link="f1606"/></joint>
<link name="f1607"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1607" type="fixed"><parent link="f1606"/><child link="f1607"/></joint>
<link name="f1608"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1608" type="fixed"><parent link="f1607"/><child link="f1608"/></joint>
<link name="f1609"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1609" type="fixed"><parent link="f1608"/><child link="f1609"/></joint>
<link name="f1610"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1610" type="fixed"><parent link="f1609"/><child link="f1610"/></joint>
<link name="f1611"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1611" type="fixed"><parent link="f1610"/><child link="f1611"/></joint>
<link name="f1612"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1612" type="fixed"><parent link="f1611"/><child link="f1612"/></joint>
<link name="f1613"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1613" type="fixed"><parent link="f1612"/><child link="f1613"/></joint>
<link name="f1614"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1614" type="fixed"><parent link="f1613"/><child link="f1614"/></joint>
<link name="f1615"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1615" type="fixed"><parent link="f1614"/><child link="f1615"/></joint>
<link name="f1616"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1616" type="fixed"><parent link="f1615"/><child link="f1616"/></joint>
<link name="f1617"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1617" type="fixed"><parent link="f1616"/><child link="f1617"/></joint>
<link name="f1618"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1618" type="fixed"><parent link="f1617"/><child link="f1618"/></joint>
<link name="f1619"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1619" type="fixed"><parent link="f1618"/><child link="f1619"/></joint>
<link name="f1620"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1620" type="fixed"><parent link="f1619"/><child link="f1620"/></joint>
<link name="f1621"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1621" type="fixed"><parent link="f1620"/><child link="f1621"/></joint>
<link name="f1622"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1622" type="fixed"><parent link="f1621"/><child link="f1622"/></joint>
<link name="f1623"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1623" type="fixed"><parent link="f1622"/><child link="f1623"/></joint>
<link name="f1624"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1624" type="fixed"><parent link="f1623"/><child link="f1624"/></joint>
<link name="f1625"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1625" type="fixed"><parent link="f1624"/><child link="f1625"/></joint>
<link name="f1626"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1626" type="fixed"><parent link="f1625"/><child link="f1626"/></joint>
<link name="f1627"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1627" type="fixed"><parent link="f1626"/><child link="f1627"/></joint>
<link name="f1628"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1628" type="fixed"><parent link="f1627"/><child link="f1628"/></joint>
<link name="f1629"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1629" type="fixed"><parent link="f1628"/><child link="f1629"/></joint>
<link name="f1630"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1630" type="fixed"><parent link="f1629"/><child link="f1630"/></joint>
<link name="f1631"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1631" type="fixed"><parent link="f1630"/><child link="f1631"/></joint>
<link name="f1632"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1632" type="fixed"><parent link="f1631"/><child link="f1632"/></joint>
<link name="f1633"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1633" type="fixed"><parent link="f1632"/><child link="f1633"/></joint>
<link name="f1634"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1634" type="fixed"><parent link="f1633"/><child link="f1634"/></joint>
<link name="f1635"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1635" type="fixed"><parent link="f1634"/><child link="f1635"/></joint>
<link name="f1636"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1636" type="fixed"><parent link="f1635"/><child link="f1636"/></joint>
<link name="f1637"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1637" type="fixed"><parent link="f1636"/><child link="f1637"/></joint>
<link name="f1638"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1638" type="fixed"><parent link="f1637"/><child link="f1638"/></joint>
<link name="f1639"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1639" type="fixed"><parent link="f1638"/><child link="f1639"/></joint>
<link name="f1640"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1640" type="fixed"><parent link="f1639"/><child link="f1640"/></joint>
<link name="f1641"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1641" type="fixed"><parent link="f1640"/><child link="f1641"/></joint>
<link name="f1642"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1642" type="fixed"><parent link="f1641"/><child link="f1642"/></joint>
<link name="f1643"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1643" type="fixed"><parent link="f1642"/><child link="f1643"/></joint>
<link name="f1644"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1644" type="fixed"><parent link="f1643"/><child link="f1644"/></joint>
<link name="f1645"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1645" type="fixed"><parent link="f1644"/><child link="f1645"/></joint>
<link name="f1646"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1646" type="fixed"><parent link="f1645"/><child link="f1646"/></joint>
<link name="f1647"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1647" type="fixed"><parent link="f1646"/><child link="f1647"/></joint>
<link name="f1648"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1648" type="fixed"><parent link="f1647"/><child link="f1648"/></joint>
<link name="f1649"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1649" type="fixed"><parent link="f1648"/><child link="f1649"/></joint>
<link name="f1650"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1650" type="fixed"><parent link="f1649"/><child link="f1650"/></joint>
<link name="f1651"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1651" type="fixed"><parent link="f1650"/><child link="f1651"/></joint>
<link name="f1652"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1652" type="fixed"><parent link="f1651"/><child link="f1652"/></joint>
<link name="f1653"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1653" type="fixed"><parent link="f1652"/><child link="f1653"/></joint>
<link name="f1654"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1654" type="fixed"><parent link="f1653"/><child link="f1654"/></joint>
<link name="f1655"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1655" type="fixed"><parent link="f1654"/><child link="f1655"/></joint>
<link name="f1656"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1656" type="fixed"><parent link="f1655"/><child link="f1656"/></joint>
<link name="f1657"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1657" type="fixed"><parent link="f1656"/><child link="f1657"/></joint>
<link name="f1658"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1658" type="fixed"><parent link="f1657"/><child link="f1658"/></joint>
<link name="f1659"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1659" type="fixed"><parent link="f1658"/><child link="f1659"/></joint>
<link name="f1660"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1660" type="fixed"><parent link="f1659"/><child link="f1660"/></joint>
<link name="f1661"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1661" type="fixed"><parent link="f1660"/><child link="f1661"/></joint>
<link name="f1662"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1662" type="fixed"><parent link="f1661"/><child link="f1662"/></joint>
<link name="f1663"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1663" type="fixed"><parent link="f1662"/><child link="f1663"/></joint>
<link name="f1664"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1664" type="fixed"><parent link="f1663"/><child link="f1664"/></joint>
<link name="f1665"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1665" type="fixed"><parent link="f1664"/><child link="f1665"/></joint>
<link name="f1666"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1666" type="fixed"><parent link="f1665"/><child link="f1666"/></joint>
<link name="f1667"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1667" type="fixed"><parent link="f1666"/><child link="f1667"/></joint>
<link name="f1668"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1668" type="fixed"><parent link="f1667"/><child link="f1668"/></joint>
<link name="f1669"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1669" type="fixed"><parent link="f1668"/><child link="f1669"/></joint>
<link name="f1670"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1670" type="fixed"><parent link="f1669"/><child link="f1670"/></joint>
<link name="f1671"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1671" type="fixed"><parent link="f1670"/><child link="f1671"/></joint>
<link name="f1672"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1672" type="fixed"><parent link="f1671"/><child link="f1672"/></joint>
<link name="f1673"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1673" type="fixed"><parent link="f1672"/><child link="f1673"/></joint>
<link name="f1674"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1674" type="fixed"><parent link="f1673"/><child link="f1674"/></joint>
<link name="f1675"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1675" type="fixed"><parent link="f1674"/><child link="f1675"/></joint>
<link name="f1676"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1676" type="fixed"><parent link="f1675"/><child link="f1676"/></joint>
<link name="f1677"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1677" type="fixed"><parent link="f1676"/><child link="f1677"/></joint>
<link name="f1678"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1678" type="fixed"><parent link="f1677"/><child link="f1678"/></joint>
<link name="f1679"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1679" type="fixed"><parent link="f1678"/><child link="f1679"/></joint>
<link name="f1680"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1680" type="fixed"><parent link="f1679"/><child link="f1680"/></joint>
<link name="f1681"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1681" type="fixed"><parent link="f1680"/><child link="f1681"/></joint>
<link name="f1682"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1682" type="fixed"><parent link="f1681"/><child link="f1682"/></joint>
<link name="f1683"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1683" type="fixed"><parent link="f1682"/><child link="f1683"/></joint>
<link name="f1684"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1684" type="fixed"><parent link="f1683"/><child link="f1684"/></joint>
<link name="f1685"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1685" type="fixed"><parent link="f1684"/><child link="f1685"/></joint>
<link name="f1686"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1686" type="fixed"><parent link="f1685"/><child link="f1686"/></joint>
<link name="f1687"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1687" type="fixed"><parent link="f1686"/><child link="f1687"/></joint>
<link name="f1688"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1688" type="fixed"><parent link="f1687"/><child link="f1688"/></joint>
<link name="f1689"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1689" type="fixed"><parent link="f1688"/><child link="f1689"/></joint>
<link name="f1690"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1690" type="fixed"><parent link="f1689"/><child link="f1690"/></joint>
<link name="f1691"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1691" type="fixed"><parent link="f1690"/><child link="f1691"/></joint>
<link name="f1692"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1692" type="fixed"><parent link="f1691"/><child link="f1692"/></joint>
<link name="f1693"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1693" type="fixed"><parent link="f1692"/><child link="f1693"/></joint>
<link name="f1694"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1694" type="fixed"><parent link="f1693"/><child link="f1694"/></joint>
<link name="f1695"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1695" type="fixed"><parent link="f1694"/><child link="f1695"/></joint>
<link name="f1696"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1696" type="fixed"><parent link="f1695"/><child link="f1696"/></joint>
<link name="f1697"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1697" type="fixed"><parent link="f1696"/><child link="f1697"/></joint>
<link name="f1698"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1698" type="fixed"><parent link="f1697"/><child link="f1698"/></joint>
<link name="f1699"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1699" type="fixed"><parent link="f1698"/><child link="f1699"/></joint>
<link name="f1700"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1700" type="fixed"><parent link="f1699"/><child link="f1700"/></joint>
<link name="f1701"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1701" type="fixed"><parent link="f1700"/><child link="f1701"/></joint>
<link name="f1702"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1702" type="fixed"><parent link="f1701"/><child link="f1702"/></joint>
<link name="f1703"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1703" type="fixed"><parent link="f1702"/><child link="f1703"/></joint>
<link name="f1704"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1704" type="fixed"><parent link="f1703"/><child link="f1704"/></joint>
<link name="f1705"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1705" type="fixed"><parent link="f1704"/><child link="f1705"/></joint>
<link name="f1706"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1706" type="fixed"><parent link="f1705"/><child link="f1706"/></joint>
<link name="f1707"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1707" type="fixed"><parent link="f1706"/><child link="f1707"/></joint>
<link name="f1708"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1708" type="fixed"><parent link="f1707"/><child link="f1708"/></joint>
<link name="f1709"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1709" type="fixed"><parent link="f1708"/><child link="f1709"/></joint>
<link name="f1710"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1710" type="fixed"><parent link="f1709"/><child link="f1710"/></joint>
<link name="f1711"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1711" type="fixed"><parent link="f1710"/><child link="f1711"/></joint>
<link name="f1712"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1712" type="fixed"><parent link="f1711"/><child link="f1712"/></joint>
<link name="f1713"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1713" type="fixed"><parent link="f1712"/><child link="f1713"/></joint>
<link name="f1714"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1714" type="fixed"><parent link="f1713"/><child link="f1714"/></joint>
<link name="f1715"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1715" type="fixed"><parent link="f1714"/><child link="f1715"/></joint>
<link name="f1716"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1716" type="fixed"><parent link="f1715"/><child link="f1716"/></joint>
<link name="f1717"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1717" type="fixed"><parent link="f1716"/><child link="f1717"/></joint>
<link name="f1718"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1718" type="fixed"><parent link="f1717"/><child link="f1718"/></joint>
<link name="f1719"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1719" type="fixed"><parent link="f1718"/><child link="f1719"/></joint>
<link name="f1720"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1720" type="fixed"><parent link="f1719"/><child link="f1720"/></joint>
<link name="f1721"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1721" type="fixed"><parent link="f1720"/><child link="f1721"/></joint>
<link name="f1722"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1722" type="fixed"><parent link="f1721"/><child link="f1722"/></joint>
<link name="f1723"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1723" type="fixed"><parent link="f1722"/><child link="f1723"/></joint>
<link name="f1724"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1724" type="fixed"><parent link="f1723"/><child link="f1724"/></joint>
<link name="f1725"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1725" type="fixed"><parent link="f1724"/><child link="f1725"/></joint>
<link name="f1726"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1726" type="fixed"><parent link="f1725"/><child link="f1726"/></joint>
<link name="f1727"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1727" type="fixed"><parent link="f1726"/><child link="f1727"/></joint>
<link name="f1728"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1728" type="fixed"><parent link="f1727"/><child link="f1728"/></joint>
<link name="f1729"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1729" type="fixed"><parent link="f1728"/><child link="f1729"/></joint>
<link name="f1730"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1730" type="fixed"><parent link="f1729"/><child link="f1730"/></joint>
<link name="f1731"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1731" type="fixed"><parent link="f1730"/><child link="f1731"/></joint>
<link name="f1732"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1732" type="fixed"><parent link="f1731"/><child link="f1732"/></joint>
<link name="f1733"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1733" type="fixed"><parent link="f1732"/><child link="f1733"/></joint>
<link name="f1734"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1734" type="fixed"><parent link="f1733"/><child link="f1734"/></joint>
<link name="f1735"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1735" type="fixed"><parent link="f1734"/><child link="f1735"/></joint>
<link name="f1736"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1736" type="fixed"><parent link="f1735"/><child link="f1736"/></joint>
<link name="f1737"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1737" type="fixed"><parent link="f1736"/><child link="f1737"/></joint>
<link name="f1738"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1738" type="fixed"><parent link="f1737"/><child link="f1738"/></joint>
<link name="f1739"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1739" type="fixed"><parent link="f1738"/><child link="f1739"/></joint>
<link name="f1740"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1740" type="fixed"><parent link="f1739"/><child link="f1740"/></joint>
<link name="f1741"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1741" type="fixed"><parent link="f1740"/><child link="f1741"/></joint>
<link name="f1742"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1742" type="fixed"><parent link="f1741"/><child link="f1742"/></joint>
<link name="f1743"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1743" type="fixed"><parent link="f1742"/><child link="f1743"/></joint>
<link name="f1744"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1744" type="fixed"><parent link="f1743"/><child link="f1744"/></joint>
<link name="f1745"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1745" type="fixed"><parent link="f1744"/><child link="f1745"/></joint>
<link name="f1746"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1746" type="fixed"><parent link="f1745"/><child link="f1746"/></joint>
<link name="f1747"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1747" type="fixed"><parent link="f1746"/><child link="f1747"/></joint>
<link name="f1748"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1748" type="fixed"><parent link="f1747"/><child link="f1748"/></joint>
<link name="f1749"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1749" type="fixed"><parent link="f1748"/><child link="f1749"/></joint>
<link name="f1750"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1750" type="fixed"><parent link="f1749"/><child link="f1750"/></joint>
<link name="f1751"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1751" type="fixed"><parent link="f1750"/><child link="f1751"/></joint>
<link name="f1752"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1752" type="fixed"><parent link="f1751"/><child link="f1752"/></joint>
<link name="f1753"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1753" type="fixed"><parent link="f1752"/><child link="f1753"/></joint>
<link name="f1754"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1754" type="fixed"><parent link="f1753"/><child link="f1754"/></joint>
<link name="f1755"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1755" type="fixed"><parent link="f1754"/><child link="f1755"/></joint>
<link name="f1756"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1756" type="fixed"><parent link="f1755"/><child link="f1756"/></joint>
<link name="f1757"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1757" type="fixed"><parent link="f1756"/><child link="f1757"/></joint>
<link name="f1758"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1758" type="fixed"><parent link="f1757"/><child link="f1758"/></joint>
<link name="f1759"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1759" type="fixed"><parent link="f1758"/><child link="f1759"/></joint>
<link name="f1760"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1760" type="fixed"><parent link="f1759"/><child link="f1760"/></joint>
<link name="f1761"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1761" type="fixed"><parent link="f1760"/><child link="f1761"/></joint>
<link name="f1762"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1762" type="fixed"><parent link="f1761"/><child link="f1762"/></joint>
<link name="f1763"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1763" type="fixed"><parent link="f1762"/><child link="f1763"/></joint>
<link name="f1764"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1764" type="fixed"><parent link="f1763"/><child link="f1764"/></joint>
<link name="f1765"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1765" type="fixed"><parent link="f1764"/><child link="f1765"/></joint>
<link name="f1766"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1766" type="fixed"><parent link="f1765"/><child link="f1766"/></joint>
<link name="f1767"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1767" type="fixed"><parent link="f1766"/><child link="f1767"/></joint>
<link name="f1768"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1768" type="fixed"><parent link="f1767"/><child link="f1768"/></joint>
<link name="f1769"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1769" type="fixed"><parent link="f1768"/><child link="f1769"/></joint>
<link name="f1770"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1770" type="fixed"><parent link="f1769"/><child link="f1770"/></joint>
<link name="f1771"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1771" type="fixed"><parent link="f1770"/><child link="f1771"/></joint>
<link name="f1772"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1772" type="fixed"><parent link="f1771"/><child link="f1772"/></joint>
<link name="f1773"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1773" type="fixed"><parent link="f1772"/><child link="f1773"/></joint>
<link name="f1774"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1774" type="fixed"><parent link="f1773"/><child link="f1774"/></joint>
<link name="f1775"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1775" type="fixed"><parent link="f1774"/><child link="f1775"/></joint>
<link name="f1776"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1776" type="fixed"><parent link="f1775"/><child link="f1776"/></joint>
<link name="f1777"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1777" type="fixed"><parent link="f1776"/><child link="f1777"/></joint>
<link name="f1778"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1778" type="fixed"><parent link="f1777"/><child link="f1778"/></joint>
<link name="f1779"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1779" type="fixed"><parent link="f1778"/><child link="f1779"/></joint>
<link name="f1780"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1780" type="fixed"><parent link="f1779"/><child link="f1780"/></joint>
<link name="f1781"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1781" type="fixed"><parent link="f1780"/><child link="f1781"/></joint>
<link name="f1782"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1782" type="fixed"><parent link="f1781"/><child link="f1782"/></joint>
<link name="f1783"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1783" type="fixed"><parent link="f1782"/><child link="f1783"/></joint>
<link name="f1784"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1784" type="fixed"><parent link="f1783"/><child link="f1784"/></joint>
<link name="f1785"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1785" type="fixed"><parent link="f1784"/><child link="f1785"/></joint>
<link name="f1786"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1786" type="fixed"><parent link="f1785"/><child link="f1786"/></joint>
<link name="f1787"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1787" type="fixed"><parent link="f1786"/><child link="f1787"/></joint>
<link name="f1788"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1788" type="fixed"><parent link="f1787"/><child link="f1788"/></joint>
<link name="f1789"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1789" type="fixed"><parent link="f1788"/><child link="f1789"/></joint>
<link name="f1790"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1790" type="fixed"><parent link="f1789"/><child link="f1790"/></joint>
<link name="f1791"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1791" type="fixed"><parent link="f1790"/><child link="f1791"/></joint>
<link name="f1792"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1792" type="fixed"><parent link="f1791"/><child link="f1792"/></joint>
<link name="f1793"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1793" type="fixed"><parent link="f1792"/><child link="f1793"/></joint>
<link name="f1794"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1794" type="fixed"><parent link="f1793"/><child link="f1794"/></joint>
<link name="f1795"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1795" type="fixed"><parent link="f1794"/><child link="f1795"/></joint>
<link name="f1796"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1796" type="fixed"><parent link="f1795"/><child link="f1796"/></joint>
<link name="f1797"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1797" type="fixed"><parent link="f1796"/><child link="f1797"/></joint>
<link name="f1798"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1798" type="fixed"><parent link="f1797"/><child link="f1798"/></joint>
<link name="f1799"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1799" type="fixed"><parent link="f1798"/><child link="f1799"/></joint>
<link name="f1800"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1800" type="fixed"><parent link="f1799"/><child link="f1800"/></joint>
<link name="f1801"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1801" type="fixed"><parent link="f1800"/><child link="f1801"/></joint>
<link name="f1802"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1802" type="fixed"><parent link="f1801"/><child link="f1802"/></joint>
<link name="f1803"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1803" type="fixed"><parent link="f1802"/><child link="f1803"/></joint>
<link name="f1804"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1804" type="fixed"><parent link="f1803"/><child link="f1804"/></joint>
<link name="f1805"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1805" type="fixed"><parent link="f1804"/><child link="f1805"/></joint>
<link name="f1806"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1806" type="fixed"><parent link="f1805"/><child link="f1806"/></joint>
<link name="f1807"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1807" type="fixed"><parent link="f1806"/><child link="f1807"/></joint>
<link name="f1808"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1808" type="fixed"><parent link="f1807"/><child link="f1808"/></joint>
<link name="f1809"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1809" type="fixed"><parent link="f1808"/><child link="f1809"/></joint>
<link name="f1810"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1810" type="fixed"><parent link="f1809"/><child link="f1810"/></joint>
<link name="f1811"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1811" type="fixed"><parent link="f1810"/><child link="f1811"/></joint>
<link name="f1812"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1812" type="fixed"><parent link="f1811"/><child link="f1812"/></joint>
<link name="f1813"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1813" type="fixed"><parent link="f1812"/><child link="f1813"/></joint>
<link name="f1814"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1814" type="fixed"><parent link="f1813"/><child link="f1814"/></joint>
<link name="f1815"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1815" type="fixed"><parent link="f1814"/><child link="f1815"/></joint>
<link name="f1816"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1816" type="fixed"><parent link="f1815"/><child link="f1816"/></joint>
<link name="f1817"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1817" type="fixed"><parent link="f1816"/><child link="f1817"/></joint>
<link name="f1818"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1818" type="fixed"><parent link="f1817"/><child link="f1818"/></joint>
<link name="f1819"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1819" type="fixed"><parent link="f1818"/><child link="f1819"/></joint>
<link name="f1820"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1820" type="fixed"><parent link="f1819"/><child link="f1820"/></joint>
<link name="f1821"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1821" type="fixed"><parent link="f1820"/><child link="f1821"/></joint>
<link name="f1822"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1822" type="fixed"><parent link="f1821"/><child link="f1822"/></joint>
<link name="f1823"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1823" type="fixed"><parent link="f1822"/><child link="f1823"/></joint>
<link name="f1824"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1824" type="fixed"><parent link="f1823"/><child link="f1824"/></joint>
<link name="f1825"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1825" type="fixed"><parent link="f1824"/><child link="f1825"/></joint>
<link name="f1826"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1826" type="fixed"><parent link="f1825"/><child link="f1826"/></joint>
<link name="f1827"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1827" type="fixed"><parent link="f1826"/><child link="f1827"/></joint>
<link name="f1828"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1828" type="fixed"><parent link="f1827"/><child link="f1828"/></joint>
<link name="f1829"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1829" type="fixed"><parent link="f1828"/><child link="f1829"/></joint>
<link name="f1830"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1830" type="fixed"><parent link="f1829"/><child link="f1830"/></joint>
<link name="f1831"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1831" type="fixed"><parent link="f1830"/><child link="f1831"/></joint>
<link name="f1832"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1832" type="fixed"><parent link="f1831"/><child link="f1832"/></joint>
<link name="f1833"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1833" type="fixed"><parent link="f1832"/><child link="f1833"/></joint>
<link name="f1834"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1834" type="fixed"><parent link="f1833"/><child link="f1834"/></joint>
<link name="f1835"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1835" type="fixed"><parent link="f1834"/><child link="f1835"/></joint>
<link name="f1836"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1836" type="fixed"><parent link="f1835"/><child link="f1836"/></joint>
<link name="f1837"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1837" type="fixed"><parent link="f1836"/><child link="f1837"/></joint>
<link name="f1838"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1838" type="fixed"><parent link="f1837"/><child link="f1838"/></joint>
<link name="f1839"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1839" type="fixed"><parent link="f1838"/><child link="f1839"/></joint>
<link name="f1840"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1840" type="fixed"><parent link="f1839"/><child link="f1840"/></joint>
<link name="f1841"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1841" type="fixed"><parent link="f1840"/><child link="f1841"/></joint>
<link name="f1842"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1842" type="fixed"><parent link="f1841"/><child link="f1842"/></joint>
<link name="f1843"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1843" type="fixed"><parent link="f1842"/><child link="f1843"/></joint>
<link name="f1844"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1844" type="fixed"><parent link="f1843"/><child link="f1844"/></joint>
<link name="f1845"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1845" type="fixed"><parent link="f1844"/><child link="f1845"/></joint>
<link name="f1846"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1846" type="fixed"><parent link="f1845"/><child link="f1846"/></joint>
<link name="f1847"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1847" type="fixed"><parent link="f1846"/><child link="f1847"/></joint>
<link name="f1848"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1848" type="fixed"><parent link="f1847"/><child link="f1848"/></joint>
<link name="f1849"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1849" type="fixed"><parent link="f1848"/><child link="f1849"/></joint>
<link name="f1850"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1850" type="fixed"><parent link="f1849"/><child link="f1850"/></joint>
<link name="f1851"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1851" type="fixed"><parent link="f1850"/><child link="f1851"/></joint>
<link name="f1852"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1852" type="fixed"><parent link="f1851"/><child link="f1852"/></joint>
<link name="f1853"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1853" type="fixed"><parent link="f1852"/><child link="f1853"/></joint>
<link name="f1854"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1854" type="fixed"><parent link="f1853"/><child link="f1854"/></joint>
<link name="f1855"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1855" type="fixed"><parent link="f1854"/><child link="f1855"/></joint>
<link name="f1856"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1856" type="fixed"><parent link="f1855"/><child link="f1856"/></joint>
<link name="f1857"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1857" type="fixed"><parent link="f1856"/><child link="f1857"/></joint>
<link name="f1858"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1858" type="fixed"><parent link="f1857"/><child link="f1858"/></joint>
<link name="f1859"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1859" type="fixed"><parent link="f1858"/><child link="f1859"/></joint>
<link name="f1860"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1860" type="fixed"><parent link="f1859"/><child link="f1860"/></joint>
<link name="f1861"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1861" type="fixed"><parent link="f1860"/><child link="f1861"/></joint>
<link name="f1862"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1862" type="fixed"><parent link="f1861"/><child link="f1862"/></joint>
<link name="f1863"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1863" type="fixed"><parent link="f1862"/><child link="f1863"/></joint>
<link name="f1864"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1864" type="fixed"><parent link="f1863"/><child link="f1864"/></joint>
<link name="f1865"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1865" type="fixed"><parent link="f1864"/><child link="f1865"/></joint>
<link name="f1866"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1866" type="fixed"><parent link="f1865"/><child link="f1866"/></joint>
<link name="f1867"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1867" type="fixed"><parent link="f1866"/><child link="f1867"/></joint>
<link name="f1868"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1868" type="fixed"><parent link="f1867"/><child link="f1868"/></joint>
<link name="f1869"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1869" type="fixed"><parent link="f1868"/><child link="f1869"/></joint>
<link name="f1870"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1870" type="fixed"><parent link="f1869"/><child link="f1870"/></joint>
<link name="f1871"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1871" type="fixed"><parent link="f1870"/><child link="f1871"/></joint>
<link name="f1872"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1872" type="fixed"><parent link="f1871"/><child link="f1872"/></joint>
<link name="f1873"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1873" type="fixed"><parent link="f1872"/><child link="f1873"/></joint>
<link name="f1874"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1874" type="fixed"><parent link="f1873"/><child link="f1874"/></joint>
<link name="f1875"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1875" type="fixed"><parent link="f1874"/><child link="f1875"/></joint>
<link name="f1876"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1876" type="fixed"><parent link="f1875"/><child link="f1876"/></joint>
<link name="f1877"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1877" type="fixed"><parent link="f1876"/><child link="f1877"/></joint>
<link name="f1878"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1878" type="fixed"><parent link="f1877"/><child link="f1878"/></joint>
<link name="f1879"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1879" type="fixed"><parent link="f1878"/><child link="f1879"/></joint>
<link name="f1880"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1880" type="fixed"><parent link="f1879"/><child link="f1880"/></joint>
<link name="f1881"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1881" type="fixed"><parent link="f1880"/><child link="f1881"/></joint>
<link name="f1882"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1882" type="fixed"><parent link="f1881"/><child link="f1882"/></joint>
<link name="f1883"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1883" type="fixed"><parent link="f1882"/><child link="f1883"/></joint>
<link name="f1884"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1884" type="fixed"><parent link="f1883"/><child link="f1884"/></joint>
<link name="f1885"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1885" type="fixed"><parent link="f1884"/><child link="f1885"/></joint>
<link name="f1886"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1886" type="fixed"><parent link="f1885"/><child link="f1886"/></joint>
<link name="f1887"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1887" type="fixed"><parent link="f1886"/><child link="f1887"/></joint>
<link name="f1888"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1888" type="fixed"><parent link="f1887"/><child link="f1888"/></joint>
<link name="f1889"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1889" type="fixed"><parent link="f1888"/><child link="f1889"/></joint>
<link name="f1890"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1890" type="fixed"><parent link="f1889"/><child link="f1890"/></joint>
<link name="f1891"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1891" type="fixed"><parent link="f1890"/><child link="f1891"/></joint>
<link name="f1892"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1892" type="fixed"><parent link="f1891"/><child link="f1892"/></joint>
<link name="f1893"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1893" type="fixed"><parent link="f1892"/><child link="f1893"/></joint>
<link name="f1894"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1894" type="fixed"><parent link="f1893"/><child link="f1894"/></joint>
<link name="f1895"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1895" type="fixed"><parent link="f1894"/><child link="f1895"/></joint>
<link name="f1896"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1896" type="fixed"><parent link="f1895"/><child link="f1896"/></joint>
<link name="f1897"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1897" type="fixed"><parent link="f1896"/><child link="f1897"/></joint>
<link name="f1898"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1898" type="fixed"><parent link="f1897"/><child link="f1898"/></joint>
<link name="f1899"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1899" type="fixed"><parent link="f1898"/><child link="f1899"/></joint>
<link name="f1900"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1900" type="fixed"><parent link="f1899"/><child link="f1900"/></joint>
<link name="f1901"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1901" type="fixed"><parent link="f1900"/><child link="f1901"/></joint>
<link name="f1902"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1902" type="fixed"><parent link="f1901"/><child link="f1902"/></joint>
<link name="f1903"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1903" type="fixed"><parent link="f1902"/><child link="f1903"/></joint>
<link name="f1904"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1904" type="fixed"><parent link="f1903"/><child link="f1904"/></joint>
<link name="f1905"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1905" type="fixed"><parent link="f1904"/><child link="f1905"/></joint>
<link name="f1906"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1906" type="fixed"><parent link="f1905"/><child link="f1906"/></joint>
<link name="f1907"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1907" type="fixed"><parent link="f1906"/><child link="f1907"/></joint>
<link name="f1908"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1908" type="fixed"><parent link="f1907"/><child link="f1908"/></joint>
<link name="f1909"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1909" type="fixed"><parent link="f1908"/><child link="f1909"/></joint>
<link name="f1910"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1910" type="fixed"><parent link="f1909"/><child link="f1910"/></joint>
<link name="f1911"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1911" type="fixed"><parent link="f1910"/><child link="f1911"/></joint>
<link name="f1912"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1912" type="fixed"><parent link="f1911"/><child link="f1912"/></joint>
<link name="f1913"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1913" type="fixed"><parent link="f1912"/><child link="f1913"/></joint>
<link name="f1914"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1914" type="fixed"><parent link="f1913"/><child link="f1914"/></joint>
<link name="f1915"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1915" type="fixed"><parent link="f1914"/><child link="f1915"/></joint>
<link name="f1916"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1916" type="fixed"><parent link="f1915"/><child link="f1916"/></joint>
<link name="f1917"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1917" type="fixed"><parent link="f1916"/><child link="f1917"/></joint>
<link name="f1918"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1918" type="fixed"><parent link="f1917"/><child link="f1918"/></joint>
<link name="f1919"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1919" type="fixed"><parent link="f1918"/><child link="f1919"/></joint>
<link name="f1920"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1920" type="fixed"><parent link="f1919"/><child link="f1920"/></joint>
<link name="f1921"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1921" type="fixed"><parent link="f1920"/><child link="f1921"/></joint>
<link name="f1922"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1922" type="fixed"><parent link="f1921"/><child link="f1922"/></joint>
<link name="f1923"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1923" type="fixed"><parent link="f1922"/><child link="f1923"/></joint>
<link name="f1924"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1924" type="fixed"><parent link="f1923"/><child link="f1924"/></joint>
<link name="f1925"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1925" type="fixed"><parent link="f1924"/><child link="f1925"/></joint>
<link name="f1926"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1926" type="fixed"><parent link="f1925"/><child link="f1926"/></joint>
<link name="f1927"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1927" type="fixed"><parent link="f1926"/><child link="f1927"/></joint>
<link name="f1928"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1928" type="fixed"><parent link="f1927"/><child link="f1928"/></joint>
<link name="f1929"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1929" type="fixed"><parent link="f1928"/><child link="f1929"/></joint>
<link name="f1930"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1930" type="fixed"><parent link="f1929"/><child link="f1930"/></joint>
<link name="f1931"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1931" type="fixed"><parent link="f1930"/><child link="f1931"/></joint>
<link name="f1932"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1932" type="fixed"><parent link="f1931"/><child link="f1932"/></joint>
<link name="f1933"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1933" type="fixed"><parent link="f1932"/><child link="f1933"/></joint>
<link name="f1934"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1934" type="fixed"><parent link="f1933"/><child link="f1934"/></joint>
<link name="f1935"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1935" type="fixed"><parent link="f1934"/><child link="f1935"/></joint>
<link name="f1936"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1936" type="fixed"><parent link="f1935"/><child link="f1936"/></joint>
<link name="f1937"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1937" type="fixed"><parent link="f1936"/><child link="f1937"/></joint>
<link name="f1938"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1938" type="fixed"><parent link="f1937"/><child link="f1938"/></joint>
<link name="f1939"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1939" type="fixed"><parent link="f1938"/><child link="f1939"/></joint>
<link name="f1940"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1940" type="fixed"><parent link="f1939"/><child link="f1940"/></joint>
<link name="f1941"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1941" type="fixed"><parent link="f1940"/><child link="f1941"/></joint>
<link name="f1942"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1942" type="fixed"><parent link="f1941"/><child link="f1942"/></joint>
<link name="f1943"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1943" type="fixed"><parent link="f1942"/><child link="f1943"/></joint>
<link name="f1944"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1944" type="fixed"><parent link="f1943"/><child link="f1944"/></joint>
<link name="f1945"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1945" type="fixed"><parent link="f1944"/><child link="f1945"/></joint>
<link name="f1946"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1946" type="fixed"><parent link="f1945"/><child link="f1946"/></joint>
<link name="f1947"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1947" type="fixed"><parent link="f1946"/><child link="f1947"/></joint>
<link name="f1948"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1948" type="fixed"><parent link="f1947"/><child link="f1948"/></joint>
<link name="f1949"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1949" type="fixed"><parent link="f1948"/><child link="f1949"/></joint>
<link name="f1950"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1950" type="fixed"><parent link="f1949"/><child link="f1950"/></joint>
<link name="f1951"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1951" type="fixed"><parent link="f1950"/><child link="f1951"/></joint>
<link name="f1952"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1952" type="fixed"><parent link="f1951"/><child link="f1952"/></joint>
<link name="f1953"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1953" type="fixed"><parent link="f1952"/><child link="f1953"/></joint>
<link name="f1954"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1954" type="fixed"><parent link="f1953"/><child link="f1954"/></joint>
<link name="f1955"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1955" type="fixed"><parent link="f1954"/><child link="f1955"/></joint>
<link name="f1956"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1956" type="fixed"><parent link="f1955"/><child link="f1956"/></joint>
<link name="f1957"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1957" type="fixed"><parent link="f1956"/><child link="f1957"/></joint>
<link name="f1958"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1958" type="fixed"><parent link="f1957"/><child link="f1958"/></joint>
<link name="f1959"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1959" type="fixed"><parent link="f1958"/><child link="f1959"/></joint>
<link name="f1960"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1960" type="fixed"><parent link="f1959"/><child link="f1960"/></joint>
<link name="f1961"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1961" type="fixed"><parent link="f1960"/><child link="f1961"/></joint>
<link name="f1962"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1962" type="fixed"><parent link="f1961"/><child link="f1962"/></joint>
<link name="f1963"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1963" type="fixed"><parent link="f1962"/><child link="f1963"/></joint>
<link name="f1964"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1964" type="fixed"><parent link="f1963"/><child link="f1964"/></joint>
<link name="f1965"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1965" type="fixed"><parent link="f1964"/><child link="f1965"/></joint>
<link name="f1966"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1966" type="fixed"><parent link="f1965"/><child link="f1966"/></joint>
<link name="f1967"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1967" type="fixed"><parent link="f1966"/><child link="f1967"/></joint>
<link name="f1968"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1968" type="fixed"><parent link="f1967"/><child link="f1968"/></joint>
<link name="f1969"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1969" type="fixed"><parent link="f1968"/><child link="f1969"/></joint>
<link name="f1970"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1970" type="fixed"><parent link="f1969"/><child link="f1970"/></joint>
<link name="f1971"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1971" type="fixed"><parent link="f1970"/><child link="f1971"/></joint>
<link name="f1972"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1972" type="fixed"><parent link="f1971"/><child link="f1972"/></joint>
<link name="f1973"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1973" type="fixed"><parent link="f1972"/><child link="f1973"/></joint>
<link name="f1974"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1974" type="fixed"><parent link="f1973"/><child link="f1974"/></joint>
<link name="f1975"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1975" type="fixed"><parent link="f1974"/><child link="f1975"/></joint>
<link name="f1976"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1976" type="fixed"><parent link="f1975"/><child link="f1976"/></joint>
<link name="f1977"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1977" type="fixed"><parent link="f1976"/><child link="f1977"/></joint>
<link name="f1978"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1978" type="fixed"><parent link="f1977"/><child link="f1978"/></joint>
<link name="f1979"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1979" type="fixed"><parent link="f1978"/><child link="f1979"/></joint>
<link name="f1980"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1980" type="fixed"><parent link="f1979"/><child link="f1980"/></joint>
<link name="f1981"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1981" type="fixed"><parent link="f1980"/><child link="f1981"/></joint>
<link name="f1982"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1982" type="fixed"><parent link="f1981"/><child link="f1982"/></joint>
<link name="f1983"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1983" type="fixed"><parent link="f1982"/><child link="f1983"/></joint>
<link name="f1984"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1984" type="fixed"><parent link="f1983"/><child link="f1984"/></joint>
<link name="f1985"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1985" type="fixed"><parent link="f1984"/><child link="f1985"/></joint>
<link name="f1986"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1986" type="fixed"><parent link="f1985"/><child link="f1986"/></joint>
<link name="f1987"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1987" type="fixed"><parent link="f1986"/><child link="f1987"/></joint>
<link name="f1988"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1988" type="fixed"><parent link="f1987"/><child link="f1988"/></joint>
<link name="f1989"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1989" type="fixed"><parent link="f1988"/><child link="f1989"/></joint>
<link name="f1990"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1990" type="fixed"><parent link="f1989"/><child link="f1990"/></joint>
<link name="f1991"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1991" type="fixed"><parent link="f1990"/><child link="f1991"/></joint>
<link name="f1992"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1992" type="fixed"><parent link="f1991"/><child link="f1992"/></joint>
<link name="f1993"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1993" type="fixed"><parent link="f1992"/><child link="f1993"/></joint>
<link name="f1994"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1994" type="fixed"><parent link="f1993"/><child link="f1994"/></joint>
<link name="f1995"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1995" type="fixed"><parent link="f1994"/><child link="f1995"/></joint>
<link name="f1996"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1996" type="fixed"><parent link="f1995"/><child link="f1996"/></joint>
<link name="f1997"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1997" type="fixed"><parent link="f1996"/><child link="f1997"/></joint>
<link name="f1998"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1998" type="fixed"><parent link="f1997"/><child link="f1998"/></joint>
<link name="f1999"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="fj1999" type="fixed"><parent link="f1998"/><child link="f1999"/></joint>
</robot>
