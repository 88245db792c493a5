<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="AllTypes3" instantiationToken="{3c9e2f41-7b6a-4d8e-a1f0-5e2d9c8b7a03}"
    description="Every FMI 3.0 scalar type as parameter, input and output, for the master's tests"
    variableNamingConvention="flat">
  <CoSimulation modelIdentifier="AllTypes3" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <EnumerationType name="Mode">
      <Item name="Off" value="1"/>
      <Item name="Slow" value="2"/>
      <Item name="Fast" value="3"/>
    </EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float32 name="float32_param" valueReference="1" causality="parameter" variability="fixed" start="1"/>
    <Float32 name="float32_in" valueReference="2" causality="input" start="0"/>
    <Float32 name="float32_out" valueReference="3" causality="output" initial="calculated" description="float32_param + float32_in"/>
    <Float64 name="float64_param" valueReference="11" causality="parameter" variability="fixed" start="2" min="-10" max="10"/>
    <Float64 name="float64_in" valueReference="12" causality="input" start="0"/>
    <Float64 name="float64_out" valueReference="13" causality="output" initial="calculated" description="float64_param + float64_in"/>
    <Int8 name="int8_param" valueReference="21" causality="parameter" variability="fixed" start="3" min="-100" max="100"/>
    <Int8 name="int8_in" valueReference="22" causality="input" start="0"/>
    <Int8 name="int8_out" valueReference="23" causality="output" initial="calculated" description="int8_param + int8_in"/>
    <UInt8 name="uint8_param" valueReference="31" causality="parameter" variability="fixed" start="4"/>
    <UInt8 name="uint8_in" valueReference="32" causality="input" start="0"/>
    <UInt8 name="uint8_out" valueReference="33" causality="output" initial="calculated" description="uint8_param + uint8_in"/>
    <Int16 name="int16_param" valueReference="41" causality="parameter" variability="fixed" start="5"/>
    <Int16 name="int16_in" valueReference="42" causality="input" start="0"/>
    <Int16 name="int16_out" valueReference="43" causality="output" initial="calculated" description="int16_param + int16_in"/>
    <UInt16 name="uint16_param" valueReference="51" causality="parameter" variability="fixed" start="6"/>
    <UInt16 name="uint16_in" valueReference="52" causality="input" start="0"/>
    <UInt16 name="uint16_out" valueReference="53" causality="output" initial="calculated" description="uint16_param + uint16_in"/>
    <Int32 name="int32_param" valueReference="61" causality="parameter" variability="fixed" start="7"/>
    <Int32 name="int32_in" valueReference="62" causality="input" start="0"/>
    <Int32 name="int32_out" valueReference="63" causality="output" initial="calculated" description="int32_param + int32_in"/>
    <UInt32 name="uint32_param" valueReference="71" causality="parameter" variability="fixed" start="8"/>
    <UInt32 name="uint32_in" valueReference="72" causality="input" start="0"/>
    <UInt32 name="uint32_out" valueReference="73" causality="output" initial="calculated" description="uint32_param + uint32_in"/>
    <Int64 name="int64_param" valueReference="81" causality="parameter" variability="fixed" start="9"/>
    <Int64 name="int64_in" valueReference="82" causality="input" start="0"/>
    <Int64 name="int64_out" valueReference="83" causality="output" initial="calculated" description="int64_param + int64_in"/>
    <UInt64 name="uint64_param" valueReference="91" causality="parameter" variability="fixed" start="10"/>
    <UInt64 name="uint64_in" valueReference="92" causality="input" start="0"/>
    <UInt64 name="uint64_out" valueReference="93" causality="output" initial="calculated" description="uint64_param + uint64_in"/>
    <Boolean name="b_param" valueReference="101" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="b_in" valueReference="102" causality="input" start="false"/>
    <Boolean name="b_out" valueReference="103" causality="output" initial="calculated" description="b_param xor b_in"/>
    <String name="s_param" valueReference="111" causality="parameter" variability="fixed"><Start value="p"/></String>
    <String name="s_in" valueReference="112" causality="input"><Start value=""/></String>
    <String name="s_out" valueReference="113" causality="output" initial="calculated" description="s_param:s_in"/>
    <Binary name="bin_param" valueReference="121" causality="parameter" variability="fixed"><Start value="ab"/></Binary>
    <Binary name="bin_in" valueReference="122" causality="input"><Start value=""/></Binary>
    <Binary name="bin_out" valueReference="123" causality="output" initial="calculated" description="bin_param then bin_in"/>
    <Enumeration name="e_param" valueReference="131" declaredType="Mode" causality="parameter" variability="fixed" start="2"/>
    <Enumeration name="e_in" valueReference="132" declaredType="Mode" causality="input" start="1"/>
    <Enumeration name="e_out" valueReference="133" declaredType="Mode" causality="output" initial="calculated" description="e_in"/>
    <Float64 name="stop_at" valueReference="141" causality="parameter" variability="fixed" start="1e300" description="the FMU ends the simulation at this time"/>
    <Float64 name="fail_at" valueReference="142" causality="parameter" variability="fixed" start="1e300" description="the step that reaches this time returns fmi3Error"/>
    <Float64 name="event_at" valueReference="143" causality="parameter" variability="fixed" start="1e300" description="the step that reaches this time asks for event handling"/>
    <Float64 name="nan_at" valueReference="144" causality="parameter" variability="fixed" start="1e300" description="float64_out is NaN from this time on"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <Output valueReference="13"/>
    <Output valueReference="23"/>
    <Output valueReference="33"/>
    <Output valueReference="43"/>
    <Output valueReference="53"/>
    <Output valueReference="63"/>
    <Output valueReference="73"/>
    <Output valueReference="83"/>
    <Output valueReference="93"/>
    <Output valueReference="103"/>
    <Output valueReference="113"/>
    <Output valueReference="123"/>
    <Output valueReference="133"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="133"/>
  </ModelStructure>
</fmiModelDescription>
