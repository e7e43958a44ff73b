2<robot><disable_collisions link1="base" link2="l2" reason="Never"/><disable_collisions link1="side" link2="l2"/></robot>
