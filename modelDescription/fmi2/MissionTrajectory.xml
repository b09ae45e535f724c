<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MissionTrajectory" guid="{39d88ab3-7c4a-3c8c-f51e-34981486e501}" description="Seed 003&apos;s inspection missions: a vertical ascent, then a square or a circle with smooth yaw (and roll and pitch for the tilting airframe), 7th-degree polynomials continuous through the jerk; the tracking family&apos;s reference" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="MissionTrajectory" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="MissionTrajectory" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="40.0" tolerance="1e-6" stepSize="0.002"/>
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
    <ScalarVariable name="mission" valueReference="2" description="Seed 003&apos;s mission (Table 1; NED read as ENU x, y with altitude up): coplanar-square (ascent 1 -&gt; 4 m in 10 s, 2 m square sides of 5 s, yaw 0 -&gt; 20 deg, to 40 s), coplanar-circle (ascent, one turn of R = 1 m about (1, 0) in 20 s, to 40 s), tilting-square (ascent with yaw 0 -&gt; 5 deg, 10 s sides with the table&apos;s roll and pitch, to 60 s), tilting-circle (ascent, one turn of R = sqrt(2) m about (1, 1) in 40 s with roll -15 deg sin(alpha) and pitch 15 deg cos(alpha) eased in over 5 s, to 60 s)" causality="parameter" variability="fixed" initial="exact">
      <String start="coplanar-square"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="origin_x" valueReference="3" description="Offset added to the mission&apos;s x (world ENU)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="origin_y" valueReference="4" description="Offset added to the mission&apos;s y (world ENU)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="origin_z" valueReference="5" description="Offset added to the mission&apos;s altitude z (world ENU; the mission starts 1 m above it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="ref_x" valueReference="6" description="Reference position, world ENU x (east); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="ref_y" valueReference="7" description="Reference position, world ENU y (north); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="ref_z" valueReference="8" description="Reference position, world ENU z (up); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="ref_vx" valueReference="9" description="Reference velocity, world ENU x; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="ref_vy" valueReference="10" description="Reference velocity, world ENU y; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="ref_vz" valueReference="11" description="Reference velocity, world ENU z; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="ref_ax" valueReference="12" description="Reference acceleration (feed-forward), world ENU x; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="ref_ay" valueReference="13" description="Reference acceleration (feed-forward), world ENU y; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="ref_az" valueReference="14" description="Reference acceleration (feed-forward), world ENU z; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="ref_jx" valueReference="15" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ref_jy" valueReference="16" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ref_jz" valueReference="17" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="ref_yaw" valueReference="18" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="19" description="Rate of ref_yaw; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="ref_yaw_acc" valueReference="20" description="Second derivative of ref_yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ref_roll" valueReference="21" description="Reference roll: 0 on the co-planar missions, where the tracking law sets its own (ZYX, world ENU to body FLU); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ref_roll_rate" valueReference="22" description="Rate of ref_roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ref_roll_acc" valueReference="23" description="Second derivative of ref_roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ref_pitch" valueReference="24" description="Reference pitch: 0 on the co-planar missions, where the tracking law sets its own (ZYX, world ENU to body FLU); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ref_pitch_rate" valueReference="25" description="Rate of ref_pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ref_pitch_acc" valueReference="26" description="Second derivative of ref_pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="mission_end" valueReference="27" description="Time at which the mission ends, its 10 s of dead time included (the outputs hold after it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mission_start" valueReference="28" description="Simulation time at which the mission starts (the start time of the experiment)" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="2 3 4 5 6"/>
      <Unknown index="8" dependencies="2 3 4 5 6"/>
      <Unknown index="9" dependencies="2 3 4 5 6"/>
      <Unknown index="10" dependencies="2 3 4 5 6"/>
      <Unknown index="11" dependencies="2 3 4 5 6"/>
      <Unknown index="12" dependencies="2 3 4 5 6"/>
      <Unknown index="13" dependencies="2 3 4 5 6"/>
      <Unknown index="14" dependencies="2 3 4 5 6"/>
      <Unknown index="15" dependencies="2 3 4 5 6"/>
      <Unknown index="16" dependencies="2 3 4 5 6"/>
      <Unknown index="17" dependencies="2 3 4 5 6"/>
      <Unknown index="18" dependencies="2 3 4 5 6"/>
      <Unknown index="19" dependencies="2 3 4 5 6"/>
      <Unknown index="20" dependencies="2 3 4 5 6"/>
      <Unknown index="21" dependencies="2 3 4 5 6"/>
      <Unknown index="22" dependencies="2 3 4 5 6"/>
      <Unknown index="23" dependencies="2 3 4 5 6"/>
      <Unknown index="24" dependencies="2 3 4 5 6"/>
      <Unknown index="25" dependencies="2 3 4 5 6"/>
      <Unknown index="26" dependencies="2 3 4 5 6"/>
      <Unknown index="27" dependencies="2 3 4 5 6"/>
      <Unknown index="28" dependencies="2 3 4 5 6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
