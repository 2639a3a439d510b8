<!--
  An open floor and nothing else: the world for controller regressions, where only the flight
  stack is under test and nothing may collide but the floor (x east, y north, z up; origin on
  the floor). A plain grid texture and one overhead light make it viewable.
-->
<mujoco model="open_floor">
  <asset>
    <texture name="open_floor_grid" type="2d" builtin="checker" width="64" height="64"
             rgb1="0.45 0.45 0.45" rgb2="0.35 0.35 0.35" mark="edge" markrgb="0.2 0.2 0.2"/>
    <material name="open_floor" texture="open_floor_grid" texrepeat="20 20"/>
  </asset>
  <worldbody>
    <geom name="open_floor" type="plane" size="20 20 0.1" material="open_floor"/>
    <light name="open_floor_sun" pos="0 0 10" dir="0 0 -1" directional="true" castshadow="false"/>
  </worldbody>
</mujoco>
