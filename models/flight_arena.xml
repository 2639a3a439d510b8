<!--
  Flight arena: a 12 x 8 x 5 m hall (x east, y north, z up; origin at the floor centre) for the
  paper's 4.8 x 1.95 m rectangle, which fits centred on the origin with more than 3.5 m to the
  east and west walls and 3 m to the north and south walls.
  The west half is lit (lights arena_lit_west, arena_lit_centre); the east half is very dark,
  with one dim light (arena_dark_east) that a scenario may turn off entirely. The rectangle
  crosses from one half into the other.
  Texture: a checker floor mat and posters in the lit half, boxes and pillars in both halves;
  the east walls, the ceiling and the floor outside the mat are plain.
  Textures are MuJoCo builtins, so the model needs no image files.
-->
<mujoco model="flight_arena">
  <visual>
    <headlight active="0" ambient="0 0 0" diffuse="0 0 0" specular="0 0 0"/>
    <quality shadowsize="2048"/>
  </visual>

  <asset>
    <texture name="arena_mat" type="2d" builtin="checker" width="64" height="64"
             rgb1="0.25 0.35 0.25" rgb2="0.55 0.6 0.5" mark="random" random="0.05"
             markrgb="0.9 0.9 0.85"/>
    <texture name="arena_poster_a" type="2d" builtin="checker" width="64" height="64"
             rgb1="0.95 0.95 0.9" rgb2="0.1 0.1 0.1" mark="random" random="0.05"
             markrgb="0.8 0.2 0.1"/>
    <texture name="arena_poster_b" type="2d" builtin="flat" width="64" height="48"
             rgb1="0.15 0.1 0.1" mark="random" random="0.15" markrgb="0.95 0.9 0.6"/>
    <texture name="arena_poster_c" type="2d" builtin="checker" width="64" height="64"
             rgb1="0.2 0.4 0.8" rgb2="0.95 0.8 0.2" mark="cross" markrgb="0.05 0.05 0.05"/>
    <texture name="arena_crate" type="2d" builtin="flat" width="32" height="32"
             rgb1="0.55 0.42 0.28" mark="random" random="0.1" markrgb="0.3 0.22 0.12"/>

    <material name="arena_floor" rgba="0.35 0.35 0.36 1" specular="0.05"/>
    <material name="arena_mat" texture="arena_mat" texrepeat="8 4"/>
    <material name="arena_wall" rgba="0.7 0.7 0.72 1" specular="0.05"/>
    <material name="arena_ceiling" rgba="0.6 0.6 0.6 1" specular="0"/>
    <material name="arena_poster_a" texture="arena_poster_a" texrepeat="3 2"/>
    <material name="arena_poster_b" texture="arena_poster_b" texrepeat="1 1"/>
    <material name="arena_poster_c" texture="arena_poster_c" texrepeat="3 3"/>
    <material name="arena_crate" texture="arena_crate" texrepeat="2 2"/>
    <material name="arena_pillar" rgba="0.5 0.5 0.55 1" specular="0.2"/>
  </asset>

  <default>
    <default class="arena_poster">
      <geom type="plane" contype="0" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <!-- Light: two bright downward spots over the west half (their cones end near x = 3 on the
         floor, near x = 1 at head height), one dim hemisphere in the east. -->
    <light name="arena_lit_west" pos="-4.0 0 4.8" dir="0 0 -1" directional="false" cutoff="55"
           exponent="2" attenuation="1 0 0.02" diffuse="1.8 1.8 1.75" specular="0.2 0.2 0.2"
           ambient="0.05 0.05 0.05" castshadow="true"/>
    <light name="arena_lit_centre" pos="-2.0 0 4.8" dir="0 0 -1" directional="false"
           cutoff="50" exponent="2" attenuation="1 0 0.02" diffuse="1.4 1.4 1.35"
           specular="0.1 0.1 0.1" ambient="0.03 0.03 0.03" castshadow="false"/>
    <light name="arena_dark_east" pos="4.0 0 4.8" dir="0 0 -1" directional="false" cutoff="90"
           exponent="1" attenuation="1 0 0.1" diffuse="0.15 0.15 0.15" specular="0 0 0"
           ambient="0 0 0" castshadow="false"/>

    <!-- Shell: planes facing into the hall (x = +-6, y = +-4, z = 0 and 5). -->
    <geom name="arena_floor" type="plane" size="6 4 0.2" material="arena_floor"/>
    <geom name="arena_mat" type="plane" pos="0 0 0.002" size="3.6 1.8 0.1" material="arena_mat"
          contype="0" conaffinity="0"/>
    <geom name="arena_wall_east" type="plane" pos="6 0 2.5" xyaxes="0 -1 0 0 0 1"
          size="4 2.5 0.2" material="arena_wall"/>
    <geom name="arena_wall_west" type="plane" pos="-6 0 2.5" xyaxes="0 1 0 0 0 1"
          size="4 2.5 0.2" material="arena_wall"/>
    <geom name="arena_wall_north" type="plane" pos="0 4 2.5" xyaxes="1 0 0 0 0 1"
          size="6 2.5 0.2" material="arena_wall"/>
    <geom name="arena_wall_south" type="plane" pos="0 -4 2.5" xyaxes="-1 0 0 0 0 1"
          size="6 2.5 0.2" material="arena_wall"/>
    <geom name="arena_ceiling" type="plane" pos="0 0 5" xyaxes="1 0 0 0 -1 0" size="6 4 0.2"
          material="arena_ceiling" contype="0" conaffinity="0"/>

    <!-- Posters in the lit west half (west wall and the west parts of the long walls). -->
    <geom name="arena_poster_w1" class="arena_poster" pos="-5.99 1.2 1.6" xyaxes="0 1 0 0 0 1"
          size="0.9 0.6 0.05" material="arena_poster_a"/>
    <geom name="arena_poster_w2" class="arena_poster" pos="-5.99 -1.5 1.3" xyaxes="0 1 0 0 0 1"
          size="0.7 0.7 0.05" material="arena_poster_b"/>
    <geom name="arena_poster_n1" class="arena_poster" pos="-3.0 3.99 1.5" xyaxes="1 0 0 0 0 1"
          size="0.8 0.6 0.05" material="arena_poster_c"/>
    <geom name="arena_poster_s1" class="arena_poster" pos="-2.5 -3.99 1.4" xyaxes="-1 0 0 0 0 1"
          size="0.9 0.5 0.05" material="arena_poster_a"/>

    <!-- Crates and pillars outside the rectangle, for depth structure in both halves. -->
    <geom name="arena_crate_1" type="box" pos="-4.5 2.6 0.4" size="0.4 0.4 0.4"
          material="arena_crate"/>
    <geom name="arena_crate_2" type="box" pos="-4.4 2.6 1.0" size="0.3 0.3 0.2"
          material="arena_crate" euler="0 0 20"/>
    <geom name="arena_crate_3" type="box" pos="-3.8 -2.8 0.3" size="0.5 0.3 0.3"
          material="arena_crate"/>
    <geom name="arena_crate_4" type="box" pos="4.3 2.4 0.35" size="0.35 0.45 0.35"
          material="arena_crate"/>
    <geom name="arena_crate_5" type="box" pos="4.6 -2.5 0.5" size="0.5 0.5 0.5"
          material="arena_crate" euler="0 0 35"/>
    <!-- A storage zone along the east end, 1.25-1.75 m beyond the rectangle's east edge: a long
         shelf with boxes, crate stacks at its ends and tall boxes along the long sides, so the
         forward camera (looking east) has depth structure within the D435's 6 m over the whole
         rectangle, also where the east half is too dark for the colour image. -->
    <body name="arena_shelf" pos="3.9 0 0">
      <geom type="box" pos="0 1.25 0.9" size="0.25 0.03 0.9" material="arena_pillar"/>
      <geom type="box" pos="0 -1.25 0.9" size="0.25 0.03 0.9" material="arena_pillar"/>
      <geom type="box" pos="0 0 0.35" size="0.25 1.25 0.02" material="arena_crate"/>
      <geom type="box" pos="0 0 0.95" size="0.25 1.25 0.02" material="arena_crate"/>
      <geom type="box" pos="0 0 1.55" size="0.25 1.25 0.02" material="arena_crate"/>
      <geom type="box" pos="0.02 -0.7 0.52" size="0.18 0.25 0.15" material="arena_crate"/>
      <geom type="box" pos="0.0 0.5 0.49" size="0.2 0.2 0.12" material="arena_crate"/>
      <geom type="box" pos="-0.02 -0.1 1.12" size="0.16 0.3 0.15" material="arena_crate"/>
      <geom type="box" pos="0.0 0.85 1.1" size="0.15 0.15 0.13" material="arena_crate"/>
      <geom type="box" pos="0.0 0.1 1.7" size="0.2 0.35 0.13" material="arena_crate"/>
      <geom type="box" pos="0.0 -0.9 1.68" size="0.15 0.18 0.11" material="arena_crate"/>
    </body>
    <geom name="arena_stack_se_1" type="box" pos="3.55 -2.4 0.45" size="0.4 0.4 0.45"
          material="arena_crate" euler="0 0 10"/>
    <geom name="arena_stack_se_2" type="box" pos="3.6 -2.35 1.15" size="0.3 0.3 0.25"
          material="arena_crate" euler="0 0 -15"/>
    <geom name="arena_stack_ne_1" type="box" pos="3.4 2.5 0.6" size="0.35 0.45 0.6"
          material="arena_crate" euler="0 0 -20"/>
    <geom name="arena_tall_box_s" type="box" pos="1.2 -2.65 0.7" size="0.3 0.3 0.7"
          material="arena_crate" euler="0 0 30"/>
    <geom name="arena_tall_box_n" type="box" pos="0.6 2.6 0.75" size="0.3 0.25 0.75"
          material="arena_crate" euler="0 0 -10"/>

    <geom name="arena_pillar_1" type="cylinder" pos="-1.5 2.8 2.5" size="0.2 2.5"
          material="arena_pillar"/>
    <geom name="arena_pillar_2" type="cylinder" pos="1.5 -2.8 2.5" size="0.2 2.5"
          material="arena_pillar"/>
    <geom name="arena_pillar_3" type="cylinder" pos="4.4 0.3 2.5" size="0.2 2.5"
          material="arena_pillar"/>
  </worldbody>
</mujoco>
