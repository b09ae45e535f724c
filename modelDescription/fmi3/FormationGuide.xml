<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FormationGuide" instantiationToken="{007f339d-167e-2bef-a420-9640a30cad22}" description="Seed 002&apos;s distributed formation law (consensus over the graph, leader term, repulsion from neighbours and obstacles) with a CBF safety filter, for up to 8 followers: each follower&apos;s tracking reference for its tracker" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FormationGuide" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <CoSimulation modelIdentifier="FormationGuide" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <String name="scene" valueReference="2" description="Scene whose obstacles repel the followers and bound their safety filter: a bundled name or a scene JSON path" causality="parameter" variability="fixed" initial="exact">
      <Start value="seed002-formation"/>
    </String>
    <Int32 name="followers" valueReference="3" description="N: the followers in use (slots 1..N); at most 8" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="3"/>
    <String name="graph" valueReference="4" description="The communication graph over the followers: complete (every pair, a_ij = 1; every a_i0 = 1), ring (k ~ k+1 and N ~ 1; every a_i0 = 1) or chain (k ~ k+1; only a_10 = 1)" causality="parameter" variability="fixed" initial="exact">
      <Start value="complete"/>
    </String>
    <Float64 name="gamma1_xy" valueReference="5" description="Gamma_1, horizontal (seed 002: 5); must equal the trackers&apos; bs_gamma1_xy for the law to be the seed&apos;s" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="10000.0" start="2.25"/>
    <Float64 name="gamma1_z" valueReference="6" description="Gamma_1, vertical (seed 002: 5); equal to the trackers&apos; bs_gamma1_z" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    <Float64 name="gamma2_xy" valueReference="7" description="Gamma_2, horizontal (seed 002: 1); equal to the trackers&apos; bs_gamma2_xy" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="2.7"/>
    <Float64 name="gamma2_z" valueReference="8" description="Gamma_2, vertical (seed 002: 1); equal to the trackers&apos; bs_gamma2_z" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    <Float64 name="kappa" valueReference="9" description="Repulsive gain kappa (seed 002: 0.7)" causality="parameter" variability="fixed" initial="exact" unit="m4/s2" min="0.0" max="1000.0" start="0.7"/>
    <Float64 name="safety_distance" valueReference="10" description="R_s (seed 002: 0.5): the repulsion is capped at and below it" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.5"/>
    <Float64 name="agent_range" valueReference="11" description="R^p_u, the neighbours&apos; perception range (seed 002&apos;s R^p: 3)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="3.0"/>
    <Float64 name="obstacle_range" valueReference="12" description="R^p_o, the obstacles&apos; perception range (seed 002&apos;s R^p: 3)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="3.0"/>
    <Float64 name="repulsion_cap" valueReference="13" description="The most one entity pushes (the seed&apos;s force is unbounded at R_s)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="1000.0" start="10.0"/>
    <Boolean name="safety_filter" valueReference="14" description="Filter each follower&apos;s commanded horizontal acceleration against the other followers and the obstacles (CBF, src/control/safety.rs)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="safety_radius" valueReference="15" description="The filter&apos;s epsilon: the distance kept in the plane from the other followers&apos; centres and the obstacle surfaces (R_s + 0.1 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.6"/>
    <Float64 name="cbf_rate" valueReference="16" description="Safety filter: double pole lambda of the barrier dynamics" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.01" max="100.0" start="4.0"/>
    <Float64 name="cbf_delay" valueReference="17" description="Safety filter: the conditions hold at the state predicted this far ahead" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="accel_limit" valueReference="18" description="Safety filter: the horizontal acceleration allowed per heading axis (the trackers&apos; 45 degree tilt limit at 1 g)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    <Float64 name="collision_radius" valueReference="19" description="A follower closer than this to an obstacle surface has collided (FollowController&apos;s body_radius)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.35"/>
    <Float64 name="offset_x_1" valueReference="20" description="Delta_10&apos;s x (seed 002&apos;s): follower 1 flies at P_0 - Delta_10" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    <Float64 name="offset_y_1" valueReference="21" description="Delta_10&apos;s y (seed 002&apos;s): follower 1 flies at P_0 - Delta_10" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_z_1" valueReference="22" description="Delta_10&apos;s z (seed 002&apos;s): follower 1 flies at P_0 - Delta_10" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_x_2" valueReference="23" description="Delta_20&apos;s x (seed 002&apos;s): follower 2 flies at P_0 - Delta_20" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_y_2" valueReference="24" description="Delta_20&apos;s y (seed 002&apos;s): follower 2 flies at P_0 - Delta_20" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    <Float64 name="offset_z_2" valueReference="25" description="Delta_20&apos;s z (seed 002&apos;s): follower 2 flies at P_0 - Delta_20" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_x_3" valueReference="26" description="Delta_30&apos;s x (seed 002&apos;s): follower 3 flies at P_0 - Delta_30" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_y_3" valueReference="27" description="Delta_30&apos;s y (seed 002&apos;s): follower 3 flies at P_0 - Delta_30" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_z_3" valueReference="28" description="Delta_30&apos;s z (seed 002&apos;s): follower 3 flies at P_0 - Delta_30" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="-1.0"/>
    <Float64 name="offset_x_4" valueReference="29" description="Delta_40&apos;s x: follower 4 flies at P_0 - Delta_40" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    <Float64 name="offset_y_4" valueReference="30" description="Delta_40&apos;s y: follower 4 flies at P_0 - Delta_40" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_z_4" valueReference="31" description="Delta_40&apos;s z: follower 4 flies at P_0 - Delta_40" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_x_5" valueReference="32" description="Delta_50&apos;s x: follower 5 flies at P_0 - Delta_50" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_y_5" valueReference="33" description="Delta_50&apos;s y: follower 5 flies at P_0 - Delta_50" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    <Float64 name="offset_z_5" valueReference="34" description="Delta_50&apos;s z: follower 5 flies at P_0 - Delta_50" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_x_6" valueReference="35" description="Delta_60&apos;s x: follower 6 flies at P_0 - Delta_60" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    <Float64 name="offset_y_6" valueReference="36" description="Delta_60&apos;s y: follower 6 flies at P_0 - Delta_60" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    <Float64 name="offset_z_6" valueReference="37" description="Delta_60&apos;s z: follower 6 flies at P_0 - Delta_60" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_x_7" valueReference="38" description="Delta_70&apos;s x: follower 7 flies at P_0 - Delta_70" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    <Float64 name="offset_y_7" valueReference="39" description="Delta_70&apos;s y: follower 7 flies at P_0 - Delta_70" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    <Float64 name="offset_z_7" valueReference="40" description="Delta_70&apos;s z: follower 7 flies at P_0 - Delta_70" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="offset_x_8" valueReference="41" description="Delta_80&apos;s x: follower 8 flies at P_0 - Delta_80" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    <Float64 name="offset_y_8" valueReference="42" description="Delta_80&apos;s y: follower 8 flies at P_0 - Delta_80" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    <Float64 name="offset_z_8" valueReference="43" description="Delta_80&apos;s z: follower 8 flies at P_0 - Delta_80" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="ref_x" valueReference="44" description="Reference position, world ENU x (east); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="ref_y" valueReference="45" description="Reference position, world ENU y (north); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="ref_z" valueReference="46" description="Reference position, world ENU z (up); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m" start="1.5"/>
    <Float64 name="ref_vx" valueReference="47" description="Reference velocity, world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_vy" valueReference="48" description="Reference velocity, world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_vz" valueReference="49" description="Reference velocity, world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_ax" valueReference="50" description="Reference acceleration (feed-forward), world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="ref_ay" valueReference="51" description="Reference acceleration (feed-forward), world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="ref_az" valueReference="52" description="Reference acceleration (feed-forward), world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="ref_jx" valueReference="53" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="ref_jy" valueReference="54" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="ref_jz" valueReference="55" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="ref_yaw" valueReference="56" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="ref_yaw_rate" valueReference="57" description="Rate of ref_yaw; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="x_1" valueReference="58" description="Follower 1&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_1" valueReference="59" description="Follower 1&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_1" valueReference="60" description="Follower 1&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_1" valueReference="61" description="Follower 1&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_1" valueReference="62" description="Follower 1&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_1" valueReference="63" description="Follower 1&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_2" valueReference="64" description="Follower 2&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_2" valueReference="65" description="Follower 2&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_2" valueReference="66" description="Follower 2&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_2" valueReference="67" description="Follower 2&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_2" valueReference="68" description="Follower 2&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_2" valueReference="69" description="Follower 2&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_3" valueReference="70" description="Follower 3&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_3" valueReference="71" description="Follower 3&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_3" valueReference="72" description="Follower 3&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_3" valueReference="73" description="Follower 3&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_3" valueReference="74" description="Follower 3&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_3" valueReference="75" description="Follower 3&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_4" valueReference="76" description="Follower 4&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_4" valueReference="77" description="Follower 4&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_4" valueReference="78" description="Follower 4&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_4" valueReference="79" description="Follower 4&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_4" valueReference="80" description="Follower 4&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_4" valueReference="81" description="Follower 4&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_5" valueReference="82" description="Follower 5&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_5" valueReference="83" description="Follower 5&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_5" valueReference="84" description="Follower 5&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_5" valueReference="85" description="Follower 5&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_5" valueReference="86" description="Follower 5&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_5" valueReference="87" description="Follower 5&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_6" valueReference="88" description="Follower 6&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_6" valueReference="89" description="Follower 6&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_6" valueReference="90" description="Follower 6&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_6" valueReference="91" description="Follower 6&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_6" valueReference="92" description="Follower 6&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_6" valueReference="93" description="Follower 6&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_7" valueReference="94" description="Follower 7&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_7" valueReference="95" description="Follower 7&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_7" valueReference="96" description="Follower 7&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_7" valueReference="97" description="Follower 7&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_7" valueReference="98" description="Follower 7&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_7" valueReference="99" description="Follower 7&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x_8" valueReference="100" description="Follower 8&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y_8" valueReference="101" description="Follower 8&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z_8" valueReference="102" description="Follower 8&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vx_8" valueReference="103" description="Follower 8&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy_8" valueReference="104" description="Follower 8&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz_8" valueReference="105" description="Follower 8&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_x_1" valueReference="106" description="Follower 1&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_1" valueReference="107" description="Follower 1&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_1" valueReference="108" description="Follower 1&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_1" valueReference="109" description="Follower 1&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_1" valueReference="110" description="Follower 1&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_1" valueReference="111" description="Follower 1&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_1" valueReference="112" description="Follower 1&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_1" valueReference="113" description="Follower 1&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_1" valueReference="114" description="Follower 1&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_1" valueReference="115" description="Follower 1&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_1" valueReference="116" description="Follower 1&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_1" valueReference="117" description="Follower 1&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_1" valueReference="118" description="Follower 1&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_1" valueReference="119" description="Follower 1&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_2" valueReference="120" description="Follower 2&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_2" valueReference="121" description="Follower 2&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_2" valueReference="122" description="Follower 2&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_2" valueReference="123" description="Follower 2&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_2" valueReference="124" description="Follower 2&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_2" valueReference="125" description="Follower 2&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_2" valueReference="126" description="Follower 2&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_2" valueReference="127" description="Follower 2&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_2" valueReference="128" description="Follower 2&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_2" valueReference="129" description="Follower 2&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_2" valueReference="130" description="Follower 2&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_2" valueReference="131" description="Follower 2&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_2" valueReference="132" description="Follower 2&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_2" valueReference="133" description="Follower 2&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_3" valueReference="134" description="Follower 3&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_3" valueReference="135" description="Follower 3&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_3" valueReference="136" description="Follower 3&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_3" valueReference="137" description="Follower 3&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_3" valueReference="138" description="Follower 3&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_3" valueReference="139" description="Follower 3&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_3" valueReference="140" description="Follower 3&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_3" valueReference="141" description="Follower 3&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_3" valueReference="142" description="Follower 3&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_3" valueReference="143" description="Follower 3&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_3" valueReference="144" description="Follower 3&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_3" valueReference="145" description="Follower 3&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_3" valueReference="146" description="Follower 3&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_3" valueReference="147" description="Follower 3&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_4" valueReference="148" description="Follower 4&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_4" valueReference="149" description="Follower 4&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_4" valueReference="150" description="Follower 4&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_4" valueReference="151" description="Follower 4&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_4" valueReference="152" description="Follower 4&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_4" valueReference="153" description="Follower 4&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_4" valueReference="154" description="Follower 4&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_4" valueReference="155" description="Follower 4&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_4" valueReference="156" description="Follower 4&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_4" valueReference="157" description="Follower 4&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_4" valueReference="158" description="Follower 4&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_4" valueReference="159" description="Follower 4&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_4" valueReference="160" description="Follower 4&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_4" valueReference="161" description="Follower 4&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_5" valueReference="162" description="Follower 5&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_5" valueReference="163" description="Follower 5&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_5" valueReference="164" description="Follower 5&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_5" valueReference="165" description="Follower 5&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_5" valueReference="166" description="Follower 5&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_5" valueReference="167" description="Follower 5&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_5" valueReference="168" description="Follower 5&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_5" valueReference="169" description="Follower 5&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_5" valueReference="170" description="Follower 5&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_5" valueReference="171" description="Follower 5&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_5" valueReference="172" description="Follower 5&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_5" valueReference="173" description="Follower 5&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_5" valueReference="174" description="Follower 5&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_5" valueReference="175" description="Follower 5&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_6" valueReference="176" description="Follower 6&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_6" valueReference="177" description="Follower 6&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_6" valueReference="178" description="Follower 6&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_6" valueReference="179" description="Follower 6&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_6" valueReference="180" description="Follower 6&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_6" valueReference="181" description="Follower 6&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_6" valueReference="182" description="Follower 6&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_6" valueReference="183" description="Follower 6&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_6" valueReference="184" description="Follower 6&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_6" valueReference="185" description="Follower 6&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_6" valueReference="186" description="Follower 6&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_6" valueReference="187" description="Follower 6&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_6" valueReference="188" description="Follower 6&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_6" valueReference="189" description="Follower 6&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_7" valueReference="190" description="Follower 7&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_7" valueReference="191" description="Follower 7&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_7" valueReference="192" description="Follower 7&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_7" valueReference="193" description="Follower 7&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_7" valueReference="194" description="Follower 7&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_7" valueReference="195" description="Follower 7&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_7" valueReference="196" description="Follower 7&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_7" valueReference="197" description="Follower 7&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_7" valueReference="198" description="Follower 7&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_7" valueReference="199" description="Follower 7&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_7" valueReference="200" description="Follower 7&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_7" valueReference="201" description="Follower 7&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_7" valueReference="202" description="Follower 7&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_7" valueReference="203" description="Follower 7&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_x_8" valueReference="204" description="Follower 8&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y_8" valueReference="205" description="Follower 8&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z_8" valueReference="206" description="Follower 8&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx_8" valueReference="207" description="Follower 8&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy_8" valueReference="208" description="Follower 8&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz_8" valueReference="209" description="Follower 8&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax_8" valueReference="210" description="Follower 8&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay_8" valueReference="211" description="Follower 8&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az_8" valueReference="212" description="Follower 8&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx_8" valueReference="213" description="Follower 8&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy_8" valueReference="214" description="Follower 8&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz_8" valueReference="215" description="Follower 8&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw_8" valueReference="216" description="Follower 8&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate_8" valueReference="217" description="Follower 8&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="formation_error" valueReference="218" description="max over the followers of |P_k - P^d_k|" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_agent_distance" valueReference="219" description="The smallest distance between two followers (the largest double with one follower)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_obstacle_clearance" valueReference="220" description="The smallest exact distance from a follower to an obstacle surface (negative inside)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="collision" valueReference="221" description="True when two followers are within safety_distance or a follower within collision_radius of an obstacle" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="106" dependencies="44"/>
    <Output valueReference="107" dependencies="45"/>
    <Output valueReference="108" dependencies="46"/>
    <Output valueReference="109" dependencies="47"/>
    <Output valueReference="110" dependencies="48"/>
    <Output valueReference="111" dependencies="49"/>
    <Output valueReference="112" dependencies="44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <Output valueReference="113" dependencies="44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <Output valueReference="114" dependencies="46 49 52 58 59 60 63 64 65 66 69 70 71 72 75"/>
    <Output valueReference="115" dependencies="53"/>
    <Output valueReference="116" dependencies="54"/>
    <Output valueReference="117" dependencies="55"/>
    <Output valueReference="118" dependencies="56"/>
    <Output valueReference="119" dependencies="57"/>
    <Output valueReference="120" dependencies="44"/>
    <Output valueReference="121" dependencies="45"/>
    <Output valueReference="122" dependencies="46"/>
    <Output valueReference="123" dependencies="47"/>
    <Output valueReference="124" dependencies="48"/>
    <Output valueReference="125" dependencies="49"/>
    <Output valueReference="126" dependencies="44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <Output valueReference="127" dependencies="44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <Output valueReference="128" dependencies="46 49 52 58 59 60 63 64 65 66 69 70 71 72 75"/>
    <Output valueReference="129" dependencies="53"/>
    <Output valueReference="130" dependencies="54"/>
    <Output valueReference="131" dependencies="55"/>
    <Output valueReference="132" dependencies="56"/>
    <Output valueReference="133" dependencies="57"/>
    <Output valueReference="134" dependencies="44"/>
    <Output valueReference="135" dependencies="45"/>
    <Output valueReference="136" dependencies="46"/>
    <Output valueReference="137" dependencies="47"/>
    <Output valueReference="138" dependencies="48"/>
    <Output valueReference="139" dependencies="49"/>
    <Output valueReference="140" dependencies="44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <Output valueReference="141" dependencies="44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <Output valueReference="142" dependencies="46 49 52 58 59 60 63 64 65 66 69 70 71 72 75"/>
    <Output valueReference="143" dependencies="53"/>
    <Output valueReference="144" dependencies="54"/>
    <Output valueReference="145" dependencies="55"/>
    <Output valueReference="146" dependencies="56"/>
    <Output valueReference="147" dependencies="57"/>
    <Output valueReference="148" dependencies="44"/>
    <Output valueReference="149" dependencies="45"/>
    <Output valueReference="150" dependencies="46"/>
    <Output valueReference="151" dependencies="47"/>
    <Output valueReference="152" dependencies="48"/>
    <Output valueReference="153" dependencies="49"/>
    <Output valueReference="154" dependencies="50"/>
    <Output valueReference="155" dependencies="51"/>
    <Output valueReference="156" dependencies="52"/>
    <Output valueReference="157" dependencies="53"/>
    <Output valueReference="158" dependencies="54"/>
    <Output valueReference="159" dependencies="55"/>
    <Output valueReference="160" dependencies="56"/>
    <Output valueReference="161" dependencies="57"/>
    <Output valueReference="162" dependencies="44"/>
    <Output valueReference="163" dependencies="45"/>
    <Output valueReference="164" dependencies="46"/>
    <Output valueReference="165" dependencies="47"/>
    <Output valueReference="166" dependencies="48"/>
    <Output valueReference="167" dependencies="49"/>
    <Output valueReference="168" dependencies="50"/>
    <Output valueReference="169" dependencies="51"/>
    <Output valueReference="170" dependencies="52"/>
    <Output valueReference="171" dependencies="53"/>
    <Output valueReference="172" dependencies="54"/>
    <Output valueReference="173" dependencies="55"/>
    <Output valueReference="174" dependencies="56"/>
    <Output valueReference="175" dependencies="57"/>
    <Output valueReference="176" dependencies="44"/>
    <Output valueReference="177" dependencies="45"/>
    <Output valueReference="178" dependencies="46"/>
    <Output valueReference="179" dependencies="47"/>
    <Output valueReference="180" dependencies="48"/>
    <Output valueReference="181" dependencies="49"/>
    <Output valueReference="182" dependencies="50"/>
    <Output valueReference="183" dependencies="51"/>
    <Output valueReference="184" dependencies="52"/>
    <Output valueReference="185" dependencies="53"/>
    <Output valueReference="186" dependencies="54"/>
    <Output valueReference="187" dependencies="55"/>
    <Output valueReference="188" dependencies="56"/>
    <Output valueReference="189" dependencies="57"/>
    <Output valueReference="190" dependencies="44"/>
    <Output valueReference="191" dependencies="45"/>
    <Output valueReference="192" dependencies="46"/>
    <Output valueReference="193" dependencies="47"/>
    <Output valueReference="194" dependencies="48"/>
    <Output valueReference="195" dependencies="49"/>
    <Output valueReference="196" dependencies="50"/>
    <Output valueReference="197" dependencies="51"/>
    <Output valueReference="198" dependencies="52"/>
    <Output valueReference="199" dependencies="53"/>
    <Output valueReference="200" dependencies="54"/>
    <Output valueReference="201" dependencies="55"/>
    <Output valueReference="202" dependencies="56"/>
    <Output valueReference="203" dependencies="57"/>
    <Output valueReference="204" dependencies="44"/>
    <Output valueReference="205" dependencies="45"/>
    <Output valueReference="206" dependencies="46"/>
    <Output valueReference="207" dependencies="47"/>
    <Output valueReference="208" dependencies="48"/>
    <Output valueReference="209" dependencies="49"/>
    <Output valueReference="210" dependencies="50"/>
    <Output valueReference="211" dependencies="51"/>
    <Output valueReference="212" dependencies="52"/>
    <Output valueReference="213" dependencies="53"/>
    <Output valueReference="214" dependencies="54"/>
    <Output valueReference="215" dependencies="55"/>
    <Output valueReference="216" dependencies="56"/>
    <Output valueReference="217" dependencies="57"/>
    <Output valueReference="218" dependencies="44 45 46 58 59 60 64 65 66 70 71 72"/>
    <Output valueReference="219" dependencies="58 59 60 64 65 66 70 71 72"/>
    <Output valueReference="220" dependencies="58 59 60 64 65 66 70 71 72"/>
    <Output valueReference="221" dependencies="58 59 60 64 65 66 70 71 72"/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <InitialUnknown valueReference="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <InitialUnknown valueReference="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 49 52 58 59 60 63 64 65 66 69 70 71 72 75"/>
    <InitialUnknown valueReference="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <InitialUnknown valueReference="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <InitialUnknown valueReference="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 49 52 58 59 60 63 64 65 66 69 70 71 72 75"/>
    <InitialUnknown valueReference="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <InitialUnknown valueReference="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 47 48 50 51 56 58 59 60 61 62 64 65 66 67 68 70 71 72 73 74"/>
    <InitialUnknown valueReference="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 49 52 58 59 60 63 64 65 66 69 70 71 72 75"/>
    <InitialUnknown valueReference="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 50"/>
    <InitialUnknown valueReference="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 51"/>
    <InitialUnknown valueReference="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 52"/>
    <InitialUnknown valueReference="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 50"/>
    <InitialUnknown valueReference="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 51"/>
    <InitialUnknown valueReference="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 52"/>
    <InitialUnknown valueReference="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 50"/>
    <InitialUnknown valueReference="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 51"/>
    <InitialUnknown valueReference="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 52"/>
    <InitialUnknown valueReference="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 50"/>
    <InitialUnknown valueReference="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 51"/>
    <InitialUnknown valueReference="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 52"/>
    <InitialUnknown valueReference="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45"/>
    <InitialUnknown valueReference="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46"/>
    <InitialUnknown valueReference="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 47"/>
    <InitialUnknown valueReference="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 48"/>
    <InitialUnknown valueReference="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 49"/>
    <InitialUnknown valueReference="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 50"/>
    <InitialUnknown valueReference="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 51"/>
    <InitialUnknown valueReference="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 52"/>
    <InitialUnknown valueReference="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 53"/>
    <InitialUnknown valueReference="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 54"/>
    <InitialUnknown valueReference="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 55"/>
    <InitialUnknown valueReference="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 56"/>
    <InitialUnknown valueReference="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 57"/>
    <InitialUnknown valueReference="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 58 59 60 64 65 66 70 71 72"/>
    <InitialUnknown valueReference="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 58 59 60 64 65 66 70 71 72"/>
    <InitialUnknown valueReference="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 58 59 60 64 65 66 70 71 72"/>
    <InitialUnknown valueReference="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 58 59 60 64 65 66 70 71 72"/>
  </ModelStructure>
</fmiModelDescription>
