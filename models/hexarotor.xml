<!--
  2.6 kg hexarotor of the F450 / NEO-11 class carrying a D435 and a VN-100-class IMU.
  Conventions the harness relies on (models/README.md, "Vehicle contract"):
    body "vehicle" with one free joint; its frame is B (x forward, y left, z up), centre of mass
    at its origin; site "imu" is frame I; camera "d435" (and site "d435") is the colour camera;
    actuators "rotor_0" .. "rotor_5" apply thrust [N] along their site's z and the reaction
    torque of their spin direction; custom numerics give the motor lag (sim/physics/rotor_model.h).
  Parameters: RotorS NEO-11 rotors (max 13.9 N each, moment constant 0.016754 m, time constant
  0.0182 s, arm 0.2895 m) on the RotorS firefly layout, spins cw, ccw, cw, ccw, cw, ccw. The
  thrust-to-weight ratio is 6 * 13.9 / (2.6 * 9.81) = 3.27. The inertia is the firefly's scaled
  by mass with Izz lowered to 0.130 so that Ixx + Iyy >= Izz holds without balanceinertia
  (research: evaluation_mpc_rendering_slurm.md 3.5).
-->
<mujoco model="hexarotor">
  <custom>
    <!-- First-order motor lag of the thrust, rising and falling [s] (RotorS neo11). -->
    <numeric name="rotor_time_constant_up_s" data="0.0182"/>
    <numeric name="rotor_time_constant_down_s" data="0.0182"/>
  </custom>

  <default>
    <default class="hexarotor_visual">
      <!-- Group 3 holds the vehicle's own geoms; the onboard camera does not draw that group. -->
      <geom group="3" contype="0" conaffinity="0" density="0"/>
    </default>
    <default class="hexarotor_collision">
      <geom group="3" density="0" rgba="0.2 0.2 0.2 1"/>
    </default>
  </default>

  <asset>
    <material name="hexarotor_frame" rgba="0.15 0.15 0.17 1" specular="0.3"/>
    <material name="hexarotor_prop_cw" rgba="0.8 0.35 0.1 0.6"/>
    <material name="hexarotor_prop_ccw" rgba="0.1 0.35 0.8 0.6"/>
  </asset>

  <worldbody>
    <body name="vehicle" pos="0 0 1">
      <freejoint name="vehicle_free"/>
      <inertial pos="0 0 0" mass="2.6" diaginertia="0.059 0.078 0.130"/>

      <geom name="hull" class="hexarotor_collision" type="box" size="0.11 0.09 0.045"
            material="hexarotor_frame"/>
      <geom name="skid_left" class="hexarotor_collision" type="capsule" size="0.012"
            fromto="0.12 0.16 -0.16 -0.12 0.16 -0.16"/>
      <geom name="skid_right" class="hexarotor_collision" type="capsule" size="0.012"
            fromto="0.12 -0.16 -0.16 -0.12 -0.16 -0.16"/>
      <geom class="hexarotor_visual" type="capsule" size="0.008"
            fromto="0.06 0.12 -0.045 0.10 0.16 -0.16" material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.008"
            fromto="-0.06 0.12 -0.045 -0.10 0.16 -0.16" material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.008"
            fromto="0.06 -0.12 -0.045 0.10 -0.16 -0.16" material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.008"
            fromto="-0.06 -0.12 -0.045 -0.10 -0.16 -0.16" material="hexarotor_frame"/>

      <!-- Arms and propeller disks (11 inch, radius 0.14 m), 0.037 m above the body frame. -->
      <geom class="hexarotor_visual" type="capsule" size="0.012" fromto="0 0 0 0.25072 0.14475 0.03"
            material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.012" fromto="0 0 0 0 0.2895 0.03"
            material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.012" fromto="0 0 0 -0.25072 0.14475 0.03"
            material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.012" fromto="0 0 0 -0.25072 -0.14475 0.03"
            material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.012" fromto="0 0 0 0 -0.2895 0.03"
            material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="capsule" size="0.012" fromto="0 0 0 0.25072 -0.14475 0.03"
            material="hexarotor_frame"/>
      <geom class="hexarotor_visual" type="cylinder" size="0.14 0.004" pos="0.25072 0.14475 0.037"
            material="hexarotor_prop_cw"/>
      <geom class="hexarotor_visual" type="cylinder" size="0.14 0.004" pos="0 0.2895 0.037"
            material="hexarotor_prop_ccw"/>
      <geom class="hexarotor_visual" type="cylinder" size="0.14 0.004" pos="-0.25072 0.14475 0.037"
            material="hexarotor_prop_cw"/>
      <geom class="hexarotor_visual" type="cylinder" size="0.14 0.004" pos="-0.25072 -0.14475 0.037"
            material="hexarotor_prop_ccw"/>
      <geom class="hexarotor_visual" type="cylinder" size="0.14 0.004" pos="0 -0.2895 0.037"
            material="hexarotor_prop_cw"/>
      <geom class="hexarotor_visual" type="cylinder" size="0.14 0.004" pos="0.25072 -0.14475 0.037"
            material="hexarotor_prop_ccw"/>

      <site name="rotor_0" pos="0.25072 0.14475 0.037"/>
      <site name="rotor_1" pos="0 0.2895 0.037"/>
      <site name="rotor_2" pos="-0.25072 0.14475 0.037"/>
      <site name="rotor_3" pos="-0.25072 -0.14475 0.037"/>
      <site name="rotor_4" pos="0 -0.2895 0.037"/>
      <site name="rotor_5" pos="0.25072 -0.14475 0.037"/>

      <!-- VN-100 on the frame, off the centre of mass so that lever-arm terms are exercised. -->
      <site name="imu" pos="0.03 -0.02 0.05" size="0.01"/>

      <!-- D435 colour camera, front-mounted and looking along body +x (G: x = -y_B, y = +z_B).
           fovy 42.64 deg gives fx = fy = 615 px at 640 x 480; the renderer sets it from the
           scenario. The mount pitch is set at load time (Plant::SetCameraPitch). -->
      <site name="d435" pos="0.13 0 -0.05" xyaxes="0 -1 0 0 0 1" size="0.01"/>
      <camera name="d435" pos="0.13 0 -0.05" xyaxes="0 -1 0 0 0 1" fovy="42.64"/>

      <!-- Optional onboard spot light beside the camera; the scenario turns it on. -->
      <light name="onboard_spot" pos="0.14 0 -0.07" dir="1 0 0" directional="false" active="false"
             cutoff="35" exponent="8" attenuation="1 0 0.05" diffuse="1 1 1" specular="0.2 0.2 0.2"
             ambient="0 0 0" castshadow="false"/>
    </body>
  </worldbody>

  <actuator>
    <!-- Thrust [N] along site z; yaw reaction torque = -dir * c_m * thrust with dir = +1 for ccw. -->
    <motor name="rotor_0" site="rotor_0" gear="0 0 1 0 0 0.016754" ctrllimited="true" ctrlrange="0 13.9"/>
    <motor name="rotor_1" site="rotor_1" gear="0 0 1 0 0 -0.016754" ctrllimited="true" ctrlrange="0 13.9"/>
    <motor name="rotor_2" site="rotor_2" gear="0 0 1 0 0 0.016754" ctrllimited="true" ctrlrange="0 13.9"/>
    <motor name="rotor_3" site="rotor_3" gear="0 0 1 0 0 -0.016754" ctrllimited="true" ctrlrange="0 13.9"/>
    <motor name="rotor_4" site="rotor_4" gear="0 0 1 0 0 0.016754" ctrllimited="true" ctrlrange="0 13.9"/>
    <motor name="rotor_5" site="rotor_5" gear="0 0 1 0 0 -0.016754" ctrllimited="true" ctrlrange="0 13.9"/>
  </actuator>
</mujoco>
