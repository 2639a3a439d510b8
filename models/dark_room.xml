<!--
  The paper's dark room: 7.6 x 5 x 2.3 m (x east, y north, z up; origin at the floor centre).
  Furniture (tables, chairs, shelves, boxes) gives depth structure; posters give visual texture;
  the walls and ceiling are plain and textureless. Four ceiling lights each light one
  quadrant, so a scenario can dim the room region by region (world.lighting.lights by name):
    light_ne (x > 0, y > 0)   light_se (x > 0, y < 0)   light_nw (x < 0, y > 0)   light_sw
  Textures are MuJoCo builtins (checker, random marks), so the model needs no image files.
-->
<mujoco model="dark_room">
  <visual>
    <!-- No headlight: the scenario's lighting section decides (sim/render/lighting.h). -->
    <headlight active="0" ambient="0 0 0" diffuse="0 0 0" specular="0 0 0"/>
    <quality shadowsize="2048"/>
  </visual>

  <asset>
    <texture name="floor_speckle" type="2d" builtin="flat" width="96" height="64"
             rgb1="0.42 0.40 0.37" mark="random" random="0.06" markrgb="0.75 0.72 0.68"/>
    <texture name="poster_checker" type="2d" builtin="checker" width="64" height="64"
             rgb1="0.92 0.90 0.84" rgb2="0.08 0.09 0.12" mark="random" random="0.04"
             markrgb="0.85 0.15 0.1"/>
    <texture name="poster_dots" type="2d" builtin="flat" width="64" height="48"
             rgb1="0.1 0.12 0.2" mark="random" random="0.15" markrgb="0.95 0.95 0.9"/>
    <texture name="poster_cross" type="2d" builtin="checker" width="256" height="256"
             rgb1="0.2 0.45 0.7" rgb2="0.95 0.85 0.3" mark="cross" markrgb="0.05 0.05 0.05"/>
    <texture name="poster_grid" type="2d" builtin="checker" width="256" height="256"
             rgb1="0.95 0.95 0.95" rgb2="0.6 0.1 0.1" mark="edge" markrgb="0.1 0.1 0.1"/>
    <texture name="cardboard" type="2d" builtin="flat" width="32" height="32"
             rgb1="0.62 0.47 0.30" mark="random" random="0.08" markrgb="0.35 0.25 0.15"/>
    <texture name="wood" type="2d" builtin="checker" width="128" height="128"
             rgb1="0.50 0.34 0.20" rgb2="0.44 0.29 0.17" mark="random" random="0.05"
             markrgb="0.3 0.2 0.1"/>

    <material name="floor" texture="floor_speckle" texrepeat="6 4" texuniform="false"/>
    <material name="wall" rgba="0.78 0.78 0.76 1" specular="0.05"/>
    <material name="ceiling" rgba="0.85 0.85 0.85 1" specular="0"/>
    <material name="poster_checker" texture="poster_checker" texrepeat="4 3"/>
    <material name="poster_dots" texture="poster_dots" texrepeat="1 1"/>
    <material name="poster_cross" texture="poster_cross" texrepeat="3 2"/>
    <material name="poster_grid" texture="poster_grid" texrepeat="5 5"/>
    <material name="cardboard" texture="cardboard" texrepeat="2 2"/>
    <material name="wood" texture="wood" texrepeat="4 4"/>
    <material name="metal" rgba="0.55 0.57 0.6 1" specular="0.4" shininess="0.6"/>
    <material name="plastic_black" rgba="0.08 0.08 0.08 1" specular="0.2"/>
    <material name="plastic_blue" rgba="0.15 0.25 0.55 1" specular="0.2"/>
  </asset>

  <default>
    <default class="room">
      <geom type="box" contype="1" conaffinity="1" condim="3"/>
      <default class="poster">
        <geom contype="0" conaffinity="0"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Ceiling lights, one per quadrant: downward hemispheres (cutoff 90) whose quadratic
         fall-off keeps each one's light mostly in its own quadrant. -->
    <light name="light_ne" pos="1.9 1.25 2.2" dir="0 0 -1" directional="false" cutoff="90"
           exponent="1" attenuation="1 0 0.15" diffuse="1.5 1.5 1.45" specular="0.15 0.15 0.15"
           ambient="0.05 0.05 0.05" castshadow="true"/>
    <light name="light_se" pos="1.9 -1.25 2.2" dir="0 0 -1" directional="false" cutoff="90"
           exponent="1" attenuation="1 0 0.15" diffuse="1.5 1.5 1.45" specular="0.15 0.15 0.15"
           ambient="0.05 0.05 0.05" castshadow="false"/>
    <light name="light_nw" pos="-1.9 1.25 2.2" dir="0 0 -1" directional="false" cutoff="90"
           exponent="1" attenuation="1 0 0.15" diffuse="1.5 1.5 1.45" specular="0.15 0.15 0.15"
           ambient="0.05 0.05 0.05" castshadow="false"/>
    <light name="light_sw" pos="-1.9 -1.25 2.2" dir="0 0 -1" directional="false" cutoff="90"
           exponent="1" attenuation="1 0 0.15" diffuse="1.5 1.5 1.45" specular="0.15 0.15 0.15"
           ambient="0.05 0.05 0.05" castshadow="false"/>

    <!-- Shell: inner faces at x = +-3.8, y = +-2.5, z = 0 and 2.3. Walls and posters are planes
         (one-sided, facing into the room) because MuJoCo 2.2.2 lights per vertex and draws a
         plane as a grid of 10 cm squares, so light falls off smoothly across a wall. -->
    <geom name="floor" type="plane" size="3.8 2.5 0.1" material="floor"/>
    <geom name="wall_east" type="plane" pos="3.8 0 1.15" xyaxes="0 -1 0 0 0 1"
          size="2.5 1.15 0.1" material="wall"/>
    <geom name="wall_west" type="plane" pos="-3.8 0 1.15" xyaxes="0 1 0 0 0 1"
          size="2.5 1.15 0.1" material="wall"/>
    <geom name="wall_north" type="plane" pos="0 2.5 1.15" xyaxes="1 0 0 0 0 1"
          size="3.8 1.15 0.1" material="wall"/>
    <geom name="wall_south" type="plane" pos="0 -2.5 1.15" xyaxes="-1 0 0 0 0 1"
          size="3.8 1.15 0.1" material="wall"/>
    <geom name="ceiling" type="plane" pos="0 0 2.3" xyaxes="1 0 0 0 -1 0" size="3.8 2.5 0.1"
          material="ceiling" contype="0" conaffinity="0"/>

    <!-- Posters, 1 cm in front of their wall: three on the east wall (ahead of the default
         start pose), one on the north and two on the west wall. The south wall stays plain. -->
    <geom name="poster_east_1" class="poster" type="plane" pos="3.79 0.9 1.45"
          xyaxes="0 -1 0 0 0 1" size="0.5 0.4 0.05" material="poster_checker"/>
    <geom name="poster_east_2" class="poster" type="plane" pos="3.79 -0.5 1.6"
          xyaxes="0 -1 0 0 0 1" size="0.45 0.35 0.05" material="poster_dots"/>
    <geom name="poster_east_3" class="poster" type="plane" pos="3.79 -1.6 1.3"
          xyaxes="0 -1 0 0 0 1" size="0.3 0.45 0.05" material="poster_cross"/>
    <geom name="poster_north_1" class="poster" type="plane" pos="1.2 2.49 1.4"
          xyaxes="1 0 0 0 0 1" size="0.6 0.45 0.05" material="poster_grid"/>
    <geom name="poster_west_1" class="poster" type="plane" pos="-3.79 0.3 1.5"
          xyaxes="0 1 0 0 0 1" size="0.7 0.5 0.05" material="poster_checker"/>
    <geom name="poster_west_2" class="poster" type="plane" pos="-3.79 -1.7 1.3"
          xyaxes="0 1 0 0 0 1" size="0.4 0.4 0.05" material="poster_dots"/>

    <!-- Table 1 (1.6 x 0.8 x 0.75 m) in the east half, with a box on it. -->
    <body name="table_1" pos="2.2 0.6 0">
      <geom class="room" pos="0 0 0.73" size="0.8 0.4 0.02" material="wood"/>
      <geom class="room" pos="0.75 0.35 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="-0.75 0.35 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="0.75 -0.35 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="-0.75 -0.35 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="0.3 0.1 0.87" size="0.15 0.12 0.12" material="cardboard"/>
    </body>
    <!-- Chair in front of table 1. -->
    <body name="chair_1" pos="2.3 -1.3 0" euler="0 0 160">
      <geom class="room" pos="0 0 0.45" size="0.22 0.22 0.025" material="plastic_blue"/>
      <geom class="room" pos="-0.2 0 0.72" size="0.02 0.22 0.25" material="plastic_blue"/>
      <geom class="room" pos="0.18 0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="-0.18 0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="0.18 -0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="-0.18 -0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
    </body>
    <!-- Shelf against the east wall (south part): frame and four boards with boxes. -->
    <body name="shelf_1" pos="3.5 -0.9 0">
      <geom class="room" pos="0 0.6 0.9" size="0.2 0.02 0.9" material="metal"/>
      <geom class="room" pos="0 -0.6 0.9" size="0.2 0.02 0.9" material="metal"/>
      <geom class="room" pos="0 0 0.05" size="0.2 0.6 0.015" material="wood"/>
      <geom class="room" pos="0 0 0.55" size="0.2 0.6 0.015" material="wood"/>
      <geom class="room" pos="0 0 1.05" size="0.2 0.6 0.015" material="wood"/>
      <geom class="room" pos="0 0 1.55" size="0.2 0.6 0.015" material="wood"/>
      <geom class="room" pos="0 -0.3 0.22" size="0.15 0.2 0.15" material="cardboard"/>
      <geom class="room" pos="0 0.3 0.72" size="0.15 0.15 0.15" material="cardboard"/>
      <geom class="room" pos="0 -0.2 1.17" size="0.12 0.25 0.1" material="plastic_black"/>
      <geom class="room" pos="0 0.35 1.2" size="0.1 0.1 0.13" material="cardboard"/>
    </body>
    <!-- Stacked boxes on the floor, north-east. -->
    <body name="boxes_1" pos="2.9 1.8 0">
      <geom class="room" pos="0 0 0.25" size="0.3 0.3 0.25" material="cardboard"/>
      <geom class="room" pos="0.05 -0.05 0.7" size="0.22 0.2 0.2" material="cardboard" euler="0 0 15"/>
      <geom class="room" pos="-0.6 0.1 0.18" size="0.2 0.25 0.18" material="cardboard"/>
    </body>
    <!-- A box on the floor in the middle of the east half (near-field depth). -->
    <geom name="box_floor_1" class="room" pos="1.3 -1.2 0.2" size="0.25 0.2 0.2"
          material="cardboard" euler="0 0 -25"/>

    <!-- West half: table 2 with two chairs, a tall shelf on the north wall, boxes. -->
    <body name="table_2" pos="-2.0 -0.6 0" euler="0 0 90">
      <geom class="room" pos="0 0 0.73" size="0.7 0.45 0.02" material="wood"/>
      <geom class="room" pos="0.65 0.4 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="-0.65 0.4 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="0.65 -0.4 0.36" size="0.025 0.025 0.36" material="metal"/>
      <geom class="room" pos="-0.65 -0.4 0.36" size="0.025 0.025 0.36" material="metal"/>
    </body>
    <body name="chair_2" pos="-1.3 -0.6 0" euler="0 0 180">
      <geom class="room" pos="0 0 0.45" size="0.22 0.22 0.025" material="plastic_black"/>
      <geom class="room" pos="-0.2 0 0.72" size="0.02 0.22 0.25" material="plastic_black"/>
      <geom class="room" pos="0.18 0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="-0.18 0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="0.18 -0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="-0.18 -0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
    </body>
    <body name="chair_3" pos="-2.7 -0.6 0">
      <geom class="room" pos="0 0 0.45" size="0.22 0.22 0.025" material="plastic_blue"/>
      <geom class="room" pos="-0.2 0 0.72" size="0.02 0.22 0.25" material="plastic_blue"/>
      <geom class="room" pos="0.18 0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="-0.18 0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="0.18 -0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
      <geom class="room" pos="-0.18 -0.18 0.22" size="0.015 0.015 0.22" material="metal"/>
    </body>
    <body name="shelf_2" pos="-1.5 2.3 0" euler="0 0 90">
      <geom class="room" pos="0 0.8 1.0" size="0.18 0.02 1.0" material="metal"/>
      <geom class="room" pos="0 -0.8 1.0" size="0.18 0.02 1.0" material="metal"/>
      <geom class="room" pos="0 0 0.05" size="0.18 0.8 0.015" material="wood"/>
      <geom class="room" pos="0 0 0.65" size="0.18 0.8 0.015" material="wood"/>
      <geom class="room" pos="0 0 1.25" size="0.18 0.8 0.015" material="wood"/>
      <geom class="room" pos="0 0 1.85" size="0.18 0.8 0.015" material="wood"/>
      <geom class="room" pos="0 0.4 0.25" size="0.14 0.25 0.18" material="cardboard"/>
      <geom class="room" pos="0 -0.45 0.85" size="0.14 0.2 0.18" material="cardboard"/>
      <geom class="room" pos="0 0.2 1.4" size="0.12 0.3 0.13" material="plastic_blue"/>
    </body>
    <body name="boxes_2" pos="-3.2 -1.9 0">
      <geom class="room" pos="0 0 0.3" size="0.35 0.3 0.3" material="cardboard"/>
      <geom class="room" pos="0.7 0.1 0.2" size="0.25 0.25 0.2" material="cardboard" euler="0 0 30"/>
    </body>
  </worldbody>
</mujoco>
