<!-- Joint x moves link arm; a link elsewhere is also called x. -->
<robot name="shared">
  <link name="base"/>
  <link name="x"/>
  <link name="arm"/>
  <joint name="fix" type="fixed"><parent link="base"/><child link="x"/><origin xyz="0 0 1"/></joint>
  <joint name="x" type="continuous"><parent link="x"/><child link="arm"/><origin xyz="1 0 0"/></joint>
</robot>
