<!-- Cart-pole with the parameters of lqbench's linear CartPole plant (envs/plants/cart_pole.py):
     cart mass M = 1.0 kg on a frictionless rail, a uniform pole of mass m = 0.1 kg and
     half-length l = 0.5 m (centre of mass l above the hinge, inertia m (2l)^2 / 12 about it),
     gravity g = 9.8 m/s^2, a horizontal force on the cart of at most 13 N (the linear plant's
     u_scale). Generalised coordinates: cart position x [m], pole angle theta [rad] about +y
     (theta = 0 upright, theta > 0 tilts the pole towards +x). No damping, armature, friction,
     limits or contacts, so the analytic model of the linear plant is this model's exact
     linearisation. -->
<mujoco model="lqbench cart-pole">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option gravity="0 0 -9.8" integrator="RK4" timestep="0.005">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <body name="cart" pos="0 0 0">
      <joint name="slider" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="1e-3 1e-3 1e-3"/>
      <geom name="cart" type="box" size="0.2 0.1 0.05" contype="0" conaffinity="0"/>
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0.5" mass="0.1" diaginertia="0.008333333333333333 0.008333333333333333 1e-6"/>
        <geom name="pole" type="capsule" fromto="0 0 0 0 0 1" size="0.02" contype="0" conaffinity="0"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="force" joint="slider" gear="1" ctrllimited="true" ctrlrange="-13 13"/>
  </actuator>
</mujoco>
