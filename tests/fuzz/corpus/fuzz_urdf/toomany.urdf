<robot name="r">
<link name="l0"/>
<link name="l1"/>
<joint name="j1" type="continuous"><parent link="l0"/><child link="l1"/></joint>
<link name="l2"/>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/></joint>
<link name="l3"/>
<joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/></joint>
<link name="l4"/>
<joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/></joint>
<link name="l5"/>
<joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/></joint>
<link name="l6"/>
<joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/></joint>
<link name="l7"/>
<joint name="j7" type="continuous"><parent link="l6"/><child link="l7"/></joint>
<link name="l8"/>
<joint name="j8" type="continuous"><parent link="l7"/><child link="l8"/></joint>
<link name="l9"/>
<joint name="j9" type="continuous"><parent link="l8"/><child link="l9"/></joint>
<link name="l10"/>
<joint name="j10" type="continuous"><parent link="l9"/><child link="l10"/></joint>
<link name="l11"/>
<joint name="j11" type="continuous"><parent link="l10"/><child link="l11"/></joint>
<link name="l12"/>
<joint name="j12" type="continuous"><parent link="l11"/><child link="l12"/></joint>
<link name="l13"/>
<joint name="j13" type="continuous"><parent link="l12"/><child link="l13"/></joint>
<link name="l14"/>
<joint name="j14" type="continuous"><parent link="l13"/><child link="l14"/></joint>
<link name="l15"/>
<joint name="j15" type="continuous"><parent link="l14"/><child link="l15"/></joint>
<link name="l16"/>
<joint name="j16" type="continuous"><parent link="l15"/><child link="l16"/></joint>
<link name="l17"/>
<joint name="j17" type="continuous"><parent link="l16"/><child link="l17"/></joint>
</robot>
