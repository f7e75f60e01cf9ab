<?xml version="1.0"?>
<robot name="chain">
<link name="l0"><collision><geometry><capsule radius="0.05" length="0.2"/></geometry></collision></link>
<link name="l1"><collision><geometry><capsule radius="0.05" length="0.2"/></geometry></collision></link>
<link name="l2"><collision><geometry><capsule radius="0.05" length="0.2"/></geometry></collision></link>
<link name="l3"><collision><geometry><capsule radius="0.05" length="0.2"/></geometry></collision></link>
<joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0.1" rpy="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.1" rpy="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.1" rpy="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<joint name="m" type="revolute"><parent link="l3"/><child link="tip"/><axis xyz="1 0 0"/><mimic joint="j1" multiplier="2" offset="0.1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<link name="tip"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual><collision><geometry><mesh filename="package://p/tip.stl" scale="1 1 1"/></geometry></collision></link>
<!-- <joint name="c"><parent link="tip"/><child link="l0"/></joint> -->
</robot>
