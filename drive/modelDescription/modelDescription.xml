<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DcMotorDrive" guid="{3f6a9d02-7c1e-4b85-a9d3-e2b40c7f5a18}" description="DC motor (armature resistance and inductance, torque constant, viscous loss) with a cascade controller: speed PI (anti-windup, torque limit) -&gt; current controller with resistive and back-emf feed-forward (supply-voltage limit). Shaft port of the TwoStageGearbox torque drive: output shaft.torque -&gt; input.torque, input shaft.speed &lt;- shaft.input.speed. The rotor inertia is counted in the gearbox (boundary.motorInertia)." version="0.1.0" license="MIT" generationTool="dc-motor-drive 0.1.0 (Rust, generated from drive/src/table.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DcMotorDrive" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logCalls" description="Trace of FMI function calls and their arguments (status fmi2OK)"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.5" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="speed.setpoint" valueReference="0" description="Speed set-point of the speed controller" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="shaft.speed" valueReference="1" description="Measured shaft speed: connect the gearbox&apos;s shaft.input.speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="motor.resistance" valueReference="2" description="Armature resistance R" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="motor.inductance" valueReference="3" description="Armature inductance L" causality="parameter" variability="fixed">
      <Real unit="H" min="0.0" start="0.0005"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="motor.torqueConstant" valueReference="4" description="Torque constant k_t, equal to the back-emf constant in V.s/rad" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="motor.inertia" valueReference="5" description="Rotor inertia: NOT integrated by the drive; set the gearbox&apos;s boundary.motorInertia to it (counted once, there)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="motor.viscousLoss" valueReference="6" description="Viscous loss coefficient b: shaft.torque = k_t i - b w" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="supply.voltage" valueReference="7" description="Supply voltage limit of the armature voltage (+-)" causality="parameter" variability="fixed">
      <Real unit="V" min="0.0" start="48.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="control.kp" valueReference="8" description="Proportional gain of the speed PI controller (torque per speed error)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="control.ki" valueReference="9" description="Integral gain of the speed PI controller" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="control.torqueLimit" valueReference="10" description="Limit (+-) of the torque reference (current limit torqueLimit / k_t)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="control.currentGain" valueReference="11" description="Proportional gain of the current controller (V per A of current error), with R and back-emf feed-forward" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="control.antiWindup" valueReference="12" description="Anti-windup: the speed integrator is frozen while the torque reference is limited and the error drives it further" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="control.timeStep" valueReference="13" description="Largest internal sub-step: each communication step is split into ceil(h / timeStep) equal exact sub-steps" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="control.speedFilterTimeConstant" valueReference="14" description="Time constant of the first-order low-pass on the measured shaft speed that the speed PI acts on (encoder / observer filter); 0 = no filter" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="shaft.torque" valueReference="15" description="Shaft torque k_t i - b w: connect to the gearbox&apos;s input.torque" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="motor.airGapTorque" valueReference="16" description="Air-gap torque k_t i" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="motor.current" valueReference="17" description="Armature current i" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="motor.voltage" valueReference="18" description="Armature terminal voltage u (after the supply limit)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="control.torqueReference" valueReference="19" description="Torque reference of the speed controller (after the limit)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="control.speedError" valueReference="20" description="Speed error of the controller: speed.setpoint - control.filteredSpeed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="control.filteredSpeed" valueReference="21" description="Filtered measured speed that the speed PI acts on (shaft.speed when control.speedFilterTimeConstant = 0)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="control.torqueLimited" valueReference="22" description="True while the torque reference is at control.torqueLimit" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="control.voltageLimited" valueReference="23" description="True while the armature voltage is at supply.voltage" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="energy.electrical" valueReference="24" description="Electrical energy drawn from the supply since the start, integral of u i dt" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="energy.shaft" valueReference="25" description="Mechanical energy delivered at the shaft since the start, integral of shaft.torque times shaft.speed dt (speed held per step)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="energy.copperLoss" valueReference="26" description="Copper loss since the start, integral of R i^2 dt" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="energy.viscousLoss" valueReference="27" description="Viscous loss since the start, integral of b w^2 dt" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
