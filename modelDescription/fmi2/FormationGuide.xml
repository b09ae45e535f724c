<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FormationGuide" guid="{007f339d-167e-2bef-a420-9640a30cad22}" description="Seed 002&apos;s distributed formation law (consensus over the graph, leader term, repulsion from neighbours and obstacles) with a CBF safety filter, for up to 8 followers: each follower&apos;s tracking reference for its tracker" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FormationGuide" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="FormationGuide" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="scene" valueReference="2" description="Scene whose obstacles repel the followers and bound their safety filter: a bundled name or a scene JSON path" causality="parameter" variability="fixed" initial="exact">
      <String start="seed002-formation"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="followers" valueReference="3" description="N: the followers in use (slots 1..N); at most 8" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="graph" valueReference="4" description="The communication graph over the followers: complete (every pair, a_ij = 1; every a_i0 = 1), ring (k ~ k+1 and N ~ 1; every a_i0 = 1) or chain (k ~ k+1; only a_10 = 1)" causality="parameter" variability="fixed" initial="exact">
      <String start="complete"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gamma1_xy" valueReference="5" description="Gamma_1, horizontal (seed 002: 5); must equal the trackers&apos; bs_gamma1_xy for the law to be the seed&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="2.25"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gamma1_z" valueReference="6" description="Gamma_1, vertical (seed 002: 5); equal to the trackers&apos; bs_gamma1_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="gamma2_xy" valueReference="7" description="Gamma_2, horizontal (seed 002: 1); equal to the trackers&apos; bs_gamma2_xy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="2.7"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="gamma2_z" valueReference="8" description="Gamma_2, vertical (seed 002: 1); equal to the trackers&apos; bs_gamma2_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="kappa" valueReference="9" description="Repulsive gain kappa (seed 002: 0.7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4/s2" min="0.0" max="1000.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="safety_distance" valueReference="10" description="R_s (seed 002: 0.5): the repulsion is capped at and below it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="agent_range" valueReference="11" description="R^p_u, the neighbours&apos; perception range (seed 002&apos;s R^p: 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="obstacle_range" valueReference="12" description="R^p_o, the obstacles&apos; perception range (seed 002&apos;s R^p: 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="repulsion_cap" valueReference="13" description="The most one entity pushes (the seed&apos;s force is unbounded at R_s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="1000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="safety_filter" valueReference="14" description="Filter each follower&apos;s commanded horizontal acceleration against the other followers and the obstacles (CBF, src/control/safety.rs)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="safety_radius" valueReference="15" description="The filter&apos;s epsilon: the distance kept in the plane from the other followers&apos; centres and the obstacle surfaces (R_s + 0.1 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.6"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="cbf_rate" valueReference="16" description="Safety filter: double pole lambda of the barrier dynamics" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.01" max="100.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cbf_delay" valueReference="17" description="Safety filter: the conditions hold at the state predicted this far ahead" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="accel_limit" valueReference="18" description="Safety filter: the horizontal acceleration allowed per heading axis (the trackers&apos; 45 degree tilt limit at 1 g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="collision_radius" valueReference="19" description="A follower closer than this to an obstacle surface has collided (FollowController&apos;s body_radius)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="offset_x_1" valueReference="20" description="Delta_10&apos;s x (seed 002&apos;s): follower 1 flies at P_0 - Delta_10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="offset_y_1" valueReference="21" description="Delta_10&apos;s y (seed 002&apos;s): follower 1 flies at P_0 - Delta_10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="offset_z_1" valueReference="22" description="Delta_10&apos;s z (seed 002&apos;s): follower 1 flies at P_0 - Delta_10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="offset_x_2" valueReference="23" description="Delta_20&apos;s x (seed 002&apos;s): follower 2 flies at P_0 - Delta_20" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="offset_y_2" valueReference="24" description="Delta_20&apos;s y (seed 002&apos;s): follower 2 flies at P_0 - Delta_20" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="offset_z_2" valueReference="25" description="Delta_20&apos;s z (seed 002&apos;s): follower 2 flies at P_0 - Delta_20" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="offset_x_3" valueReference="26" description="Delta_30&apos;s x (seed 002&apos;s): follower 3 flies at P_0 - Delta_30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="offset_y_3" valueReference="27" description="Delta_30&apos;s y (seed 002&apos;s): follower 3 flies at P_0 - Delta_30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="offset_z_3" valueReference="28" description="Delta_30&apos;s z (seed 002&apos;s): follower 3 flies at P_0 - Delta_30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="-1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="offset_x_4" valueReference="29" description="Delta_40&apos;s x: follower 4 flies at P_0 - Delta_40" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="offset_y_4" valueReference="30" description="Delta_40&apos;s y: follower 4 flies at P_0 - Delta_40" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="offset_z_4" valueReference="31" description="Delta_40&apos;s z: follower 4 flies at P_0 - Delta_40" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="offset_x_5" valueReference="32" description="Delta_50&apos;s x: follower 5 flies at P_0 - Delta_50" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="offset_y_5" valueReference="33" description="Delta_50&apos;s y: follower 5 flies at P_0 - Delta_50" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="offset_z_5" valueReference="34" description="Delta_50&apos;s z: follower 5 flies at P_0 - Delta_50" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="offset_x_6" valueReference="35" description="Delta_60&apos;s x: follower 6 flies at P_0 - Delta_60" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="offset_y_6" valueReference="36" description="Delta_60&apos;s y: follower 6 flies at P_0 - Delta_60" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="offset_z_6" valueReference="37" description="Delta_60&apos;s z: follower 6 flies at P_0 - Delta_60" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="offset_x_7" valueReference="38" description="Delta_70&apos;s x: follower 7 flies at P_0 - Delta_70" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="offset_y_7" valueReference="39" description="Delta_70&apos;s y: follower 7 flies at P_0 - Delta_70" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="offset_z_7" valueReference="40" description="Delta_70&apos;s z: follower 7 flies at P_0 - Delta_70" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="offset_x_8" valueReference="41" description="Delta_80&apos;s x: follower 8 flies at P_0 - Delta_80" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="offset_y_8" valueReference="42" description="Delta_80&apos;s y: follower 8 flies at P_0 - Delta_80" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="-2.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="offset_z_8" valueReference="43" description="Delta_80&apos;s z: follower 8 flies at P_0 - Delta_80" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="ref_x" valueReference="44" description="Reference position, world ENU x (east); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="ref_y" valueReference="45" description="Reference position, world ENU y (north); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="ref_z" valueReference="46" description="Reference position, world ENU z (up); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="ref_vx" valueReference="47" description="Reference velocity, world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="ref_vy" valueReference="48" description="Reference velocity, world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="ref_vz" valueReference="49" description="Reference velocity, world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="ref_ax" valueReference="50" description="Reference acceleration (feed-forward), world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="ref_ay" valueReference="51" description="Reference acceleration (feed-forward), world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="ref_az" valueReference="52" description="Reference acceleration (feed-forward), world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="ref_jx" valueReference="53" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="ref_jy" valueReference="54" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="ref_jz" valueReference="55" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="ref_yaw" valueReference="56" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="57" description="Rate of ref_yaw; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="x_1" valueReference="58" description="Follower 1&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="y_1" valueReference="59" description="Follower 1&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="z_1" valueReference="60" description="Follower 1&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="vx_1" valueReference="61" description="Follower 1&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="vy_1" valueReference="62" description="Follower 1&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="vz_1" valueReference="63" description="Follower 1&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="x_2" valueReference="64" description="Follower 2&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="y_2" valueReference="65" description="Follower 2&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="z_2" valueReference="66" description="Follower 2&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="vx_2" valueReference="67" description="Follower 2&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="vy_2" valueReference="68" description="Follower 2&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="vz_2" valueReference="69" description="Follower 2&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="x_3" valueReference="70" description="Follower 3&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="y_3" valueReference="71" description="Follower 3&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="z_3" valueReference="72" description="Follower 3&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="vx_3" valueReference="73" description="Follower 3&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="vy_3" valueReference="74" description="Follower 3&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="vz_3" valueReference="75" description="Follower 3&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="x_4" valueReference="76" description="Follower 4&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="y_4" valueReference="77" description="Follower 4&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="z_4" valueReference="78" description="Follower 4&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="vx_4" valueReference="79" description="Follower 4&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="vy_4" valueReference="80" description="Follower 4&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="vz_4" valueReference="81" description="Follower 4&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="x_5" valueReference="82" description="Follower 5&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="y_5" valueReference="83" description="Follower 5&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="z_5" valueReference="84" description="Follower 5&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vx_5" valueReference="85" description="Follower 5&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="vy_5" valueReference="86" description="Follower 5&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="vz_5" valueReference="87" description="Follower 5&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="x_6" valueReference="88" description="Follower 6&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="y_6" valueReference="89" description="Follower 6&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="z_6" valueReference="90" description="Follower 6&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="vx_6" valueReference="91" description="Follower 6&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="vy_6" valueReference="92" description="Follower 6&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="vz_6" valueReference="93" description="Follower 6&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="x_7" valueReference="94" description="Follower 7&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="y_7" valueReference="95" description="Follower 7&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="z_7" valueReference="96" description="Follower 7&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="vx_7" valueReference="97" description="Follower 7&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="vy_7" valueReference="98" description="Follower 7&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="vz_7" valueReference="99" description="Follower 7&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="x_8" valueReference="100" description="Follower 8&apos;s x, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="y_8" valueReference="101" description="Follower 8&apos;s y, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="z_8" valueReference="102" description="Follower 8&apos;s z, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="vx_8" valueReference="103" description="Follower 8&apos;s vx, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="vy_8" valueReference="104" description="Follower 8&apos;s vy, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="vz_8" valueReference="105" description="Follower 8&apos;s vz, world ENU (from its Quadrotor)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="ref_x_1" valueReference="106" description="Follower 1&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="ref_y_1" valueReference="107" description="Follower 1&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="ref_z_1" valueReference="108" description="Follower 1&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="ref_vx_1" valueReference="109" description="Follower 1&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="ref_vy_1" valueReference="110" description="Follower 1&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="ref_vz_1" valueReference="111" description="Follower 1&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="ref_ax_1" valueReference="112" description="Follower 1&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="ref_ay_1" valueReference="113" description="Follower 1&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="ref_az_1" valueReference="114" description="Follower 1&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="ref_jx_1" valueReference="115" description="Follower 1&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="ref_jy_1" valueReference="116" description="Follower 1&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="ref_jz_1" valueReference="117" description="Follower 1&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="ref_yaw_1" valueReference="118" description="Follower 1&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="ref_yaw_rate_1" valueReference="119" description="Follower 1&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="ref_x_2" valueReference="120" description="Follower 2&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="ref_y_2" valueReference="121" description="Follower 2&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="ref_z_2" valueReference="122" description="Follower 2&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="ref_vx_2" valueReference="123" description="Follower 2&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="ref_vy_2" valueReference="124" description="Follower 2&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="ref_vz_2" valueReference="125" description="Follower 2&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="ref_ax_2" valueReference="126" description="Follower 2&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="ref_ay_2" valueReference="127" description="Follower 2&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="ref_az_2" valueReference="128" description="Follower 2&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="ref_jx_2" valueReference="129" description="Follower 2&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="ref_jy_2" valueReference="130" description="Follower 2&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="ref_jz_2" valueReference="131" description="Follower 2&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="ref_yaw_2" valueReference="132" description="Follower 2&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="ref_yaw_rate_2" valueReference="133" description="Follower 2&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="ref_x_3" valueReference="134" description="Follower 3&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="ref_y_3" valueReference="135" description="Follower 3&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="ref_z_3" valueReference="136" description="Follower 3&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="ref_vx_3" valueReference="137" description="Follower 3&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="ref_vy_3" valueReference="138" description="Follower 3&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="ref_vz_3" valueReference="139" description="Follower 3&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="ref_ax_3" valueReference="140" description="Follower 3&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="ref_ay_3" valueReference="141" description="Follower 3&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="ref_az_3" valueReference="142" description="Follower 3&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="ref_jx_3" valueReference="143" description="Follower 3&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="ref_jy_3" valueReference="144" description="Follower 3&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="ref_jz_3" valueReference="145" description="Follower 3&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="ref_yaw_3" valueReference="146" description="Follower 3&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="ref_yaw_rate_3" valueReference="147" description="Follower 3&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="ref_x_4" valueReference="148" description="Follower 4&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="ref_y_4" valueReference="149" description="Follower 4&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="ref_z_4" valueReference="150" description="Follower 4&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="ref_vx_4" valueReference="151" description="Follower 4&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="ref_vy_4" valueReference="152" description="Follower 4&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="ref_vz_4" valueReference="153" description="Follower 4&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="ref_ax_4" valueReference="154" description="Follower 4&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="ref_ay_4" valueReference="155" description="Follower 4&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="ref_az_4" valueReference="156" description="Follower 4&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="ref_jx_4" valueReference="157" description="Follower 4&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="ref_jy_4" valueReference="158" description="Follower 4&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="ref_jz_4" valueReference="159" description="Follower 4&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="ref_yaw_4" valueReference="160" description="Follower 4&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="ref_yaw_rate_4" valueReference="161" description="Follower 4&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="ref_x_5" valueReference="162" description="Follower 5&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="ref_y_5" valueReference="163" description="Follower 5&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="ref_z_5" valueReference="164" description="Follower 5&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="ref_vx_5" valueReference="165" description="Follower 5&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="ref_vy_5" valueReference="166" description="Follower 5&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="ref_vz_5" valueReference="167" description="Follower 5&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="ref_ax_5" valueReference="168" description="Follower 5&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="ref_ay_5" valueReference="169" description="Follower 5&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="ref_az_5" valueReference="170" description="Follower 5&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="ref_jx_5" valueReference="171" description="Follower 5&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="ref_jy_5" valueReference="172" description="Follower 5&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="ref_jz_5" valueReference="173" description="Follower 5&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="ref_yaw_5" valueReference="174" description="Follower 5&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="ref_yaw_rate_5" valueReference="175" description="Follower 5&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="ref_x_6" valueReference="176" description="Follower 6&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="ref_y_6" valueReference="177" description="Follower 6&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="ref_z_6" valueReference="178" description="Follower 6&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="ref_vx_6" valueReference="179" description="Follower 6&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="ref_vy_6" valueReference="180" description="Follower 6&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="ref_vz_6" valueReference="181" description="Follower 6&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="ref_ax_6" valueReference="182" description="Follower 6&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="ref_ay_6" valueReference="183" description="Follower 6&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="ref_az_6" valueReference="184" description="Follower 6&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="ref_jx_6" valueReference="185" description="Follower 6&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="ref_jy_6" valueReference="186" description="Follower 6&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="ref_jz_6" valueReference="187" description="Follower 6&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="ref_yaw_6" valueReference="188" description="Follower 6&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="ref_yaw_rate_6" valueReference="189" description="Follower 6&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="ref_x_7" valueReference="190" description="Follower 7&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="ref_y_7" valueReference="191" description="Follower 7&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="ref_z_7" valueReference="192" description="Follower 7&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="ref_vx_7" valueReference="193" description="Follower 7&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="ref_vy_7" valueReference="194" description="Follower 7&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="ref_vz_7" valueReference="195" description="Follower 7&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="ref_ax_7" valueReference="196" description="Follower 7&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="ref_ay_7" valueReference="197" description="Follower 7&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="ref_az_7" valueReference="198" description="Follower 7&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="ref_jx_7" valueReference="199" description="Follower 7&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="ref_jy_7" valueReference="200" description="Follower 7&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="ref_jz_7" valueReference="201" description="Follower 7&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="ref_yaw_7" valueReference="202" description="Follower 7&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="ref_yaw_rate_7" valueReference="203" description="Follower 7&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="ref_x_8" valueReference="204" description="Follower 8&apos;s tracking reference ref_x (connect to its tracker&apos;s ref_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="ref_y_8" valueReference="205" description="Follower 8&apos;s tracking reference ref_y (connect to its tracker&apos;s ref_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="ref_z_8" valueReference="206" description="Follower 8&apos;s tracking reference ref_z (connect to its tracker&apos;s ref_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="ref_vx_8" valueReference="207" description="Follower 8&apos;s tracking reference ref_vx (connect to its tracker&apos;s ref_vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="ref_vy_8" valueReference="208" description="Follower 8&apos;s tracking reference ref_vy (connect to its tracker&apos;s ref_vy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="ref_vz_8" valueReference="209" description="Follower 8&apos;s tracking reference ref_vz (connect to its tracker&apos;s ref_vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="ref_ax_8" valueReference="210" description="Follower 8&apos;s tracking reference ref_ax (connect to its tracker&apos;s ref_ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="ref_ay_8" valueReference="211" description="Follower 8&apos;s tracking reference ref_ay (connect to its tracker&apos;s ref_ay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="ref_az_8" valueReference="212" description="Follower 8&apos;s tracking reference ref_az (connect to its tracker&apos;s ref_az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="ref_jx_8" valueReference="213" description="Follower 8&apos;s tracking reference ref_jx (connect to its tracker&apos;s ref_jx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="ref_jy_8" valueReference="214" description="Follower 8&apos;s tracking reference ref_jy (connect to its tracker&apos;s ref_jy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="ref_jz_8" valueReference="215" description="Follower 8&apos;s tracking reference ref_jz (connect to its tracker&apos;s ref_jz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="ref_yaw_8" valueReference="216" description="Follower 8&apos;s tracking reference ref_yaw (connect to its tracker&apos;s ref_yaw)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="ref_yaw_rate_8" valueReference="217" description="Follower 8&apos;s tracking reference ref_yaw_rate (connect to its tracker&apos;s ref_yaw_rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="formation_error" valueReference="218" description="max over the followers of |P_k - P^d_k|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="min_agent_distance" valueReference="219" description="The smallest distance between two followers (the largest double with one follower)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="min_obstacle_clearance" valueReference="220" description="The smallest exact distance from a follower to an obstacle surface (negative inside)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="collision" valueReference="221" description="True when two followers are within safety_distance or a follower within collision_radius of an obstacle" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="107" dependencies="45"/>
      <Unknown index="108" dependencies="46"/>
      <Unknown index="109" dependencies="47"/>
      <Unknown index="110" dependencies="48"/>
      <Unknown index="111" dependencies="49"/>
      <Unknown index="112" dependencies="50"/>
      <Unknown index="113" dependencies="45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="114" dependencies="45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="115" dependencies="47 50 53 59 60 61 64 65 66 67 70 71 72 73 76"/>
      <Unknown index="116" dependencies="54"/>
      <Unknown index="117" dependencies="55"/>
      <Unknown index="118" dependencies="56"/>
      <Unknown index="119" dependencies="57"/>
      <Unknown index="120" dependencies="58"/>
      <Unknown index="121" dependencies="45"/>
      <Unknown index="122" dependencies="46"/>
      <Unknown index="123" dependencies="47"/>
      <Unknown index="124" dependencies="48"/>
      <Unknown index="125" dependencies="49"/>
      <Unknown index="126" dependencies="50"/>
      <Unknown index="127" dependencies="45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="128" dependencies="45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="129" dependencies="47 50 53 59 60 61 64 65 66 67 70 71 72 73 76"/>
      <Unknown index="130" dependencies="54"/>
      <Unknown index="131" dependencies="55"/>
      <Unknown index="132" dependencies="56"/>
      <Unknown index="133" dependencies="57"/>
      <Unknown index="134" dependencies="58"/>
      <Unknown index="135" dependencies="45"/>
      <Unknown index="136" dependencies="46"/>
      <Unknown index="137" dependencies="47"/>
      <Unknown index="138" dependencies="48"/>
      <Unknown index="139" dependencies="49"/>
      <Unknown index="140" dependencies="50"/>
      <Unknown index="141" dependencies="45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="142" dependencies="45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="143" dependencies="47 50 53 59 60 61 64 65 66 67 70 71 72 73 76"/>
      <Unknown index="144" dependencies="54"/>
      <Unknown index="145" dependencies="55"/>
      <Unknown index="146" dependencies="56"/>
      <Unknown index="147" dependencies="57"/>
      <Unknown index="148" dependencies="58"/>
      <Unknown index="149" dependencies="45"/>
      <Unknown index="150" dependencies="46"/>
      <Unknown index="151" dependencies="47"/>
      <Unknown index="152" dependencies="48"/>
      <Unknown index="153" dependencies="49"/>
      <Unknown index="154" dependencies="50"/>
      <Unknown index="155" dependencies="51"/>
      <Unknown index="156" dependencies="52"/>
      <Unknown index="157" dependencies="53"/>
      <Unknown index="158" dependencies="54"/>
      <Unknown index="159" dependencies="55"/>
      <Unknown index="160" dependencies="56"/>
      <Unknown index="161" dependencies="57"/>
      <Unknown index="162" dependencies="58"/>
      <Unknown index="163" dependencies="45"/>
      <Unknown index="164" dependencies="46"/>
      <Unknown index="165" dependencies="47"/>
      <Unknown index="166" dependencies="48"/>
      <Unknown index="167" dependencies="49"/>
      <Unknown index="168" dependencies="50"/>
      <Unknown index="169" dependencies="51"/>
      <Unknown index="170" dependencies="52"/>
      <Unknown index="171" dependencies="53"/>
      <Unknown index="172" dependencies="54"/>
      <Unknown index="173" dependencies="55"/>
      <Unknown index="174" dependencies="56"/>
      <Unknown index="175" dependencies="57"/>
      <Unknown index="176" dependencies="58"/>
      <Unknown index="177" dependencies="45"/>
      <Unknown index="178" dependencies="46"/>
      <Unknown index="179" dependencies="47"/>
      <Unknown index="180" dependencies="48"/>
      <Unknown index="181" dependencies="49"/>
      <Unknown index="182" dependencies="50"/>
      <Unknown index="183" dependencies="51"/>
      <Unknown index="184" dependencies="52"/>
      <Unknown index="185" dependencies="53"/>
      <Unknown index="186" dependencies="54"/>
      <Unknown index="187" dependencies="55"/>
      <Unknown index="188" dependencies="56"/>
      <Unknown index="189" dependencies="57"/>
      <Unknown index="190" dependencies="58"/>
      <Unknown index="191" dependencies="45"/>
      <Unknown index="192" dependencies="46"/>
      <Unknown index="193" dependencies="47"/>
      <Unknown index="194" dependencies="48"/>
      <Unknown index="195" dependencies="49"/>
      <Unknown index="196" dependencies="50"/>
      <Unknown index="197" dependencies="51"/>
      <Unknown index="198" dependencies="52"/>
      <Unknown index="199" dependencies="53"/>
      <Unknown index="200" dependencies="54"/>
      <Unknown index="201" dependencies="55"/>
      <Unknown index="202" dependencies="56"/>
      <Unknown index="203" dependencies="57"/>
      <Unknown index="204" dependencies="58"/>
      <Unknown index="205" dependencies="45"/>
      <Unknown index="206" dependencies="46"/>
      <Unknown index="207" dependencies="47"/>
      <Unknown index="208" dependencies="48"/>
      <Unknown index="209" dependencies="49"/>
      <Unknown index="210" dependencies="50"/>
      <Unknown index="211" dependencies="51"/>
      <Unknown index="212" dependencies="52"/>
      <Unknown index="213" dependencies="53"/>
      <Unknown index="214" dependencies="54"/>
      <Unknown index="215" dependencies="55"/>
      <Unknown index="216" dependencies="56"/>
      <Unknown index="217" dependencies="57"/>
      <Unknown index="218" dependencies="58"/>
      <Unknown index="219" dependencies="45 46 47 59 60 61 65 66 67 71 72 73"/>
      <Unknown index="220" dependencies="59 60 61 65 66 67 71 72 73"/>
      <Unknown index="221" dependencies="59 60 61 65 66 67 71 72 73"/>
      <Unknown index="222" dependencies="59 60 61 65 66 67 71 72 73"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="107" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="108" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="109" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="110" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="111" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="112" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="113" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="114" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="115" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 50 53 59 60 61 64 65 66 67 70 71 72 73 76"/>
      <Unknown index="116" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="117" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="118" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="119" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="120" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="121" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="122" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="123" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="124" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="125" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="126" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="127" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="128" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="129" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 50 53 59 60 61 64 65 66 67 70 71 72 73 76"/>
      <Unknown index="130" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="131" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="132" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="133" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="134" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="135" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="136" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="137" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="138" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="139" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="140" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="141" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="142" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 48 49 51 52 57 59 60 61 62 63 65 66 67 68 69 71 72 73 74 75"/>
      <Unknown index="143" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 50 53 59 60 61 64 65 66 67 70 71 72 73 76"/>
      <Unknown index="144" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="145" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="146" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="147" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="148" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="149" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="150" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="151" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="152" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="153" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="154" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="155" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 51"/>
      <Unknown index="156" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 52"/>
      <Unknown index="157" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53"/>
      <Unknown index="158" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="159" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="160" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="161" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="162" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="163" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="164" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="165" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="166" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="167" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="168" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="169" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 51"/>
      <Unknown index="170" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 52"/>
      <Unknown index="171" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53"/>
      <Unknown index="172" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="173" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="174" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="175" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="176" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="177" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="178" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="179" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="180" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="181" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="182" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="183" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 51"/>
      <Unknown index="184" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 52"/>
      <Unknown index="185" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53"/>
      <Unknown index="186" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="187" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="188" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="189" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="190" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="191" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="192" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="193" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="194" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="195" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="196" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="197" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 51"/>
      <Unknown index="198" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 52"/>
      <Unknown index="199" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53"/>
      <Unknown index="200" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="201" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="202" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="203" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="204" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="205" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="206" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 46"/>
      <Unknown index="207" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47"/>
      <Unknown index="208" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48"/>
      <Unknown index="209" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 49"/>
      <Unknown index="210" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50"/>
      <Unknown index="211" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 51"/>
      <Unknown index="212" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 52"/>
      <Unknown index="213" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53"/>
      <Unknown index="214" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 54"/>
      <Unknown index="215" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 55"/>
      <Unknown index="216" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 56"/>
      <Unknown index="217" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 57"/>
      <Unknown index="218" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58"/>
      <Unknown index="219" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 59 60 61 65 66 67 71 72 73"/>
      <Unknown index="220" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 59 60 61 65 66 67 71 72 73"/>
      <Unknown index="221" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 59 60 61 65 66 67 71 72 73"/>
      <Unknown index="222" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 59 60 61 65 66 67 71 72 73"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
