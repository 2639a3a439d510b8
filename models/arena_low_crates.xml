<!--
  Props for the flight arena (flight_arena.xml), composed with it by a scenario's world.props:
  four low crates stored on the floor inside the rectangle, 0.3-0.6 m tall, so at least 0.6 m
  below the flight altitude of 1.2 m. They are for the dark flight. There, from the west half,
  the forward camera looks east at the storage zone 6 m away, at the edge of the D435's range,
  and the colour image shows nothing: depth would have nothing to track. With the crates it
  sees them 2-4 m ahead, against the floor. The lit flight runs without them.
-->
<mujoco model="arena_low_crates">
  <asset>
    <texture name="low_crate" type="2d" builtin="flat" width="32" height="32"
             rgb1="0.55 0.42 0.28" mark="random" random="0.1" markrgb="0.3 0.22 0.12"/>
    <material name="low_crate" texture="low_crate" texrepeat="2 2"/>
  </asset>
  <worldbody>
    <geom name="low_crate_1" type="box" pos="-0.3 0.05 0.2" size="0.3 0.25 0.2"
          material="low_crate" euler="0 0 25"/>
    <geom name="low_crate_2" type="box" pos="0.6 -0.7 0.25" size="0.25 0.3 0.25"
          material="low_crate" euler="0 0 -20"/>
    <geom name="low_crate_3" type="box" pos="0.9 0.65 0.15" size="0.35 0.25 0.15"
          material="low_crate" euler="0 0 40"/>
    <geom name="low_crate_4" type="box" pos="1.8 -0.1 0.3" size="0.3 0.3 0.3"
          material="low_crate" euler="0 0 15"/>
  </worldbody>
</mujoco>
