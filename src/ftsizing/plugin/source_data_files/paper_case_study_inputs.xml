<FASTOAD_model>
  <data>
    <aerodynamics>
      <wing>
        <oswald_efficiency is_input="True">0.8<!--Oswald span efficiency of the induced drag--></oswald_efficiency>
      </wing>
      <aircraft>
        <cruise>
          <CD0 is_input="True">0.024000909161995078<!--parasitic drag coefficient (calibrated)--></CD0>
        </cruise>
      </aircraft>
    </aerodynamics>
    <geometry>
      <tail>
        <horizontal>
          <surface units="m**2" is_input="True">0.07<!--horizontal tail area--></surface>
          <elevator>
            <area_ratio is_input="True">0.2<!--area of one elevator over its lifting surface's area--></area_ratio>
          </elevator>
        </horizontal>
        <vertical>
          <surface units="m**2" is_input="True">0.03<!--vertical tail area--></surface>
          <rudder>
            <area_ratio is_input="True">0.35<!--area of one rudder over its lifting surface's area--></area_ratio>
          </rudder>
        </vertical>
      </tail>
      <wing>
        <surface units="m**2" is_input="True">0.31<!--wing reference area--></surface>
        <span units="m" is_input="True">1.27<!--wing span--></span>
        <aileron>
          <area_ratio is_input="True">0.06<!--area of one aileron over the wing area--></area_ratio>
        </aileron>
      </wing>
      <vtol>
        <rotor>
          <x_arm units="m" is_input="True">0.5<!--longitudinal distance of the VTOL rotors from the centre of gravity (the paper: twice the mean aerodynamic chord)--></x_arm>
          <y_arm units="m" is_input="True">0.318<!--lateral distance of the VTOL rotors from the symmetry plane (the paper: middle of each half-wing)--></y_arm>
        </rotor>
      </vtol>
    </geometry>
    <mission>
      <cruise>
        <air_density units="kg/m**3" is_input="True">1.225<!--air density of the reference flight condition--></air_density>
        <speed units="m/s" is_input="True">19.0<!--cruise airspeed of the reference flight condition (eq 37: v_air)--></speed>
      </cruise>
    </mission>
    <propulsion>
      <forward>
        <thrust_to_weight is_input="True">0.35<!--thrust-to-weight ratio of the forward propulsion (Table 2: 0.35)--></thrust_to_weight>
      </forward>
      <vtol>
        <thrust_to_weight is_input="True">1.25<!--thrust-to-weight ratio of the VTOL propulsion, all VTOL rotors together (Table 2: 1.25)--></thrust_to_weight>
      </vtol>
    </propulsion>
    <weight>
      <aircraft>
        <fixed_mass units="kg" is_input="True">1.5045835326695776<!--mass not resized by the fault-tolerant sizing (structure, battery, avionics, payload), calibrated so that the initial design weighs the vehicle's mass--></fixed_mass>
      </aircraft>
      <flight_controls>
        <areal_density units="kg/m**2" is_input="True">1.5<!--mass per unit area of a control-surface panel--></areal_density>
        <servo>
          <reference>
            <area units="m**2" is_input="True">0.02<!--control-surface area the reference servo actuates--></area>
            <mass units="kg" is_input="True">0.009<!--mass of the reference servo of the scaling law--></mass>
          </reference>
        </servo>
      </flight_controls>
      <propulsion>
        <rotor>
          <reference>
            <esc_mass units="kg" is_input="True">0.012<!--ESC mass of the reference propulsion unit (mass scales with power)--></esc_mass>
            <max_thrust units="N" is_input="True">6.0<!--max thrust of the reference propulsion unit of the scaling laws--></max_thrust>
            <motor_mass units="kg" is_input="True">0.04<!--motor mass of the reference propulsion unit (mass scales with torque to the power 3/3.5)--></motor_mass>
            <propeller_mass units="kg" is_input="True">0.008<!--propeller mass of the reference propulsion unit (mass scales with diameter cubed)--></propeller_mass>
          </reference>
        </rotor>
      </propulsion>
    </weight>
  </data>
</FASTOAD_model>