<?xml version="1.0"?>
<!--
  offroad MAVLink dialect.

  Everything the vehicle says on the wire is a standard common.xml message. The only project
  message is the emulator's ground truth, which no common message carries (terrain class under
  the vehicle, collision, reset count). It is sent by `offroad sim` only, never by real hardware.
  Tools that do not know this dialect (mavlogdump.py, MAVProxy) show it as UNKNOWN_52500.

  Regenerate protocol/dialect/offroad.py after editing: python -m protocol.generate
-->
<mavlink>
  <include>common.xml</include>
  <version>3</version>
  <dialect>52</dialect>
  <enums>
    <enum name="OFFROAD_TERRAIN_CLASS">
      <description>Terrain classes of the simulation worlds (0 is the smoothest).</description>
      <entry value="0" name="OFFROAD_TERRAIN_SMOOTH"><description>Smooth.</description></entry>
      <entry value="1" name="OFFROAD_TERRAIN_MEDIUM"><description>Medium.</description></entry>
      <entry value="2" name="OFFROAD_TERRAIN_ROUGH"><description>Rough.</description></entry>
      <entry value="3" name="OFFROAD_TERRAIN_OBSTACLE"><description>Obstacle.</description></entry>
    </enum>
    <enum name="OFFROAD_TRUTH_FLAGS" bitmask="true">
      <description>Ground-truth condition flags of the emulated vehicle.</description>
      <entry value="1" name="OFFROAD_TRUTH_COLLIDED"><description>The vehicle is in contact with an obstacle.</description></entry>
      <entry value="2" name="OFFROAD_TRUTH_IN_TALL_GRASS"><description>The vehicle is in tall grass (ground camera blinded).</description></entry>
      <entry value="4" name="OFFROAD_TRUTH_UNDER_CANOPY"><description>The vehicle is under tree canopy (aerial view blinded, GPS degraded).</description></entry>
      <entry value="8" name="OFFROAD_TRUTH_BRAKING"><description>The brake is applied.</description></entry>
    </enum>
  </enums>
  <messages>
    <message id="52500" name="OFFROAD_TRUTH">
      <description>Emulator ground truth of the vehicle, at the board's telemetry rate (30 Hz), when the brake engages or releases, and on every collision and reset. Sent only by the emulator.</description>
      <field type="uint64_t" name="time_usec" units="us">Board boot time of this state.</field>
      <field type="float" name="x" units="m">True north position in the local NED frame.</field>
      <field type="float" name="y" units="m">True east position in the local NED frame.</field>
      <field type="float" name="yaw" units="rad">True heading, from north, clockwise positive, in [-pi, pi].</field>
      <field type="float" name="speed" units="m/s">True forward speed.</field>
      <field type="float" name="steer" units="rad">True front wheel angle, positive right.</field>
      <field type="float" name="roughness">Local road roughness coefficient driving the suspension (4e-6 m^3).</field>
      <field type="float" name="obstacle_m" units="m">True distance the vehicle can drive along the arc its commanded steering describes before its footprint (0.1 m wider all round but the back) touches an obstacle or the fence; 99 when the first 3 m are clear. Updated at every control step boundary.</field>
      <field type="uint16_t" name="reset_count">Number of pose resets so far; a change marks a discontinuity.</field>
      <field type="uint8_t" name="terrain_class" enum="OFFROAD_TERRAIN_CLASS">True terrain class under the vehicle centre.</field>
      <field type="uint8_t" name="flags" enum="OFFROAD_TRUTH_FLAGS" display="bitmask">Condition flags.</field>
    </message>
  </messages>
</mavlink>
