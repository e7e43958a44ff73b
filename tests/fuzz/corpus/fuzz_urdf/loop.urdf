<robot name="r">
<link name="a"/>
<link name="b"/>
<link name="c"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1"/></joint>
<joint name="k" type="revolute"><parent link="b"/><child link="a"/><limit lower="0" upper="1"/></joint>
</robot>
