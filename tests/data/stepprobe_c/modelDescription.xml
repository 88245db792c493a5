<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="StepProbe" guid="{1e7b2d40-5c9a-4f3e-8d21-6a0b9c7e5f04}"
    description="Reports the communication steps it was given; cannot handle variable ones"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="StepProbe" canHandleVariableCommunicationStepSize="false">
    <SourceFiles><File name="stepprobe.c"/></SourceFiles>
  </CoSimulation>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="h_min" valueReference="1" causality="output" variability="continuous" initial="exact" description="smallest step so far"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="h_max" valueReference="2" causality="output" variability="continuous" initial="exact" description="largest step so far"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="u_seen" valueReference="3" causality="output" variability="continuous" initial="exact" description="the input at the last step"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="4" causality="output" variability="continuous" initial="exact" description="calls of fmi2DoStep"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="t_end" valueReference="5" causality="output" variability="continuous" initial="exact" description="t + h of the last step"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2"/><Unknown index="3"/><Unknown index="4"/><Unknown index="5"/><Unknown index="6"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
