<?xml version="1.0"?>
<!DOCTYPE LIGO_LW [
<!ELEMENT LIGO_LW ((LIGO_LW|Comment|Param|Time|Table|Array|Stream)*)>
<!ATTLIST LIGO_LW Name CDATA #IMPLIED Type CDATA #IMPLIED>
<!ELEMENT Comment (#PCDATA)>
<!ELEMENT Param (#PCDATA)>
<!ATTLIST Param Name CDATA #IMPLIED Type CDATA #IMPLIED Dim CDATA #IMPLIED
                Unit CDATA #IMPLIED>
<!ELEMENT Table (Comment?,Column*,Stream?)>
<!ATTLIST Table Name CDATA #IMPLIED Type CDATA #IMPLIED>
<!ELEMENT Column EMPTY>
<!ATTLIST Column Name CDATA #IMPLIED Type CDATA #IMPLIED Unit CDATA #IMPLIED>
<!ELEMENT Array (Dim*,Stream?)>
<!ATTLIST Array Name CDATA #IMPLIED Type CDATA #IMPLIED>
<!ELEMENT Dim (#PCDATA)>
<!ATTLIST Dim Name CDATA #IMPLIED>
<!ELEMENT Stream (#PCDATA)>
<!ATTLIST Stream Name CDATA #IMPLIED Type (Remote|Local) "Local"
          Delimiter CDATA "," Encoding CDATA #IMPLIED Content CDATA #IMPLIED>
<!ELEMENT Time (#PCDATA)>
<!ATTLIST Time Name CDATA #IMPLIED Type (GPS|Unix|ISO-8601) "ISO-8601">
]>
<LIGO_LW Name="Diagnostics Test">
  <LIGO_LW Name="Header" Type="Global">
    <Param Name="Flag" Type="string">TestParameters</Param>
    <Param Name="Creator" Type="string">Diagnostics system</Param>
    <Param Name="TestType" Type="string">FFT</Param>
    <Param Name="TestName" Type="string">1998-2001, by Daniel Sigg</Param>
    <Param Name="Supervisory" Type="string">Standard</Param>
    <Param Name="TestIterator" Type="string">Repeat</Param>
    <Time Name="TestTime" Type="GPS">1280119658.0</Time>
    <Time Name="TestTimeUTC" Type="ISO-8601">2020-07-30 04:47:20</Time>
    <Param Name="InputSource" Type="string">online</Param>
    <Param Name="Comment" Type="string"></Param>
  </LIGO_LW>
  <LIGO_LW Name="Def" Type="Defaults">
    <Param Name="Flag" Type="string">TestParameters</Param>
    <Param Name="AllowCancel" Type="boolean">true</Param>
    <Param Name="NoStimulus" Type="boolean">false</Param>
    <Param Name="NoAnalysis" Type="boolean">false</Param>
    <Param Name="KeepTraces" Type="int">100</Param>
    <Param Name="SiteDefault" Type="byte">.</Param>
    <Param Name="SiteForce" Type="byte"> </Param>
    <Param Name="IfoDefault" Type="byte"> </Param>
    <Param Name="IfoForce" Type="byte"> </Param>
    <Param Name="Reconnect" Type="boolean">false</Param>
    <Param Name="PlotWindowLayout[1]" Type="int">4</Param>
    <Param Name="PlotWindows" Type="int">1</Param>
    <Param Name="CalibrationRecords" Type="int">0</Param>
  </LIGO_LW>
  <LIGO_LW Name="Find" Type="Optimization">
    <Param Name="Flag" Type="string">TestParameters</Param>
    <Param Name="Enable" Type="boolean">true</Param>
    <Param Name="Change" Type="boolean">true</Param>
    <Param Name="Type" Type="int">0</Param>
    <Param Name="Value" Type="double">0</Param>
    <Param Name="Function" Type="int">0</Param>
    <Param Name="Param" Type="double" Dim="2">0	100</Param>
    <Param Name="Method" Type="int">0</Param>
  </LIGO_LW>
  <LIGO_LW Name="Lidax" Type="Fantom">
    <Param Name="Flag" Type="string">TestParameters</Param>
  </LIGO_LW>
  <LIGO_LW Name="Sync" Type="Synchronization">
    <Param Name="Flag" Type="string">TestParameters</Param>
    <Param Name="Type" Type="int">0</Param>
    <Time Name="Start" Type="GPS">1220777863.0</Time>
    <Param Name="Wait" Type="double" Unit="s">-0</Param>
    <Param Name="Repeat" Type="int">1</Param>
    <Param Name="RepeatRate" Type="double" Unit="s">0</Param>
    <Param Name="SlowDown" Type="double" Unit="s">0</Param>
  </LIGO_LW>
  <LIGO_LW Name="Test" Type="TestParameter">
    <Param Name="Flag" Type="string">TestParameters</Param>
    <Param Name="Subtype" Type="string">FFT</Param>
    <Param Name="StartFrequency" Type="double" Unit="Hz">0</Param>
    <Param Name="StopFrequency" Type="double" Unit="Hz">10</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.01</Param>
    <Param Name="Overlap" Type="double">0.5</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="RemoveDC" Type="boolean">true</Param>
    <Param Name="AChannels" Type="int">12</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="SettlingTime" Type="double">0.1</Param>
    <Param Name="RampDown" Type="double">1</Param>
    <Param Name="StimulusType[0]" Type="int">7</Param>
    <Param Name="StimulusType[1]" Type="int">0</Param>
    <Param Name="StimulusType[2]" Type="int">0</Param>
    <Param Name="StimulusType[3]" Type="int">0</Param>
    <Param Name="StimulusType[4]" Type="int">0</Param>
    <Param Name="StimulusFrequency[0]" Type="double" Unit="Hz">0</Param>
    <Param Name="StimulusFrequency[1]" Type="double" Unit="Hz">100</Param>
    <Param Name="StimulusFrequency[2]" Type="double" Unit="Hz">100</Param>
    <Param Name="StimulusFrequency[3]" Type="double" Unit="Hz">100</Param>
    <Param Name="StimulusFrequency[4]" Type="double" Unit="Hz">100</Param>
    <Param Name="StimulusAmplitude[0]" Type="double">50000</Param>
    <Param Name="StimulusAmplitude[1]" Type="double">0</Param>
    <Param Name="StimulusAmplitude[2]" Type="double">0</Param>
    <Param Name="StimulusAmplitude[3]" Type="double">0</Param>
    <Param Name="StimulusAmplitude[4]" Type="double">0</Param>
    <Param Name="StimulusOffset[0]" Type="double">0</Param>
    <Param Name="StimulusOffset[1]" Type="double">0</Param>
    <Param Name="StimulusOffset[2]" Type="double">0</Param>
    <Param Name="StimulusOffset[3]" Type="double">0</Param>
    <Param Name="StimulusOffset[4]" Type="double">0</Param>
    <Param Name="StimulusPhase[0]" Type="double">0</Param>
    <Param Name="StimulusPhase[1]" Type="double">0</Param>
    <Param Name="StimulusPhase[2]" Type="double">0</Param>
    <Param Name="StimulusPhase[3]" Type="double">0</Param>
    <Param Name="StimulusPhase[4]" Type="double">0</Param>
    <Param Name="StimulusRatio[0]" Type="double">0.5</Param>
    <Param Name="StimulusRatio[1]" Type="double">0.5</Param>
    <Param Name="StimulusRatio[2]" Type="double">0.5</Param>
    <Param Name="StimulusRatio[3]" Type="double">0.5</Param>
    <Param Name="StimulusRatio[4]" Type="double">0.5</Param>
    <Param Name="StimulusFrequencyRange[0]" Type="double" Unit="Hz">100</Param>
    <Param Name="StimulusFrequencyRange[1]" Type="double" Unit="Hz">10000</Param>
    <Param Name="StimulusFrequencyRange[2]" Type="double" Unit="Hz">10000</Param>
    <Param Name="StimulusFrequencyRange[3]" Type="double" Unit="Hz">10000</Param>
    <Param Name="StimulusFrequencyRange[4]" Type="double" Unit="Hz">10000</Param>
    <Param Name="StimulusAmplitudeRange[0]" Type="double">0</Param>
    <Param Name="StimulusAmplitudeRange[1]" Type="double">0</Param>
    <Param Name="StimulusAmplitudeRange[2]" Type="double">0</Param>
    <Param Name="StimulusAmplitudeRange[3]" Type="double">0</Param>
    <Param Name="StimulusAmplitudeRange[4]" Type="double">0</Param>
    <Param Name="MeasurementChannel[0]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_L_IN1</Param>
    <Param Name="MeasurementActive[0]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[1]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_T_IN1</Param>
    <Param Name="MeasurementActive[1]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[2]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_V_IN1</Param>
    <Param Name="MeasurementActive[2]" Type="boolean">true</Param>
    <Param Name="StimulusChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="StimulusActive[0]" Type="boolean">true</Param>
    <Param Name="StimulusReadback[0]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusFilter[0]" Type="string"></Param>
    <Param Name="MeasurementChannel[3]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_R_IN1</Param>
    <Param Name="MeasurementActive[3]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[4]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_P_IN1</Param>
    <Param Name="MeasurementActive[4]" Type="boolean">true</Param>
    <Param Name="StimulusChannel[1]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusActive[1]" Type="boolean">false</Param>
    <Param Name="StimulusReadback[1]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusFilter[1]" Type="string"></Param>
    <Param Name="StimulusChannel[2]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusActive[2]" Type="boolean">false</Param>
    <Param Name="StimulusReadback[2]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusFilter[2]" Type="string"></Param>
    <Param Name="StimulusChannel[3]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusActive[3]" Type="boolean">false</Param>
    <Param Name="StimulusReadback[3]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusFilter[3]" Type="string"></Param>
    <Param Name="StimulusChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusActive[4]" Type="boolean">false</Param>
    <Param Name="StimulusReadback[4]" Type="string" Unit="channel"></Param>
    <Param Name="StimulusFilter[4]" Type="string"></Param>
    <Param Name="MeasurementChannel[5]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_Y_IN1</Param>
    <Param Name="MeasurementActive[5]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[6]" Type="string" Unit="channel">K1:VIS-BS_BF_DAMP_GAS_IN1</Param>
    <Param Name="MeasurementActive[6]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[7]" Type="string" Unit="channel">K1:VIS-BS_F1_DAMP_GAS_IN1</Param>
    <Param Name="MeasurementActive[7]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[8]" Type="string" Unit="channel">K1:VIS-BS_F0_DAMP_GAS_IN1</Param>
    <Param Name="MeasurementActive[8]" Type="boolean">true</Param>
    <Param Name="MeasurementChannelRate[0]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[1]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[2]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[3]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[4]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[5]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[6]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[7]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[8]" Type="int">16384</Param>
    <Param Name="RampUp" Type="double">0</Param>
    <Param Name="MeasurementChannel[9]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="MeasurementActive[9]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[10]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="MeasurementActive[10]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[11]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Param Name="MeasurementActive[11]" Type="boolean">true</Param>
    <Param Name="MeasurementChannelRate[9]" Type="int">2048</Param>
    <Param Name="MeasurementChannelRate[10]" Type="int">2048</Param>
    <Param Name="MeasurementChannelRate[11]" Type="int">2048</Param>
  </LIGO_LW>
  <LIGO_LW Name="Plot[1][0]" Type="Plot">
    <Param Name="Flag" Type="string">Settings</Param>
    <Param Name="Name" Type="string">Default</Param>
    <Param Name="TracesGraphType" Type="string">Transfer function</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="TracesActive[1]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="TracesActive[2]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Param Name="TracesActive[3]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel">K1:VIS-BS_IM_TEST_L_EXC</Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_T_IN1</Param>
    <Param Name="TracesActive[4]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[4]" Type="string" Unit="channel">K1:VIS-BS_IM_TEST_L_EXC</Param>
    <Param Name="TracesBChannel[4]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_V_IN1</Param>
    <Param Name="TracesActive[5]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[5]" Type="string" Unit="channel">K1:VIS-BS_IM_TEST_L_EXC</Param>
    <Param Name="TracesBChannel[5]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_Y_IN1</Param>
    <Param Name="TracesActive[6]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[7]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC(REF0)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG(REF0)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">1	1	1	1	1	1	1	3</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	5</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRange" Type="int" Dim="2">0	0</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">0.00703125	-1177.05</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">109.999	947.588</Param>
    <Param Name="RangeBin" Type="int">1</Param>
    <Param Name="RangeBinLogSpacing" Type="boolean">true</Param>
    <Param Name="UnitsXValues" Type="int">0</Param>
    <Param Name="UnitsYValues" Type="int">1</Param>
    <Param Name="UnitsXUnit" Type="string">default</Param>
    <Param Name="UnitsYUnit" Type="string">default</Param>
    <Param Name="UnitsXMag" Type="int">0</Param>
    <Param Name="UnitsYMag" Type="int">0</Param>
    <Param Name="UnitsXSlope" Type="double">1</Param>
    <Param Name="UnitsYSlope" Type="double">1</Param>
    <Param Name="UnitsXOffset" Type="double">0</Param>
    <Param Name="UnitsYOffset" Type="double">0</Param>
    <Param Name="CursorActive" Type="boolean" Dim="2">true	false</Param>
    <Param Name="CursorTrace" Type="int">0</Param>
    <Param Name="CursorStyle" Type="int">1</Param>
    <Param Name="CursorType" Type="int">0</Param>
    <Param Name="CursorX" Type="double" Dim="2">10	10</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	true	true	false	false	false	false	false</Param>
    <Param Name="CursorN" Type="double" Dim="8">1	1	1	0	0	0	0	0</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">0	0	0	95.6719	95.6719	99.9922	0	90</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">0	0	0	-57.3415	-82.1096	-55.0783	0	-588.801</Param>
    <Param Name="CursorMean" Type="double" Dim="8">-120.466	-122.54	-118.516	0	0	0	0	0</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">120.466	122.54	118.516	0	0	0	0	0</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="CursorSum" Type="double" Dim="8">-120.466	-122.54	-118.516	0	0	0	0	0</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">14512	15016	14046.1	0	0	0	0	0</Param>
    <Param Name="CursorArea" Type="double" Dim="8">-0.94114	-0.957341	-0.925909	0	0	0	0	0</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">10.6478	10.8311	10.4755	0	0	0	0	0</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">10	10	10	0	0	0	0	0</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">-120.466	-122.54	-118.516	0	0	0	0	0</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">Transfer function</Param>
    <Param Name="StyleTitleAlign" Type="int">13</Param>
    <Param Name="StyleTitleAngle" Type="double">0</Param>
    <Param Name="StyleTitleColor" Type="int">1</Param>
    <Param Name="StyleTitleFont" Type="int">62</Param>
    <Param Name="StyleTitleSize" Type="double">0.05</Param>
    <Param Name="StyleMargin" Type="double" Dim="4">0.1	0.05	0.1	0.18</Param>
    <Param Name="AxisXTitle" Type="string">Frequency</Param>
    <Param Name="AxisXAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisXAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisXAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisXAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisXAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisXAxisAttrTitleOffset" Type="double">1.4</Param>
    <Param Name="AxisXAxisAttrTitleSize" Type="double">0.042</Param>
    <Param Name="AxisXAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisXGrid" Type="boolean">true</Param>
    <Param Name="AxisXBothSides" Type="boolean">true</Param>
    <Param Name="AxisXCenterTitle" Type="boolean">true</Param>
    <Param Name="AxisYTitle" Type="string">Magnitude</Param>
    <Param Name="AxisYAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisYAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisYAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisYAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisYAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisYAxisAttrTitleOffset" Type="double">0.95</Param>
    <Param Name="AxisYAxisAttrTitleSize" Type="double">0.045</Param>
    <Param Name="AxisYAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisYGrid" Type="boolean">true</Param>
    <Param Name="AxisYBothSides" Type="boolean">true</Param>
    <Param Name="AxisYCenterTitle" Type="boolean">true</Param>
    <Param Name="LegendShow" Type="boolean">true</Param>
    <Param Name="LegendPlacement" Type="int">2</Param>
    <Param Name="LegendXAdjust" Type="double">0</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">1</Param>
    <Param Name="LegendText[0]" Type="string"></Param>
    <Param Name="LegendText[1]" Type="string"></Param>
    <Param Name="LegendText[2]" Type="string"></Param>
    <Param Name="LegendText[3]" Type="string"></Param>
    <Param Name="LegendText[4]" Type="string"></Param>
    <Param Name="LegendText[5]" Type="string"></Param>
    <Param Name="LegendText[6]" Type="string"></Param>
    <Param Name="LegendText[7]" Type="string"></Param>
    <Param Name="ParamShow" Type="boolean">true</Param>
    <Param Name="ParamT0" Type="boolean">true</Param>
    <Param Name="ParamAvg" Type="boolean">true</Param>
    <Param Name="ParamSpecial" Type="boolean">true</Param>
    <Param Name="ParamTimeFormatUTC" Type="boolean">true</Param>
    <Param Name="ParamTextSize" Type="double">0.04</Param>
  </LIGO_LW>
  <LIGO_LW Name="Plot[1][1]" Type="Plot">
    <Param Name="Flag" Type="string">Settings</Param>
    <Param Name="Name" Type="string">Default</Param>
    <Param Name="TracesGraphType" Type="string">Transfer function</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="TracesActive[1]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_P_EXC</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="TracesActive[2]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_P_EXC</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Param Name="TracesActive[3]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[4]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[5]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[5]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[5]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[6]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[7]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC(REF0)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG(REF0)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">1	1	1	1	1	1	1	3</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	5</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRange" Type="int" Dim="2">0	0</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">0.00703125	-216</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">109.999	216</Param>
    <Param Name="RangeBin" Type="int">1</Param>
    <Param Name="RangeBinLogSpacing" Type="boolean">true</Param>
    <Param Name="UnitsXValues" Type="int">0</Param>
    <Param Name="UnitsYValues" Type="int">5</Param>
    <Param Name="UnitsXUnit" Type="string">default</Param>
    <Param Name="UnitsYUnit" Type="string">default</Param>
    <Param Name="UnitsXMag" Type="int">0</Param>
    <Param Name="UnitsYMag" Type="int">0</Param>
    <Param Name="UnitsXSlope" Type="double">1</Param>
    <Param Name="UnitsYSlope" Type="double">1</Param>
    <Param Name="UnitsXOffset" Type="double">0</Param>
    <Param Name="UnitsYOffset" Type="double">0</Param>
    <Param Name="CursorActive" Type="boolean" Dim="2">false	false</Param>
    <Param Name="CursorTrace" Type="int">0</Param>
    <Param Name="CursorStyle" Type="int">1</Param>
    <Param Name="CursorType" Type="int">0</Param>
    <Param Name="CursorX" Type="double" Dim="2">0.09375	5.5</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	false	false	false	false	false	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">1280	0	0	0	0	0	0	12800</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">9.99219	99.9922	99.9922	0	0	0	0	99.9922</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">80.3754	135.585	-146.001	0	0	0	0	223.595</Param>
    <Param Name="CursorMean" Type="double" Dim="8">77.387	0	0	0	0	0	0	5.53723</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">146.612	0	0	0	0	0	0	108.618</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">124.574	0	0	0	0	0	0	108.481</Param>
    <Param Name="CursorSum" Type="double" Dim="8">99055.3	0	0	0	0	0	0	70876.6</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">2.75138e+07	0	0	0	0	0	0	1.51013e+08</Param>
    <Param Name="CursorArea" Type="double" Dim="8">773.87	0	0	0	0	0	0	553.723</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">463.629	0	0	0	0	0	0	1086.18</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">5.97656	0	0	0	0	0	0	91.1719</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">179.907	0	0	0	0	0	0	180</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">Transfer function</Param>
    <Param Name="StyleTitleAlign" Type="int">13</Param>
    <Param Name="StyleTitleAngle" Type="double">0</Param>
    <Param Name="StyleTitleColor" Type="int">1</Param>
    <Param Name="StyleTitleFont" Type="int">62</Param>
    <Param Name="StyleTitleSize" Type="double">0.05</Param>
    <Param Name="StyleMargin" Type="double" Dim="4">0.1	0.05	0.1	0.18</Param>
    <Param Name="AxisXTitle" Type="string">Frequency</Param>
    <Param Name="AxisXAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisXAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisXAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisXAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisXAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisXAxisAttrTitleOffset" Type="double">1.4</Param>
    <Param Name="AxisXAxisAttrTitleSize" Type="double">0.042</Param>
    <Param Name="AxisXAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisXGrid" Type="boolean">true</Param>
    <Param Name="AxisXBothSides" Type="boolean">true</Param>
    <Param Name="AxisXCenterTitle" Type="boolean">true</Param>
    <Param Name="AxisYTitle" Type="string">Phase</Param>
    <Param Name="AxisYAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisYAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisYAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisYAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisYAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisYAxisAttrTitleOffset" Type="double">0.95</Param>
    <Param Name="AxisYAxisAttrTitleSize" Type="double">0.045</Param>
    <Param Name="AxisYAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisYGrid" Type="boolean">true</Param>
    <Param Name="AxisYBothSides" Type="boolean">true</Param>
    <Param Name="AxisYCenterTitle" Type="boolean">true</Param>
    <Param Name="LegendShow" Type="boolean">true</Param>
    <Param Name="LegendPlacement" Type="int">2</Param>
    <Param Name="LegendXAdjust" Type="double">0</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">1</Param>
    <Param Name="LegendText[0]" Type="string"></Param>
    <Param Name="LegendText[1]" Type="string"></Param>
    <Param Name="LegendText[2]" Type="string"></Param>
    <Param Name="LegendText[3]" Type="string"></Param>
    <Param Name="LegendText[4]" Type="string"></Param>
    <Param Name="LegendText[5]" Type="string"></Param>
    <Param Name="LegendText[6]" Type="string"></Param>
    <Param Name="LegendText[7]" Type="string"></Param>
    <Param Name="ParamShow" Type="boolean">true</Param>
    <Param Name="ParamT0" Type="boolean">true</Param>
    <Param Name="ParamAvg" Type="boolean">true</Param>
    <Param Name="ParamSpecial" Type="boolean">true</Param>
    <Param Name="ParamTimeFormatUTC" Type="boolean">true</Param>
    <Param Name="ParamTextSize" Type="double">0.04</Param>
  </LIGO_LW>
  <LIGO_LW Name="Plot[1][2]" Type="Plot">
    <Param Name="Flag" Type="string">Settings</Param>
    <Param Name="Name" Type="string">Default</Param>
    <Param Name="TracesGraphType" Type="string">Coherence</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="TracesActive[1]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="TracesActive[2]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Param Name="TracesActive[3]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[4]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[5]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[5]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[5]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[6]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[7]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC(REF1)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG(REF1)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">1	1	1	1	1	1	1	3</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	5</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRange" Type="int" Dim="2">0	1</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">0.00703125	0</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">109.999	1</Param>
    <Param Name="RangeBin" Type="int">1</Param>
    <Param Name="RangeBinLogSpacing" Type="boolean">true</Param>
    <Param Name="UnitsXValues" Type="int">0</Param>
    <Param Name="UnitsYValues" Type="int">0</Param>
    <Param Name="UnitsXUnit" Type="string">default</Param>
    <Param Name="UnitsYUnit" Type="string">default</Param>
    <Param Name="UnitsXMag" Type="int">0</Param>
    <Param Name="UnitsYMag" Type="int">0</Param>
    <Param Name="UnitsXSlope" Type="double">1</Param>
    <Param Name="UnitsYSlope" Type="double">1</Param>
    <Param Name="UnitsXOffset" Type="double">0</Param>
    <Param Name="UnitsYOffset" Type="double">0</Param>
    <Param Name="CursorActive" Type="boolean" Dim="2">true	false</Param>
    <Param Name="CursorTrace" Type="int">0</Param>
    <Param Name="CursorStyle" Type="int">1</Param>
    <Param Name="CursorType" Type="int">0</Param>
    <Param Name="CursorX" Type="double" Dim="2">0.03125	0.03125</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	true	true	false	false	false	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">1277	1277	1277	0	0	0	0	12797</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">9.96875	9.96875	9.96875	0	0	0	0	99.9688</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">-0.120481	0.229956	0.451557	0	0	0	0	-0.20657</Param>
    <Param Name="CursorMean" Type="double" Dim="8">0.526287	0.926121	0.96456	0	0	0	0	5.73261e+28</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">0.607948	0.934499	0.973917	0	0	0	0	0</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0.304459	0.124904	0.134736	0	0	0	0	0</Param>
    <Param Name="CursorSum" Type="double" Dim="8">672.068	1182.66	1231.74	0	0	0	0	7.33602e+32</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">471.98	1115.19	1211.25	0	0	0	0	0</Param>
    <Param Name="CursorArea" Type="double" Dim="8">5.25053	9.2395	9.62299	0	0	0	0	5.73127e+30</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">1.92025	2.95168	3.07619	0	0	0	0	0</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">0.820312	0.960938	1.91406	0	0	0	0	41.7578</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">0.998975	0.999772	0.999956	0	0	0	0	1e+30</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">Coherence</Param>
    <Param Name="StyleTitleAlign" Type="int">13</Param>
    <Param Name="StyleTitleAngle" Type="double">0</Param>
    <Param Name="StyleTitleColor" Type="int">1</Param>
    <Param Name="StyleTitleFont" Type="int">62</Param>
    <Param Name="StyleTitleSize" Type="double">0.05</Param>
    <Param Name="StyleMargin" Type="double" Dim="4">0.1	0.05	0.1	0.18</Param>
    <Param Name="AxisXTitle" Type="string">Frequency</Param>
    <Param Name="AxisXAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisXAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisXAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisXAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisXAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisXAxisAttrTitleOffset" Type="double">1.4</Param>
    <Param Name="AxisXAxisAttrTitleSize" Type="double">0.042</Param>
    <Param Name="AxisXAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisXGrid" Type="boolean">true</Param>
    <Param Name="AxisXBothSides" Type="boolean">true</Param>
    <Param Name="AxisXCenterTitle" Type="boolean">true</Param>
    <Param Name="AxisYTitle" Type="string">Coherence</Param>
    <Param Name="AxisYAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisYAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisYAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisYAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisYAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisYAxisAttrTitleOffset" Type="double">0.95</Param>
    <Param Name="AxisYAxisAttrTitleSize" Type="double">0.045</Param>
    <Param Name="AxisYAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisYGrid" Type="boolean">true</Param>
    <Param Name="AxisYBothSides" Type="boolean">true</Param>
    <Param Name="AxisYCenterTitle" Type="boolean">true</Param>
    <Param Name="LegendShow" Type="boolean">true</Param>
    <Param Name="LegendPlacement" Type="int">1</Param>
    <Param Name="LegendXAdjust" Type="double">0</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">1</Param>
    <Param Name="LegendText[0]" Type="string"></Param>
    <Param Name="LegendText[1]" Type="string"></Param>
    <Param Name="LegendText[2]" Type="string"></Param>
    <Param Name="LegendText[3]" Type="string"></Param>
    <Param Name="LegendText[4]" Type="string"></Param>
    <Param Name="LegendText[5]" Type="string"></Param>
    <Param Name="LegendText[6]" Type="string"></Param>
    <Param Name="LegendText[7]" Type="string"></Param>
    <Param Name="ParamShow" Type="boolean">true</Param>
    <Param Name="ParamT0" Type="boolean">true</Param>
    <Param Name="ParamAvg" Type="boolean">true</Param>
    <Param Name="ParamSpecial" Type="boolean">true</Param>
    <Param Name="ParamTimeFormatUTC" Type="boolean">true</Param>
    <Param Name="ParamTextSize" Type="double">0.04</Param>
  </LIGO_LW>
  <LIGO_LW Name="Plot[1][3]" Type="Plot">
    <Param Name="Flag" Type="string">Settings</Param>
    <Param Name="Name" Type="string">Default</Param>
    <Param Name="TracesGraphType" Type="string">Power spectrum</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[1]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[2]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[3]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC(REF3)</Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[4]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[4]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[5]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[5]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[5]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[6]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[7]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel"></Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">1	1	1	3	1	1	1	3</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	5</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	1</Param>
    <Param Name="RangeRange" Type="int" Dim="2">0	0</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">0.00703125	1.4734e-38</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">109.999	1.1e+30</Param>
    <Param Name="RangeBin" Type="int">1</Param>
    <Param Name="RangeBinLogSpacing" Type="boolean">true</Param>
    <Param Name="UnitsXValues" Type="int">0</Param>
    <Param Name="UnitsYValues" Type="int">0</Param>
    <Param Name="UnitsXUnit" Type="string">default</Param>
    <Param Name="UnitsYUnit" Type="string">default</Param>
    <Param Name="UnitsXMag" Type="int">0</Param>
    <Param Name="UnitsYMag" Type="int">0</Param>
    <Param Name="UnitsXSlope" Type="double">1</Param>
    <Param Name="UnitsYSlope" Type="double">1</Param>
    <Param Name="UnitsXOffset" Type="double">0</Param>
    <Param Name="UnitsYOffset" Type="double">0</Param>
    <Param Name="CursorActive" Type="boolean" Dim="2">false	false</Param>
    <Param Name="CursorTrace" Type="int">0</Param>
    <Param Name="CursorStyle" Type="int">1</Param>
    <Param Name="CursorType" Type="int">0</Param>
    <Param Name="CursorX" Type="double" Dim="2">0.0078125	0.0078125</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	true	false	true	false	false	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">1280	1280	0	12800	0	0	0	1280</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">9.99219	9.99219	0	99.9922	0	0	0	9.99219</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">-13.2062	17.9529	0	-1105.31	0	0	0	-13.2062</Param>
    <Param Name="CursorMean" Type="double" Dim="8">0.0620924	545.384	0	-3.32256e+28	0	0	0	0.0620924</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">0.703653	559.33	0	0	0	0	0	0</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0.701182	124.173	0	0	0	0	0	0</Param>
    <Param Name="CursorSum" Type="double" Dim="8">79.4783	698091	0	-4.25288e+32	0	0	0	79.4783</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">633.763	4.00449e+08	0	0	0	0	0	0</Param>
    <Param Name="CursorArea" Type="double" Dim="8">0.620924	5453.84	0	-3.32256e+30	0	0	0	0.620924</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">2.22515	1768.76	0	0	0	0	0	0</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">0.015625	1.23438	0	4.8125	0	0	0	0.015625</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">17.3572	937.042	0	1673.33	0	0	0	17.3572</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">Power spectrum</Param>
    <Param Name="StyleTitleAlign" Type="int">13</Param>
    <Param Name="StyleTitleAngle" Type="double">0</Param>
    <Param Name="StyleTitleColor" Type="int">1</Param>
    <Param Name="StyleTitleFont" Type="int">62</Param>
    <Param Name="StyleTitleSize" Type="double">0.05</Param>
    <Param Name="StyleMargin" Type="double" Dim="4">0.1	0.05	0.1	0.18</Param>
    <Param Name="AxisXTitle" Type="string">Frequency</Param>
    <Param Name="AxisXAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisXAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisXAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisXAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisXAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisXAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisXAxisAttrTitleOffset" Type="double">1.4</Param>
    <Param Name="AxisXAxisAttrTitleSize" Type="double">0.042</Param>
    <Param Name="AxisXAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisXGrid" Type="boolean">true</Param>
    <Param Name="AxisXBothSides" Type="boolean">true</Param>
    <Param Name="AxisXCenterTitle" Type="boolean">true</Param>
    <Param Name="AxisYTitle" Type="string">Magnitude</Param>
    <Param Name="AxisYAxisAttrAxisColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelColor" Type="int">1</Param>
    <Param Name="AxisYAxisAttrLabelFont" Type="int">62</Param>
    <Param Name="AxisYAxisAttrLabelOffset" Type="double">0.005</Param>
    <Param Name="AxisYAxisAttrLabelSize" Type="double">0.04</Param>
    <Param Name="AxisYAxisAttrNdividions" Type="int">510</Param>
    <Param Name="AxisYAxisAttrTickLength" Type="double">0.03</Param>
    <Param Name="AxisYAxisAttrTitleOffset" Type="double">0.95</Param>
    <Param Name="AxisYAxisAttrTitleSize" Type="double">0.045</Param>
    <Param Name="AxisYAxisAttrTitleColor" Type="int">1</Param>
    <Param Name="AxisYGrid" Type="boolean">true</Param>
    <Param Name="AxisYBothSides" Type="boolean">true</Param>
    <Param Name="AxisYCenterTitle" Type="boolean">true</Param>
    <Param Name="LegendShow" Type="boolean">true</Param>
    <Param Name="LegendPlacement" Type="int">2</Param>
    <Param Name="LegendXAdjust" Type="double">0</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">1</Param>
    <Param Name="LegendText[0]" Type="string"></Param>
    <Param Name="LegendText[1]" Type="string"></Param>
    <Param Name="LegendText[2]" Type="string"></Param>
    <Param Name="LegendText[3]" Type="string"></Param>
    <Param Name="LegendText[4]" Type="string"></Param>
    <Param Name="LegendText[5]" Type="string"></Param>
    <Param Name="LegendText[6]" Type="string"></Param>
    <Param Name="LegendText[7]" Type="string"></Param>
    <Param Name="ParamShow" Type="boolean">true</Param>
    <Param Name="ParamT0" Type="boolean">true</Param>
    <Param Name="ParamAvg" Type="boolean">true</Param>
    <Param Name="ParamSpecial" Type="boolean">true</Param>
    <Param Name="ParamTimeFormatUTC" Type="boolean">true</Param>
    <Param Name="ParamTextSize" Type="double">0.04</Param>
  </LIGO_LW>
  <LIGO_LW Name="Index" Type="Index">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Entry[0]" Type="string">MasterIndex:
      Entry[0] = MasterIndex;
      Entry[1] = PowerSpectrum[0];
      Entry[2] = CrossCorrelation[0];
      Entry[3] = Coherence[0];</Param>
    <Param Name="Entry[1]" Type="string">PowerSpectrum[0]:
      Channel[0] = K1:VIS-BS_TM_LOCK_L_EXC;
      Name[0] = Result[0];
      Offset[0] = 0;
      Length[0] = 1281;
      Channel[1] = K1:VIS-BS_IM_DAMP_L_IN1;
      Name[1] = Result[1];
      Offset[1] = 0;
      Length[1] = 1281;
      Channel[2] = K1:VIS-BS_IM_DAMP_T_IN1;
      Name[2] = Result[2];
      Offset[2] = 0;
      Length[2] = 1281;
      Channel[3] = K1:VIS-BS_IM_DAMP_V_IN1;
      Name[3] = Result[3];
      Offset[3] = 0;
      Length[3] = 1281;
      Channel[4] = K1:VIS-BS_IM_DAMP_R_IN1;
      Name[4] = Result[4];
      Offset[4] = 0;
      Length[4] = 1281;
      Channel[5] = K1:VIS-BS_IM_DAMP_P_IN1;
      Name[5] = Result[5];
      Offset[5] = 0;
      Length[5] = 1281;
      Channel[6] = K1:VIS-BS_IM_DAMP_Y_IN1;
      Name[6] = Result[6];
      Offset[6] = 0;
      Length[6] = 1281;
      Channel[7] = K1:VIS-BS_BF_DAMP_GAS_IN1;
      Name[7] = Result[7];
      Offset[7] = 0;
      Length[7] = 1281;
      Channel[8] = K1:VIS-BS_F1_DAMP_GAS_IN1;
      Name[8] = Result[8];
      Offset[8] = 0;
      Length[8] = 1281;
      Channel[9] = K1:VIS-BS_F0_DAMP_GAS_IN1;
      Name[9] = Result[9];
      Offset[9] = 0;
      Length[9] = 1281;
      Channel[10] = K1:VIS-BS_TM_OPLEV_LEN_DIAG;
      Name[10] = Result[10];
      Offset[10] = 0;
      Length[10] = 1281;
      Channel[11] = K1:VIS-BS_TM_OPLEV_PIT_DIAG;
      Name[11] = Result[11];
      Offset[11] = 0;
      Length[11] = 1281;
      Channel[12] = K1:VIS-BS_TM_OPLEV_YAW_DIAG;
      Name[12] = Result[12];
      Offset[12] = 0;
      Length[12] = 1281;</Param>
    <Param Name="Entry[2]" Type="string">CrossCorrelation[0]:
      ChannelA[0] = K1:VIS-BS_TM_LOCK_L_EXC;
      ChannelA[1] = K1:VIS-BS_IM_DAMP_L_IN1;
      ChannelA[2] = K1:VIS-BS_IM_DAMP_T_IN1;
      ChannelA[3] = K1:VIS-BS_IM_DAMP_V_IN1;
      ChannelA[4] = K1:VIS-BS_IM_DAMP_R_IN1;
      ChannelA[5] = K1:VIS-BS_IM_DAMP_P_IN1;
      ChannelA[6] = K1:VIS-BS_IM_DAMP_Y_IN1;
      ChannelA[7] = K1:VIS-BS_BF_DAMP_GAS_IN1;
      ChannelA[8] = K1:VIS-BS_F1_DAMP_GAS_IN1;
      ChannelA[9] = K1:VIS-BS_F0_DAMP_GAS_IN1;
      ChannelA[10] = K1:VIS-BS_TM_OPLEV_LEN_DIAG;
      ChannelA[11] = K1:VIS-BS_TM_OPLEV_PIT_DIAG;
      ChannelA[12] = K1:VIS-BS_TM_OPLEV_YAW_DIAG;
      ChannelB[0] = K1:VIS-BS_TM_LOCK_L_EXC;
      ChannelB[1] = K1:VIS-BS_IM_DAMP_L_IN1;
      ChannelB[2] = K1:VIS-BS_IM_DAMP_T_IN1;
      ChannelB[3] = K1:VIS-BS_IM_DAMP_V_IN1;
      ChannelB[4] = K1:VIS-BS_IM_DAMP_R_IN1;
      ChannelB[5] = K1:VIS-BS_IM_DAMP_P_IN1;
      ChannelB[6] = K1:VIS-BS_IM_DAMP_Y_IN1;
      ChannelB[7] = K1:VIS-BS_BF_DAMP_GAS_IN1;
      ChannelB[8] = K1:VIS-BS_F1_DAMP_GAS_IN1;
      ChannelB[9] = K1:VIS-BS_F0_DAMP_GAS_IN1;
      ChannelB[10] = K1:VIS-BS_TM_OPLEV_LEN_DIAG;
      ChannelB[11] = K1:VIS-BS_TM_OPLEV_PIT_DIAG;
      ChannelB[12] = K1:VIS-BS_TM_OPLEV_YAW_DIAG;
      Name[0][1] = Result[13];
      Offset[0][1] = 0;
      Length[0][1] = 1281;
      Name[0][2] = Result[13];
      Offset[0][2] = 1281;
      Length[0][2] = 1281;
      Name[0][3] = Result[13];
      Offset[0][3] = 2562;
      Length[0][3] = 1281;
      Name[0][4] = Result[13];
      Offset[0][4] = 3843;
      Length[0][4] = 1281;
      Name[0][5] = Result[13];
      Offset[0][5] = 5124;
      Length[0][5] = 1281;
      Name[0][6] = Result[13];
      Offset[0][6] = 6405;
      Length[0][6] = 1281;
      Name[0][7] = Result[13];
      Offset[0][7] = 7686;
      Length[0][7] = 1281;
      Name[0][8] = Result[13];
      Offset[0][8] = 8967;
      Length[0][8] = 1281;
      Name[0][9] = Result[13];
      Offset[0][9] = 10248;
      Length[0][9] = 1281;
      Name[0][10] = Result[13];
      Offset[0][10] = 11529;
      Length[0][10] = 1281;
      Name[0][11] = Result[13];
      Offset[0][11] = 12810;
      Length[0][11] = 1281;
      Name[0][12] = Result[13];
      Offset[0][12] = 14091;
      Length[0][12] = 1281;
      Name[1][0] = Result[14];
      Offset[1][0] = 0;
      Length[1][0] = 1281;
      Name[1][2] = Result[14];
      Offset[1][2] = 1281;
      Length[1][2] = 1281;
      Name[1][3] = Result[14];
      Offset[1][3] = 2562;
      Length[1][3] = 1281;
      Name[1][4] = Result[14];
      Offset[1][4] = 3843;
      Length[1][4] = 1281;
      Name[1][5] = Result[14];
      Offset[1][5] = 5124;
      Length[1][5] = 1281;
      Name[1][6] = Result[14];
      Offset[1][6] = 6405;
      Length[1][6] = 1281;
      Name[1][7] = Result[14];
      Offset[1][7] = 7686;
      Length[1][7] = 1281;
      Name[1][8] = Result[14];
      Offset[1][8] = 8967;
      Length[1][8] = 1281;
      Name[1][9] = Result[14];
      Offset[1][9] = 10248;
      Length[1][9] = 1281;
      Name[1][10] = Result[14];
      Offset[1][10] = 11529;
      Length[1][10] = 1281;
      Name[1][11] = Result[14];
      Offset[1][11] = 12810;
      Length[1][11] = 1281;
      Name[1][12] = Result[14];
      Offset[1][12] = 14091;
      Length[1][12] = 1281;
      Name[2][0] = Result[15];
      Offset[2][0] = 0;
      Length[2][0] = 1281;
      Name[2][1] = Result[15];
      Offset[2][1] = 1281;
      Length[2][1] = 1281;
      Name[2][3] = Result[15];
      Offset[2][3] = 2562;
      Length[2][3] = 1281;
      Name[2][4] = Result[15];
      Offset[2][4] = 3843;
      Length[2][4] = 1281;
      Name[2][5] = Result[15];
      Offset[2][5] = 5124;
      Length[2][5] = 1281;
      Name[2][6] = Result[15];
      Offset[2][6] = 6405;
      Length[2][6] = 1281;
      Name[2][7] = Result[15];
      Offset[2][7] = 7686;
      Length[2][7] = 1281;
      Name[2][8] = Result[15];
      Offset[2][8] = 8967;
      Length[2][8] = 1281;
      Name[2][9] = Result[15];
      Offset[2][9] = 10248;
      Length[2][9] = 1281;
      Name[2][10] = Result[15];
      Offset[2][10] = 11529;
      Length[2][10] = 1281;
      Name[2][11] = Result[15];
      Offset[2][11] = 12810;
      Length[2][11] = 1281;
      Name[2][12] = Result[15];
      Offset[2][12] = 14091;
      Length[2][12] = 1281;
      Name[3][0] = Result[16];
      Offset[3][0] = 0;
      Length[3][0] = 1281;
      Name[3][1] = Result[16];
      Offset[3][1] = 1281;
      Length[3][1] = 1281;
      Name[3][2] = Result[16];
      Offset[3][2] = 2562;
      Length[3][2] = 1281;
      Name[3][4] = Result[16];
      Offset[3][4] = 3843;
      Length[3][4] = 1281;
      Name[3][5] = Result[16];
      Offset[3][5] = 5124;
      Length[3][5] = 1281;
      Name[3][6] = Result[16];
      Offset[3][6] = 6405;
      Length[3][6] = 1281;
      Name[3][7] = Result[16];
      Offset[3][7] = 7686;
      Length[3][7] = 1281;
      Name[3][8] = Result[16];
      Offset[3][8] = 8967;
      Length[3][8] = 1281;
      Name[3][9] = Result[16];
      Offset[3][9] = 10248;
      Length[3][9] = 1281;
      Name[3][10] = Result[16];
      Offset[3][10] = 11529;
      Length[3][10] = 1281;
      Name[3][11] = Result[16];
      Offset[3][11] = 12810;
      Length[3][11] = 1281;
      Name[3][12] = Result[16];
      Offset[3][12] = 14091;
      Length[3][12] = 1281;
      Name[4][0] = Result[17];
      Offset[4][0] = 0;
      Length[4][0] = 1281;
      Name[4][1] = Result[17];
      Offset[4][1] = 1281;
      Length[4][1] = 1281;
      Name[4][2] = Result[17];
      Offset[4][2] = 2562;
      Length[4][2] = 1281;
      Name[4][3] = Result[17];
      Offset[4][3] = 3843;
      Length[4][3] = 1281;
      Name[4][5] = Result[17];
      Offset[4][5] = 5124;
      Length[4][5] = 1281;
      Name[4][6] = Result[17];
      Offset[4][6] = 6405;
      Length[4][6] = 1281;
      Name[4][7] = Result[17];
      Offset[4][7] = 7686;
      Length[4][7] = 1281;
      Name[4][8] = Result[17];
      Offset[4][8] = 8967;
      Length[4][8] = 1281;
      Name[4][9] = Result[17];
      Offset[4][9] = 10248;
      Length[4][9] = 1281;
      Name[4][10] = Result[17];
      Offset[4][10] = 11529;
      Length[4][10] = 1281;
      Name[4][11] = Result[17];
      Offset[4][11] = 12810;
      Length[4][11] = 1281;
      Name[4][12] = Result[17];
      Offset[4][12] = 14091;
      Length[4][12] = 1281;
      Name[5][0] = Result[18];
      Offset[5][0] = 0;
      Length[5][0] = 1281;
      Name[5][1] = Result[18];
      Offset[5][1] = 1281;
      Length[5][1] = 1281;
      Name[5][2] = Result[18];
      Offset[5][2] = 2562;
      Length[5][2] = 1281;
      Name[5][3] = Result[18];
      Offset[5][3] = 3843;
      Length[5][3] = 1281;
      Name[5][4] = Result[18];
      Offset[5][4] = 5124;
      Length[5][4] = 1281;
      Name[5][6] = Result[18];
      Offset[5][6] = 6405;
      Length[5][6] = 1281;
      Name[5][7] = Result[18];
      Offset[5][7] = 7686;
      Length[5][7] = 1281;
      Name[5][8] = Result[18];
      Offset[5][8] = 8967;
      Length[5][8] = 1281;
      Name[5][9] = Result[18];
      Offset[5][9] = 10248;
      Length[5][9] = 1281;
      Name[5][10] = Result[18];
      Offset[5][10] = 11529;
      Length[5][10] = 1281;
      Name[5][11] = Result[18];
      Offset[5][11] = 12810;
      Length[5][11] = 1281;
      Name[5][12] = Result[18];
      Offset[5][12] = 14091;
      Length[5][12] = 1281;
      Name[6][0] = Result[19];
      Offset[6][0] = 0;
      Length[6][0] = 1281;
      Name[6][1] = Result[19];
      Offset[6][1] = 1281;
      Length[6][1] = 1281;
      Name[6][2] = Result[19];
      Offset[6][2] = 2562;
      Length[6][2] = 1281;
      Name[6][3] = Result[19];
      Offset[6][3] = 3843;
      Length[6][3] = 1281;
      Name[6][4] = Result[19];
      Offset[6][4] = 5124;
      Length[6][4] = 1281;
      Name[6][5] = Result[19];
      Offset[6][5] = 6405;
      Length[6][5] = 1281;
      Name[6][7] = Result[19];
      Offset[6][7] = 7686;
      Length[6][7] = 1281;
      Name[6][8] = Result[19];
      Offset[6][8] = 8967;
      Length[6][8] = 1281;
      Name[6][9] = Result[19];
      Offset[6][9] = 10248;
      Length[6][9] = 1281;
      Name[6][10] = Result[19];
      Offset[6][10] = 11529;
      Length[6][10] = 1281;
      Name[6][11] = Result[19];
      Offset[6][11] = 12810;
      Length[6][11] = 1281;
      Name[6][12] = Result[19];
      Offset[6][12] = 14091;
      Length[6][12] = 1281;
      Name[7][0] = Result[20];
      Offset[7][0] = 0;
      Length[7][0] = 1281;
      Name[7][1] = Result[20];
      Offset[7][1] = 1281;
      Length[7][1] = 1281;
      Name[7][2] = Result[20];
      Offset[7][2] = 2562;
      Length[7][2] = 1281;
      Name[7][3] = Result[20];
      Offset[7][3] = 3843;
      Length[7][3] = 1281;
      Name[7][4] = Result[20];
      Offset[7][4] = 5124;
      Length[7][4] = 1281;
      Name[7][5] = Result[20];
      Offset[7][5] = 6405;
      Length[7][5] = 1281;
      Name[7][6] = Result[20];
      Offset[7][6] = 7686;
      Length[7][6] = 1281;
      Name[7][8] = Result[20];
      Offset[7][8] = 8967;
      Length[7][8] = 1281;
      Name[7][9] = Result[20];
      Offset[7][9] = 10248;
      Length[7][9] = 1281;
      Name[7][10] = Result[20];
      Offset[7][10] = 11529;
      Length[7][10] = 1281;
      Name[7][11] = Result[20];
      Offset[7][11] = 12810;
      Length[7][11] = 1281;
      Name[7][12] = Result[20];
      Offset[7][12] = 14091;
      Length[7][12] = 1281;
      Name[8][0] = Result[21];
      Offset[8][0] = 0;
      Length[8][0] = 1281;
      Name[8][1] = Result[21];
      Offset[8][1] = 1281;
      Length[8][1] = 1281;
      Name[8][2] = Result[21];
      Offset[8][2] = 2562;
      Length[8][2] = 1281;
      Name[8][3] = Result[21];
      Offset[8][3] = 3843;
      Length[8][3] = 1281;
      Name[8][4] = Result[21];
      Offset[8][4] = 5124;
      Length[8][4] = 1281;
      Name[8][5] = Result[21];
      Offset[8][5] = 6405;
      Length[8][5] = 1281;
      Name[8][6] = Result[21];
      Offset[8][6] = 7686;
      Length[8][6] = 1281;
      Name[8][7] = Result[21];
      Offset[8][7] = 8967;
      Length[8][7] = 1281;
      Name[8][9] = Result[21];
      Offset[8][9] = 10248;
      Length[8][9] = 1281;
      Name[8][10] = Result[21];
      Offset[8][10] = 11529;
      Length[8][10] = 1281;
      Name[8][11] = Result[21];
      Offset[8][11] = 12810;
      Length[8][11] = 1281;
      Name[8][12] = Result[21];
      Offset[8][12] = 14091;
      Length[8][12] = 1281;
      Name[9][0] = Result[22];
      Offset[9][0] = 0;
      Length[9][0] = 1281;
      Name[9][1] = Result[22];
      Offset[9][1] = 1281;
      Length[9][1] = 1281;
      Name[9][2] = Result[22];
      Offset[9][2] = 2562;
      Length[9][2] = 1281;
      Name[9][3] = Result[22];
      Offset[9][3] = 3843;
      Length[9][3] = 1281;
      Name[9][4] = Result[22];
      Offset[9][4] = 5124;
      Length[9][4] = 1281;
      Name[9][5] = Result[22];
      Offset[9][5] = 6405;
      Length[9][5] = 1281;
      Name[9][6] = Result[22];
      Offset[9][6] = 7686;
      Length[9][6] = 1281;
      Name[9][7] = Result[22];
      Offset[9][7] = 8967;
      Length[9][7] = 1281;
      Name[9][8] = Result[22];
      Offset[9][8] = 10248;
      Length[9][8] = 1281;
      Name[9][10] = Result[22];
      Offset[9][10] = 11529;
      Length[9][10] = 1281;
      Name[9][11] = Result[22];
      Offset[9][11] = 12810;
      Length[9][11] = 1281;
      Name[9][12] = Result[22];
      Offset[9][12] = 14091;
      Length[9][12] = 1281;
      Name[10][0] = Result[23];
      Offset[10][0] = 0;
      Length[10][0] = 1281;
      Name[10][1] = Result[23];
      Offset[10][1] = 1281;
      Length[10][1] = 1281;
      Name[10][2] = Result[23];
      Offset[10][2] = 2562;
      Length[10][2] = 1281;
      Name[10][3] = Result[23];
      Offset[10][3] = 3843;
      Length[10][3] = 1281;
      Name[10][4] = Result[23];
      Offset[10][4] = 5124;
      Length[10][4] = 1281;
      Name[10][5] = Result[23];
      Offset[10][5] = 6405;
      Length[10][5] = 1281;
      Name[10][6] = Result[23];
      Offset[10][6] = 7686;
      Length[10][6] = 1281;
      Name[10][7] = Result[23];
      Offset[10][7] = 8967;
      Length[10][7] = 1281;
      Name[10][8] = Result[23];
      Offset[10][8] = 10248;
      Length[10][8] = 1281;
      Name[10][9] = Result[23];
      Offset[10][9] = 11529;
      Length[10][9] = 1281;
      Name[10][11] = Result[23];
      Offset[10][11] = 12810;
      Length[10][11] = 1281;
      Name[10][12] = Result[23];
      Offset[10][12] = 14091;
      Length[10][12] = 1281;
      Name[11][0] = Result[24];
      Offset[11][0] = 0;
      Length[11][0] = 1281;
      Name[11][1] = Result[24];
      Offset[11][1] = 1281;
      Length[11][1] = 1281;
      Name[11][2] = Result[24];
      Offset[11][2] = 2562;
      Length[11][2] = 1281;
      Name[11][3] = Result[24];
      Offset[11][3] = 3843;
      Length[11][3] = 1281;
      Name[11][4] = Result[24];
      Offset[11][4] = 5124;
      Length[11][4] = 1281;
      Name[11][5] = Result[24];
      Offset[11][5] = 6405;
      Length[11][5] = 1281;
      Name[11][6] = Result[24];
      Offset[11][6] = 7686;
      Length[11][6] = 1281;
      Name[11][7] = Result[24];
      Offset[11][7] = 8967;
      Length[11][7] = 1281;
      Name[11][8] = Result[24];
      Offset[11][8] = 10248;
      Length[11][8] = 1281;
      Name[11][9] = Result[24];
      Offset[11][9] = 11529;
      Length[11][9] = 1281;
      Name[11][10] = Result[24];
      Offset[11][10] = 12810;
      Length[11][10] = 1281;
      Name[11][12] = Result[24];
      Offset[11][12] = 14091;
      Length[11][12] = 1281;
      Name[12][0] = Result[25];
      Offset[12][0] = 0;
      Length[12][0] = 1281;
      Name[12][1] = Result[25];
      Offset[12][1] = 1281;
      Length[12][1] = 1281;
      Name[12][2] = Result[25];
      Offset[12][2] = 2562;
      Length[12][2] = 1281;
      Name[12][3] = Result[25];
      Offset[12][3] = 3843;
      Length[12][3] = 1281;
      Name[12][4] = Result[25];
      Offset[12][4] = 5124;
      Length[12][4] = 1281;
      Name[12][5] = Result[25];
      Offset[12][5] = 6405;
      Length[12][5] = 1281;
      Name[12][6] = Result[25];
      Offset[12][6] = 7686;
      Length[12][6] = 1281;
      Name[12][7] = Result[25];
      Offset[12][7] = 8967;
      Length[12][7] = 1281;
      Name[12][8] = Result[25];
      Offset[12][8] = 10248;
      Length[12][8] = 1281;
      Name[12][9] = Result[25];
      Offset[12][9] = 11529;
      Length[12][9] = 1281;
      Name[12][10] = Result[25];
      Offset[12][10] = 12810;
      Length[12][10] = 1281;
      Name[12][11] = Result[25];
      Offset[12][11] = 14091;
      Length[12][11] = 1281;</Param>
    <Param Name="Entry[3]" Type="string">Coherence[0]:
      ChannelA[0] = K1:VIS-BS_TM_LOCK_L_EXC;
      ChannelA[1] = K1:VIS-BS_IM_DAMP_L_IN1;
      ChannelA[2] = K1:VIS-BS_IM_DAMP_T_IN1;
      ChannelA[3] = K1:VIS-BS_IM_DAMP_V_IN1;
      ChannelA[4] = K1:VIS-BS_IM_DAMP_R_IN1;
      ChannelA[5] = K1:VIS-BS_IM_DAMP_P_IN1;
      ChannelA[6] = K1:VIS-BS_IM_DAMP_Y_IN1;
      ChannelA[7] = K1:VIS-BS_BF_DAMP_GAS_IN1;
      ChannelA[8] = K1:VIS-BS_F1_DAMP_GAS_IN1;
      ChannelA[9] = K1:VIS-BS_F0_DAMP_GAS_IN1;
      ChannelA[10] = K1:VIS-BS_TM_OPLEV_LEN_DIAG;
      ChannelA[11] = K1:VIS-BS_TM_OPLEV_PIT_DIAG;
      ChannelA[12] = K1:VIS-BS_TM_OPLEV_YAW_DIAG;
      ChannelB[0] = K1:VIS-BS_TM_LOCK_L_EXC;
      ChannelB[1] = K1:VIS-BS_IM_DAMP_L_IN1;
      ChannelB[2] = K1:VIS-BS_IM_DAMP_T_IN1;
      ChannelB[3] = K1:VIS-BS_IM_DAMP_V_IN1;
      ChannelB[4] = K1:VIS-BS_IM_DAMP_R_IN1;
      ChannelB[5] = K1:VIS-BS_IM_DAMP_P_IN1;
      ChannelB[6] = K1:VIS-BS_IM_DAMP_Y_IN1;
      ChannelB[7] = K1:VIS-BS_BF_DAMP_GAS_IN1;
      ChannelB[8] = K1:VIS-BS_F1_DAMP_GAS_IN1;
      ChannelB[9] = K1:VIS-BS_F0_DAMP_GAS_IN1;
      ChannelB[10] = K1:VIS-BS_TM_OPLEV_LEN_DIAG;
      ChannelB[11] = K1:VIS-BS_TM_OPLEV_PIT_DIAG;
      ChannelB[12] = K1:VIS-BS_TM_OPLEV_YAW_DIAG;
      Name[0][1] = Result[26];
      Offset[0][1] = 0;
      Length[0][1] = 1281;
      Name[0][2] = Result[26];
      Offset[0][2] = 1281;
      Length[0][2] = 1281;
      Name[0][3] = Result[26];
      Offset[0][3] = 2562;
      Length[0][3] = 1281;
      Name[0][4] = Result[26];
      Offset[0][4] = 3843;
      Length[0][4] = 1281;
      Name[0][5] = Result[26];
      Offset[0][5] = 5124;
      Length[0][5] = 1281;
      Name[0][6] = Result[26];
      Offset[0][6] = 6405;
      Length[0][6] = 1281;
      Name[0][7] = Result[26];
      Offset[0][7] = 7686;
      Length[0][7] = 1281;
      Name[0][8] = Result[26];
      Offset[0][8] = 8967;
      Length[0][8] = 1281;
      Name[0][9] = Result[26];
      Offset[0][9] = 10248;
      Length[0][9] = 1281;
      Name[0][10] = Result[26];
      Offset[0][10] = 11529;
      Length[0][10] = 1281;
      Name[0][11] = Result[26];
      Offset[0][11] = 12810;
      Length[0][11] = 1281;
      Name[0][12] = Result[26];
      Offset[0][12] = 14091;
      Length[0][12] = 1281;
      Name[1][0] = Result[27];
      Offset[1][0] = 0;
      Length[1][0] = 1281;
      Name[1][2] = Result[27];
      Offset[1][2] = 1281;
      Length[1][2] = 1281;
      Name[1][3] = Result[27];
      Offset[1][3] = 2562;
      Length[1][3] = 1281;
      Name[1][4] = Result[27];
      Offset[1][4] = 3843;
      Length[1][4] = 1281;
      Name[1][5] = Result[27];
      Offset[1][5] = 5124;
      Length[1][5] = 1281;
      Name[1][6] = Result[27];
      Offset[1][6] = 6405;
      Length[1][6] = 1281;
      Name[1][7] = Result[27];
      Offset[1][7] = 7686;
      Length[1][7] = 1281;
      Name[1][8] = Result[27];
      Offset[1][8] = 8967;
      Length[1][8] = 1281;
      Name[1][9] = Result[27];
      Offset[1][9] = 10248;
      Length[1][9] = 1281;
      Name[1][10] = Result[27];
      Offset[1][10] = 11529;
      Length[1][10] = 1281;
      Name[1][11] = Result[27];
      Offset[1][11] = 12810;
      Length[1][11] = 1281;
      Name[1][12] = Result[27];
      Offset[1][12] = 14091;
      Length[1][12] = 1281;
      Name[2][0] = Result[28];
      Offset[2][0] = 0;
      Length[2][0] = 1281;
      Name[2][1] = Result[28];
      Offset[2][1] = 1281;
      Length[2][1] = 1281;
      Name[2][3] = Result[28];
      Offset[2][3] = 2562;
      Length[2][3] = 1281;
      Name[2][4] = Result[28];
      Offset[2][4] = 3843;
      Length[2][4] = 1281;
      Name[2][5] = Result[28];
      Offset[2][5] = 5124;
      Length[2][5] = 1281;
      Name[2][6] = Result[28];
      Offset[2][6] = 6405;
      Length[2][6] = 1281;
      Name[2][7] = Result[28];
      Offset[2][7] = 7686;
      Length[2][7] = 1281;
      Name[2][8] = Result[28];
      Offset[2][8] = 8967;
      Length[2][8] = 1281;
      Name[2][9] = Result[28];
      Offset[2][9] = 10248;
      Length[2][9] = 1281;
      Name[2][10] = Result[28];
      Offset[2][10] = 11529;
      Length[2][10] = 1281;
      Name[2][11] = Result[28];
      Offset[2][11] = 12810;
      Length[2][11] = 1281;
      Name[2][12] = Result[28];
      Offset[2][12] = 14091;
      Length[2][12] = 1281;
      Name[3][0] = Result[29];
      Offset[3][0] = 0;
      Length[3][0] = 1281;
      Name[3][1] = Result[29];
      Offset[3][1] = 1281;
      Length[3][1] = 1281;
      Name[3][2] = Result[29];
      Offset[3][2] = 2562;
      Length[3][2] = 1281;
      Name[3][4] = Result[29];
      Offset[3][4] = 3843;
      Length[3][4] = 1281;
      Name[3][5] = Result[29];
      Offset[3][5] = 5124;
      Length[3][5] = 1281;
      Name[3][6] = Result[29];
      Offset[3][6] = 6405;
      Length[3][6] = 1281;
      Name[3][7] = Result[29];
      Offset[3][7] = 7686;
      Length[3][7] = 1281;
      Name[3][8] = Result[29];
      Offset[3][8] = 8967;
      Length[3][8] = 1281;
      Name[3][9] = Result[29];
      Offset[3][9] = 10248;
      Length[3][9] = 1281;
      Name[3][10] = Result[29];
      Offset[3][10] = 11529;
      Length[3][10] = 1281;
      Name[3][11] = Result[29];
      Offset[3][11] = 12810;
      Length[3][11] = 1281;
      Name[3][12] = Result[29];
      Offset[3][12] = 14091;
      Length[3][12] = 1281;
      Name[4][0] = Result[30];
      Offset[4][0] = 0;
      Length[4][0] = 1281;
      Name[4][1] = Result[30];
      Offset[4][1] = 1281;
      Length[4][1] = 1281;
      Name[4][2] = Result[30];
      Offset[4][2] = 2562;
      Length[4][2] = 1281;
      Name[4][3] = Result[30];
      Offset[4][3] = 3843;
      Length[4][3] = 1281;
      Name[4][5] = Result[30];
      Offset[4][5] = 5124;
      Length[4][5] = 1281;
      Name[4][6] = Result[30];
      Offset[4][6] = 6405;
      Length[4][6] = 1281;
      Name[4][7] = Result[30];
      Offset[4][7] = 7686;
      Length[4][7] = 1281;
      Name[4][8] = Result[30];
      Offset[4][8] = 8967;
      Length[4][8] = 1281;
      Name[4][9] = Result[30];
      Offset[4][9] = 10248;
      Length[4][9] = 1281;
      Name[4][10] = Result[30];
      Offset[4][10] = 11529;
      Length[4][10] = 1281;
      Name[4][11] = Result[30];
      Offset[4][11] = 12810;
      Length[4][11] = 1281;
      Name[4][12] = Result[30];
      Offset[4][12] = 14091;
      Length[4][12] = 1281;
      Name[5][0] = Result[31];
      Offset[5][0] = 0;
      Length[5][0] = 1281;
      Name[5][1] = Result[31];
      Offset[5][1] = 1281;
      Length[5][1] = 1281;
      Name[5][2] = Result[31];
      Offset[5][2] = 2562;
      Length[5][2] = 1281;
      Name[5][3] = Result[31];
      Offset[5][3] = 3843;
      Length[5][3] = 1281;
      Name[5][4] = Result[31];
      Offset[5][4] = 5124;
      Length[5][4] = 1281;
      Name[5][6] = Result[31];
      Offset[5][6] = 6405;
      Length[5][6] = 1281;
      Name[5][7] = Result[31];
      Offset[5][7] = 7686;
      Length[5][7] = 1281;
      Name[5][8] = Result[31];
      Offset[5][8] = 8967;
      Length[5][8] = 1281;
      Name[5][9] = Result[31];
      Offset[5][9] = 10248;
      Length[5][9] = 1281;
      Name[5][10] = Result[31];
      Offset[5][10] = 11529;
      Length[5][10] = 1281;
      Name[5][11] = Result[31];
      Offset[5][11] = 12810;
      Length[5][11] = 1281;
      Name[5][12] = Result[31];
      Offset[5][12] = 14091;
      Length[5][12] = 1281;
      Name[6][0] = Result[32];
      Offset[6][0] = 0;
      Length[6][0] = 1281;
      Name[6][1] = Result[32];
      Offset[6][1] = 1281;
      Length[6][1] = 1281;
      Name[6][2] = Result[32];
      Offset[6][2] = 2562;
      Length[6][2] = 1281;
      Name[6][3] = Result[32];
      Offset[6][3] = 3843;
      Length[6][3] = 1281;
      Name[6][4] = Result[32];
      Offset[6][4] = 5124;
      Length[6][4] = 1281;
      Name[6][5] = Result[32];
      Offset[6][5] = 6405;
      Length[6][5] = 1281;
      Name[6][7] = Result[32];
      Offset[6][7] = 7686;
      Length[6][7] = 1281;
      Name[6][8] = Result[32];
      Offset[6][8] = 8967;
      Length[6][8] = 1281;
      Name[6][9] = Result[32];
      Offset[6][9] = 10248;
      Length[6][9] = 1281;
      Name[6][10] = Result[32];
      Offset[6][10] = 11529;
      Length[6][10] = 1281;
      Name[6][11] = Result[32];
      Offset[6][11] = 12810;
      Length[6][11] = 1281;
      Name[6][12] = Result[32];
      Offset[6][12] = 14091;
      Length[6][12] = 1281;
      Name[7][0] = Result[33];
      Offset[7][0] = 0;
      Length[7][0] = 1281;
      Name[7][1] = Result[33];
      Offset[7][1] = 1281;
      Length[7][1] = 1281;
      Name[7][2] = Result[33];
      Offset[7][2] = 2562;
      Length[7][2] = 1281;
      Name[7][3] = Result[33];
      Offset[7][3] = 3843;
      Length[7][3] = 1281;
      Name[7][4] = Result[33];
      Offset[7][4] = 5124;
      Length[7][4] = 1281;
      Name[7][5] = Result[33];
      Offset[7][5] = 6405;
      Length[7][5] = 1281;
      Name[7][6] = Result[33];
      Offset[7][6] = 7686;
      Length[7][6] = 1281;
      Name[7][8] = Result[33];
      Offset[7][8] = 8967;
      Length[7][8] = 1281;
      Name[7][9] = Result[33];
      Offset[7][9] = 10248;
      Length[7][9] = 1281;
      Name[7][10] = Result[33];
      Offset[7][10] = 11529;
      Length[7][10] = 1281;
      Name[7][11] = Result[33];
      Offset[7][11] = 12810;
      Length[7][11] = 1281;
      Name[7][12] = Result[33];
      Offset[7][12] = 14091;
      Length[7][12] = 1281;
      Name[8][0] = Result[34];
      Offset[8][0] = 0;
      Length[8][0] = 1281;
      Name[8][1] = Result[34];
      Offset[8][1] = 1281;
      Length[8][1] = 1281;
      Name[8][2] = Result[34];
      Offset[8][2] = 2562;
      Length[8][2] = 1281;
      Name[8][3] = Result[34];
      Offset[8][3] = 3843;
      Length[8][3] = 1281;
      Name[8][4] = Result[34];
      Offset[8][4] = 5124;
      Length[8][4] = 1281;
      Name[8][5] = Result[34];
      Offset[8][5] = 6405;
      Length[8][5] = 1281;
      Name[8][6] = Result[34];
      Offset[8][6] = 7686;
      Length[8][6] = 1281;
      Name[8][7] = Result[34];
      Offset[8][7] = 8967;
      Length[8][7] = 1281;
      Name[8][9] = Result[34];
      Offset[8][9] = 10248;
      Length[8][9] = 1281;
      Name[8][10] = Result[34];
      Offset[8][10] = 11529;
      Length[8][10] = 1281;
      Name[8][11] = Result[34];
      Offset[8][11] = 12810;
      Length[8][11] = 1281;
      Name[8][12] = Result[34];
      Offset[8][12] = 14091;
      Length[8][12] = 1281;
      Name[9][0] = Result[35];
      Offset[9][0] = 0;
      Length[9][0] = 1281;
      Name[9][1] = Result[35];
      Offset[9][1] = 1281;
      Length[9][1] = 1281;
      Name[9][2] = Result[35];
      Offset[9][2] = 2562;
      Length[9][2] = 1281;
      Name[9][3] = Result[35];
      Offset[9][3] = 3843;
      Length[9][3] = 1281;
      Name[9][4] = Result[35];
      Offset[9][4] = 5124;
      Length[9][4] = 1281;
      Name[9][5] = Result[35];
      Offset[9][5] = 6405;
      Length[9][5] = 1281;
      Name[9][6] = Result[35];
      Offset[9][6] = 7686;
      Length[9][6] = 1281;
      Name[9][7] = Result[35];
      Offset[9][7] = 8967;
      Length[9][7] = 1281;
      Name[9][8] = Result[35];
      Offset[9][8] = 10248;
      Length[9][8] = 1281;
      Name[9][10] = Result[35];
      Offset[9][10] = 11529;
      Length[9][10] = 1281;
      Name[9][11] = Result[35];
      Offset[9][11] = 12810;
      Length[9][11] = 1281;
      Name[9][12] = Result[35];
      Offset[9][12] = 14091;
      Length[9][12] = 1281;
      Name[10][0] = Result[36];
      Offset[10][0] = 0;
      Length[10][0] = 1281;
      Name[10][1] = Result[36];
      Offset[10][1] = 1281;
      Length[10][1] = 1281;
      Name[10][2] = Result[36];
      Offset[10][2] = 2562;
      Length[10][2] = 1281;
      Name[10][3] = Result[36];
      Offset[10][3] = 3843;
      Length[10][3] = 1281;
      Name[10][4] = Result[36];
      Offset[10][4] = 5124;
      Length[10][4] = 1281;
      Name[10][5] = Result[36];
      Offset[10][5] = 6405;
      Length[10][5] = 1281;
      Name[10][6] = Result[36];
      Offset[10][6] = 7686;
      Length[10][6] = 1281;
      Name[10][7] = Result[36];
      Offset[10][7] = 8967;
      Length[10][7] = 1281;
      Name[10][8] = Result[36];
      Offset[10][8] = 10248;
      Length[10][8] = 1281;
      Name[10][9] = Result[36];
      Offset[10][9] = 11529;
      Length[10][9] = 1281;
      Name[10][11] = Result[36];
      Offset[10][11] = 12810;
      Length[10][11] = 1281;
      Name[10][12] = Result[36];
      Offset[10][12] = 14091;
      Length[10][12] = 1281;
      Name[11][0] = Result[37];
      Offset[11][0] = 0;
      Length[11][0] = 1281;
      Name[11][1] = Result[37];
      Offset[11][1] = 1281;
      Length[11][1] = 1281;
      Name[11][2] = Result[37];
      Offset[11][2] = 2562;
      Length[11][2] = 1281;
      Name[11][3] = Result[37];
      Offset[11][3] = 3843;
      Length[11][3] = 1281;
      Name[11][4] = Result[37];
      Offset[11][4] = 5124;
      Length[11][4] = 1281;
      Name[11][5] = Result[37];
      Offset[11][5] = 6405;
      Length[11][5] = 1281;
      Name[11][6] = Result[37];
      Offset[11][6] = 7686;
      Length[11][6] = 1281;
      Name[11][7] = Result[37];
      Offset[11][7] = 8967;
      Length[11][7] = 1281;
      Name[11][8] = Result[37];
      Offset[11][8] = 10248;
      Length[11][8] = 1281;
      Name[11][9] = Result[37];
      Offset[11][9] = 11529;
      Length[11][9] = 1281;
      Name[11][10] = Result[37];
      Offset[11][10] = 12810;
      Length[11][10] = 1281;
      Name[11][12] = Result[37];
      Offset[11][12] = 14091;
      Length[11][12] = 1281;
      Name[12][0] = Result[38];
      Offset[12][0] = 0;
      Length[12][0] = 1281;
      Name[12][1] = Result[38];
      Offset[12][1] = 1281;
      Length[12][1] = 1281;
      Name[12][2] = Result[38];
      Offset[12][2] = 2562;
      Length[12][2] = 1281;
      Name[12][3] = Result[38];
      Offset[12][3] = 3843;
      Length[12][3] = 1281;
      Name[12][4] = Result[38];
      Offset[12][4] = 5124;
      Length[12][4] = 1281;
      Name[12][5] = Result[38];
      Offset[12][5] = 6405;
      Length[12][5] = 1281;
      Name[12][6] = Result[38];
      Offset[12][6] = 7686;
      Length[12][6] = 1281;
      Name[12][7] = Result[38];
      Offset[12][7] = 8967;
      Length[12][7] = 1281;
      Name[12][8] = Result[38];
      Offset[12][8] = 10248;
      Length[12][8] = 1281;
      Name[12][9] = Result[38];
      Offset[12][9] = 11529;
      Length[12][9] = 1281;
      Name[12][10] = Result[38];
      Offset[12][10] = 12810;
      Length[12][10] = 1281;
      Name[12][11] = Result[38];
      Offset[12][11] = 14091;
      Length[12][11] = 1281;</Param>
  </LIGO_LW>
  <LIGO_LW Name="Result[0]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
jX1kQ0v+sUOaVhxEf51ARIHqC0TXms9DuAfpQxMx30MmYu1DqrvTQ9kuzkPsZtVD
SqQWRM8ZIUSeEvlDQBAxRDCOH0S7wrZD7vTbQwPC6UN6G+pDQJm/Q5oK0kMEERVE
o44jRMGsE0S1l/lDSCcKRLSH4UNfqvtDUUEYRJKg/UN3f/FDvgFGRLQIMURiIhNE
KfUJROmsAUShwhhEoYoPRHW1EkToUCNEsa0xROOrLkS7jg1EuisCRF/L/kNwmdpD
T9S6Q9L4+EMLXwtEZXYoRGZCFkT5bQtEfvLpQw7NzkOvTNNDHJq+Q5ooxkNI27FD
Wgv/Q+WMCkT8MPJDiMIERGKNFURMck9E3MBXRDTfI0Ql1CBEdW8RRLtjAEQJ9PBD
mnkyROe5L0R36gxEvs8bRGZlJ0RsEgBENdzEQ706BESfyg9EFH8oRB3IJ0S0O/tD
XFICRFycqkPnebZDcgDLQ/WI/kMZSexDJ+ivQ9qHBkSN7fFDEzK+Q3OitUMmT9VD
NYjIQyGjp0O3mZBDgI4YRG3DOkSmaTlEh2AtRGc16UNKPCNE0KrwQ6zwmUNJm/xD
vKQJRDAu8kN6cRlELmYyRL7jEUTAFPZDC7jqQ9VzHkQbyFVEn5g5RIkdBES34ztE
1PYcRBb1A0R8evhDqVrvQ9Wf6kPU9B9E3ODuQ15v4EPa0RNEv2HiQ/8oyUOhFvVD
pRTfQ6556UNq+BFEpVoLRB14/UOlFxVE9uEqRKQo2EMXWvNDehQhREzXFESsgQBE
FHoURAnbE0RufENEY1YsRA/h9UPCbAtE/PAsRHGwIUQCWy9EnmUnRAHXKETm7kVE
ysgiRCZbDkS0QmpEiwxFREGeBEQ2FzBEpgvoQztVIURJuDNEplXxQ6vTzEPxT5xD
fyjtQz7N9EPvveJDDjXSQ8KV1UPWWdBDN9sKRHD96kMP9Q9EbSUFRHSe0kMvC/BD
u4kdRNMPKkQ07xVExz0mRJC6DkQ2PPBD+mEyREyrPUSUTg5E5B30QyrW10Pl0LFD
YR4jRCf1DUSCZ9tDZonRQ89gCETRZy5E6D4vRMNdBUSrFdRDcHKwQ5Ux7kOkUgJE
K8QQRIFSUUQEwhdEzFLoQ3CXD0QAWhdEQJcBRKNr1kOitDhE0J3RQ31g9EO3wixE
yDI0RHeVRkTRhSlEfAMARLUTGUTDCARE0HH1Q139x0Ma9s5DZUTUQ2IOxENPO+lD
8ODMQ1GlAUT1I/VDBasPRL9wwEMkaP5DEtw8RKGAUETUcQREJinCQ0k93kOYh9VD
0V8LRCuEDERlkD1E8zclRMkPIESP4RBEGT4tRBeqGkRLq/pD4DruQx2gmUNB0tRD
Q6itQ7Gb70Oax8BDrzPEQ5Yu80P9yyBEtZHhQ7OOfkNC79xDSLw7RBEBJER/SBhE
urBURIcdM0R01AVE6Hj9Q/f0DkTudSBEPqkdRNA1I0SiNgBEKkoQRMGMz0MiIhhE
qdAnRMa6BUS3TIVDrLElRLH0GETn5hZEluMeRFzfQkSBeUBEAN0rRLYSDkQ/dA1E
IT1QRNB5GESGpfFD6IYBRHD6F0RwoiZE1PIYRKPDpkOlr/BDZw0cRGUBIERWgAZE
d0WFQ7qlAUQi6hFEMUfkQ8A7AETDBdlDREWRQzrhE0R9KC9EOiYSRCBR+UMd2CxE
9rcaRPJG4UNAvAtE97z9QwAWBURyhAZEAMXxQ4RjAkRkHhBECZMBRPF8AUT4HeRD
xsAuRM26F0Q3wexDFmIfRCiAH0QzRCJEDij5Q6hnrEMbSslDzpAXROCuA0RZIOBD
nGM6RPnrA0RuceFDpNsERBnwAkToOQhEzfu4QwgAo0NTLAVEKCzLQ0T5N0RdaitE
mVsTRMpPrkP6u/VDEoAfRPCLZ0S5ZGFEgmUcRAR94kMJ1wNEo8UcRMT5KkTbNAhE
/MYKRCGuJ0RG6TlE5q49RIhMJUTsmRdEKssRRIQgK0RujkVEDo0cRMKa9kOan+1D
sdThQzlCxkN3+QZEG6QCRGFUBUQ7WiZE8WEKRHjVmkNKnNpD7OHCQ/6i4UOKjTBE
QmwIRKrbw0Mo1LNDJe6nQ+E5kUPcsnhDSqzSQ3wgGkRtQONDf1nRQxpL80MgxvVD
rBTTQ8SJEET27xNEITYVRHy9G0R3z8lDREyqQyoW2kNipRhE5T8lRFA8IkSD7blD
sNDcQ9soskMxjKdD984DRGgZDUQySyREKN0jRNW8EUR0kMBDk1a5Q2gK30MrsQ5E
tnmtQ4iCukN8QhFEhgQwRISbAESSXfVDr9YGREXf7UOA4PVDTi4XRAy78kONwNRD
jIjeQ9rzEERoWzpEOR37Q4Qa10PQW/NDKZstRBtXHUQqvABEYd/uQzD1H0QpwQhE
jtnrQzcHIURE4DZEcWgxRIEe/0MgsHpDjeT3Q0s0GUTW4QFEJzPzQ3gb5UPk5OFD
Xmb4Q8r89UPjLQVEnYXwQ+8V2ENsiuRDgnnbQwelr0NS4/pDbrE4RAp7K0S24ARE
3jMzRGKeKESuRwdEsK29Q65P5UPRiexDIMjsQyUVBESGwDBE6HgRRLPqHURGEBJE
a7nOQw3IIUROt0REjzZXRDWmHET/pQJEB9UjRPK9HEQmrMBDnZrnQ4wjCETaU/RD
x5kjREBUN0Q06DFECWMmRBn9NkTNRB1EVE/2QzFg2kPIrOZDQAbuQ0eiGERgLjNE
qaYcRFMnDETZvwtEnsAIRFW05EM8r+xDPQ/0Q37K/EPZJgNEeQooREF3C0QZRSJE
DXxERHmtKkREoydED78JRML8JETRphZEHboMRIkEA0TI3MdD8kr2Q+mrB0R5+Q9E
Y8gLRJoOAUSKUwpEDNkTRLbNFUTLOANEPUcBRClBK0Rp0ShEAm4EREEWukMKc95D
wXEHRNxJaUSZMglEO3+0Q7790EOtKtdDX25GRELuWUTUkD5EbM85RLbQ6UMVJtFD
3DQcRH5uD0SWx7tDUbmjQ6c7tkMa3fVD1kkGRLYpL0SdBihE9/zzQ152BETA3wRE
hMbQQ/UtwkOUzglEa1ADRDIctENO09tD3EsZRBaaMUQaJhtECt06RAj4GUR/Dy1E
CiZaRJioKkQ71ThE2mscRN4o90MBzv5DeZ8QRFcGG0RiOIdDCe+0Q3GjrUMSYL9D
Qbz6Q95wGUTAtr1DqpGQQ4uYDESueExEIoFCRCFuD0Qz6DREow0LRJjaqUPRFttD
AibgQ25kLETs9FtE6vZRRI6pPUQMaTlE5hg9RL/aKEQ3rf1DyDOMQ7NQvkNNn8VD
5dvQQ2CizkM1UvJDQxEXRLHu3EM368FDki4IRE5MEESSlw5EKdj6Q5yRE0QjihZE
kN3kQ31GAkSh2AREc02mQxmatkNSC6ZDzNzMQ4WfMUTdxEVEhmgNROpovUMbNuBD
OJoHRA2Eg0NbJgtENiUPRM7oR0Q/HDpEY/QfRHPI10MMA6lDFp8fREf0KUR1q/lD
5UcLRHG4FkRLg/FDaBEiRH0fKEQ3C/BDKhOkQziW0kOWnNJDwtLEQ4NJyEMx3/ZD
PbM1RASKOESjCxBEYl3qQ1ThFURf4qFD4kbNQ3U3AEQi/w5ENsQLRP+vIESz3wxE
8pYARKrzBkTlrKtDOAHxQ8XZ/kMlPBlERQEdRMrl+0PP/RtE/7joQ9ktukM2kQBE
SKfXQwyR+kOX9thDb1qyQz7ShUMMfQFEnXoDRFeJn0MPTslDqxotRO9XJ0TgwhtE
8p4CREoSCUTzRtlDJWYTRFNCJERYesZDMXIXRPOhGURxJ6ZD0kjdQ26RA0Qf9RJE
JbchRNU6C0SYg/5DClPZQ3KvB0RN7w5EINwLRMRJO0TGCSxE18A3RMJyPERqYj1E
DIwTRPXZJER0VihEbvXoQy9rhEO5MJRDiUeYQ54uCkRN/gZEg9I2RLaiMETsovlD
jo8YRG0RXETDRfdDqugQRDdFP0SrN/9DrZrnQ6AYHkQdXiZEu7/xQ7nnAESLUCZE
7VA0ROhCJ0RndxdE0bbsQ5ly8EPCkgNE3WDRQ6ELwUOROCVEfbdCRCfWLkTdzSVE
Sko2RFBwQERL7uZDe+SmQ8CG1kP0vz9EsF44RB9b00OdyBdEfNQpRGTWBkQN4wVE
/DYwRDwNSET7RkxEM6UgRIfeKUResTVE96wMROU1AkRQNRNE2y/vQ6Wx0EOApdND
C4IQRAb0JEQpDhFENKTPQ0/aokOxQSBE9kXqQ90K90PkVPlDvBYSRJA6V0Sa/x1E
AVPdQ2O5AkSiaxlEM1D/Q9IG5kN5cAZE3MYLRB5mMET8lSxEFwwwRK4TCUSHJAhE
DKQsRJ1c/kN3HNRDXiP4Q7+vD0QrghtE6lYERG5d80NyLxFEYsHUQ4aj4EMzniRE
oLRIRDKwFUQZr+VDeCQdRD+hIUQQMylE3FYnRJ3GFkTV8dxD4YKpQw7ItEPZ/+VD
7vtQQ7k5zUMciyJEml9ERFkOI0TmECZE0LUCRE+gGUQzUxpEwxwARCsxC0SZhatD
PyYRRPyIFERORstD3VnAQwVQEETcJBNERP32Q19C9kOjbRxE21IFRCGvDERjyPdD
j6ULRIlEEkS7RR9EKVkERIvO8UPOux1Edx8aRGcU5UMzHOJDzCvTQ4Zx1kPZYDFE
GU8ERCdjAURuWRpELr0mRAKuJUSzPwJE5tMgRP0eMETnxytEuLgzRCNbCER2X+1D
JqcCREzDMkRDaCNEWfYDROMv1EPTzZBDtWrfQ/UnLUQufhBErXIURI96H0RGgANE
JU4QRJYGEUQeSQlEEr3rQ9v1DERfLeFDchELRIRaFETKXBtEGFoCRA62tENZpd1D
9ofIQyAavEMi3eRDly3WQ93O2EP0/PlDATrbQ/mE3EMl1RVE93kVRJmeSUQiAj9E
SiUjRAbp+kMKLPNDhAbrQ8n68EMqFSFEc4APRMdmBET46MhDrxUDRNihM0QFNidE
57QgRLVcEETXaglEZPr4Q6MBzEMjyspDei7rQ3doAkRBQwFEBvgRRLbQNkTnETJE
30ATRNyz5kNQQBpEj54aRIoc1kOeBeZDm/0HRP3aEkTsHDNEsK45RLhBH0QUq+BD
ngTQQ1au6EMahwREc5TRQxjp0UMEMgFE1KcJRH5qAkRDe9VDD+7xQ+AA+UPSxKVD
M0M+RHC8J0R2gLdDvXz1Q7pmIkQbXe5DqYQfRLwmC0R3ARhEUsoDRGbrDETNWzNE
bHRBRMejDkTWC89Dv5XzQxgL/kM98gBE8t7cQzix9UMsXNdDeKoLRCtiHET4khNE
5aw5RLidBkRb9rpDbdTBQ+ZLDUQSgTBEaeYYRIZjoUNg6flD3QgjRLbb8kMI9/FD
ZnTgQ5CqUUT7wiJESZcIRE9NNkRUSRFEHt0VRCn+DkQozPxD7pUERDNc30MKSgpE
gCLVQ+eD8kOojShE9s0SRJEb90MQpR1EHykGRMm6/kNv39dDD8rzQ0CuGER4TzFE
rFk2RMn130PzqbVDZLCqQwFp/kM8Uv5DqHTOQzMSEkTTY7lDJDPsQ/5GC0Q7aRNE
wgYARPbz40Nxs/1D8cgfREOjM0StpxxETTYKRJTsIkQYAB5EUjaxQ1AF9UM1IfFD
8VYORHrO+0PUJRVEnRYeRKt6+UOYLr9DgFTDQ1XlPUSfvzBE/dEeRBFoGkQoBPdD
wR7uQyr/0kMBxKpDssaoQ1JS2UPp4L9DUYXjQ7fz+0PGUSVE/PsMRHCdTESEQUpE
rRUgRM/RC0Tk3eBDH5MPRLk++ENMgs5DMrflQ2MP90ObFhxE4SIhRMD+CES9NflD
rDXFQzUjIkQ2CzBEHZcHROOas0MGz7VDJKewQ9Rzw0OyGhNEsefeQ48ytEN74PxD
jygrRCNu3EPr/e5DlB/jQ8yD7UNlePxDEQ3FQ2B1s0PUBdJDiaIBROmZBUR4yMFD
SeifQ+CSykMRVwhEmIslRBBKFkQOgA5EFfPvQymaAUR+3gpEEVkDRP3m0EPqyQBE
5BIsRKAEMkQ06zpEeYlNRPskBEQ2PwBEk6y7Q3L0AkQ5Ph9EUL3kQ1CnoENF8utD
YYsFRMJ6IUQwvh9EhQcgRN80PES/wCpEUFoaRCkx50Pb8wJEPhsCRBdWqUPoVPpD
u9oXROS/IUTDSBREZoYFRG+W2UN1KP1D1ZvHQ7C09kNb7wNEXM6xQ7RsskPvbRBE
dh4DRM9u10PlLulDf6v7Qwsxx0NsW7lD3dX8QxeH7UOCT8pDWCcHRG5TBkRevZ1D
9PF+QzT87ENsRMVDeZeyQ0nNvkOaF9dD6bXzQ8jQ30OHI7hDtFq0Q4KaEETfMURE
otQURK77AURrEvZD0rYmROjVRkQkVgFEG+jTQ653xkNY/fhDCAfFQ7yvDURxawVE
MaIGRIkA+0OnGi1EW8oeRNGJLUQMJBVECBXQQ4svrkNKDglEseEMRHLfA0TdZf1D
6DwrRGeaOUQEkRFEdl8ARJyHGEQd3ihEgrAlRCg1GEQo+AZE4X0IRJ0E9UNjyAhE
8LEVRNem0EPiGvhDQwYfRFbZKkTZhjBE5sglRHuiVUSCalhEb+YZRAVE7EMDgORD
YMfVQyKZHkSNgRFEevLbQ8z8IUSkk0ZEUmY3RCdtD0RtefRDms/UQ+DN7UOfxi9E
oYMmRByvBUQ8bhBEvbk1RND6J0RTnw1Euy0ARNGCD0St4AxEc08IRPyFDUTP9AxE
twCjQxdMl0P9CgxE52cjRL4QOUQK0hBEVxQfRHVID0SrTx9EyvwoRCCYt0MR5gBE
6cYNRBFv5UM2JuJDbcoAROU25kMJ5e9DKEkCRFBOvkMM3CBEs2lHRMFNGESDJxZE
C7+WQ5H9s0OinsJDdpDIQ+ZYBUQ87BpE1L1UREPaHURF+LpD
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[1]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_L_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
RsKhO2bIWzxuMUU8+dvfO21gmztS54g7ZRCLO7rZjTukv5g7135pO8I7WDv2l4U7
yEdnO3fWezultpA7s/h6OzQQaztL02c7hsFtOyxcXzvKuhY7CzPPOiQTKjt72DU7
xwQ1O6EVLDvTKzs7QcYzO+8sDDuV8MA6Pm3aOmWw2zqBhw472ULcOqax8DooywM7
SVfQOtgIqjq+BPA67xv4OuJ97Tpm8AQ7lAjpOoYtJDst4Y07VUDoO8zkxDv4Ir87
oiFiO9iWdjtEjxk7QuU2O6SALjtV4Cc7blM/O2hVkjs3qJQ7M9t6O4ahnzuXick7
mnouPPR2VTwyT6A8NUhePTRC5z0cUOY9IK+wPUhfQz0B9ik98J8WPUTOCz2dXzU9
ukrCPWIiOz7WyCU+hfeZPgIghT6OT8Y9g99hPYT2ST19tk49FqtmPQtPVj1cAgE9
ohxmPahiiT3Pzfk9cg3pPWM//zzBAiI8ajTIOxLV2Tt7YeI7pEMePGvCIzyFfqs8
iwYZPUixIj3KWMQ8sozYPCLHxzw9tJA8WXxWPFSN9DthtgQ83jDEO4TnUTto3Zw7
a/mYO73haTsvDYc7uDylO8DbYztRCzE7wIU6O2e5bDtF3o47gcZtO5vwLDugSWg7
BIM7O79hBjvoawE7xpj9Okuk7Trsyxk7Xt/aOpGhtzqgrOo6SxPkOlckzTqWcfI6
CP+0OmEEBTuAUSI7M6kMO+gx4TrFEAw7WnlVO9DHcDsnf107FT55O7vneDt4jC07
oBNzO3nVwTscN9w7AaBIPJk0ozyjOhs9YFXgPcGH5z0ANu889EMMPTspjjyDlzk8
3P5BPHw4LzxEg2A8SzOLPCH0vjzVgKo8V9+zPHm0IT10wSE9kVsYPVeFKT2PZk88
K3ZoPJaUSTyFJQE8G6eaO1dF5TsYn6o76hNjO7HwJTuOgd460ZoQO6xEKjuFW0U7
Fp4qOznU/jov0RI7UgkIOxAPPDvSmiU7KMEXOwm+ITs6BdM6s3SwOgc6MDs6OtA6
Ke4FO9syCzspb9M6OksCO+bLEDtCebw6nPbSOmggszqlLyw7mZfdO7dvxDs2gM06
FJWhOvSz4DqH7Ls6Co+rOhYLujplcMM6orD0OlsmLztY9HY7P61JO9Av/jq5jrk6
p/iROrl3UDpV4Do6IxMwOvk7DjqFOAE6BCP8OVTbGToFCk46dQQ+OoBMhToBcz46
WR9COgizOTq38U861d9COv1DMjqOowk6FZgSOkuuIjpudT062ps2OjxZUjpO8EU6
mh05OtZfEzoL/To6W9EfOpyV1Dnzi+Y50qbIOZ8uIjqQ0Q06bvK5Od+kxDnCqdE5
oeX+OV1m6TkTZZY5LwaSOXgPnjlzlMs5pCjQOTY5zjngJeM5xgeaOdniVznJj4Y5
CwimOXl0mzlZwoM5NdOTOZrumDkny5Y5xcGaOVW0qDnjMZA5olxYOSK3mzmF5oY5
H4S3Obfk2TkzA9U58Zi2OcuSbDmV6J45UWLIOclepjlWrpE5/QiXOR1FtzmXxvI5
CMrlOQtg5DkgQNw5wLC0ObXtxzlAYpk5Fv9NOceMbjmqmHk5YIG0OedT3zkvYPE5
TEn9OW2YxjmHRMw524EPOnlx2jkwUH45YHtZOSG7njlqWpc5ZRuqOXY3cTmoabc5
e0TqOcl/3jlLpcs5g32hOdhDyDlZkPQ5cYfCOd+5yTl8dOI5sf2yOYyT1TlxYPw5
IZJ5OR35yzkIE6w52t2JOezlpzn1Gm85T/lsOWGGozm5ir05t63HOSKwsTnBr2c5
7hd7OQ5jSzlc1II5RyZ8OYFOjDnhCbE5xgH+OKBrdznDgrk5mGfKOckN5zmJmew5
hDPsOX1nzTlARtQ6UQdUOybzUTt+jOo6mydGOoxEsTmT8v45CJUOOsno5TniL6I5
TTjiOVz5mDkXiYA53pyuOUwmvDnl44k5PX1TOSc81DkATwk6J9kAOni9gzlUVaE5
vc6uOVyRXjkVv245CvgwOQUgYznqE5A5acS4OQRhpjkSg5I5+HOGOUj1eDkM1V05
eAJEOeJkPjlveJc5URj1OQjjwTli3ls5h3SUOdZ6Szm/dYI5Y0xtOSq2dTkiMjQ5
Bf9tOd++hjmD82459CFEOcaYvDnM67s5m7OJOd47Tzn6tEA5GiBcOV/8Sjndj0w5
v5OoOUVOwzn6Hq052ZaROTGDejmxAEg5w/hiORUCjjlAc6Y5gUhYOa2egDl+z4E5
+XueOacdgTkYCIA5ls+GObAXkznlhVE5C6MiOVTVZTnbrmM573KMOS4eTDlEoTE5
bM0KOR47OjlZtps5PHeQOcgMZjlhtHM5DUJ/OYpihTnGvGc5sm5rOfhHHjmmFO84
RDw5OYMdOjm+LWk5oR9KOaOKKDnpGDY5q26hOZ3BljmdBaA5MRqBOVDbfDmyVWk5
UEImOeWUIznrg784xBNGOfa9iDloZYo5sXRzOc9naDmPKkU56KpuOYYiczmBbI85
apCvOXOAXjnLsR45c8cXOYebIDnS8jk5s/dGOT0kRznxrz05zJhqOXzKajlvnDE5
YslPOVaDQDk0Nzc5AFRBOVd3CznTJDs5nH88OemV8jjaH0o55pc4OYKMfzmWb1w5
ez1BOQr2XDm8c5Q5ef1nOc8BTTkQAFo5lEhMObN4MTndFxM5XEQLOeEiBDlAk0c5
5bdsOQzuUjnaTjo5sIcIOWepPjlQxVI5CqglOdflKjlW01c5dB+DOSVIhjnMIX05
D/hjObs+RTnR1z85T6tjOXWmGzkrjMQ4cTKgOESIJDnwfVI5KwhbOYCxMjl65FM5
1PBROZcJLDlCbDw5NIcgOeRVNTm+BTU5vhRVOVn9LDkGJy85kcBIOTcEOzmBNfk4
iLUHOe0OKDl8D1o54wxxOWPgUjnFCjQ56c7JOPZI0TjGtFs5jQeNOc5zmDnzTHk5
ghFOOQVgOjl5K1w5RRtIOS2gLzl2qR45Lk8lOXfETTljiC45HAEIOSbtMDmY6WA5
MJRkOVEQOzmZyQo5CqNAOaeyHDnj0hg5mzouOV3uWzm/mxg5ymEgOXSSHDlB5wg5
TwYgOeH0FDlcZwQ5BXcjOd3/LDnYY+44mRj0OICbUDnuDWU52axDOcYlHDmKTQY5
ooJaOZedQDlzSyk5/hYhORCmJjmu2jY58sQRObxS/Dgxcwg5+zIlOXFgADmEgUU5
kppVOQ8GAznFItU4w4LdOK0/4jh63ho50zYOOXX7ETkNJTg5znwLOd8fCzmdcUI5
iYhrObjqTTkqlCE5ZNA3OdLjOTnXUCM5b/QvObl+CzkxKC4585IoORb5STk39XI5
+QdcOaKQPjlGqQQ5YJD7OCStXjnr9Yo5RixeOfAHMTlZNFQ5qIhDOaX9GznVnfA4
2QzSOCJB1Tgi5tA4evsROUVxKDkx8TI5wzwcOa7C9Tjpr8g4y9MoOVW6ODmtkBY5
qt9xOXi4KzkA3ew4j/slOY+KJDn3ne04SqoDOWBHEDlPgQg56H33OJrqHDk5vjo5
pMQbOZte0DiDN504KLvyOGfAKDkEv0I52+ZKORx3zjixxyc5pTLZOBsjyjjgTgg5
haYgOQDAIDlSagU5x+0aOVb7FDniefc40DXsOIGj0zgCdio5we0bOU4uCznl7Rw5
R+H5OCTOHjlblxc5zbYpOZ5Wzzg4rAo59oEHOWlaQjnr60o5NYwjOdb7JjngOxU5
fGiQOD4ZtzjO3OE44nL8ODSS1zib8gU5W7fzOEBxDzkuZNw4WL0GOTKQEjn17DQ5
1N78OKPL4DgRCtc4m1wlOeMxEDkXS484XmzfOH6LEzmzTy45GCMEOUr1AzmpOco4
3sL8OLviATkpPPI4VjEMOfK6BzmO5PE47HbOOLby4DiBq+84i1/kOL+w/ziJCrg4
OWnbOAX5/jjhFvg4AyPdOCHXuDg8C9k41MgCOVge/jg/jQs5ozTiOPov2ziO/v04
tmsROX7JFzmtVAQ5SsgbOd6S6ji2phc51YMtObWcPDmi2d44bl+XOIGUozjml8w4
MfTrOMRy4Dg2Sgc5LmMDOUTpBjmkQus40u0WOeOf4jj31AQ5Mj8MOeSfHjlTeRM5
WPcgOQw/Jznuzks5SMY/OTOXDTnHJhg5dpI5OT/etzhXVPo4agu5OIVJ+jgLGBQ5
IkCuOB486zjm3d04w7a5OD9+8jhFMO04apHeOA1yvjg9+vM4m38WORBg9jgbAKc4
tz4WORCbPzlSYyI5o9cfOejszDiZSuw4tGEIOdN19TjKSrw4cXm9OKkSHDkrsws5
7v/LOBZy3Dhb9w051jAPOfAC4jhvKc44DH7jOKlYzDilRs44wNsZOWOB/Tg16hQ5
etMaOeh7GTnzISY5GfDSOGD/jjiLwY44rbu1OHbLBzlhqQ85DWPdOA4ACTnjjgw5
H+TkOPbjDTmuDfc4NhPxOHub1jiF3uU4VNW1OCKk2jhQPfc42xT3OMZL4TgIB8M4
W1ckOTXEITm8g40443D9OIL2+zhVe8w4/ZGaOH71qTgmRrM4LLDUOHqrGjl6jQI5
yeK3OKls4TjOZu04ROX3OPM2+DjMwvo4vC0TOf1gDjnhagI51bIAOfjw9jjWP7k4
asniOGx+8Ti3MgE53rL6OKo10DhQoJk4gZSWOOCZpjhnsaE4T6jEOOTZzThW7ow4
nxi7ODqEvTjVcFs4k6X3OI6MHDmKSgU5ykjgONP1kziUjbs4GUfLOOIxAznTPdI4
HV1KOCmciTjIf484QXiCOD8u2zjj4bQ4/rHOODBK3zgOrw05nxzoONbqvThqHbA4
UdmyOLoV5Tgctcg4fr7yOBXkvzgEU9w4sXkzOHYjbTikMMs44TPMOARTujg666o4
2YGnOIYo8zgLycI4nI/1OKFj7Th6I8I4tj2cOCW4mzjfZng45yvBOB9NCjnwU8M4
2LHHOL7+wDgq2PM4uT/fOILJ9zgD6bY4NQ66OIAwzTg21c04WxDROAkvBTn0pQo5
V3cxOSD98jg+nOw4QlSyOCB/1zhxWgE5HnmqOO2qFTnH/RA5a5twOCmIozibH9A4
dZ4MObMTAjmd5hI5zjMGOVcnvTjL+/M4fGXnOC/s3jjbm+Y4ypkDOaIpCDn9srw4
R0qROJ+syTjDw9Q4nTGhOEBssTgfjso4imugODcWlzgS54k4THpwOF9JeziolAE5
4O34OJb+1DgBjwI5JtO/OBvXkjjhouU4BcwAOTUkvzg9Dr04XKvZONFC4TimGqI4
uGHzONbJADkEDqo4yOrYOIhixzi3ctY4QJD8OOp7sjjGYpE4EZiDOMnJuDjfAI44
pQeOOO+Vxjh0/n048vTgOPMxrjiegJU4vJaxOCIKzji9Q9M4pcqjOLFQRzi7uqk4
KumHOE1xoDj7orw45woAOZ74yTgIGs44F8OMOJrIoDhPiPo4AxvaODcM0TiCjJk4
CmbdOEz9rTiJbL44iXqwOF7oyzii4Qw5FC3+OO/P0jhARpE4RnjVOAbI0TjsC804
HZ20OGR9yTiYAe44rkv+OA5aiDiMzeU4/fa9OJ4ymzg9KNU4dAirOArDizjR/so4
fz+8OKP4pDgxMKM4TNR2OHhI3ThOoxo5Kcj8OJpMszhVvn44lcfOOCeluDhnkXk4
hwmvOPzC/Tjb6sk4LN6aOCJx0ThvfrY4nQmjOF2kvDgejKA4xtlHON9peTjt/as4
1ZXnOLzwojgKwIA43ciwOJjxwDgZh6k4Vzx0OCwgxjhziJw4qhKYOAF1xTg6b8c4
aVK2OHT/0DgnGwQ5xeDjOA6onDiYI9k41CSFODpn4jifV+w410TtOLo0njjS4pg4
d/WoOJ9HgTgTm744Hp3FOKU7ADlJKCM5KmEIOeQphTj8fxs4LmeuOJb8pThVaVg4
c7VpOA4gwzg5ccE4ss+GOAnZuTgGuqw4AjpvOOKDiTi/SrI4U2TEOFajoTinUJ04
6O3IOFtRoTjKf3c4cXONOADV9TgdUNI4Gp6POFJczDjul7M4d5uhOGFpoTiyp6M4
3EXAOPrbtjj/Cs44AbCeOHtHtjjtjtI4g0e3OI298Diffso4TDigOHt4WDg5XXQ4
lp6lOMX3pjgfGcA4l33NOMe3uTiGJnE4IvyHOIBXZTircqs4dK6QOAMoizg/GJc4
DSDBOA95oThEKEU4njdZOO162jiD5QY5yWD7OMYIujjsmrg4vZzkOAUTyDio8o84
avU9OFCcgziusY84OnuUODBOjjj/Z8A4uAKyOE3shTjDKts4OeCgOG8YjjgUUbs4
KKTIODACpzilpLM4QtGSOMPstTj/87A4o5SqOGyF3Tj4EPA4SBJIOPFC3TgVaOU4
USO2OIHIrThZpI84QUapOPF+vDiVHsc4jSvMOJ3FyThUAZ44riaAONH9hTgWzjU4
hxJKOGEgiziIwi4451mdOGtmzDgQJIY4OEuMOL/WYjh4B2s4wAC1OHMrpTiPn344
pc2eOH7/QjgR13w4Sq6TOI/1YDhtnCA4hCVfOOIGqDiKGr043I6jOOxw1jgr9+A4
iq2xOLbzrThN46g4ne5+OA0AJjjLPVs4efeyOHGLqjhYVow4ixekOBPWiThAD184
9WeMOA/2ejht6K04N+rjONkCsjjlQV04X+qLOOZCtDhv2p44gphuOKuFODgupYE4
0rumON+vvThTo484jEBzOHwPhTjOxnQ4irNAOF+YnjgpO+Y4foqtODQRdTi/NpA4
Q1GsOJ5QhzgXQ444fdzLOFiUujisarg4ugHCODl+hDiv/2M4/gVcOJo6gTiU8Lw4
sn+UOKDGzTjCOMQ4m7JaOCsZkzjAI8o4N4KaOLDTgDgi4sY4
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[2]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_T_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
iLlSO9dMzDtk8iI8JeQXPIHq5jvqqc07M8lWO1EPFjtaZ6o7jNSHO0QXjzvOfWk7
u7l9O04fQTvYRRA7S/xkO1O0cjuFuw07BpcfO4F2Gzu1oBg7Lj0MO7te0joJHhE7
JJ0RO4SkTDsokSs7mzfrOlTa3ToDeZ06SN7cOkOz9Tr72aw6hWJhOgwQnDqKeOw6
0FzyOk7a5Dp4Y5U6Py+0OqhdBTu60+o6cA/WOg72+TpyaR474NeAO9+GgDt70qs7
1VWqO1C2jjvpIWo7WeeHOz2udDt1uqA7BV/2OybvUDy9WB88g6t1O0T11DoFn546
cuunOgpSrDowspE6M9yxOsqw9zrvXs46QvouOyZ5WTv90ks7gD4eO9lSwjuQ5yU8
Cq0ZPY4YAD4LUBs+INnfPdr8bj30wao8sS1RPB1AEzxK2C88GQPrO7auBzxNHCU8
2HovPFbNFzzjhXo8lrZyPDYXFjxNdbk7ctPjO8/ZoTvSCTk7op5KOzgEYTvwSf46
InfqOmKd6zo07j47+yQxO/ik7ToMgYE6XDVcOoHNWjoXHG46PSaOOsjRZjpzZy46
EyBeOvr7czqjOR86vKE3OmZaXTo6XlA6dlcuOkwfJTqCsTA6yDvPOX5A9TmJ0gw6
pRi0OR4X7TlmoyQ60Bg7OhScWDo3CHE6OYOMOrCDuzoF4rU6lC8lOqoN9jkCzhU6
+kAFOr9JFDoj/gs608W+OWn5yznpSPQ5tZGuOXp+yTmLwgM6L40dOhjtHTpFqz86
6plqOvvpdTrFv646ok4CO0YpOTtMtrI7c6qRPF8SiDyrA3o8SUbIPCMLjzyfnzw8
VOD3O9UPCzyNoQs8Bg7XO8xyFDxFBNU7ucgZPNrskjy3vvQ8CvnJPDcyJzzJXKc7
Uq2XO2wg8jpz6hI7K7ABO8m3pTqvpTg6zh2OOnKicjqRy2I6uC05Ol3AKToDgQQ6
7hIPOmtA6Tnbxc0584L+OZrCMToG/OQ5Vu3WORfNCzoWqt05n9+DOQ07CjpLV+Y5
S1EwOrNOFTqyAAY6X8sgOqTeNTpfYxQ6HnAQOvEIATqn9L46lS2MO+72czsMM3E6
MwhOOmsrUjoz1RE6rrf0OZha4zl67gk6HjFIOqADgTrReJc6zu1ROiCh/zkjvJ45
HWK+ObFM6DnOWKU52X5oOaKPazlEkWc5GG9xOZx/jjlf4pc5F5s/OnjskTqCqko6
yAIFOk15tjljQbk5jLP9OUOWAToWcbk5SnehOYSkkjkZcVU51WYXOZqkQTn432M5
und9OeccSjngpnU5OxeEOZNPlDmoWXU53HRROYD+Kzm6ThY5DdoSOZqlOznzao05
qVSBOVOeUzm81l05/cFCOVQDWDnXy2Y5XDZ0OXIKQzkcAo05mlmXOVagbDl6A105
jb+IOT0nVTn0BmY5G0dpObqOgDm6fYw58kZXOQi2fDkX5GU5V741OdXxATqzHkU6
HNhOOj40Kzol/fo5VhHIOcaKyDllq5I5KxrKOYYwszkPLKY5cqloOUtgQjn6eks5
BUBDOWepSDnCWPQ4NEMlOUU3XTlYxk45WpvYODjjRDniVHw55VonOXY4PTlwA3E5
5OEtOR7XKzlrCHc5RJzFOYvbpDlkho054S+UOWwsgDk6nFM5r6uJOQ5SdjnHHYs5
ItNWOZNC4DhqbAk5GZhqOXLU1jnRRv85agOjOR2hdTmKtYI5U1ZoOZe7Ojk9lD85
bo8UObyT7DjbUGM5Z0l/OcNhRTlj9zw5HmowOQuVRTmPgFk587RvOaVMgTlhBI05
fOqQOa8BYTlxmFI5nF00OWmMMTkpFeU4gZ/rOGQW9Di7AAc5/9MYOTrb7TjniP84
13vzOLEAMDkRMS85dA9OOZ8KnTkwz5454jyMOZJWTjnKajc5z45JOaXKDTlTHQc5
d05AOcz5JzkqMRw5vrYUOa9gFTkmn2s5TX+HOWcpUTnUs0E5CutTOQDfPjlSnSA5
DIohOY+/IjkD2ik5cf4WOeCu/TiFis04zjTmOFKLSTmIblE5FasWOdkNIjmy9ik5
l4QuOQZuTDln8jE5w0IUOaSkMDms+IU5AtQ2OcEKFjk9ihY50d8uOc4i0jiy+R85
IwVWOcwKyTic5Bo5AWkVObXxFDnk8yM592swOaXiUzlBDzo5U3ppOVgyKTkGUSg5
KZ34OE+eDjluuck4rXobOZEG4TjbfM84l+n8OMIwuDhAw7A4+jkDOZMlNjn0Pxo5
vjIDOSygzDjEFeU4qPEbOX5zJjk7kRc5Jh84OVoIeDlAAYc5+NaJOZKAYTlU3ic5
rA4YOYFtIzlqCwM5SfAhOfxIHTlwoSQ5ZF9HOWcRBzmaK9M4ehbCOMij3Tjb6jo5
xMUmOQYHHDkPusw4gQrdOCsgoDgLcuY4Jc3ROGZLxjjv7Lg4dkcDObkVMDkHMOs4
TzvLOMZI0DiFEgM5HsbpOPYilDjGz8s4tMIROd7E9ji5E8g4fmsLOb7Jvzjuc8c4
6hoDOR5wNTmDLRc5fiHXOERX0TjbtfE4JBfEOL3ozDiW/dM4ZHIuOcSyKDnjDBE5
A/UNOdbW8Dhqlb04rK9xOHp4uzgAaAk5xvcBOV7l3TgKUuI4V5HNOCVuNTkfbBo5
wUeaOB7VxzjT7c44C7beOEUj7zj4kQw5FWQTOcmXDTmFdw85j/YQOY8pJzmYbzg5
YzLgOBHC2jgmiO44R0jyOPsTBzkirfc4cCEEOfXaEDne8R85WUYdOane7DiG3q44
xI7yOCR48zhvIgI58WKzOO5Jmzg82dg4UZgYOYne0zh5ewM5VOAMObAl3ziX1J44
Fw95OD9IjDinTdw44wAGOcXN7zgJovw4IknKODsR2jikGDU5DBM0Oeo6ADmW7uk4
TG6rOH8zfDgZmKU4TtrpOEN8xjg4rbM4mbXLOCpTgjgSfDg4fADAONW05DjFdww5
sZPcOKbW9TithAY5woaSONzkazjIsp44EEj8ONHy3jjPsJM41LvfONMqxzjHisc4
CAjzOOGptziyPKA4F1qVOLP7uTgINMg47bO/OHDSvDgD8p448uXyOFzs1jgfAss4
31ebOJdyfDiJt5I4467eOMeD1DgPA8E4oevvOKHEEDlp5Mc4Pta9OICeuDgk7oA4
3jHSOByluTiiT9M4Afz+OCuR4Thyq+w45kfEOBXfoDjr5K04SePGOIhjzjipVdI4
efDPOFErGzkWBP44+KWMOLj3fDgfx7c4iK7nONh6yzgg6bU4HPeyOF9F7Th6ROw4
X+LnOERm2jhTfdQ4I5LKOGWfAzlDyBg5t4fyOPyd4TjUV9c4WRv3ONV9Ejmy0+o4
fzPZONYfADm2s804XvrQON2gsjgibMc4PjO+OEva6Dgi1sw48eKKOOJ7uDiewO04
kqEWOdFrAzlmGIo4TV6MONBsCDn45As5Ps2TOPB30zjvWt04T6K0OHm80jgNZRg5
LQfVOEcS4zhIGvM4/tW/OFAJtzjjeWg4xK+AOGlCqTjILss4w9ZkOA0fgzj/5244
ObRBOIjCOTivxa44DknkOFZv1DjiLKc4u9FoOJMKwjhOP+o4vrryOBlA8Dg3mIg4
jAV4OF5fsDiI5Qc5v7zvOG4t4DgtoNU4/2/8OBpJNjkBPxY5BgKCOGPdrDjBa6s4
6mSmOB5GojhpWsU40radOCehhTigRKQ4SP/DOJr6Ejl2TwI5l96kON7AvzhxueU4
Gxe1OMZQoTjm/pc4vtOnOES1lTgJ0K04lr6yOMKRtDgVQKc4YS1/OA8wcTiqnYA4
DM7MOLZ8pTgVQcM41m8KOVK/kzjhWlw4oIqMOMVOwzgLvLc4eNx+OCfWwjih6a44
HB+kON3pyDiK1tc4E3KpOJ85hTjnqYQ4Cn2yOGpvmjhM3oY4oTiCOA/XjTgsRjM4
IutdOJ8ZZDg814I4xKm3OPIg0Didw3Q444zQOJHPxTiwrKs4mCy+OLwChzgo2XY4
HbhpOLN7rDi4e/U4m/ugOK4MHzih0bo42evEOJXGVTiRhas4Jay1OPQfJziQ2Ls4
cFTTOMQ6iziheT04GE6mOE9o1DhJRp04meHKOEyWgziHErM4mgPfOAxeozipGKU4
AR23OO6uzDgfaMI4+85/ONtxkTinn6o4B5/IOLyrnzh3Dy44/i+qODyWqThROH84
2VVQON3JoDhr6LA4qmWtOAuEtDieHqM4AeeiOL/dUzhLOZ840ASaOGQAbziGL1k4
ZbaeOESFczi57Z04XnrKOOim2ziBJ644vO6XOCFMnTg8+bg4v9WwOAzWWDjHRbQ4
l+/kOFbvuThHCsM4AtelOAHMnTgwD8M4evfIOPqPczhlp2o45LyMOLBhnjhGuHw4
2h9/OJQHgzjQH6c4GAnwOFt6yjiuA8w4Ht10OHBwfzjfDZM4AZKWOPKYlzh/76A4
V/pvOCEMMziorw44spFfOI+CjjiAwYk4jWljOHzmRji7tpY4Xm6yOEFPeDgZ4JM4
KEyjOI4MxjiuJIE4Sr46OO5wmDgN88M4MLGnOCqcpji1tcE4J16wODOebji0vi04
UaWHOFpcnTiFyng44j2iOM3WxDgXwaY40m6AOItGfThmtbE4T+KiOMQTkThOFXo4
EkopOKu5gzjn0aw48oGHOLzveDhGoIc4PpyjOD4HkDidBXI4eUwyOFy1ZTjYf7E4
INXEONrbqDgNraU4FM2ZOOQ6iDgU5484xDuAOC/mhzjbe1Q4XNFaOLFycTiLkIQ4
48+HOJGxkziIkZA4u3daOLDwQTjsQpc4jJvJOLo0qTjoW2E4+WDPOKpOvjjTD4I4
QZqqOPGbvzhizrA47/yPOFYVmDiPdaM4SFlaOLd4GDgNMkM4R3yKOPTJRTgM/q84
8CLLOBd5hTgMTLE3+cIhOJ5HUjhnzzE4XZsmOAK4MDh+XxM4vuP1N+G9/jd3BUQ4
K4KTOBrgoDgWIZk4hWx+OIuCOTivhmk4mwhRON/KdDgnyHM49nNlOFndWzjhbIU4
JQGYOCQCozirgXw4UwOQOM1zkjigbpU4fuSiOHvIhTgxdWQ4xH3COHCCuzgvD5A4
elGwOGupaDgzmEs4gLaiOCD5vTikyLA4l912OHTNjzgZvjI4UUPBN+YGbThv8aQ4
HhpROIBDRDjxF4s4kl5YOI4TgjgE6IE43QqBOA/RWDjiq0w45FxkOL/WgDiDXHM4
j7ttOFrwljj/J8o4nNV0OGCYjTgJbEY4yRgwOGx9czhivl04TFxkODKwoDhVEmc4
z1JDODA6ZzjTcE84KMFFOJ6BVTiItUg4JpqaOGRwvTjDYok4mFc2OBPrhTi7UU84
i6oMOKIebjjqwYE4x3FWOCOZiji1FG44rkgxOHDnTTglyKg4MG1eOC/XTjgyK4E4
uH6nOEHzezg94F04rvtpOC/wNDhYhzY4MGZdOAYkhzifeEI4q56ROOthlTi/CHM4
lVqOOJMWVThEHYw4OLmdODApZThqbk84/DWBOBu4eDiDs1g4UHmVOEf3tDhG1JA4
SV2POEneqDhQ3484XJGMOJJVUTg/AwI4WKGBOKCqhDjrGUI4hgSPOJupjjhtI4k4
zr1xOA9PSThZpEs4GLqNOJuVgDiXZU84HcZDOMx/RjgRF2I4plAsOHsMPDj7rmA4
GrIrOC4YQDiZvWk4Aa5AOAQQUTgf2zg4b7ODOKh/ljjWr2c4r0BFODZ5MDiIAYA4
deyyOA5poDhlGTU4bDuPOE7goDgt73Y4icNGOLjiLziy5Cg4tLhPOAI0YThdGlI4
qnubOIqKtziuJmc47qgjOMdWEDhnMWo43F9QOHwzODjMdIM4Dr2TODTNgjgqwno4
xTphOMMSSzhakmw4pxxYOIIxYzjOpHI4ktWHOGE3TDht+044OL9LOPtgYDhk8Gk4
a/dnOIl8JjjqwO83kNwkOLAoMzgt9iU4mYgWOJd/MDh6Q3E4+whPOMXvSDgsnHs4
kggzOAB0XziqgZM4m8+DOEXeVjgGgG84+L5JOG4CRDi+0Gc4kROCOJEMLzjFFCw4
u3dqOKCLczjWh4o4lKqDOC6xTDjbE0I4gUwiOFKzGDjoOkw4bzFSOKIGQjgzKkQ4
2rhhOEYpYTi0nwA4rWVBOKcaaTgxzEY4rBYYOOlaEzh5hWw4ZY2KOCBrmThekII4
ifteOEjZljiqgKc46KKFOMydmDh3uJQ4699MOKdOZTiWZ2I4G189OGsycziY/nU4
G8M6OOVOUzh8n1g4wOBZOP5/QzhjlTA4b4FdOAwHZDjt3D04LEA0OL5mSDi1MRk4
8GcCOPguMzjRnXk4XAkwOOee5zeh3UI42vVDOFycWTiDIkM4ivpQODPaNzjPPgQ4
YZpdOM4ybjgbr1Y4xv9EOJnDRzhHBz04mbsdOMYgZTihuJs4JzaKOLlGdDh25mM4
3VpTOCGFPTg1zT04slVJOANIbThoOYA4ghVhOK8QZzhVQWg4Kr1iODHQQzg+Rzs4
DbZYODDkXzgvQho4IZkyOPJIAzgxIQk4otAEOJIKnDc+CxM47ndmOBq7STic9Uw4
O9AfONJUITibZGc4EJwzODzqFTgOWHM40rqnOG9VgziQfxw4F35LOG9TezhBvXU4
3rtZOI0uVzjlSnA4guhjONj7TDgFimE4Bi+MOEyCoDikdK84Q8JJOAnCLzjVnh84
hhvqN0z1Izg/fSA4zhgYOD7kAzjVgQI4i8BSOFtKcTj9Ohg4/dUxOGGCZDitrnw4
214/OCsxiziwxV84bRk4OGg+GThuAkc4AP1hOELuPzgXjlE46eZbOB1vbzh9YnQ4
iRh5OFcVQjg0QUU4n4kjOJRyJDiDDiI4SnMgOE/MMTjKUic4
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[3]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_V_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
ge8zPOA4Hz36AbM8N8xaPAJEPTzC7So8N1gDPFJcCDxKcAQ8I+3lO0MwlztGMXM7
ZOUpOz1QGDvPXow7KcCoOybivzv/bbo7nK8jPEocOzw083M8TBXgPD0wDz1191w9
TvDSPWrR4j3m68M9Wx63PWTNoT00nl09ziVAPRCa5jy9jRU9VYcOPeXezDzAOqw8
zzGzPL4Bgzw2d9o8fy60PJ/mXDzGP4s8h/R5PDFDXzygOw082YkjPPASSDynYR08
GfEkPNYE/Dt7sEE8nxg0PNGgIDzMOzI8yMjpO738NzwhcQU8FkFkPALDczwZIxE8
aVjhO8InKDzQ4i08KbukPI2wFz176Q89KsmtPCpmUjwAiiU8AN0oPHOBRzw7lVk8
n4tOPCnaHjwYcCM8FDw3PCZnVjxYHSc8DNMVPIzY+Tskgtk75BpKPFwlhTxYvKo8
J69cPDUPxTx814g9m9OPPd/n2Dy6vpY8F4s7PFHuLTyjJkE8jh8vPHtRXTzcIZw8
AyXgPJI90TyiWXg8ES5fPDevGzxsOVs8xLQ/PGdsLzy7XCM87zREPH18ETwul+w7
QRULPP3yBzxHk4078xi5O8nMJTyeaUs8KVz9O0+hvjtxvtA7E6gXPAxoNTzgkkM8
2FqzO0mx+DvUwg08zusTPMXVIzx0QQE8i+zMO1ow9TvjXuE71VMBPAh70jvFQKo7
6GfTO8bZFDzps1U8ddFIPEnWHTy5igc8KZ0KPHCSSjwKIvA7MW7BO0zJ2zu+RtE7
kl76O3aW2jtrW1k7uUdJO3FPuDvYKvc7rKYEPIp2GDwM3vM7m6AJPLUGCzzDTB88
TGDoOyK5ATwEdjU8TCoRPKtoyjsFqgI8TzfYOxMviTsbYc87LlH1O0VhsDs8odk7
fOevO++w+ztM+Oo74pujOwPUrTsV8ME77cnaO6UvwzswBa07Xp+wO8GzEjzNxAc8
wKnsO4RcsTuQHKY7plTsO03+2DvvrMM7zfunO3/oojspb1I7CaCMO9OLlzsBSrc7
CW6lOzp1hzt9IsA7zJylOyMOnDsWIak7dKeIOwG3ijvPsIM78u3CO1Bv7zvC+2g7
9/VVO75epzuVdXA7BmKJO2K6lDsZcbg7W2eQO46inTttel878+yAO9m2nTs7o6A7
pJCYOyfBrTu/sbU7cyRdO8RHyjtVfsE7sg+hOwDBjDu6nX07Ib2cO5CEqTvfE6M7
ITaLO9pKcTucFjE7uXFeO7JUSjvqZoQ7uIJWO6TgcDtCm2k7j7hkO0OtkjtXbZI7
7Y1WO1xTLTuEVkg71dyEO7Cepjvx0Io75rpKOypd8DpgEnQ7AniLO+SkUztFKF87
mJOZO8IPijttf4A7+4+IOyYgVDsJhVM71kpUO/hIcjs89547dRdgOyeSSztKZ1I7
EJlLOxfEFzvNIxk7QUQmOyyDLzvNbSg7sashO/1BQTsLkGI7SYhAO++w9jq//0c7
uvAdO6yKGjsnQ1c7OsRDO52dEDvfzgY7JQs2O2AScDuvBm47yKCGO3iliTtUcR87
yQ0JOy4d7TrRAv86/xItO6Z2Wjt1pX07o+5EOyzOKzvxTus6S7UQO4m9RDufnl47
oHhLOzztRjtnA0I7hUQgOxUBDjuETp46FXObOoWRmTqXjdU6Rd84OydgbzsIcAc7
jWsCOzJjEDsY8go7geLcOu7ruDplhLo6lMQFOyX+yjpeSuc6JrkyO6rFQjv36Ac7
Ho0IO2mtGDuuVzg7jhdZO9ryCjvimwI72boEOwqfUjusbVs7Ko5TO4aYGztTfRY7
SK0BO9HLmjrSbsk6/LUEO4JBRTsO1Qk7rFUcOz5x5DrPvJk6T7GSOjKH5DqQTyU7
Q3sQOy1HDztNvTA7j8SjO6dhvDsAIoo7A60bO8jCCTtjkeY6DFCxOh/yBjsBQiE7
wNjmOqlXyDos5u466ROjOsJSCTtJBSA7z4scO7QvxzprZ7w65fatOsBfqjr4Cbo6
Ce4EOzO70TpLcYk6GnvDOmukwTrZ0+c6ZAwHO8llBDuS9rQ6pZ2hOlfptDruPY86
qP5+Ol2TlDo8Qc86REe9OtL62DrMtsQ6tvzGOuzUtjpuXYU6AUWDOio6qDoEhZw6
O4elOpT1wjpW0Vg67pLcOmotAzurXb06mCeuOsQw0TqnqLQ6VgaLOpmUZjrCGZs6
VKlFOh2bgjpQQr06zRe6OrQETTo/rV46MtuXOvFprDrox+A6vAEVO1UN9jq0r6o6
/XevOmVc1DqEfZw6yp+2Ojs98jq9gNg6ZlylOn64vzqPTq86kUiuOvrZwjprd9M6
klO1OoDtcDrhEqY6wW2HOldYizrjjIo6eTC9OjDFqDoSZLo65nrYOp8GITrjIXs6
hHFcOgzgXjrhGIc6wCaTOmwDoDqG+7Q6es6qOmV+WDr0pmU6GDGlOi9JszoHmps6
hOxdOmgmTDpL2Ss6HIteOpRUMjosI2o6VJQ+Oukekjou56c6So+iOs1Mvzph0pI6
sX6DOqURhTpxKY86JGySOqHDgjp+MVM6KdCIOoJFkTqRfJQ6q0aEOs6ggjpfzWQ6
fE1sOondTjqbaGQ6A/BxOrQeQTqZ/mA65PQ7Okn0QTr/3kc6ihJuOubFXjrKeyg6
xLh3Oh4mazqVs0g6u1QpOsiXzTmNtAs6d25jOiFGbDp+uE068cRqOusiZDpDi486
czpvOs1ajzrIS1E6IOpjOtgIOzqh+yY6daDjOS3iYDpcv0E66jxjOi3FWTriJjw6
bDAQOsIDbDp5TH46FPJPOsJUeDrof0s60kJQOgMjUjolS1069nlmOjNiKDq50Cs6
0vQ8OsLNSjormko6ktdpOlM5gTpK9ZI6uS5jOgdmKTpoUAg6/OL3ObA8gDrH8oU6
p21AOp6aVjr7nXE6804zOseoFjoy1YQ6JZ2AOrr+djoi/VE6Sg4yOitmOjqxYVY6
ZvxjOmptIzrnVQc6GvIPOvkCOzp2VEk6GGsPOhBU3TnfVSY6id4aOp/htTmhMtI5
c08SOtxO5Dm8bf85XvIJOstM1jkObB061MlPOhF7SzpPyUg6uHs8OkY3QDpnTkw6
FJJiOkq9RTq+mRU6fgUFOpu0VTrD3G865McGOoZqrDkJPwY6gCYmOlO/KTpN+kg6
9aVJOs9NHzoKyBc6GFHUOSLsZDpAOU46rzwGOqDXKTqZfko6X1Y3OlA/SDr8GCE6
EIoxOrL87TlD2jo6Snk7OuOHTDofNEM6p14ZOsEhzzm/DNg5qb0MOlJ2JDpFNyI6
KHT/OVPL0zkbmt858KcCOvxMVjpdRDs6VjoBOj1P6TlQFg065YxTOh1XLjohbTw6
i/sfOnBQ7jnsptk57MkIOqVQODoEhgk61gLcOc380TkDpwI6o+oXOr4qRTpjeTg6
iZwFOmx4DTqoFO853v76OWeO9TmjUzk6yEnhOUgFnDn4kAM6F33JOXlgpzk+WwM6
4KDHOV67qjlEba85FuzROZDM2TlbLYc5tcH/OQ+kHDpfOB865y6sOYK1mTkHKMw5
EwevOTGdsjkRjO05z8jzOdkuzDlr2Y05odO6OYKh5jn4gss56qb3OZs8DTqQpwA6
7vEAOgwEzTnhl+c5C9/rOdqN8TkDLMQ54GuVOX91nDnEEo05To3nOQWd8TktmNM5
3zK5Obw3wTmUwNE5lFeIOXJ1mjn3IxY6Xl/COc+AsjnvNAE6l5jzOcdF4jmgGAE6
gJ/gOXSTgDmUdtg589XJORAtyDmeiMM5BCTmOecT5zl+nQA6N74HOvJu6TnWmdg5
Q5nkORhz1Tk31p05h0XEOcqR2zmWqds5PeGnOXNSvzm30ds5qQEAOuOLCzqkZ8w5
XI/aOVRn4jm0X8c50Xu1OfxuqznA6Kw52pCxOSTNkjkhdr05xGiaObjF4TnYvgo6
XsSLOcWhvzkAYJk55eXBOUnPWDkYMGo5h1NYOQP2zTl2qvU5zGPoOUa2nTkulKU5
7B7GOXQRDjoRN7k54AqiOfp9uTmfC8I5Fo6lOS/AfTl98Ic5RcikOS+9fTmMi6s5
GmjUOfa/uzkaO4o5GwyrOaFhGDlrcak5Mt7ZOXB9hjnKEqM5cwiOOW3QpTkoeC45
YpTYOdJMzDm9/mo5pFaGOeTbqzkbosI5am2oOcAdgDmwN5c5s5muORxNuDnryK05
P7SpOZRYpjki3o85FimiOcm6mjkmFEw5oTmNOekjoTkKEGw5DS6lOcofqjmfupI5
NY20Oe4YsTkh8bo5lIDLOd96lDn9tao593a0OWKkhTltdYA5SqmFOTVCiTlmOl05
63S1OdKUpTn25YM5fzDAOXv0rjkswm058mVyOVVHNDli/Zs5Ooy3OfEkrDk32pA5
jGR+OYwrjjkXYcY5PxrLOXGbvTmXRo05yUSoOaiPqDl3Yqw5+eR7OTrFODk9BTU5
r2MsOcb4Mjng6GI52p6hOaothTlSJL052Z3aOcGSnTmheZo5rF24OZ4cmTktEaM5
DmmnOdPAkjlEzIg5zJpaORfxkDlZUbU53ZqdOfyNRzkMh0852Lt0OUXjfjkAnWM5
HZt+ORgUijlfdQM5x55POU5UWjndknc5Mc93OZrSCjn17EY5u7RqOU7UODmjalM5
H1yHOV/UTzmWXyo5IeNFOaDA8zjnMyk5zPhjOfYxhDnvDI05hqKZORa9ZTkW5lg5
nXVCOb98FjkI0zA52PZ5OWqeaznvWos55f+LOdvdVTlRxlY5U1cjOcyiVDmnPEo5
Owc4OWcLTTnG/Tc5z19fOcW7DjlQXFc5bqmdOaFzpTlLrok5MQJyORWeBDkVeRA5
1fJLOQyCUjnU3Eg5P+shOSNncjmYH0o5BYpqOXx7hDlZzmc5dN5dObdsWjkN5T85
PSUrOWIHNTljbag5VazOOd71iznZhcw4EggIOf72CDnOSkg5bp1nOWMJ5DgzvIk5
8JZBOanxRjlbNSI5rstmOf64XjnVnzo5tEtDOTKQGDloyDs5GJlcOdX6SznDJH85
jZ1mOSLmUzlAoGA5YlyPOUHEZzm3Xjs5D/0zOTClPTk+MkA5se4uOXyuJTmcLxc5
7wkDOT0kPDnDYz85KpY3ObyODjkzDUo5Xt4OOWFqLjnYsFM5nFdEOYzJETnlA045
dleLOf43gjnWERg52EsVOaXJ0DgMQe84CG8WOVfx9DhAvlI5ycEmOaAL9Dj/Qjs5
cZE4OeBCFDlhuxQ57bRAOShSUzmVJ3g5ire+OP7UQTn5SoQ50B5qObK/LTklbSI5
nJbsOH6ayTgdIgk5yxkLOT/o4DgH9QM5aBcKOXSpOTmdOFc5PvvvOIU42zgx5Rw5
X4ksOdEySjkENyg5eHEqOUkwXTn4d1o5XVJaOUbSDTkpghA5AYEeOR44TTm7wTI5
t6odOeDmEDkdzTY5/3w1OYDWNjnjijg5QPYyOcZY9zh5ad84lCtuObJLXjnEBCU5
DvUVOQPoGjn7Fd049LD3OCdKJTmiBFE5LvTBOOiW/DhjX8Q4UlyZOKb8zDj5Zf04
RQEKOd8SGjlo9yo5XX0mOSUEHTnNCAk5UI0ZORYZ8Dj1sAI5wT8YOWUu/TjreuE4
v5oGOSF8CTl4OxE5jzgfOSJWJjmehhQ5KVr5OKVO5zhegyM5haA8OR+p+DhOkCk5
BKgSOf+fDjmmA/w48AGuOAuwFjnfde84+8LfOH+9Fjmz6RI5a4ArOTKM8TiUHDc5
+NxXOZh0Izl/6AE5FmpGOX7FKzniZTY5JW5ZORer4TiY+Jk4TZLBOIz5CzlEcx85
hOkWOYRL9DhmgM84xgLgOLRazTi+yug4G0O5OEmayjiA2sM4Bi7iOJS8FTnT19g4
UjoNORqJDDlA8uc4B0oBOUUiHDmuKQQ5OSb5OJEwCDk/0C85mZYUOW7/1zhNgNM4
4XKsOJWRZzjklOM4KYu8ON6vPDiz/Z048S39ODWo9TgxjuY4eyxXObzhOzkTh544
SoH/OLxRIDmW8g855kYwOeAtMTmKEwg5IAGqOO4rFDm4yQ05JBXKOKRxrzjvj684
pzL4OGQ89zj3iAM574a3OAYwszjnDAc5U0cSObI19Dh9+Ps4o4XjOIrnvDjZGdI4
st/OOFHkAzk//uU4zeHzONdH+TjIV8845MMBOSIJGDmhbPI4sFaDOKjoyjhxkQA5
Y70XOagXGzkJT9Q4g6wAOQtDMjkfIkI5SKbyOD7VyzgIR9g4KyQAOS2Yzji+Nds4
+jnrOK9K2Tgvxtk40ikGOdz93Tg7e5g4AfrcOLlzrzjeXgk5fQYBOXkrhjgF+dE4
4j7yOHu42zj98c046qG4ONNWzzhOpJ84tXDcOJQzqjgn9Mc4kcLIOFTRsDjHKok4
UdHdOG534TgiK9E4uLvtOKZzDzmVKtQ4BeTQOMP3+Dg/bcw4Wo3lOOGiDDn5bgc5
MesIORXE6jheldc4geDSOEyFzzgsQck4qbbnOEvWwDiYB7M4ND8FOcj6GDlqeOA4
QlyxOAabvjicZdA4D4fOOES1yjhJ2cQ4GtXROGOT7Tg96gc5A6ACORD1yTjegp84
QODRODSR4jjVOcI4kEzIOFifqzgXwqU4KnXEOGVyfzjHN4g4CEiiOIrRnjgEccw4
5a7+ODPotTgqS8Q45gjPONefyDjf06M4LtasOIRGZzipSpQ4OQjZOAM0wziRVTI4
5mOfOP5w9Tj6jsI4NC3VONEXtDjlk9Q4OqLJOLsAujinNL44A7akOBXGkTjK6pU4
86XNOHIPsDgeXV84DJvMOLK0AzlYhsA4ECtdOFLggjiv0WI4cZRdOIJkijiBIuI4
aGwAOf8M3jiKoMQ4U/DDOEXs1jjLS8s4h9ypODgctTg365w4
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[4]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_R_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
ohapPCpRsj0MAao9BudUPftkHj1XVPg8onP4PJsRGD0m5AU9R7MEPYVV7DxVh7E8
+0WpPHWyvTyFfc8881KkPEvlxjyLRuE8XX+0PEnDTjwLYps80oLFPA9stDyw4LQ8
4Kv0PCt/Bj1Lf8s80EDXPJJhsjzi5JU8Tu9xPL9MUzxbcFo8b/OiPDwMmDz26p48
5SiZPFz6WzyE83g8W12HPJlBjDxu7qU8CjHzPO3CBT3sUWA9pinpPSaoAD6Ojz8+
g84cPtGhAz6CEAc+bPALPhwhFj5ahFY+Ybq3PowFMj/nVxA/pIaCPgqo5j3ZvIs9
toh8PZuTVD16bWA9lkbRPR/rPj7YlSI+MZHKPd+/ez2hnBU9BSGIPHrImzwz6cI8
tGaEPRxvRT43jkw+iLraPVGIfj3RlFM9E0QtPf8nFD0NIz09eUz9PNU9Sj0LM4s9
4GOdPfN8tD3YS5Q+5YydPnhaBD7bkZw9AI6pPVMPij1fzzY9t4IdPeHTHD1wsic9
shiPPX+uhz0qnHU9DiVWPZ1wFz2Gs7s8fA2mPHBzgjzNSDY8NjZnPLTwLDzjzyk8
L45DPAliLDxbu7Q7xeD2O/HaPjyOElI8QMb+O0gD4TsXlMI7dBzYOz/WATyuq7Y7
BzTyOzzEFTzVFcs7CoKkO+q01jvOPOU7cLLIO025WTtmNZc7XWrUO0sZEDz5oAM8
yZ/UO9OpzTtZOOE7HRe2OxSzqDuJl+s7fE3LO7KutjtSXa47pjuiOySykjuN/a07
ZPL0O3ahwDt52X47+O3nO6QZHTypKO87GMy+PFeYvjyND7I8JQoJPSqz6jwmYY08
j+X3O/33qjtgSkU7oAl2O79jrzu+qzk78y8cPEZlpTyrOAM9c8rXPHlMTDxIiQk8
QGQHPE30gDu9/Jw7rSZfO+WspDsH+uc7OPTBO2LxXjuG0Tw7qro6OwPjJjvHOX07
4/tkO/8uLzvfiXQ736GSO0JHmDtyOUM7VLBEO7feOjuw9E47yFNSO9waTzubttc6
NlrbOnXZMDstrno7zX9TO6ak9Tqcfzk73IRqOzZbPTu1Kjs79YLpO5C04DspG4g7
kEJAOyylGzuoYfo6x9Y/O3/8JjtFFSE7MvQyOyfeSDuDyzI7/mhKO8kZBDtH9xc7
SQfqOrFJOzubSCA75NrKOinSBTtJMic7Sm5MO1USJjvzIh47wiU6O4GTPjsqeBI7
G7uJOxv9njvkiCU7DgU2OxztHDsRx0M7OawZOxBR3jolqdM642EPO9TYTjvQzzY7
TxYIO1kQJzvQViA7X84rO+Ag5Dpzmd46Vu39OknuFztXKBo72yciO2NA5Dr7avM6
ZjkQO9bnGTsxmA07YIAAO5VUEDsxZN8684YCO2JeUjuw1mI77oMOOwk7DTtENKg6
2KQFO33MIjtoBCc7AGDfOjRR4DpBpt86dvLwOnNaKzttTho7uTr3OuTUwzotJ9A6
9Q+7OutR6zrM9Bo7p4QaO8fE/Dq/LMo6oSXLOn3d6DrthfA6C5PQOs+1zTr6WgA7
OlHBOl5TlzrwuM46KHUPO5QvvDq2vAY7FHrSOu/P3zoYJ7Q60kWBOptLyDontf06
2l/rOjIJ5joPHAY732kRO5Y8wjrs9pc6df2JOvQptDqadKs6NTXbOhqWAjtRoSI7
19sPO7sM7Dp2yYM6xbqgOo58vDr6tdI6QajuOpfYCTu/pew6ucXdOhcu/zp2FMc6
3TmyOlJh5DqI37U66DWuOhjAADuJNyc7weYIO0FArjqrA3s6BNHAOieynTppx7Y6
f7LNOi8+2jptcwM7utPKOiBCnjqwJeU64EIEO2zz3zpIVKE69CuvOgDj/jq7Lgg7
GYv0OjJN7Do1lac7uaw5PCh2MjwJc9c7XCtFO6mK6jp4CdA6jlSmOohr3zpapP06
DqirOmrJkjrChsg6bhyGOlYZgzqALKU6U8inOofCrTrg3o86EStPOuSVvDrKeLA6
kIR7OjQmczolkHo6uS9qOjuDcjqe9Fk6ELZXOomybToLi4I6w+epOteVsDogVc06
oYWVOvncxzqjXKk66U3IOmsgqTpZW4U6lXGaOn/unzp3Tkk6cvNaOnB0rTpi95o6
x3BmOpy9nTpai1g6VVzGOjttpjpRp846V72nOkcCoTqzMLc6xyerOgjERzpF8Fs6
HYKbOp+xeDrrzlY6tNpuOmVZZjrhCW86swKCOvWzgjqGT7M6n9nmOs/0vjpR4Js6
q0yXOunovzrlp6o6faGrOgAcPDp3xFk69lyAOoh0XDrOYIE6A4WIOvd5yTpZxtY6
8qyvOrUmoTrKVJ46JQjWOrq5oTqJ4Ls66drEOn3EdzoZR6w6KXC+Ol12ozrcXkc6
jr9TOirAaDomy4M6ZRiUOpABpjpzuao6OZ9HOoqjfjo9H446gL5dOjq2KTpFhyw6
f/C4OkD3kzoM0XU6NU+UOuXrkzoArZg63i29Ohj8hjpaHWk6CVRoOsE+jDolH5I6
aNiAOjmZPjqp6Zs60puBOsJJYzrLfKM60vVtOuw8JTqoUlU6VdxmOo4VEDqlY1I6
sTVYOh62VTrm/mE65fqBOrAcjzrXPYo6PWCDOqA0njowRkg6VBkpOt6WUTo9WkY6
EOVZOhhVoDpEapc62O9cOjbIYDr+Vyg6J4umOQ7GDDqapmI6GPCqOtmlozr+n446
ZBuCOh2RjTondUQ6fSYyOrnMbDqJ/386/DFuOgMgnzpDdnA6VfA0OlfRZjqxTYM6
FPJHOr2LZjpTJ2k6rOqLOhXFbzqwwTk6x4xSOiWHfzoxz186I8haOgSOozq/q4Q6
8W9gOqBcjjpb3HY6hEdsOgzIVzpsfS86GY1SOobehDpCv4M69Uk7OrcnVTraxis6
weBdOomdfzrgyak6hyaLOqCZFDr35Xk6BZhhOgoTfjrlSoo6qJsSOgk8KjpoCUo6
YfNHOlBcgjplyoM6RqAjOu3GHToTJis69LBOOuumZDrtR006F29AOpXLaToliRU6
6gFMOj+PSjqD9O859ScHOkMHVzqcf0A6TKUxOhdeODocjjY67D16OhcKFTphauA5
RZwbOjkkDToudyc6BERVOn1WWDoD/mI6hHh5OrqSajo1fXE6BYlAOt9ZLzqNkGo6
Eh6BOo2phzqy82o6cDAnOq7ESzrWBlE6Ob0aOi2/HDo3nUI6EyPwOep0Mjo49HU6
zZWCOogoGToliYQ6sqKcOsjkfzqdvDw6UrQKOiPMIjqOQTo6Xt9MOnFZcjpJ6GY6
I6EcOlW8GDr/7z86lohUOlclJTqE3Co6ETfkOeUDBToNSQU6s0xGOk5eXToiHGU6
cLpcOslEWDreZ1U6VI5aOgAHRjqeRz86/14nOlSHHDoInl86+hlWOiAVKDoRYjU6
tZFKOr3AQDoauBk6v3tJOgJsOzoezjY6iIEsOhqpUjqY0y86F+UaOqeNWjpMaFE6
Y0A3OrDPHToDMBk68esYOqLwHzoUVCM6iRghOnw3DjpsA1Q6quVdOpdmZDrHT0w6
vC4bOhglFjo54AE6sTY1OmShVDoSYT86sxshOlXrMTozQ4E6+yaIOkuqNDoht0M6
IwlfOks8LjrGwj06iVw2OrrIJDocEjE6v2djOpUDbTqH9EY6smY/Oj5/JToou1I6
KARSOngIMjpmwGA6gUEsOoyXITpZyQ46QbfWOewZrDmkXOQ5L8oiOjVPNDpWwCM6
QVU7Oh6AIjofQkQ60jt/OjuLYTq2Bzk6eG42Opf8RTrNFTs6EQAkOv6YXzrivU86
5ZckOim6NDqRPx06r4YVOvzuTTrB2FI6JdIDOtSZOjodjhM64eUKOqIjLTo4KCc6
mXzoOSwYCzoKMzs6wQdQOtVzRDqadUI6rTYeOkyjkTkba8M5/frfOSDmCDqsiAk6
MBg6Ov4zQDqHZCw6a7BBOpzRJTpFpCM6WxEgOsmRnznMMdM5Z4UfOljIRDobXU86
/SI2Oqye1DnXsjs6RsJSOrD8RjrIQyc65a4MOv8kPDpIPOI5/DwAOtJfDDoi8ys6
5eoROi8+ATqvYTc6NBM/Ol9FPTpBjTQ6BEkfOnUs+DmKiqw5NaTtOXK7Gzo2aFM6
7MVEOvY4Azq+aLw5ZIoyOi2HKTrHGtM5lJLIOZQ9NzpSamE6weNPOqZUIjqSFhs6
/6wMOlt2BDrzQA86e3pEOu5fbTrYGVY66kmoOQsy0TljDuI5le/rOaqtHTqpRCM6
m8z6OWwPJTrMXiM6wMbwOcIkCzr7EAg6g0MpOiRVPjqN7UA6g08eOhCEajrYKjw6
TYYFOoivHzqxhgQ6/q4pOsJ9TzqvH1M6UxkqOvzeBTobbBA68mu0OYYgxjn2QPU5
YBEGOr1MJjpqJiA6iqETOgF7GTokciQ6nhVMOjwxVDrU20Q6UsBFOt9hRDoMfig6
TAAAOhJGwznb2RY6NzzoOZnzDzp17SE6rUbhOd1WLTpoTDI64mEAOusP8jmtU/Y5
OhAmOiLDOzry9zY6K3XkObYI2Dn6yk86ns42OiNTvTnCNPk50cgAOmfeBDotXEs6
qRA0OrPV4Tk5Gso5kWoBOhJO3jk3rwE6J/EHOkM01jltmfY5HVb3OemFCDrkUuo5
UNnKOULfrzkJPpI51nbEOd0J7TmctTM6pT5JOm2AFjptCAg6GRbqOboLujnQB+Q5
fEn9OacTtTl+o7k51xSTOd+/6jklVSE6y6UmOrRB9DlgC6c5t8DZOXCjKjrKtwY6
vOrLOUJaADqdSbk5xz8OOsJ1BTotUqc5PuLWOWPWFzpKO9U5igX0ObIVyjlZ+yg6
VQUuOnhO7znTwx06A2QgOnUiEzrV5A86M3wZOjjOGjo4wQ46VtUNOihnITrw2Ag6
uJIBOjtJ1DkbBN05QS/UOfgO0TkL8aU5t1qtOaF7CDryzhs6Mn4kOssd4jmWILQ5
yNvNOUgF+Dn/6AE6TUHYOStPzzmHZ885YzL3OcPz/Dl9rsQ57EcpOr5G/zkyubc5
+knVOdHkDjqSWcs5lWA0Og3bMzrp2TY68tfKOVRiFjqdCwc6Sor2Oawn3znh4Nw5
i+AFOlXH2zmNSVQ5lXyIOdQq3zn+6gY6xAesOVeXxzkdfR86wHQgOgh3+Tl9zKU5
qzmVOQUd5jmjRtU5ovywOYN2IjoDRi86tWkJOnFohTkI7PA5d0EOOmIg1Tl2Vec5
wNz7OWgr5jlMj9k5nl+tOd33tDkrbsU5tQ3xOX4JDzo6bBc6/OsdOh/lFjoC2T46
JhUxOhsQDDr2Yw06mTD5OfcNsznM2O05C4gOOrf16DmIMsc5InICOor3Ljq8QTQ6
C3ozOnXsPjp/DRs6HFjHOfFRyznOGPk5JBHiOYejvjkhMI85LYnVOTM78zl8N7A5
Uv20Oac59jns5Mc5vtKtOe/VBzoi/O05Y+ruOSZsoTknEMo5w4rGOVWFETpqhs45
AMOXOTCnvDmlBp859x6/Oeh49zlRrdY5wt58OV62lTni/4I5Bvv2OVTbLjooYds5
STrVOaYn8TmqP7o5g5LDOWexCDq8zOw5UzbjOaWr7jlokAg6H8TMOZXq3Tk4ego6
edHbORUS8jkEB8M5s8HOOeahjTluZcI5mDOrOd9c5TlGHuE53SfPOX800jlBPyo6
HbAYOt+d/jmTSuo5Jdv/OdjsPjqMKhM6Soz2OVTbBDoSh6E5IHpiOV3TozljcM85
SfYMOve+qzmteac5PyTFOfjeCzq7Kfc5RunQOcyThDkip5Q57WuCOY5KcDkwKJc5
EH6aObhOlTnl5Zg51YGROUAf/DnXJf05s5y6OaJTFDpe1PE5qu6XOfMVRjop1Bw6
01fTObTo/zlJiBw6UGg7Og2xFzpvBQY6nNq3OdmQZzmuGe85XwzLObdK8Tktm/E5
I0cCOvH49zkAGgg6wEO+OabkoDl1Sf05QZi5OWxMoDn2n845ET+7OR0qpDmQ8SI6
dHHrOQFUpDkb79E5YfvuOfQwuTkv7eA5pksPOia87Tkv85g5aJq3Odss4Tm7aNU5
gmCLOTrrnTkGxt05AjYJOglZCjqjpws6f/cOOvkrETqq3Ak6qFkYOgXzCTqmXPE5
0FraORq8BTrDA9M5SRr/OXADtzmJuYw5KDKsOUro5jnVNao5hjPmORsXADr0bQQ6
UY3qOcnxljkqbfI5PC/VOTWnzzluWeQ5uxDhOcSevTnRRqk5BGabOQrN7DmIwao5
ltyeOQTn1jk5y9Y5+X+mORjMmzlLeIc5LUXFOZYP3jnsXtM5bEOfOcXFujlcsMo5
ucKsOZcqxjltVrQ5m4yxOQQBlzlON5Y5Wa5sOf1fYTl38ec58BUEOr5jyTlAvKY5
vKwDOlHT+Dlfu+Y5yc/FOV5SMzkQIJs583/COWE0mDm7/oE57kSBOb8+kjkct6E5
bZPBOXadwzkymcw57dW5OfX71zlN3Pw51mUCOizftDlQw345yD1tObMvVzmXs6s5
/SStOZ1a3DnqJqw5VKCXOYbaDDo0ePU5mOu7OQzOuDmzTIE50AevOS7M8jn1Sv85
gPP8OfEtrzkLW8Y54V2QOR9EvDnjKc85ClMDOhj3qzkkQ445BIyGOfvKizk8YaU5
KQuIOdPcRTkdyqc53s3ROT8arzmk66054U+wOW2ekjmo1145gZHxOe8hCjowhEc5
8eOWOSRgyzlaEPY5bY++OUTtqzndBsE5f3eZOS91ZTkwlrA5evGeOaQcqjnFM685
7pOuOZ4zxjmtZLU5ovaxOdSu8TmsbMs5AVmzOXY+nznyWrY5/BChOaAsYzlO3IA5
XhWcOT06hjn2TME5bLMKOsr93DlOa605VjymOUWF0zneLOc5
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[5]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_P_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
QEh5PbtCBD47naY9plpsPZsY+jx5LSo9v0QePWkS9jysxPk8B4AqPds5bz0Vek89
Q70TPSrSOz3q0ww93iDSPGyfFj3G0rE8jpbkPKILyzy6IOs8ZhV6PcVtpD35j8k9
j3sjPgr4ND5wKR4+NtYMPk1+0z0prZo9lNWPPevpUj2CrGY9Esx5PS6dMz3MW1E9
ZRBdPXOVIj1LQmo9OLxrPdBnGj27E1g9djdjPb9Ugz0FBpk9HtGrPWaykT1olpM9
Xn1yPQJjrj0OMsI9sjfiPdDnvD3yF8c9f3vJPZ0V1z3OENg9rS7QPdixAj42Jg0+
7RCNPkKyrT517Og+JF2HP7/BAkBiYu4/isubP6LeDz9rjcU+dlmOPu7uUz40lzo+
z4l+Pnotlj5UDVQ+W1Q5PgssEj75OZQ9tqFGPcSyjj0uTqw9+mkTPqo3Rz6Nr1U+
Uf6hPl9JcT93tnNAPVaFQAtWrz9x6TI/E9nQPpE6Dj8R2AI/LzLqPrCS/j4n33Y/
BlDJP5HJyj9upWw/l49kP66/QD/m+wI/5nq6PvIYVD4XEF0+wQkePnWlkT1rics9
ZJK7PdUmjz24xLI9/eu1PYKZkz1WSHM9Je1OPYWaYD1J+Y09x11rPfD0FD2Y0Dk9
W2YfPcQFDD3/ngI9sBzbPG3Q6zz1uwQ9MvnJPIgYvDyj5tg8jquaPJrtnzxGPag8
p0GKPGwRnzyylrA8FHaXPDocgzzCu2I88IfEPM0tmzyDb508QTq/PNzrqzyDQTM8
qlyUPISpnzwXVLc808LnPBvu7zxKpSw9gkHJPR2hxD3I65E9vwqqPUoIvzwVgVQ8
h9kePKnRMTzfwW08+S1mPN9xizz4BZw8DX5gPC2oszwdAbQ8P0vBPBag3jzGujs8
/7yDPHZTbTyt/G485fQzPG1iijz4zOg8J3vVPChebjzlKkE81bRKPAJHiDxV0E88
lAMSPEUJIzz+OJc8XhLAPLMKojyt8IA8QkqBPBcpYjx5dx488M09PKFQGTxGnRY8
sIclPC/0EDzJeQM8+cAaPFnsLzykl1U8BWkQPAuxtTuJv9Y7r2WvPIA0xTxmgSk8
gysHPOdTPTwR7N87oeIRPPirMTz79ws8GGmhO+dRAzwjFAw8OW7VO3ox/DuhDQc8
b/n0O1OMDzwEfBA8GHmgOx6sFTyNEww8kQwBPASO0Dtxn8Y7sHvvOxPv/Tuqo/k7
3+LdOzwmujs5q7A7M7jnO1t2kDv8VOM7okmQOyyu3DvB6sM7rsvAO3nQtztpXJE7
Ws/XO+DB0DvFT5g7q6aiO6Cbrzvmk4I7lH6yO/zIuDvSlMU7lE3LO8R8fjvbUYg7
v4KZO2nzvzthT8072AHiOwxWyzsyy8U7ZeWnO0JXqTt/7/k7W33JO8vvtDtw1K07
i67hO9z3Cjzuk+c76oumOyoNsztmTdU7DIDZOx6kyTvCi787UVePO4Mthjt24ck7
cWKsO+5XbjsEmZM7Mr9VOx9rjDta0sM7SkDGO3Oi3zvWLPE7QOTtOzTHuDtgHoI7
0eaXO7Q+wzsS6qA7G8ysO0trrDvwxb87zNvaOytcwDsN31U7rqeJO5HA2Ts2vtA7
MLWBO39gxzsjj8Q7IlqLO8lYsDteEoc7Jg9KO0xP0DvcIMA7eeztOyei0DvhpZg7
S37OO2eDvTtajJk7IKaAO0RelDs9dbs7D73FOytMpju72bs7ELvkOxNB7TuTob87
nK8MPDoG8zvCtsY7DJrIO4ed4jsYyPU7oyvYOyBBDDy2NAg8gosQPBcY5Dsapek7
z2wlPKs1FjzqEBY8eTA+PBMaVzwGeTk84cQjPOUKIjwoy4o81BCIPMAvAz0O1RY9
PZ0RPUyIJj1pJvg93/+PPuZOlD48ISA+RQN5PTRT2jzJpss8+Q+yPBqxoTxhjmc8
mExDPNwoVzxcTGU83C1PPJA5QTy/Kjg8ytcWPLwFDDwsVRs8nWrPO46ymzuZB6U7
FdCjOxOudTvOYbY7zDK4O2Dchjt0sYQ7ZUCBO1yeXDuEmnQ77eE+O0EKETtDL2A7
Wc1FOxiQGjs+EhQ7vOIjO3ESTzvbHx87FLo1OxzbbjujFBk7QjIGO54/TjsR8SA7
AGcWO5tCRTsggQs7s35CO1c5hTuuAiU7xj4EO/8yJjtB4CA7E3AjO23QNTtx5ik7
MxwuOygNIjs/swM75UcXOzu16zqPFxU7QJUZOy+y+jqqlyY7CXZrOxHIaDs5iCQ7
C10XO5pqNDuqDA07NTUiO31ONjucnOo6wzcDOxAiLzsN+Bg7rFYbO/UVETuI9yY7
0CcjOwTk5DpnCRw7JBsJO9v9MjsC9oI7BHauO4dhgDtX0UI7AI0oO3COkTqgMNc6
A4neOmxIFzul8iE7l2adOrG73zoU3wM7WsnGOv4urTqSHtI6VF7vOn4SBjs2wAQ7
AeTaOq5/7jrsUL06fpLCOrfICDubRQg7PNTMOqAo/Tp8f/k6yQACO7LY+jq7R/o6
Ua30OqngyTq5+ho70AAaO6qtvDrCxo468FXwOoNpEDvBg+Y6U/W5Oru3yDrmHKw6
Mb/FOpzD0TrN+dg6zsD+OoBo4zr2W7M6Z72bOrV+qTr8haw66zrDOiDFnTo0ooY6
tD+4OuhFqDros4c6zfS3OrHbuTqHlKM6VP64Oq5ptjpGs8A6L/miOrC2lzqtrs46
X8S5OnwCATtIC6I6q/GfOiFDnjoyw586ZLCbOg5ckzqoFFA62Z6fOtrrgjoyzX46
YlybOpZRrTpTSrw6KiC0Oj0t1zoGHqs6pPu1OgfzrzrY7b46BJGXOgXYcjr4F5g6
RffhOmStujoV/KE6YZm3Ol691TqTh9c6puqxOimjlDrVhT06mH1XOoNx2zq7i+c6
sC6JOpZxlTprddY6tLaSOtpwiDrV6eM6cCjGOgj1iDpHVIk6zKCKOuiDpjo5EZg6
pbCfOqeilTr0KxU6zzRWOmYZmjq/7586guFYOgkYNTqyzqM6zRilOvPBhDqii4s6
p990Ol8dSzplwTI60j5cOpYQJzp1cKo6lVCpOmBhmDr6E5M6MVSVOmnkmjrYLYg6
EouSOv+HXTrPx0o6o9+COsbhuToklbc6lGFBOqp9azoEQ4I65f2SOrGoiDprSdY6
qie9OmNgiDoUad86ANHSOgYwwDr1z5k6RH45OpwojDq+hHk6lVWkOu1QwjrppZQ6
gLaPOmXcRjr91486fxmYOmcepjrolHA6CxQrOgfWSzpl6DA62XdSOrykXjpk5oA6
zCc4Oq2nWTpWn046NGg3OoyimDpD84A6R8h2OnEwgTrSE4w6U9i2OmSxxDr4dZ06
QzaaOrH8jzppJBI64WtBOgNNdDoN20Q6OYFBOjtbgDrMJp46G09jOgoSOTooN1E6
d2RIOnirdToKpjg6nGJPOofIbTqULaQ60fZJOoSoGDoeOjw685goOngy2TmSV0A6
/d0xOg7ATzqtEjI6M35KOtR2VzqucxM6sWgaOiiEZTo8yKk6dbZjOpntTzrchh06
O3UYOiLIKzoxoUY6xaCNOk7xhjoFxSo6aTJnOuzihTry3XU68MJnOrZgaDrGHjk6
29dVOtAZJjqwzwo6W7Q4OlOwMzrPWwY6PV8eOjCnEzrJ+w06bbAZOhumRjr/tFQ6
xJogOnEUCjphfDQ6vYfhOb08YjpAk4k6Zm5IOnKCTTrFdlA6eq9JOqDgWTrciFU6
gnv3OUWmFzotbEs6tmMpOi6zTDpeylE6Gr9sOgc4LTr5CSA6TbZbOs9rQzpXHDo6
t21iOpffNTrhjOA5Mgl/OmgRmDqo94k6R1c8OuvbPzow2lE6oFhAOoouRDreYhk6
f5gTOub1Cjpwpww6s3IzOrMlXTqwDT46LIkROvrn/TnEPDQ6IsUtOrJjRTr6dBI6
bcgROpJ9Izo3Txw6VZ5VOryc+TmMq/I5bgAmOivkDTpCySI62qwuOpOvHjpP4D46
cQA/OsNuVjpYQD06O2kTOpK/Xzou2oo6b30VOsuFEzqCgRo61rA4Otu0UjobV0o6
f7YpOiY0NjoDYyI6aNUiOiY6QzoG/zU6dUpeOh5VPjo5GhQ6z67jObKmwTm2NAs6
JPlMOvoEPjrDtiY6hgEhOr4QIzqZgkU6lDYsOu/4GDq2bNo5wZkHOnUBKDr5SAk6
iSIkOvk/GTpB9Tc6pAhfOnL4HjqXsdg5AuYMOkeVCTruWfk5/agWOsaYEjpjPyU6
otQ2OqckEDqlCgs6tgE7OrfnLjpG8xQ6EoX8OQpm2Tna7Bg65+jrOXyk0TmLOQE6
YbkqOmB+NDof9/Y5fColOshAFzr3ROw5CmL3OVo4BjqPOi46YUE7OkdKMTruXzk6
yAZCOpNhLDp0JS461+cyOpCbRTqW+jI6C8c1OkGkRTppsEE6U0cLOuXkCToJsdE5
0/XIOZi33jnhtq45bxXYOUs/EjqKe2w6PHhHOrYLCjqA6/856KYVOlHuBDrP+jk6
Om0OOi9tIDrD3y46ldHoOQXVDTo7qjw6s60/OplyrjnNqhY6tkkhOiefFjrDzA86
Q1kvOlgFHTq12Pg5D0IGOoZk8TmiMQM6OGITOsjoDjoJyBY6n/gPOlWs1DmlSIM5
U+/kOZjLnjlssdM5x7jkORrlwznv1+E5a9j2OZ6N9jlGbRs6+V8wOqjj9Tke3yg6
Ps0TOsu1+jkTnVM6YIROOjNy6jlCAfk5hS8ZOpuA+jnaCAU6FwsKOnnTKjr8XR06
csTjOWGBkzlJceI543sQOtbhCTovrzI6ItcoOswo7jnofQI62NEyOoBDEjpwwAE6
3kYQOrgC6jmomlw50OiEOeIU+DmHy545V02bORmU4TmhfR06t+sBOmdZ3TndqO85
BCnkOblSDjpYZDQ6PyNQOoiqPTpjjuc5ySusOcxIpTkNhPA5nZXlOWBp2jmrhAo6
54S/OdoiuTlnC805BmraOSFu7DnfHiA6rigWOsQjBjpqEAQ66WnXOeDQqzmJodI5
sjXhOSWaCjp08xg67+MMOhZNwTkmFqQ5OXWWOSO1mDmzVrA5ABHbOQXxHDqRczo6
PPb5OWOIqzmhBcs5QyPQOeNpBjovyyQ6VKr+OchsAjrVZeI5/vnNOfTvjzk2nBQ6
F2czOi0nBTq5Iuc5Z1nmOeek2zkdSd852rbDOdkNgTlMKQs6GrcUOvQA+DlWJvY5
yXH/OeGf4jl2BQc6mHQAOlSrrzmZ5t45hm3uOVpN8TlGRhY6VPPFOeki5zmkVwg6
UW4AOhQP7jnjeMs5X/CVOZf1rjnuhNA5ct+WOYiqhjli8aY5ovmEOaXVmjk+7qA5
+6AHOrsyFzoj8cU5xHGoOXaSBzrq+L058kLoOa4J9DnU+vw5WwHyObyD/Tlwj+U5
0ACSOcZWuzmMsO45aT/mOVAiqzlq9cU5x9cUOiTCCzroJcE5lcXnOQEl4zmQ95c5
aLO8OSBB0jmks6I5qYyZOY0nijm2B6U5emuxOVhLvTkwK/A5kdfLOcerrzlscfE5
eawLOq9R6zl/v705yfDNOUufzTkFDaM5cU6bOa59nDnge2w5XZuvOeLnlzlN92M5
kDCUOQUoqjkBiOg50+bCOa3/vTl9Ru85jcXmOXDexTmIytk53fPjOaWqmjklyN45
LGveOfQusDlQA6k5tVyIOU4ehzkWB7c5iAmrOR7pojl0BoQ5kE7COSepuTmoato5
s1zKOenTgTnr4Ys5VqHjOR7I5zmP4vY5L3vuOSllmznnRso5/dqeOTlrrTmLLeI5
d1mkOU0n8TnQc7c5pWDAOQh2mzk5Q5I5bxqmOR5u3jlYHdU5r9SOOTIZmjkxcVw5
r+60Of+1qTllYbE55bSIORC8mznweK45HguYOVDLVjlCSag5tjuUOZDSmjm0sps5
Gc2oOfjOvTkItq85Wzm1OTu6zzlVTso5P6PPOXEY7jlutIg5eBsKOuEB5DkLSKA5
2OOnOWetwjmgqqw516vSOTPMwDlwB+453p3VOZCywzkRyqw5UAZ6ORnpcDlUY5E5
xy+qOYRshjlqT3g5o2KNOdx9lTnq9Kw5aa7VOWuBizn2M6s5GrOjORoRATqyyyM6
bPYGOpMtqTl/MHs5c72rOVmigDmOnTM51U+NOfUdrDm8JJU5fPyCOU/huzlHVM45
vPraOQomtDnUGMc5TSPnORzvHzpKWxs6r1HGOaDuoznwUmw5z1weORFojznu35c5
zojIObN76zkW2tA56ZT7OSMu4Tla/+s5YefyOYyNvDljcas5Z16hOWBDpzmvQsU5
wIvbOYkOuDkusqs5iO2hOW9Jxjn/jqU5lXCQObjXfDlpOLQ54yWgOdsLhDkSoKI5
dNGMOW2JyzkNXr85qLiOOa/RwjkRWKI5YNqxOWhRpzknsYw55v4wOdTGhjnS3pg5
B8KPObR6nTnwaZM5B8SaObkuazkPM5A5w1uLOfXDnDldapo5svCcOer/njnPM6w5
IpTQObSamTm0SY45A/HEOQaEtzmF8p85QIWNOfZPiDlHNY85SQmMOShBfTkaqoM5
9OWRORk8rzkGEa057NXDOZn8zDlJ26852X2wOe6UcTmW8Yo56dKBORGmkzn9P9A5
mgTBOdH5gzk4Nm45inyWORcKlzlydYw5Bk/ZOYusvTn26kc59P6UOayIczmgdqA5
LfuvOXTl3zlSm6Y5Y/KXOa9nqDnKWM85M0erOVvvgDkBa4E5MMuyOR8euTmBMJ05
8W+ROV8Drzn0cLM5rZmyOZSylznw8K05cfiTOfHgxjnxbaM52GJ0OQ5fojkyB+E5
xoTGOcnCnDlWQ5s5fAaROUSvlzkKCJ05P+WMOfCfkzmBtq45
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[6]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_Y_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
TRJMPWN33D2vyAM+sV/9PdoSkD2QdWA9wveLPWlrhj08wV09BXw0Pf9/3DxUz+o8
50zfPJ9tCD0wExk92xJRPQsgsj1Ckbc9zOCsPaJJnj3ZU4E9Q2/FPUvI3D0d+tU9
SSoBPtJm2z0W74896dVBPX71ET1JHok8lZYoPHgJcjzGKWg8Pg1nPMoZCzwFChQ8
qyMKPOYeGDxGGCE8vgQ5PLc0/Dt98Qk8C+AAPA0jJjxsgT88Fyo7PIyPYzzAi2w8
n0m5PFYbAD3vHKU8QwFePATCOzwIvxo8Sv4uPCh0nDw5KoI81tofPMEm3DsSiP47
7y4XPJPJFjzUcRI8AHeYPLuY+TzvpNs8IElhPGKQ0jsSbdU7rMCpOy2//zspkiA8
hbKLPFipcD0fqL49bPjEPbpGgD2An8Y8xMCOPNiIoDxx7L08XDCUPQFQgD4eoXo+
SYWePTdQFz0VabE904C0PYMjrjzyYgw8BkneO4Ui1zsZsWg7r06SO0GZxztdTJE7
txSOO1XZtDuZfNw7fynAO8C+hjusFKc79IjvO2lYFzz0cTg85lfbO/GydDuzirc7
bCC+Owy4rjtqrKI7VtjhOzIA0jvN9nA7k6ZbOycMzzvP7As8Vj36Ox+upTuGtAM8
YZUMPB3l0jtcVbk7MA+oO+l4wDss7B48EXwGPK0mEDwndSo8IiPxOxRO/TsqwCs8
Or0YPFusCDwI/jc8V9dZPGLJWDxFqYg8T8yjPAJLYzwPw4E8cme/PCuGxTycb9A8
yCb7PDUiEz2srVs94tpMPYAIST150qY9aeMPPjQhuj7B4a8/c8CzP3vF2j4dQEo+
m+HuPaGNmj0+LMA9Zm6bPR/WIz2InUU9FMcAPZLJHT3ZjjY96Zz4PBeJwDz2lnU8
FOexPHTmrTytZZk8e9iQPGKoijzSaYE8loi2PNwAmTyrJbE8sZKfPLY0fTz2t5I8
H2/GPAB92DwtA8Q8jhvaPCC0vDx9GKg86pL5PC1LCD2K6No8hC7EPHojsTzR7KE8
Ic4ZPVRrCz31EPY8qsYOPZqbTj0tIaY9WCbAPUoN3T2cF44+KBc1P0O4Gz/iiDU+
3vS7PTIbpj0ghmc9mbrtPHZW8zwettc8iXa4PK4XcTy2bb88Mn1gPMozPzxpQ4Y8
W+qFPPuQgzxqRU08vYESPMo/IzwvRwI8Gs7cO44BnzuSMJw7RriEO41vhTv0qa47
uFORO0CRiDuxk2M7CHydO4Mcfjt6Ro47cO+TOzlwnjv3tXY7exdBO8jAdzsR/mc7
tV5AO1AXdjvV25Q71nBjO+VcVDuv8jI7yMddO4s8ajsx/io7prAwO475EjsLKe46
r4imOi1e7TqdERw7aB7+Ojo6pzoL9906lA7yOhvdwjrBQgk7IZLqOgRVxDpc3NI6
TVWpOowcAzt3Sho72woAOxVEGzvlXTg7+1LsOmDhITvYMR07v0uvOgDvHDufIBQ7
Gu0fO5T4Ezt0Edc6VET4Oo9n0DoEggI7vIckO1RQMzv+cSg71ROzOpUVzTqwUZ06
30LOOuK74jr20bU6tgSUOkP0zDr6Xtk6py/NOlZ/tzoZ/bU6IqW6OhDnljpAnZ46
Hve+Oi6u1Dq9gPI6yvYzOxKhnjvSiAI8vmysO7ooJTuBqRg7YxEQO4n97zoq7f06
vOy/OvJ+iDqmVac6e63ROrB7BTumMOA62j6aOrbH0DpwL646NU+qOoWMuzr6XrQ6
IiGcOlzwpTo9Z8w6lKavOoH5xDoiupk69PmqOjj2ujpuSbQ6OpCQOrH7yDoACQY7
d+YLOz5c0jrg+LQ6fp/ZOvfHBjvIvMU6h+yOOpqanjohr6Q6N463OsbQyDrmE8Y6
F2qxOj1cpzqvk686vArrOg6QJTt4dbM75a73OymalTtYN/g6e8qmOqJ0tjqapaY6
3wC+Oi/N7TqSJrM6s0qvOlBMxzqHBdI6J8GmOjGFlzpWzok6vxGmOqMxuDqtqqc6
xzuQOsgsbTqDNo4666mkOiEVjjpNeVg6vHdMOokDjzoh54I6AGxWOng/nTro08A6
+2ucOsiLlDpqN146w6qHOuRL7TqjCwY7pcPAOmSvejqN3lE602+OOuF6gDqKv606
qUOXOgHCOzoe9ds68ODlOo3m5TrenrA6qmf/OpccQjuhfxM7glPkOvyinDoxtrM6
E3aoOpeEijrv6Do6LBE8Oo06RTrhRjo6NmHtOZIqfDqiH2Y6ZTY2OuVAsjqEPqM6
NTBqOrIhdToN0pE6lkByOov+AzrPUZc61deqOq0pvjqvldI6GsGrOjsopzpd/ZE6
uO6EOlZKqjoZfpQ6H4xwOpdZnToghYw65oaUOhy+gjpd2Yw6wRI/Op05ijoxUaA6
vV6UOm5XlDrFGp86fOKCOv+WXTqRcFM6J55JOj8nizr8HUc6tkAoOprYhTpbwzQ6
OE4rOhshsDoPQcc6xeCYOuoydDobVYA6fqeWOvi1bDrk3iA6sWlROiuvPDrhzD46
3qyTOrojfTrz0U46+21ZOpDzGDoL8EE6eY1TOpAijzosOak6wLRwOnoEaDqEuHQ6
U994OhW7bzqnTjc6R0PwOd6qdzrrz2467uBaOsNbODrD8k86b4RrOs2fkjqt1Zk6
U5F9OhtdPzofRiU6eUmJOhNLfDqUyIU6iJ5vOiRXhzppuqQ6H8eeOkdxLzru7kc6
iR1DOvx6iTovJuQ62CLUOtJRdzoN2H86myRQOor7IjrowGM6BXZ4OlsYZzq1Kms6
XAWDOnjl4jnHrDA6HJ4YOgYxLjr5AkM6NHUkOi/IeTooCp06cbWVOteoTDqDGAY6
iNbxOb7ZQzp5iHw66a1+OjrJhjpD/Yw6p210OkZOTTrki5c6RclSOp6aLjq2SSM6
uD0POskZejpKG0A6q+EgOvTlIDqPXyc6QaclOuvITzrObgM6qbU7Osw4ODre2F06
X9mIOkjMjTqLLn86HJCcOoK+cjrdmE065NJVOi4uUTqwf3A6n9hqOmfnYToYa0s6
rtBGOlIwKTr91RQ6JOosOlMcijobuqI6/r9COrqHJzqnjxA6RhsJOjBqLTo/yiw6
JvsPOlWL8TlutM85RBw+Ou9MUjryxx46JcQfOsniLjobvCI63o4aOiKmHzqAiCo6
iSM1OtUnMDrWcxY69SM0Ouxl4jkBOVg6dwovOl1M3zltWSs6LrNzOjVdaDo2YkE6
EblrOnSMiDo8V3Q6nQ84Okw5JTqqHLo5kMk2OsHdXDpBHik6rx8hOr9YXjqZtU86
RW9NOgxOYjp1RT06z4fwOZd3HTqyVGA6TH0UOvCrMDqSBU06Kb2JOq1FmDpOUYU6
0so+OgVcIDrKyDc6mR5FOmfbMzqp7FA670FCOn+VNDoRwQ862CMzOvk1SDrt2kQ6
PotNOkGQIjpj/gc6l7gAOgg3AzrccQw6yCbqOStrOjpZMGQ6yUY0OtRdUDpQi4k6
GZ0iOggKWDqeDRk6euwBOlqFKTpcqT06rGoqOg58FTrOuSY6RDX7OXiSDzplkiA6
S/4OOkSzBjpPq/o5OWIgOjHxLzpeLBg6wpHFOaRnJDr4bCc6k+MXOg+PQDrzQgA6
lIMYOkrvIzpAGWY6AjZVOpXbNzqsTQs6s71TOtmakToOPWA6ToYDOgTH/zlH0CA6
IXNaOjc3IjquzSg6qlYTOse1Mjq8v1U6KAAlOnU/EDovZCg6B+YYOj+AlDlU4QQ6
jvXVObQj3jlv7Bc6A4MfOvn+FzotmzM6JGw6OivVOzpNrSw6oxEGOrtAAToTXEM6
9/lPOv57JDqflxY67o8sOv5CtTm3MAY6l/PyOShcGzpbUig6z5QAOt6bIzomUBw6
hwHYOTULLDoC2kY6qAwNOsjC3zn/GyE6QWwGOii1xzm9+hI6AWIeOsJjFDrA2DA6
eAaBOu6kKDoYjQI6dJUFOgunADpgiDA6OYLoOd6X2DlMcvI5Hb0NOn4SEjoZGTY6
f8YpOvQIczppxpc6sUUlOhCMDDqXhWg6y7RbOr2cDTqksiE6qMw0Ok7GODpNdiw6
4sQIOsL5JzoU20o611MhOvsdMjrlyx06VPA8OkL6DjqPVj86L6UwOmCgCjoGbRk6
9jdIOuYkKjo39vA5rqsSOtuCyzkrKso5mnPxOTGGDzocs+g5JPUKOtQmEDofdws6
Z4kgOpqlcjoDJ1863ts1OguXOTrv9h46EL0YOmafCzqUOlM6usgzOnXkHzor7xI6
HGxIOucZLToSshs6OyoyOrZZDToVG+E5FhsWOoyHHjqQwCE6eDEJOoj94zkxbwA6
ebtSOonNQDr/r0s6cGgpOkzI+Tn9+Bw6hLgsOp2ILjpcqOE5eTMmOQxqFTqTdAY6
tvICOiMaJDrmfhg6Zus5OsJGOToDZSY6Gdo0OmIfTTpCOSc6upMJOqiCHzqSoPc5
g7v7Oe3ZBDqtaeg5XsQ9OvbeETpiri06iM8KOk6o1jnNUQg6w+sIOnefsjkSHgs6
Z3rZOXH5ujlTMcA5fOGZOXIMAjqyOCo6o5sWOmu9PToRH0U6ing3OnKSDTrE//g5
2nLaOYRMEjp9BeM5AnLUOUP73Tm3iAs6eXcCOrV4oTkr5x46snwmOsbo5TnniLY5
NebjOQR88zkq1xo6wsngOeh22DnQ9w46kywzOuFMBjp/UQA6WtwHOgur4zkUjN45
aScNOq0KBDrJLvo5BIcDOj/nATrVZOY5FFgDOtEdCTq18Bg60wAAOh2F0TmEx9g5
At/gOSLxHzopow46CEAQOsOlPzoPWWc6TbIfOnH+Gjr2ggA6U1sBOoqbJzoZ5RY6
/8wjOgVULjrZigM64zm9OWkQ+DmttRI65Z3gOcWEqDmrEKk5ynPuOYPVEzqcahM6
10AKOrZU6jmupao5cYEROgaz2jn475w5zJLgOQ3REjoqt+M5TNOxOQn4tzkkJt45
JTqYOckM+zlNjvI5ixngOXG+2jkwQ8o5tlzlOXFWBjrUU/E5h63QOZRp7Tk84i06
X4dHOtrIEzoVbBg6L+wWOiwCGjob/ik6floOOh4GijmzUZA51cUMOqgELDruBAM6
9U4GOo3iDTpJ/xI6tPYgOlR9DDpg3t85WEwTOsN0Qzq7vAk621qlOUkV/TlbFk46
JdgoOkkIAzpeg/Q5hhwCOhAO3jnHIOg5D+GfOSiYmzkd+eA5sbrlOeDBITr4jDc6
2CUoOsp/GjqLsfk5EySfOUgZvTkenMo5qbXhOc5TvTkELtQ5MbW7ORimCTpzU/45
rqWfOTbYsjkoVvk5XN0BOq7N5jlL9fg5Lr56OYPwizlWyLk56jm8OeyTwzloGMs5
fygAOhpg5zljguE5g1EIOo+GJDrOI+g5tS+iOdtUwDlu9gM6w63GOfmOqzksZck5
TZMYOv0l+zn2qLA53SWLOXctiDnymaw5BGKyOTyHJzoHEB066DPtOZjV/DngBiM6
HGIOOn0I0Tm2wq85Vly7OdaEfDlkrtc5R02zOfaLiDlF6LE5O0ypOQr5zzn/nQU6
1y8AOmQt4zmP3OM5S5HkOcJB+jklUt45pciuOX8nojkfY9Y5jP/YOTbp5Dm0kb45
y3SKOXwp7zloDOQ5rAIpOm/OGDpbfqc5IsjkOVVOATpcpgA6PI/fOdNFljldiME5
S/zgOcQM5DnJVOM57IzoOfCu5zl1jY45/MmTOcCAxTlyNrY5fcO2OSln4jloGQs6
e+4UOvxn1DmKJGk5yhmeOW0T1TkrSIk5nhOROYYf9TnggPc5yDfHOXRFsjl4LZA5
lYbHOcYa+Dlomas5KGTFOSFs4jlzGR46rz4EOgqC2Tnc0go6yVQDOiKFGDrK8NA5
haWQOeW9tzm1hMQ5w4YVOhFvJzpo8AM6e17WOVjgvzntzV85XOeSOdVEAjo41vw5
eUHnOcdroTlRFqU5i57vORDZoDmjUnc52X/TOdQs8zk7hP05kNu3OY6qsTnKVLQ5
2Q2pOQ/E6zmi7Nc5QKjAOddk1DluZ7M57sOYOXXSxTneHNs5+w7nOaDCojlvMYE5
pzLWObry2TlS+tc5G9izOZ8vwzlvS7E51DHDOV0wwDmWs685mY7OOalqDDoPTc45
oNjgOWNW8zkC7N45V9i+OTCtzzkpLsk5BFnTOWf33Dl5t+I5CRTQOS9dAjoOprg5
N26oOWOI3DmCU9A5GlwDOlf1Hzou9wk6wC63OSOimjnBero5B8yWOV3YzjnOPws6
XxHIOaBMozn5D5k5ECaHOVfOkjncdKk5eeStOenRtjnkJ6g5G9q6OfrZmTlZyqI5
dDnPOZG5iDmxRMc5CDHjOfwEYznEz4Y5ZdWEOS+AvjnK17o5S/K0Ob3kWzl8zp05
BVTiORp9+znyIqo5iAm0OZvDpjmGebI5ZXbZOQWR2Tm4sbY5tDPJOfXXwDlIur45
I4WFORgKmTmTBM85q5nQOQ45uTllf5Y5EbOcOXUBwTnf5cY5oQDMOXpG3jn6GPQ5
8dq/OTp8eDm5CpE5rCK1OdyKuzmzMK05vYu1OZ9Xqjkt5rY5R3qNOXZpvDn9v+45
8qLMOXX9pjn44Pw5uA4VOpq8CjqrQ8c5V0LXOZjHxTmnrpI5+Ca+Oe3EzzkeK8g5
nHCrOYqlvDnZ0PI53TMNOioUAzq1+sE5B5frOWpsFDocROk537g/OT0XRzkfVZo5
vDyCOS9TnTnJ2605R0XWOcsAgzm5p2s5uWG7Oa/SqzkCBqY5IBWwOejnvTlzp4I5
hvuPORzVqzmqsoo5flF9OdH5LjnnspA5PRinOYVDjTnC58Q58IuOOVnKqDlvGMc5
ohvZOfjvtzka4pI584v0OLcsJDnxwVw58rZSOf6h5jmp5vA5
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[7]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_BF_DAMP_GAS_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
ktQAPLKSRjwLhlc8eDldPNIJjTwNuZU8iQy6PDJc9jxVFAU9jKbfPIUWejwJ7Uw8
zWbTO8mMPDyDrDY8URY1PA6yqzyebXY8LjmEPNWumjyEhdE8MMYhPTvrVD3smJg9
ilIKPrQJEz5WaQE+T4LuPXWmyT28mZI9PiGDPU/wFD1L1jo9PkQxPXPABD37+eI8
KNgIPWvSvTxWdwY9wOLDPAGJlTw2lM88LuCxPABGZjyfvek7MIosPPmJjjzCsoY8
9o6FPBDgCTwt3Es8xnxmPEKdVjwVXGE8r5s9PKl+PDytTR08f8GNPOCDiTzQckg8
LzlJPKGXIjwiU9w7Itn9O50DBzwagic85KQdPHND8DusiAM8938GPKroNzwWQUY8
1lMSPDFWEjxJG0Q8fSkNPPX0JzxayiI8ZS0RPGMuFTyYLgk8DaGAPOKxnDxR+Z88
xPdYPJHWgTxwbpE8w0eOPPB/VDxL5kM8pPEUPE8dMTyl4zI8OiErPBB2ZzxcBpI8
6T1+PMTybzwBAF88VccYPKukCzzzCVA8+CxIPOSxdTyCYj88Q+1fPB7dMTwazx88
XONVPM8mUjy4nb87Eu72O0QNPTx33Gg8e88iPJiIGzw5aR48erYtPOKdfTyrXHI8
SILqO/KXBjyfRwE8evguPFmFRjxTRQY8FxMbPBPOODz2/iA8f4pNPNzmNTw7Iec7
uQwSPDNPZTw3jnk8lnVVPNViPzw56Us8SXVkPNlbgzwGKxQ8T4HgOy1LBzwE2gc8
LxY0PBRKOTwyWeI70IniOxGOzju2FOs7AMctPFQmNjz1dig8G+tnPHTyUjy0iFQ8
1bgxPK0QPzxDknA841xCPFO3DjzQ7xE8fKMEPPxvkTu62BU8FoQzPGiu6zvIsfo7
c3HpO8noHzws0Ro8L1bcOzOfBTxleBE8TyQXPGhCCTwGpxw8tIwAPHmzUTxqyTc8
CYkRPMFBATwqagk8sAIoPCuTCTy5XaM7jVXDO+59wztysSo7BtTjO3Ts8Dtkcrs7
Oo+4O6iBuTti+Bk8DX8LPPdCAjx7Ngs89GYBPJOW7zthoeI7M10TPPAvFTxzZos7
E0edO6Jmrzs+iKU77arHO0X4DzyRBBY8hlHJOzcO1TuHUco7HYzUOyIBATzmBc47
g3nLO3Gi6DsxjBE8leq4O2qBAjxZx/M75ynNOzrPADzwnOs76XLqO3zcpjuttcg7
YyrNO3W7mzttyl47O3+XO3C2xztVD9E7D8mrO3ifvTt9UeA7cwDOO47/zDu6Ou47
792GOxA8lDuyqLE7oyzpOwcDEjzf4+k7ccasO20FdjtqKaU7ZvL7Oxue2DvtPq87
hWPfO74ZyDtI3847JiDpO6HD4Tt8uK87Md+YO2L39zv40QE8HAPYO/dTuDvrVJY7
priZO6UMWjuwS5A7gbWsOxKSnjsDZlE78zx7OzZmmDu1ars7w8vQO7pMhTtliJc7
OhahOxpyZjtbe587qoeHO+qXhTtMYEk7+u2qO2Ct6ztv5Kg74GbmOxBD1TtWDIE7
OoZQOwANeTtkXFU7VfGdO9hnzzsLgNg7DDycO2ydUTsk7iM7dM6YO2rgqDuoS8g7
6EqjO8pVYTvBRbg7IiTBO5oaszvIjaM7mH+1O7xZdjveRlU77kXKO9IwlzvbgIE7
hLOlO58ndDuZd1A77jd+OwAJWDvUnoo7nT+dO4NilDuXgaw7yZ3OOyODwjuj67c7
uBm7O8dtmDsu4qA7AHHcO8yHmTuYYkQ73cdEO7y7jTuOW8c7UlHoO1cvyzti0Tg7
V5hHOxQSYzsBKao7WZKOO9JOmjsNwnQ7K2ygO6dPoju90Wg7fEpYO50kdztOTrM7
7dO3O5BdrjvtpJo7zFKYOylmtjucGJ07oQmCO/r7njvyz5I7szuZO9o0kDutoak7
hYNiOxSIgjtQAjU7iZv9OkJCPDu1GH87M2B0OzrCfjv9xYU7uWKgO4MvozsDSh87
YWRAOwSzpTu9paM7V4+HO6MXbzsNb4M7yxCVO7c1hzuCT4I7XOVXOzPKjDsS7pM7
ZuBVOy5IaztRriI7bm1qO+6ecTuO+YI7sPZ4Oxs1QjucGQ87zx4CO/wcTzssxng7
kDdjO+2sjTusZKE7gEmuO6ZyjjsNVkw7tXlHO2QvQTsW9DQ7cjVVO/xL/TrCChg7
S/UNOzpSpjstLqs7dqiGO8Buejs1QGA7gUl0OxlDdjsSS5Q72cyqOxTtlzvI5oc7
FsRKO4HHXjtAgH47SE1jO2eKVjvdR0w7QNACO7DnIjvazzw78F9YO74ZTzt+R587
uAOgO/G6XjujlnU7hRaiO3tmjDttazA7w+uGO1sLIzvorjU7gnSXOyQmXjtRXlA7
fs6MO9kIUzv/cWo7es6RO5XvkDtgnoU7RKBgO/GFLDtb7E07WLWSOyktrDvJtpU7
b3Z8OytEXDts7gc7XOhSO2+ETTvNjUc7z/8sO642WzvulR07kpR4O11ReDtlUiY7
5xT/OqufKDtnzFA7iZSCO8lPjjswlzU7BZgWO0QMhzuNsGQ7cECiOyJJhjvfaXs7
x3SKO/rgdjsBvAg7+ucNO/xWIDsDyS078glIO8BwXzuzpwk76b0RO/unIztxyjw7
9TgRO65x4DoMN9U6HMogOwlYITs0Dvs6sC2BOzcmkjua/287m/CJO92rZDsiVF87
Fr06OwTIWzsCxWk7NZJ/OwBsoDsIQJI7SKUWO9s3fDttIoI7jjYHO/nw+jpFcE47
K3R7O+sXZztuH3s7GGFLOyUCWDtrrYk7M4tIOzkPiTvRfoI7Z1WJO8j/XzsKJBw7
syp/O8BpgDtVroo7fGqpO1gByTujjqQ7JWBJO3RyTjsr01s7k04rO5rhNTv3Kks7
q0trO0wjgjuDaYc7QwUhOwfTrzpywxg7SU5VOyaXYDtVhk07Vr9SO6YeNTvvRi47
RfcWO4zkLzvGcYM7f4hiO9x+VzsxDGo72aRvO1zkHztgLDk7WXNjO1txKjspUCo7
vX1pO83gdTt6oYE7xIfDOzILlDv3hRo73dGTO+MMnjtgczA7YWFCO9X4QjtH/TM7
v+hrOz57NjvWnxk7NhdZOzxRkDsL7Jo7aHuHO2zgczt74io7wlJFO1nrTzs0Joo7
0VZ7OyDsUjtp3UE7v9NDO5PoYjtsFUE78YUxO/Jvcjuc6js7E64yOyccRDubJNM6
K0rkOp13Nzvkj2k7wPtJO2CaMDsPlik75teEO1S4TDviUCE7DrFXO3FgeTvi5zk7
nitNO5gvPTti9yY7bl1UO4/BKTuwZUY7l0CNO3dHVDtWWTI7Pw8YO0NaEDsD/IE7
hlt6O4HahDsBEzo7xFA1O3kgGju00xE7RSA9O6bDPTuCaE87U81SO5tlPTvvwUw7
q8iMO6BhTDsa4wQ7ts8TO8M3RztXCXg7fIlXOwGQVTvbelw73JwmO+eMOTui0jA7
Xr8dOx1SfDtBho07TmZxO3L/UjsvjnE79MRhO33iWzsUciI7PVscOyQiGjsFjfM6
LhEcO59XJDtKjTc7GcVFOwWANDsyL3c7gPiPO8RWgDv71lM74WULOxAXHTuEpuA6
8V4VO/V+dDuv6Hw73xpcOyYsZjuESTs7tD52OxMybTs96/w6IHk8O95FYDsAIzk7
9g1HOzBBdjucNEM7/F4UOwtMFTuukwU7yN8KO2aoKDtiQVc7h2RTOyeqgzv92Yk7
kMpRO4nINTsH/jQ7+BUxO/kDGTub2Bw71kkTOwM/LDshI1s78ISKO516JDukEw47
7+8WO2TQFztSHAI7GxQ1O/XEKjs51To7NN0cOxqTWTsFkYY7dv5WO8BOZzt1nTM7
0u0MO3UGDTu/KG47fBR7O1CgUDtAslY7Qn1sO1FoUztS+fY6Yh9JOx+VcDtEmVU7
FojmOv9dLzvQz4I7iPFvO23RTjvn8k870yMcO9SKizvUpYk73lV7O6RlOzuEX1c7
R11fOxHIFzu7Vg07LAoDO6p8cDuKSD07DgE6O0LyaDsl8lQ7TXwFO2RyOTtbAUY7
Z21cOxJ8ezskUxo7uHoEO3Vbcjv/G2g7cakjO2BNGzs/GDA7la8OO/CIZjtSixs7
ylMbO5SZWztzlmM7ECKMO8a7iTtJ7GY7D4eGO/HmgjsZ3oQ7ZxiEO+RPcjv5FH07
fg0pO7w4VTsSx1c7r/xQO+znNTsc4B47SAo0O5xiEjsLtVg7VOhAOztPNjvTvk87
XaQfO7ijQzvPoVU7nMZJOy9odDvrt2k7lGtvOx0RLDvIMg87gbkuO0PKXTuNekw7
Se1AO4QlKjvumy47TdVOOwt9hjuCq447RsqEO1S7NzsKvS47kQsKO6xzATsTDAc7
peUFO52I+TrZBz47NTseOxLf+jpfizo7TgZSO1u+VTvA/RM7JNgHO810LzvyKOE6
41AhO0pyezvV0Is7qp5WO7iDOTt0nTg77iBEO+JeUDsOSx872qAPO899dzu5nkI7
SldxO4uEMDvphAk7nCIXO6byWTuUvk47nplOOxnIhTul3V47IaN2O0PUVjsUtvU6
byRCO0C+TjtZDN06nZe2OtDPPztLNUQ7czc9O5XYTDskNzY7Y04+OzdghTtLFkE7
EmwfOzjJPjvUgEE7InflOgEnNzsIoks71KNsO3z1TjtP9Es7bVI6OwoN+Do1gBw7
Qes6O/q3RTtqST07uzUHO2aNUzvUDSY7X5ZpO6rEgDvsxXY7SnZxO82+VzuaOgc7
GNQQOzvsITtTPms7Qr5cOzKxejsSFn47+Q+AO/6dRztoZBM7vIQ4O/aOIDtrEgc7
+wm9Om50cDvSwY4767uCO+LHajtuQj47R5BPO0dAYjuU01A7QJQMOwFNOjuD2kM7
BR/lOnRA1DohEoI7J/iIO23VODvSMic7YI1TO8OlJTszDTQ7/FRhO7f6bjtnvVw7
hebjOukGHju3dFY7mwRMOxoxFjs0DRA7DpEPO0JwkTsjwEc7I+vhOpFAZDtu5R87
6voFO1eFKTtmICY7cqbgOtLpQjs9BSo7SuImO9HfFzu2pSo7ysEzO0Y/cjv1T387
3PxKOwmyuTqbkN46gm0rO4R9PTu1yk47TI81O3CqTzuaNB07GU8mO1ulPjtkuCI7
pCr1OrlKGTtfyFw7v9c2O8aeIDt2BWQ7hrWNO5d6ejuT80I7JHoIO9w1LzvIu1U7
9bpDO4EnHztoRhg7DKg/O6lkWTtuDxA7fH4GO+upHjvp1TA7iTFrOzg0TDuQ6QM7
l5gnO5wjETsFDkY7+BuHO3EcSDsovBw7JYwEO10Y+To+fzg7xAdbO7p8eTvPrHk7
pD5POwdUbDvLQT87pNphOwAsJTtNbw07+JccO32GTju2Xz87TAvVOgPsGzvdNTo7
dWtAO11rHjtuuzg7rYdKO4hHOTsk3iQ7ja1kO6QlKTt/kFE7SrwRO84JEDsiRi87
esIMO0uM7jp56Cs75K1nO+FTRTuVhxc7iwktO19XJzvHLSk7olo1O73LMDt1Z0c7
I0UyO0c3KTvEdFM7UDNCO6FfVjsD5mA7Uu0aO5TtPTsLoEA7HucDO4yi9TrFdfk6
VaskO8t8gTuSIGs7xu46O1USVDtBuEU7H/MCO8M/Mzulez47bnpFOxRVMDuXGfM6
HFEFO6bhGTvqeiY7RtzFOhOs6DpP3xM77d5KOweeTTuQiRc74YJjO6dkYDtPmk87
HNMcOzDcGDsB5Do70ogrO/siNDuwv2M7S/BdO+fFQjv7u0U7NzUiO66VCTuewDU7
wvMiOx1XxTq5Kuc6zL1GO5bmfDsBgnk7GzdAO0Q7JDsxzmY7l8JhOxb7TTuQZW07
vEl9Ow6VWjse6EA7aXMAO4V9Mztw6io7/q8MO8/+Gztcqh47Cw0+OxwDATtoEVM7
cvxlO0jgTDuMxGI7eZZbO66sZjvYDx07PSMgO3gebTsuxoM7WewGO1LzIDuDmVQ7
rshGO14aQTubrHA7Gt2HO5g5PTu32jU7KOjSOs+oLzuh8h07dibpOr5HWTsFIKk7
abO0OzfAXzvx9jc7OmI+O6bCJjvP5yk7E7gmO5WQEDsWZRw7x6w1O2dTLzupyR87
It7dOp9BFDvWljA7xGRFOweQUTscoD07tzBWOxpdEzt6exc7/UVKOyg0Ujtp7ks7
BPcVO48pPjvbGz474G85OwEMQDsSBTA7SYEYO7PDCjt93yY7iAxQO/N9UTsKQlo7
D+EYOx0lTDuTTOU6rkdCO+hiNTsQ5Qs7natKOzrOejt92iA7RkpEOxoVRzvDZCw7
tF8aO4vFKzsOGig74BYrO3WuNzvFkws7XRbuOps1GDv2V9w6clQVO0FLJjuaVks7
JPJIO3+sPDuOHQc7gV4lO/y6NDtpTgU78nrkOojFEjvhMgg7vMwjO8jvLDtYx/E6
nNXVOqdu5zrItFA7lys4O+nSFDtYG1w7hQlZO9eiGDvFN0Y7IeBAO0HnDjvfBN06
AO0MO6o0LDut4yY77b0ZO0BAKDs1NR87hmv8OtyWFTt3Kgc7YDIkOwZTPTvPYhk7
P/JQO+SfZDvMgWs7CSJUOz3HIjtTEjU7TBZQO0DydTsrWFA7asUjO08nGjvGwRY7
yHxrO2puezuMZDE7zKfvOsCnGDsZN1o7VbJpO2MnHzvnIjc7L9EvO97TMTvpCyc7
BdUOO75XBDu5uAM7RFQrO7SfHTt46hU7Q3tSO7zEYTu8tls7141uOwNLRTt/VSk7
bkcjO2/QFjvzhhU7N6YvOxYgGTs8pBc7jz0xO0hQNDumzTc79DA/Ozi30zrVYQ07
fV0gOxAOCDt3VB07E5xGOwznPztyOBE7zTstO5j7RjvK8mY7
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[8]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_F1_DAMP_GAS_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
xB8VPGxm4TwAulE9krZgPRkicT0zHVc9mXQ6PTT58zzNxcw8I8YBPdAuOz2wHgo9
jmM4PUwKRD1ukTY9U6UTPRra0Dwp7+c84tTjPLnNeTx958A8j11MPWbNVT37+Xk9
sy3aPVs53T11F8A9nk3VPWizyz26qD49CMItPQty8jxYfi89ocJEPayFBT3Ei9w8
BZDcPObUXzzFqZU8WGmtPKxVojwAF4o8wCWfPPDPujwrpMY8R4K4PHRorTy3+4g8
OaEyPCvQRzwo7H88EfdrPOyjlzzfKqg8i2GbPJePhDxghl08tzFSPPyXgTydaoU8
Y4FiPNqTdjxCi2I8kiivO06RTDwImoU8yOiAPEjJjzxcq4c85kV8POfmHjz2wKA7
SEjwO35l9Tv6wx08tbghPKlbPTxAITU8bWAvPN7yRzyAWjU8ouNtPBdEWjzCwyI8
lmzbOzHDHDzYTCY85pcSPOAuCDzj/xE8eQEOPBu3Mjyiqzw8raI3PCwu8TvPQgc8
1nXuO+Fiuzt71Io7HZTtO1LExTujks07hwbdO2Ui9zv2oKw7EGC5OwSLpTs2Yqc7
LwXEO+E8uzv+UX07P5uGO4YQxjttssY7Fn2FO+lagzsigYY77d+HO/1Bizu7aoY7
mLuPO9s3mDtkP5U7cSs4O/uxjztt+qU7i+lMO2MPWzspczs7JnBQO4fxKDsJfTo7
Su0aOxGbtjty7g88p2H1O57ulTtB6og7wnt5O9ZxATz0LbI7BrJoO5rriDsAQqw7
zvWmO8uDrjsrIYo7gxpNO0X8ejscF7s7ijHmO2br9Tuhvtk75o38O7VUBjyo9ho8
qCG6O0l94TurXSg8WwsLPDN83TvQZxU8ecLlO7wStzsAWvw7ZRcTPHSK9TsMbBM8
MuzeO7Z8DzxHMAk847fAO7PE0DudGPA75zwMPJosDTyjpuk7kP3rO29aWTz5MU08
DMY9PJEXJDwtURU83KxCPKZUPDyF2kk8xwYoPH64Ejx3EOM7o3X3O/BDDTwdqTs8
WEApPPzcFDwqWEo8UOMkPJyJGTyuOyc83p4FPCeuCjw+cAo8FDA5PPVPbzy4HQk8
JGX3O5xaRjxM3BY8QBAZPOHnCTw21D48GRUnPFm5OjyE7QE8JfgZPAyQNjx560w8
QeBKPDS7gjyVKnA8STkNPKqPhzwS+oE8fOdePCLoMTyeBB48TwlLPKO0fTy1SHU8
zIE9PEBVMTw7hgE8o7otPO8DFzwrlDo8Vy0YPFO0Mzx0/TM8B2k7PDZqcTyGbm88
Ld46PIfdEzw+nS88rdtfPNqYgTz721E8vn0UPFv2sTsrckQ8+2xmPETnMzwOzUU8
uWCGPLeaeTwQX1s8e7RnPOIGLzxVWEA8J4ROPLCMZjxoGKM8nGtVPAJ4PTzYqE88
RJE4PHAaGjyQzBk86hohPNcwNjyQ1S48w84bPIvyOzyMEVY89egxPOtmAzyzp1s8
ch8rPHnwHjxtG1M8i4ZdPMLrJjyAkBw8WGtAPENwfjwGmYY8mMCPPEV8lzwP6jM8
c2wgPGuQBjxDDhQ8VRdFPIzoeTzDFJI8GwtkPJ3iUDyfWQ08tOslPKABZTyEToM8
SdR4PDTGcjw/uWA8CaBAPGIJKDx0aL87hsygO1+QzjsTNw48pZlvPLWgoTy8GTw8
dZYZPLSjOTyk3jc8t1gSPLco/jsqBv07F2MrPD7M9Tvb+RM8B0RoPAmHgDy8MzQ8
rXgwPGENUzxxwYA8dl2WPB4NUzxh4T88CEhDPBV6nzw61aE8ZRqVPPG/YDymMG48
QypJPPKA8DvILh48TJ89POuAljyiW1Y8fb1dPCMwIjxBMtI7MV3dO6SOFjzoHXE8
oTRnPPo5ZzzR32Y8yN0zPN1IgjwgVHw8GFM3PIneSDwmHyg8N48WPLj5YDz96oE8
WbRDPHO2LDx6LU084B4TPHDvfTwTros85G6CPGE2HDwEvhw8VHwWPPEsDTwKais8
lX99PAkzSDwDFQs8vsM7PJ+JNDzei2M8uvuDPEi0ezw5wCI8guciPLqEMTx09Qc8
d+b0O763CTxTDVQ8Eoc6PMdwVDymx0A8SwY5PGw1LDykMBE8G5wMPOhoKzz0wyA8
pQ4pPC7TRDzJGd87jpVbPNIUiDzT7U08Jf8sPHMXUjyEjjU8UZkEPOVI/DuYKSo8
m0/XOyVV/jsPO0A8vk0/PCrp2Tv0Xu87y8cjPIZNQjyBmn08SuugPCb0hDz19TY8
hHdSPLyYbTza3xw8aNo6PElsgjytKXM8Oek9PPvRUzyOk0w8yiJLPBbtZDzapHc8
Kr1LPM7wFDzxM0481yIcPBRILDzmrDQ88ztdPLWVQTyH5Gg8reKGPMrM1zvO8Q88
MF4APBvj/jspOCE8wgNEPGHySDxA+k88Qh5OPJp7AjzoWwU8KwxLPJCUYTzbgTI8
6dL5O6+P8zuvZuI7H8ASPKWlADzK8x08rHf4Owl1PDxB5Fs8FflPPGAtejy6iDw8
KBwwPPd/PDxwWkU8BN5WPMYqPDyN3ho8rDQ+PKKDPDxFn008BCk4PCN3LjydDAw8
fVchPAocDzx2Zyk8i/0xPJcwDzzI6R88nk8NPJu5Fzw6axg8a7s5PNm2JzwwXgM8
Hm1BPMgBNjzPPiA823UEPAOopjuwbuY71ngxPDhxQTyGkyc8jhYxPPqALzwQU2A8
HuAvPJT0Rjx7cx080aosPOE+CTyzufY7BNXGO8+VNzzDkxo8GCMzPHaLLzys/xM8
DAjnO5U2NTzHR0g88+0yPNf+WTxLnTQ8mmQ8PK1RKjzJWDU8EC8/PAJrDTwViRE8
moEhPB5HKDwuzC08WM1UPJxyWTznmm08CaE7PHJqAzwFPPI7I3HuO2HrXDwQh208
4aAoPJMtQDwhPlI8Q8YePBZRDzxm23Q8kiV0PDwOajwHbkE8Sz8kPCeiJzyH/0M8
C/dWPJgcFzytuuc7gPYDPA2WNjxqxkQ89xQFPGRO0jv0hyA88noTPFbSpzujBbo7
/z8MPNtX5juMrek7BzD1O+0VzjudngE8GkA4PG5WNTyyJzo8OLUwPBN3OzyKNE48
lkRhPINHRDy9mxE8F2L2O57dTDwhQ3E8XJoTPG35sTtsVgU8Q9QiPC2MLDxfR0s8
9C5GPApdHzxErB08wSfAO01KajzaiU88Q7gFPClvJzxbR048HCk7PATRTjxPMDE8
3wk7PM9xBjwX9088DTZKPCBLXDx+wF48VyArPHlT5DvPbgY8DHsoPJv7Lzy91S88
G2oLPB4y0zvcJQU8LLcPPK2tgDyL4FU8kLoMPN/RATyz5Qc8hg9YPJdMPzxyDVU8
zT8wPPyoAzx1fgo8ZgwfPC6oXTzldjI88vsLPGGh/Du5QRg8+jIuPL8/YTwBElo8
uSAjPFCZLDwT4AI8sZYQPPboCjztWVY8gnQFPC9NxTurZB08rWf3O6PH4DsBrSg8
e/AKPDxjyjuoZbk7aKnsOxtNBjyB0747tdchPJGBPDw3KkA8r3zKOwCKxjuDAgc8
GF/pO9jj8DtMPyk80tgdPA+r9jtlMs079mz1O6taDTxNVgg80xAlPEf4NjwbcS48
6og0PDDKFTzDEh88xy4oPL/mMDxVDBA8HCrbO1m73zsj49s7D9YrPJSiLzyyCh08
eNkGPFLACDydNxk80RvpO6s44zsi8Vk8M68QPMNv8TsfJzA8HLAuPBrYLDzVUEI8
yBwwPMra3zu9yC48v0QdPKz3BDw+JwE81XkwPHf4PTzSCjc8Fq8+PEvVJjxYcCs8
8T8uPHIZETwth/Y7aP4hPFqVKjyXZSc8WfL1O9vcBzzNdyQ8hvk/PKAATTzLLB08
LLkVPGCNKTzzdCU8dwITPHN6+zuexvs7qXcAPGL73Tu31gw8Ogb2OwDnLzxvMlM8
qUPnO2vlKjzcOfE7ZtcRPJInwDvpl7M78ye7O+9vKDwmW1c8h3pLPJ1J+DtcBAc8
mSYmPFsTcTw+1SQ8GloKPKYAIjxm1iE8NsQSPMmXzTuBNtc7kksEPF1ezzuN3RE8
ItkqPKK/FTym6P47CrUZPKujnDv4JhU8B1w5PETX/Du1uhQ86iH3Oz8PFTxQsbg7
i8Y7PH94PDyQktw77Cv6O35yKDzO5TQ88iwVPF2r+DuEth48RLQnPNRvGjzxPRk8
jmUcPF1bGzwY4gI8Va0JPLgnDTx0oMg7fycJPGPtCzxMqM873ocWPDpJHTy+MAY8
tjEqPNvRKzyv4y88GiJDPLWYFTy6zCk83wkrPKDeATw4aP87im0SPBbwETzvi8A7
zgQ2PDKuLDx7XgU8XJQ/PBKUNTwOqPg7aWwBPADO0DvS+y888blDPP1UNTyDRAo8
8iL+O5EbDDzPIk084uNSPPMiPjxf9xc8mXo5PE7vNTzkFyE85tgAPEUJzDvVGsM7
sQC4O9UJ0js06/E7mJwaPNDKAjzFfUY8ROBkPCREKDzbaSA8NwFEPHYtKDz3BjQ8
WLQyPAzGHDyBCBo8PA31OwDdGTxFlDE8ebQRPLD/+jsBW/47IlkNPMmTDzy3ngM8
v1sUPA3JJTyJEqs742HqOwqU2juEPAE8+e8SPD3EoTvFJgM8efQQPCq6zDsiU+Q7
u84YPDxY6ztZVOg7MV4HPOejmjs2iL8767YJPPaRGzwHzCc8yK4vPOBlEzyS1gE8
IK7MO/ymqjt39L07lbYJPP0DETwgJSY8v9EdPOaBADy/igk8uwHjO61L9zuJoOk7
xZbbOyyA2jvIur07SC0QPCxwxTsg3v47kitEPH3yTjwB2C08eL8RPFXuuzvuANA7
7P/6O4pO+jusjPo712/jO9JVFjzuKvg7aaclPKhyJDyrfgc8lQgMPNlGADyYq/E7
J87PO0AL4jtxwVE8EziIPIFuQzzkrqI7vUi8Oz3fyzt8TRQ8Uf8tPDuQnDvpWSs8
SYkCPI9mCTx7n9o75tUaPL/hEjxD4wE8SK0IPLyNzTsElvI76ikCPNKtATyRsCY8
hZQZPEeaFDySYhM8wP48PHUnJTyge+079DffO/fzCjwE1w084Vv6OxpDyTuw38c7
KzLoO1Z1EzzV9g08M7MQPMpf+DuzTRM8SqfGO8YRBTwSyik88L8bPHl+3jsUNAU8
Q8U/POrNRzwfj/M7pDLaOwp5lztaQr07WTPYO9C2ujvkoik8DusJPMUWiTv+Tfc7
FJEMPAC7zTtIK987JWoUPMYpJzw4Pj48u2ifOxCnEzzDBC48/DAmPPAqAzycZQU8
thPDOxCeoTtgAL47GSzpO6n81TvY9vM7N6fnO9dqCzy2UiA8javTO80lxzv3rhU8
kDYkPMzkNjwNqBI8bTj8OzC7GDyTJCk8YDssPEGA3TuoxdI7SSXsO2KHJDyd7RY8
2FUJPAkn1ztX/wo8H7gPPH37JDwaqyU8KqQNPEatyzsOs9g7O3BAPG0VMTyk2wE8
yZvxO77M8TuEGtY7rVfuO4+zIjw+EUI84Mq1O83E5zuLqdU75RivO+aBtzsxoec7
V2HlOz/l/zsEzw48vmoMPDMYGDzc2hA8ahECPAzP2TtHx+87/l76O0Nx3TstkOM7
ABXoO98uDzw7DO47KP8VPPn6KjwBihE8Bv4PPEGm+js6/BM8wdIvPH+JBDzHehA8
/3kCPEmtHDzQ2BQ8iHyjO6VXHzyHffY7ku0FPFIXKzw+Egs8pDgcPAit/zvfsSY8
unxRPFNTJTwgkvE7Dng8PCwmLzwC6TM8hJdIPLYcCzyAm+w7ILDYO3kTCjzIFx48
lycTPHLszTsu3MY7L8nMO7ZCzDsn1gU8O/7aO1eQszvDNtA7WuQQPAWTPDxvaeY7
WVcVPLnnDTzXdAc8eoAWPL+1Jzw3+gI8gRUMPATZGjwmZiw8K1kIPPd3DTzhWgo8
oxLRO7thaDsPlQM8xHHaOykwgjt7ysw79KMAPAXeADyJ7Pc728NSPA2YOjxYgqQ7
/A3uO8VSNTwRvBQ8c98qPDrJOzwkAB08K3KeO9+7ODwJDTI8zO++OwYc5Duk3vk7
eE0PPAT66jsOxgQ8ZtnMOxratTtxeBw8lmwxPPSsFTwJFxo8y4wAPFmkqTu+gdc7
9tP2O58rLTzV8wc8HngWPNzUFTzDnOc7wawqPLgbSDzdlBU81am0O13gxzst19Y7
b/oHPBGkGzxv3dk7P+gfPKhAOjxFpEY8GksNPIQH9jsg5v87JJIaPPQx+TvnbwQ8
sZIGPHCe9Dsqwe47JW0tPCNUGjwCCdA7iDoWPGYO7TtiZC48PCcsPNJEwzuQtf07
p2khPGYQGjyt8RQ80qTBO5S/ADwRDOA7wiTuO4lA7jtCbvc7D3/oOykMBTwqm6M7
XQ0NPDG8/jvhigc8jAghPGm4ITzInQI8psr+O9dzEzwDmvg7l3M5PIOrSzx+OiU8
KuU1PIY0Lzz3rSY8yU4xPG8nKTwx4wk8sgkHPHnjzjs5y/U7dn4vPI9ONDyDqQA8
h47bO/f53zvRQ9Y7tdLpOysz3jui1AQ85gQOPIEOJTz/HDM8ZWIyPImCETw9gvY7
XpYZPJ6UJTx74xQ8wKcBPA8syjv6pvQ7ti0CPHqczzszEuk7n8btO/RvzTtgOwM8
qFskPFZLBzxg4RI8Zx8kPAkcKjyruhA8gem0O9FUjzvh8/Y7UIwZPH+98Dv/LWQ7
jrTeO7+ILDwI8w88lvL8Owg13TtCjBE8uZMXPA/aGzwdmxM8Mx/oOymr1TsIMuE7
SOcWPEGu7Dvt19I76GozPKceNDwvQgI8p86xO67hsjvbE7w7EQrYO8/o0zvypik8
cO8/PAeUJjzgOAo89PQXPNfSGTzhCwk8UWrmO8EqDDzwegA8
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[9]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_F0_DAMP_GAS_IN1</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
vr6nPE+JRD30J6U9AmKQPVTbez2SmaE9bqPAPfrt8z0tyOE92UCiPebKOT1Xc0g9
CHp4PQIafT13bYE9BYKLPeHvUD0YyHs9mW7cPaxO4j2ArBI+JtNiPh1Gfz5baZc+
Kzz+Pnsw/D57BLM+72KMPif1YT7u9Qk+6YbLPV6QUD1mpVU9uHs+PYOACz0Ldw49
/c/mPI9mqjx5IYw8RqzxPBh06TxauNE8eei9PBYhBT3YXtI8wgabPFFgijwgu3c8
NnCiPAM3uzxu2fQ8imXzPNOk2Dz7ocE87SmuPHLf0jxoCAI9TyqiPN0QnTzJ0zQ8
4iFKPHQ9njzwYaM8a7JAPPIdXTzGHKg8leGlPEW6djwaVIY84FVwPESulDyuK4A8
3jE4PNFhdjxGC5A8fnOAPLVKnjxnjbM8t16FPKqxlTzcyYE8ErhIPFexlzy4E688
KOqZPOO0kDzxm6I8OPmCPKMXKDxjxzw8poxVPAfcmTxeAr08PvW1PEhHjDyGAi08
hUagPGs+qjwewpI8niWHPAZ/WTwMBzs8mSeFPKy4qDxauHo8L8k6POuobTxvLIs8
DQ9/PN0AbDy+GS88x7GOPBOjpzwEhIg8eXP+O7L4NzwGMlo8Lps1PHydfTwWNk08
6rGHPN6xhDybjos85JY8PDp3WDxhJmI8V68ZPPAocjw1I1k8SuhcPFEfTjwKs0M8
AKcRPOzKbDxRTqk8gWeBPG5IRTxAMV48+6drPMc9mjwaTZE8B05sPGBAajy3DII8
oWCHPOTljDzLKGo8dP9ZPMAoZDxvrC88ncFKPDdxbDwd1Us89/ZbPMZrSTwfkCw8
DsELPNzPPTxdGWg84NBVPAVbHDzkKHo8gW1iPMORNjymuy48i+8cPIgCJTy8bl08
8q6VPII9OTxJbDI8v/BDPJQwMTxHZEY8GcVNPHKQZzzvnEo8S8FSPHGjhzx6dpA8
opeAPHxlZjyAi3Y8zU5YPPbfMzxlnGA8PAx5PCenhzxEVJY8BTWCPFOOgDzeg4c8
ap0VPE31ETz0eoU8uhOFPOeTZTzUSZM8V31TPHBgaTya90Y8MJBCPLshZTwfZY88
/HA9PJ47Jjxt21w83u1PPBXyQDx/NmA8FRBIPGxSSDzxPyI8s4Q9PPTGADzVExU8
epdWPD5JizwIf0885v9JPJpsbTyJxn88WC4yPOHlCDxq2FA8AA+EPPUmcjyXFWk8
iYVkPCpKhjwUqCs8zAQQPFM6QDzMdXQ8WmZQPDljUTzGISo8FV4PPIg+ADxiOhc8
9vF2PM5yfTymAmA82yZVPJuvIDwF2uE7CTGzOwPXHTyi4348EZdVPE9LGDy50mQ8
3kiVPH5FkTyhkXg8d7N3PH/RNjy9bQM8U18ZPKypJjzHYQY8GH14PAiYbjwKrEY8
iXFgPI7qizwvPYw8xGRlPDeKZTzRyFw8eHFmPL9TTjx7fFI8bLQoPC0qHzxKnmg8
dgwRPAo2KTxKzUI8eHAaPI3EeDzgY1883cFGPOadSjyjNT88Q1RZPC2xMzxZrCM8
XL30OxbKFTyUrGM8noQ4PAl1GjwHryI8495zPHuBRTzjI0c85Lo9PImvLzzAbkU8
GV1LPPaKVjwuDT48pgkfPAN0JTwNvSo8mhcgPM5/BDyxbfQ7sVIoPCrgZjwWu3E8
d6IXPAhjLTzhHQ88cSggPHjiOjwJ2DQ8d3M5PMLFZjzzpWU8yLoyPLlZAzyv7hM8
lPgiPG3TeTy38oA8E91nPLeCxTuiaxQ8Yl8RPKdt4ztCvc07tj9GPBKMYzws4TM8
OVbeO5UgFzyB3xo8S7ssPNAiBzwO/Q48m3RBPPZ2RzxRqD88rWMhPJEqOjzDljY8
7pcaPA+fBTwyihA8eiM/PDUJRjxeyT08SeMQPIb+2juTidQ7zXgCPFMj5zuyt+w7
P5fcO6ZUEzzoA+Q7tWUnPOvuVDxlN008JKU6PJUuRzyhMis88d5hPEBdTTyps4Q8
X712PBa6aTxSs0o8coAePKZWTjyG+JE8galSPC1XDjzKaTM8P6U2PNgHIzw7ngk8
Jf1APF2wDjzIJNA7PqkFPOqs+zuaDgY8nWM4PFS+OzxXSi08v4b6O7UhLzwlrV48
MfA6PCInJjz6ry88wtknPBR5Gzwg/uM7O28DPEXXKDxUWkM8XWNAPHYDUDwKfEw8
6UAwPDeJJzyuRB88mBMiPFw/Lzy8SUI8mB8fPGKvEzwajzo8oG0pPN7KJTzRrSI8
WpNMPJv5JTwBehs8QdowPB5dKDxGWEc8BuucPAB8hDzFmg889bIJPBWIEDyStVg8
EmE8PIhO5ztW0BU8TU42PGLOGDzi9j48oVlFPLcbAjw4J0Y8PNhkPHeiWDx10nI8
PORyPJN5Qzz2lCM895ktPFyOITx29xw8TjpQPCvOODx6tSQ8jQ8cPGPbGTwO2zQ8
iyMiPHS81Du9fRw8GJ/9OxVrIDw6SDY88H5JPHlEWDyxc2A8PScoPJFIMDx74j08
Iy38Ox9FsDsaHjE8iMJNPPP0HTxWp/U73EYLPLYBDjzobyA8fvwJPJ1GITw/oVU8
oXA5PC3qHzwP7lc8RlFbPCdCSzxn3Q086U3cO0cqLTw5xho8aVskPFQ1KTxD7jY8
H3U9PGpQGTwKzis8BuIrPGNHMTyIMSM8yJ4lPGZ2VTzzKCQ8Z5hvPDM1RTzxCBQ8
XTpePOiKUDyM6w88YT4KPEARQzxY5Fc8w8UNPLd7MDz96QU81M3AO3g3KTw2b0A8
Li0/PGZF+Ds8NVc8L9JYPJ5TAzyfz8M72K3KO+8ERTsJ4QQ8nhUxPH1T4DvkO9A7
85/gOzw8GTxhSE48hmsyPP+/BTyZVOs7NjMQPFqjAjxI3Ao846woPOjsQjxwtkc8
cd4+PF2EHDztqiw8wiA2PBYTJjywTz88f0YvPKZQFDyQXyM8jSBYPMMdMjwqRiU8
bOgYPI/GMzze6HU8f1x2PA94KDzf8wI8dfzvOyHonzuaucc7xuEKPE1VHzycdy08
RrXiOzTrAjw6Zg48DAEIPK3B1zvS+g08ZaU9PMpRRTzaByQ8KAY3PLfYFDyKnwk8
C/NSPHZ+DTzy1Bw8VhsYPHTstTst8kI87bkEPAPzETxq8T480tEZPIHT9DsFWh88
VqTfO6UcFDyE6zo8VrciPN1c1jtdafg7DlQkPDnT+TtDvfg7UYPsO/X5CjyO5Dc8
aNFMPFbNNjyTBQ08ruXaO4anBDzNIfo7MwLAO3vG5zsGMA08+7MMPF/2CDzxNL87
sVYnPGcAGjwiUh0872zCO16m9zs4XRk8PlUNPMtD3zt1nkM8mBYwPKyVNTysTzg8
tObsO876DjzglTI8tFdTPNtk/DvtMig87REzPH1tGTy3vh48tnUgPJPLJzwYmz08
Uq0mPBBWkzvB8OU7nGQIPJDIODx+1w88qDsNPEiGEDz9jkA8khIsPAHxtTvf3PA7
RZQ5POyc9TvBe5g7OOXNO5jM4Tt7Bb07Pe2NOxtJEjwjxyU86n9CPKoIWzyrjhY8
MgMsPB/mIjw06hM8m4MYPEgCITzsYeA7fvUXPOYK7Tu8sAo8Ui1FPDV59ztCdzE8
8OQiPFgjEjwcViA8W0uvO1zbvjvk8LY7sAaBO3eg2DunsC0805o+PB7YNTxB4CM8
LOIcPKs7vTuFNhU8ssEiPFQMATxu7BQ808coPJyfKjy+ztM7g5voO0/LBzxEOfU7
rAYBPOjDJTzdHgs87lQNPFhSxjvO4MU7/n7WO5vpCDzKGgc8EFMZPJcLPzy53Us8
T3cIPOg5sTuFeuM7CLkxPI0NNDzSdCE8NE0nPPkXGDzGhQI8v/ToO1wFCDwJ/Bs8
blwHPMi/LzxT5yA8h6D7O7ubrDsqxt07Izv8O2mc/DvEkfs7jIL/OwqSBDwYJWs8
OeI4PPLvOTwEm148F/jgO3B+NDwHxUU8qlEFPIZK4zugqwg8qYoFPA7aGTwmTy08
qRL6OwDj9jsbkAw8loIEPJmQsjsrdv47Ec4TPGg/FzwvhCc8zQQIPGU+GTw35zI8
XaMvPJmQFDz7CMo7fyqtO0Kq6zsdBCk8++EnPNNl/jtXbwA8+3YVPGB4DDy00wg8
HLIHPMEqCDwHw/s7x+D5O6+VUDxuZi082xUIPAS/1DvC2AQ8CE0aPFEE+zs00sA7
zUQBPKSbETzzZi08Cu0vPMXoEjx9bSA8D3gcPEoD/zt/kAw8Uo53PBqebTxXtwY8
iG5PPKpUbTyKWjA8LftMPLGbOTy9jxE8jaARPMksGzxaeVw7+vApPFJS6ztJtP87
JyATPBrNvTvkofU7twMwPP57JDxb1z88mpQoPEIRKTzcqFs8UcomPFP5KTxCSDg8
D2MAPCVUqTsuYZs7LHnFO6X9BDwxGwM8lWm7O6ft3DsbTRg8WQJiPBEJLjyHyAw8
UpgCPBjI4juT+xw8TysNPNtquTvOAAw8KlUvPI9IHDzeChU8DybmO0dCKTwY4A08
JBANPH1LJDxKECE8+68cPMgYvTtM8ps7Yzf0O2hNDjxgdCE8meYcPNMfFTzv4ec7
P7AVPBqC6jurf2E7v7nrO1285TuB3ws8zi1LPNKxDzxmsAA8vfEKPFrj2TtfyLc7
yi4UPG4NOTxlojw8z88kPGsK7Tv5aPE7XGmQO4R7xDu1WMI7vJcSPNKvBzwE8tQ7
MB0JPK1VLzxpjSc8IesnPEPE8Tv77+I7LuIJPO6PEjzi1AM8x28KPPaZAjzye1U8
lWwUPF6L9jtthyQ80H1DPNXuHjx38Rc8RAIwPJp3KTzRF9w7edUSPCUVzjsoyAM8
3YsMPF7zxTt0viM8l7IEPEG0wDuSabc7JIcLPBdQNzwR0iE8+kkQPByACjwxjOQ7
WYwUPJwn6Tuu0jg8kQs0PJYfFTxMASU8ORwmPORsEDyGaRc86EHsOwTsvTsYTBk8
zr02PB4AADyuEd07TrUQPIvUJTw8TQs86eAXPCUTQjyS0Rg8jvf9O3iUETxlxx48
rJQGPKM8BjxIbR48+LwJPOaQ8jt0GtQ70rsYPBedIzxZFdU7RBG5O7qM2jsq2eY7
wHbnO9p27zufEBk8GmDyOzB1jTv6UQE80LYrPIV8ITzJ4iI8MmwIPPnorzu7ado7
cCyjO7BbxjvgMOE7MnDTO6ZzyTsGNOw7GvHcOzoU6ju3CB48Qb8sPPGC6jt5is87
qkLfOwZjLjx+xDs82ZQNPK14zDvzTiQ8sPMTPJdmGzwISvw7d8kNPDaNHjzMjQs8
oJQhPC7lETxx1CA8jswTPAjV6zuWkQY8fyHcO2ys9Tu5y/475DUVPLogAzwMY947
naEdPIAzFjwPLfg7xExCPG9UQzxFAAM8WBn2OxqHEDxjQx483dUfPHPeADzZLe07
pJz3O4S7+DuMh+A7AzOzOwvFrjv0Ydo7ubzEOx55MTycCGI8tRRLPOvu3zuqfgM8
A2XtO6foBzxWIx08fAUFPO7IfztB5J07Jj4FPGaxKjyi9Os7ljW6O2LNpztRReg7
jnEdPLyS2zvRLtI7tBLyO/ob6DvaH7U79BIYPNG7+Tt4X90722clPIOL1jtEQJY7
lj7tO675CDz4FF887h8hPJ257jutj887s4LZO51kyzu3gA48QpobPGQcMTxLbwg8
U1j7O69d/DvV2hI8m1wBPPkaCTyw4xo8E2P/O1TY4js6gyw86/UGPKeFAzyZkg08
NlIfPIefETwoGCI8oeA0PPbc1Dsu7uc7tBHcOzxgAzwFiwc8aQADPKlz2DsIbNo7
qNi9O+AdBjyzXjc8peQBPFy8EDzroEE8OI4mPF7awzutfcE7vRE6PCUOIDx45Kg7
7P/JO//z8ztQS+c73v9CO002KzzLQks8cXgBPHPZFTzeojA8k+QLPIXx2DuItxk8
Nf3ZO1dgrDu4oOs7u0rhO0unDDxn9f078JYBPMWiDjyKjyw8tYwWPHWd7jt/ZTc8
OV4qPH7CujvV5Lg7YBQaPMZhDTy24c47ArLAO1by7DsHwhc8J3IhPAXMBjyvEOY7
7tIvPKaaWzyqZg08zB0uPOrEMDyVRRs8o20GPNXLFDyGiPU7LI8JPOSTJDzvLwU8
fUnuO5SvBjxNhfI7+qa8O6hR1zsD9LQ7wYuDO3Pf6zvi5xM8L7C6O9hM/zuPcNk7
r4cmPBPFNzyOMwc8wLPyO6tb9Tt3quY7nXTjOyRQpDsSKXE7XpXqO88TJzwngxU8
B9wyPI7PHzzDTw88XuvsO5qT5Du4QxE8DdnjO+xrEDybfwQ8dDEDPK0KHTwrISQ8
gFG/Oz4d4zt8Buw7h+WfO85I8DvaaRA8Ol67O0qb+TtPySQ8wZ3/O3oB+zsQpiE8
Wy4IPJRZ0Tt0OP07zpkhPDEYIzziOfY7g8PyO7LAGDyj/gw8GNGTO6vVwDsrNwk8
5mIUPBmB/DtnYwY8CKsqPEV0JDzXvqM7fuCzOz9tBjyDMCc8UIcoPHPvHjwds+k7
1/7wO6zmAjzMBAE8U0dDPI2kUTzV4ic8+ZYBPCtnFjzFWBA8vxuzO8uDyju07Pc7
i+BLPPbj+Dt2Aug7RIEZPIIsBjy3YME7XTKpO7oNATwL17o7yx+sO7+s4jvzXrU7
ppaKO7fWfTvAV5I7M1nVO0/9Kjwh8zM8W6YJPOw/uDvl35U7dWvsO7WTwjsELNE7
j67vO458EDyzHSA8JBrwO6oy2TsMobw7NSzPO0Rb7Dtc/DA8Tqi6O8nrAjws6MI7
TGKBO38V7TuCsv87xUaaO7J12jsXpOE7Nx3AO6QD6zvMEBE8ezLZO1HEzDtR8+o7
66MrPAtQ9zswHQg8V1ACPIpC0Tvaw7A7SMkuPGxMODyq7QA8
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[10]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
jiNjQP9OU0F924pBblULQeCII0DJ38M/gOabPx0tSz97d/w+ru90PtmeAz7ZybE9
kk6XPRnwtT3J/L09OJz+PVbIET5H9e09CVwAPnC79z0/8co9ElimPc3/bD2tamA9
28j2PQi/Ej4hT009LUz7PVbaDj6zhSw+ScAePpUDUj4o3lE+8gI6Pmn+Qj55UTs+
NvkSPvDvzD093cg9mXuwPTpd7D2ClN49vKToPU7k/D3DQh8+aRh+PiWEZj6mFSo+
/jqhPQPlfT0E1Z89CNXAPUtyrT0aG4s9OxJuPQCogD1oApM9mK+MPcy/jT01A4k9
ZlnTPStF4T2laOo9Pa4iPsVzVD7/3zw+q5UMPu9k3j2G6fc9Bjn2PVf/7z073gA+
zNFePupDiT6GEXA+8jJOPsfMGT4N8g0+caQRPo94aD44wYs+pPzOPmij7z5oqOU+
xjchPw21tT9xVKxAVmO5QFS42j/zCic/H9KUPkeQkT5XCnc+Gm4LPtmo1D39CYM9
gmlkPTts/T1GSQs+m/9cPpHKbT7wZEo+FvIpPolL0D2A/AI+8wPBPQ6eWD3Z/aQ9
6tusPS+xjz1wUqk95+/BPYielj2axG89tRdWPRs6iT2Cg7M9qKiYPV51Sj2zBY09
V0FpPbsDMz2wTSI9dJQYPZnBCz1rgT498u0PPTrGBj2mtyk9U7r2PAzo0zxFL/o8
uoXhPLER2DxMjwM9q+PvPLzK0zyTXQE967gLPRNYoTwQK7s8HIH8PNsv6zz79r08
YlHePCGY1jxb9wg98TvsPA/gpDzBFbo8eWLIPEVTsjxqKw496GIZPVnO4TzRAAI9
alrGPF/bmjxIRw49pEMDPW5FsDwABuY8fo+RPLq3Bj2LYwM9a2fFPGmbqTzNL2A8
ngd+PDGEgTxeMm084zQSPGduUzz1eJQ8IZKcPHW+STxFR4s8jZKGPOtfUjxAqEs8
KDhePItxhjxVV3g8ITCIPKafczzx4EM8MryFPIHvhTyRsEM8AT0UPDdi1DvrW/k7
+btNPLH1JTyq6N47lWPHO+KEETy5zTM8HOwqPIdM2juhJuM7s4lqPIqWjzzoOz08
kZczPDV8gTxJtS08o4TwO5FBGzzH7DE8k2oUPJiA3ztTVTs8MxLfO0jnBTyjaTA8
N/kyPJYdODzvRBI8EwfuO9FbAzzGyu87t/flOxtUxDtAJ7k7fHmvO0Z8qzvuztU7
PoHGO+e28jsj+9Q7odbjO2aHnju07d07j0wfPEB3Izynm8g7pbZlO1latzvEgbQ7
YNXZOw8A7zuL+hU8lCr6O8Ry8DukOdc7bnoBPDV07DtSrbo7BPijO1K2JzuBi6g7
C4FaO8uJnzsVHKY7k7C0O09YtDskqNs7RaCQO1TkgTv1Tls7Ms3sO1J30jsGZas7
AyL2OyGV3TuZfqU7z0inOx0ErTu5pq07D+XNO+pguDuqEIU7PpuoOxkygzsIwbA7
GHPJO3DPpjvs4jc7RMixOwalmTvU4Zw7QHzRO/pa1js3dME7kfqvO6/hgztqWpM7
bMblO6ZOrzsjIJw7swGfOxYFnzs8sJM7vU+FO5utRjsPr4o7ZJGXO0HplTvZ9pg7
TZsoO3ynbjvvXYQ7uasiOyHqajuVYVQ7xmYuO43EfTu/jYw7SJWBO1skSjsuMZ47
4xGlO1fhSTukv3E7NhVtO2cOfztPloM7PIp9O9R9hjtRLo87Axl7O17RSjuswTA7
5++POw2ggjvX00g7yu5tO/e9WTvkTzk7QhceOyxqFTu8pzY7nFlpOxkuZDvSy0Y7
Bel4OwQKUDvaMEc7XadQO4ye+DotByY7Eh48O3hDcjv5p4M7WA1FO+DbhDs79Xg7
UulkO0uVEzuDyA47PhBoOxa6pjsw+ac7H/VZO8CXCDv3piU7df4fO+nGVDt9djs7
CCcaO7q8GzvLglE7s/dnO8Z7XDs0vEY7NO80O+GBJzujj0E7Ihg0O0VMEDsWqug6
/D/nOuv4zTqYXRw7g40JO+I4NDujui47TkUGOxfMszpvkiY7zRvWOuCI7zq+hEk7
dbwhOwyU5joFPtQ6pRzCOhBC5Drluq06xxOwOr2hDjvSme4626fZOhxv/Tr9yQE7
3O7tOoQnGjs+4QI7VmkYO5hXVzvcohQ7QLobO/EEHDth7SM71UwwO09oHDswo+s6
eCIpO5m9BzvdGQU7R9ckOwqDNjtDrjg7KoxAO1NgMzugW9U6hmmbOsUwAzu2kDc7
xqvROpzSrjqY7QE7b14TO4fCwzqd9ds6HDrsOj7fyzqTmeY67rrxOtK3Izs5bQo7
q2SeOgVpIjt6JjU7LqLYOkqKjDrNXaw64jssOw94GDutTeg6xY7fOgisADu5Cf86
M17uOq8zDjvyCw07Mz0yOwq3CjuCyLg6L+LQOjSgFzssuiE7EwT1Ogi3wzqffaU6
kd3MOlqLzDpbGNk6RHjHOjMkvjoneM86O6OcOrcvvzruMPY6b1cVO7SeDDuBbwM7
/aMQO6pT8zrBir46G8yrOuir+zpwYdM6xGHOOt6i4jovlgg7TJ/yOox98TruQ+M6
Nq7LOvN47jqt4Ao7nqwJO4VeyzoGvrw61njJOuT2nDog8TI6cpamOhRTxTpObMw6
43oBOwYP7Dq/LwU71N/ZOvKwFztQJ9I6Oc1sOjy+uDp4edw6pOrCOr/4tzrefO46
AQ/KOrAc8Toum+06aie6OuTAxDre1OY6/K3fOiywxzq4uKs679i9OixFsToTKaQ6
XS31Ot050DoFg8k6O57IOmME5jrLBLc6KgS4OkFssDpGxL46JEDBOjVRtTpggvc6
k0nsOtHzujp9Q7k60dSgOlGJkjpx75Y6ObK+Oi30vjqrfrY6/Ry2Oh+BozomR706
9KC2Oii08DrqfNw66BbGOrR7wzpibp06rzPSOh3sFjsl0wk7QiOtOn5Pyzp7uMc6
oUzHOgoGyjr3rqU6v7QqOtgF+jn+cmQ6T1G3OiVB7DoBTLw6/wh8OtLGfzrUE4Y6
BOJXOoq5WDogN4w6SS14OilNYDriW2A6TgZROmrDpDoAQc06/36tOpM9qDoDkbY6
2ZKoOrwZjTqejsw6x1OtOnvPgTpwQrk6jp2ROq3IbjovqCc6tNCZOvXdgDq81sk6
4dHBOrDYpDqWink6fciEOmEzlzrRd686odmoOgRcqTpJr646Jwx9OgdHaTryBKI6
5amqOgW4uDooyLA6fwrIOkOctDqnuaU6S5WkOlK8ozpP82c6abmWOjjrdDo4BVc6
ThSAOgWbmToAQtw6N3ayOs4hUDrymmQ6gFqSOlK80zom4dU65L2oOvFvvTq2y/A6
R6ABOxYd6DoXZsg6EL9lOpvLgzpcOHc6vvyZOnHvvjrms6U6rJGwOr2+bjp68Qg6
riCIOm+jYTp71KI6bzpDOrC7dTpr6ZE6cIylOqPLnTqbwGQ64NRBOvdfazrVWVg6
FZp8OmhXbzpgNYE6kXvFOkw7uzqc6T0640CJOlwHlDpNqE06A0eOOk3tuzrKX5A6
zzPGOjbe1zoZKro6yGOsOhFjtjpDeYk6lb2lOpt4vDrJWZ86rPdBOqQ8bDpMxWE6
GmdwOuq6bzrU05I6SvmOOqc8Ozq6TWU6OByoOp36mjpLo6I6r/xSOgowTDq4xpA6
F0uYOmpSdTq48I86cBuwOpzvpToSPqE6H12aOt5sTDoayzI6hdyKOiZgnjrUJZ86
CtCFOudSbjrZfYg61XeEOqyomzryu2Y6Rl9pOl3whDqGTZU62VWKOkZPTzrlyFU6
WAGGOhOhnDr5aog6NidJOk2YXTqIC1I6nduTOku4lTo50Gs6gKpuOol1TDqeoXk6
xLF1OlIAaToMRHA6CJBPOjM6Izoknew5F/sqOo7CXzrSC4o6tX1rOnTyVzrGjpk6
os+eOgAynTrM6pY63P2oOgUdpTq++Hg6XjkhOvJdPjpwwX46Ic9NOiOciToppZA6
4ktSOtBEeDpvmVo6P4lfOnGOYTrBqFY6CAlPOtTXgzqOzsM6UZejOu5Mijp8YIg6
0I5iOk1HhDrsMXQ6HtspOoPtEzq2y6E6FkeIOuq6WzqecJM6GBmnOp5BWjrEz5M6
tgOVOvq3oDrLGpM6pdV2OlmxWDri/XI6GvdYOnjvEzqEDAw69usaOuNJIjoAuyw6
krlQOjzjVDpW82g6x7Y2OllDATp/kVo6N8gsOhkXFzqh3EA6nh9MOrwPkzpyRYs6
+65vOssJcjruDmk69d9oOuMFEjo5cG86/nuTOgYwPjqWu2A6TFVtOsLCHDp97yo6
U8ZeOn4IMjq2Pic6kf4vOqQNEDqiQCs6Oc8/OupxYjqxIFo6XecpOnw0ADp4N1M6
nkaIOj6nejq9VT86dJdSOgWiZDpQ75U6CECQOhSdfTpFwUM6xFQgOkH2bDot3Ig6
zOePOqx+cTrHMm06nFCCOqb1QTohCVg6yUtIOjZEODqdtkE6iq89OvY+NTqOQhY6
uBxXOpG2eTrFcUI6B0avOZ6dPzrOB4w6Ko6KOuWBVTp3eGE6Z/SBOkyAhzqru2U6
NMJPOhU8Kjq9PT06DXYIOplT3znCifw5cNo8Or1NhjruvGE6kRI1Ov1RHjo1Lmg6
/5WPOvlomDqvdCQ6iyNDOgSUXzq+mVc6IwhCOjLTezrkI3k6q+VHOhRwlDpGGoU6
37hFOmYkFzrEqjY6hJJpOlioNDqsDAc6vC9HOp86RjqZKBk6hbKFOvpEfDqP0V06
bJgsOksgPjoKE0o6LmgfOkosMDobFUk6qeZROpsWJzpPcCc68CtVOoZDRzplPjI6
tVo3OucQjjoOVjU6e3ljOrDdkzrNqn86rdFsOsLePTqd+g86JaMjOiD5Rzq4LnE6
nEeFOlYRWDoVJEQ6l/wwOn9ZCToIkhs6ZZfrORKxIDqZZTE6A3IVOje9XTrFNG06
dkhJOuioRzpyFDo68gE6Onl/Ujrr1GE6B7P7OSrmZDrM0FQ6+eIeOuiDCjoeQhQ6
y0onOqAfLjqSFmA6Bc1NOvS0iDozvpc6G2k9OqDeSzr6jz46EA46OgJkRDophUE6
JbgpOhF/VTqkwtk5YysCOmfn7Tk37fo5Ehv2OafyGzrQYhU6FV3xOV6EEjpIN0A6
hv5WOgGMETpkNjE6kug3OlfwMzpBUh465iM5OsdbQzrXIV462P8kOisudjrjx4k6
tjKNOrn5fToQJRo6aktMOsxPKTr9yx46tXIaOohRXTqxuEs6QPlnOkkiTzrTUzY6
cE5QOufOJTqgPiM6fY4JOvK+KTprzvw55KYoOkSgIDo2qiE6mtJcOpwUKDq4Jko6
W2tJOlQmEDoso1g6/nNbOh2mBTplHEw6qoo7Oqia4TkNrzM64sM/OoF6vTlw+Pk5
JU8hOu/aKjo5gvQ58SV1OZ3j1jklSkU6QyQdOrcDFjoYsMk5WxsgOjlcPjpq0BM6
NfrCOSau2TmxwSk6yBA+Ot0+PTrVTQE63hMbOq3IPzrB+Sw63aw9OirKFTp8izU6
GjWFOhloaTr6lXM6if6NOn7rozrmh2k6/CcVOqdjPjpkqGo6zA07OnO2pDlZ+fw5
tqAoOsNSCzqlLVE6Ok1COsTtQjoho0I6hGkaOt0UOToKLF46eyZSOosCQjp28fY5
O3OqOauRADqsIPM5/ZQ7Ot01hTozXXU6BFhoOgDQFDplOjw6IkEwOtLGFjpXECA6
+60gOgODhTncTQg6EhUuOusvDDp9KNs5jcmTOdue8jnbJP05vMABOhLTCTqRzhE6
dynJOeheKTphl0c6+YQpOuB6JDoR1CE6fermOdVYzTkPpQU69rUcOtvYFjr58BY6
0THrOd4dvDnQI7o5Yf0MOh3BGzoksDU6gKs5OgSgAzqNTRA6eUZFOuhKIToyBAA6
Ajj0OdThEjpuuys68rIFOulRCTprff45Y9E8OrsASjpbnFI6NkwkOi/8KTqMvRA6
m1ofOkTOLjpduB06BHFZOoebdTqfQyU61doiOgFzOzoa5uM5Vz/8OWr/AToh2Ss6
qsFNOuUcLzqEPC060KRoOjg1XjqaV0Y6vIohOnTG5TlZvkI6yJMpOnFmBzpMdUE6
56M/OqgNJTqEkgM6ProBOqPXMzp9vTQ6FhI4Oky4Bjq61BM6c0dSOp80DDr+lwY6
7yIYOtkODToO5x06IyMkOpSXBToVTuk5Lg/hORAWDjrIPkQ6wOcqOny65zmHHdg5
sn8XOqzSKToVnb05eiLoOcQjBTqRUdc5PlbFOZICAzravko6jIMrOukqDDomQjU6
vRUpOqib2DmjpyI6JPxAOp2wRjr5Aic6icK3OX900zm02uQ5pNrmOf1GGzpJXPo5
RKhCOgKq0zkwchw6osRUOm0WRTr9Ecg5/u31Oc7OCzqgYyo6CwY5OlF+Jjq7GDE6
J603OvZO8jkvjOo5XrAhOt2yIzotfjE6mtArOk6ZGjp/MCk6jpIgOlfS/zmE1EI6
23U0OuJ6BzpMkTo6itItOrrPBzrfGVQ6Jg1mOmH/Sjo2FDc6fSY6Oq0VGzoKcmU6
TS1jOpIYXTqECyc6ecozOkopADokhik6Ia08OpxaPTrXj246lgDfORhE9TkO1Ps5
Fqr2OdxOJzr2ckk6fjQqOudY1jnahg065jkiOoxgDzpnHNo5FUH8OecGHDovhQw6
/rf0OTzrBDqYVdw5skoNOsBMJjqLax06yPIIOgJGQDqrN2A6+0hiOvYORjoEoyw6
YzMxOnFMMjrCWT46FQIsOvzlHzqMbuc5suvPOTrPADrbz/Y55gMjOuR8DzqqX985
R68eOo6rJzpkVyQ6cv4iOpvyFjovIyg6y8ZYOqZs5zlc0xI6
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[11]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
CeVqPiaLCz9ftCk/NealPmODoz3nml8961CPPcvDhD3doxc9qL9DPXKAoz2OlpM9
ZM4dPTXOID0EIw49m+A6PRiNEz0hbAI9MWYwPYobGz1G2Bo9uq9iPV3kuD0dM6s9
aNyDPf76Wj1skTo9ABQ6PZioOj3a0Ho96oiDPbMVcz2SkHg9SQm0PUv7lD1AL8Y9
XUfKPdAlqz0B7+w9tfvhPeLXyj2eK+89ApIyPtPkXz7YDYE+DvSzPkPXmj7425c+
JVc1PiVudT76XGA+UMWGPnL2kD7gj5Q+3iyMPsWhpz7Fka0+YEugPhQCyj4WfOE+
MVZvP8bdkj9Cjc4/6013QN2s8kCqOeBAEc6XQOXxEkDk7NA/kiyZP9cxZT/czjc/
FfVYPzYAGj+64Rg/9xXsPzNR+j+MQ5s/SjtYP3DFnT+npLk/1t/2P07zEUBZ2BpA
1LxAQBe3BEEwOg1CUrcZQpTBNUGEbJRA2rkOQOZUK0A4kxhA9OntP3ve9D+yL1VA
re6lQLR6pEAaKzZAN78tQI5hEUAY7sI/fmKJP6CrGj/TEyA//kbkPlLtXj7LaqM+
RcKiPqtVfz5ATJM+tD2fPjr9cj57aEA+fkwqPpvCUz6Zwoc+Ym9kPm0jGT7ez08+
vt8lPjE3BT7D0+89sHbePUXC0z2WNgo+6GnJPVDirj1LlO09MO+7PVO1jj1iras9
XPmcPQr8nD1h2MA9e+u0PWmVmz0aJrU9QaDLPZ4qgj1XPpA90kWxPaNQoD3NiYw9
HCKXPUhbmj1brcY9oLChPRNZZD2mt6A9U+32PbXVBD7+kMM98vKUPcCwfT2c8rE9
7ySJPXX1Zz2IUr095B+iPaMyUD0gpok9FV9RPYukaT0S1II95+pHPclDHT3wa/08
nAlRPUUgUT0kQEA9EOhZPQTE0T3JTl0+BRwoPpvrbz0lHWQ9uGNOPY6aQj0/AkE9
nOQvPZ8Zcj2gkY49Z8alPazraD3Zykg9viNFPfnPaz036UI9RWgbPU4P4TyTINs8
U3gyPSpjFD29a9U8bwTjPKeQDT2/VDE9YSIsPbpZ8zza+cI8J0e1PBJs5TwrPdk8
Vb/3PGSBMj2qCvs8wfq1PCm65jwguvE8t+PQPMMnrDyvsBQ9ADetPH0PvDzB2QY9
NTYKPZVhFz15jgI9GL3FPMwD4jxHA708FrOuPJ9IjzxlfJE8h/uQPOmcgzzKr5Y8
TU+GPNF8qzzyfqI85EG7PP6PcTzVw6E8fk/vPAkZBz11Vq88XuuEPLgCljwDP6g8
nsiyPLrToTyLhN08GtK/PGdquDyZ1Ko8CPnNPJN6tDxW24s83VuJPGPKMTzky2Y8
49g5PMMTgDzhi1g8FoNSPNMChjzadqg8X8hfPGETHTw88ms86zi7PFZ6pzxdB588
3dfTPJRasDyqL4E8pYpzPGSuhDxSaJk8Ea6VPNtNmTyrTW48jDiCPM4NPTw164o8
ZUSYPAl5dTyigvI7bFSSPB7kizxET4g8PQaJPNJrpzxuu6Q8c8GTPBY5ezzfQW08
m7GjPEVbczxL/Tk8cTBHPGY7bDyfSYU8pixxPDtJ+jtcpz08fbB2PCoFeDzNEU88
zPDTOyL8SDwk41o8ayIvPCSbRzz2ICY8f3LmO1F3XTwRBIY8l8hZPPQfPDw/J3k8
CKVYPGa3HzwIKUY8CMsxPL4RNTwAmzU8sZsfPPtYKDxcPjs8bIc2PAkFNTy8oxk8
C2VjPM46QDy7HBo8QlVXPM53UjwEO1s83p0oPGQX4zsfTgM89xFHPDv8KDwp/Q48
7ZBrPEAfJTxwFg08jxknPKqJKTxWaS48LrTwO5MZvztJnSU8q1UEPOa1ezxPNm88
TqZQPH6FGDyo9o48euzYPKTNnzzNN+g7WS24O8JHrzvRe9k74qsOPDNXGzyS+fE7
Z4r+OzoKIzyooTI8RAkyPKNRGDxaSRA8/qwJPNdnIjwwxzs8OjkSPI8Z4jvRruA7
h0nfO2LNwTvwA/E7gpL0O0Fi7DuyYRc8dmn4O2b5gTtzYb87shu5OyTpyzv7Bhw8
ZwvxO58/tTuH+5s7DpCYO+dCZzsfjWI7K8a7O8nICTxe5cs7OXu+O3do0DsLeM47
JQ2wOzvj6jvlE/I77uXzOw6e8zsiyJ47dnaJOwrYuDszgwA8kE4FPHQoBjyCb547
t/+kO6kzijupSW07xTbNO8rE0DtOh/k7S9jyO5iN0js1KpM7RgyNOw4Gozuiddg7
lPGEOy/YiTt8B+I7FWADPDUtuDtFX7A7h4/HO/dzsjtXqrk7IebgO6s5qjvGS547
GoOsOwN0xjupFgQ8vha3O7sUmjtVgqg7IrTdO/QMzDsOjqw7p2yjOwa22Du/uLo7
1cSaOxJB2jswavg7n4bmO3UKpTsdZC07uFqhOxTGuTuxKKM7zw+iO3nvkjsOR5U7
eFydO25ymjsmwKI74mKUOyt5hDsh/4Y7rDiLO7hyWjvlUZ47cZ7kO0s40jtLhKE7
cMXXO2dJxzsJC5475xthO5W7ejtm/oM7EnWLOzGTnzsq6sg7DBugO4mlszvz0qI7
skpnO4p2uzvDAuE7oOrxO8B+ujteSKM7dVXEOyxOuju4KWg73AeGO/g0mDthQIM7
ZpSwOw+IxjuTU747emK1O+94vzuQVKU77ByMO4ksfTt7yGg79altOzquozvW57w7
MRSlO+FCiTtff4s7X7WQO55aaTuXV4Q7geSCOzCadDshh4I7v/emOzP5jjvTLbA7
fADHO1bbqjug0ac7ZpiHOwoanzuXapA7iXKEO0gSeDuZSU07BvGBOwgLhjsj/YY7
2RZ/Oy3KcTvCA4U7YrCOOyjljjswAH07bdJvO29rpTt0I6c7LEZ9O8DINDvUFEM7
6zN+OxIR2Duee3E7CnwVO8bUPzv4O0Q7Ik2yOwBruDt5eaA7jOujOwvPPDtJKjE7
BTCLO7GIezucHx471P4cOx9BMzuwMmI7FsBmOwBbkDtIBJI7WotZO5j1XzsorGM7
il0uO4wPHjsrr207HxphO1lMGTsy5T07gTOGO0Ymkzu23mo7J1SaOxH7eTv3jIQ7
69uuO2DoiTvq4ZQ7Q61xO4B0Rjv98ko7tN5pO8J/ezs3Fsw6+a3tOtp4EzvnIxA7
sEgtO/urYTsYiRM7HHDrOtmjXjtkmJk7M5GMO+/MUzv9Z4M7/2JJO0lcBDvd9CY7
GRc1O0xIgjt9XKU7NV2WO2/LhjsgPIY7hByJO4GedTuyNU47GNHbOtQ7Cjt2ZBk7
43wfO88KFzsSHBs7WwlQO1cSHjsHEg07NAJQO5o5RDvSqTM7B9goO9wuQDsgLDc7
lekGO1KLJTtAcTA74p7aOrjt4zoG7tY6q1wFO78RZzv7vIM7NNhCO1zA9Tp5Ayc7
neY2O835yTrHvic7L3Q9O8SsgjsJDG87tdhHOynV+zqgmd06IQlUO3DYXzs36yY7
/60yO9oBSzuNNCo7zNtHO2RWPDvFQAY7cV64OpZO5TrHbPM6lwjiOl3Fxzo1iRs7
kDpfO3PCVzswsB47N08CO5hwLjto18U6/pjwOmUfDDvWYiE7u40nO9h6Pjs5wSk7
t3MVOxS4GTur1Mw60aoNO335GDsFsS07nRomOyDECTvXVyo76HUWO5El7jobmxc7
PXECOwPEDDtR8+o6K9+2OnOkWTrA4Qo7JwgdO2yKsTr0J946KjY+Owm5KjvipyY7
ubEUO9OPETsFBt8696ocOyqKJjsc+NQ6cUI3OwAlKTuyXrw6XXXpOl3CEjvCCCE7
QUEpO6VYEDsVogI7vvTwOpGTETvOpBo7BpMIO2dQODsAhTg7FJBDOxdiQzu8lEA7
cosZOyRULjvj6jw7EOn+OkRqkjr5SJA6xfaVOg8gCDu4OwQ7vOg5O6OfNTuB0v86
1Y0aO1J2Xjv7Tv46pjH/OsGENztoivU6I8TTOuOnFjtrlBU7yy3XOvmr/Tr7giE7
ltgmOz+NEzvKngw7jlDiOu5Z0TpUmuo6AsDAOh0isDoFBQE7PLQmO/s0IztreSY7
m2wxOxAvMjt4Uto6EmGiOtS2yjp00Sg7LuQhO74szTrZtgY70hUKOz5LBjt9PA47
E/0YOyI0JTu34yo7MoMPO9KmHjskWR07qOcFO7zTATt5ugI7XwLUOkmf0DoAs8s6
HxgHO4A+FzsFzvk6UCzAOt8ckzqxZQU7viPPOqzq1TrC59g6ycbyOiGhLTum7wA7
Qdm8OkIL3ToECPs6D+G/OvI+rzorqOk6yYT1OsynFjvM0Qk7KVYHO5aW1zqlO9U6
zXoAO1oUzTpBbqI6Y6qyOm3s6joIp/46S8bIOhAfuTqoPQI7XVe7OtvgtTqkAfM6
4sIWO90I4jrvcbE6IEHwOjht9jreDhA7CiQKO/1d2TprrK06vVeNOk62rjoBm8c6
yuxdOsUlljouCPo6VCsbO2lE6zpQU/46b6HKOlGL2Tpwx+U62fLEOm0d3TrkFZM6
yrPYOu6E4DpYDKA6DM2UOnzEyjqYM8s6FnyjOsyozTrUFvY6/BS/Om8MwjpPksQ6
cwnUOtAL5Dqt/+I65WK0OhLVsDpw89s6uFLLOihihDrRV4k6m5KWOrDSlzooq+o6
y9SjOulyjTqcysQ6PLzeOqzm1TpInak6OU3nOjYo4TrvGN068Ef/Ovc+qjpXKMc6
KLvTOs9e+TrYGMg6Lg+WOgx1nTpECFI69JiJOjRh9jrDg9Y6MhXLOshm3jrPj6k6
xq7NOkkBxzomz7g6uXSrOgIbtToI0Yo6QY6bOpGRvDrwqc86RnCxOvorWTrgiJc6
XQB8OphlbTqzvZY6F8dTOmUlWTobWoc6n+GBOtE1lDpGgbk6rVm3OhuV8zrnmeY6
Moi3OlILojpH5KI6Il2YOsXWqjqBmtc6hEO6OhJDpjrWEWo6C8iZOgPv3jpj9d46
Wm/dOkorwzolVqo6cP2SOthEdTqqKoQ6sNmYOvuopTqu8qo6C1e+OnEj7TqhNfE6
HZK0OohRgTpG5bk6pzXEOn9wYjrokYA6vWufOtPMoDqhZc062g/IOpeetToKyHw6
JJ9FOkXFYTpypp46EB+SOhgidTqnJJA6LzOhOtZXmzqK7Xo65l+fOgpKkzqr+mk6
iereOuQSxjr3AU06FAKLOtxrtzomlYM6tt6aOtzDkTrAZp460/eiOnFCpDpyn8U6
LdDLOlw1jDrGFWg6PppvOnuPgDo8go46wniPOvo4pjopkHc6yIKBOhXFmTo4rJM6
rwS9Og5zkzo7Y186KSR2OkGPmTrsIrw6oCegOjU4VDoxJY46rr6dOjTDeTr1dXw6
NPqQOjsb6DqP1qs6eVCPOlpnuTppfI86RpyGOugfjDolE346S3pyOhx7XTrvV486
kJGFOgM+iTq1WbQ6hdOqOvc2ijq11ZA6SJKBOrRchjpwb1I68jhsOr9blzoFxrs6
tYPHOhJGZjpx+g467v8IOnFAUzrL6VU68C06Omf0fDqgfDc6dqyFOm9wizpnv5U6
rWdyOuTFYDqC4YQ6zGegOnwHmjpxjKE6UgKLOonEpjrZAaA62+MoOjQpeTqMCXE6
jiqVOukljDqKNIE6V5SOOlqHdDp+4jo6ntcsOnmRmzoOoI462rmEOtNskzrphm86
gYxpOqsRSzr0bB86mMUUOg3iRTqgoUA6mrZOOtRGdjoh0Jw6ANqWOl64yDoH8L06
d1aSOpw5jDqVIj06frlXOm4ETjpnDig68CM9Ov7NTTpQU5M69HOcOlSIbjpl9kc6
AxtBOoChizq+LpE6KZFdOpLUHzpSuCQ6Vgb/OVpCGzrtAns6MkBEOtFxLzp3pGA6
i1OJOmHYNDrT8Ts6wdo+OjCsOzo+Ri46cP4HOnKZJDpe4js6JnR/OlNDgTqwmkw6
ZqoROhtIRDrGzJQ6F6SKOvQ1QDolcVM6j2FYOjGXYjrl0mM6b6VKOhSMNDpNzGE6
WoycOvSInDqMI546SdyWOqD4KTpfNzo6/DY7Ot+xaDqu8ok6UhU6OgZvKzpzaGI6
kr1gOrwjlzoCt5U69vB2OqS9njpCS5E6JE6KOtTdQjqq+xo6JiotOn1W/Dl9HCE6
VopTOkktZDqBfG46JhdsOv1IMzpBZmY6GhtSOnsZWTrtsD86XhzxOYQa1jkxYEE6
7TZROunCJjqLFEA6zXRYOuxsNzqMozk6sN9bOpbyOjpoFeY5cGI2Op04RzrcBOc5
Lk/YOSF2JTo+7RA6D0gbOrfgMjrmTzw61DxsOlpqSDqfUEM6DZQqOtFITzqspWk6
YT4+OkxfWjrCOlI64YlEOmH6eDo0zCk6H2YIOtZJDTpwCTw6EEkGOofCPTo/B0M6
o50sOtpeQToAmF46cbloOizugDqt5mY6xSktOqeaIDrc0GU6mzJyOq1jNTrh7iI6
7++AOoWOmjpJG2k67ckoOo1MSzpC+mE6EY1OOve/ITqUnys6P7A3Ojh9KzrSpzo6
UaBbOm/VDzqPjTM6nIiDOnN+hjoBJTA6IeQ/OiDtjDq2UZE6s0NNOj2JBzqrmiM6
qp4XOinITTpr91c6ulVPOsOYhzqCfpM6WPB6OkHPQzojYuM5MPUlOuLIHzrGymM6
1NhVOj4GMDr+hTk66HlUOmt/TDopYUg6PkonOsXpJTqYvzE6+lRBOjxITDo57ys6
5XIDOowEpDkOli06KY5COiKSTTr9Ozs6SV1xOtn0VzprsVc6tZ95OjpWBDrlnjA6
RcUvOlOBHDoVgz065jQiOnjELDp9XBk6vxIWOruFvzn0O0A6iG6LOuKPVDomukE6
XBnIOeBcBzrXFuo5ndgNOquTKDokZDc6t1hzOju/TjqP+bQ5
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[12]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">1</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Array Type="float">
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
X9MWP0W8BkCsNzFA5bC8P0UvFD/Xeg8/T7pIP5MLQD/428E+Rq9qPoJDOj6n70I+
5bsePrJb8T1Pj+Y9crwJPmc+8j2OLew90znHPeKU3D2b05k9zxfCPeefyT2cEqc9
YHzaPfQrnj1KWCk9YjS/PCjN1Dw8k3c8WXKKPLqEmjwcnoc88nJ7PORqozysQqI8
aGWPPEXmgTxD9l88IrFQPLQJeDxVjZE8jbCfPPMVnDwxxXI8GjRwPOcZejwLGVQ8
/AFSPJEglzyTyp08jkW6PH76pTymqJ883TqGPKl+ejzxTog8cnx0PNGvezxsZGc8
Z/q0PADhyzyd6sE8lq33PFR2BT1b79I8rTKwPNomuDzWJMQ8D6G9PMF2rTzAIaw8
980FPdQPBz2Wsdw8ITPZPBt+5zzGYsI86NWdPOA61jxc0O08FaELPT+iCz2fEMg8
UI7KPMOaiTzfD8M93tfpPX6uZT3hZDE9GW3xPKj+ND2k4CI9ir0GPQzgBT0sHjs9
Sb5fPY0aJj0OOqQ8xPDvPDp+LT003EU9Ud5FPbFGCT3jW0w9hHYXPWFYzjwkxi89
RAhFPQn2ND1+Q2c9nP6IPdHdZT1/8kc9kgBGPSuJiT3rt709qyWnPdNTdz0Uf7Q9
0JaaPVAfhT2D6IE96PCBPb84hD0xUbo9x4+NPbJUjj0mo749lOaWPZvejT10TLM9
382rPYnjuz2hlfY9bU/zPYth7j1jvRM+ZvIyPpmF7j1Q6xQ+iDlTPvbYTz7GFUs+
wVd8PmYskz4ga94+u1rSPoq8xj4/BBg//UR9Px/GHUBAfRRBRWkXQYQRNEC7kJ8/
hxE0PxBO4D55lQc/0LjaPpNsXj654oM+/5YePujuND6tgzw+mQHoPYIhrj0q43I9
QXClPVpHnD0OrIY9Uf9ePcidTz2Y8zQ9LM5hPa4iKT2dqzw9wwshPZIu3TyqQ9k8
IDPvPMXa5DxdaqE87uCHPB+AMTxK3Kk7lgetOxR+DjyiXWI84D2UPDiBpzy9NNs8
4txnPWfZaj07F3U9NbKiPX4A+T2xdGI+8aGLPs/VsD7Yj30/c34nQDrYEUDAQDE/
3erLPhCuwj7K8Ic+1YkZPn9tKD7N0xw+H/X8PUx3sz0wwRI+ie2kPa8Mqj2wcuM9
TTDhPTd17D0tXMI9ACyLPeDynz0PzIQ9qi1uPcEpOj2/5zk9qKY6PTeIIz2LtT89
RwQiPaMQSD0a2zY9ojlSPS0/CT0/RTE9Shd/PWHGiz1f5C49Pxf3PIIOCz0Uqwc9
rfAoPYBgIz20JFg9/qo4PcXfLj0dKR09ljA4PY/0IT1e6f08/OTvPHttmTz8d9E8
dj+mPE4m4jyrJLQ85JGzPBK52DwgIA49bUrHPFQUXTyl/7Y8HoUbPfmBBj2tBvc8
aeYpPYjxDT1fRtI8k+PCPHW72Twb+/E8qgfrPK7x7TyLNLk8ApDNPBaIkzxY+tQ8
NfTmPH5XtDw82DA84JfZPIKsxjxdtcE8a7XJPAr99Twxx+88df7UPBJ0rjy6/qo8
DL72PDuPszyYQ448qC6UPApRrTzAB708TXqrPK1rOzwWioU8N1qrPCwPqzz0G408
R6wPPGC/ijzwqZk8nqtuPDJSeTx2mHs8YNEQPFKpjzxiRas8tSqNPLzJcDyMy6U8
2oqSPFKlUzylHoQ8+ghtPEaQdDwbknI8sF5XPDzvZzw8dH48pathPMxHXzx2BEE8
F2SSPDBkezwhAEE8lpSCPN8HhDwuYYU8i4VKPCDxCjzhBSE8xwNwPAe+TzxKoCw8
pNWOPOLJSjxSHio80BFHPFJ3QzwNZEk8EBgJPF/P7jvLyD08dNIQPK6BfzzuoXE8
cKBMPHmF7ztxNyI8HwJcPFQepjwwq6U8+zhZPGUXFDzC1iw8NzdPPH99Zjw/ODU8
ffwyPBx0VzxhMG88tpJwPK+ZTTy8uTg8q0wxPAxvTzxgf3E8hbM/PGbAFjz1+Q88
kcoGPO/P6TuZ6xw8ijsXPB5qGjzlmT884+EdPO37sztH4/g7/WTdO0U+/jtLrEU8
GboXPAHN2DuiMsU7OWmzO5lkmzumMYQ7Y9XbO0kcITw87uk73ZrZO9QE+ztJI/07
aS7aO5M4ETwKwRE8YMUSPM/hGzwm5sw7YDinO+pi1TtVBxU8kM8ePHx8HTxkQ7Y7
TcPROy7OrDsTSKY7Omv5O3xVAjyUxBc8YM4WPP8sBjwsJbM7FoypOzUexzscVv07
ASGcO8sNqDtAU/w7k2UZPPFt4Tu1sdE7zODkO/VSyzt2ptI75E4CPMYK0TsGpbc7
IE68OwKu6ztlCBg87r7NOw5Mrjv0rMI7XwIKPJ2g+jvgaMw76kjAO4MV+jtbYtU7
ktm4O0OJ+jsmVww8Z1kGPAFmwTvXmUM7iSq/O0Dh5DtR8MA7/tq6O6qpqzuvmaQ7
PJqzO5Yjrzvkn7w7o2GrO9JemDs+TaQ7lDChO27EgDt/8LE7erYBPNfZ7jufOLk7
Tvn1O26j5TuHgLk7JUqCO7uQmDtXl507mVygO0mosjvkuus7UQjAO3yEyjuM0r47
QYuIO9670Tu03Pw7/dsJPNugyDswaKg71WfPO9v1wTvvl3E7zzySO/5QqTvKDZk7
mNbMO9Bw4DuVrdo7cJTJO6Q/3zvhFcE7PQKTO3yGgTtQU4g77dSJO1tOsDvku807
fgW3O9K9ozuZdqY7I6yfO5q6gjtQi4U7gTGIO2IAizuAGZM7D4+7O5HXnDswmLU7
9hjaOycEvDuAtLo7rtGXO7H/szvAz6A7wX2UO31OjTv481c7xeaAO799jjstzpM7
NfOSO9u2iTss0JA782aZOwhxnTsW7Ig7huaCO2sXrzsJrao785+FO2g1Ozu3vGY7
P5OGO1oh5jvPi4Y7774vO2K3TDunh0w71zG8O86EzTubtrY7tZ2zO3ryYDtMMkY7
6WiQOyUAiDsAETE7J+kXO1dgKTvh3Wc7nmSAO2jRoTu76Zs7naNfO2vlcjvwu3c7
LJFEO5S9KDviiX0791NqO7dCHDufJkM7z/SIOw+3mTtFjYQ77mGjO0rMhjtsSpM7
WUy2OwgLkzvMqJ47RaOGO7HSVjtIx2E7ak13O6EYgTsEI+I6yjEiO8rvFjunMxo7
b3pMO6hLgDvXvB47JszsOpfDbDtSTaY70Y6aO8pMZzv2UpQ7xCVmO939BDuRuyk7
cnYyO++dizujFq47NlulO0pikjv+Go07R8uSO9vZgzsbbkQ7LLXZOunADTufthY7
fVUeOyriHTsyLDs7y6JoO8E+KjtUog87hTFJO5g3VTv65Vc7Wi9BO9H1WTscUl87
yiUrO1W8OjvH0kQ73CL0OtPyBDtWlOY6i9IQO92eeTu94Ys77MhIO/fiBDv8QBs7
Oqs7OwyqwzoMvUM7IA5IO50BiDtVqX87iZJbO5yHEztdXt06BmFWO09XaDtzjyk7
tYM8O6X1TjtejCI764pUOxr6WzuOYSM7e9/XOtDsATsmIQQ7tukAO3j3BDtlmx47
01NoO6JPajvfyzg76wkXOyDsPzugXNI6yt8DO3MfIjsIWjU7WjcvO9KWSztRLjA7
EtwXOyrhIDuq2cU6WxcKOznSFDubvDg7OvI7O9RyGTsRqDk7OjsJO+1C3jpyBBk7
XBoCO7l/HDsV1gE7n5bWOsWQpDr6GSA7eschO/G8tzqXDuc6J0VJOzQ8Pjtwpy47
/coTO84EHTtzc+86OiciO3xFNTtPn9U6ifosO+5WLDuuL786ccztOsdBDjuVnyE7
98A0OxxCHDtFGAw7sc7xOmJfEjtxWBo7PPEWO7HVRTtu2zQ7hyFBO1e7Rzu8C0k7
K4YfOyVWMDtCIy47+nruOp+EgDoA/JE6XT2gOsTBDzufjwg7hOU8O92YOTuCKwA7
tngaO8NZZTtt/QA7e/ERO1QMQDvjTwY7SGDqOpYwHjtTIiU7LYjsOhVbAjufgSY7
atU1O3MOJjvX7xI7+g7tOtG76jpwdPY6JLDUOniDtzrg3x87EN07OwEyKju/ECE7
NO4rO/mQNDuhlNQ6qPOaOmuOxjonoTQ7RwIvO/EPwTo7SAc7XXEYO640/jp/oAA7
yi4jO54PPDsorDo7d4oRO+1NGzsSnCs7KtkDO9mH8Dobuwc7lknfOiX1xTrqQ8M6
1tACO12wFTshKQU7oHu6OoCakDrGsQg7SKrLOq3h1TqAoN06za0BO8ivOzvQ4go7
mXXEOnkG5DqFrgo7y23lOk3jwTo8P986plLoOsnuFTt8QxI7vSsSO4Cs7DopP+Q6
qawKO6oSzjps5bY6kC7QOq+h8TrB4AI7I1HZOt7WwDp+A+062oymOimcuDohAgQ7
wQ0jO2208ToiXrs6LwT4Ohdm+zoqfgQ7KRQFOwNJ5jqTmac6yYWKOpQ+jDq+8LQ6
zqIzOqGinToOMu06nJoUOzGhADvnOwU76tbROrgI7DqwqeQ6OGS8OsBG1jqEIoE6
o+7SOj8b1TptDpA68y+aOpJj3jqMStg6tvSxOsZguDqNmO06jT/HOp/g0DoIwLo6
/yTQOvUY0zr9XOM6xYrDOjtFrzoLR+c6ca/mOuL9qzo/A6A6j36WOtppoDqCO/86
ylTBOowVuTr7CNI6CB3nOrEa5DqZ77c6z8HnOvxm+To0feg6mM/8OiSAxDomy6U6
CUyxOp4D9Trdato6YdKuOn/+mDrydko6MjSbOmrW5ToYxck6lIHQOs9/1zouBKg6
s5u8Ovc7yDoRUbY6gNCbOuuSwDoJjZo6GmG6Oo+0vTrr+706TiifOiRqbDoHh5o6
Qh+COg5ubDp+ip06PHiNOsQ8jDrLj5868PeGOmv0iDr+gro6xMm6OhFWADvGEPM6
0THMOl3smzq/jZc6L4OVOrtrlDqa5Mo6sa2yOor+njoXLoI6gDWeOi5W3TpQY8w6
fQ2+OtI4qjqcqK06gO+UOsK0XzobOGM68wiKOmTtoDp4mp46TSaxOttO2zpC6dQ6
XumpOhvtgTqNgLA6NCyxOpO4gDoXUYw6qqmlOrPdszrjVNM6IZrYOpGFtjrvgXY6
YGhpOrIugzrzzpQ6BlF6OiJAczqnGIs6OyabOquxkjrpkmI6avqHOhntkzqLKUM6
yLPSOoQRvDrFmlg6xd6HOmA7szpq2oQ6YHG2OsNDmjr6yKs63fKUOnYUnjpj1cI6
07HROvmsmzppZlg6cTaLOigMkTq9epI6tC5xOgiShDqxums6nxOZOtrlqjra9506
IpHGOkfUjjot1Ew6nqpDOgvCmTqj8746kAijOt8XKjqaC4U6EYKrOjZBaTrWiIA6
vDl3Oi7N2Tqulao61uqTOup9ujpuCJI6Z0GaOpulkTpcf4E679CGOv+gYjq72Yk6
421POs9dfDqWqas6gNKdOg9niTqyaqk6t2+KOvk6djp6o2M6MDuBOvcsnjqOMLI6
Cmu3OvAuXDqEk0E6Q3EwOvyAbzo2cG060qxdOt8gmDoJBD066mdbOup5hzrdeJU6
+M9+Og5/RDp0zV06EVaSOtemnzomS5A6MrZyOq5ylTrXw446r/4iOou8ZDrfsFo6
NHR9OpeDYTpvAI86MNubOqjjdDrKrTc6jTM+OoFuqDpPLaQ6SkGSOkF1ljok1mM6
NkZVOhpnUDp+fys63TgiOu9BVjrEDDk6vAFSOnGSbToBo5Q6DsNtOizrtzrEXLE6
NASJOo60djoEwUU63T+COjtPZjrz+Do62rlHOs+yVDpBx4c69iqNOogRazoIu086
jSE6Ol6/jDr7P5468gNwOpACEjoaGxM6KmgYOkB6MTqLY406Y2taOv4SFzrrlV86
2IWQOsT+QjoroT06HQsvOixiRTp92ls6MR86OibtHDp1pTI6fRJ4OncXbjoT4yQ6
skzmOcX+Gzq6O186P3OIOkCOajpwJmc6RhMwOnxiWDqS0XE6KhVjOjYQNTq+T006
bMCHOsHHjzoK35467PevOt6pYjoif1o6RG8iOi9QSDpc8Gg6YeEgOgiI9TnczVE6
BzJwOlq9gDqEKHA69cNxOjUakjqT/YY6lwVqOpacOjrAK006RJlBOhEK7jlfkzo6
tVlpOoJBbzq9/Vo6Ld9LOjjNOzpF7kc6DhoGOuBXKDpz8kY6lFQSOhRMBDrp9l86
H0RCOoPsIDo/Biw68h8zOsiQDTpbzQ46Wu5EOqh3LjqQUBg6R+lIOhtFVzpPjgM6
XdjKOTqrKzpJBwc6qdUAOon4FzojRyc65Bw4OsUBKDqeZhA6OqYLOhNbSjr2yYk6
28FPOk5WNjoPezQ6xQxxOgK7kTq0Rz06NcwROnopCjo45zA6jWcQOnTkSTqi8zI6
tsUwOrUZJTqoHXs63ctpOq+LXTpHfj0655oKOp3LADq16C86jkg5OttmLjo/dzQ6
XrNlOrhghjqvCkg6FaYhOqqcSToKQmM6DktiOm6VPzrwMzM6eCMvOjmDGjoDyjw6
n29VOoEiFTpOTyU6m3ZfOswVcToN+WM64BRaOoo5iToE74Y6oeBHOic9HzpRLh86
iS8ROq3kRTrioSU6gJoZOqO+WjoI9IU6JWR3OmcQRToemx86JvYEOh/0BDoNSVs6
xLZPOtzWMjr7NmQ64I6EOpALYjpJpEU6yIkqOmoIJDob0iQ69NMpOrUINzp1iC06
gsrMOUZztTm22SI6IvtBOvofaToAuD46mkhQOnd7QjpFTEI6GgFVOiPE8DmhDhQ6
xbgbOrfxATqfwQ06YgkpOjNPETr9Kw46NMIfOh4n0zm/ZEQ6c3B7OtfiNjoFYTo6
Ak3OOVDt+znOfvw5QGfzOaS0FToIHjA6ccx6OgXeNTpYIu05
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[13]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">2</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">12</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_L_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_T_IN1</Param>
    <Param Name="ChannelB[3]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_V_IN1</Param>
    <Param Name="ChannelB[4]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_R_IN1</Param>
    <Param Name="ChannelB[5]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_P_IN1</Param>
    <Param Name="ChannelB[6]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_Y_IN1</Param>
    <Param Name="ChannelB[7]" Type="string" Unit="channel">K1:VIS-BS_BF_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[8]" Type="string" Unit="channel">K1:VIS-BS_F1_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[9]" Type="string" Unit="channel">K1:VIS-BS_F0_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[10]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="ChannelB[11]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="ChannelB[12]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Array Type="floatComplex">
      <Dim>12</Dim>
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
JsYSvwAAAAAz1RXAEJX+vcbbkr/D/v4/SO6VvzqJ7z/sDYW/pT0+P3KXeb9uTDW/
SJiVv3pknr7WytE9fhixvstMvbygVpg88s27vs1HxjogJoO+qoDKvgXMIr+maIu+
EF5MvwMitr/OXFu/mElgv7AXEL/wY50+sCjmvbH0lj+oVTI/MdYZP03GRL1a76c+
SpcEvsYBN78dVua+M+b3Ow5mzL3W0ZU+y5pyPotAVr6go/Y+Lka6PpjZ6z1S+aY+
5HUgvzAScz6yoP2+JX9RP9QeJL5cg7S+OxJzPlPSZr+mbmy9DaiKPnNrKjyWOJA+
fgy4Pkp2Bb5LNX4+cLdoPu1lOr2L3IY9dOm6vjO1OLuN6JE+ykaYvi7Py77qCAA9
2+VvvjZIAj8+zAa+movuO345r74lzK2+1t/svqIgrT3VjeG9rVkWPJ+6vD4dKva+
fR4vPpIIDb7ADte+KEc4Pi5Vb78LEqw+4liqvsKBqz9JBgI/lUvIPiY6Hb2ukYo/
rRblvcP++LxgqAC/T3cSP4ir975AyIS+4DV6vyOsKL+jCgW/9M2oPs5AXr86xmE/
32kmv/UpAj+4xiq/5taSPMDLlL+m4Qc9OrVKv6ZzW75p0b6/AsO1vvN1q7+LFzy/
Un+bwCBbJz2AReDA8pg8PyIhEMFDWy8/qhmtwRrhBMHQfcPBzaRZwrLGEkLzB4fC
EMB3Qgr6IMLAIepBkAoiwcsizkH4P93A3GWkQX7xuMDWrodBSMd8wDJQpUFqcYrA
EjuDQkI0e8CGwe1CAbWsQGeVj0L2wklBIJWuwoX1A0M5qQfDqkK8QvjnOsIgZ/pA
q16iwf0Hm0ATh8bBTRDXQHZm3MF2RtFAfUYVwhKdlkAFsQjChMOVP71DaMEGquy/
ypzTwb4AnMDIe4vBrDQ1wcOuAsHi6orBHoRoQd177z8aLNNADZucPpq9jD/F3cm/
sq/OPs6HT7+VxiXArmGzvys8FcCATwU+7rg8wI03qjtFJ1XACwjSvj5fCsH9hba+
shpfwTr/q79pT8XAAi/vwEqGb0BGFsq/4/BfQUqV48DH/IhBBF2+wKkISUGCg2TA
yTkMQU5ZCMArDFZAXSkOv8abpEDt4ne/5TczQKqHBb8DhG0/I08Tvo85FEC95AS/
ioYeQJia2b7qkdU/is2ivoZiH0DGwGC9bsZhQD5tzL7Qxv0/MFJevvsGpD/qjbS9
3e2jP5Xd1j3yPA5AkIX8PC5faECsPoS+hQEpQHn9NL6+ZK0/HubSvVN9KED6sBS+
vujhP7oCCL6fQIc/focEvqhSeD+A4la9PaloP1aw4DsVBk4/tixIPdQtuz9auy69
ViQ7PyLCnzySehA/M9O6uNu+gT+4Mky905QxP1Jsnj0+mwc/qLEsPppGXT+SGZ89
fi0WPz2z4zyrrGA/xuv4PXmUqz94Euc9NpiNP4CqT7x2DU4/nfKmvUckmz9VQBi+
G8YBQLOiYLw2M7I/nnB8vFiumj/2y0A/Vp4EQAYsHT8GZc4/3enHvR4QXz/aI7K+
mHPjPtAhOr9mR008hiVSP/l5NEB4TjA+y4laQB6c97/Fde8/sDYfwMboL0CxkDDB
jzylwcUxOcKxjAHC7rkXwuOlY0A0pSDB6i/RQH/wi8DzT2LArR6MP9BX3L+dZCtA
ToYFwGjyI8CjqZLAvSVSv2ARBb6yNutAODKgQMqm7T+dVFe/2AEFQIpWPkA+kKBA
VWgaPjNogcDm0LVABcXBwL1AdkCLx0LBFdU5wHiZscBKQRnBzSmbwJtqgT6xdTPA
JqkGwAJUuz/7QEW/Tfn4PkO5Fr7tJgFAGmJlv3Nr1r7Lp0m+nrcGvzqXP75sZJ2+
fUUIvm2D1j4d3wc96uifvmBhv7zgfnY8wF3mvcI46L3Gt7E9mmUgPhb3hL7Q1dU+
xr1ivyqyGr9Xwrq9yGMiv2YbFr7bKCK/1cVOvqBefT79IIE+/OGNP4IBM74gwfs8
lOpBv5VDAr6RAoO/FzGjvjBi+L7zYnw847z2vuKTRj4iyzO/Q+gIv/0OtzyAx4A9
lkkLvwgjKj/Zw4m+IOH6PoLxGb5dtxe9RskBv4Dawr4qMny/uH/avuICW7890qS+
xphivzCn774+9vi+rtmlvur+FL9kLQs/0NBoPk2lET7ibfQ/aP0fvvEcGz92qj69
7vmUPuWc7b6kmZk+enRhvwzRvj0QLxa+jtyXvqLPP7724f++1SDSvo1utj3myiu+
wCbDPr9wBz99yrO+9jUDPT5pHb55x8W/qqinPhqsQb8m+Ts+g8+Bvmrhqj7Wrqu+
AK3TPiMMtjytUUI+FkhuPkKOoj5bnIQ+3ct+PnKdjr2STXs9JUpPvgry4L0DYHq8
SvS4vVLhtL0F+2a8sIScu1looz1gYBA+uv3rvYndyzy1KvG9jTeLvXiOYj2N/nk7
08vyvEsfPj2ekQu+ipCevHpbAr4Knz6+gxSuPKAY6r0emBe8a0J6vTMGd70+KQe+
RnzEvY43kr5CpuC9SFT4vUBS573NWnM+00qqPB+CJz5RABs+zs8ZPvg5QD5yXZk9
DbJlPkCaMLxE/Am99/m2PJYLzD2K25i+dh8FPhdms77+lWO86KqGvdZ9xb3bpaI9
ql+dPbJyub1JJqQ9XmFwvgv1xb2fSg++o3nVvYIvmrwTnZA9q1XVvCoFtT312k29
J1OVPMbXTr025TQ7wzzPvWXIqjy2i7A6p0TEvAowEL3jKX+8kgm9vTq1ob1qdTW9
OnXRvSoa2Lx6Z2u8dC0evJLYpD0Gs4q87nJpPZLrV72liDE89c9KvcjvmT3+5Zu9
pV/NPF3TPr5tl6Q7ficKvtJJiT1SEoq8+iS4PSbpKr2ojMw9c9zcvNaJXz0+8gI9
ENgWPbpLgzw+2Tq9i49APZ7bCLxS2rA8rrwAPS0hi7xVJqo9gt4FvUVNXD2MjKS9
zU2VvLuUG76NGTk7TqcTvl26XDzGEJK9oNw9PQOXa718EoU8GyK3vQBgj726tCg9
ExOyPctoCD6z5W49UnsMvYFahr1krBS+XkmMvTwHEb46Y/q7gBq/vaXpHz4AIxC7
Pp+BPv4NIT3W8Ai8FfBbPSRSGT3+56Y9AOHPOyevlDyBjZU9ag4MvsI0Fz4e7529
pnp1PW0MQr0z1gY9IRS4vEIQgDxaD4E9cBH2PM4KyD0gxJa9oBfdPDpOub1Wrjo9
JruxPeailDwThvY9oeECvMDWI70Mrps91VAAPNZOSD5mTo05kEPBPQsqHb3YNAQ9
IKMVO61Y+TyDDvc9ipeJPZ2Ufj3DkHE9yqCUPYZBabxW5rY8Bfk7vQbclzzWygG+
hYsSvLHytb3UVrg812kxPRtRcjsbOag9VSuKvNotIj0UWg694NTau8CRCb2K+OA8
gBsMOxXOQT3dbmo9u9EjvDa3FD1cTT698yThvGJemL3Rdcu83b6DO03m+j0RyZs9
huirPcpRhLyiTK09oBj0vcOtpTtUrEe9rjO/vMhFvrwNLxe8zQzgvav2fbxRXry9
SOybvH6vZLxZVC28+b8uvGCB0zyvOS89XjcMPkLgij3dPy49JjCtvBjB5bxDDOa7
TZPbPbYMbLxAqjU9nhCVvI5ttD09rWe8nT3jPT0Sjrqz2Ia7fvxMvAU66r2aI1e9
jWy0uodtA7w41kw9NryIPKqGKD6q0z89Rt4GPgzbEr0fI4w+k+EVvYBYfT6qd/47
6gFZPqif5D1Ttq09NvA1PEi8DT/OEsY9wkSNPt47pD8lltW/j4XEPyYVsb/ODgU/
s/7ivq1kTT2SG/u9M+Z9O8L4Tb6A6dQ9XfZxvrg7Nz0mfwW+PPA5Pfj/DDzw30K7
3f3XvYr7tryYSbi9/S73vAbSw73aPqM8NzAovka7Ar3lbaa9wP07vWc7yDy31Io8
ml7GObN7DruVz5G9dzWYPTorNL4u6CI9/EyHvY5xv7xmsv08BOw/PVZmur3nijO9
K2ugvQANKTpyHKS8Xns3PYp+Pjudj288oDAlvABjUTo+iam8xuACPRL9hjzvzpS8
YoQOvYIngL0edIq8oMdpvP5jKz0lgZu8WyokPZDYfTwI0Ea9qlKEPEr7qb29Oiu9
fiQjvbhidLz9AAS86hbvvPAsErsqi268uhrAO5bP1rxVF4U7xkycvcLT4bsmZSy8
MmqmumpcCbvjC6+8HYoEPV7Vhr2/Nhw9AsIwvZ2Hhbv65gG7vqVAvYoTJ71bAYm8
K7BtvSZjPz3gttm8AxddvDOIqrwaTNy8Ot1IPF9TOz12wLg9jaSoPcJhfT3Am828
yL6vPOA6Tr0qpWU94H85O4NTETwTe9S606s5vaMOiT3x5UO9y6KcPKvZAzzye8y8
tdCsPVvEEz3uxpc8plhmPRoJNb1KD2E7kseWPNsbXz0Y4x29w+87PYNpijwzgFY6
HYurPLr/FL0YlAC9oNw7vXJ/EL0uzFa8kMc7O2BA7brqAeC7ayeHvdkvGT0meGk8
RZWLPHJSyzwzhX45baVrvDV2U7wb1xk8uW8pvQDpODtlz3u8U44zu82u+bqGiL88
xnLAPO3pdLyINxg8XaDXPBj/nTxj+Ck9NkEjPVUxGT0zLT46sFTpuhI2yTxCjr28
Pq6DO7Zu6jt9/Hc8KoY8PQjwHLzta+s93UODvBavBD3u7AQ9YgXEO8J+ALwAKsW6
M0SfvIrnET3uMTK84nKku3krrDzG9VS8uQjLPPwCnr0mox+9wVMsve50BbxmO1a8
UG2tvCqrtTzLE1c8YdaXvEVn7Twl/pK98O2SPXRjIL2ghBg9VgGrvMDCWTrZ+gC9
aZIxPQf1o73GQzo9elLLOwUtX70iXjM90I59veX2GT3gIJM8CSuFvG3ARzw5Nr+8
5YcaPY0tIbz0mg89M4+zvD7ZirxeW5Y7Ld7cvBPPPDwzVxG6sOc/ve3Zvzzy0pO8
inZ7PRD2Dr3oAks85aCuu4eZRL3oHiG8UtuMPBAgW702Wm89zhg5vZFeqj3NHBy9
i8J0PYq4hL2T+gM81idmvWowQb1aDgC8mIA+vJsoh7xwR4m7dlMcvICbSLz1AR28
3a3cOw0bmDvmNq08oJsZvcXAnTzvfpu8w7DYO4p+FzwFjBG9rWhIPe1DXL3+/bG8
gqgCvckrSrz6hDs8gF1LPbrOuDtw7Ic95W9+Pb3b0D2u/fk8fpsxPA69ATxmtom7
myNxPGsCyjw6aI48nF2fvB1eYby2ali8zRvyu7f7Bz1CZUw9+NgTveeYKjw+CDU8
Glh+PVZGWT3ihIM8jAcBPajGRT3aqPy8A6ZoPV5edr0RNBY9304OvVOYeTuC6X+9
8yn6u8apSb1qOUa7p6axvG3Ijjx9pw68Qr/wvGAIJLu67Em9vu66vFQ4kr1dSye9
DQ8NuwuHjr0Amfe5kHkCvUOjs7t7WP28OFr/PP2D3rurrNs8cshuvM77yLxLryO9
k2FJvXrdE70O+uG8T6UVPesEuDxdJGs9MmcZvVU+jT2vyKu9xVG1uzWF0b0y6wC9
auOKvTFQlb3jhiq818MAveaNOLwLcLS8tT52O/owCbxyiNA8KoAsPG3tazw2Vqq8
CI/5Oy0Ppbt9uf68Gb3MPCM+H7349YA7Tl0uvLAx+7tIDo+8Q6UNPWcHCDxDIES8
oDxmPS2k7rzvmq48BlqCulVNXDuztsg8pc/Cu+P6GzrNHKK2e1CsPGdtHLwzhe08
U7aFPcpNVrx95U49JNhDvL0JIb0dHXU92+xNvS47vrwj2Bw7ioYxvfYTjzxZssq8
hXqsO6p+8jzAllW8f5u4PQUNFL1gR4o9VmcsPHa+9jwgSOY6yJiGPJcOF7379so8
H50avX1bNT3FC/I7QWyAvKISgrwhojG9S8SJvAM7Jz2Tvgu7rqyQPX60vzu7BKS7
mAR7vdaRXL2VGAe95g/JukkZmbzVXis9Bhz4vMVIQzxOsSW8HuLIO85D1TwwuOY8
l4ccPUs+Mzsq23A90u72vDNN9DuD4D69vd6/vKD2n7wp4rG87t+DPWDShrsFQFM9
tXgwu4/8KbyTvzi9dsgzPLtdYLyHAaS8Y7LbO47MhjzFokA8E6i6PECH4Dproag8
wgVtPVgXCz1Sz4s9O2vWPWP6Wz04s9s8gGxXPYUHKL3AjWq7sg1NvZamL70EUaY8
LbxavZPu5btW6cG8n1MIvLktw7t9Zuq8VJYBPJWn8rxyMg096NrvvK2OSboAMkE6
mgybPEukNbxmrN+7CAQyvXWRYbwuSJu7+GosvBgHbjsJYAu9EtytPH9PyztaHfA8
t/GBPSjtNj2A9rO6c8UTOnUgarwVtHi88CdBO/as6rr32KK80kz+PAWstTyz1T47
PYmnPG2Hz7x2Qrs8fijzOyDyKj09FQ+9a0ZPPb0InbyVFTI8SraLPC1Alzyo/5E8
Wry1PFumAD3aIUs7Icg2PV2/ND2FZZ88qtk9PQjPGDwQnqG8qitsPMbpjbzYH5q7
gRhGvLyJzLzCpIq8ikv6OxDYdTzjjFE9XRJnuw3viTsjLYO86jlkvBgPdLzwBJs6
nn4fPTJpyTuqDug8Y3WIu6VNyTybJ4e8nqaLPX4DqDtKtCQ9AG28uvwpD70Fy+Q7
OruDvf3eSDx2QgA8IyPkO3iZdjx97xi9rWNhutXEO71xcko9urqLvcEmuz2Sh4e9
u5BzPEDgoLseqVu7Ye+GPbvrfzvl4qA8cuqGO5fambtmMgM4gDnvu3ouhjwQ0C+7
6vMpvArabzzaaiY7c6LQO0oADD3gUWq8k8VmPXKfzzwZprw8q/VLu7Kj8rp2/pC8
MukCPHV9sjsm1h08YjxvuyJuezwSm+U8msshOqvEKT0wkh09prJrPUjfNz06e4Q9
uL2PPOvcbzze+ye8aptQPEU/4DoN0zw6c/YGOyP9GrwW1cC8OhOYvK5GlDvQS4c8
64sGPSnyibxb7ZY80gB9PKULCjxwHWm8XoSUvAgi+jwSfpq8Y29vPBq6CT0cKoM8
yKURvDwDBTz2HmY8g3uvOx4sqDxGKhI9bWwhvDN8nDzo/WW7jV5/PKY2MLut4oo8
17oMvY0Y0TzS3aW8GHFnO75jPLxzuac8erI7vA59rLwmc2A6QL44vQjOVTuePeg7
YhoVPf1qi7yjzpU89i+evEbXyTyD2648C8fTuzZlebwowJu7uUAEvSbK4rq+oQO9
cIcxvW6kCL2mYRa869whPYFgoDvqToo8heCruyA7ibrw4se8Mb4WPDp+tLq67P+7
kqinO3m9qbzyuZw8U2VgvF+jvTxAr9K7fq7Huypr/bs5+sg7GElNPC6jlbxNZr86
LRRzvJAs1bzzg2u65hcrvXN+KDymDrw8zlxYvCtL3zrdTMo7zWLEurWA2LwgdJg8
+GEOvHZKizyiN4o7mDh5PF01xLsdnDu9ivmMPGZ8g70ObiA8yIJJPQXb8TwcEQQ9
EoM6vKrGYbtyVE489JQuO4g/lLzo2lm80JcjPF4JGjwojPQ8O2bZvCO9h7xCwRi9
kQ1DvWLjwzsooAK94IyMvMrXEDsWtJc7ANf5vEMusLvFL8u7Skq7O9uSszwd7548
DbRcPItArLtNRY47AAC2NeFhIDxdByM833dIPAmPkDyApO27enlIPNCMs7tYTwC5
VruIOtVaczxjAVK9ZjpTPC6bsjyaj3m8v+sRPfgTMb0rmUg9DrTAvO0e6DwKlOg8
2I0vvK4CqzyGSic7WLYBvYB4UDsaLOm7LQocPON6tjwOqBW8USVBPH0/1byIVYy7
Z3uFurOjqDuijo68OJ/TO35pubzNcD48djvaO2IljjzTdY+7Kqniu0pd5rx4Gaq6
FS9wvFgjxjy2AXe9Q23fPNBzvrwmVhY902XWu61lp7vYpGe8bbGTu/K/xrx7h7o8
0yBbPIW5R7z7xcQ83eojPO3NEjuRBZM8mkWQuw6crTzFKRW8wBGhO6MD4ryYGZ+8
dsISvYw+BbxfOTu9zSyEORBYIb0VkKu8d9IBvS3x4zs1Ouu8liqUPNPNVL0qgE28
QPC2vGqeU7x3Zay7aaG7PHE3JDzUD7a62FmpO1j2Qjyjk3k8irgKPE3lITxF7/A7
tJoqPPY9oTuorES9zpPwu/CcoLwYFc68mjsMu2BN17wmnoW8E2XJvJcxSLwmAaM6
+mLwPLMphrnmqkY8fZ/LOqaoljyaScS3UvI/PTDiUjt7MQe8ctnLu4Mj2butX+c8
howIu61tPT1RzhG926mFPf1uob0WadC8BEubvatbSL3kfRG9c5MgO93vPT26lt+7
lm2yvFYyA72Cc0a8YC3XuQqGlDxuX7O8IKEkOrqL77vlTlI8G9TMvK/UIzwCrtG8
JoYsvB7p6rteMHy8XsijPK7pjTxDWHO8VZeQu3U4fLzCSGI8alY7uxqutDzwuJw8
rYaFPPBiMjwAQAQ2YLWLO8YOsrwbaS28ysCYO6bFILwiR/88olJYPFWYhzzFv6c7
qPW3u0sLoDyLb6K8E7FSu9jOFr2oBPO74CgqvbK1hbzsgMA74/Z4uwsxFT0K7oe8
3zAdO5LAKT2a3vY4CHspPd6kpzxOScc8wP3OPFVTEjsqt2w9LeKrPLv2XzzDAhw9
O6YmvCbTdrquLzm8s9jPORNuoDsqiK47htIJO3tlHDwI2p+8RaMmPDrpf7t6Y4y7
So+gPB2wDjs6BRs8xu6QOhGUuLv2lAM8fq+5uwqjqTpmX4c8D2DIOyDVIzuNYfs8
FCdCvbSCkz3+CC69WpBDPaXj6jyYmUQ945UjPO38Ez01hLm76Ev2PNRMHbypoqE8
SP+LvCnTP7ywZYE8tSyXvHMz27yw11W81nHqvGcJjzxJCja8tpkAPfU3H7wNjEa7
o9GsuottC7wWqSg8KET/O5YY/7wf2aI8hlDduQNYrbyr5to8dfgPvX53uTzCMNo7
zruxPBPbI7lYOr48ajbvOq4vMzwvxhm9DcsLvIxrnbyQXOu8NXuKPF2GvDoqyU28
Ijiuu8FmtjzOmyg91XD0O02ElzzLz1S8RaWGvPc1lLwyhOK7vPa4vNDvCjyqyB47
c13euo3vk7vtGjO66l/PO33MbruWIZO7DNilvHmXkLx28YG8w5YYvSrBIbzb8Oi7
wnoavL6rdTxqy4m8l/NIPBhO9bzQmWs8yyXpu1q6lbtewvO7CgCSu3XKmjwmbKS8
YsFcPQPNzrs4EQ49I0SsPGsC4bxYmvS7ANnzvGStpTuNsVE8zOUKPT641DxvzAE9
R0smPBe7ujwB8jS8rYn3u1LHA7xu1pU8kztNPO3KBjrt8fw7TqoivdKFczsNWr28
mp3vu7qNgbxSl9G8ldoHvQogaLxAR3O8BgXnvKpkxzzNeQs7RpmpOk6mjLscCEk8
NmxUPPWdkjwufCg8XyCnPNa5OLwM9Z4752+yvCjKwDtaXbQ7M8w5vHQBJDzQU2q8
ljSquqtj0rtQnnc8mvPNPIsJOLvT1zU7v+82vDhI+zzq/za8TmBePRmllTsCuqc8
Fo8PvK0aaTzOg4C805bLu4C5gLxJHx+8fQ1Du+a0cLqjxta8QC4UPIvy1rsDsI66
m7+Huwvlb7xzI1K6ABDFuXYPe7zb2E49T+2/PACweDzaTJM8EKWJOvjNVrwAbPO4
fVLFvCPA9DtWvOg7gKL8OkUEIztbCFq8jV4MvAnMnrxT/Ry8+0DXug0WzbiYUoA7
o5JUuwY1fztaJLi728mRPLpp/rw4H6U8AxTuvHPmyTqbNau85iS9OhqbcDqx9LK8
qvC2PPO1SLzstEC8w45hvN0xkjqujou8AsuHO3seh7yoI5I73lBWvFO0cLv6P0M7
2o2rvOHsRTwwFfS76AX+uw1hYjyGw4u7cdQQvFAYg7yzxsk7rCgYvW74ojxEk6w8
vn/NPGqn0zxuUia8+sAoPSBaarzW+mQ8aCCGuznxqrz1Jyy7ytrxOlbAoDvgnVI7
uArAPN3RprzNkeM7+IU4vDXx4rxS8qO8EvHaPBAfBL0gfv08unMGvGMdXrzTcF68
UDlyvO4jDby6XY28+q2RvM5lOTz7mBi9zTwrPBgd47vgt+Y6LpIgPCVSPjyezni8
+PUjvO/uobzOfpk7OmvOPJptZDwNvmk75TwlvDO+l7t+BzQ8loGVO3MfNrwILaY7
7RpZuz77FDyWPsm7zeGrOtzkr7ooGFi8xqRTPF6cKrySOjQ7kqJtu5CiBLwDZ768
kvvEPGP3E73WvdQ8LQm0u7DHYjwgVeQ6hsz5O5PGGrvdNZe792q/u7pYtbtTmYm5
PE4OvcqP4jqpN488/t+ru36iIDuaUqS6RY9zvPiOLryucRq85F4nu7hBe7urn448
RqJRvFDmLTzQ1vO5GmBBPBbbbbziw508QECRvEsfoTw7CJ27OuQKvBSUxTwTYRI7
qNSyPKSCGT04H448SlCNvJAdnDzY9dW80wVovFY8rLwGKRm7m0bbOwJnvjt+eFo8
pZkzPEWi8zuTSI07IFXXOrMmGbuYXkS8wRkPvLoV4rwotpY7/8VGvCSaijySnNg7
CHVYPe2wzDzaqa48MgCTPNBR9TseCXo8oobIOroykzzNhEO8bsquusEICzw4bPg7
dqL8PJKLAj22dIu71GuqO3Uvv7siyoO8cNfjuorat7zKurO7TpRpvC0LNjsCvpe8
7m2fu9qzRjpDZ7C8BcJqPbJzU7zAOGk8pE+gPIbYzbwe9bw8RmzVuzhhD7z+cy48
WNXauwYkhzyC0ka8Y+sCPZ0027q5EkC87vWBOyeNhbxj5Vg8mM0zPGqBxTumAvc8
q6hUvK1TyzsubIM8h8EgvJr/rTv2DpO8IBh1PGD8VL2gInQ7Dpj/vIrlCb3V4Pm7
ZvGjvGh+rzvCT7C8E4crPH48Bb2jOio8CAauvESPoDwmvCE8vcWdPIOJXjw6pRw9
4i4avZg/0TzNT7y62HGuO4Kax7tTv6G6tUC2u1vRkjvTVjy7ko9NPD0kDb3yPcC7
PoIuvWFjCLzwUwS9+lFHvIbhULytyFO8fFZBPBo6Bjsm4b+54NmYvD21c7zKEKM8
66DOvC4sdjzgiEm6KAp3PD7vsjtWmdQ8Uh3iuxmwMDxOIVQ8koqyu3MxTjzH50u8
2tFXPKZp2TxuPqy8JjbVPAaUTbw1aRk9jms6vEYhLTwaDgU7av1EPPappLvW6qU8
xFonvft1drvDc4q8AZOIvD++R7ybLqa8I5/0u6KXG7waq2W6+po3PNBv77syVnG8
rTIhO1U7Yzzgzrk82sN1uxK6kjy0iCc8BKU+PHXgAbxQJ1u89gVfvPA7fbs2R3O6
iqiOO4AZxjmbaJw8unjvvIKjizyWa7a82lu2u3UUa7smr6U6QzFxPIm8gjtocno8
Thn8u819qbgdUu28PoRIvHUzC73Gxaq7iwLcuzqEiDuQW5i8tsXrO4a4aTyw9u08
+rSrPK6hvTxDddW7bicXPNNSXDoNoto7U6v/PO1d1Tvq+xI9kuFzvPrH7DvpxKe6
EqsbvJ1kwztttIq7uCCZO7ZjubyKhgc8Iqu2vHTbPzxy8rS8hlzOvBP8f7zP4AK9
s9/bucXZ4TulFfa8M+nWOyO5Try5tEi8033JO8bPDbyiTSK8g6kEvM4zs7zQvyq7
MAGlu9NGkLsmQ/S79mqgvHo/i7xyewC9NC0CvdKIn7tOtLu61gjKO+ZRW7sbkks8
xvPDO9ZBAbw0FC28vuSqO3VrNbvrY/y8bVX+uy138LwT/DC8TVwqvXDdBT1OX0m9
8BiRO+52grzKkIe7rSjtui1jh7ojtJY7tEG2vOxAAzzIaGi89fZOvPoR07sbF6g6
+72xO1Vrw7rKdKs7oeWDvC0JVby+6xO8NlXnvKp0Vzsb7oy8cHHoPLO7wbu98rE7
XH88vM6kUbsODZC8GiP6Or24I7xUz6G7PVx5vIoYEbymkve5uHxCu5dkQjyGEjC8
QdUyPeABRzuDUf48ntcBPMozDDoei827/B6WvOJlwbsNzYo66peJvI2x+DtvMTu8
zpcyvNvZvTuwZgy8kJChvFGUFjtrWwy9uv1RPCQZnry/rSM8ed6uuxJFpDznRDA8
XTkBPWcWHjx2ccQ7zTsNPGqQeLxgUqY8klRpvFgUsTwIGMQ7nRVRPZHtCz2uv1I9
X+gOPdySqzyjfYy7nb9rO5OvcDwruv48KIBQPD1+Y7r9Iww7s1WsOwJoKTzNIhu8
lCYEPJPB+Ltz9b67sxuRuOn3oDvJm7Y8HXKdvCsZ3zwsphS8wpBFPM0IHLyL1RW8
2UGlOyM+kzs9Hzm8j/JDPI3Jnrx2rai7kGANOzI0Hrvl2Tg8xpQbvD/lGLzq3Ws7
YW0OveGmGjw8AK68Mj8RPKqQMjz37J26sIZkPHu/pjuA+7E77rtluzr9rLzST4c7
afqNvBCCULtlQlK8Lco/u0PWXruYqMk7aDqXvPNIJbs6j2k8c5gAuzkYQzwWiQQ7
i55fuo/hnDoTM0Y6YA0kvIZTg7qHmQ+7Ng4OvI46Kbwg+uw76n+wOhYmRTwSjrI7
ZrabudieFbzu6Vg8hGiHvEAMizsOeau8wJKBu9qNWzzFdtO702fhO613ZbxO0h08
mn56u71CAz3ASvs5d1KdPHqj+TpM5ja82COgO65Dory4hIy7/rbEPNrGIbxOfMU7
yNk/PLgYibwg0WU8cOH8O3MSjbpVpe08PVr6u2IC37rGx4K8GpD4urhCvrt+oLE7
FrcYPGq0wDx2vuk78yrwPPLzZLtPq5M8Pnl6PJBAwDzWBB88ljL3PHWfm7zzvyc7
VnuBO2ZOkbn2nJE8zXLKOwBsNjkzj4I85n0Ium1MsDwj8Va7XqDoPF5k0ro1/2U8
tgU3PFICETxDUYM8qDN4PJ3a+DtqXma7pYNRvF3lVLsAvRe98MXMO+/5D70jKM47
i0RPvN81JLxWSuo7+urKu7IsETsnrB48FgX/u0YXUzzrpTa8suxrPCX1UDz15kE8
RhYgPIi3x7x79T25j+wwvH7pDTzU2KS844luPB0LXLw9mQU82AY9uzEfGryWJoi7
Cq1QPCSkizxLw2k8vhK5PE+Wqzzwwlg8Fm33PGVJsTsufco87a96vM3P3DuSBqa8
KmITvM7sxryrPtG8bsmzvMt+MbuOl0q85ozAOT3PkzvFJKW7lWpkPDtnMLzhAhE8
JlgJvSsNmzwwTO07rbvQPPyCJTyueO87xTE4PAzlRbxy64w7BlOevCNlSrz6So07
Ga5DvFb5rzv/LcW7r+YbPKzvDTzWRM08Wy38vIhynzxYrsA7iNIWPIfSijxo4ig8
zdg+ufaQZjzihI48fviuO8rWTTr6s8K7hbu8u31koLwCDV88W1cNu449GzzGStU6
2t8gPBXEpbq7lX07HRGuuyorA7uKqcY6G/ayOyIlZrvi8KE8VYMRvOJvKjxCCQ+7
nQkmuzqlLbxqpZo8q/4mPM7x3DwYeQa9Th12PCWjpLyz2vA4AlnMuhqh9DmS1SG7
YHHtuss8ALw2alO7Az26O0bLYLtl70G8IJaVuhj3RbygmQm7kM8UPOAuhbtmK+i5
4MCXPEqkszuQAMw79i1iOyKpQDyAcGm7aoTJPKOY6zo4Z+g7DvqhPDCS8zu0Ho08
Zm9Ru+rKcLzq/6k8k/uhufLsWjsxWTO8Ll19vIpUd7tg/2e8MzsTuyY/HTwWdi+9
mKVyPEWzO73VHxY7vtYgvOBo9Du2L6Y6oycfvgAAAACwBXW/9KrIvnvgSMBFm4U/
okPJP0iOdj8Ibx1A2nuNP2Lu5j0SZaw/FhYVvhBsZD92NwK/NKGbPn3gCr8+m48+
LUcbvz75tz4HgBm/pAacvo7Aob6kMjW/6g3EPk0DdL9mmyu+TmlyvgtoBj74aao+
G7vRPrAi676K68w+7bdSv6DnHr6C5yK+b16WvpOQDb+wu0y7TNKLPj2SlT0IG0k/
MykBOwVIxD5yfuk9Y290vM5EGT9Gd9M9GrY3Py1ln74Q9hO9ONn5PeONo749jZS+
5j51vaymDr8Lf3Q+3r5kvuJ5+Lzj9uo9tpCJPsLz3z41CSM+nuLsPtrjyLwN4p09
2EKwPjOTGj2dW1c+pcyjPuwcM7/66EG9sJoJv32wcz3WR52+PkY9Pey7EL3KCrS7
0jukvkKhEj6WlW89bWSovYNF2T6zgQq8yGtaPv2w4z7S67G+dgRoviq1Mb9NfWK9
YDsfPcPLmD8hoZA/tb2QPuZUKr89+8A9Dq4GP4bKGT+FpqE/Pr1tPzrKcj8zpBQ/
nZWNP2Nr7L7zevO99PAJv5og6r/eewg/PbLnvo1nXT/GzkE/IcTBvv8lpr8Cnom/
hXf/vsvkGT+DEzg9a8XvPp2EKr7iE3s+YJD+vsVSXz5/SxS/7jj6PQDw774ICYQ9
fWz8vto617vYjDS/tWinvmo8g78Woqy9spOev17NB79Z84K/FkHpvt9xo79D3Ai/
R+6Hv5OhPz7C38W/boQQvlh3IcDrS1NArPWOwTtkhEDYOHjCXX/gwTR+AsIwWRHB
afKWwbJXQkLVr6TBtg/dQQJP/cDKdcs+6yuLwKNKYj/LNwrAF2ArQOq8QcCd02tA
XVw7wCKnAEDWUlO/OZkzQDK9Y0BtPQVAd6Y5P44Lz72TZFS+eTYuP758Ez8jgpO9
CjU0PjOUhrwYRFE/c6JMvstPsj6deOW/A4QjPxp46T7LHg4/A+VGv3t7xT6CL9W+
PrbOPUljmr6QfTi+Wyiwvu2S+rvAkKm7KzLoPpUVlz0IDCI934WxPrVkF7/KcQA+
tRx8vwePpj44MGa/Gh/nPnKmy74ab50+jWLovRskgj46m3q+1TuNvWDlXb1zhl2+
ptsyPgZA8Tz+zTY9EBXaPZZhNL0JUAE+QlTUvfP+4L2VJFq9MKWCvqopJb2iU5g+
5nanvlbGgb4+sqW+tIoIvI3Khr4HwRc+9aRevkBLAD5gdTO9zlsZPoLDsr1eq3a9
zenpPWa82rnDBgq+Y2pavRrNbb722m08ADZ/vVJh5rwKpRe+9cZvvWi73L12UfE9
iO95PbFfgz0TOCM+vRAcPZ7htD2OoS0+1Q8dPgewLj3GzjM9+oNBvuViBz2TLYi9
o8yVPXPT6z0+1sQ82iQ5PTc9JD1zhK29tcmSvGDvzDyCF0a+xsVDPXJpUr7AMN67
cJ4KvK2CujznSbS88+R6PVrmJr4S42s9hX3zvd3qxz1W1Ei9MATYPPvQOb42n7+8
lM+WvserCD4IrRG+PbYCPi04qr3l6t29IAkYPrTlG76GwzM++0B9vp+nAL8SsLm9
47y/vhrzUDzaVmO+lq5nvbpmkr5eQ9Q/rddqQF3Z2EC7GJFAVyakQEUO08AA8yE/
dqFWwL0Yi8Cg1MY/G86YwItgUT/WhxNAkddIvy+lAMBpCMK/kO3fvyL4kr9/+p/A
H1Ydvy1lHsDDt1a96Ka8vudTDMAKiAG/QpGgvXU607+TjH0/ujvuPwMPXEAFn3c/
5roFQKWc5r4iK4I/4syevyBGJD4qPVI/uh6CPPPOeTy4O6Y+6MlpvsDNGb4yFw2/
PoJ0PoEJoj35mJ0+HU1qPnrc1D1+wAw92nPdvc0TK7voQGY+zU5KPjO4YTwwERy9
Qv2QPBVUcLyONB898Fh+vZxjNb1PwsO9O4mNPX4yBj0ThX684x/PPO7bxzzWLcc8
UiWqvabhOb7js8u9ON1evvO0/juKFfw8/kqfPfbEpz19SVw+umQ0PgstiT036jI+
E+5MPQ95BD1aaRc+eL3hPL4vZj1K7oa9K3d9Phrwkb7S2xk+ryc7vj61/z0wSFO9
dxApPtBcrTs87aM+xe4YvcJPuT46hr27MkK7PvL1N73d72M+bMM3PdCWnD5OpbK+
RUscvo2r7L0xZJi/6pn2PQtOvr6G9+U9gMttvgu5mD6Lw/G+di2sPjNLgr4+npK8
TYFuPbY4FDxeljA93pc7PnasgL6z3Oo9kIE8vjacPb2Ac7E8tXu+vPf+Gr5AvZg+
nX8fvgf7AD5T86q9vflVPPMvgr2AMtA9nkuYvDrZWr22lv69TGM1vsoFC72ZljK9
QPeqOkoPUz1Timo9/rQsPcDXxrwFqKg8Yt0gvTrGjrsybki9dZm4vLa4jL12fL+7
daUovtfXor3TH2a+oJ8lvpb+OTyajpm9mkzmPZOErj0HE6g8B+kQPvZCc70+48E9
RsUyvixluj1Yr6K9LiFWPTPnhbomj0q6GYFAPKeSOL0OWKC9KFiEvCYUYDwsaIw8
ZlFFO4cvjrwmHVQ8IMFsvGWZJT2bd/+8ECCavKwPuTxw71E7WEAZvPK9mT3Autu6
Wy6kvDqX8jxPfKe9eKTPPNLjm717Ai69YGT3PGpCvb2J0Cc9DiGevQr/gb0COqW8
dzkKve1Gfjy2uDi7s9khu/svVb0QOXs9+O3TPBUfzzuG68Y7ngkdvNlrD7sWXlw8
+z8/uwpD7TyW8eq8dR2BPfvJAL1uVr89SjcUvXDwCD21EiA8Ddjqur0KQT0SA8U8
ThORvQMEoz2CSVe9oBplPTVKuTz4sPY8BJQTvr1grbz3qoa9bsgdvCCcOjtl5gS8
+ZACPXLAn7xrfZ89kAHiux5P1T2e3kO8KLO9PFkOnr1udTY9loAcvaVkaT1kajE8
0qVxPD4FXL1A4fi7o0DJvbMNHbsMn8O9Th6iPa54Er1lKow9DUYsPT1COT1W4DO9
v/IBPuoR/L2pS8Y9ZOUVvtBekj04dmW9Y2oEPk4Gjj3WTio+Uj2Fvd5rKD2Y2rW9
/Qd7vTOmt7wuQzi95ju4un6RvryApqo8YCK6PNusHLzfUjs8jqGfPOLXNbzg26E7
5D8IvRo6sbsCM+E70qm+OyBlhDwQVGg9Rvgwvb3fO7yaDQc95Qi4vEZWELs9BIq8
JQmjvP3bD72gzVC99UcYvSqtb73m8iW9gzBlvLoqLry7nh69puEtuRdUib0qAS49
dl0OvVo1lT3t5bK7o3hdPQHutjzgAxI9cHjPvHpJHj2D8gG8yKyCPJ7doD0G+Gi7
04DqvB6f8L3IVgQ8lsGfva0Flz0ozYc91h2dPNOl8roz7Na7bQx7u9hTsjzqEZ88
g/zUvIvfxTw+Blk9a8mRPU0quT2Ke9U9PZjkPH51VbySVsI8O9QgvcgVDr1dI868
fZB7vZZ8/Lzz9zg8tjoUvckzkryEXiW9nQfvvM6ET7zKox07I6QbvGptID1zTZI8
ynsBPQ1tOTuL8wg8fZRkvE0btjxGUlO9dpc1PBvFLr3H8gK9y5LZvFcLibvKcy29
xMiXPLvfP704DAM93DbAvFalaT24sgm9vR3VPfUZZ7xaSbE7FiSkvF5fDrxD99M8
UZmou2o6pTyCwR89Oie/O9Uoujyaid676NdgPMDpdjxKOy085j6JvOCY2LxwcQG9
Qu3BvLXKu7smPRK9VjhXvPbD9bvNdSU6c7PoPJFoQLy9sIS8UxeAu2f9Kb1K9F49
U2eCvJrR9zrqxjU9xhbEPbwPAz5biMM8RYTDPYWw3bzqFpI98ttPvOOu7jxKvOo7
XQiRvMN8ET0w7gA8+oH0OllgML39h4k8lnsAPG4gR7zivAM8bsxKPcJ/C7zakYW7
ojYnPW2Xkr2GtUQ9F+U3vetRVTzKPgi9KmW7vPhdiLyqGYy66NmlPCP9oj1nqEm9
nk12PVkijL0y+HQ9Bu2svGi+kDxilCq909eHu2ZUkbwuBaC85U0APFYVoTt18H09
mnnTPBb4UT3eIgE8WrYOuwNoETvom8u8TjEGO5feqDzuwUw8NpTqPNBaj7z9nvm8
UCThO00l67wDqwI7KzILPPDwG70Aegk9svEIvLB9VzzSrt08Cvu/O4ZlJjw2C+a7
pmngu4gqe7tKP907Gl5+vHI9FL2W89C8wgdqPACPCrx5XJQ7/edUvAL6D72uaFa8
zlPJvH/jBr3SpsK7RkjDvHGPnLwa3ta7zYzfOQhaXbzFkqs8xrt9O1r+sLyqHHu8
EEY6Oos4AL1z3vE70nrXO0NDy7w5CI28zxoOvBGACLw9EX68BBoPvVgDnryW5QW9
pvXuvMWe8zx6jVg8tesFvTYwmjxl4Iu85QnVPK6Hjzxzs2c8T1UJvN3uADv+6YM7
WGMmvSqC3TwguCu7lmuivBOIozpEZg29Fk4Aveysg7y09yy8+mpcu39OBLxgzky8
O/aTO/JnVDv0mwC8sUpIPKGSF73W6uY80w01O0LKhDwTmC884IwSvCcOhbyA0fi7
zRVQvZryJrzobx+9dYvuvJspzjxp88m7rl8yvL6fibxN2v+8mK6EvdZUJT06xIS9
xdNjPYtEG7wc+Z28z6bLPOy1PrwlfKm8thX+OjygtryAJuU86kMZvQPXCLvGrT+9
/X29uyZiUbzdpdA82m8LO8AY3zxioVu8gyHuPM3bZL1SWdE7MqjkvMOGajzaMuc8
vRTAPCUJJjtd7hO8W5I6OyacPDvK//c7RlqWPLu8GLyNEga9Ft3kvHMTlrreHBG9
zU3nOVebJb3NwCI5zjTpvC5zqTtdaum7CcxCPJv6wzzOK7w8yn3eO1sLlzzdjOg7
8FvePFi2EjyhnBc9xc6dvIF3kDxTBXI7hnVJPO/oP7tWmmk8g3WFvFBW7Dwae/Q5
FdIIPALldjuqoQa7w9xsPEM2+burI1M8rVXNPOJW8DwZo6I8rQDCO9wzk7xX8L68
bZdZvYBmkrlKoE+8dugvuwFGmDz9aGy8+gkQPbC3Sz3whF48BCwcPd47nLuWyug7
Fv5zvDHRNTzexzG8R2GtPJ5wEzzeKII8C7mAvKHzoDzmhQK9TqQ4vKIBRzwl8Ju8
M06VOdUoMLxOTIK8I1pXPA0cvLwxvA49Ygu8vJSVGjwSqsQ845CjOzo1F7wCca28
D2ybvKBr8TsMKou8iC6ivEZUoLq4Hf47SRa0vEUWuDtjC/68Myr4OU0o3DtzA5i5
0ElePBdtRDwQ74Y9JZgJPTNV3jy6muq7st1HO3IOebwQa9a8Hg3JvGC99bxJiiC8
Gm75vK2zyztLHv+7ZoZ9uPJtnzyGWwo8PjmvPCOJIDwSm3i8BWtJPLYc/LxO8oY8
LhEYPFejkjyobwy9kHoPPHlQjL0OUJo7AzTsu2iYFLzj7s28tdrxvIYMXrqygyO9
+UCyPFk0Aj0Ak605xjQQPTrAjzxS0oU828QAvOW5l7yOi3272xjSvLIgpLxuAAm9
pqkGvaVNM7zoa947Wg8IPArh17y6hLC7ngOVvVGXlrsClBQ7fj0UPR6WTz0QaRU9
MCnAPLrqvTz6ANK8KvvBO4PV1jxOFJa8zwVGPGygrTwG+eC8ugyrugKtG7w+ejm8
uCSkPLlpFbu26eI85or2ub8lorqpl7I89hSMPNVMbDzgpyQ8rfsLuirUEDvS8E+8
NjqGPJhCGb1nWyU9Hn4ZvfB0X7ua4Ey8GXMMvUagsTyOIUc7BppXO/olWbrix6w7
7fZgPKpsmLx7faE8huO2Opr4obyzwkm7jduxulBv3LyGX+Y7wnMhvXXywzx6nDc7
VebmO8DpNzutshO8AD3fN4iHdbz3mye8VdlivaSSG70pWAq9zuIYvDihgjyT39g7
44DDPNlbnDyORVW8mjoGu7DXKrzwi+O8SuE9vHORKLvWtYe86EECvQj5LLs24yS9
zUYBuvMl0LrSDZ87RRnVO+YwcDuwLPu7EOQEPGLikbyeCVE7uh4AvKvm0zsTH5M7
0xcCPFmOhDxQn887NWCAu9NYNLqixbs74Q6XPJ24cDxq7ic8uveTOqIpqTzTu1c8
cILWOoWaRjykJi086jZbO2aGjjyYEbs8UOuquwlnzDy9AEC9AACIOa3/WLxyGj48
8t6HPPb5hLw7DEU8AsGBvKgz6rzmyS48XzukvOYDV7qRgI46qqjQPIBHcTsWcvQ8
1eahvO7P2LsmqeK8YrANvMKVTrwVW3s83vOlPEDSmDvKEG49KFkevBkgujs+Cce6
B1G+u7J7U7yaf4O5E1NwPEtMgbsK4T07m/jxvOuSLzyCmn68dPjHvDBJC7pmLPs3
wP6WvGOWzjydH+m78AkZPaRjAz2S56E8J8UBPMeVurw1++Y7gmMOvBJivDxykPo8
JrraPHDgwzwnCCo79pZ4PHY3jbx6p3o8zeDKt/VdkTwXkKA8msUEvMp8HbwayAQ6
BmSWvEbX/TuqqBI8GwXMvPbHDD2vcIu8H5mYPPQmnDtGmwy8GED6PFr/KzvzUak6
fGWYu2JBgzu6vYI5OMQmPD0IJjzYZZ88s1XUua6hSjyKLAS8Za63OxrRRLlG/co7
6/JcvDgCk7xqy4W8AyCQvL1zvbvAJrS8xmnROgcVDr0wYuu7PR4qvDbIK7wzUK47
c+8zujR9gDvLh5W8GkTgOgBERjxrVDY8t/CNPLM5Fzq4KHA8i3EiPM04GTwNlJE8
TjxcPL0QTTu9RZw8OKa/O4rKBrwWbgw8yxyMu70BPLuS2QU9igpVvIOIYzwwwiM8
c9Dju2q1brtcJhW6Uyu/OzaxXTuNWJ888vsxvbCG1jxg2s+6T0mxPIYhWjsVfmE8
YuUWvEc4RbyT+sa7ZjoDulY2/7xmJL47uZAOO9ZC7LvamkU8JjkXO9CCQryuT3+6
UYADvXYntLy9H1K9ID1VvE7TLbzXRYO8mMe7vKYDEzySSyG97m7KPCTrEL1TJCA8
PzS9vHq3abuW2868jevXPDORrru9OQU8htWlOmVrvLsW0ZI64pqYvOOXBruDBS68
KvwvOyQtrjsxSpe7oxMyvE4P1LvVrOI79DCWvALKJDyDlwS7o0dEPNMf+DtjBFQ8
Q0+AOxPd2zwLGim8Ji1+PI29+rsAJDQ6MB5UOtZlQrz7XpY7k5nCvNKoCDyGpJC8
OsFku+CF/Dq1qxm9rgGpPPb8sLxC4Rs7aNVjO50+brxrTAG76ocHOxDEcbyFR5u8
qq+2u6OAG7176J68xj58vIt/f7wOEy88Wn/jOl6Ppzz2IBC91yWLuje7A71traG8
JOQBvDjRmztCoYa71ktAPLAe3Ds4OIm7fYqjOrMgGbyCHbK8ULsqun2uzbsq2N+7
w/YiO5h5CLwquRy7+OrwuwC0iTp2Bfm74N5tPFCnWbw9ap87fmKxu9Zu/LzWxe28
ivr8vEezIrxIoBG9umi1OuBM67tkI7o7Bkeeus2EurwSDpQ8rXqlO1FsrDwyWmQ7
2r5jPOIznLtNBJc50OKrOzXLADslq3i740/sOwlrobsSAE87fv3WvCO67zrDgYe8
9KyPO1caEzzwTJQ8l+eUO+Dq77o2Gdy7i695O64BVzx9xS889jGCvGnHF7z+68C8
OpdvvJIUvrwS/wa8TrvYuvM6MjrqWgS7RrQxujLqm7xq1228M11LvAUCQLyK4ZQ8
QHG9vANbtzuqotS787GIOS0nNzuLPYA881wOvBp8Cj1iaAe9TyEuPJZfbLzqExW9
bR7VO1U06bsqJAy8k+iVOS6SPLoLGwS8jn80OqM3XLzAhwG8GmMUu8uCj7tYw168
i0OfvJ2Zr7zqY6q8AHYvuZDi8rteyCs7MasivNYPyju3kbG8JCYQPMCxXrxyJ+e7
fiSgu/LTqTy1qfE8cyvnPBwDzLtGQro7A+ZOPKZqJbrSAKk8DfNBPFFfBD0pJsO7
hv81PAqYm7sidDm8U4LEO20fT7sCpIi8/sx/vJ3TYLtAyfi8TczyO27+PL3FCd07
laPQu0bRBTzA4ls86L/WOsP2tDzT4m87szD/u/YLdDwqFEw7D9ETu/oHhLztvhe8
GAMovK++Bb1ACFa61JsxO/R7s7w1dFE829slvOokFzzjZX26MwPdt3tgC7q4OO+6
qy4HOxD2zbpaKhe8dXkzPPMRMDkmLys6oMTmOsNK2bzZRwu84CDvu0DnHbqZWbe8
g0KavAWR+Lw9aF68E9LYvN6TvTyzbqW5ze+AvGaNnTygLv684JTSuzjrabzdoeq8
MgnevGJLLrwADK85xeRXvHrfnzyAAiE74KInO10C9TxXySc8JrHqPFW1HjwCk6G7
8j0qPFsxebwAbMQ48AHXvO4nhbu7eN27FqmPO6b7FzwbP+S70jq8PJ1TwbuahgA5
EbILPNZbX7sUK5a7YEbRurg8X7zLkiO8Mm/DvBBVSrwGlPq75j33O/O+U7xI6947
1gCIvJ3G7Lsn24O83WxnvNJYMztAu0g7lqDYPDpcgTsATnE761a1O/Y7kbxmQTe8
ADyLOJk5trsTpH+8xn5vO5aftbwDXXS7ACzxOwrD9Luo4iI8AH+5Ofgp17vlxRM8
akuKvOKFyDyujRq8nfgdPBJY4Loy3Iq7JehWPMNY4zzNBMk6YJkWPRqLXDyiw1M7
YF4tPB0RwLyTEJ270xdMO97fvzuG/Ws8bnO/PHcAJrz4Iwk8A4JgunhJcTyALlw8
SH5gO74LPLz6iee8MIt9vFV8r7xq6+c7opVHu9uy0TySJtG7OiFPujpWwLsWJ1Q8
/b38PFhX3jzyJyI9w7zWPO67yjzQHYs7oJzuOq51DDygXJi8eJJvPG50JrzCBQs8
fW7zOw3Io7nCK6k8CMG+upcrvTyVsvW7LAAKO7oly7s6W6w6fVuvO0bQ0zvqSkq7
hX1+PO0gs7zCclM7c4DjvIoi47xYhBU7Qzs1vEKpgLueVyA8bkvDO/Aerroa7rQ8
pqEkvJQ5hbw8FYC788YeO3+VCrxTAnG6nSBZvEb4ozwmpbK7D0c1PAakU7wGph+8
41RevCOAmrr39sa8CqsIPJR4mztqXTc8hswOPI0XUztd0mO7dSihO7NlZTyqeZI8
XuBfPDiP0DvO2hc83jPku2ipADy6iNY7YD/Uu4w1QTx9yW+7noS0PIYcGbtjBNw6
PbaOuyu79jvCP428jXLePHVxrryWNKE87uzpu8gwxTsy7xi8Mjwhu+hM+rxggV+7
ywcSvNxECDwZdcU7ENBJvGK+PDuCdZY7EkaMOjothDy6hoG6JjT2OnWDOTw60NO6
6MpRPPN9n7ruAuA6Ao+PvCC/SToG88+88OpqPKXvF7yVDy48i/jAOkhS2ztGqgU8
GpZxuLWACTwgdF486iGKu1q4Mzsin4w7s+IDvDNtPbzkGjG8UIWFvC1gszpW/+C7
toz7uibk/jmwXDG8enCXPM18FbrC9VM8nIE+vNbxjDsdNG28pjokPPdSGrwWPso7
sPXdO5PU6zv2hrU68QgUPF+LjLw2OMS70PeUO+uBq7wCe6G801hcvKMmnLywdVC8
2mJguhq5drwz0H48OMUkuuaQNzyOibw7M4WXvKlaRDwTXUi81sKZu6jrc7tNIaI7
LfuBuzP7Sbh2hW87MwGhOoJjbDuadrE7gH1WvFtkwTuOy8e7CKiRPC0uvLtVOro8
YAwAvBirPzzSdSg6szXxOtblfTxD+YA6LdD5OmXwHTu9mok6A2veO3tdiDwK/u+7
FmvZPCZfQbxqPH48E+NFuw7QgDxm7Ba6UoLiPFZboDyoEnE8G0PiO4GSD7vjRZS7
g24Nu3AE2bvzMAy88/lSuCJVWrxAldS5CxsUvE7ClDsBtcC7oPr/O7NhozoqV7I6
7wIGPM3z57vqwlu7QBeEunPT9rqVNm47xjrHul134DsgcNq7Zm0mvPW7mjz0moK7
YNLeuVVK5jvTH+67xgeUOiZ61bv6nR28fY7Ourx3QbyOMei7rlSgvOaGmLlaRhe8
/xwWPCu5Irv98G88Y259vGDhGbsCpjO8wrrEu+MWOLxywFq8anGAu2rSUDw9T408
9ke7PGYihTwlG9E7hhFSPBfHgrwFwiA8SpHYvE7xyzxAmUU4qzukPFMVkzxWTmg7
oCjwuznMk7wuFLi8G8IEvKiiBbzKGZW7DlBnvKmWGDsKkCC8U5xxupZpfjzTB+a7
q8olPAUTCbycmgW7BrpQvGPhcbw1VQW9vcwjvNFRo7wrfwq680YhvGvFh7rOSKK6
Ff3LOvWuvbpZisA74HgovHaWJLyj0kC7kDDdu6/wNLrYS606NmP7O/7407qgeV27
W/nrO0D3tzkGXzY6IqdwvOKZBLzu2im8LRy8O6gnvLvYbZI74Fg0vI7FFLz95v67
V9c4vKkQtbuCkKC7oOhJuy09tTvzhDK7ZgkEOQhCjjuTSs47IpguPPs+7Lsdlyu8
RMwGvAvG37v1cJW8vXWKvPXNAzwAew68I0I8uvWYlzsD2NI70NvoOzUsCzwqD7o7
pu8DueIHnTyYspw8uuWTPCqB4TttvQy8TYpgO2XYYbyiaMC7BTWwO24vcLsakt+6
uzXcO6k2vDuHuBw7AOSVPIIz7Tvtfow8FqAAPPpcTzwDbQk8UF+ZPD6rgjzjx887
bWJcO31z87ritnA77UpZO2A1ZztOfk48itmVOYXxvDt9bFw8npx+PB1uNzwRcqM8
ojE2PDCBUTw7A588Iz9yPC6/Ozxrb4a8kQ9Lu+P4T7yNdZy7Zm8cOnPenbqAw9c7
AE4ePBPBUbvtJ+65Xp2PuwpMTTtDdSm7203mO/N7mDmELaI7rvdXPGO2CDwvrzU8
EwnNumDMeLwbb8M7ZdjTu03fqrsuBg+7R2+DvGDRMrsU96q8yxueu4h57brq8em7
3gcTO9ANPjymjIw7BiV4PF0yQLxmSUe85Vn4uzXmwLw65CS829aNuZsbErwOdAe8
xuy8u7oA5ru6WDu7Y1v+u9pAs7siZiK7RlAEPC4zCzxXCxU8dCwAPN1sEDxPRx88
cz5fvDrzBrwarJU729MhvEURlTtgj4M8gBRbvCbV0LtI08G7vX5HvP0qZ7xmtw45
tb2QvCxfgLvOHoQ79t84vOsSqLti9s+75jsTvF21+bvytS684S2GO+IZmLwZ6yc8
uqFxOmrSIjwaUsE83aGuulkBrDyEmBy7fldyPHDiMDyiSKE70f4uO4mQhDwD7lI8
7NSVPBhGNztVkeQ7JpXlO31eGrsmqhE6yiphu9gu1DqX6Ry7mNBWu00tG7qO+8o7
rdZMugiOsTwKN4A7mROSPKC7eTsqExo8CYamO0FdmTszgTY8skTSOssINjzLTim7
7XYJOo1WhblhQby7OnLWO3rm0Ds2VAg6zXv+O+72nDxCyZw8+w22PPbiHLvuJHA8
rAWuusDu6TvON2e7pusMu5qrAjzISA+8Mw1ZOoDeTryCpV68GwoOPE762Llg8fc7
9aWkvA5TgTyKCHy8zBahu9JMgDuKM4y66uw1PP9CjjsSLQK70xGOu+7/6jsI3Bu7
6JDAPHDZVDzVmKM8/k/UO9rjcjszM2e7Y3EHPPU2Urx4PyM9EcggPPDMrTzRPag7
hgwPPBP3LjvN/ku43r7jOkdFg7t+9qs7+vURu24cLLvW6ZC7RvIrvKqacrzgghy8
Snhbu/BgErxCqcm6cqE2vMmnxLuex9e7qBcKvEBHpDwypMA70cu2O5hlWTxHgCg7
3wqsu/DurDoh/xQ7WqXku+20eTuKh4s7Jm+PuYrBP7yylwK812XGuoqETruGJPc7
f92tO92lQrwaBjY6jESXOxW+aDs49AI8+dQHOt5cvbnxLSI7jF2Tux0q3TlrVYC7
7fKHOY1rGjw4JT48rxCXOyY68jvpOT6820eRuiVUjrvEGrG7091/O24py7taNm+5
LmE6u05S37t9Zgy8TbgLu1qGtbw4ecS7qfoGvNoGcrtoDqk8duBZPFXlWjwJi708
+sJ2u2qSODvex3a73m3pu5LN0rtPsiU8sJETvPToIDwcByu80GcYu0gy0Lriebq7
acSWOv46gLsyEYI7ZjqcOp0UpjqZng88Doegu6phGrxCBLu8uxxPvEOdt7y2R1o8
YEYUvP0qdjz4zke8oDvJuqK0STuzX2e8WjJIO4AokzqLyAM7Kjo9uvX1FTwQ79e7
hlglPP64FbzDiwA84LNGu6rqxbsQCfO7gscdvI1KgrtAT968HXC6OV6YybtbWiE6
+1scuxpa77r6kBy8Tghfu0bcsLvV1fy7qHYJuuZUEDw2Sja8IKwbO6jiUDvyVDC8
SBlyPA31EjwmyIs7dgmJOuq8AzxQpQy8t1+BuyDW3LvOe8e70IOyO3NHl7yalDa8
sZOrvOLUS7zQGIi8Boc0vJr3NLtDd3y7OsupumBDXLzHOja8Zig+vJGmM7wTTBY8
bWHNu2tuDjxFsoi7xh/NuTJq3Tv+jg47ag6Bu2KikrsNClw6TRHtu0g+ZrtmOts4
EEmuutrCwjl8rZq7GAJVuzUekrrihz87+g0TPB4eUzx/AK87vsXsO5opgjkachE7
/sKAO/0o+7tgLdi7IztyvObjebpGeKS7Lsg5u6uOuTsgun28ZuHLO7rqFry4l5i7
iGKROvujM7xCTRQ80CQGuwdJOTzGwuq76Za3O1rEjbkiwAI7NqaBPC2lKzpKsCg8
Gm+5OaIxxzu7veU7jdGSOa2aJrtz+gQ6TbssvEtEkrsO+a879hDzO/5IjDxkSyc8
hjE5PJ3q97uCaZu8c9gru55fqLxV3KK72tlUu2raVbvuoye7FgH2uuSEtDsshBi8
cht4PD7OxLvhuoY7Lfr1uSx3k7uzXiG5BMcBuy59eLx+c/+7iGeAvEY8OLyglFO6
gos/vHpCIzzIAxi7CrxsvLDF2DvTM5u8y5dFPBd+t7to8JU7gzLwOwCIkre2VGM7
M7aXua6xNLytWTc83UlUux1sUTq825I7osXiu2IejzqZY647RLEuO80t6joTbnk7
TuoCvNN+bbpYzAE7GoLoO7tAULtdtLg7Wq6iu6Q1RDtfkh67xY0oOxk1GzxY23A8
cAh0PDE2CDxOVoK7kPH+ulrWBLyKogK7vGnLumBRmDsybC08QSGcO4JBEzw+4JU7
+eo6O9iNSzzgDka7yhhdPNBYD7wgFNs5zN8lvPIpu7yl94I7Q/B1vC1L0Tsyl+27
Jt8JvKNNcDtqnNq7zkVDu5o7GThm0Qe7KO63OzMKYjrNLGS7zQjpu40i97n1gzk8
elHKvE2HnDxdta28feyOOkaaWLyNXJ46GzGAvCouFLwgEYW8kBJuvDgGaDuSidW7
w4WkPI8MmbsqYas7SNaRu03pzzuALfu6YuNPuis/wrpwcWQ74t+Pukpg1brQxfo6
Fh9bOswkIzwm+dK5FV92OgrpDbnGeB67SlItvHuEjzrmz9m7S2lXvG3O5rvzkDy8
s/JovFZTsLxYowe8Wlfhu3CIYbwm6hG8paJuvI4CVrxHzoq8M84dvDNpNzo7Cf67
GoyAvAvhljoyMMC7SE/rOy7UtDsTq9A7O1a/uYoI8jtxV4K6pv30O9ZsUzzba1c8
DVl2ui0O2Dt+4wy8YF/WOzATibuLWam6FTdiO/5vAry7yQo8OmZbutbgObwmO3G6
FuEKO/EqLrziXyE8xcfQu5p8GzjV67I74FrROWb6CzdZuJi8LjVdvHowBLxRyQm8
+8l3PwAAAABmTGm/EsdCwMoc9L9N5tdAzKOnP9w8Q0AYrARAYzBmv/y4Fz96Z66/
NsKXPwY0fj+AXHi+8wd7vyBnlr+TB9y/iSLKvy1uYr93wbu/yEV3v5DA9D1Gkxm/
7cHtvWWTFj+QhsC+SKv6vnORr72CYGk+Hjg8vvI2pj8Titc+Cx1wP5AKrr6Q7vQ+
HgYIwOgDfT8deiTA48DPvntKgMCzFqK+0FtBwCHKSsAcii5AGC1mwKX6x0Bj+lJA
KKofQQzUK0AmYbhBYvUEwYsZU0F6gqVBSpCFQLuNS0HrkvjAYO9wwbYgTcBq85TB
owSdwHIPf8HubSfAlsznvjYKjMDAMo1ACurdwLrM7EA2/7nAyJKdQJUqeD+CNNo/
sqIRQCbBIUBJAjXA8nByv9NHY7/NvAg/QzOtP8ShEj+js0XAXAeBP96xacCeMYVA
Jii9wJWL3UBSMpjAxHmgQKbsSr7nXw5ArVbwvray/T+Wrfw//iM/QAZBkz+bXIW/
CoFtv+UxpT/re4q/xqYsP2ibNkCJzZu+qH5zQL9yiT/6gZy/piBlQImdAT83yi1A
YD0ZP+gCpL8DpWI/Ymifvzo32D3uTpA/YQ6DP3YuI0DnLKE/osTSvpIycL9VlpG/
Jvl+vejEkr/DTu0/Ba/uvz3rbkC4rsi+fVD5QN35G0AQvvtA0M+PQQZfCsFYE5BB
pZliwSIE6kAKDtzAWj+FP+tQjcAKIOs/c3h3wMbFFEAF61XAafRDQHrykMAYtRtA
qofdwPM8UkCz7XPANRSlPvNHBsB+48y/AtadP06qBMBVSP8/hXggQMJW2L9uAsU/
Y4z6v+1s57yliHC/1PmNP/pPxL096GG/XNIewDMiwr7XU6y/qnFjQMIvi0CTnH1A
LaonQJZ07T8YFstA0PQzvxiinkBawndA2lcewUDhI0EuGxPBHZQJQFvD7sAg96W/
wHIvwAYDSr3rh7a/E93IP2riKMDtz9a+9qwOwOi8fL/BHCvAcksHP7Ppz8B5dYi/
/+8hwXsJLsDliJvAGnO5wNOtHj9D7DHAYvduQKR9s8CjNJJA1oZZwFsmukD9+W2/
/kI6QLrsrL0YHg5AlnXgP7aqjUBbTvW/LyiiPxvnUsCazCu/+MhtvyML3r9xmMg+
AF9AwFoFtT+matS/WqLcP/03Hj+S1x4+K66QvwhXCEBWXqc/DZQFQG5zuD9m6iU7
Jk5gPy0kjr95kzO/Gg6nv88Uib9Cvq2+zu9Gv/ZMxT9DPmC/IqkiQJrIW8CtWyJA
puZjvF0cd7+Gu30/Fxw7PwTFvD8ieZ2/mFpqv055l7+Gwy0/08O9vZoZqjkayha+
PvLwPpr86z30ucg/VYynPlpBCkCeVaA/WAO5vrtKlT9ibkU/hs+AvzqFfj8jcmm+
s/7ePgMWrD8bc4G/o1EVPmdgHcBtbty/e11cwEEzD8Amx6O9ekx2Pz2icT6lnzxA
COnJPwhpNkAgvRC/tZT3P5+eET/MlIQ/hoyLPgAfo77Qu6G9HBy4vmXhQr/SBzo+
rg8JP0mPNL+95OY/feUgvXrBjj+iBtg/fZrtvp4Blj9adie/BYaWP9RyIT9SuCc/
bKCUP6OU/7+CXE0+gPrgv6Eglz4LCL++xvvSv82c37+i5jrAUZoiwFLkTsDDB/C/
+gB2v1JrpT981CJAUK2MP0Ser0BQQztAS5N0QFwZrj/WzlA/9IAEPnIsgz6gU36/
gqs6vqJ1iT/exc+/Nu/iPgt+EEAi28e/WMcsQD60sD5A0AG9B/wRPxX23j4unxw/
IDvZP65acT6YQZE/YE5WP3u9BD9AlAG9VghhP4Ne0j5+4W8/KilqP4RtyD8FHuG+
gjcGQCa7GsBOZCY/KAKVv15QdT869Z8/r3E8P9JPHT+mK6Q+TeoiPQvyV79fgQw/
djkkv9PA/D9GmfE/4NnTP9ZGij/Gf48+leb6P/a4GT9LrpC+mhkPPv84l7+OKha/
eB7IP5Beqb+bNG4/+rVOv1ox3jsyJAS/zmuLPpMjnr8WzS8/bsNkv7J1Pz9MHBs/
kBU5v6FfsT4D04O/44Wevqbq7L88r4Q+9qlLv+15pj0x9BG/myIePyN3pj4TkWy/
f5EWv1Jjgj+fP0e/FUJ6PwZPYj1OSCo/65dqPxOI5TwgqLc/OEhHvxqSTz/An5I9
1g8sPzJ2vD3NiRZAki3rP4NpzT1Se1s+eSSmvk+Pkr+AWGs/WqRgPmZr/T5+3hxA
udEBvwJTiz+2E5W+Oo3NvD2lpj1TnP899dNPvobN4b5unCs+5ctGPltJp79D2BC/
CCrOv0Iqzb5L4E6/aB4mv129UL+aI148mG/ivtIViz4dt/E/dkOpP4VG6j7SGfg+
M85lPIACIL8416i+w/94v0qXyr7KJFO/1BQQv6DKK70QZnm+gFsZPzKM1j543IA+
w/IPPyNuPz57plA/CsqTP6s/QD/bnZU+jh4lPzERlz4HYpm+Ese8PmVpHD5K/GA/
4i2Fv+YO4z8dtFe/2BVrPyi70b6D2EA9wH4cvWX1Er2g+7a+5vJ2P8VzIr+uHyI/
CxqbPRo7grvqmZ4+NqMNPwFMPb/NOMU/AHH6vqqE1z8blbO+4ATMP0ZTdL/8lxw/
KnaYvfpt27xRGB4/7QR5PhhJhz+qYJ4+GOlvP5VT6z52O/28KluPPvuAmL0aJqA7
YLMxv07ZLD+gZQC/ytf2PkU7Pr5X2wk+iE03vrZhgr5+xB0/uurSPj0SUj9950C+
kExgviKrJ77dg4S+5nOxPE0kk71yJb6+qu36vjC3lb5rpqG+SEADv0Pj5b44QA0/
itwOP0JZ5z5upwa+VYN8v6zCMb6DZPa+X7KlPpbKJz8qVVw/eiodP3vLcD9qB4y+
7nGUPq0JTb9jfkW++Iyav+iGFb/7oiu/mn4BvytxYj8+vka+ris+PiXK1D7dThc/
ELOPvcYNnz6YYbG+c+iMvjDOHr9jCx2+NbrFvwP8jb5F8GA+9qXTPpMdCj+ug2W+
CnmdPQ0BQ7/KWBM+AGD8vtZPqD+nyCQ/lm+IP2Yfhbx6IHq+G/3MvrpWnb1UDLc+
dhbZvsqrgj3ZNSw/ReS8vm0jSD7lEnq+eo8yviij7r6zIg6/U7gAvpC1ir9KOc0+
zg/EPhGMKz7wm5c+2k4cvBiJAL8q5r++Ev7WvpqU+DuzYqI+Vc8qvlpplT4ehQY+
/i+uPuuTrT4bWBg/BXMVv/32tD6OFKe/zctyvvz8Pb+KsTG+UnhcvxY3yb2X2DC+
JU6BvAHCIz4sSK0+CuXtO8g0Jj66qEw/7Wx0P8Nhbz94+/4+GjtuP0LoC78gf2S/
yPOIPla7Jr8/9S8+Mk++vqdqj76oTgU+xNsSvQ2w/T4zK4A79sApPugafD4zU3C6
JrjjPg49wT3GmkM8GJ8Vvktnr72DrEW+65fNPlh+0b6do+Y+LIIMvxGkAj+uL+O9
gieTPjbj0T74nKa9U1AuPlPgbb5SAJs9mvxWv3GYPj+AnH270H1OPx64iL3DKl89
Dd49PraPRr64vms/RnpTvFgiHT8mDJQ+QNWIvbKNNz+U2Ii+HakAPx9wBL7WanE+
Y9uCv1orjr5rtI09AOSMPZIpBT6aQBK7lEu0PjJAtr5NABs/TWn9vgb8kT32NP89
3uFBPvWt3r4zTLs91em4PZYY4j4LBuA9MD8xPu0aYL4OchU/gBwfv4tpgz7GNUm/
BU6kvow8Ib8LUEk+5g5xPoBd+D7WbaC9ZiLkPSj6+D9zz2rAU74KQL79WcDiHYA/
jvuKv3JpvD16urC+TU28vGeFGb+lr4I+zGLDvca5ML49GNm9Yv52v+aE7zwwTte+
MxeiO3p/x7z2d4S+/isyPudHFL9mo2A+ZuSRvoA0UD7idem+OLTKPitde79Q+L4+
eugVv2b2lz5Okj6+rw+EveOgPr5qekm/c1e2OxZx/74jmQW+fmWxvr5yML5JoDo+
k13uvYpasD7Fa5k9wAHLvfpa7b4jNq+9blTFvgDCubwYzDY9GqOovYh23j6Qjrg9
aXm9PvJePT9zEFk9I2bmPvnoh7633Zw95lNBPU4tE7yYYFU+fY/vPS0h/zy/SzQ+
HEDKPWzXHT7G+Nk9sw3ovc07sr07YYC+X6YdPeceLD5ioqI9sWaWPhDDmD1Flpo9
1kDRvWuYwL6X24m9Ex+BvuP9Pj4+0BK9XeqyPaa4pzwJt52+0MUlPebJXDvLRic9
WPMLPtP1q71Qedm9u1A1viuCBL3gd9e8dqPzPZhKcj76C6a+Ja8vviDfl72vE56+
7uMpPWLXBT7MbZU9Ml4FP6l6xD2GlQ4/ZoZHvnN87btB4Z++tuz0vJotmL3CTo89
n6gMvcPLXzwMEjM+xuOnvbVMhj7j5WE+UPA4Pjr7zj49QXw99SrGPXaZBr4+rto9
43KiPHsVNT0nkIk+fXSdvabCiz4erUK+0eU/vmqk+76fnyy+O5rUvsQSLj73lAY+
AkJtPO0igj7roIW+316cPm075707NHm+Wg27PFU73b7CHk++Ss8bPgh3lD4qG4c9
tRmIvXI9QD4WrH49DzQqPiWyiz7jDxQ+Gfm7PQDLPTwIm2M+LfhyveudD76AB4G7
NTtSvmpXIj2WORG+9o7BPYLkJr9CaJq+jkiuvgWaA74Y0KO+izsyvjNch76qC109
Y6NQvqZXrL6dNqm+zYqxvnLJ2b6rmg+9CiwCv74uBD7jAZo8uwS+PZiOIz5R/rK9
4BIYvWFvND69dFO+OxHmPBu7sL56U+e8pumhPnnKMr56dSc+Tve4vc5OfL2F8x8+
jAOnPgJWpz5YFGc+Q5MuPsr0aT6dbEy+Lum1PuWCor7a/f673gSwvGLRLT1jLnC+
gBJrPfp9mr12DX88lacvvu5EP71t7Lu9kDVOvaj5VTy2VSe8zw4IvmpDUb2kUKQ9
OJQRvnPy9j2jS809c1m5vEjLVD4myHw+PlQUP5ZRAD7QHO0+Y83dPF7eKL1CVq49
OLuHvpacPj7aPQS8CrOGPaLlSD72C8u9TeRePdrNIr1T1CA+hjeCPLeulj32glC9
2ktSPo8tFj5b5qm9S+XUvRC0Wz7VBB6+y0dgPhZ4Pj42Tim+wWiHPqrFNL4gU2g+
op0vPnsWNz5AOBU8p2QBPoLJLL6WFZ4+dt4yvddFCj86AXG96r4yPohNJz66/s68
oF59PfP4lj1mvs08dZswPt/Cmz0QCeW96gAIvo16Rb2U6w6+88ToPcDXjD0KyD09
99g8Poi1ub61AI0+aJ7tvcA+bD6G1II+6ivqPf7kST6a+EO7gBeBvdfNRL64SKa9
S85RvgATqzw22ZM8SqM8PQz4ED1eDTQ+v4EAPnC1ar2g/YM8zkAtPiBxmz5c5K0+
flnEPoMpaj5KHqw+wFT6PTawQz7SZRW+UAiPPjqpHr4e3EI+MSY7PRP7Aj7Bpgo+
V4fJPCLXwryAy1c+cgmiPJ21Lj7+rUc99jxwPj2sBL4hII0+LWMXvvbwZj6VlVq+
3dGcPFIFbz7NUDM+9JcMPsg6oD2T+Ki+ihQaPiJuLL4WkMo+1qDsPVLZqD09ooI+
q0xevY6UKL7eKh8+5Gg8vg1K9jz4qXC98yJxvljKij2yR7m9oBDGPVYqBL0jGdo7
s56NvEJo9L2mOuI74sS7vLK6xj0+SGU9JZv3vcAvLTy3sYi+vv9pvMJeXr4TPNC8
atTNvXkrIT66N4y8O4uFPtOyDz6gchM+EocePWOu8j25fZA9VsK/uz6dnD434im9
ppZ6vRXuHb6t/3u+5ZUAviaAIb5AJIs7d85IvQ2mZb26mgU+rX1YPWq7Oz6SloQ9
qsupPfpkeT7SOWc+wQGVPtDcGz7erS8+Ah8zPtYuFj1Fo5Y9qXabvTh2hj325sQ9
OmifPW4bMz4zo/m6SEdIPOK3hD2rGXA9ylQOvYZ/dz3Azjy9tbf9vEJ40L0wPhQ9
WuEbvRYsAz7mOgU9gKxmvNBSlL2GBAG+O1suPHtMij19SKQ7peK9PXuJEj0YAAc9
0HVtvXHtoT1nDQK9vg6Gu3vz77ywIno9a3kKvUZaGL4lKUO8IKDavY1Lc7u6dQ48
1EIGPvDSrT2yyIm9OofJPCtiDr4Kiou9yMX+vb4hOL3+rpO+HZj6vNPx5DyR2pU9
lkjWPhK9lD6m9Ns+1j02Pv5CIT6uM6A9zUGkPWO3+z2+MiS9o3t9PISwL74u0b+9
CKuIPbOIdTrz61S7Mi+HPI1ZczwrhpK9tlnhvQDPBzz2Hri8AFPLPVEaFL2G1SO7
QBMCvXY/aD5w95q8Yo8LvU2kNzymZP+8ai1UvDZPQ71w+N49i6+4Pd3j0T7YF7s9
EAO1PlBxbz25uwc+CPR5Pe4+yz2IT0I+zenfPEKdgLy18be9xjmUPahuHbyWdZU8
AIjyPKaSHTyzcdm8XZOCvGBGqj3uwo6+1odEPnJzlb7NR+48Skttvo44Mb1Cn7G+
Avezvc6mdr5uheE8ZIOIvJWzxj3Fd1s9loK0PRqtpbz20bO8mpF9vKbvEL72jFe9
OT6YPeYkBL5QqMO8kaU0vXqJF7v+Oyc8N3wmvVbOoz0bpLM9CDDiPXq0Pj1+wdG8
i2GWPMITgr26zZI9Hp05Pcqnjr3KQOA9GvwFvjW3mT1N6SS+2oG3vFuCIL7jwY+9
u9jnPVXDSL1vMLQ9y/OZvCEFhb1mvSQ+pfY4vWWf6DwCZIe9pzMbva/Wqr3jYpu8
lkO6vP9VEL7cWJq9SlEzvo2gvL0jGl29HnW6veG2Hb0aC4S9LYb2PMXLij06Dym+
e8uKPVJxKr5lTmi9rhcfPVM917yNVf09C2+TPXoYhb15fYk9bSXQPJHLKj02ta29
+p0iPcokOrwySBG90xaHPQ8KFj1aNoU9COqTPai42zw7oc08SnBqvKxYCz6j8eW7
pWunPYDMfbw4Mpq9trbTvZUSYL3zCEq8hUskPucpCL16oGE+InUCPdV3VT2QLSA9
YmX7PYBjLj3q4uI97Xl9PeYBmrrNtjC+Rv4IvOviV72gfR08imxcvY0ztT1FQam9
nuPsPcqeRb0Nu4K9jftjPOnVEL5Kjyw9/vEWvpz5gTy+5829O0xyPRmrurwRtiO8
xfxzPSyJDD3U8QI+2iQLPgWyyz2oC0s9LekCPDAtBD5avVa9HFEwPqNgiz1jZ5I9
q0UOPt2sJD0b6/A94y3QOw3mQL02xhK9T8u3vcVixL0aVBo9FiDKvdAqhrnhxhK+
Jp0EvdASwr0g5KQ7KGP9PAaiubrafhY9yhOaPKBbAL07ti89quvCvXvvNz3Grzy9
V27KvM3FRb2WlvK80BGbvL5PLz0ImPy8AofIPMKe+zwlfR29VR0IvShaDL4e+eq9
c6TqvWOAJ73znhu9/dnPu12QJT0AH746xl9XvML5dzxiuhW+SL6SPTYNDD0DOeq7
oEfdPdY3Sz32dxE9CDXSPLa+p71IqQM9hbj4POK+qzydHI882vZkvIDXYb3tjlK8
TTrovV7s4j2+FGo95S0jPjY3vbuDd6s9yoiovbWlYj1mJ3G8mqvsukRTlz1KnZi8
hDxAPHLehT26imy8FsdbPSqNGz0FPPg8/YycvbUTk73a5wW+1ifzPRmQlb1iPu89
HkcrvBYBALyr6p+9Zbf4PTzMLr1OKEo9WWmsPF5/FjzWui8+HX3QvFFfFT6wm7e8
noPCPH0l1L0T0R68CHx8vG66273q52g9fxKMvUlKobyDfiA78AEyveLwsTwW4/28
QxQTvbZKo7wj//+7mrECOqaMmL3aF3U7sIRxvZL0rrylDDk9+2GFvbI/sz2zTRG9
c7w3PUAfJj05rca9k7z0ve80N72J0x29KK6JveqWP73jopS9pesfvPXVtL28SpG8
5tQ/u6ieMTygerM9Ri2MvAtzOj4edcS884XZPTFpLr1wHJq8ehQfPTLUR71+Uj69
emHXvLqcF75d53q9WdS5vTOFrjrNzVa6F6uIPbUCJL2gJyE8PRa3vUFkRr0arIs7
tn/TvKVx1TzaLhO9hl2cvNYd2zxn67Y8U+EVPmYW1zkp0C09RiXLPaKhvjzDExM+
5sxcuphPdj7mkRu68sM1Pu8/gbxx1bo9yc+Zvd6Lfj1Yi3C8TswjPeryH746KbG9
YkCAvqjkqr0+35O9BmZKPH9oDj3+35U9mgK3PBTNHr01LBi8HY9bvTBqVz3eZAo9
csgjPbCtLD6sQgg+I4YLPkbEH7tAl809JtL/vPoqujtgnOE9jcWJPBsTCr2HG4K9
2uTfvOjm9jwqEhs9TSFMPHtJnj3zSO8840n4PENAWD2uyP08VkDRvHhvgj1qB987
OOc+PYsyuj3GAsq6unoKPChPdL2Gus29UuHLvBrqib0IbUO8OtgYvTix27si7am9
ijmpPOKWWr1zwq46aDQLvE4bHz0r97Q85P9KPd6C9zwoypy8HUx7PcNHL7xsUQQ+
PE2sPbq1PD12JG09SxKBPcCyl70SsHk9Bl3RvX84jr31li09Zi+pvW211TwG5LK8
vbxEPAr2qbyuZmc8AP2gvdKogDz+z0C9QdoqPVrjEj3quyS9Dt5SPcsbGz1SdBw7
4i/kPfOZzz3gBZw97ZGXPagrBj01zF+9gOXFPJ4xvDyCPjM9QweQPTPyez1iUBu8
PWcOO14Sybzgu5W7gvCevBwdDT30Q5u9WwKXvODBdL3Tne+9XZAIPbuQ7b1jSC09
To3YvSpstD0adys7iq2HPdYJWD1GJGU9fgilPMTCpr2CxKy8PUeuvUOh5LyqUgU8
VTItPfPRcD1dEGi8ZarvPQN3IT1ySyk9R0aAPELkmLxdGqs6tum/vJBDLLwocCa9
2NiPvJDeq7xV2AO8I0NBu4ErIjzfi6Q9RYrSvIDkHz6Dzw89cj1zPXqyUDwYwR6+
15+jPd4H+r2NkW078+W5ukZHmb0uawu9jd0QvHDkc72a0ey8ZJ6JvZCjzrwx2zM9
thMWPX4mq7xghRE8FfeAvWsLCbueLS+8prGBu1avTrsCq9o8DdvjvY3AwTu5Exi+
h+kivH3M+706ZX48w8tSvUXImDz7CfC8/RGUPKJCIb1uv9A884UzvapEqz1e1+q8
lLWIPcVTrTyjXpM9/fSUPbPPDz1noZy8GtgRPQqGpr1Fgmc9W2JNvc5FkT39ygG9
8IWDPOU4H7wQVf86DchfvGPowTxAUtk6ojA+PT0AkDxTBx86Q7XzPPDGoj2dOUU9
msnmvADL/bqoY2K96PjMO0Bt2Dz6LaE9hq2JPd2KmD2HpTI97ok1PEocST3vNSW9
EsH6PFjmb70uLrK95l5+ve8ihD3DDcS8LefXPax3sj0tcGW81GK9PLhA6Lxuiy+9
mvPPumgeMbzyr0s8usl8uw0riLyDkG+9+OWTvZs5Pb0aABi8fRvHPKbBbjwF/QW8
lgEmPY2rqjlfy589lkAAvDKinTyaYdA8QnfOPPEEw7yeS1w9PUT0PLYOxjzuKMA8
8bm8OzjbibylqeG7oqadvfPGG70H2ia9Bt6Xu7NwhL1GMF27PhsSPeMP6ryaqvc8
5rynvdpGPL0wwQG91IDEvbZnn72YxMe9bPo1vVr+Wjw6fls8bMHJOwPYsDs2zPQ8
2xLqPF2mIj22bas8joCSO4NDITzfuJu8rqEEvV2EML2mLzS8qX+BvUNuDz0tVOm8
Yr3EPBYcZ7xAips8NrmFvd4DzDycnoG91oIFvT1M/7wFc828hsguvVA2HD2dHsq7
up6tPNddE72zk1G8hkf2vFrslD3GlVo9zubSPUiY6z3hBEo9RrVRPd6gaDyDJHa7
KzXtO13CwTpmpy+86lVLPdgx4ruULJM7lm04vJOBUryjLkG9fWeBPN53ozzJ8AM+
wGviPCPfED2y1Og8zdArvRfMMT3t6+68lLELPRlVFb3a5Ju7U0M3vKb2WLupFTA9
SlsmvPkISD2Oy448rY3HPOq8lLzqODM9h1UGPRPw8TwG7/Y8LWtFvH70mL0UJJ+9
QXytvDol9Lweo+C7SoAAPUyOnbyk/Sm9zmjOPLLWs70zYNW8OpoTvMLF5rxAayS9
7i7wvN7Rgr3AEvA700F+vT2WWr26vAK9wsaGvJ2L6zsFZC889WEkvSX/HDy2RlE7
8HKBux3uRDy0DZA8fsOjvF1nYjp+XQq9jrCxuytQRL35fwu8nZhWPPF7jj2zjxg8
BvIhO+b0LrzCnvG8Y4xtvSBZ2rurN7e8ltK5O0JABj1YRKG81qQDPFsvSz2wBE47
wx3VPQiZRT1HvKu8MEIIPWaA9Lt1+uq7KbQMPEI0ET0svam8DiwAPZSQkTs4dtw8
sjyGvFPRRzzgt3A8fvyGPPA3I7xtARU82is1O0MnE73bRfu82Hz6vHJe5rxj7gy9
8yxKPbQ8OT25FRY8JHTMPNXyBDyQbD67Gg0uvMb2jL2MzYG9QFSDvJdll70mstQ7
vzGCO+Zfgrwzcvo6FX0Cvd3PWj3+R4+7mJ82PcBfzTzN3DG88tE8vCszz7seNt28
Aq7wPHMS/rxQfH08k821vJL64zvAJjM81C+VPKBeqrxNLpA7QvERvdxiHzzmiXO8
k+DqPIGitDzSszw8u6fjvLbYKbzy0D297bHQu57jOTyzqs462hGhPE2o4jkjB1a8
ZwIPvHN9uTzS0eQ8plO0veWBTj3wS2O96lwHvBU7Tz2uwgc9KBc6PY0+nT1W1RU9
5mQsPfM63jzLaqc8PvPGPMMMxDzHxjc9Yu0JvMDCBTtmA+k6iriAPBBE9Twon0U9
uHUZPWh3SjuetFG71Qq4u5ZXPjtwiZE7u+sOvXXzBbySBi69YNrUvAnnjb0iGIO8
9rFBvc03Bbrt2r68i+miPHOYujwm8uw7YjSOPdZ6/Ty44GM9MzEiPeNBhbzjFlI9
NfRTvYA6hTy4iMC73Vb/uyXobrzGTk68gFFAOmDbXjzzgJs7Y6N4PcOErrxNMZs9
0Jd6PPuya7wmuEM9odSWvJoHqjxj5qS7O7aPPI1lnTzuDcg8ykaRu9Dvb7waY3q8
ueSUPPfIybxQpuE8/TyevJ6djTzz4Sg9q9f8vGioHz2yEoS8LSYXPd0F9DyjnF49
6kMMPWCKXj367Tc9Z1G4PH476Dya8fA7pPLKPOlJGj0dnJ08mgvVPM6n3jzm6kM8
yhcUPbP6zDwEJ4A8uj6QPOYmsjo1HAU9vpjFvG7Zl7wOe807Kpu9O1rPnrv7H5k8
OdQRvCt67juMnZW8RqVLve5arbyQeRQ8EsivPGbTfz0ShCw9WGXjvD77UbwIygK9
3VvNvLNB/btjFDU72jAXvIXwFjxS9ne8+I6hu4p6KjygfhG83vQPPZK/Zry1Wtc7
BgxDPOq+qLxbtwQ9doojvfPNMzyiztg7UCbQuxavVT0afOm5mteduf6BR72Txow9
lo82vaV3aT3VW6i8RYwPvZC3MzzLUpk8Keg1PTBL2zv4jBM98urivGIGID2+j7a7
1kwYPYPP4TwQMJ08U5OcPD6YlzvlSfI8hTu6vM2aMTvw4l089ojnvEB7NbqV5w29
wsjrvBOibLtaHB69W8YoPDORPbtLOsE8+pA9O4L9Hz3Gcmm7Jna7PPO1jrzKF608
c+xRvMlNJzymukW7c8zGPIMYTrx1Zh08zQxMOT23MjyY+as8ncuCvALjnTsGmRy8
AFXTueLZT7sLXrG7YOWPOwzBrbwwrU68xZCWu0CA0bx8YgQ8WMUkO9Yl3zwzwbM6
+ya3unSKIbrrfaS8NiW7O+pNAr149lc7Awp6PBoBjTpGufu7pHSjO7SpRbwi5UM7
6kYEvLdsMzvVolm73ULaOxMX1rq234683tKLOsqV+bsSjqS7gmYcPKqh5bs2ZVu7
vtfKu36NK73Qn0u8mw0OvYaP57yzCWi7mBQlvRaY1LwmhnW7MxfFu1OQvTxdEpK7
AjWCvBtHgDtXfjG8kEQbPfMtmTrKvvy8+gzTumJnd70dgMK7a8L0vICOrTtxTi68
wGmEOjrXDrwdpE88wLJxPL1Y7Txj9Yg85QrsPBphxzgQAmI849X5On1eszxTgl+6
hqskPeBEIzy4pOk8gqtCPSZMUz3a1iA9ZlYvPSq0ezyPDIw8kMRHPIgv07sGDcU7
w68jvQD76LoVt6Y7sMxNvF4uGLxra4m83bm2OyIjDbtmUJ84Cl5lPCqK2Ly0GKS7
na7xu1byoDyWSz09QpOEPMB39jziBhU9LXR1PIL1mDveqIW8bvydvAHFGzyyn2m8
gonMPIvVtjyDjOC7zV4wumD2Bb04lJ28wgeRO/cQCjySOwW8XXb3uxq3ZLzN8VC8
BujQuwb5/rwKkfq8KpvGvKMX+rwaqJy7neERvUbi3LwCqhO9Qlg+vHGnC70oY/c7
AgxHu2ZHJbyBcio8czPevPPBELtVTLm8cMOQOy2UTLu16Em8tafBPHOyD7u2EP87
qsgIO0EOEby9jjA7KYEQPMPpQbsDTc08MMM5O+AK/Tqti9S6xjyNvDiqjTxzHNe7
gOSvPFrdpLwLJfu8wFVPvLaAF7z9xu67qfcCPQ5YMLxCTfI7hz8BO6HQGrxC+Uc9
Pe4gPPtkRD3zIk+7BYafPFXpwzsrkU+8TBMuPJAD07wzvzo7zjcEvR5sizrdxK08
/Q2HvLLYwDxQy+C6GoAmO9hdTDyuWxo8I6fbu0oc3TsoO/g6Gx7wO/3UYTyS5a68
/l6cu+bx3TubXdi84vrlO6UkkzxgVmQ8GEclPCPRgzzi5XG8WpUNPS1Pg7ycGa08
cFPcu/D1iTxY/gk8quYPPE5tELwEPhi8YcONPOOQYLtU6ps85vePuLjAQDyGZm68
gpSpPHvez7xV7xC96jtBO32TZLx2hq+7PFmCPH1PFDwNLty7pmMJPfBGJ7vOUwo9
RssWvW4PGT3yHsm8nOCYu2Z+Jzx0GRG8zusiO73VyLxTkDW7CDb+vOkfn7yCu8u8
3vmEvFrYtbzCywC8IjgQvIZWsbmd8hk8sKmWvGrMnTxCkMu83mY2PYIjnryzsjQ9
w9ZNPI2ph7wWjC894tkpvf41iz0oaCu9W7k5PJgYjrzC2ai88mLbO4MvzzsWVlE8
+GylPH5jmrs2vNs8BWj9vKNlFLt3Zqu8413GvAZ2NbtnB5O7KDnnvM1UXzygMH48
FBEjPQ9WDj2VLpg8EloQPJv7PTugSsI8yv7oO+VPkzym/gE8/gOjPPZF3jvYhQY9
5CmovNocSD057om8WC/YPICR/by2cAq7CkPyvL6NyrtSzdK8hF6kvOL6RbwOPAq8
nh6LvFbpoTvTy827kDdHPLoS3Dp1hL08i3Q2PEiI2TzzIgA8nuxVu1WqnLv+56S7
m3/NOh1D3LoermW7nAM7vPpvabtTGDW8Nj1YvP5KjLwC2QA87RuhO28sPLxAGZc7
ugILvRInYrzmwUe8puDhO/pvVjzD+AI8o7QLOoXb6LtmUlI5oYM3vLCUYzyIrNq7
m6spPEa/X7s4nc47mieBvOMqf7rNokY8AzcIPBD1FDwdVKy72ELAu1CcGry6/q27
+wsbvMcaxzsAoDg4LXTeuf+WQzurrka8ABStu3BfLDy74wa8erdoPA52s7xnkKq8
7SaEvOrFV7zYEdI6vicjvKsuWDw9cD26QIjuOzg5Dry+gYi86rfTvNLUMjwye708
DsbSulF2NT3NcPG4Q3EoPaFfKTzacH87yfIBvwAAAABUzRdBrh8iwFoYh0D6ZF2/
pdq1wEhvukANO7o+2ITOQKa9q0ApmJw/5WeEQLq0zkDzCZXAIhghQYZMtr8zGQ89
k6rqQCUWgMDtpf5A83SkQHBJbsAqxHJAg3XivwDESbzjRoBAvtmSQJ2s70D69YJA
3uH7QOAZsz6D2PtAorVdvwTHJ0DkgJ1A3T0fv0AZIL3jjEbAWjLhvqseEcAQCAg/
VAs/wAwjEj9YZRq/pY/zveaW7r9qEzu+oPtzwC6/qT+XcYHAdQjTQJauFsDSETvA
g+olPmupjL8af84+lJyIQBshOEAT6bZAuyrAv9CF+D9A+b6/ZuZlPk1yqjsjyku/
htLiv8aEnz6+5by/YzTOPz3QvcD8ZZo/GiajvV/SrD8Ggbg9gh6dv1bK67/jEM3A
inomwOcirL5rHLU/HAGgQEXvnkBKFCdBE/v+QLEOK0F6nIU/igUnQNcQCMFI2wRB
Ra+2QAlvDEJwIPRBKQVAQWMP5cFPQDVB7lb+QOJ7gkHIPxdC0QqrQX2YE0I1BspB
JNozQqJpgUDrypDBm9ynwCHfpMJN9A1B/QCTwTLmmEFafhRCMKW7wWC2c8LNFYHC
puGIwTr58kH+kI1BXoLdQXIsmb5bMaVBmiAnwQzEnkHSu5vBF0uIQSUMlsHgPWdB
VhQnwk2Qob9NwWDCuQ+Rwqx6r0Ec37fC5bBwQgICKcKWyNRBkNVzwG1+VEECqbRA
yVuYQM65TUDQdbK+3tEjv8L/KMBGbpjA8cYDwuitdMEH7cTCjitjwqDTZsKqD67B
PlRrwWPhP0LlK4nAxlDHQdqcncA1+PXAeDJDwQNoh77jEdXAggQrQWZ1DcGAD4VB
niIywOrhtUCrn/g/KmhvQWJkjkEILTVBiILhQC5iO8BguOXArXMVQZp4Y8DAy3zA
pnAFQkv8scHffwtCAAywPiSktkHSJ4fBUDJdQWZHs0Dzwq5B6oAJwcaaaUG8IMrA
rkbIQB1/VsCDaqVAPfkowOUBZUHY/QJACMPOQfa8dEBP8BpBIj1aQaTxKsE9oDxA
S+zDwQPICEHEd77B1R0XQWa6acE2hZBAZ7E5wcVvV0DPFsnAjlsIPp1y77+BMS8+
haykPw+iBEAGt0I+tXu5PwBEV7v2kvM/u4d7v4qqoz3DgybA6uj0v2kaib49Tvw/
7p2MwBJ3+T7OronA0o8/QEp8hsBwuPk/DhkKwDTvuz9ULwQ/XotKP2UhI0DGRhXA
7uoWQLPxRb5dl+u90ssgv/NVxT02bg/A6m4Dvw36u78W0iLAPpA2vyZV87/ucCg/
MwTVvipjhj+DOaw+hDK2PxdJL77GX01A/qEDPx4I0D6iPAC/qnVev3tYgr8ErYa/
zpAzP54NAb9OVZ2+zTp+P3AID7/3xCg/GjNBvrqAPT7E7Mi+/4rCvrLuzj8S91q/
eAe4Px5jpD/N97C/cI7dvQ/dCcCZra6/dcXNv51qBL+yvYO/zVrRvmA2+T06GpK9
gDB7PyOCXD4zrHI6bi2pPl5szD8yLqo/s8txvo0+4z/oy9i/Bhy7P7r8hb+ilrQ/
2LCKv/rFEEDAMM89zJ85QHPMjj9R8Am/wAC6wOpbssCaE9rANbQ8wA2gsEALxt2/
UixkQO0S90CInkS/Fr//QPM6Zz7jNU/AzTL6OwkZCUCQZ6M/OPK7P+LmoD6OnEs/
pTR4v+YS5D5uoHo+NniPPvt+lL9l3JM9RubAPiWoxL960b8/3huePzUQNEC7AuA/
lpeVP2CfJL+jjxk/2I/9v63QAL0m5IY/M14XvHCE+r4R94U/Brgrv0b55774bWm+
qnKAvEoCer66PuG+OHpnPsldFr999ZM/ugqAv3XkID9gqvG9g91cPxak+L4uMS4+
3mwWvzK2iD4mBK+9vbtPPk4iYD/eUsW+TdKyP+MHqr4g0hI93YxSv71NMj4aYVe+
4FVzv8vblb9HiZa/9lWrv9sIBb4acMY8UMzpvkMtwT9KLQ0+yCjDPxIS0T1/5x4/
GrN+PtXN7T4DVws/ohRqP9EZGb7aFlk+M0iYO6DdTjyIk5u/jZaEPECdF78YXho/
4uI8PyuKXD7SHmc/BlsLvkUgVL9mboe7DBBMvwujBz9+9O2+rmovPrEjjL6zru0+
DM+kPqiFhD6Kx9g/hfQUPg0Iyj+Wh/a8F+0lP6YeLr0DvrO+uvnaPhuq5T24Ld4+
kgZVPutAvz5G3m49rx1Mvp3tvTzeSyW/w/68PTOdYr4jmoQ8YEoQPtPPyj3rUZg/
uaESvlZOaj+Y1As+BmSdPuK58D6T2gY/G9LsPlXJwj6SSIU/M9dFPl4NBj9WBGu+
yjzYPX7Zq72jRM29sLYnvesetL45UwK+Mp4TPu1OmDz+xng+FisWvmA2l751BwK+
PaXvvir2xT1ILR6+Xi3IPopOCL0+1pY+3cRuP+7GIr+2W7k+Gnr0voKYSr4acrm+
KHIuv9WUZL4qHyY+H5apvhUOlT7+vDm+aHrBPtUJbb+TtT69OGU6vwZmir7NSje+
wLDUvuMDXL2O/DO/LUfxPoBpHLyOREY+2m/CvKDs6j6Dc6c85vkIPyuFGr2+7Ju/
zdR5vM6Djr+JYIM+GkTrviWA0j5FQai+aPqlPp0x176a5vY8QlQqv8bIVb+bgBi8
daIov53lPD7tO1q+uOtavsApIL5SwVY+eupcPqePmT008pe96LKXvqDezD3Pr6C+
tvGqPTg62D4LWom+gnafPS1M1z14SPw+Ag2GvI4pjz67b6E+EzT0PiLSST/aCS8+
LIUnP631pL0uEhM/ev+MPVutrD77cuq+iP9Mv150NL+2bVC/Squ7vSlTzL43+MC9
C99pvogsZL4QlN++DcbdvhbW5r4rR7Y+W24WPnMxmT4RaYE+BjmlPqAqQ74H5Ko+
Z4mIvkwdiL5mFe09Wor0vVs/hL4ySCa9jgWuvRWhJz4+A/Y9he8SvQ4IKD56j4w9
/gE2vzJANb8GK0O/1RlNv/44Hb/iNAS+5gz8vhkPKT5Dbt6+gfIXP5NFZr6q4yA/
c9HrPlB8FT82lho/+gY3vY2/Xz7jFgS9qqkFP/Q2ij5SCJW+OhxlPvIe6b0n6kM+
Ik1DPv7aBT6a+ws+DcRUvkO+zT7EEwG+kslFvWWkvb0jHcG8U+BFPurAMz6T8dY9
YvSFPnXP2b1qyog8+6XUvUWn7b2N+rU9/TgEvnaRgr41DcS+Y4LqPesv/L5Ktfw+
Dorwvrh59j3Yo1O+cIodPo1qJ74zd5I92jkavdkthD0Dtv6+OgtwPrIjfb7msK88
3ieNvmgMV76gCd89O9OOvYd9DL6z0Qk/7xSlvoItlb6FQPe+oo2evguA5L5r0/68
OguFPLp0PT6GOMe97WfdPhtceL6ThRU/ej2YvpqBCT2zBCi8zEaPvqZ0sT709Ay+
HTKtPKBk8jxmpKO96KsDP8uTp75qd8W973uNvppHP79TnZO9aF4fvxuoBb7AUyW+
1oISPggLiT09/rE+tu9cvW7ERD8vDYy+2pXOPhqDdrxFbda92PlEvTUEOD2YwgE+
yGyOPtFoFr59W5e9Jq6IvnJ0Hj7m74M9t2gMP3Of3z6Ar+29q0rCPla9IL/ttIY9
2tEGvzpu6zzLwPq+80XJO9vw4L76dau9N8qqvuC7Hz5mFke+1jp6vRZBr76uH7q9
fgvLvXLPzT0Kwha/wFpBPstXQb+7GRY+Xvglv8AIf71TN7u+JGY6vvYdvr9yUM++
653Cv39clsB6Sq1A7OaewGZfp0CC1Mm/dXnFP2G8xr4l1Qo/y452vgc2GT8C4aK+
VSqNPfDbV77azcA9Krj4vW5Trj6NdN+8kKlUPjup1T0TMuc+vyE/vmIoLj8NiqS6
CvaxvXmxs75ynak9mL6dvmNG4D6AYwc8EZMAP2DPEL0ofxA+M+DuvZy9C78Y4Io+
qrB0vSogWj76oZQ+iJBxPrvsnz5aJU++zmshPvj6Tb6uVsw9/UXLvaoLWD6yJ4S9
qLjuvU4dEz0YaVa+mtn+PVu2Vb7SWio96MXSPbYmlD5dVxO76UJJPfZvnT3bv4s+
rGaoPvhx7j2mB527ZkqUPk0jNDyyfyw+Ns5GvoWKVL5Af9u9Vm4lPopkiLwL6hY+
iFuIvcAFdL5zj0g9myf4vQPpyj20O8E8GgTMug7HFD3SnKu9gPaZu/bPmjyAbRW9
wNWHvRB1rLyglGU9biaFvqMWLL2KAkU95eyjPFwPvT3UuiE+sIGsPtVuGL77F6M+
vQZQvHqt0j5dH6g+2AkJPYsP0z0oHam98ls7vSd6Qr56HWS9mBSpvvRYET7GFOu9
I2TePoBFjz6DATY+TvDBPTsQ0z3+7Tc9VSFpPrB9Tz55La0985duPeYws735EaO9
KoFtvEANEb5GGAw+5hCnPXMEtD5GJFY9TLaTPrWch75+k3e+SvhrvgZSGb6mYHc7
ut+gPoTtmD6lLuU+7uuHPsbP7T6uW7o9OCunPYtWEz5NLmQ+46kHvjhB/T3To6g+
JeZtvjLcAj+J2wE90lmoPJpFLzsSkre9Z7nGPaYwmT2K/e+9Qw8BPmq4TL5tcRO+
sCuHO96YYL3YWhw+AOwVPTW/WD6S+6S8Lf4WPuBKBz7bmhg+uuq5vCtvBb6K4tK9
bts5vt/BhL6uPKi9SxWRvn7Yab22cys+zankPN3t1T7oZRw+5ibYPsJmkT6FF9g+
E4ZIPh2dNL26gc2+azKMvl4G1D11lYa8R9kVvkjIQr68KxI+nJYDPn760z5Np+o9
2kSgPt72KL5FwyE+/k8CvtAQ5jztjZU8jfoIvtqHl709ncG88NjlPfUm7T3LbbQ+
we4Ivg22nj2Aw786vuL/PeZTvDxVXhI+GVyHPu4fMz7gtaQ9EyaGPh3dRr749jg+
AJtXvrKcyz3rFRO+PEwuPtdJgb7zqou9WvuhvgiFZr6Gd089FhdfvmaanDr7yCi+
8PCuvsAKc70uI2S+QHNbPrMf4j2YJ909hWBbPmaVwr2ICz8+cnvkvFbbTz2127E+
eyLOPf06dj11Zsg9RgimvEJvmD6itjA+jBcKPrwWnTukCDY+dlUaPQU/tD0l0QM+
Gug2u21Gbz6qRiG9ljoJPs63Qr0olf29nd0PvgJJx729SV++Oo91vi0rhb74oza+
GMMvvc158b2aCt29OkE0PSDNvj1w/Zw9He5mPk1oMb4OvYw9ZWYmvn0hET1WJ1I9
AoaVPfi5Aj2dzGS8akEWvqMqyLsXEgu+KL4/vj7Yqz7GztS+wCn2PkX2DL/NhEw8
ON7Evo1Vfb1qw0k+E2Stvom7ND5jQR++IAFBPG4zmbzSrEE9/TSZPZnVoj36uRU9
xTloPhO8YTsLiTw+M0pnPaWfsb4lwVw+ZU63vkopE73/h0S+7VkovlvqIj46/dE7
TMCxPYar3D34pIM92uPju1Ab173NX3e7RqENvvJnQj4Mv8q+2utSO9xon74Aubs8
qolLvmMVdj5Wxly+A/yYPg+xFL68E7M+MUgCPidOgT6CsZA+7dIPvrTUMD6clDU+
sLs/vWAOqT3C4r2+OFvFPS6Pvb3OQSI9Vg0NvaBSWz5wcEu9h3ISPipFbr0Urho+
LYqYPQrfVj26pyM+BpU2PQILYL5daqc9YGz5vT7WQT7ODs+9whTyPegn4D0ON5w8
ngbTPqGTHL7WkZQ+rtocvt3Phj2lSRg8JkoMvoPV0jzwxXe+/RGfvYWWiDykqaU9
ENTXPcqvXD6lrUg88+nXPZOf6r3z8W69Lft3PipSVz52NuE+0330PsvuTD7+LKE+
nakhPshZQD5e76e8W13dvcW6k72FCoG8tptzPWuWEb5XzIQ9J5gHv6W/pT1Rl7i+
9vWgvtDSsD29bLy9s8s/PhU2V72oMym+M3Yfu87AqL7OTik+TWPPvghuJT7koz6+
038/vUVBqrt9/si9PREXPebXibomcLc8E1YQPgAJYDqtGAa+1lKSvZ4o7L2q1hg9
8Hp+vaXyuD26FDe9immVvX1VT72SP4y9B+q/vQbkXjvNhoM5fp7cPAMOPzwBYzy9
KLjKvTbAKT47bOK9SP3wPaD9M7tZcA09F41Evp3IiD36lze+ZvYbulfbm71a0sS7
yNwHvqB6NT3lz4u9BsByPYf7S71a0208DihDvu3jOz5+GqS9kBauvQ0T/T1UBJ49
EnPrPWCx3T0gIUs9Nq6Rva6KWj4fazE+UnwsPlZEYT4TJW29k6nkPc1YSzphQKI9
o5gQvRTJOD6WWQY9AsS1PaBHfz2Kdfa96t04vsUl7L3Tbjq+LvKaPiByJ70V8Tk+
KiQ0uxs1Fj2aERS+PWJBvrZZtL4/lyu+QsJzvhjlsb02Eu+9KvcqPiXa0T36O428
jw8xPTY11jzj9R29MwDkvZItzL1ca4G+Juh3vbkfAr5Y5am9/pISPocKkr3zDmM+
7Q9Kvp6tXD7zjKm9K1smPdLW6j2mYZ6+frHzPUZwqb7+QMs9AKZ2vhNuTj0aeyo8
/nB+vOqvXT31gKe8NF6svTgYFj1YLC0+aIvKPWkaHD5zQWQ9M16LPX0C5D1dIjm8
jq1OPUAC1L0CVvi9zgTIvT4Hvjxm/t+88LxHPXHrKT3Wkec737O+vYpsKrxuDBq+
VxXKPWM9Kb4Q4ek9qzRWvs7siT0jUoq9MrT8vIXWgz1SEFg822FUPi2FRDwmMeK8
DFM/PWkwOL1GHww+AOnTvVZ1lT3CFfO9vSlLPdBYVrzDOhU+UKROPagfVj7bHpq9
XeL9PCh8Ub1qXNU99qbfPF5n0T2Ft1k9FkJ4vfitxD2CH708msjdPMoj0r2tUUe9
bqGfveKDzL1SarU9GrnTO7uXar3uJNI8M2tLO5X8PD4zex+6F7arPXtnpbxKtQW9
O29MPqRmqT0z7YU+iEY1Pn1swz0ukJm9St2vvJD6Xr0yWu89iqkWPrR+QLwugsM9
/blTPsIkjzw2qEU+hgwGvh4WtL3mKbe8s9sBvLOk872jYm48uuG7vfpR0b2gj+C9
YhIUviv06j3wE5W9OOo3Pkji373qcxg+KvNnvdT4hj5iwEC9ho3dPYKxh72didI8
o3HnPbCugL1No4W6cBFOvmMw/bxbH029KrZFPhVH/DwM1pg9wIn9vSLlAD5+K0q+
+gmGPM9LGT7q0hK9sjsGPbBerT00NMm9q0APPrXIpb0GKw28bbxKPeDk8Tk2vaI9
A1J7vGJXqD2mRh++eylxvMLVUr4bI68+Tf3kvNaThT7mXaw9pAQSvkAIez6ZVcq9
2PFaPiExjL0zzdU9QHfXvHv4kj4ugTa8QLUgPtrrOjwyv4O9SxxnviaxK71QQfu9
HnsGPR2Cp72cOsO8WMm0vJapfrzoBYO8qCouvDDx47yq4V686l0WvW2+vbsiHRs9
hicNPvKnDD4OSww9ApT9PcXpkD2ymq89s0uJPhJYIL11uAU+F25Ivve/Pj6CbJS9
4BcnPo250T1QeI48M5jivalzqT0zWU68pom+OvXtjL2ysM49Mz+3up3WOTzctA6+
qO0WvtlKEr6z4lC+SkXVPXHMib3CggY+8Jxgve83KD2bxe08xsczvFYE9bwkxKq8
di3QPFwWGL6dgfY9vUzYvS5uNz4TYEw9gqGMvW2o/j0q9YW+k1F0Putsfz0XV8U9
4I70PZ5F0jzjMA4+V7idPn+8zD0NMc4+/TlhvRBGGT7SyBu+dbiAvcYpLL0Ado67
nlWBPeBhvbs98ww9yq39vGDYuj0A3xs+yQigPQK9zrzfc4g8ewhtvFD6zT3F9AM+
/kL0PcpXT71g/3E7CObfvSa70b2bCdU9sNbcvb7ilT3kjqm9loiGvji9bT27ol6+
JNvKPYbBMbwaz4I9KlJWvZojRz0by3C9SbQfvtNjAL6gFtG9yWBKvI3Xfj21Siy9
AMyLvLjEMr2d+Y49VLG+PVwZR73CyiO9naXvvdGaSL7WBME8Dd/ou+PH7D31Gv49
mkn9OlaclDxzSBU8WY23PUr4mD3dfgM+fjQoPeXxET026c+9NSNHPW6Dr70H8xk9
MdKDvokXPj7jTV6+zkeRPSMgQb0N7f87GuWDveL+PT2z3km7WrLHvXMpQj2iGya9
gASxPeYX+TpkJgw9D6UsvWZ0XDxtzDY9eF4DPgY+07wwenw9g7o2PCHZtD1W4sC9
K9OAvRDSIb6oXyC+dv63vdYx1b2NfV6+ABxnus8bS75QH1M+6+K6vU245z1YrqK8
lv1uPgIEgz11Bg8+kiohPgcSHj7o7rU9gHg+vRaF+zyHDzK+I44LPRkGtr3ippG+
UwGzve7POr69Xha+wLVwvWbgpb3oDt48isGvvcT3tbwt+q07R7uQvQ0U1DstEs08
jZI4vUwfNT0lE04922juvQqnkb3K1oa+8paePE1X2rzp8Qw9lcqKveogxLy/Y6+9
wktBvZoOlL07qac9UpSdPZB7qz1FJB4+mX4BPVH5DrzNtpI74alJvmihDT4c/xC+
Ywr5PDVIpzy1ujK8+p+IPTTSJD2tKwq7RnHnvBrRi716bVA8Ddp3vkxJnL4KWi++
VY5qviixC77WmOm95OdDPp9eFL7jaFI+Eo5IPHohET7qvBE98/HevN7iKT1+QQ29
8CfwPa3ZI70i68k83yG+vdxnk72O2Km9u0YxvUqTFL7Grc89BgOtPdpEnr0Te7y9
ZdBAvVMG1Ds8Pwc96nEJPVqar70z4Vk9FdwVvn3csr2A4GM8o3QuviuLTT3wXWA9
PjUnvvNj6j1OSdm9pcQ/PUo9wD0yb7u9+ksoPgl2iL3tGLI8urvIPZMJ4jyK+Gk8
kxyzvCC2A75O71K+PkGJvEwyxr1N3wo8AL74PHJOHr2s0Ms7zvokPWufUb7TpmC9
szLnvSFypDzFt9C9whIoPnCImb1Wjf892NLavYIrxb2uHhQ9YKEBvqYIKr6A+di6
BTYvvsqsaLyqc9K9xgE0PQBGOzzc0QW9YrjkPVpnVDwGhDk9Wtt3PnYHFj0qfSg+
NISDPeAQNjz6XJW8YeaLPW3R7bs7l1I+Fz9APR1j1j1aqP+7fp53vXj5Dj5yK6O9
Std+PZKknLzmIlk9usqdPR5eI754aTs+HfB0vrngGD6VUK68lhMNvVDXoj0Ge5w9
NjlmPZX90z377QM9vL2BPcYELT4opbU89kMWPlIxiz3DoH+9yylTvcWLDb5j5BS9
0wmOvUCqFbtdhKA9RXcvvrU++j0aQvO7RweHPJ5XQz0zQto8mFOzvOBmhrxluIc9
8z1hvXoS+byjsJq9Gl+HvB1t072Di6g8ThwEPSGAFb4mGKO7ZqQfPvOJh75WWrs9
d6Ewvlpl1jzKJOo8XehnPV11Nz0tZqw9uwWkPIIZur2Q/lY9NsAuvlbTpTtWxMK9
XExJvabgdL2iAaQ9dUlFvFDlmrzjsvw9fV7EPfXuKj0iKQO9HR/PvVIn37xgycC9
24qqPIKSIr1Haa69il2MvpCogr32JBi+WnyPvT8gqTwYfCw9oxelPZWHFz3U2UE9
U0uruwtmSj29gZS9c7ibvTW8rr09y+68qOAwPfZxcT0rA1m9Rm6gPZ2nB752sXs7
xgUivo7wiT0Lhse9jR50ujuPLL170Aa+DcO6vLp9NLwGrse8BD4fPYvJC74rWR2+
nibtvPQ5Mr4K0nq8CJM2va7kBT1VBjW+HQRzvFpQHr5pusC8WViEvMk1pr0y4jC+
blTYveiUiL1N5G27hRCKPk0xOD0d1n4+QFjuPC3zZT7gN3091hhDPbsPUD0loZM8
+8hSvVXdIr1TWA++ytGEPT7gIb62c9S7VYDovTqm5DxwyQS+8stEPcbIlzysHIY9
7kg1vpVCzb0gTla9CGWBvc/xAj06Upi9rQ+rvIjry73jHey8AK5gO83WNb6Cvdo9
0BC2vVUczT3FsqG8rIZCPctU57xWJoK9oMHGO4jLgb2WjR+9hcERPX4lDr22f6O9
2H0rvdA8BT6QQnk9nrkAPjrFaDwtI0K9gAaOvZ03972iDpI92eyzvWbhmroukoY9
egDwvT9OPD6enhi9dd4dPbBQgLsa5fk6tBIIPf561T2F3SM9tjxdPTJSqTxyPqu9
k4FgPpn+qL0PKCQ+UL8Yve1jsLzrxzU9ui01O7pQCz1mloY95VY4vQ79zDxLYZM7
0MQnvb8DpD37xX892k68PHqH/D2IqJC9ahqVvEDLVr278wa9NlxKvcPxaT32eNy9
KHPVPaRmqr3GYhU9miEfPbPI5LkzcUG9cio0Pa0bi70uuAk+Vgyqu1OF7jzEW6Y9
LWzbO+YqdT12wBo+KMVjPoj/DrusGyC9sz+svXLes70yfYK9G9TXuyazg7wTGd68
TE6GPdNHlDygiYo9q7QZPdUZrD2Sgn29zspxPU5fi717W+09H/sVPeaBcz0H4IO9
gCalPZrK5LmUMrE9qgYcvcFtPD29nlC9S1pdPYW4nb0CEZk9XS9qvVZZ8jx6yLq9
KVEEPoB527p63QE+7TrNO/HhSj6mbIu9KgelPXjnwL3TlEC9HpAAPq1ad7yqN3i9
+hrvux0uyr1QMQy98/JhPSPa+j2RKRU9m8btPV5oCL1CsZG80OtWPH1gZDzaHQ28
YWmmveamPrwTwMg7M2u0u47ppD2aPfy6ms8QvAIDCT5gWKy+9rFUPv/9Mb6sLy8+
LySfPJ1LFL2dMGI904LIvWruBDzwUJG8JTGVvKrbqb1Guv28MLbFvb7KnD3CqN28
8iDNPYW8Xj3qTiY+k/FGPfAD3j2SO428kE74O2audb32mGW9JgpWva3QFb5AAGY9
MsqBvUi/HL3FHUG9Kn/pvUud+TyWaUG+qhzaO7ZJ671zyue9o6slvcqMzLxFm867
6oDMvAVSxzwe1ja+1rcmPh/oor3uJyM+ONxMvUAS9D3AsPQ70tLGOzsTmzyy8IC9
TY4PvT6tnr2wIgS+o7j7vb2XpL2i7rK9EhQ7vcUl6TtYhCS9lo+uPbD7Rr0WPRA9
KP3tPZotFD7K6+Y905dgPiLArr1RZzw+Pj8KPT/1Ez1mCoG7rmAHvVpTLL0LICW+
rSHiPKJ5Jj3So+A9uhd9PpPaCj5Uu5A9tYfRPWoeLrz/W7s9KsjjPBYStT32tZc9
sGGyvGo8Rz360tU8UtStPdquFbveplc9ZXkLvuxGGTy3uYe9HnW5vSFCubweFcK8
jWJrvQgyUTwG6nu9ADD0PG+XwrwAxpi9PLEbva6dGj0RAzY+LrS3PV4WcD2tVLG9
/uwJPBDqXD3tq2I8I1B0PeuWir01Uni9k6aSu/bIkb24Ox892ErBuzJ8lD0d/k+9
M9v5vGDcmLwugmS+TQZIuq6bRbzT7fm9cL1mPdC+LTwuzRC+bk4GPnahMj2WoTQ9
qOtxPao6Zzu7tk4884bvPWN0aT3uVtU8XN6UPUbt5b36y/o863nvvRBY1Tmqngy8
7eU4PSBR9z0ggB0+nsRJPen8mj1xuR69sx9bPX5wQb0N6LA9rf1IOzPlrj0eczY9
fKsVPZC5ZL2NHlW8jaHUPDXk3Dz6cpw9LY4VPZa3WD2buTY9AwEAvrrowTwraqC9
eOZPvP6dJL1mUTi7R8gIvjpsnLwgEQC+d24CPFC4Br23cBW900DIvQDuRrqmx967
rppGPEDRF7xqvgO+tuvvPDg5Dz2GZrA8w1khPoAw8Du2jqu9B0+cPJ9KIr6imK29
4gyyvaWdaD3Ed4e9kzdhPUn3oj3qC9E934IGvV3AZrzD3Qs9ejZzPL6nmz1uOYa8
EJadPdqVx73GWJM7QLtuPRQUBbzNWnI5YGeSvA12h724iyA9kx65vStWjjzuYjm+
lrEkvYCuE75NOWS8AyPRu0GbLr2llTK9gLJKuyDmY727Br284xacvT96t7zE2LE9
S/LDPRDV8T02C+87DRohPTYdU74bZco9GHYvvhqbBLwAAzE8YL3CPP3pFLxips89
CkQgvj6l2T2Z3pi9VL+bPRajJL6QtJW8WCYKvJiFsz1I7Dg9+143PTTjqj1J4pW9
ZseHPcYfa71DN0o9df9jvRp1f7xrk0S9ii5Mu1XlhDyIfKG9GaYpvRhaDr0tSL+9
5KkpPVi9DL4TZxQ+XVYsviOzgj6yxmO9CgmMPpC0Bb0LYzM+uqTQvKqtRz1Oiuu9
SxbYvHXpSb6gOfQ84snCvW5nQj1gLHi8wmkhPkpoHTy+k0E+hiywvfqW8zyltwu9
HghcvZz0o7v+fr697YVbPRsOtr0e+UU9Fp/iO3Wchz3yGMi8JsvmO8zStrw+2Ai9
+ifNvGsD7jwKkxM9hVGzPVqkMT4U4AA9iqa1PdpIybzhD468dh6fvadnir0g4JC7
5rB1vDqA0j2Gyp47kv+QPZbVD73Sd4u9sxRNvZ3MI7uoT/Q9wEXUPFVTXz17BXS9
v32WPS22ODzd5RO8LWQaPfo3ibuwRNA8X+cjPToQhLzp4oI97n5OveAtObzm+Ds7
0vqKvUfPijyKfTy99ap4PEA0Qz2D1+E7hiyOPXA+67yN9Go8+C2rPestMz1bRJY9
WgOHugY/A71t11s9lgZpvOutLz4Glai8hvD5PW11M7wGd8g9MwjkOsVhOj0NuEe7
LuBAvW5pSr2iHQ++G4AGPQPPp7uzdJe70w4cvdPg97taFWS8zVzAuK3QAj2Dyoy9
kMhyPUD2w71I9y893m4bvZUSF722gDM8ymw/vt9Whbwwdu29pKbLPUZHRr09aP69
oke0vFMreL1mUh46yk+LPYiRkb26UZ89MG69veJChbymeDq9EpU7vaIcjL0ur8K8
1NMHPQqhcj1jcRc9pkqqPZYaQL22KI0907juvUUoKz676/G9FjVEPtqMB75mSJc9
wuT9vPonnb3y9ke95rfgvfGsO77yZQG+8WUavl2rz73UJpA9UneivEScr7wqOlA9
8hyEvWWc8jtneKi888YivTEQsDzopbO9jrBqPUdahL3uM4Y9HkjEvMockD0+Tou9
rnKiPQYCbb0656o8EDQBPLiHgr0KpW+9mj+JvYYp6r0lTAc+KrbpvV1AS7w2rqE8
zNeMvWZ1pTw/dQW96I6xvSHmvDxoMWC9Ma8KveIWHb2iEXy9FjA9vbY/CLwLJ949
wNeWPMtJyj1mZ3K9Qx0LPl6SXL5to6c7nxE/vl3GtL0gNVS9OIsQveirMb3O7AE8
TdevPOLjgDw7JZm9HBhCvU7SmL1QCmI9FcGVvMv8CD3mFQk9AMl3uqiioTxdQSC8
oLg4PWbASLpCYS+9oQYWPBAy/rs2r5q9P1o7PXNePb1mJTA9ML+Eu2R6Hjze5Z88
olGsve698TwFNtu96vkZPSgQUT38mQQ8JmgJvXi+wrxthMW75jQjvZ1qVz00iL09
YmjjPR4sDz6s4qg9AhkoPss1xDuaNAM+W6CNPcUTwL2aS7K7SmApPXMJBD3aQn88
dg27vBjX+b3VxLW8vQzQPBVIhr3TFO08ZuXvvYAtdb1Jbga+hRXDPGIZFL0ikiK8
AuNtPTrrpz0NB149WODUPO9giz0cGx88dtKhvPjqSz0o+GY8alU5u5uosj1q+he+
iy5/PQMMEL5jb029VDQuPVsSkrw7bgC9HjK+vHwtFb1vjQC8touAvfBje7193Fe8
Yv7nvORlGL11U+e8YA4Fvcs6M71GGms91zyUPNQWyT0SKsM8dH49PvLys7z7x6Y9
fvanQAAAAAAQEJrAFCgzQQVVDEKrD2xBoFwHQvvc7cC+iRlBu28+wHZ/C0FS30W/
AKtAQQGnDkAIu7pAeo5wv54At0AiMYzATOknQc59ScFx2qVBjfzwwPMYjUHKGts/
aHEyQVm7IEDA7MlBIqsFP+YxRUE5eIJAgus6QdnCE8B4i4RBCTOXv+KvmkBzH1m/
fdQtQYqd978dbhhBQ39kwHOFsEAZ0CS/24sQQJ6uPcCG5WFBXS3qwIOK+0HxvUVA
jPYeQmhbCcCUAUZCtQGEwa1j/UEzHfhB1OKoQbqovEEm4Yo/1YmtwRrEFUHyoM/B
OjBTQe8+s8HLQixBsDgJv5gxEUHiMQhBluPqQWKVh0GV3bBBQH35QK38zUH9wKk/
qzXJQeM30D+m/oNBolEFwNWI1EFGKPO/XUfcQcL21b6r+6NBXTF7QACv8UHdpuxA
XncUQusPikALxCxCwjfCP5IjF0LgTGTA22nlQUKuOsETXaRB+g89wGnApkHwWFHB
n92VQTOGCkDSwhNCVpAYwGBSSELjJ0pAhDeSQuCa6EDTVVRCzS+yPgUpU0LnSpzA
R3kvQjpozcAPvBRCDnGtwLo0GkLdq4q/qCAWQnWPcj+47UNCs14PvgpgNEKqpvhA
ClkJQ10vB8ApbDpDUoOGwDJjV0PT9JbApm/jQ4JkE0PgnftD+I9zRJr+2cN80I5E
V1ZMxP6lHUQ8gqPDFjoOQ7PyZcMZhqdCV8YUw2iXZUKmGcHCbmctQirwmsIrdR9C
zgggw34TlEJyLkPDvalOQqM/2sJzB6ZBfVXKQfVhlsLOv4JCBvAMwupes0G7xpFB
+pFWQWm7LUEYTaxBwFTVQdqzDELVnt1BuQufQi3gUUIB88VChwmaQkvXlUJq0lZC
+hMVQ8UuWUK+z2RDzlQnQrWxDkN4Ux9DNzwgxApCzUOYNPTDJEzGQsKcocNBAoLB
wNkOwytbEkBIQJXDwXcVQJbldsNQ+4HAAxctw+b2JUB+5zHDZdpWwNEhzMNazpvB
rQgVxOqJUMK2XYrDYpKRwx6yAEPl0n7C0HbfQyL0hMPFo/5DAFRow2gzsEOvIgnD
i/FmQ6tDv8JuuLBCXhYKwqawA0PXxDzCulOBQk4NCcIOUopBvLVBwe69MkIW36rB
gho0QqYcqMFQvfVBtS9HweXwOUJNqsvBtkVlQmZJ0sGrJxpC7YJrwddIyUGV6kjB
BAGbQYZHUsHrpuhBCtySwfC4TkIwfdLBOpoVQqodlcHOWXhBYy/3wBLl4kF+coDB
tpelQVDoPMHGY4RBGj67wJsJUEHLbALB3qcYQZAM7MBcMS9BnPKgwCvZgkF/RyrB
Vy0dQQuZq8DFCg1BOqduwAB2XUEE5rTAg3XNQAtzbcAPHrZA2mRpwAXpCkEqB0PA
y/fOQIIx576jsMlAgpk3wMjJ2ED6TuHAwRebQBsg88DG5cJA0Sk0wFV6z0CC1VW/
IFVqQWV/LcD2C6JA8zMhPWtU6EANQoC/HO48QarZtcC6nBRBF52/wGD2Q0At42/A
fvmoQL4a7MBlG6hAJhplwEWkV0EOuNXA1qY6QSoRGMGVmpNAiO7MwHotmkBT7lPB
OYknwV7FLcK18Y/BCn4PwkUd9UEoicPBW+/BQVr3gcE78KDA6jhdv3OyrcDehXe/
3X0jvnC0gj6x+YhA7+AkvzSsJEGzniXAat/tQHaBAb81RF1AOhsawIeGH0BjTNjA
Vqh7vpavwD/t+ty/86PKPUtBv0Avx5k/yLvqQCjgdD9Kg/dAPugRQJNHiz/l5O4/
mAWSQFy6MsBosWlATzyivyGbGkBy/z3AekUyQGLOh76Sp/c/jXO2P/5pXUCrNes+
4ua5QK8QpsB7p88/MTcmwMCOm0BKU1y/6maNQJqBWL/uUJ4/Qj/Yv7CRWj96ZZi/
tdPmP0HeG0ATE5JAwN+kvm3E00BHnCvAy/cFQViTNMAKHUc/DCSJwMCyiT3nZY3A
WJX5QIhhPMBbp+xAfh+FwLkPK0BX/kXAvq03QIu5eMAqGSZAjmnjvybR0z8mvBk9
gFMCQBPiBMBAfwS+cKwywLqhrL9nPEe/S09+P8aWsL/7QKc/FT3Nvz2CkEDObYbA
mkNvQL6aJ79Af448/1sxP/PSQ7x726o/zNYaQPa5v77S+QNB+kMFwEKBikDStya/
6mUkQKaHGcBqEvJAKS01vzAFD0BG14y/w0bNPpiqKcDr5ndArmLAv1oFWEBlU+k/
guGHP7N4fTyFm7Q/1Y4mv+5Pj0ACX/K/JwmQP7BYxb9+S8s/yB5zv9Z0nT/ltlrA
TkLaP/DBZsAosVNAGvRswMyBE0CT59G/iphhPzaiMr+ulIlAeobOPjENG0Bnmhe/
267bP94xzb/nnAY/q0HFv86TOT9qsLu/kpANPw6/Bb/o3mw/KuoTPmKXCUB6IK29
tq28P3COY76eAvI/rnMRP/IrDkADTGc90ndcQG3E7b4rt10/bcdwvTf+CkAALZ0+
krfbP1346bxhgxRAJdA1wLVqXT9fMpu/eKBJP2v5Nb8LpSA/YzbnPlrgob0q5dw+
pT/BP1K4nr/lQ/c/LTGUve5ZA0CSPKM/3+auP4w1KT9hspg/+SmxPsa0Tz78kLO+
4pklQHFHpL/zkUhAzW8Hv8NZFEBuA8q+VUXeP61ucD72Wzk+rAeXPh30TT+waay+
MIKpva51wj6KQQQ/v3K4Pks4Nj9tug48Un+xPq71Pb/qKNI/kpeTvmZsO0Au+IG/
KvA8PwI5RL8gnRk8IOmevZ56mD+r1Te/azcWQCBc3L/17O0/7Y3gv1Zofj+CI/W+
dpQzQOp4wr+WZ8Q/Ok7NvyYKoz+LefK+hd/IPw3L3z6m6xdAw9zQPl2gPUANdH+/
oSQ6QBJLCMD6jQ9ASjspwMNxYT+wDcy/WOa0PyLm0j6W0HY/9ijWu8rINUCr/6g9
VvMZQKOVY71k8D4/UwhEv1qy774WrqK+Uya3vRvNsL/yaABAHX0jvR9jREDuEp2/
AI8kQPpF1b+KFGJA0vXKv6U7mEDdrbS+UK+BQMDVFL81vfI/i3VYv7YG+T9GJta+
X8MwQJoC3b9p3EBAoiCOvyoN5D/y/Cq/ZvfXPz4TZ7+Ss7E/6NLWvmIPiD+VMvi9
eGI3QA396L0VxrA/vsojvtLXXj+uSNq+Vb3zP/5lt74tMEJAawugv2QrDkDORxm/
VWcUP8NZdj6i8w9AE0a8v0hXEkCZLBfAKRCbPzIvi7/vzARAW4S8v8PPtT9aqx6/
EfszP8C+6T0o6F5AcymDv3bNeUDQx+m+LcZ9QPBcoj0laBZAXodKP9V/9T+OFAXA
/Ag6QO2f8L+YbgFAxRJOv9t8+D9F8zG/6EDRP2ZxTDwVIRBAuPOEvn32O0CfRqG+
TuUhQAzBoL7AfgtAjtMLv0WnKkB8wTy/ahQ6QAPflb/Jrz5AT4+ovwVnH0B+uqa+
Htq6QGgGn75vPoJABgzevqmLAUDmk1i/SxM8QMb68r4Ov4dAU1p7vioOhkAMVJm/
fPEwQMjfVr+F1TBAUtievk2zOkDiCc+9VdOYQOZUY7xT3VdAGoilPAZIO0AILeO+
uAjbQOm7IsC7cY5AMM64vzLaa0Ce56m/TumwQPjmFsB11sRANn0gwBN3uED6ls2/
R2VJQPBuy796PUNArPQNv0XfDUFnJL2/zWfSQH2tjL+mpbdBJQucwIVcwUEmI9fA
m4iiQZ1ndsA2PkhB2kkbv/VfLUK7fR5BNvy1QQoI7UJHLhTDnpUKQ5Ze8sIeL1ZC
Le8QwtZXKUFhvznBoM4QQLJQScFaYVJATY5PwR5kM0DAqVHBorQeQINE8cDtpE0/
DSDNwCDJmj9NlgjB9S30PxYAIcEVywlAbNgUwbCu9z+Oeu3AHfjcP21ay8COONU/
e5qgwFGLtT+8e7LA2e2DP/t77MBtBW4+OiV1wPMXdb2SgQPA+nUtPs10+L/RnUk/
XpPkvwethD9uu5O/ohiAPn3fLsAC4Jg+X1UkwNqfXj5ywNm/4ma+Pm7dCcAzJEE+
Am+xv4jLjD8eUwy/aTw9P0GSqr8D7V0+c9hyv5NN1zy9pSG/QM3ZPXLgBMCmavK7
z66tv/M9ib4wJDy/P/mQvRRCKr+aikO+PtKZvqqU5z6cmii+lV4XP43TIb6NotE9
3btQv7P3Mr750sm/ddemPszbAr8WsqY91bEVvx7PEL6xJZ+/dbjBvdcLM78CPjo+
fPu0vjHTNT5SRJ+/AE5qvGXdcr9+wwo+PeU2v3qQJT8as+W/2mWKPQIiAL+6kju+
SNmUvUWdgT6uZoq+i9RTP62W674qSVc/Igycv1b0Oz4joca/dudXvIhVCr8WOU49
Ts9RvydEC759nTq+0PaYvrqzrj63SZ0+FceAvmOCGj82QCW/Tc2uPdAMhr9uxxA/
SGlov2E3Hj/N9ZS+NfvbPqAJcz0yXw6+c6QQv2ZiMr+Lj1G/30Ucv+qD9r7QVmY+
3edevq0z0z5C3iq/nu+kPhDtGL/iaci+ghdWv1o9L7/GD0y/diPUvaV+Nr6FQr89
29sev24nGT++X4O+usA4PzeAtD0OXZo+9dqHvtPwlL5ztmA++SmWvn+dpb7gUQ++
Vmorv5AeRL5vSLy+szM7vFxdoL/RS7O+/cI8v9POjz3ybXq/oKZgvturpr9EFK0+
IOAZwLMFCb2y1KW/i+k/vncckL/da449+iOAvzZ3/j2VdEy+vXfwPR2zVL2TbVu9
gNZ8vkPonz5dJ3m/GNCPvd6imr8FO+m9wGe/vPPSvLzbf+I8PjIaPmt3z7wGQow+
IE1qPkY8rD6Gffs8qlA1PhYPFT6bm7++yzldPqy6Fb/O+qi+K6ASvo8Uw71eEPG+
d8lEvpVHlr1SxTi+Z9KcvShlbb6i3As+jVq/vjK/ND5KTPm+CLJevjCMe74/MC0+
9qORvpJDrj62qya+Jg5OPjKXRb5WzGs+ckqYPgOZ/r3YIk8+gUM3Po6rjb7VVuo+
x1Qzv1cxvD5gI6C+w3wWvZgxx76tcPC+4UKmvltbS77BqpW9zafnO/5xvr1ZU8k9
39kOPW2oXD4q2sS+lXDAvs3BO75Loly+dVA0vRRwkj5r9gm/QgxMPnIB9r6u6Rw+
P2kJPoq9Sj59RFm+EQk6Ppd/Gr+Gy88+XlJiv+y4Bj8WIZe+I0WEPHKfGj6YRjO+
vh0+vusqtrwzA1w5UjOZPuoN8jygwym9In+3vpKE3L0SxYG+g6cgPvukQj2gOx4+
CndTPcPo0r5TIo09ExT6vU0MnDt7J74+vaR3vpRjIT5jvSK/FqpKvmoDHL+jCDK+
5RnWvpp1dTwlVG2+AEAiuBhwyr6Ocg4+eySqvWPOZL4dcQe+WywbPqPWYT7mFTU/
mEySPr5wDD8IirU+Wv6bPpbhMj7lS3y+gjbJPuGxnL5VrJA+O5i+vPqp9r2NHek9
aupuvuMx3r1bDzU+BnWCvfXMej1OGxc+dPq1vW0vCL7mXSw+Ew8AvkAyPT4uaZy+
zlCJvkancT4iAwy+Gq6bPiDplL1VnfG+c0A8PD1fv76dgM8+qcaAPk27tDztvtQ+
pUu4PJNYnb4tepE+mHievgigWr0iUs29pe32vg2EL7344qq+ywuHvUGcAr6j5f08
5kJavRhxQr4TuB8+qqKevTjmjT1IHwI93TbnvlNA5r2TYNO+QkAXvYoUgr4WXFq8
6zUUvp2mdT4zJU+76h68PhsgbT3YG28+qlkgvZFoSD7efOY9DpWPvQGiAz/9iAC+
zt45vmhRe75yOhm/VUGGvvK7zL4mcgg+sJ/HvaZB4TzauD0+0yY8PuZOJT2SSTA9
ltYwvgqLsD4uOTQ+NDoAP1oQBT7quqM9ZZ2tPjb/fr6mn3s8ehuavnN4k7wR14Q8
kI3rvdIAuj5vcJ++pmbaPYrBjr2D2uS89kuTPIDKcb1b4DI+yBk4vjM6VD0uvcC9
WhuuPOK1nj3CTn49Lcxwvg7i/7zr1Ia+YIkiPXn9Cj4E9h2+0m1/PpWSVL0yVVE+
8K4Pvia2GT5T2+k7GOaaPWbr6zvFpAE+nL4WvUPmUb6aKGI7uoHRve44a77N8LW6
cCsSvVrOBz5+Q6u+zX/NvJ5Njb5yoYS+Fh82vsro/r31Lcy+5gE+uw1rGL0QsFW9
xqw5P1ZbK732guQ+sCDdPWrF5T1zGCk7VrK7PVugOrxuDFy+tf6+vWtOob5Y7FO+
3j0yPZNvL73b6ym8QDRZvtOiW7yYiwm+Xd13vuYQu70DwVS9Y07uu7h/i74Y7A2+
qBBLvpzKiT7IQYA9NjoSPk2NvbyVwja9hKi9PWPbMr6IbQU+WusiPgtCkD1RvoY+
dTGuPrkFPD6WuJg8poU4vdtwJLzQB+49vFCVPKje+r01+4G+CnGhPYJbQb4ziYe6
ClRnvhQ+Hb2Srje+toVcPEKSLL1Wa6S+qtilve2fB7/+1Za+aIwEvzviXL7Nkd2+
uk2vvUB6nb5Druy9xBtDvqZ5C72yUEe9CvobPmismLyicBM9nr9uPWY/Ub4uNaq9
MzY+OvraI76Mjse9uGWqvfAMtr3Orpc98OqhvVjwJz6DtN49MHEWPtCvXj370IS8
WHgXvZv2vr02LaQ9YPtUvJNxcr3FgYA9FWR6vgaTTjzGffa+6lMFvtWXi77N9hy+
u9ptPv36Kr6Ov54+UGQ3vZ7wJ75OWNO9Mq2UvUkZEr7WysS9nRMovZY3w70uaTE9
ZsgPvYbnr72G4ny+hrlQvq7EvL5F7CM+69Opvrak+zwq4Qa+oFf3Pbbr/TwUEJi8
SwrSvEvPN74VJAi+R7oHPHCp2b1rzCE+wMR/PG5n+71yaGE9b5xGPeh7KT1qJVW+
PoNtPIparr3GS8a9+LfVPXOcnz2E6ss9a8hzPYPK8T274zQ9W2TCvIN/bD54Ukk9
2FiyPTA8Bb0TeXy+rsZfvm6X/73eiDm9V/uRPlA2VL6SFJw+VXcnvvP4kjzNiWG9
OibBPVplqD2aQbW6Ay2rPUoZOb4eg5u+WtqWvdsgj73KSoQ9lTrUvaHMuj0OYp89
hJ8GPjPrTDw4kmG+lYybPSHYjb7I4M89QnhivtoqAz0j9Jy+wp4LPsvbx71dPSe9
1lekvdYSOz7GjCs+Y9DVPtiNOz4mOCY+WhU3vkqq2j0eaJK+B2I7Pq24ED34llo9
OEMaPjSTAj6gTd89U0dCPh0TRL1SvvW7OphYvpiMIb6IrDG9ivQJvm1t2rtaESe+
plxqvWUlAr4gjE49F/gCPs/+jj1CoTU+9ao9PDtczTxtKmU96oJavWKABD5aQ7u8
gyz9PCBQML3M5jW+jlXZPMKbor0Ukyw9s+LmOvJySzyoZiG9DvC3vPiiSr7dBmK+
LZhwvo2CW76SigG+AOUFuqrsx7zG66M8cgFMvuO2WT4YGYu+2uhkvPrLlrzyjQy+
SO/WPZA4472Vih2+RGaqvZsCSb7jhTc9esORPfu/cj1AD1Q8s6liO2Y2Yr69ZIg8
riJpvtQ3hj4j4WM9JnwyPlIIUb1PmDQ9NPcbvp1CUj2/MjM9IPl/vTbY3z1uyMy9
Sm5tPaA/xj2j77S8u1WBPUJ7VD21aQA9CBB+vn6uzr3e0py+7irPPtwLQ76ebeg+
NV3evZ0hyT3OUHW+NuLGPeVXX75YGgY9LdprvCrz0z0lppk+69ZRPeXBkz5jezg9
PkGmPIfaEb7aEgi9UzWsvamZBb77YQc+EF2nvaRJnz16mTq9A89evfggAj4Krvm9
FCqfPWqBkL34CAY8Ls1FvCM3+72IiIA9WEe4vaUPFL7+HRU+PSuBvvIehD02XdG8
Bjw4vE7IKD1gXVC+SCn1vc0jw70Z25c9EZrEvZ5DYD22Fye9A0ZlPv61pb1OoBU9
3ULbvTyhDD7TeuA9NZrwvdWHgT4isaS9YQuMPYd/RT2q3CS+KrAZPUWP5L0/Xxq+
SAoDvkp+hb7+dAa+U3oCvhq2mzwT0J29k1jMO/3quL1n+Ki9fjETvppzUr66CfQ9
Fii9O3U8+T2r7Z29Ir7GPf2AQr1iu1A99LEtPn7OFbzSMR+92kx8Po5fH76K2i0+
fzm0vcv6dj4lZOO99o6hPva4Kb37wyQ+tjlKvbahtT19F7i9AMzrPbDa6r4Iz7+8
E3ULv0B5sLyixIu9zrq0PWBwRz1j19U9uIulvLoxgD1gooc90km3vHKt0jxLHSQ9
7p/XvEMCXz79UdM9C8VKPfNE6L0S9mM9QIi0vDJ0hj1fUpI9zajuu1v8Zb6I4wQ9
pLooPQb85D1SfjM+kJXEvANWc7zazOe8OmMXvaiBP71lcqC7CEpVvQuqsD0dINa6
UYCEPcoKOz6WgJG9xqixPI1lLr7qxiy+CxbSvVdzFr6ObAU8gm15vRVKHj7l7XO9
RdPrPRUyMb0HI6s8BRy0PPEjoz0OeI48mI7rPRJwGT1UfRW9augCPoqfzryeVzM+
MqUrPrLLCj2FUFo9QDESPf07ar4axkk7mI4ovjMieL0+HMk9pjIYvo2RvzqwbyC+
sOGOvA2+2r0mULQ8zURFvnqK+zuZZqm+FQ+SvcKiCL6Vmga8kSOkvYAIbz4FmwG9
x9KOPntbXj4+Xv49UpxJPtfmNz3hMsm98xsIPNa+5rwmiiu+YhWZParYs72DCC08
rNsQPFCmar0lVlg9K4iVvJSTh7yqsdG928YevuAz1LwYHi6+S5zwPVWu2b0FkPA9
9qF/vmMz+D2Oro29Td8ovYVV0z0Tujs+20DcvHiWKT1g9Zg8QgDXPP0AwDyAmeE6
eSAJPtZApT1gmda7A8OHPmCAPzyxwjc+mrS0vKdJCD2HXDe8Ou0iPa47AD1KXK88
DhcTvSO82bwb7Jq9Oinevc3VPbv1zwC+D1CaPDCdqz0rn0g+Vy0NPspikD2qTKO+
MUU7Pp5Hh76b1rK7dlCEvSFKLr7WidK9TgqJPdKCP70FD9u9+v/tvT2kXDwKThs9
IC2OvGzaoT3utxa9spcaviYUZDvtbJS9IFgTPZrUw7sTarI9Azddvmbpoj1Vkaq+
sIZvPTXtmr5SKq086hoZvePqLj2seqU9B4k0vSrgZT2KQIu8rusMvQ9KHT59Q0y9
QgtiPlCLQz2b5C8++lcmPld2Fj5l2Eo9N5O8Pafgqb11+QE9RsMEvlaERz2eifW9
haAEPiU8cL2q6Sk+EJxgvcvOWT3dmK+9rclRPc/2tz3+/Ay9ThJEPSpPq7xwLXc8
oRGjvdM/KLxVZMu88zPavOLEHj0Y5ti9sq+OPT6IFrytAW49Em3hPEAgHz6j+OS9
rV2fPBYBxr07ti69pnXBvCrBAT6aRBi+dMOxPl6suLw9BbG9di2CPXOZ3L2lszy9
nQzAPaJChb2+u9o9yo8JvdrsmDulYQm+Ud8RvrWXIL4bQ3m8Dpw7PbIOHD2yEZi8
ujrwPTXgT70EZ7o9Cj8AvnpdXb1KB+29gkymvRBrGr72sgs9PUG8PE7t3D2b6ZA9
gOuBvaREkbwoQvy8srCLvcZ1fL0CWfm99M4bPcPr6L1gkIs9cGJxPcWZ8b0Fww49
gcVGviOCnzszIb48mHvWvbMqd73MMTu+DrKXvV3uRr2rt8Q8E31rvYMZHrzjamY9
oGRUPXc1LT1gDcQ9msiHOoXvJjywe387EoBPvUOmJb2r7N68cLsOvgouPT37qXm9
KiAKPTXqZT0NCBC9YnqkvUbKn73TBO+9A6fyvWhmnTzw3/K8va68vWlvNz2djck7
uHmuvS1Nmzra+Rm++wwyPV156T3+rYo94rCDPkccuD0vToI+kq6gPX6LSj5ODmm8
TvnLPSbxqbwJUy29s6NSvPDsfr3Tn4K9PWJ6vefsvL3KQSi+Yo2DPKadJz2qRV8+
QIb0O18isT3DEjk94TggvYBp2D2mCuC8w7arPRAbaDz9UA48cqPJPV1feT30Qg4+
xshkvEYnyj1m9ge7fG6HPbMm0DyNqBI+pm5GPYWKjr2NDkS9xUW8vYEBJb6m5f+9
Xvl6vVivNr19iIi9qu+CPF05Hr65C7i9pk2mPGVLMb5MWIa8uHitvAikgLzLLZu9
gXrBvFK9yr1W5o69RgW7uj2+67xWX+W9b8WOPFTqCj1ge/u7cNpIvdVioj2qpX89
5crtvHXqVzxOd5A8kwHCvfSNuz1I7QQ8ax4CPOL3z7wm74i80LnQPECB1T1zH1k8
Gnz4vW5CUr3dpe29sFguvlfEn73iAn28AxsxvOtFgD0gz+o8YKwMvAapET7t8xk8
FlptPm6hhj2sfDy9HBDJvMatCr1+7jy9BoSkvfBi2T2wgV2+0/nSPYLZmb3dZ8c9
81bkO0fvsjxnUaM95IhBvF51ob22Lye+Sxa6vKILJL6A3j27v4IfvmDk9Tw+Jj++
NYwEPjYQRD0zw126Hk88PS90r72feSA90MApve1ULjzzSVq8njMDPT5xyr3XobA8
9qXzvNZx97wdhty8QCWcvAV+kz2wPKs9XuSCPU2Zjj0a3S86AkJgvda4Pb1txhq+
aqO7Pfadwr2LstI9upvMvXulvTxYGFc94xdHvFI5NLyaFuc7gnD1vfPzYD1AF5q9
A8r0PEZuebytIi27GqVgvRjN6rwtVHW9y4bhvBBNQDxA5n+7cHYmPH44eL2UCpC8
0hOHvX0B0TsGOD875I1Jvh7YgT0q7du99hFlPAbxXD1ZbhU+RkcWPtlBEz7mX4s7
rxIePVhMLzwmSXc8i9BMvcPC5j22EO09cxQ+PZqGALzyrdm9rXTku+MO071ma2s9
O/SavIu8vzyiut+949j7vEThNL55NAG91Uk2vkZyTT02Vvy9DcS+vHsk+72GUhY9
4IOAvma2k7tTkl2+aJurvX5Yo7wdW4a9s+70PaDjTDzOLlo95q1HPSDYp71NXIo9
3TnvvG3S3D1dFP475JswPWWArLxuPAy96oKnuwMpgLw+3DE9MLwFu4BiJj0R0wo9
KkvePAtOj72KOng9TZ4ZvWAI3jyVZh69ysYNvduwmrzAPfi9zjutvb78HD0qhj++
LvEKPlUHyr3GGWU9fleKvXxbAz32IX496u6PvGYEVz0m6lS7XZQjPaqG1zwW0sk9
8K0ePaEpuj0zRtI90B9rPap8PDum5iU8mhDnvM5SED24wu48ZTIuPePfkz0qfxg9
7pJqPV711D2mTQA86laKPc3hJDzhFYg9aseUvf0k/7wyw2e9JVlZvM+DLr1ipQs9
qIVyPFUmrD0A8Lm9kUu/PChbGL2aASa7zZy7PZ1uKD5aVSM7zTzeOX6ilr1gTZ29
AN7yvSK3q7366qC9gzGFvdNFrbz21Va9BmKAvItHKLsAk5a7th9kPUWxcL36qfe8
UCXlPA56vbzinbI9lmk5vWNVQTz2UUq9HvjGPMC5fzt+mpu9c5Z0vUW6Xr7qAeY8
ANStvYvc4zz22Z+9vc1JvSaayjzwpEw9rsYUPabF7Do+Qqm8Rh2nvWgsfD0GSt68
g/GgPQM9Tj3+LhM92ziIPAe6NT0TDnM9zX2gvY4VQLyRAyo91sOnvR1x9z2gXbu7
62+RO3oZRDxkhoi8Z12SvYYyNzpQJsM7M2THOhlvuD3jUye8i+SfPUh5KrvL9TM9
3pcbPchkDjwD24M9E5RmPfjCiD0iO5U97fjpPMqZPT3vnkw8anYEPY8ynjyK0Kg8
E1iDvSCm3jpYFxO9SvVLvUPKOb1mYQW9BMqOvSaQxLonf8Y8VfHnPOYzcLsIPpM9
oN6jvbr3mTyyS4+7o9NpPX5ivLwNq0G7InY6Pac0Ab02eLq8DQLevIOuAL0dq867
4uwBvTAeZDtoCXO91soMPeZ5RL3Sl+w9gMW4Ojy7Ez79UbU9vti/Pb2hzD36FaS9
ozbgPD59l72ylmm9nYvlvTupD71hnyi9FtKpvbpDwr3zYCE7vpQMvcsyCDzy7sK9
HZy1vQ3NF7qioTy+kNG2PVPcrrs1wB2+P+7APXHIEr4ag3Q8ZhbuuisqGT3uzoA9
zQtEvaYdZbtgVg+75QEHPKAoVD064Na8VvZaPGbIxLz5GhG9aU6qPIzBsbxCxpM9
GPlLPeASDD7Ny189ti3ePYcwoz0u/jE94ud4PeZohT2JqYw8xs/WPR4ygL2NPDW8
00bTvSMPdL0zJo66GNV8vbp+Ur1qndE81KkavWpSVD17H+28/i+avAvoA75gzau8
y71NvsaDHT7TR7M7mGdtPS5Iwz1+giE9fzyQPYocUj1IdG+9sk2HOo4DybxP1wW8
A0e0POsjYj2aJUC9aJiDvaBcmLvwOZ29PSxVPW3lULwmOpi8ayzoveA8Cr3yy6G9
BcoVvWu0cLzpIDq9MFbHu2N2i7xmxow9ClsAvrqpwr2UVjK+xvDVvFXKkL1m7cI8
mmBfPKNIAzweQYQ8HgoFvdZLNj2NyOi8L58OPYhezjzJdCs8RmHBPYokJTwfqa88
6+CqvP3f/bzmZdO8Wu/NvAYsvbtCN4E9wIngO3rbDzyOl4k8FmKWvfpmjTtMTBG9
TbqoOlNukDyw6V69ELHAvGYOkzw6Zxk8B/GnPd06BT0qWIe9ivotPR1UnL2S/yA+
wy7fvLIVNz4F5cS8CD/qPZvLLT0aCqA9aDC2PFI2rL3TSMK8VqG+vfb5tbtY7Ko9
3ukmvQ/eiT2iC3U7UiQku31Gtr3WWuy8hOOnvWubXj0iSpG9MscpPRQnoDxuroI9
TY8JOyNStzzgIdq9ZZPJPDrtPLwMaBo+/8yvPNomyj0Fw2a89snTPWaffLtepKg9
XgJVPcMvlz0AXzE9tiqcPP4xZzzQi6G84GOruws8ND16crC8hkZbPGZt0byGYo+9
Yz13vAIC7b343kq8cmK9vIhHVD2bFwI9MmelPZovRLyoEJe8jl4nvDaPUDxT5dY8
kt5RvcKxojvuf6W94u+BvaA3B72Qpo28FgZDvW67jb2Awq28S5OsvcCJcb2f6bK8
yK7hPTtzWb3tlQ09A89rvW80lr1tOdO76snSvWOQ0ry7xPm9uq6XvMjtmr0znmU7
XeTUu4Iupb0+0aM9FeMuvWPb1j1tnO28jQBWPL6BHr0NUDg7dqDHu5CmAr15Ggm9
rWQ8PRMmdLsEvwY+NX8VvXgCiby1EVi9+YAzvcrrDr3i98U97Vd0vW2adz1g4+E9
6ol5PTZmDD5qu+I8AGPeu3WkPj0YMze88L4RPMbMLb0VYfK8xh59PTNH9D1gpVi8
fh15vG5UZz328iq9VhqEPUAGp737Odc8FjobvV4YAD3aghK8ghzKPPnjprwAsHa5
BsCpvfDd2byGTdC9g3tYvPAwXjy+o5+8Izl2PVLLHL1ufmq7oxdEPLnMr72773c9
PB4JvRIjVb2mIji89S5BvPSEKb0uT1q8443RvW7IJ7z6rra93szPPXiF1r0D2FI9
NqG2vTNLTb2jbdQ8jgdIPcXsHD3uzhS9ClbNPM6qPz3At9y60l5YPIpjBbwATXs8
ZRVnvTU/RDyK//66S4rGvKwCNT17SLg89R5ZPcLZZLxL5jc9FcgHvbwewT1mZt+4
2q+GPcqOXD2Ngvm6mvnCN5CYVL26csi8JeKPvbMiXbu14pq9fUzRPJ7bKL79x7A8
GrdMvep3fr2Wrvs7enh/vS3WEz2GSLY8xkFoPJBa7jxtAQ69vEa0vHk3Bb1W04i8
xRLbvWB1oT1+b0g9yEG5PcLcIbx9GZA9VIyqPwAAAACV5FhBmv1ZwWLlHUAQOpxB
ILIxQmjJI0EkHsFBz/WoQFu6SEGgRXRASguAwb4QjED1bqvBzSZUvk5TK8HzuY6+
ZkswwGabtz/DyPG//kwev6VFRMCjsnw/g0WgP0czqr/tcXZAzTZ/vsYxRUHSdLTA
j+GCQd0Z/sBFz2xBJlQ+v9D198Aqf1pAgEvcwM3VosFOvkzBdcWswfLJDcFZ4IHB
xHWWQHZGmcEGfz1Bnq4BQV5GFMFlVcVAvfF7wb9LC0DCT0HBzdC4Qdrzg8F9BO/A
QMjYwFZ+K8HqD8hAnjqVQFLiJkBLxQBAYJvTP2xRLD8mK22/u/J3v4oywb62ulfA
18cLQIJA88BTJ9K/yawCvxRKH8B2SI2/aWRJwAOsGL4FHbq/2NgqP6Y0oT/wVM8/
4H8Cv41yyT9qmf6+MjF3vzOGoT/Fye2/8c6JPxlCTD8NlXA+m0RSPh0NZj9IBHXA
RjP2PkC/HL+AYUG8DU93v6EBQUC4Qx/AExuMQP3BS7+K2MZAD+i9wCVtCMC+v97A
0EA+wJiG0sCGi68/2NoKwAr1XkANqpe/0rt2P5nkIr/Np1i+QHGXvp0F4z8zHcY/
OkYVv+yJO7/0dak+Js9rv67Pyj5a1aa/89f/P7NuIMCibRZAhzgdwOlHIkCwREm/
QrcEQRAGB0Bqyu9A4ItYQSMEmsBewYdBzlAJwcOF70BzMWLA0SKgv0LBMcDqIZy/
1mvav9nDiL5NZ148C6qAPwiofL++2wLAsP67PzoWTcCG2rlBhU+FQRpXQEHuZJlA
fCS3QXUbKsJ+q+VBzarIwUoYKEFCDaU+S0+1QH+dN7/l9g9BwBlJwLv4LUHw5QfA
zd79QfgmvcDAWbTA03PvQNiddMLSHK7BbvaiwWbQe8FeTYnAn78XwTJgrz/9ZhfB
5mouwKrw/0CfIEPA9VfTPi2+IcDzd9A8roFrv2GnEb9rcCrA+vg4v7iAEb/925y+
6Bd9Pk7/bb/4wGc/anLBv0YIT7wrG7m/1ipcvxpBXL9tS4A9sF6Nv6oJtT6eNpu/
ugHVP8jV0b8ZJB5A0rpHv4EVPUCNdoa/pjaJQLT7C8CecCJAOucVwIKSMkCoyn7A
0p+fP6tj2b+lyW0/iNwFv0zcwj/WqwHAhdH7P5IMD8CLVdk/cyHWv5B6EkDvb6m/
GxAbQOv1XcCw1sw/QsEYwACVQD/IYYm/UkaFP37PAb+J+hJAuNAiwLOya0CyLbvA
jXFxQENYc8AqxdQ/+0bVv8sWgEDutUnAtkJYQK4yW8C12bw/h24lwGHyxz9KHt+/
au7CP0WGxb/NXOk/A+Phvyrud0AGi5HAaR0tQPpFG8BqRhVAkj8KwLUicEDgnXTA
wPDsP7roBMAHzQhA1rr3v6V8ZEDfbUvAPe5JQPkSEMATsyZADoIowKoYqEDgn2/A
wWW0QK8Kj8C6051ALjmNwOaW6UD2odPA8l4hQSroEcGGHY5A1TV2wNqdrkCMJqzA
ej46QXJbFMGedzNBm/AJwWj7F0H6ZgrBAnZhQXb1NMGFZ4pBxhxEwdAO+0H4Tt3B
ChfaQUaBpsHjG5NBxQRuwboBGULr87HB/zSbQmRgS8JOGhNDDFavwmRsJkQP8iXD
K33KQ6VuacIP2sDC1XAdQzWV9cJCOq1CYKBmwmScOkJ6LfjBE9fmQTAohcK2yWNC
/587wlYKE0Jh6ojBqvc/QQuV2MHupaFB8cs3wdWIBkGz757BQ/1cQY6FxsGZyoRB
Qo4rwQh470AjweTAI/7BQJ2sasB3cjJAIuoBweLPxkCqzQbBhSDAQBB21sBKu6RA
emPFwNNlgkCahbjAYc2HQPqIscDr81lA5Asowf9hy0Bee+rAkRqVQBK+LMEwUsNA
inoPwSSRokCq167AM31aQPPm6sC3YYxAaL1VwWty6kByA37BZNsFQYV/SMFSZ95A
ehx1wW89DUFG5TLBIwXcQJvxC8G7ZYxA0EuXwS8MKEG4Fq7BkEpJQerQUMH2u/VA
DFkfwRPTwkDeWwHBcr2TQKusvMCTD29ALnSrwf7fPEEO+ojBMnUOQWrRPcEFq7ZA
3sNHwbMG6kBPnMbBLuA2QcuxSsJhf8RBjnhpwv2n4UGom1fCCiWCQaZfX8ID7JVC
RhCuQRPUAEEeA0JDevnuwWDgnULGsFTAxBA2QhcPycHzJXRCIgbmwQ3//EGHVEjB
+f4/QZPfu8Ca2ntB8svMwH3KZkGV2NPAQt4rQaY+j8CFabpA6xcGwMJde0Hrb+HA
poCiQCPdH8BdcqNAA6AYwNLrJkFOGYXA4bkpQQs5mMAFAzNBVm+4wPj3+UBcuEDA
Od+FQKq4378SG7ZA4fQFwLP6dkAWjb6/FuI7QNytuL/6Zds/gixMvxHZvT+d35u/
OjiMP5NSkL/kMEA/quNkv8Py/z/liYG/RSDIP5cUL7/OavA/om9rv/5WsD8D0EC/
brAhQFAFer841K8/INbuvrr0/z9K6BS/C648QI1KZL/TiUdAEB/6vrvYsD/A2Ks9
+oloP1DB8D3SKr8/AFlYPiPSXT9CsyG/AeSPP6uICr82DvQ/swUhu03lUUBcJKC+
IiPhPzb7Jb8qyY0/IkONvubUlj+ADRC/ygbxP3J0p78L2d4/m+VovwDKiT/r0cS+
k9OTP9r6C75Q+50+E1ygPeNY6j7dVls+rilFPkPk372+kmA+DRTlvlmqKz/0nwi+
o9fyPs0bdrvSfiO+M+HXvHqPfj5eNqe9BbCxPgn5wr0+WD8+SmmBvSsKRz+SjB69
inGHP0ItxD7yKyU/p2ShPiJEOT/Y/WC+5vH5PjNJJL+K21E/2gM7v7BHTj/aj5i+
mJ8bP3onSL79GY0/Ze+9vdi4xT+I57a+NqRlPzIt5b00eY8/DiLYvha0Nj8uLq6+
8imLPl1YIb3qW80+8fIsv0W9BT+BK5C+hVN7PybgKr5dCgo/2CDUvXB6Xz5VjJi9
DiGMP3j8/r55m0c/+1G7voWrdT8+Nek94Me2P60PKD4NB+g/+9V6v8X5sj/3v4K/
I4fzPru59b7C96A+yNE9PiuYqj27b5E9WmM/PwZQEr8G6iw/zdPLvGoNd71LIZY+
TrqzPTAsz71TvG0+gOpmPTaHjj2YaLy8foALP+C3eL7eu4k+7R6cvCCA/z3GRJS8
dQnnPWTcxr1yjJC+WloUvmDMg74rN3O+DOc+vmZ/ZjzDc74+PvYzvbMxdT6qLda9
hWchPsrKbj0AJeU+XE8OP+hUTT+TwCQ9UggsvybhQT4eJY0+FkqrPsthPz9geE4+
6rmnvjX1EL/Txu48MuwAv+2piT+g6jw+E5jNPnPI5rz2tci9LsOFvsgeXT4hEza+
9qssPppg3Dvwc+E+rvkCPi5lEj9QWAa8ShMdPtN7k70ezI8+RibYvTMCfz5QXYO+
bJ2wPvo7O76GmsE+MlqJvq7OAD14+H2+O7dQPh2PBT7saAw/W/yfPaTZnD5jI6S9
BvEHPvhH1T2ALg47wXILP+Ujdj4ojMw+Ava7PmFFmD2i/QM+5xDJvuso8j2Wnoa+
81+fPiXQI76W4JM+nTZwvjp11T5GyQq8buiBP1UUoT5ee60++2u9vR72Aj57/DS9
ltQcPXAnEL1I1ng+qlJJPmrOhz6HPZ0+HQRWPhbqvjy9cUK9k3lqvtCrjby2/Qm+
c36FPMZCOL1AhxG+Yhczv67paT3mcw6/8jdJPt2VqL5uQNw99k6hvTL7QL72PnS+
c0IVvxoCfT5NuGC/2pa+P2CvGT8u/SVAuCbfP1qEBL0aUIE//oO1vkYflTxggCU9
asBjvR/EsD5T6w4+tdApP+D7O77dHeU+9Tq5PjMLiTw5pZA+xmn8PnYvgb7q18k+
gOLmPmMvfb4+olE/St+0vT2SWD/Owca++8ykPif7Gr617eS9KxY3Phq8Oj42AVu9
uyaZPlwrjb6S6Ys+Z10Vvur2mj0Oc7S9ecQCPmhM6j3CdZ+9Q7zXvd7i+r2DH/U9
wEDePnNa3z2ALew+ENv9vX44qT4eYl+9+wtKPuaLzL0K4fE8mxILPphyuz0AMaG6
NUlHPtMgwb249xa95on1POXw+r6Il1s+4Jl4vq+WHj7yZG09KrXUPeldtD32his+
Osu8PYjFNzyWn+I9EhNmvl3ni76byJO+av8qPpMM1j0BeUI+6WylPkYBFL6itYY9
tT6jPRi80r2V2ss9voYmvQ3JDbyPYyc+KWYrvb1ADD1w1RU+QCj5PfaZ9b52nI8+
456svj3TFb0GDQQ/XhESvoZRzT0OCpS+Fp50vh0G772LUHi+ypbIvsInTL1f5LC+
6itxvhDNB75OXKK90n6evgIHEj7SKpw9cXsoPpOgoj7tKUY8GmKBO+bfxzxC9UW9
7UnevdaO0T3mvpO9C58AvZXidz08VIm9s5+lvcPnpTzyO5O+3tuTPubtT762GVS9
cn6sPToguzqfyMw9PGlGPYW7hr59qtc9Niy7vaNMwr3jdG6+l6IAvhZL0b0V+KG8
szTEPK3X8D2vjym9MtWRu7NN6ztGYb6+s/BKPFNg075JRLm+jTKEvDbng70KZlq+
DvsHPqbUM74yfW++vvWrPT71Jb5Wp8u9rfvPvKqABr4JwzY9tag6vmUnBj7ldAw8
E+rqPaIHCz5FSxw96CQWPnlPgL3Vn2C+QsCDvohlYb5ebIC+V1y7PT5zRr7zZ6g+
APH/O9rGpz3zx1A++oE0vhKJFT6iYDu9lWWWPgtqVj3ae4K9PnLMvo5l0T7T92e+
GdunPaZkUr4l7Tq+vWsSvIhyR7y92nG9xkTMPZqKmT2DjwY+g5LNvQYZmz0KvQK+
O7KgPUwPtT3Z8oA+QzXavdvp3j1gPz694vKZvJfISb1dpvc8EPdhvt4CfDygl+O+
2yhXPjkkqb7aIxC9noQGvjpkcL6YAQ2+TuOjPUQCRj4WQAQ+/QFYO1C/e72goc+9
4dCQvlC4Dz49t1y+w4RzPrE/hD06anG+DcqMPkS+KD7YVoI+klfWPiMzmDwqZ04+
SCW2vQom+z080iC9mYWEPLjekz1gltg89kR2vZXdbT4Cz6+9yqKhPgq+yD2amPS9
kib+vQ028r3DRV++AJpevoobb74rYzA+SjuFPJTEtT2Oe78+osfnvd9oAD6NrkW+
Blkkvvp8uj34Nba9c35mvrUPVz5TDcW9httOPvNiTzwrhoM+aAkRPqQiwj3NAWE6
E2UuPtCK4ry2+80+oGP3PdE8KT4kKD8+szucPqYBDz7uMGS+0MpsPkoDYz25Gq8+
0yliPrYsBD8Hp6k+/3mJPgWYnj42Y3y9NyMAPi7+Lj3WCIS+vS77PaBXlL5agUC8
MPzcPW5rkr1WnEM9jeZFvvmbSr5AwU69wJm2vB4GCb4mvKw+Fv8PvnabeD5bvnO+
vgNFPtAFP73+ZaA9wN9MPnII2D1WU2Y+NtMsPs9cQjzGCMI9jubDvTTJLz7q33C+
TUMcPlUWRbwy6gM+y+3XPTjig75WTdO9kB0jv8kMCj7C1jm9QJpqPrWxOT2QJoc9
hiosPhXtl71IkWc9PVZrvdbXJj7uOdG9snOBPMAitL2wOHC+6C+DvbMqqL2bDCy9
9lGmPVa+/r3xHy6+u8QavhjxHL5Et5S8Az1UvOSQhb1l5eS928AHvRJqAb7YXQU9
EsiPvUliFb4NWhI+6ji5vk27x7swcn++1pNbuyXV/bzTNS0+Q6QEvrVkED58gqw+
sCWMu1I6LT6QeKO9o164vZzknr0WQCi97HbGPXYwCb21Z5g+oh06vng7kD3meMc8
2LsFPbtpDL3eJf+8ZoCZvW3usbwAMFw6JLOpvjUXFD4dQea+yYtEPszps73m7qg6
+zncPZQJhT7+ZFa98LHRPSdyJr4Wpcm8+NyivmaR7z0ggUK+oo8HvpX7srwyI3O+
7vPcPSqTOr6I0vk9gI04PFOVqLzNrV07Zlh/u/bMwLxAqqY93V4bO9bwWT310YI+
5p5ZPhrPxDu+9tA9hfAPvRZUb7zrsyA91mbqPUhMuj1UHL891rmKvOIUtT2q6gg+
jqQxvhnNDD6yHX88ZpcFOrK6iT7r/g0+Tg2LPVwpHT6ov4S+nu8PvT40Rr4MJo29
4lYEPhJUuL2GFpM+LoBBvWUaTLzaVva94MaCPABydr0ybB0+TVKnvM2qqj1zDEe9
8hlTvR6Ufb2G8Aw9ygpevX5qkbzFTh0+g2rQu+qqDz6jRw4+1quFO/5KCD1SCak9
gpLIPUKLCb4rYW29ysYBPjzMjT16ly0+IIHUOzOCvTw+nty8RohbvgMthbufcKy9
0NCgvYXFtD322hS+LdHhPHHjQj51sYs9turbvJohIL4xqEs91vWcPaDu4rxtXDM+
s9rjPUyGAD4tjbM8PIMIPjLjMrseMkk+lic9PriPGz4AWNk98JPovS4SRb4HZwq+
RmQtvkovqT37VvC9umx6vQpTnD36fri8hedDPh1IDj51xfU9s6fvPdnosz0dTWi9
ba10PAh/JT1+FRA+PszlPeZRuDz0XhI+NXo2vZ6DLD5FzBe+4p6UPRbOKDzNFks9
zOubPUWFcr0UHga9zUf1uc3JZbysRDS902RfPT+CNL3qAR6+gA0NO/A8QbvDWtK8
k0bZPbqFd7wutxO+tQg1PgrEarxtoWs+NpBzPGb3uD1lUSc+7WMfPkM2/j2a9UM+
iABbPQquSz1o8wI+oN1wPR0izLxm2i88M4N3OmUjb71Cj0U+cnMUvmYUWr2g+QO8
rp44vsnCDr1i+VO8Dt16PdvOjj39a2Y8XqySPe3mhD2zxk095BeKPS1QcD1S7Nq8
FJENPga0TLvKTow8AwPaPetSIL4qxQ4+WJjZvYmzpz1lSzC9XaAKPtNHxb1oexk+
Ri92vnGkFj4vNaK+JOtIPWYsxDxb4PG9eLcNPdfYQz3OxUq+zlgIvbJBK77GCLk7
lQFpvqY6ur1huIi+AACeugugs717bgK9+MQHPeZsrL0nZQ28L2UFvvZd0r2g0nq8
u1QePb1tvT1auoG9noe2PL7gQ73E5wI+GHwgvfCx3T243zc9XV8iPFcDpj1KMZ89
IVmjvMVnqT1MD6e9PhUSPoUgXL163kc8BZADPYdgEb2OuIW802UjviCz7rwK0Ga+
1YpRPY5v0r2y06+9hWZZvWoy2L1SzN+9Jobcu0xUtb2mE3K8RcPQvRMrCb6tYQi+
7vL4PQtbBb4yJoo9zUFivCUjszykgci9Jm7uvMrdJLzeS4K+u1OGvmAVR762cKK+
d7SZvbPbML2WYAq93qzUPPZrJL6LFli9LfA5vqajpr26Yx2+YjGyPRqRfro2jWU8
vpsUPbICg71Anx+9vZJfvaGII72Qxc+9YtuAvX1LQ779YIW9SNQTvSQwB75eV0a9
gIsKO9EJnT0d49M8wBHMPFpbCD6QJvG8I6xoPQJpLL7Aheu8Wu1SPDhRtT2FAt49
xO0ZPYlDj72+K+M8XfO0PNYK6jv83Rk+5tisvU67B76NfiK+bZdcvotyc7x66u29
wyksPK6QljuqDJ494olAveCmjDxqBVa805lBPFppNj6j5jU9s1dyPApifL2twZW9
zUNHu4OWPb6gcyE9JEeRvaVP/j0QeJC743BovDBmbLzd4Oq9ANPfPH4TY701QWY8
QAWOvTrTBLwaesC9m3nhvC6xHb664Z69w7qYvftKRT3boJS9i7s1vZpRYbplgrK9
QNSnPVCpNz1838C8wq+dOzIBTT2i7Xi96nAVu4Oghr18G4y9CLlOPfie/Dvb7SW9
moNxu1ftmz0spC2+tkmoPQ2+CrxUW0K9ZtN6vZoM+jp9u6S8CnxbvE72OD26udY8
rZjOPMlXET7Jgy8+Rh4NPpt/VT3YYuS9ezR7vYOZsL1Sp8c9wLB0PXjWST6u8AS9
TbtsPZmmyb36S0W9loJ9vcMuzj0bcTa+UNzHvfaD5r31BYi+fsCjPDa/qb7isIy9
Cs0bvi7Z7DwYO+88YxMWPUVjXj3Nkyq7FGzFvRhDFz7911c9ZX4QPc47RL5y2rG9
StdXvryIH76jCpU8E3m/vb4UGj26iJI9U0JbPVr2Fz6zzmk9li+YPUOKl7widZ48
Zm/bvJPLPbx+ruG9bSNbvTrVx70V4pm9syiBO1LaSL6MeJG8iPTUvf4jEj6mqva7
2PsyvfbDmT0Ygfu8S+HOvX2HGj4gZbk89il0vQLg1T1bAoa+LZlsPHK0kz08Zg6+
E6PyvZNX/zyORty85h0EvJN0YT3TotW8tc2sPOClFD7lFT287ssgPirtDT2d2VE8
ejkwuytJ9b3A7Ee9DEcpvtZnw71WaNK9o0dAvoDWVz0mwNm9lgObPt3R+b3aTz4+
LXZ9PDzxRT1gkuW87Tq5vZoDFDtd5VS+YITtvaOMDr6169M9BiM7PRarnbx2z469
P8eCvaAhz72zOMI8unr+vKssBbzTWZ08PbsnPvKwNT3StCQ+spnmPVo8/jwaD0Q8
Of0SPlLfjr3QFkw9SuGaOx26S7x0sYi9mqQyPqBefTxDMEM+hsr8PBLEoT3V7hq+
Q0LGu5GKM70TinG90JppPeNAPr1bLmM99RTTPVZLWj4CPKA9qn6GPireHz5mzse9
AqICPrpnU75juSS9xBC9vZriUrxsbg++8DsJPurtCb6SPj09DYlSPK7o1r1ItRI+
fri1uitYqrylWAC+W/r9vSJzYL0TQw+9AhetvYBM+btpyAa+xg7GvZDfjD29Qv09
1pjmPG2fXj4yfL48WWQjPivMSz6gXdA9dpsyPe5pMb3W4T6+dWIIvi+SGL2zDUW7
ddV3PQiwzTyiqtU8Cjl4PeocrT1miXE9goksvZvcRL2w45a9eMvrPUB9FDw2/XG8
SvTlPVOREr7Gnse7mZ4Cvbl5h75d+eS8owrnvWzjlb3vk4096zUrPVup3L2N7hY+
EgHsvUrTaL0HR0O847vPve7ay72I7p+83YjoOxDNyz0gDxC94OZZPLqDaL0GtDq9
fug9PCI7hb0eUV+97zqzvbjib7ySRRi9GnPeu+Y4zzuOjaO9+AotvQhciz3wYfQ9
gIGYPYGVkj0VpWe9kjoVvqH9F712RTo8i/dNvmhLRjv3VQW+7drRvaqjWr0qUw2+
EB1rPAKcF71Qzju9xDa3PTqY2L3jjds9WBJ1vUkAmj17nl29xwYhvHEFEL5iP9+8
Zri+vHoVA7xlh7c90kaJPPnDoTwqB1i9tt4QPcCTwb0anPk9A4ycOxOQmD6ghwe9
Zn9QPhBJwTyS2xO9+seRvSCoET5tm/C8TT+ZPiP1Lbzzn1g+m/jvPe0g6j3jUwE+
xhgMPsKCgDzW3q+7PpSlPFM5xb0LLq+8UTWivZra7jvIDAM9tomNvVfMnj3Nqv29
QHvouzMDmjzVKje9tX3MPVCUzbuwR7E9esg/vZ1+7jtb+5G93ftsPYZHKLwMspw9
txiSPFR5TD6jW7y8/hU9PkgPD76Chzw9KwPLvV6kfrsOaK69NlJLPSN8xb0OK7u9
5n38PbIGEb6O5Tg+qrpTvZqx7T1Xgzc+sACMvak5Cz76mCi+yOEBPQ1qoLulLrk9
A995PIuFBb3IOgK9NScHPZ7W47yt/0494ubGvEoSmLxhAiq9M4k6PfrGA7yAPVC7
Cj7NvKa7wjzZUaq9JnYCvX7NsD2wd9i9KMSTPSMS1r3kkEw9bLuWvBQtvj3b/4O9
accPPoUPW71N5pU9Lu9CPFJIvT30MLs9pQqDPQj70T37AKM9CxCkPfuCBr1zbXm9
Nji9vOYvT73jdqy9quCCPf6MAr76tyE8nllvvXrpOD3ctsy95zvKPY0+Pbqj2XQ9
UIDmuwqgCLxNGhm9hTMSPuMYC71Fsok9FjnFvCXi+jwj9jK8pmTBvPOg0zzAr8k8
8whhvQBK9rkFjKm9sBdVPZRGmb1ucjg8ff9OvdrTYLuWH0G9/j2uvX7S0rwrdti9
E4QBPQHHSTxGXN09z7mwvYioYL10TRi+w7S5vAizJ751Txa92XosvWxxgj5uMDQ+
W9RNPhHjNT6o9Zc9tXqyPS7Vm71aAAY9PQRxvpvGLz19Q5i9diuhuw0I3LuGNHg8
82kLvq0J4L0VnW6+rWDevVYjib1NL5E9bYvIvX47Oz2AD6a9vgpAvYIbxT32srC9
tTDrPfooA75W80C9RmnZvVBVh7yDtsm9OKfnvMJ2ub2egtw9UDjRvd/vAj4WbsW8
dp6JPfqRUD0jcHa9mEBkPUktlL3Foji9nmUavnKqyzysW729FCIRPrAwKbxV1D29
A75BPUA6KzwtYt28E1lwu+0qeLvjNvI7SpoLPUo3qzxQOaw9CKfTvACBHbwn26O9
M5CQvXMQITxA3J467kynPQa/Aj7Q6Bc+KoLqPWBCgD6LqqU9IL9BPgugzTwmvfG8
Kr6yO01w47wmAgq+zoydvNIYSDwVNjq9YyMfu7ZjgL3m6409nRjXPINZgz3wU5Q9
UKSUvWppwz39Iio8iPpEPs4nmj3CVtA9yrZOvAq7oj3VD469ukyWPTKXUr1j01c9
s9bSOig3CjyGJUC+3kQNPWOtXL2A6de689EpPFN0Dz0cQEk9wuU3PV0QNT1G7ok7
8ls9vfbMCz061p88Fk7YPMUFlT1zEk49LvAMPYIsN7zzXFk7Ko5WviL5CT1Dote9
5kPxPOomZDywcRI+Jk79PV7LjT3TyFm9hWdlvQVVE70ADHy6az4WPdpqiT1NwPq8
LyIGPavz5jzYZou92tsbPYt2l7vgOdQ7Vod5PTmUIj1tIuY8ivPOPBcpsT0zcKK9
cpOxPdqnfTvprJE9etgNPC9nnj2iLAS9g4ZUvJWY6bzmzNe9TiOPPPadarzAY5w7
46UfPOW4xT0A1ck9P6gVPXi4IT2CrIe94j4Avk4XIr5GVre9wxiJvQ1Barrw6lq9
Ri+cvJq9CL2GCBq9yhd2vTMHDL293c+9dj/jvFvovDy6Oy+8ZeVkvbBU4DwKu8Q7
pYHBvKCiW71oXRy91q7GvZplUTv2oaq9KjNBPSTiLb0gSV49wm+PvOIrnb1HMoo9
20A+vjKjG739xCK+qO4+vsbs1r0r2wO+dAlEvfOJv71a/p69XBUlPU1eJjpjC/M9
AZyAPBYRvj0u0QA+4wrEPYAJrD2LtY89YIVhPXtfQDxVB2Y9bTGIvPAU/D0IzAc9
qxfhPDNtIr01HmG9sSm+vIaYOryuC8a8HfeXvf7Wd7wt+V68qJ+gvQ44oD32ziE9
hb8bPiQFKj6WUsQ8y5YyPUXpiL1SM2U9qnF8vf46FT1n5YU9SjvVPE7isj1VK848
BQGVPbA1lDzzh6o7u3xIPRojE7qdbGe967ZoPQ0Rz7pU6rY8EeFBvfQho73y4uk8
L8cZvcKXsz36FEu9YE4mPg1fWr3VF+A8eLwvPCVsgb1+5Wy9jf7vPSM/Vr1yKmw8
CBUkvddUQj3AD/w6bvvkvCQqkTzlmHO8cteuPRXAVrwoaCo9ipr7vcAUnz2yHfm9
0xvMPVoB7DwKBIA9yEsFPRjc7byS1rc82sNpO6qrBL1DktE8+K4MPnDLbL2WHcg9
SovFvapMt7tjrIy9wO6JPONRS71a5is92qeVvbphuDwad1W8mnT5O2bQ4jqSkHm9
mIk7vSDwU7s6agw9+53LvMIbjjzh4Cg9AMCKuxqeKT6TldS7ygi0PR0jdz2P5ig9
ptKlPGUoq73usX89iBwPvhBOBr3rMFu9y1oquy6WFDzzoqI7c0eCvJoUeDvVLU69
gFFEO4sENr17aKW8c+kyPW1krb0OKDc8piThvJID1jyztn09YvfWvICx5jvF0I69
lU+MvbgBcT0e2ic9an6APd65xbzr82M9ggzlvQtJWT1+Lb+821aDPIiST71mZoa9
ht/OvPWNrr2sJ4C8U1asvM5bNL1uXHG8xr4vPPZJuT3grd09CjSCPtM59T3uIBc+
stTcPRIarj1FM989jiVJPH/wIz0DSZM9kQkzvBJkQj2yuMo82sZVvZUvvT2qBmy9
db2wPegvqTytyj09JZC1O2LEuzwjh/Q7BUz5u5HGLT33gBO+8DpWPTpY6r1bbgs+
HfULPfrTGT5GCY49IhMHPthI1j1maTc8uDW0PcqUBTw7GVe9VsU1ve6CoTyN/7e8
sLb/PEZ4Xz2LL5M9xkNivFP8Lb233iS9tRU9vvWG9Dy+xoK+LdktPQi0jb0If9w8
Lce0vRL4A73mGpC8TkfMPM1gDr2I5K297qaVvd5XLbw7klM9GKysvBJgcD0Aswo7
BQbjPE6ByT1zD0Q9Jqz3uxUHdT3Twp26qmqQvaO6Sj3W/Y+8uja+Pav3Zbz2PCS9
fF+hvQPOt72m2cO972aQvbahF73fOqy9akodvbP81L3Zvoe9qt+bvRWG5L2wD6c7
oxaCvVxRvz27UJM89oGCPWjRZj31W/E8zYTXOmPfDb1D/y68+KY9vaJWIr07LT09
hm4eujGeTD2USku9FXj6PIjuGr3aIGM97S94vGqojzx0UZq9kga7PHZNtbx2P+68
6NWPPYbSXb1aAfu89pkyvU2tpr2mUX09PyGBvf2p6z3VzhO9ylBDPRgxgbvUW4e9
ANIXu+1B573NeBK7Kt+pPZUFHj1AVl09BdDjOjrSm7utZgS92iWBPVmcgL1F+dY8
i/HBvMMeGjxFPTu8NpQMvdjDFb2ClDi9k5ovvD2I9bvt6/89DoEKPiNl0bwiP5w9
O13aPDO6Rr2NeIo745+auwxei72VePA8ndTpu9s3Yj2ajai8fclwvK2UkrzQY1+9
cCK4PYp5Izx7rQY9QL0pPKM4nz15W5488e+fPbg+jT1tbCi7wD/qPNX3471VB4Y8
gJ6rvRijLj7jb1G8fvWRvPOapT2MYYG9+7+lPQIHdr3ddek86BiYPQI9i7yIhr08
JrarOypkrLyl1YQ9YOHoPDxiPb0bNIQ9jqOVvbbBvD2zQg49jfhUPC3tmzz6uwG9
nygHvYDhfTtLAV89/2uAvWMLZL027BK9ASedvdMlaDxQgPu8HclhvYn2lL2GdPe8
wIVePQoyXT30qYW9WK+NPO6T573W4By8liB9vS6krzySJFc95KOFPP3q9T1u6ZQ9
FRQAPfmEIT4G76W9dXhtPp3m1r1edo895jh5O3o/oL1K8RY9+uLuu2H1ybt4KZG8
ZvyEvW56ULxhtAE9shSAvLP8EDwFsNc9naKEvSOh7D2m4de9eluRPUpYPbz3kLs9
/p5bvp7uuj3OsFW+4GuqvVVs0r32sTS9EpTqvQCTKzyAkjq+zhoivf4twL0D2dE8
MocGPdrM/TwKuoC8Nm9EPBNbDj179au96eMjvIXGu7xVMQa8vJdEvaDxITtb1am8
5Va/PCY5b73APGA8eqo9veZxOD0lsfE8Ys/FvXiqDL0j78u9NzNHvR7hNr3U8Iw9
2t9PvZp447wU9b28s30KPLC4nLuCLsA8bloxvYwFDL3oR6i9unDNvLU2gzswNPe8
nu2HvRYN/7xybqi8ytmCu3I/gzxGvt4908sVuxx6AD5wsvs8zxTIPM3twj1gO+k8
6tV2PIIWqDzdtZK9ckavvLqw4L0acCI9vZszvGkfLLxlGnM9N1YjvDMqUL0l8/C8
hpeFOTF2C72ZCzs9SEOhuz2nXT3qgYg9khggPNY3kTya6ua90x+RvcoQVb1u0sC8
WsaXPwAAAAAmTi8/mnMzPcYm7r+HLwnA7dLRv5UBHD/Aous/WtVlQLeiwD/xA5U/
RFqHwMRHAUDVDYVANc6uwEpuBkF20N7AfgojQI6FncAWx0lApuCJwGliRkBaC9k/
qUOav2Ux2T8dUmdA1jAeQAsVqj/YghNAMiVRQITzmr+C7dhAllwuP7CMz77eYf0/
+ISivzOIgD5FjhXA3asvv0YG/sAA540/4jKhwAVRS8CTWWJAyuTMwO8lA0FMlpBA
5rNkQYJUzEBYz/JBEyz/wFbZUUFC9udBuls+P1r6ikGKxRXB5XiqwT4dFMDYxs/B
cxC+wEnFmsEtagvAA1/sP8COocCA3LpAOkEVwf2gAEFaGgDBV4i/QAs+h0AOLCVA
aNA0QKvcPT/EXDzAit9ZwFufi78bxxlAOBEFQL5+PkCrMYDApcOeQAIsysDTd+xA
TsEgwS0j8kAtMczAxMU0QDBA+7+Aa3o/L1OmvwpmdUCCTWdADRGZQF3NZj4AUi4+
Ih7gv3QeLUBmHyS+ggXTPwqqK0CazNy+hzKZQD4QCEADMtm/QIKeQE1WRMB6HyxA
thYIwLaTub97yIi+Yo9Yv0/LRL/GwOE/Y/vYPxGpCEAzqiw/nUukP5oXkb+ms0y9
pAImwIAOL7/IEsu/9Aqxv4727D2mCAG/k9B/P9sqO7/G+Vq+GtQkQDM/u786UkY+
bQ68v6oXYsCj6O++WkxQvxo2J8Dozok/6hYdwHAx2D9+vXC/yJ4mQP2dAcAtV/G8
jwgUwDMPBMAgWKg90+dRwJ0FCD8tmjHApqrlPY/bnr845uO+Lo1mQOBZ3b9ipcY/
nRXDvxJcgz77GELA35OLP6r07L+l7Jc+lTTWwFAErj6AFLbAXoIkQGZW+T/QfUdA
rclWvxIuoj9qKG1Azq5Bv86SaUCCAAVA2lrmvknuiEBt16+/GmwKPpWb37/nnKO/
xbWGv6aIGD1NMF5AuQKlPyvIYD/dT7O/2lgEP7Cu3b5MtQ0+I6LePp7+Fb9aLc6+
q+brv325479OI1u/HWTov80Cnb/Q2RvARvd0wD0kJ797yUrAQpsCQEZS3z/ypgFA
O/2Hv1tfiz9eMRg/lUgyQJ0sZkDtvGu9i0GAP5KVHMBFz1+/HoVXvoQxSsBDcKg/
QvCmwIqP6T6jZFnAnU3kPmrNcT+zSK4/frvvv8//C0Cq4M8+cpAjQDj85z8CFqk/
+i6yP3bOVL8Q7HG/m7k8v1a/9b5K+bM/pqRZvzEDJUDmy1G/DiBbQGNPXsA6+ldA
zY6hvF2Idr8AxKo/MEWiPhBTWD8GAtK/FbG7vyBAp7/DwSk/m6cEvjI0Z78Ncfc9
vB6xPlCBGz96RipA+tN8PhDg2j89xf0/ZWQwv1IcqT/KHMo/Egolv6U/JD8r/Wk/
QOuavTCXGkCyTLS/fvyNPsvMEMBjFQDAuk5FwN1zGsCi1JA/6T8BP6tc6z9AZUxA
dit8P9UybUD9hkK/pd/aP1/Woz9AjsQ/M0HMPQZ/0r/aukS/wz6Qv75iib+PNik/
L8eEP80yFr25kyBA1uwFP2AVpD9AdEFA/Z9sPuBZkz8Ls1O/K5mHP8tmbD/uD7I/
IvpoP9psHsC9Qle/RFzLv9h6ib8OqAS/k55owAikE8Dwf57AkrgnwEYQqMBAJhG/
iw/4v9ocDkAOGHBANJGkP8I+w0BydUNAxG2EQH0OpD2l+J0/G/8zv1buhz9WLgE/
GnVavmpveD8CgyW/6ltPPzNnTkBz0lDAY+8kQCbqgD56UrK+xrBfP/dDRD9yKxc/
sjvVP5K1Gj8NobI/haq7P80fUz9DCqo+3JUHP/JMvD9+/8Y+dT/gP+hTsz/MWTA/
9SYkQGqz5b8Dte0+bIeVv4Ov1j5OkzxAWvaMP2C9mj9tpL4/IAUsvgZogL3gdWw/
zzwJvgVmCECVridAsqPCP7AA2j7g5E0+k+ItQNZquz7OUzg/hqWSPhVSb7++/lS/
wMdTP9UU778BPS4/HZ7uvnGnML5DZwi+tobFPmpGhr8+NEQ/K0iav1U3QT/r7pU/
gxKgv3brgD8m9II+8qF6v4Yu/L9m6wK/WMt3v2Ac8D5XOMi+BmO0P1vfmL94a7u/
g5AYwELFDkBGeIi/mH8UQDalh75pzsM/GkL3P1jJEj/qcjRA9sCevgEfyz7j1h0/
AF1NvVbiHb6Ppr0/ufUjQAAHPb+9w34/siwyvyrCPb+AhW4/VWi7P6auPz8q1ndA
QFnGvR8dwj+jWUi/MuJjPzIhzr5AaII/s5ktPZftDr8lYBI/SqrIPvZOZL+1Jpm+
w90CwDRErb6chyHAOITFv78EL8DgOnE/BVmbPrjZQD+ycTlAqsw1P/YKET9uTh2/
mx+QPgBRsb9QNxA+vYPav34OQb+cBAXAaEtNv5yUl79msL+91oUXP5PoYj+ojU4/
7TxwP83vpr6a2r4/8Tk/PwOd+z47BYE+i1Ayvwp6GD/KqJW/cKOKP5oQAD5V868/
FaOVvcZhqT8Q3Ng+0Elav4Kh+72Luoy+BQ97vlriZj3jqvy+EiGGP8ZBjb/j1Na9
ikp4vv9sr79Sipo+6tkYPtVhCT+OTx9AH4mPPvQtKEBrTVm/npM0QPblt7/SCB4/
M1yrvn721r5aIGA/0FXUvvaMmz+qH5i/Sq1FPivEyb9LlDq/5vwgvhYxKL9g+0Q9
iy9Qv61VMz8+5v2+9Q7qvolCgr6sK7q+ZuGmPU6Spb/9VdQ/NqCiPsOzoz86d9g+
+ldlv1pRZD4whO2+eo9dvpOlzT2mMEe8Oji3vkUu5D7rX/O+Xpajv2DkiD0u5Bw/
4h4uP9bGlD7qTUy/Y82kv96QAb6TdK++ZUGcP2aroD3twn0/oeUJv4Y0yz7ALhC/
YWETvzvwKr/VOwG/O/jTv4ZceL/rjoG/ME1vvW6a5D/8wy2/RjaNPhThlD+qI3U/
PRemPy/YLz97iWW/AADRPEDiXb8K01g+u4yjv6jj6D6Y+eC+2iLFP10YIT/a3Oc+
LXCbvZ1V7b8dD/a/AP6YPo5YRj+lpWk/gMqvPzavzb/At7u+Y/qyv3LdRb/WEkA/
aydAv0ECxz7RipE/YMFgvzLqOz6HHga+LQIDvxO+gb5G27W/5kb2PsrFB8Aidz8+
RuUSvtaNsz7CwhA/8DtCPkIBAL+dqdy+ykTAvt12JL/ztVU/IISGvyIHiD9NYJi8
yqXFPmVCoj4Qbco+U6Y3vwXjij+Y3hTAEDbGvQVb/b9KvzS+XViLv2/ktb7oOCQ/
8A0KvhM5jD92xXM//scov5qFXLvAHlY/49KhP7tguz8SwT4/QvqcPwAgLL1aBRvA
+pd1P5ZV7L9OVug+VJwYv/ogkb4vd0s9ZSvpPn0Klz4GUjM/RudVPqCXxD/IKgY/
RjHFP8mFLj7jYf++KkXDvo0q77+AjXO+/JWsvl2Peb/Kko29NmajvzsgnT/2zRq/
MhVuP03SfT0Wtgi/Ww3SPjDEn74gfyM/dqBWv/4hvD+zrBg/isswP909Bb7lnOe+
qFXzPWCi7L0D7ok/Xsa/PkLGrj+yNRg/CEIgvzMEzT6RuwrAc7E5vas8tb4NImM/
ttMyv1BxAz8WPrK+VgsSP89jsr8hiS6/cxXhvjMEIr/9rco/n1Mqv9+DgD94Uww/
aGqMPivtFb82Yxs/ldmIvlqe9j7beUy/yfsxvxu2FL/F8QfACo2Mv8Ylgr9TbtG/
TpuMv/rhhb6nscQ+WidJP5BA379OHTo+O+EEwOMckD1WFGXAm40jPwDfHMCyTwFA
HiUBv0DOMj+7Mya+Ty/CPoNAlL8ozAw/0KQzvw2JO718Ybm/uVyuv+VfBD8SVpm/
96MIP144Eb9RzwBA7VHUvWpXFj8ggSU/du8PvyLc9z7xQ4u/ytIYvcgu079zB5m+
uzyhvzpVlT5muCe/iEACv1BiVb9LrWy/IuVUv0CMzb6qWY2/BU5vv+ONFr+XSEc+
HoonP7PxEj7uMpA/pH6AvzIbVr+WXAS/dfnOv+NpDj9Au7E9Gr3yvWU03T6yEEQ+
995DP0a6nz+asyC8sr0KP12DaL+1rok/por0PP1UiT5NdtO9EginPt5PpL8STpc+
CHSUvqgL3D4NplI/ylkTvdVZKb0kgb4+qM0IP+apSr7wNjw/PPs0voJBmD76AG++
mKJfv5uQ2TxmYUu/vcIxvstwszx/BSQ/tuyAvjr2oj4nCgY/pWYYvizGtD8F6te+
neotP7AxIj4G78O+BJSAP020wb3daZU/A0nHPkJYJz4Kl2C+mggaPXlap72tXAu/
i65EPmvbcr5APiM//WR4PgyGPD8dQvk+Ukpbv6Unej3mjwK/pp9Evfgil72nAJa9
1ZSVviaN9r5o3LY+CsC0vlAUQz8GWEI/OwetP/8lSz/7u2A/Bfl5PmIRaz6dD/++
BD2iPgMIr7/WIkY/0Km5vx3/3T76JmO/tg2vvvYCK7+QoUy/SkrTPhuYJT9jneQ9
Ej4VPnhelD5QCtG+gtICPxb2iL8lBEC/GE2ZvyjkJ79IMCe+jAyPPiaMfD8y0sq+
wtovPoTztD0FKls+mlsZPresAT/V8N0+YBhtvbq/iz0QCx4/jtoFv9vi9T7wyT2+
lVUWv1PhRr5t4RW/3iMqvzsvqL8LxtG/suq9v4vVjL6tN4+/Mkg8P50YWb4SOuE+
zQTUv4r4175QTXK/JiHqPe4wGz2EH70++lEdv3WHnj7vUJ2+nltzPgraPz64ozA+
jMAMPmwShz8EIDG/EY61Pn1D5b4YNLO+h9BEP7YWi7+vjCU/fWF2vro30z7CrwE+
k2SDP+ixej6eMsU+iqzyvbLvPz7u72+/zdVPPqam2L+I7A+/C/gcv9oh+754m2+/
48F3v4V51r7E8UW/5uLyvtPHnb6lxU+/ox1PPnuCX78VsWo+8PkHv/gmrj42QiA/
eqMRvi0ZZz6QIvO+BSQFvzKslz66rJy+G2ehP8J7n7/qgYo/jYeRvvaXQz9aaOs9
A5RBvo6gKj9H0SG/i7SJPrrP575mlJc8uxoPPXLBhT8ZmQg/28DkPtgLPr8Qkuy+
7MAEPoBwTz8tujW/LnNuvp0G4L0D/ps+yKyzPm4pez+dYis+G4svP7uTsj1m8M8/
ynPWPq38ZT+TJWu/8pqsPmqVmr41X3M/ExVCP5sVbT/kk8o+4Ib+PosMdr6G9MG9
K73nvlanm78DeHC/sQy2vZh0rD6KcQA9e7W0vu5kGL/O2Va/7NyWPsuZTb5u+T0/
9k3VPq0qHT/PxaA+Gk0sP9rYa77GOwC+og+jPSdihL9VsSK+Djhmv4gReb4Sps++
pqUyPeYktL7wvau+umcqvzZIPj9KwvI9NlQLP5/0Fr/S1jm+m2r6vtYu2r+lqFu+
bvygvgw5lT7NhOy9Q2cdvrjyY78g3a6/GkDVvauYhL8u6js/npUNvqshwD9soAA/
H+UiP4YRGL76PzI/Im8bP7VPTT8xSUQ/wmInP6vK1j0tXTg8M2Kmvcl8oL8a+Nu+
SXKAP1gpjT8GTPI/BUImv4X30T4wVTq+Ku8dPvJ6Qj/gpQU+ZgC5PkDcoj7WXPo+
AQy/vpA3X78ORKG+jSqyvjLDUT7dnaC9rcYdPhhzsj7mjVc++G1Nv5btsj2LTzC/
hfUEP+PyZT+bbUQ/ODmcP9Iyub4fE0c/7iGlv6Y3iT4FFQq+WVI/P55hvD7qkTU/
Y3YWP+Bi+L6zd3A/WasnPzvpaT/29kU/U3sTvjOpmD/4ZiW+kB6EvRCNCz8DN26/
PhXdvhZHmL5DMNs+AaEdP4jeqL2pKb09vQARv5Sxrr5S2Q4+Dt0cPiLl9T6KmPU9
UAwrPxtVpT8ZBQY/mikdP36KAD+NOCs+9uXVvnDO0r4FxBu/QGpNvmzXqb71bP8+
rfR8PdA+KD+Yy4S+DZQ/PZCNmL5W/b8+b4qWvkA/aT4E7Ly+mgQZvuWnRr+67dE+
zLGWvj8KlD/tnZQ8AMvbPToah70yvCC/mM52P+aJ9b4TsAU/3aS6PjWG0j3qXD4/
DipKP1gfpz7x5hG/r+U7v1Ragb/zrlq+xsiIvhhDvT8c+8K90z5dPzWYrr5mag8+
VUZcP/v+RD+2OPU+wkzQPwvRSb+nmgU/ODH1vglYlD8qbVO+AGYbPqbzmr3LFiU+
eyoCPz4wWL+W/x8/iqeGv22xfb4Dim8+9vGPPn1kHz8aWbC9GtoAPs/HkL/az8K9
C1efv0xwgz+5XyG/EBNdP5Yqnj7I5c086rqcPpNRzr5glw29/cuQPVC0Rb4Xnso+
P9YtPzYylD/xDZ2/BUmCPk67Rb9AGV2+cgY1vRriY72aN28/VsHlvvtqLj8rh/W+
5VbmvOVygr67c4U+AoBjv03RbD7mpf89GJ/HPtnvRj8r0eg+he2ZPk4lib6gFIi8
jSRCvrt1nL7ahIS/j17JPhX1nr/GTBm+oKEIv3bY5714OIi/vkISPl72RL+Xc72+
Hm9IvgB0PryW4Qa/1ccLvxCuBr1bOrI9bgh/PmbGfD6AcBW+Hu+6vj6Upr0OPAO/
5vj0PkEwO7/Trrc+LeT9vodroD4SVhy+pjhLP2lesz7YZWc/0PF7Ps0MLjnaJd2+
dXB/v42ra73mVjK9pqkzPxJQgz4eQ6o+BWIfvnq/Wz4CL6y+aB+PvotIw7/TgSK/
nKGkPhRWRz4VSXe/0RQuv0q2sT5yQvG+cZk3vnZwQT5twqC7UcHGPQuqnr7gkgU+
MgIcvy7hwb1YObW/leEXv5v2vb/Qflq+19mbvXr9B79iSAa+Y3G1vkA/e7+GtS09
IKGKv0O//b4VhTK+XWKpPnpaAj892fI9G3JFvvZAVT4KynI+8sKDvyDLWz6CCWq+
Wx4lP56cwz42cCK/QJYBPTJg476YExw+LSvVvESVCD9jiVI/UtQSPuUWJD8dpXI+
Kqx2Pg0sWD8A/ES/kONTP4tjTL9/YCM/pkaYvvxRQ78eocm+GxkYvwC9Zb8whgI+
YrZqPmIBy70Ebh8/zTiMvUApyrzeXu6+m13wvgAQiz6H+cq+24QMP2ezD77Y552+
gKR1PNobAb/mmQI+yssYPg2G176lg8I+mA84v03B1b7CRoK/vhMPv+A2ur6tNkA+
yHYuP1dZhj7NZVU/XDGRPrKrpz8g6Fc9hYwZPzrvJL+KYu+99ba0vmZZkr7mnqg+
0Jv7vWqwET/Juom+7gGePxDYpr1gSja+WrWZPWipQ79t0PW+OEZpv6Lyrr4dmhQ+
WzEZvrwWkD6T26q9Jn+iu6baGL3KD7a+Jh+avrpt3T06Fgm/8dSDPp6rmb5zCVE9
AybLPVjegz0oV/k+YvAMv2MT9T7gNXG+BsOxvvjTXD6yZGi+qg7uvQYfAz2bomq+
oPxlvuoerL1B5yO+9dAQPrqzWr3+mCG/edqIv24Qkb9Q9BHAsBNUvxYLq78LDoW/
ojtRvkvpBL8Arp66qJoRvu1k775iha49IkkJv3pi8T4WSq8+dVS8PqaERb1Ve4C+
ESk5v9BZhD6obmy/LtcMv1enND861kG+a+9zP4PRzr5Kipk9sIVpvmNj1j7tpOq9
x4tBPlPxjb1iaOk+U2ENP2fEiz5fFiu9cO15viKsF7/iUxw+jgOuPmZYP775yjI/
fPoBP49yBj4zN5s80Jfaveetl7/Aqce/nJgSv/rt9D6DvXu/TZD8vrCZUT4Eb4m/
jlOxPtYcAz5C9Mg+3FRFPj1j075OBSs/UYRJv0NkUj9KrKW+iCh1vYGBs76mk0s9
ah1Ev/7WCD32z0W/h2KsPnkwlb7AkvM+mUGDPr6ISD9tQew/PhKHP4r2KD/2rmk/
VTaMvtPQUj5X2Kw/20Z2voC2XD/lf6G+6tNfvgBiJj9zK/6+Y9TNPz0IMD7Lvn8/
EFSxvWXDiL62+yq/PXKxv9LEeT76UBnAgt7CPneqLL/5uKS+hYb8PqLMGr8J/xE+
UmyXv5sn9LwEjIO/s/v3vbefA79W5869FmeMPnrJVz4A1pq9yJO3vjW4S77gUyW9
KFZZPV2rKb5eNTg9kNqBPn6Unb7m5AA7k3Vlv+DKdj4DGwU/CUkHPa16NT8mxdK7
ew0rP+gMrT6uZMU/Br1OveRHOj/2WjG+QbSbPs0+MDwYKrW9UmrOPkwJhr/5e56+
isZEv59sJb/e/wG+AtzcvlK6QT+woFg+BWY1PldYwD6zYAc/NvDRPtpYZL5ORg4/
6mXSvepjDr2N14Q/6iDYvj06174rg4G/Mw35viRNlr/V4Lw/eJoLvy70+r4weLC/
0r4Av3CzaL8eODw/zv7hviXJ7z9QPRI/hvCjPyFSJj+jXSw+UEfWvl5OLL/hVK2+
ZkZCv2A/aj5b2mG/cKwoPwGoBr8nFqc+qpssveZMAL4ut9u9zhsVvmhSXj8Aa6W8
Ss4YPqdQtD5bKbk+tdLdPolCAb/6LwG/gPiwO6CUm7/m3Q8/Hpf4vrXuOT9k7RG/
RowEPl5Srr5Txxo9bk6pPrr5sL4WUjE//tIbv1ra9b7IvxQ//Z7jPbUOYz6DVH8/
uBY9Puc7FT9zJ109QBSRP6b8oz05LoQ/OWw5P7oJvD/Nszq7q0NuP8y9or5qjyY/
NoJjP5h4Lj+8wRM/nezTPdmNwL5uCzK/YOtIvnrSn77+5gY/HZA+PvKy3z9zr7a8
U0WwP9ulTj/DiJg9jGMGPwuN5jy3Uja/ozqzvsjeT77jOt29A07/vdefEb9laeO9
PlowPi6k874XfsI+o5TUvsonZD792kU+PZhTvVjrLT4gaJQ9QisaPsZHYT825l0/
tg5fP5Uduj+30TY+3Nm6P7s5Pj4TPOM+rXSOPYwNLz6GyY6+kagkP540n72t2Do9
IO6YPZqBjb52X6Y+eshdvkvHqD8GOSw/1TfDP+wIDT8EbAE/yhWqvlIVGb8uth8/
akUZvr1H472aMQg/Lb19v2iHGj4AIhK+vlgSP6Wda7ya2me+Y0qHv9VM576QaMy9
Vghqv3Ad0z5Sq7++LgRWPgrt3D3Wxfo9gunbvWMpcr1OFEC/GozzvtDYh7+VtGG/
x9ANv2RHIr8tS1M+qJz7vhDtBb9ad+I+dot9PvWoYT9DPxS+BBZIPx6Apb2bSRc+
83HLPXqg8D7JXha+lirJPppnpL6T9+U+Sn/HvkakpL1a81A+pk+MvpYHPz+w3GU9
FW0NP+Dx974NuUE+4F88vpacSj5WNMM+Osobv5P6zb2OhKc+Aqs5Ppsf/j5GoMe+
/mi2vpoXUb+SuQa+QAZJPDObVT9GcfY+M2gpP6OLqT5iTjQ+3VLWvvIGgr43ZoO/
3kcpPhSJEL8up/I+ihQYvzPRN7wYCHY/XiRIPku4nz/df8o868stPx6ovr4yAA0/
Ur0Yv5EAEr4ahpO8L74BP2YTn7zjlNM+tL8iv2NiDz7yWDK/mtdSP03vxLxnasc+
gqiRvmbpeD4md2W/gBNtvsNTIj0QQpG+SpicPyCMs7yKS20+sy3vPmb2mD3+3GQ/
ECsxPjnpPT5l+iC9MyYEv1a5Er9FC2C/pes+PvuEU7/IwWK/2wFsPxJ5Sr/QTtk+
Dj2jvQJOEz/AjZs+Etm/Pgv0HT6IBOC+PiCgPNM5PL5KlJm8lm5Hvn6QFb66Oz4+
AxAgvm0dO77Kj7A9QiInv6XWGr+8HYC/guZZvxKWTr+rXhS/gOhIvAaS9L5+9pS+
AFaRvjiAmL4wgZs+E0VXvSsykb4gGvS9PbWcvulNij7e9K2/03TtvpVE2r8ApLi6
JYHpvfoEyT4wH3Q9teFkvicqlz9tVU2/Z6KcPxKy+r4WRBg+URDFvgwmJb+G1va9
QODlvisRfL4QUF8+DWc9PiI7vb5vlJE9ZGg6vkJMHr4LGDg+XYF9P5BqGD+mTJc8
rQDRPuAuML4FrEa+Ot1Mv7CSjLx4D4e/6xf9Pk6BD7993rI+ICtUvnN07z1w15k8
iz/9PSk3OL7Q5kE/xre8vyrbej7LJi49GfK6PXY+6L0F55A/1SWqvkjJdD6jpvI+
LiTFPhsaA77B/S0/1zcpvjZfoD7TCFG/akFNPoh1GD56JR2/bFydPne2M789nIw+
Jjhcv83a4z6lzxi/CEJEvsafu72GrLk9Yh+6voeXC7+Ug6O+E2a5v/BjuT7KaKq9
6/m1vVKhkz6orSU+6sYqvkpksz4dUWY82YtKvtAX8L2WUhi+0p8GvIDmdr57viC/
JrbrvE16O726YvY+4DMEP1DbUz5aFns+dYuKPppuozvNjrU+jt20PTPBZbv4FXy+
xFdHP8+tCL8Moyy+PeVePKlyjr6GCPc9AG/7uyd0AD+jFgO/swgeP9/Mrb4y4RQ+
mXU5P2aaSL/tydY+ndHGvijtvr5qSKM+RlKdvTf2OT+sxDs+unKKvF3mib+Yjy6/
G0OVv4g5A793YL++/xVLP5LptD4wM+A+wjjqvqlPgb9K/ka/GvPwvkBq575+9f49
gnu+Prn6Rr4DV5494juWvmknqr3g/ZG9DncIP7bPZz/9DR4/5jOEP0lqQT52QBw+
vYoaP9M1eT8ai3081W2+PobTc76atCm+VnGdvi/jOL8znQM/gJ5tv/Wasj6d+ni+
7UV7PmqQAL4WAgA+RwTMvepD6T67w4G+FYjdPldYgD8DRF4/+aKcPwv92b0GuJY/
CqAXv5JTvD5PW6u/mxwyv0YTQz6+8Pa+za9vP1WhPL4rZSs/E0RMv0oSRz8+K0m+
pQvRPkoLjD1B4aW+4jQdP52Ldr4KiAY/ZpFqvoZ2Jj8gdOw+LcA/P7K02T5aezg/
akEnP6O57r72NwM+2llyv2hRkb1edpy/OROPv65LCb8CWgG/dU3Gvq5E6b1zPVG/
AFQQPeFsj7+9Gq29XTsavw99rT4tomO/4A8Dvrq43753+xS/ux3OvtaBvL6OMBe+
4Euavonyg75AVb09TRSiu51z4z2j1Mw+LcBDPjbjCz6vtZw+o+osPtQ0gD5u+uI+
G5ehvvWW5D5Ks66+WMrlPV6n5r48Tyu+5h0avzWFAD9JmbS+soBPvjr2Gr+NJFW+
1zEhvgVb4D4TYKq+SmXJPRvInb5Acvi+M9ofvM4Gsr8W1QW/XgyPv4017j39Ky6+
QEhCPBvCYL6Sehu/uE4tvxzjxb4gmOy9WnQ2Pj4jYD0teEc+NA7KvuDB4LxoiJO+
a/e8vrv9Br/SY5i+eOBBv5lOjz4oxyS/8sJFP6o8Hr7QLJk9pXjGPfg+n742QTC+
s82OvVpJ7z0ta8E+8oKaP53FNb+Wk18/N6kZPuBBI7ynXj4/2hTUPUYFzTwS82S+
kH1jvl0Sl77g9MC9vZxJPqNWTr7eipg+Yj5OPlaEfj6LbqY+WbUVPkAzQ72l2bI+
94ypvsaY4z7nSZY+aYM8P+Nb3z5WlO4+PDkFP6JMkL6x8AxAjRs5P8A/TT8WjKK+
7kqgPrOiZ79whwk/yUeePt37Ij9GlTA/8qzQPgvBxD5jqns+ZmTgPgNIST4dxGq+
9cgOP/qtdL5t4fY9VTeFPg3EsT2W17k/EiCLPv4igz9eDQU+2IZgvvSbOr7KPSy/
EUBLPsYlHb9tGvU+vdU/vRu7Jz5jOew9GnnCvIf8hr4wFZ89VTKkPd6bGT8W4v0+
8HUdPo5Znz5XRRE/q9TcPrASRD/ow/k9ocW8PmMvAz7DjjS9LSRuvjhOTr8w8IC8
3f2QvgZIgjxjXMS9JviHPuKioT4mZRG/XcPKPRqLqj6Vk0a+dSm8vpoHMbwMAga+
n8EmPjtiKL69+DC+oFA5PTrzEb4bsL8+An4Fv/orDT5OhDi+lguxPhLOub7IACe/
ZnGjvu5eMr6OfWo+anWkvnV/QT8V4ZG/iF1cPxGljb8jO0U9gPJnv4bXlL0SDqq+
gC6pPKOXsr75iAO/pDcav7MGezxwJpu+Xm1aPyjc2r2hFL2+SEXXvvWxUb8Tnf4+
8J4hvrYWWT9TT4m+ZcgAP2Ccz7+Wj00+hSLgvvSyQD/tKCS+wN6YvCbcVb72uLC9
MncePsNKSb5l9fi+jnAePyNxmL9qgwE+xSeJvtKRxL7SAfA+ji+FPkYphj4bL7A+
9E2iv0033b62zqm+qjmyPYvK872aYS+9Rkr/vlrZLT3EBso+NNSMPs9gkD4tf0A/
akaMvsM3iD4TzGk+KJ8rPs5SXD7B/BI/RstKPpjXPT89js69RQo2Pua7i7zlaiE+
+7EbvkAqXL77BJY+i1qRPfJmKz/YNvo9HXCzvs252TvrNdG+kI/YPkXf6r3IX5k+
ijMPP2XU9r2euFm+cMKYPEuQLr95+MA+qMRGvpFYBD8sZ0U/LPI3PmalKT8yjUO+
jjjHPMX6N79WeQ2/rtWiPlU6oL42690+qxqHv34aQT7Vrle/v8gRPjY/Ib7f0JO+
AiSRPuNgd76aEvE+uiguvzNPYr2uGRo+/rC/PlaBDD7bulS+Oy4RPoAgz7w6jc4+
5GICvtP3Ej4ySX2+5r6HP1rJNz4iXXI+6Ax9vmA43T0KJUk+ZmnZPgHGvj4wBuM9
ZjWlPZhEij6oDGw+CVwSvivQyT4T5uC+CxiSPiXM8T49/iw/QKmMvNgfVT+lEIG/
oBzqPlp2FL56BjM+pjaoPMV22j1eMBO9GhT5Ps3fur7FRhw/01igvepnKz6flrc9
ZqDHPDMptT7NNY++aoEkvvrNAb8GoaC+LFGpvTNj/TrM8o49NcoAPnbkLr+eBUY+
09Vev7jbvr605qy+ZeX1vhrnmrxD8Fu/XQ99Prsjur0jxec+iLnePo0DaT6d4bK9
lpYhPcAxq7wGVbw+FmuKPgM/WT+vmiI+M7dcP7BqHz87gSU/fudRPy7kuLwaeUu+
1jbgPk2MEr9JLx6/FmbuPUxAir+z4wM9XsqcPkKGwz1TQry8ckm4PrdzS7+iLWc/
dZh4v8OIdj/IXDO+0N0rvuvqXb9q89w+kseKv0nNxz2eOiK+AUeGvogmoD4IwOA+
OukZvqo5lD7QE+o9Ru1kPtU+6D5w8o89vmfMvQDSEz2wWaM+7qzbPnC8TD8Tgbs+
ZeetvsM85j6q2Vi/o8Jyvth5Pr/Ockm/pjA0vY3xUr/mVIU+cVYFvzW2l771fD09
o45Zv/3F6b09q1q/5kd6v8qiQr7uPG+/gLzovSCT2rzqe5y/QOuAvMoTwb+b5Yu+
/hmZv2gqib6YFxi+Fes+vkpNrD4u5QO+nnC5vlqKAzzYPEm+s6Y4vQqHtL5WF06/
NbgVP1qMaL86/4g/RspLv0ts/z1oK3G/IZoQP/Y1075vYDk/UniGPoO0cb2SEw2/
vntMv3E4C7/SCwW/NsYSvkkAr74qIDo/ltOHvi1wkLwHVMO+AIskv0oKAb+rxY++
bbN9PiNbWb3YCTq9G7M0PuiUvD6Wzt6+AYXLPg4OCr9WQ948A/OLPgNQQT7zBHk/
js6Sv4Yt/D69Kfi+7YLTPQ2fNz2yJiw+5vkyPd7zMT+an+W+CyWVPi/tlr4Oukq/
hAUZvnPK5LxI+xO9pIWZPoI5oz4yeBq+c3m3PpI2Pz8Kx9Q+nnOTPo0M/j2NiSw8
NgY3v+iHAb8exJW+gtUUvU0Zzb3vORg/qrmPv3o1cz/okVm9O4m7PhgEUL4I+vu9
dhwJv1QFuj3NZcY83uylvmARTz6sER2+CbOJvh15CD4xb5m+bISDPvxEAz7Qyas+
kJOmvr3AJD6Wc8u+uhOEvnPrDL+jMhM96FoGvwAAAADN2zM+AGI1vgONq0AYfW3B
tiy4wFyLQ8A5n4XBLRCwQOqjOcFod5e/ETY8P1KFEMF6j7E/7Wd/PxNiLb8Atci/
vjLjQLA+e8CIaidAhnX3P3M0eMDaRDI/wGj7Px2e1b9CICTB+kUmQABIW0CN0TK/
3Xwgv5Pe98B4DNA/S8FjwKvHIb+11oRAJQ9/P6C7fEC25i6/ZVcKQGA4r8DLyYhA
qBBrwLrBd7/L5HXAOES4wIz9F0E4eohAOnUKQRxgLUAx/5FBU/stwdNWLUGO8EVB
/ZLSQAMGMEASx+jA27uhwcCvDD+dl1zBdpwawdddN8GaOWLAG7qSv0sB78BuU5lA
wv+owcWfD0ECBHnBbcJaQBP9zMBja1A/nX2qwG6s+kDthFnAJkLtvXihZ8AWNbw+
KCFywJWaC0CGZYjARWWVQI6sNMB6jXNA+lLNwOaHOr72UizBqomowBKYyMBNMVi/
IkxhP1OzqT5mJrdAuA5+P8ZIcEDG0xtAA9Fwv12Fbj8zitO+YIOCPxqPO0CgFVFA
xs9yQInBk0Blhdq/8P6BQLAET8BtGYg/wJyHPh/qA0Dq7sa++ogLPws+Gb/0m0e+
gvkVP8CrOr8Get69TEE1QP2rBz7LwghAOv2FQEbPC0BNwntALP+3PwA5dj0uNvQ/
k0ssvjMmCT6HbAFAkGuiv2uUvkDogbs/3QieQHJHEUCOAQHA+iKeP8aMFMDzzCFA
OCPEwH5+M8DyEhzADfsqwPJ+kD//rRw/TLyXP2iJR0BXd4G/wiievnnFy79mdAPA
Y6PYv3Adzr9TKWPAqPqtv6Xxmr/7gqm/EtTLvy3U0r8GfE/A5bg5v5ohGzvqofm/
JpJ3QFIBxcDgCvc/gNi3wLGQob9dITM/binDvtePP0C7E+0+4RggQF3uLb9V2QZA
uCSsv/x1DD931Im/gDWSPN7hvb8twAe/TaDoPgjNbj9V5BZAahngPwvBpD/1zk0/
vloBQEWHgT4ACNk9ouD6vmO6QL4N4le+xFqzvnEZsL7mb9++Td3/viq2X7+aCt2+
IjP6v97atr+mOIK/n7c6wGIRPT/9wQO/E38tvnwmwb/q5/i+AHOQO2Y8CECWMzw/
6w59P1h+1r2r/Y8+o+H5voN0aL9+FAM9IDHHvwgazL7CKMi/LloTP5YkTb7We4o/
qhEbvgVuuT+m+cC+bwMBP5rLNr6izB0/0o8RP8u8ub1YfZ2/4OVXvbqWDsAfi7Q/
0r2xv1DoZD+iHTg/kz2VP2DgW76erE0/cPguvx7IAT9us42+bvssP3747j6AqfK+
k9gfPnVv+74A1Cs/SznEvU33xL6Fe5u+qoQzvgr6i75mqse6yozYPfBtdj7wBu8+
CIh2vDpdCD9dF9G9pd1svrPEiT2wquS906vpPT4Cnz6icw+/QJ7PvrVdYr/wt2Q+
Gkupv/maAECj5v8+0v7/PurEnT+WAYG+pKYmPyLerb+a6o8/YGYQPpSKSj8zZOi8
qD9dPyM6zb5urQ4/AI1TveJ+7z6WJQ0/c+NQv3g8/z62tYg+clEzvz3a2z+x0CW/
aP+GPwoQBT9QVBQ/37w8P/qLvT7LZJI+jeaQvzvhEb8B/jG/bODAvrLMBb+2nEK9
2Z62v7klyT8F4gjAnrUnQOM82L/j5ExAY8+oP8LENT99FpU/jScMwKBrKkBmKI7A
Q3J3P0Y1YcCjssw+W2OFv6L3i7/AK369o1SPP5YFL77trRA/c7zXP8d+CcBt1h/A
EFu7vo6gM8B2QaQ+1nlXPp0P/j5R/zm/nlfDvkAHI8CzNSs/RoDCvyPVAL5r4uu+
U3JKvkOwgr83cD0/7uefvw6De78tt9e/FhJkwF6v+b8LUtS/K1sxv+LyXj8YGgrA
M1EYP+B3kL/bTtc+g/hKvs4Muz9aJWE/qjZtQA68x77ws+c/At6FwJVN8b5CwSnA
jdyjvbOBX8Dg1Ow+prVbPzOYKj0zMhpAAAcjwF7FCsA6Efi/0xwxv/TZQb/Y3VY/
bn8SwP3EeD9F7e2/KKQsv+KT2T6T/bW/hRyNP3WPqj9GyY8/jSIVQN5UG0DSOzNA
O3AzPyaV1T8iwuk/RZNnP3rv+7+yumm/fREGQAiD8r76xAxAG7o2P6N8aj8bqgC/
ljSqvqvps7+KMAfAAmrPv9jbHr9ugeq/Qg0Tv4rP1L/N0NW6qOrVwKpJy70WwQy/
SMbyv91b8D+8SEG/Ps3Sv8Cff0Db+UXA/mcfQFq2Rb0zBx88krVVP02Ndr7tqkc+
4/Ibv15VhT9NgOw9YskLv47uQD8GT2NAvY90PybgVEAeFLS+UznpP8kHTD8z+Ks/
U0mpP5iIQj8e+Bs/W5HDwDBvWj8u9+m/1ayWvxClfD92rJ2/bY4GQAp5d7+j974/
crl6P1DiPD+jQOw/YPPZvvUwDj4KXYG/0/n9vb3T3L/Ku+4/nfN7wEwdTL+GWRvA
yhphvzMQFsBbMHU/hgPvvRJlyT/6HeS/6LjCQH0YUb/gR49AgFANP+Oiiz/GvLM/
iEfMvULQ/D5QWk5A3kGdv7qSSUCArLK+EO8HPyAwdL+trJc/QkYuwD7iwkCICvS/
U2q2QLKAGcCY75JALg0owAP0X0CaW/Y+9TWzPuaqRL2as+C+2rvrvyq6b7/CKlbA
7Nezvn2ZhsA/+EQ/sy5nv1Ivij7mJDw+hclqQLLwl752ukdAfRJ0vtZxPD+CZT4+
oA6gvcPnbD8sqMu++uIWwPpEL8DKdoy/ajefvrtEdj/CfFw/5hc6PeuHb78VV0Y/
+oSTPphcFEANCuS+c/bcP4ZOKECWVyU+gMZjvhag5r8yBwXA1b5PQFgmWr+ixtg/
2lh9PwoGMMAahSK//f94wF52OMA+UbC/bG4owNY/rT92fRnAVopWQMZzVD5mSWVA
RmGDQMSWKr4g+Go/FniAvk0VLz+Y/1zARfyYPw3YT7+m7i2+2eq+P15opz8gawVA
QGuQQCYmsED4h90+P5rIv1A6GMD9vhK/cMgAwPzgDkCb1BvA2vFnP6G3JsDaWMXA
xg1AwDsOZMCaWQI90njHP6I2kz/aRay/HeraP2Vc1D6q00nAqbsqv71SsL9Ax9Y+
ptViv2DgDUB2mpo/cGX+P3JPokAJVpw/Covuvpo8yr9VqH2/q34xv2K/nz8W2DNA
V1wSQEsSaj9AnGe/7SCPvvLlvr5qEom/wMGuvn9HEMBuI3HAfkdxP8Kri8A+2ZJA
7jgMv0vdYUATmsG/Gxd3QC6wir71fI8/9rOMPhDgsr51HJK/B9eXvsM5qD9agWvA
86bSvz470cCMtsk+u72wwAo3Ej86XqlAhg8ewFB4GUB16MW/gwKkP8Nl4z/CeG8+
laH2P7pqCMB9Z14/6k1dv8bSHr/+6AK+sFvDv22Lmb8J1gS/yVYQP6LEOr4VXco+
brQ3wKbIfT5152DAswFjP31eHcB5tzu/oHV7PuqWNMCVxVg/25pcv/78kT+eg6I+
nMPCQJOeur89QyJAX/qGwIoYAj96KS++o+nZv/pjmz6Fo6HAFsYXwLifCMCfijvA
2RE4QDaxa8DcgDVAIiQiwD5elT8IfHO/znScQGRxk0B6dt6+0rcmv6bvGL/14Su/
DvQrwKmIpD8FvnzAZlP7PyDQMj8QcFO+jgbJv4tY8T/EqIM+KLVIv6r4o78W7QPA
5Vpev1uBET9Aoh3A6s6qP+rjSr/d1VhA8mUIQL7ql0A9kGk+rVSpv00Nb76YI40/
UgAAQBbxk79GGSBBNwQgQHABMEHPzCFAg1NVQCVLDkCqpyU/OuiFPzCKOEBT6w2/
IreYv1i5Hj/7zlfAbvmqQFIW3r/TsBlAXJ4Kvx4vkT69RsQ/mjQbPcaUSkDDXIk+
KhSTP5KyMb+WNE1ACkDbv6BR2EDgPw2+eiKBQHkaJL/iDkg/zd1SPp6OxL9frZpA
xvcKwIaONUAWXGK+AgL7P3rvkT9XaoO/iIm+P0a87b9OhUy/c4BlPwAVQ0A6Gus/
fpgJQIqrdz+2OTa/Pc9RP3IATMBaIJW/C2Omv6YYw8DKgAU/vfViwO7o4j8GhF++
M63zvl4JQb6m8ba/8MW+v23zvb7mGtG/ML7RvrTAxb/hdpi/rtAbP5pTeb6qTQ1A
yIfCPhM5i796dLg+VrEOwLMIlL7q01i/WkKGvo6BLEDQLB2+NmLUP84537/S0O++
vYIxvyoLzb5SqBdAczYyPzoqlz3NqgM9yAudv+wxGD/aH649cpurP02cpL7NeZu8
7YLcvg61GcD5aglAmswYQHKPkL3FgzdAD/adPphPdb/ldjw/xhp/wGvf3T6BVo7A
4He7P+OteT63qChAJroyP6YRVj812Pe+bSSmPgj/OL44G9e/KmKJPv653r9+LhLA
eHUgvyotVsBuyfi+C3WdvtZdmD+Lb829Ba4iPqtYD76WXx3AXoO5PhGAJ8A2waI/
qISPP1x8jUC6Yo4+vY5rQNIrvL8BXcW/YIK9PqpMF8DYUCpAKOgNwM1kOD/22vc/
MeqJv/YfR0DW4ew/Qh6Vv1PqGcD1KPa+gDcQP23Mo79XwIe+INvNv7SvC8CzYse/
O/tlv4AONL0usgjAxWCZPkt5nD8z0IM+RdjcPyNi3r5HTbw/BopfvxQnwEDbv2JA
E4QzQBx5qT9NySdA1TAGQKSqOkBghGq+Gun3P4eVNkAjgSJArkVIQIKHfkCao9Y+
i2aiQJp7kr/GK+S9qmCmv407078DiZw+rryvPoKorL9aJB5Agk1rPvXlU0AasGI/
mzFhwN0MxD8oG/K/0fRGP7D2Uj9tna+/Sn0vwFowXsA9+t+/iiQHwN/CBsAKNsE/
CLRhwPJbH0CGWsc94A7wve05z77q1gdAjQYivz7l1D78m4u+G0CxP471JT/u2VU/
Jod/P6Whnr64yKI+tbDIP2hQ9j5tKAq/0tLEP8OUkL85N5a/gKsqPrlFCsCuMBzA
F9DJwCEsnL8eKqbAmkFTu+VJLT/Tx1a+FX1UQAoGwL8Kcqw+oheFv5LnF8DAdQM/
2nJWv83CAD+eUwnADdGJvtZ+or8Wl+A+qsYcwAMK/b/z53g/8DpJP84GSsDDjOk/
XxU+wLnGCcAzJ70/OLAzwPjCrT+ztgfAOlkFwGvt+b+G2BO/2UWVvyBm7j/sAjTA
AGq9Pq9gxMDI1As/7d4FwFBJ2r8Ljnc+mq81vRMgV7/tIpG+rZgLwKjMdb/P0r8/
q48BQKJXDD8RFbo/Fq6Rv0vYkb/uYra+Ai8KwKFZkkAKSVfAIjStP2YRQsAaEmvA
10i1v7DlNsDTSvu9muN0PyXDHUCz14w/QfQXQCBb5r6L4I2+iZoGv3lwDL9qgve/
Y2+xv0Js/z6ICxu+jyYewE0fYMDuj4rAcxSXwM0lIMBKnXXAyCOdv3s6HcCNANk/
WDpiwKpS6j+0HyDA5Ti6vq1Hy7/ftaW/5SWwvg01JD/KLkvAhqo6P38OH8BTRDE+
wBtFwHbsFEB6yGbAi48aQMu7K8CDKjFA0IjbvnLjNMALKvy/Ip2mv52/XL9VUIxA
l1sNwDTQG0AiVrTAgzGTv80xqL+N8lTA9QfVPyQmD0C3gLu/hEoVQB3tZr6rRSI/
kqQ/QHfDm7/olNk+sMHev5Yc7z5m436+Ck3PPkOK2j924ga+HdpGPyIX+L8OQhK/
SgKOP815FL+myV1AQMz1vd1SNkDdx7k92lmwPwXaAsDaUIi9RpxBwKM+MMDucrm/
gh6Gv0og8r/dWWO/gq4WPj51fMCKxrM/VnayP6P/5T+2dIFA6oTOP5SuDkCmKA29
bq19PzCK/z5kfQfAy/Yiv/VoU8D25we/4McywGYkW8A9z5LAFpOAwOFkMMBgLvi/
mNQDwM076b02doy/RveTP+14z7/iJqW/vpTkv2XNFcDg2US+BhccPR1pk7+DIfC+
jjnVPsAUR78T/IA/pcuJPmnjpz92paK//dCSvlZ5A8Db9I2+xs26PpjdxD+YINM/
60/ovhMgfL/DLSi/nkWfv0KaN78e3qC9YwxXP4wnlb8f9LU+vicJvg3IML1QCmO/
Z94pP71oCUAznLY+CffEP26gBL9atRO+3uk1wA3ubL7GSxM/TWQRPvB0DUDWKAA/
OqnYP1r+qz4f4JRAWqZEv4Jz9L4GKJu/DZDVwOCrSsALT+XAse1KvzbuQsAglcu+
aI0KwIjcsr8QLzK+hKZEv/oUHkDNc4g+6hXLv6OWtT19Hvu+ors9v1qJKz30Sos/
PSTAP5vEQL9TUDu+qrfhv3ppLz8Ip8Y8iiiHvlZfXsDTBOA+8+FsvnO6ob2YXDU+
oGqyPSVGDD+tXhrA2NOsv8L81sBulRk/VjytwNVaWT+bkeO/lgwZv1uyH8CUdSbA
5dQHvwaX9T6D5Yo/xeG/v9JsBD6oaLu+OlgNv7a2DT4KMJI+2kYxPhqDZz2dmJdA
FCsCwMqxpEBgbnY+bQ9UQBLKHUCzEbFAmfU5QM0kdkDjO4W9IqE7P1YeBcAzyfk8
BsbKvwmahD/iUUA/oMs0PpKNLUCOYTE+OArjvhIUHkALvFY/9lIGPxoDMT4T5oE+
8y1oPjopeL8LfRTAkOGKv8ZyTL82KS8/1rlkvsN6WD8BCsm/yhufviDj6D6r5ve/
Pb7APwgSAcA3CyhAQ3VXvylqO0AmY+e9/oHavzt5pT/s8qW/m00nP82FUr27aV3A
A+ULPzXtUL893b8/xqJ2PnJV5D8J94q+xszTPwjCF0CGsTRAUpUNQE750D8Iet09
kIirP2CAEz4gaFA/jX1vv6bNaD3FPV9ARkiJvbY7YEC+VCU/Qx6Yv5isJ7+i1RXA
y178vs2j6z+tPTO/ZWW0Po6lsD5eRLk/jTm4vnW9uT5MgaE+LTnPv6Gxn7/GZEi/
VgC4v9ULQj9MOow+sICRP+qHBcALsNA/sge5v+AZjD8qgeg/rRzOPxbXIz8zcVC9
7fUmwP5P2z99OIjAHlriP1O6y7/m4PQ9rgktwAoMibx8PRrAlhn9vpohjj/ifjdA
04obP1Aipz5Fvak+Iy1LPwfBOb+PqCRAo5r4v6o5BUBzKGM/MJdMv436HkDlqgbA
1QIuQGsO7L+a/og/8EDfvz44rj5h3pk+6VjHv5VBoz4IjGPAXS8Uv+ApG8CdpVE/
mRC6v25CA8BOiCC/owhUwGrO678A7ny+9aAywMa5qz8qhCXAJoPQPzTmoD8LxXI+
7cgpQL2/cD+Dtdw9PwAVQPZ41z8o4jFAfB0DQM7Snz8oTau+Ybkxv0DnGb+KWG+/
ScKFvgOpWD9AIQI+uz4XQKZQO77KuLk/9hteP50G+D7NyT8/DQB0PCpdoL7j3pw/
XsqSv+AVp77/+YU/OvwXPkiDlUDyvv8+IEM3QArGTr82jxs/S6BYvlg7qb4W5aA+
2yTdPkyWPr8bbOo/u1VnwI4pRb8aTns9JztHwGb3rT09h6K/zZQevhtquj+9uP+/
fsW4vuoQL74NigE+TZytP9DprT+7bgy+F8kDP0GzgMA4Fl/AY+cwwONDd7+zzby/
2HhaP+L8B8DmsOw9mv94vkhNrL/SB7Y/KcWjvwIDwr/aPkm/Ar+uv5Xcpr9maga+
Jr8jQCpiyD7Tzo4/JuiAwI6BsD293UvAVgiOPg2UZbyPWha/hhVcwMMB2b4rFuS/
DZcov4Y9Mz71lzTAYF1VQLgDKMCqxx9AGjc3P4Yy/z8NdfI9M6sTO50QZj/imkTA
EsepPzPTRb9djME+EnVSP5prlbyi/jk/Y/d3PxPvDL/Ag8K8xpK1vnHoPz8z63u/
pzQmPxAFFD9chT6/3ssyQH6Vxb+iw/Q/jtSgv5CPGD2d/HZAlj3qP9oavj+Y+Oo+
Qs73P6PgzT7a588/VFPKvo4i2D9K54a/AITEveDJoL3KMOe/mF+RP/1xUMAAVWhA
BtOQv9vWW0Ci5h2/xr6Ov5uS9z/zEp27o+tfQP8gJUCLWkpA6zthP/2jgr5qaA4+
jk+Av7brA0ByL8g/Ui7+P/68kz+mDDu/rbcJP3McUL/gYpU/0Dlevv0VML+FJnq+
ZgwxwKTMIkDejTTAIX8yvzKtasAi8vi/G+KHwBIpmcDMSzfA8llfwCQBp7921wvA
YBakPqpLI8AKZ9W+M3A2v9L4okAWeRW/ff7SQPIOGsBiT7k/WnLwv1Y7AcDYAo6/
tb/DPg3HJD+tUm4/atVUPzKnE8B65EA+o+GLwA20C8AubbfAWFeHPp6L+b/DbxbA
lA+IP+qVjL/RfRzAZ5sLQGWwxz8FFrM/LW06vhbSX78oTJG/k67kPqqVIcD2XaM/
ll0HwED0vr5WM7m9S5KFP+alz78WxB0/krk9wHJOp78Jv8C+owMFPitYR0BL+lU/
rXj4P/x0Sj/WqYU/bbPYPuoYFEAW68c/xRIzP6ZMvT8mNVG+yHyIPtABvb97XYc+
C5/BvzNDEz4IbXm/ZcmlvyagDMAT2zzAfA4owMCY0D77LTPA9sKtvQ3ywj3RUzjA
TZJ6QGjliL9eFJg/Bu82QAvAFb++mLo/+5vJvsovIz+TtKI/a3zbP7MWXj/Jvoc+
egXHvxXw0L6NM2e+nTsiwDWKKL/q/B4+NledwBABmj4KFnHATrwTP+4YWT84i+c/
yotdvzMrUz0KYSnAgFsGPsvCIr8aTQ1ANyYWP7u9iD/zP0k+VeLkPtA8vD+CmC9A
MrcPQArvMj/dWvY/yypuwAXx+z/qL3zA/g6QPt7Ui8DGrM2/dbuivywMGsClAtA9
oyDfP9BQ5D8u3CFAjuOKP+N2fj/ODD2/AP/XvyoiAr8nBgHA/URSwD5F1b/NPGa7
Gpf7PSLxZD/AoQM/1lawPvXNlj814L0+MChiP6xPxz2qqJY+gveVvsC9K8A4Onu/
rUhxwFspa8Cg2wrALkxiv3L8U0DIp0hARxGlP52tmUCqt8g9mgWUPWK9DUAWT6C/
DfzZP+V+cT+xUQlAMtCePuHxIr/9/9u//qgRvjOw7D8mvNo/ziPLP+wQEz9r/TU+
Q2QSPjtQ0L18YRNAtsgvQJgKYkBl0QxAg/1OQFCluj+t9Kw/miQFQDiYAT/XSgFA
oLeLP7I+7z+e6bs/HaAHQEJIjr8vKy1AC+0GwO31eT9D8m3AOfoCP+Jz2L4lo5k/
ktSYPw5TIUDzgTo+2+MeQCYLEL/L7yhAZl3vPcB2oz5Q6C8/wDhwPctLF7+9b0Y/
yn3GvxamVT9+pTK/IlTtvrjtOcAALc4/ZoAfP6BXd78WeuE+SpMLwNDUZ8Du2JS/
pO+SwI4syD6dYdm/7tZzP4JSzz5uuPs/2macPwK0FkBwaoRA0nbHv2rAJr8D5QhA
47GWwI1K1z/l//O+brgJvws8CEAAEXW94O+rPsUMAb5AGIu9MGNfvlaB6T/4zrw+
AIgSQOZ8n78EfUK/6UeZv2NkUb2StTE/EveCv+tljD9jOdq/0EsYQM2d1782hrE9
yt89PmMdzz++TgbALaBrPzWB179mji49/WJOPwDWTz9iww5AlLG2PyII5z9dAkg+
BgUeQBPxuT9lZ4O/jadivypE477iw7u/VflZQCFNw79S6oNASNdHPwtooUAGo6y/
PvUVPsIX979fgQi/XHUMPlZGa7+grQm/rS3xv41DY72jqRy/uDnePjbOKz9fgBQ/
4sgTQJRhNL9WyQlAYKDXPjCalT6wypI/ksDlPj6pID8Dx+c/ChUEQFO26T8OwuA/
ED0FQJPzkL+U1g9ALRpnvuoQZr91euA/wcYjP2yorD/ABY8/WPrOPssTVcB4OcA/
Iy7LwJeDjj9+HzjAjf0TPgpyTb7acd6+rKSRvo4plL6W9A/Ai1afv4M/7L7HZ8i+
rmy2PmHOH7/+3Ki+2sgZwJ6MlsC9vMK/MnaFv/UKSD/rztE/nrctQAgOWD83CgZA
hU8QPxLk2T/GWWA+C4v0vqX3l7+dXMq/SO6sv5JQub9xDYS/gD5oPs6Yor+gi4e/
aDHjv8d6Rj8aMRe+w+v2P1hTgEAeDki/hmKyP18fu74dlbC/WkSjv0vOqT9mw7C9
9vcfQF63CkA4jFo/eJOVvyoSzz+9AAC+27kmQHoLsz6uATRAE2n3PwtvIUCklrq/
ASQBP+o9Qr6Vifs/GlKJP4o71r2JQQ0/neYevw7pnr4WpLc+XM+FP+jX1T8bN7U+
GUgOQMNPkz7Qexi/ByE+v4rhtb/yEEVAWsiVPv5C7z6Cj0JAHSj0vgI9kD9mGRg+
qgqxv4BzHz7Wwl8+H/VDvwDENb86E94/Tp5bwF5KhkB7Go+/PH6rvxnHAj8mmtA8
oAHNv/KQrD5933W/XEWivwVAqr/vDJO+JR4JvoPjUr/mekm/TXtqvVZsHb8Pg46/
Zup8P5L1BD+GFYc/EvZDv8uuDkCbjSO/Mn8WwIv5CkBePpC/5gx6u5Llkr6A51o/
w3ZbQNZA4D6YMgxAIXE3wJq7jT87A2/AzTo2P4D7xD6ljuM/Wp5VPfgMXL5c8gRA
COiLv19MFEDmIYg/FTeVPd57rT/+ziM/NVVIP+KiBkABbww/eD+5Pi109L6AVdW9
vWtNP2NXUz9DOd0/etF9PtCwVT9mHBy8erShv0HXij+i8Kk/tepkPxNW9D/z4oY9
Lx5Mv+25EL4/7MC/AlCWPkjvAT7thKI+NvaQv7O5gr+bd45Ag6VRQNrJ9z/Ci2ZA
DSn8v05/m7+FJNu/s74hP7nnQcAW1zhAhK4cwDVy1T+NntO/Wv45P4CvEcCU10A/
gFQ+PebS5b4MaZW/oLAFvv0LV8AYqhU/y6iFv0ae8j9N6D89+RQNP5osab97FMU/
ot1wP2hxgr/WM7g/Ipn3v1ZSsT+IMmLA09atPg7U7L/VS1q/1kgsv09Kw75DbtE/
2oocwC1tQECvrSrARnDFP05cGMA61P+/eqGtPe7XP8ATpkc/xqqavWoQHT/SDiO/
A32Kvwp2fr7uDH7Abmg2v4fMjcByJRbAJm8DvoLllT9jqt4+6NQuQDP+b73uun0/
Tfjvv4jWGT/6tTm/Iv+ZP0j2ij5lf4y/kViFPzrANj66mZU/LMuUP21z57+NAZ4+
1gtqv04lHsAaonO/jAOnvzoORMBAON8/aPM+wHr2pz+Nx4+/+tM1QKCwJT/GrP8/
a6T3v90yVD8CXMK/3ulQP0Xts7+MT4E/1snXvxGKLT/i9cW/VpDQPqarTr+A+jk/
hekkQNrkL77WyBO/QNv6PqqVp78QFda+lk2wvviACr/eBDRA2ID/vmGvBL8WBLy/
wrtTwApe5b2jx3E/7cdiQOp1xz8z5he+jUWJPi7fvb+WyZc/8DVRPsAv3j9rnE8/
mkB8vqNN375daAXALvIcv03mp724O2K/ZBu8P+gILj+CHBFAAVs1QKByCr/evxk/
fuU7wEqxI78+Hdy+u/uUP+Luf8DedQrAgj5QwI6VScAxf0JAcdS5vzJSmr9XKLE+
UtaGv2VjKkDp44o/V30+QBhlqD6OkhBA8qnJv0Cp7z++xx7AcnFhP/IUdMD3HC6/
6/Wcv22m9r/SNJ8/6YEgPxig3j8abWW90Jkyvd4vFsAgPWi+uFoZwMvA3r+D/W69
1i4QwBJHiL4qmZK/n+Ivv7BCnb/jdsy/WC/yvpX0br82Npy/XeGQvu1eq74N1Mm/
4HqXv8C9Gz045qk+QyfzP15Zhj/G/o4/P487P824g7sOwx6/jhZev1ffxD9l1rq/
o6cRQOBw2b7VIGe+4BEPvsogDr94pbk/QzswviPh8r2Dkmy+ToK3v6Kt575mY/S/
lpb1vg7Wzj9oVu6+3f/5vhoplLy7w1e/BrI0PS68Kb9iF7C+Pv2lvaO+3j86C7Q+
AONaP0Jo2D56USu/MsTAvXIgXT44abe+cuIvQPVaM76MKBFABvi8vyTaCD9gzOy/
3nWzP55/BMAzl4w9Jp+LvYSkDz6ohX8/uq1/Pu2QUr+KAdq/k/RtvkI74z88cgu/
+I5yQDSjAb/RlA1AQoPDvkNWmD9wHtY+knFIPya3xj5CTcq/SlyoP6fwBcCeXsY/
vmI2vl0g3D8jC1e+qSO2P/mtob5dGwpAli9sv9vNUUC1PSjA0pcLQJSlCcAqp2lA
LAOvv8O9J0Cz3XO/jbwUP7IaZz4di5u/mCmrPvJlM8DuATI/o6RpP7JjnD+Kq0q/
48U4vjxWBz71eFy/AEcjPIIoND/eLPq/jeRWvx2hh7/gm4e/rp1ZQJhjOcAls+0/
PCmQv5gMZD9Cve0/UAxgv/bJqD8wvCI/Tqe3v5qW6j/Tkac9M7aPvEi+YT+wpxHA
hQkrv42tEz4viaW+85bVvoLnzDwSZZa/r5YHQElssb7TO+8/+CHcv+OLVj+i9AnA
62jWP29SH8DrgYE+8J78v0OBmL/AsiPA5W6QvSIQU7+y1Y0/vT84PjNrxj9qez6/
gJxhvQ+ROz9eFK2/jZe6vo0WO75C87M+kWylPnqQFz+TxlO/Y9xUPzpn67898q49
vCvAvm0WzT3I3d4/U6XOvprMoD91I4A/cLcJQOqu1z+9ZIU/fiYNwCrsSj86SCe/
c8dUPztvM0BmS8e7bW+cP+h6IcAmM7+8RMAjwC276j/KiLi/2itZvRsgfz8gMK09
3q3nP+0lyz56/O8+jSN2voh/6r9myvu+rq6av1Xh9r7OT7i+EsGzPtL+m79gi9E/
ImmFPvpBHr/ziFa+kXexvgjP8j+B/SU/WFgCvsgvpL5or4s+fnAFwKDLIT5WrdY/
7YnKv2JRrD84uTPA9J24vu43CMDYAmG/eOHZv/U5db+LaNi+S08WP8Dv5z+en4++
gINkP96sEkD9UwG+0uAEQMCiiz/Av5M/MjshQBAw/j+mqXS/oD9/wKZHMj9oY/i/
pkAnvvEJpz8mi2HAuP40v03pbcAQ410+I0lawHst9b+ZRxC/MpiBv/Od1bw6Who/
Rp10P1j7TD5owdA/5lQPvgSplD8DmuC/NlljP2rhCcByAC0+IEgLv5B/Sb+jnGU+
IxuQv3D/275DPVrAmhSvO+CXcMDmsLm+6rbpP5plpz66eatAEGV8QH5zsUBQmaBA
RJ0JQPPH1j4te/S+S773v4oe3L9IOwg/5mzIPmgp/z/wa3FANs+8P95/EkBaoPg+
mlb+vTInoL8OhMQ/irsQvyIEzL+jQDc/HtsuwGb1G0BTKSs+oAsMQEv3B8AzJ/w+
u16uv4pYmT+xQi2/dbO0P25rAsBZj0U/BJKUwLKbjb+ryyPAKS+jvxraoz421VfA
ufkmP6yiRsCimDZA1QocwF3/hj9mIwW/nrSEvzNx0r2cPrm/tnAiv89GGsAuxru/
G7oNwLOinLwAWVM/fYPEPq6oRz9HjyI/vuv8vQAXpT56hNA/ernZvm4KFkCed+O+
Q7TrPxh0Pr/mXE28BqGgP63HNr+PF7G/FTVQP1W0Y8AAfSy/lkumvybSo7/7cKM/
EFyZPoPQ8D7w2Zs/Rkk2PsyPwD91VZ0/tXKDP5oZvT8+wJc/o4Z7P74Gsb8KHRg/
dz+Dv1Ljjz8tmHi+ZuDPvkA5OL7g87W/Dlm9PVrMYr/KQrQ95p0rPa5GFT8gM2e9
TpURwKYhTb/jDhDAs2ZmP42dzT8rZ4C/Dph6PzOq17/ThIM/GkYDPlvskT9IcZY/
N7efPyEVq76RAJU/jYMswE0y47+Wkew/NkVLwG3muD+6dWPA0gueP8qTzz6AQwo/
I+BewAAAAADj5KLA0tJCQNcDG8ECYFNBOq8nwVIdyUF4M+zAtpbAQHMHXcH7U/NA
tmxGwXpn2UFdW4RBnAaJQR4cA0JdNNw/u9VPQDYQG8B2ibVA6O6fv1CmuUBu7IFA
bnfcwM7qPsAVhALB6IsdwcDqYsCaDBs+Y2GDwc9wF0ER6y3BTXieP9HNjMBDXglB
HRniwXZjO0G2INvBk2STwKJjIsLg82DAg7wGwkNZsMHq5oZBz2G8wT03OkKin89A
xW9MQuV0PkEQyrBCcn0twjZYVEI6T5NCjpBVQe5QHUIDQLLB0+IRwkjotsDq0jrC
/pZ5wUJkCsIFJW2+mhGYvn6mRMDOY0JB6kRpwbC3cEHqNKvAMq1HQFibJsA1qw9B
FbLAQN0xHEEduJM/qiTeP7DNsD+oepHA7WPJQJNp0L91tRJBGprevjMMKUFDjERA
0+42Phrw3EDT+ObABoCKvpqh5rtAlKnAOh+oQPa4nD9NLTE/LhDbP8UGVD/2KB/A
jZtYv7rUncBOooRA9jh6v7VeJkE7P45AXCgDQZuy7T96nfk/mooOQIYNLEBqRSs+
M3dBQNzpjcAD1Iw+JvEmQJVQjsB2YbA/qNt1v7qnHMBmU8Y98gIHQLmmHECnuhA/
NFE5QOoFgsD4zh1AICHTvzNKq77WUEw/G9AswGIArj8lrXXAO8jQv8pegj/jwQDB
zmyMQGpJNsE62Vo/aHlgwHo9SL7d0M2/0aqZwF1bZ8CramjA49/mvoXUXr/OkPQ/
Nq9mv4XZ5z9rO+G/SgrIwGKAC8BVXe3AegVAwGoPRcBTtK/APgAkQA3pKb6VehRA
fqiGvxd/OD9bOcTAUyPHP1bEX8CQLoO/j56iv+4VhMC1dSZA8WI8wEkyJ0DzQ3s/
NQcQwAzYwEA7oAM/W1y5vmZHJUBiuxc/oNMCQDOl9j/yvKC/ZrcKQG+0g8A6g48/
zmJEPsxWIED+iMZAvXi3PpP0Uz+axey9FEQwQGsh+r6qvw1AjbgjwIP7nL8NPQK/
0iWEwIqiIT+WDEfAk15FPgi3j8AQ+1g/+zzRwJrP5TwDljC/wlpDwOtKhUDWZ9K/
VszWP5X4asCun9w/kjXOvzPZKEBQmPS+x8AGwMa+Cj8oanY/UVSTPlMs6b4G5jxA
DdUSvwJVEEBIX/q/vh1CQCfLPb9zFSZAsEYlQFKWvkCT15A/NqoTv0Kxpr+9huo+
gmnsPWayOb0/Up/A85vrP979+8B6kLtAJyumwCJX+T8EbpBACtlbQEMfbECtjR1A
UqB0wBoSHj+GCSHA4PErPw29uj/gu3U+1SkUQP31ej7qFSZAYA9DPnh+Hb+zI9q/
/vMMvzwzDMCFoIq+JmwXPiKMmz90EBJAMC5zv86gUT9QY5C+nf/yvv8Ahz8LYZI+
eoe9PUPMnj6AAhK/7sxvwLoYkr8K5BvAdgLiv5AXdUATCJy9aK3hPzFsKz86uX3A
O2rFvyNyxMApA6I/JFS4v5Buxj8mZ8i+bbhuQA0CLT/XZhtA0wvuPyqdGEBaxWg/
g5x5wFb8pD+3EBc/YJgFQFjcGUCTcWm+4NaWvWVWJz9NkYi/qmtJP5YPE8CjOQ9A
FsdNwLnQJUAt/Gk/OC2WPuL7H8DSl4S/a/PxvvhqXz81YSZAyvGhP2CWBT82X00/
ejShP9NL3L86GyE+SzKQv+ZT4j92cOVAcsKiPa8ekkDwETA+8BiYvlInhb9zsSrA
VhG2Pk3Gnr8gV7i/sJ8Iv00ygL9lwLC/0O5pPnDtLT+mEqS94q+sv7rYob7ilJi/
iPQMP8gdnsAQmeY+cnSHv1FFgT81IiS+U/JdvxBOsD5wvoU/GwxCQOtBGUAO4uG+
ulbLP4WQoMAKh8m/wC92wCpeXEDV54fAfuxVQONZOz+WeKO+UyfOPwDT0D2s5xzA
b94ZQK4k0r8FSm5A/wFFwEYdSECmcsbA3bKDQLL2C8DkTg9AyhcbP6Njzj8uWCJA
mKJVQFWYrz+l1iM/tkyVQLgWVEBb6rs/U6cfviC/NkCHJi6/MHmVwPK/FUBv6wI/
VqbQPkUscUBYGwfAI3jyvn2yesBmI0I+vds1v2oZ1z9GJRpATePNPsOXpUD/g5vA
WiVdv306iT5QEke/CPK2PmI9XkD2IilAZtkFQEg6zb8efxlAPIqRwB5Lbz+jBIbA
woPsPkhcCMBSl8a/a7tLPw0gOr7NhD8/NCmzv4YjIL6wBsu/AcXKP+q4+L/xZJ5A
IGRTwHhsMkDjK7o+5YWMv7h/L77tsDs/rlAMwKZBtj3zyjHAUI/wPpa8FsAjv44/
w458P6Y7Pz6jNGlA9l57QNb6E0BeOXk/vlmQvyaFS790IBdAG9ViQIDN+jxCraVA
e9KevxNkjz/UMAG/Y6AdwBc1GsDyPUzAwKpGwM3Dxr/Yh52/+ntWP1Bzrj7GwBFA
LqPlP552NL6m0h9Applkv1Myjr/wqG2/1VvVP5aPBr8KRJK/cmFvvzpkUT/CRgRA
srkQwHQAK0BAH7m/yMLZQCaUDT/jIsu/8d4RP5AFWb/T3Tq+7vOEPwKjlD9LBJY+
N5mXQFD8eb8QrpBArUqGvzboNUBSbwnAEu43QDu5bL/rxO8/aAb+vw4/m76Gqbm/
qZrCvWc9AcAYynI/zdHTvnpsSkBGCB/AhvcoQOGkTMCq0iW/HIeuPiKFNr9ClZg/
vpNovwldJT92UNO/KhQPv1uJuL5Kzbe/Vzq1PytIDb+Wg4I/ZpILQDo2NT+8UUVA
JuKKv2vdsj+O20M/Eh66v7CTDT6eaRO/uOXivw3zSsAtW9m/OnU6wJ4gpb+HHDNA
MDwTwG/tuj8zgT3Adpv1wLAzxT9HJaTAqjqIPhjHfj+17B1AEIdcQEhfU0DKkW1A
K6kmQCY59D0WbQFAos/8v58xyz5lvq8/iTIOwEGTD0A4PrE/A1dTv4eHsECWTqi/
NglNQHwrkr/aSFm/d00xwO0g+b/uB96/C34cwM5FBsCthhJAcoBNQEs+d0A/pAJA
TrmyP9rBj77Wr5s/ujZLQMYYsz+WTcZA2kq3v+JrjEDuckq/2ntUv5piwD0rXHq/
wJKVPtWXeEDu1BNAsG8FwF1wCkDqC6m/vp0EwKVmbT+8+4/AEHmUP4DwYMBqTjA+
9B6EQPAc5b+aWvg/qCbZvm05CEDCU06+kyW1P/qFi78u/7w/srzev60/dD9gR1e/
pSrDP3Ktcr+bC3o+MMdVwKA5aL9sEIHAvT6Vvva9sL9cNRi/9D4Qv9By/79cfke/
Kianv8IWWj7rlMa9KliyP7WFy7+AO6E845/MP9SHiz8RAoI/Fl37PwAhpcAKQEg/
+8r9v7eLFz8fvAPAJdRGQBr77L8tbwU/JfEqvw5HOb/arUY+ThyEvwbZXr+QtA0+
bcdOwIzWBj861a/A0HEGP2ZCt8DlNyJAJPMnwHZI6b9D7BHA0DTrvyY+Ar9AuZo/
StBGQG2grr4T5DNAo5AWwD2IUL9jl9u/MeM7wNC1C7/75Dw/ATE8wBopxL7Gg7k+
GnWoPSYdaT5M4Qi/fumFPNDOZj8bgX2+y2yJPy3vjD41PHo/qusgQPPf3j+ifYG/
1liAv5YRIkDMKwy/HaOdP08+tj92eoe/+NEPQHyqHj0GB/Q/y6WPP/Yl1j/Q0whA
5oIkP6lQj789z5K/RH4nv8E8P7+CCbM/gC9SPS6au7+9vljAOOjdv6D5mj5qioO/
k413vyULWb9j6Xq9z4GQv0DxJT9Dx9O/6k8ZPrp/j8BqZAg/TvPgwAOzL0DyCcjA
Hss9P/h8L8D+6Cu/Zpq5v8rQoz9rEye/Tj0wP+9wvL/NBis/jQ9fPa0kfD7LBZC9
Rg2IP2mcIEB4UGRAqNaNPp33Dr/AN27AEu0rv46dMMB+OlK/cDkjP1LhE8DykGxA
9rmNv9gDkj92Tp0/4tVZvwVzyr/CefK/XWrrv2PNmb+9pai/lppjv7OeTMCVOZ9A
zhoPwOpSfkBMdxk/xvRUP5osKMB6aww+8gaqv3Jryb5uQT4/HJqev5M02j8OBCVA
Zl0OQH5bP0DqNig98+ggPZWfar/LdZq/u0yPv1u3vD/CGIK/nGQRwKvfE8AtCw/A
2Ec5wLaO3z4mWru9rUUhQA42tz5egKs/WL3oPkq8tT5XvzI/a6c+v2p3lj+zQnC/
x6EIQBLbRMC2zHo/8nwXwMu6gDzq2K8+fRBiv9A5nL8CLVHAzvExwDBVXMDFUtW/
ojhbvwWv1T5+BgTA2FjcPhz0IsBQNVq/tsUav65BnD9TLxq/87HpP9r6n71YRes+
duCFPlXCjT+6e5I/xdsCQM3zlb8TK1++NtNMv3vcLb9idh0/tIK5wKrHbD+jS/m/
EQQgPxodmjzAyCu/bvq+v1lWqb7k3II+LdGqv3MqMLxIuibAiFgHv4FBgb9yqco/
TrvHv5AMIUAzZZc+1BKaPyERqD/axlm+s2hfvfdGB79uTpm/RhhIP7h1zT6dioo+
OsxtPypIiT8FQsW/DvwJPxvQ078TmjlAll7Lv6K7W0AALIW7TU43P3T1jb96wr0/
wtqxwDPuEL6QnE7AiEN1wNI04z+LYvO/nk3qP4qx7j4YLA6/oOOuv9S6m7/KfTLA
NsvzvXsmy7+znt4+Z6+MP6P8XkCaqwjAiMLQP6bt879NJ+q/dsstv7q4cr9zHF0/
yjNeP5Z45z+I3Do/Mu09v5COXr+tjws/889RPyq4Pz89X4NAeu2pv1gWez5mYaS+
4Djiv9JmL0A86Dc/CptiP8nxob/QT7I/Nf4av7V6Xj9ixqW+eKvqvzpwDL6zFYs/
2OnSvmro7L+xbpq/QEcTwJAVI7+Lv0u/PnACPwO6Nr6TTVE/qHlFP0LMmb51s+Q/
bL8WwFoOHkDi1w7Akr8Qv7vnOcCNtyLASuHvv2lcCMDAJkM+jjSNv/7Rej5w0xZA
s6j1vBEmC0CJQgRAgK/JP+u4M0BgL2e/M9HCvT86iMB9gcw+PeyzwLo0ZT+Wgye/
wyIKv9t83j7issS/wWuOP7OJcT6aabY9DYesvUa4xL7Qxi4/FbjJvj2xYz9Ox4S/
olDNPtpkU7/mOOM/sBCOP/3HXMBuwd0+vZoTwBRtor/DfgLAAI/rPgI0xb/ox4c/
FaciQHDO3j5D3BM/VtxdvsTdicAYlcC/Sln2v1FyO8CDOGE+arSkP6BH3b7d1PY/
YcIpP91w/T/75d4/e3jXPoUtdj8GG/i/agbqP8qrHT9GzUE/phr+P1axFUCwfQtA
cENNP7bUWT+zocc8HPuWv3IR8D/99g9AUDUlwHt7ub45I5DA5h/NP033a7/3jJtA
bKI2PxoGLEBt+tY/5YQcP6qDGUCGq+U+fmfGP50F1r/LMxXATvikv1LdYj+Vp3K/
Zr9xvVY3lD7mDDPAE2Zyv5+dnr87AFG/VKuWP3sXpz71NOc/vs2qP5BeJ7+gxdq/
BZyPv/AUCj4xlaM+KMgNQNpsXj4DYSJAI0gTwFhJVD/hTJ+/n70uP+Va8b+vPSFA
0mPMP/L0pkDFNuM/HfKOPY2obb2a5SE+OHZzv/oDfD9m6mG78uj8P0odPr8QcLc/
SmBZv3oS8z9Sxpm+rguTvnaf+r1oIUS/HetUwHyeEz+7rOW+roi3vn5YV0Dx1qa+
hty6P5oPg7/qBdc/tW6OvzPG7j7aPHe/K+FLvs73Jr++zc2/E1c3Phbkqr4T/bA9
lmStP2p2Ib4Q6GFABcmWv7nOvj8QQQQ/Q+s0wLqXpz6N8RQ+QGW4vv4IHUBrOOA/
Oz8CwKt0qz99WHPAPFA1wPaxP8Adwby/Jkq0v5VLjr/IrhC+6JSBvv0iFsAqafk9
u7KBwIgA6L8qF6C+qg8IwNjOlD961IbALgcrQDO+HD+Qmey+culpv3NEEb7mXP+9
Y+cVwAIelL+WXgTAimHtv93Ra77O0FC/Fk93vwvb3z8u29W/bbnMP6Veyz/4LbU+
Y/72P9Lrpb4sR60/nRVmv81y8r7NwQS/PnGPv7qewj7YJlC/uGr9vkN++L9aMNm/
CWs1vwARij3GQKi/0+ZGv5Kvgj+SjhHA64aBPyK2uL9DXlu+qI9rPquR9b/2T18/
SupZvnjBPz8LlYo/Jt6KvnZ/sr7zIaS+uNJOQAu4kr+1yu4/kvwtwLU2JT9EKxFA
MSkCQdr6tT/h/QRAQKnmvyrBIcAx5TXA8jmvvyZVB8ASnUG/yG6Svr38jb8iCqk/
+rjEPZuKgT/T1+a/KIbJv7MFb79Wtji/RhxRvyPt3D7fwg++lZ74vqu4x75+Cqo/
usOXP7o1+D8q4Og/Rx6RQEBMlj7uGrM//u5uP5rDhb+9ZTo+V6wCwNbMWb6CMhjA
kiETQOucMMCeFUM/wH/lv9i5J0DwVQrAQGwEQGj8lr/unLi/xp9hv45iAcD9WB7A
DtA6P6C/EMBwh8o/wE9DvsIyrT6zXt+/cPQRwBjZbsDbiDDA8iCVv5MsGz6IyQG/
4twcQMIS8L4jdFVAYObBPjnDgT9S3Dy/kIgyvhLrJT+aXqO+qigJv9oxVr26Mlq/
SllsvxZ1OT53cJ2/Vr2wv5fVsT9jnIQ/7x8UQNlnlz+Spcc/04qrP/vk6b5q+d0/
WuG/v25nR8C9jL8/0gCPPgIJi79IhhJAXvQnwP3mpD/FTQrAagBlP/OyqL9zSo0/
TgOhP7qXAz9TUuq+AnM2QBFWqz4GGohAAoCpPzP3dD9q8ai+5T1xv2S6ED8+aA2/
CKgzPzNDub9q7dU/znOkwN3n5j8iIUzAzSwlulrfE799mXm/KnkmvxbRSMCO6RHA
9nMrwL0227/KMdQ+nhZGPqaY3b+YaPm/WcSXP4Dxgb9a5DA+EfkjwIWR179Gdtq/
UzpAPwIkpz5OdytAJUsaP4ivFUDKMM4+KzPWPgDh+b7qYrm/O1iLv7Wix79meU8+
xZlpvzKxHT/ewL2/uPw1Pzh+uz7tQ2q+eFQsPsmSQMAOKIc+xTEJwIKkOj8OvfQ+
Tu2HP3QRDb/yBL0/WvfGvuqGeL9+Q4q/S78NwGMqPUCSyEu/oydZQC63p75WyrO/
cypKPrYb6z8Snoi/BvlbQHaetL9VRki/KE5Dv4pQs7/OpYy/EEsfP5NR/b3iCxq+
9veVPdT5KD9xvZY/SnQSQGXzHUDByiVAsFZvPwM0oz6z2vM8oBBuPQjsKr9oi0ZA
tu6wPl128z7q2hE/rGaCv+aciT/8VRS/TQV9P1d/Lb5VFQe/5pu0Pfwsjr/i1Fw/
S7k5v2jglj8Q4mE+4uq5v4i1UD7lnaTAyJA1P0XESMBOJ9Y+00Ywv/6hIb9gXG2/
m93ev+Jlez+D2MU8+zKDPo5Fqj97gBS/JUwIQDgpXr4oqZE/TZ1KP0MrXsDCKQtA
3TVpwOrOMEACnaC/7WT9P0YuuT1w0Ki+IA/lPSUyEsA9PrC/Wx+AwL4t0r+ELznA
YGMLwGrD4L8u9UrA2AVwwGrTOj+QWvi+fbDbPwZWVEBFU9U/DfXZP5Ufoz+DAIe/
pgKGPwYAw7/9euU/S+AXwIb0rT4FDea+UBLyP52ier82pR9AIJ7vvULLi0BDxd8/
uzL2P/mTqT8Vv/A+ax/YPw4BDb8wpTo/okKBv0THOb/102k/6niQPeZ+QD6Yu1LA
OqGvPaKyCsDQ4Y++89EJQPNjcr/jH3E/skQBPkKGjr/GIyBAsg4HwC+VgEA0h7I/
QOhfQGiE4j/wlGBAZuOGQIsJ1j5LUXVAiNxqvzO+D7+bpsg+HkydPVNsd78Artm9
k3XOPgYI8z3icbG/iqJNPwjHIcDlyBQ+5pFNv0vhtL6gm6W/w5pLwBKxmsCIaj7A
XnMawCaeTT19yLrARSMJv4aO8r+7ctQ/ledKP4U9A0CtWlfAIjYyv8KwsT5HvZU/
0K6/PyZ+hD/br3Q/4Pj6Pm4fEECEpqK/XWF/P9JTN8CHGby/R4IMwBbHLMBlqfq/
gos4wBPWPcArLtG/d10pwEoaFD6Ng8S9d0moPwxXlT98u5k/RZ8nPxW3EECBm6g/
I93lP+Y8A70oTcW+pnf0PhGVgcC5iAJAvDs8wIrRSj7tk+u/bZDFPymXBMAKDDc/
AAcRvQMnwD8qo/w/wuA2QPKRaL5wCes/izApv2aPbT/ZzpM/lisFv31uZT+bqFPA
Od2Zv8DMzL8mtFO/2sMZP/arlr/Tjvk9YImxvqBz+b6y6xA/klHkP0BTpT6u6AM/
NuSDPha3Tz/NGkI+wAB6PcbDDT+Td/s+Ns2OPxWpPT/t8Ug/ikSEPw6lrj8dR+y/
zsIaP0A2Yj4IdTe/bnNiP+CaF8Cum24/6+khwICAiD3Saoi/cNB3Pht9U789lOe+
AFB9voIozD66SmC/p4nGPyhMAUDd7lg+Tt8/QIYxpTwKdmY/A3ybv+vuNkAKVyPA
TjhLP5KwPcDYsHG/wR6Xv931dT6aWGi/7tdhQEN1VT+7Ie1Awsd4QKv9KUAavzE/
GgMiQBZz+T57AoE/WCeaP1EDmz9oUOE/Ot8FwDoSSz67iRvAM7rSv8BbFcBllq0/
WfWkv7mIuL/mIXG9rnhDvx9hrT52WYe9qFm8P6I9y78GPCW/xnhvv6yKnr/i94C/
ZixzPvi1KD/NMEY/0B2sP+Bqdb3B36m/KhlOvxDrpr/QEVu/UEDUP+az6j/ggl0/
bkwfQMLUMz9ws1m/M6/hvnNBhMBCoizAw00LvzadDb9eYxS/+u25P62wvj+QSR8/
Bk9DQE4Tg8BeyDM/00ULP+8vtD5v/4g/eKTEv/f3C78Awys9hiPMv9D/RECZG8C/
DO+pP05+fr+wTcw/xmd5vRX1yD9VVBi+r69AP6/RJ78u0c6/pqGkP5ZCOL7NvwlA
ICZ8vVFalz36nfU9ivMHPs5lGL/lDq0/Myw0PaHcBb/TNIo/WIT8Ps2G4T/A9Ny/
0ewDPoUM0b8LMhLASGFCPx1oAcDGhfA/B22JPsBfmj/l3Ns+2oAWQL1HKb/8z5Q+
9X/Nv0qIIz+FMys/8OuuP2LIAkDwJqc+gKjGPngJg78NFlw/0Mmpv63Z0j5ezWi/
yTUCvUbV774ubkXAI9Rsv93YfcBCJIHANcY4vgASIsBqeXW/IEOvvcB3tb2C8e4+
PoNBwBJxlr9A8d6/tigEv3rOkD+5a0Q/uhu2P9NbrT+RUiy/QrWFPRWT9r/InbC/
+k75vsEeqL/NuBtAxd3sPloFLD3drPw+tq9rv5prZLu2Gmo+6pPVvRb9hT+iLvC/
nqilvyPWcsDrnZS/WrHmv21+NT/bizJA9VNLv+j9XEBlHr6/zl1yv4zVib5Yxl6/
2FRuP65cNz9K/R3ALDnAvtJHSb8lr0+/0NJawFK4hz1OIla/pZUsP/WZ4T6wXxu/
ynPzPmIVsr9dHTw/UaZHwKKhhL8aomrAuqgsv8Pjlb9XeQG/q2+GvhaE1j6+aSe+
swbEP/A/zL8dlPw/zYqIPAVLFz8ASE6+Q99OQAbqtb5u5gpAJsITwPhAkD8hXqfA
NgOgPK4OhL0Tbea+linvv+aNCb/uvh3AaKJyP8SXGb/ClEy+UIAUwMD08z9m+cu/
TeP5vkGhx7995zXA/a8NwEDgUb8ieQDA5clZP6OFBMD4gBA/F/unvzMk6j+KCM0+
U3XiP8ZVu71xW0K/gKhjv6MlNMDwcYK+3swRvo0ld79dVB4/XsfZPj1PGT8YnD0+
J6mcP9av778fcsw/Cqb8vwJA0b4BRr6/epwPwM1QyT62+Rs+U/JPP/rSwT9gXBo+
ElgCQIark0A9+ME+/gXAP15I9j7TnHbATenZPnt57L/MIwBA3wHEP13ni0AtqfU/
4JmEPxvidj+zak4/cEwsvh+5oD+oNB9AKGnvvx2j2z/I/LW/gLVXP9PGzz8lc6i/
xJcYQIb5ub9a2Yk9Gr1RvpqN975aRMK9I8YSPlIkGb8z99m9lpy4vw7Naj+eiSo/
BSJwvzUgOT9jhA/A9pAvvkVtLb9+3yJAuqglPcaH9D9Ql1a/aHEkwJsPtj+7E0fA
dhpYQPx+Cr9Clh5A9J+8viNrqr+0WYm/LSbBPn47Hj926SQ/rZkHP3G4jT568Tu9
iuG3P6D1bb0y8hNAWZCFPytjmj5WkERABkW0P2leDj/6MVQ+6rYpvypc6b6ttU6/
hsD2voocyb9qpNA+PQWqv/lQR0DIXT2/ckoQQBoYI78TYYo9Bft7vwkALMAijo6/
mR4mwHYCjb3aweE9Z/clv0PCLb/icZa/BrcZwNKk9L5Gkn6/GDkuvoYfI74YM/69
3g8lv9fJIsBqbnq/l9Guv5NFaj9gu0k+Xm56v3u86b4gX6i9NnaWv/AZ5D4KV8G/
GsNBPMfwij/Ae1Q/7YUkP2inoz4jXw9AcgG+vy023T8JkBHANnNcvgDIWsCOk40/
lfxLvz6BZz+G1OQ+pVDGv6MDBj6rbVDAYoAMv74rR8Crn10/KqZ6v4EPJD9SRR1A
IzO5Pg5v8z9r8hM/InZHv2PwaL47Zc09MrgeQG4QEL5b68O8OrTZv7sqVMAquSo+
7m2pwKD+3z9wXhe+ZlWEv6whHr/+s+U/1ne3v93d1z2kGYg/Rq/JvzOkKb+uq7u/
tkCAvyZuqT2Kb2o/aDI9Pu3wLz8Qcyy/pvFzvrAZ7z9mu62/3tDGP8J/H76firK/
xc7SPYWdEsCjtn2/RjUgQC3PpzwTzmU/jfIyP/56JT+CAIPAnU+Uv+UFKcDatwrA
2v6OvkbNAr0CZrk/LoGTPxYkJb9GCQLAiMbWvzVOdcB+gH+/fr/iv/JlO7+wawPA
DvK9P/Z0ib/CmOa/mqJ4PwiRvr+65lY/YuYAPwMmtT/kbpY/GNY6PxW0rj/XpEe/
+tKrP4ZLCL46Ioo9EkJQQBWnLT+yTA1AVoc6QAbXwz9TQjlAUj0MPz6mxT/g4qa+
jY65vnpsa7/rU6e/MFqcP3OTRT077Pw+agcDP5ajWL4usQu/SiIYvslDp7+YILE/
OmS1PbhVOD+bNzo/JSOgv1Z/tj7Cb4m+mvuKO62Ns74r/wu+DpYSP5q+GUA/FRtA
uLzfvqI6A0CeAIC//i3BP5ZWFD/awdy+8Ykfv6KzBMBNpHzAipXcPQQysr/tda2/
CNp+P64dNL8Tsag90tegv/oGcj99rPs+4o3+P3NkyL8mRgu+cKA0PoN1kb7Twtk/
XyEMwG2Isj9AS3K+gM2XP98xF0DobzvAQsmcv42PNj/2syzAJpYPP4hL3D6+NfA+
79WVvzEdrb5zNUy/y0v0Pg1ghz/6flM/Eyv5Pjdahj9l8R1ApcE0wKChC0AC2Iy/
yBkGQIbQmT9qDGY/7Qh8P2NeoT7qCwm/i6ADP57YiL8qT26/QlXIvx0TGb+QspK/
pNYHPwX3Sr9arqu934GQvxpd7b9eO2vAcm0+vyA2lL92iU8/4oaTv4AOTr06bY8+
6S1Jv2bzhz+ijf++w8CAv2mYC8DaT0c+4uuLwG4pA0CiEum/+vImP1ZVKr+29yU/
pirGPnBosb762tw/drOJvrCgWD8qGco/ZOegP0U7AkBzRlS+gJ3zvZnnS7+33su/
y3+DvwDOzL82tLS+omNJwB7wdj9FoizAo7YmvgNb0r/twn6+PZSlvnNrdD8tfwVA
Gu4ZvWhItT7tRzi/6v6CvkHusr4l8XK+ib2lv7iIob9+Yqe/M1h0v+pSD74ChfE+
xulwvzruUL8SBve/Fk9bPVoyBT+XdiA/5u3fvHd0J7/t4oe+s7zKPhP9kT1/TYm/
gInwvglfJr+6bTC/1kcMv+IJtL9KYNq+EK7Bv4w9iz/pbBo/7hqbPze3qr6aV82/
TZpbv/Ltk79Gub2+rSfuPh1KKz8tqZg/wB+fP32xLj9x8Cs/pc8zv/ilOT/c9Ly/
61H/P6i7AT8uF6E+xjtcvmW9Bj/mOsi9rZONP7vw+77mFA+/a98jv0u88L/h1wU/
DQOqvyqNLb82WMC+rHPAPjo29D7mYgTAhzgLQFqsVD3S+Bo/y4SEPlZ5PD8Tx/k9
B+IdP+Jwjb+YRwW/3hvsv399AsCekGLAh9O+v4Ij4L+u54g/tTOKvx2e3z5QB8G/
Lp+CwM6F1r/N4oTABirLPoUGuL8iKUU/gmyTv/ixHEDLzdG/YF7fP5qk979IsUs/
Oe64v/5okj8AZ/y/k3/qPu3yTb9xhgXALnMIP5yQi7/N74e9hjaIvoYNa7+WBS6/
7gnUvjjiyL+i7BbA1ufsv4BN0Lsx8jTA+gWPvhd4pL+mcPm+3rSwPZ/nj7+KH/8+
qhmXvpOA973Kmyg/EKbtPlPDqj7VzCu+3phHPm2U1b361So/04iHvyBfFj8I+iLA
E28rwFoNHMACrmnA5rBZvk5JEMDmxH8/Z9Ipv+6IXL/bx3I+a9rTv0AGgr3IFtq9
L96mv7beAz8t0+K+EsWrP8rUir4QmBc9SJunPsABPz8vnJA/lqQZQJN6qj8AUaM/
Q3slvn/ID7+hQY4/03KnP9bEtj6s+SG/YTiqP6BQYz7NoGw+4wNTvjaJyz5zkyG+
goXJP5DAtj8DLQVAlf8FQKUekz+aEIc/KgeDPhPt+z/iGuu/cEpnQMqYEMA9KFhA
gGxcPus50T+4IBTAbdvHP7Aq9r86dBM/wArTv2YRa7zKo3M/u22Fv0aMHj7/GL6+
gpWZPmUnAEDw1NW/VoyEP71NvL+gqNU/kiLXPooTrD8ejIW/3decPro+RT7dI8e/
Npr2Pj6yMcAVLkg/YxLrv4TXrz/iDUDAz03Lv9C3PcDNy33AW6EAwMNHX7+u1DjA
v9SjvxvhXr9ggyi/cpGOv8K/3j9r8OS/gProPs2qGDulpHW/F2GnPwgulL8Qd1O/
7m/Fv3toh7+yQcY/GgW/PqYUGb/+poC/vXKpvzWl4z7keiK+mmQ2vnKEYL/8ecm/
t+G2PwHjn77+ChS/c1NVv6iF97/uIdS/2lFTQBqMTb8AS6A/G4IBP6Z7xr4wVrA+
qdyIvztUMr7CP9y/8zP+vlCRyL+Q5/q/hrtUwJbvPT6AE57AukTkvd5qncDtwVO/
smUVv3cCFcCnMDpAy0RTwEui4j+6+YTAne3EveR5C8D++B8/b3GSPioEXb+axKQ/
oFdtv/pptT5oq06/ag83PxZ7Oz8Cw/M/8BRtP4LDBEAIgp0/riBcQIqyXz9jFXk/
ILJavnainT63/BnAiHiMP1VWBL6Nh/6+06S2P2Idqr7y8Ig/o2e/vhpWqz9aaRW/
AcgVv9N6K79A0T+/ZmEWvsDg4r5K5+Y/0pFpP5LBHECTez+/6zxJQGP00L+G1+0+
q87uvtsAjL8+xfu/hxkEv9LIkb96ntu9A0NRv8p2+j8WNPm/ayS8P1dJxL49r1w+
INDRvjQgyL9yB4K/rS4yPlIdC0A9X9W/rU7GP/DNuT0dS1w/jPsAQCqYHj9eLgk+
LVBFP282H8BGFwI/himcv4OvqEBblVDAkExkP04eej9FLEC/asydPwDoSb0/ax6/
MiCDPzAMSr8GpIc/nY8bv7fXI0CbeS+/jbzMP8Wdxr6gm1w/esgZPrbUMD/N/9e9
zrK2PnhnY75VPDe/y5m7P4qz5T/2sbM+cB/9P0jOFL8lRY0/MMP1v/7ESr8+MQ7A
84Ufv5R9hz/gDx4//h80P8C1Ij4A6II7pmrNPiYYn74dOcQ/Uw/yv3P+Nz2JUBbA
HkGrvnHGv8DQj4k+1CoOv6A4z77UuJY+BgcFRAAAAABTC9JEtH8SxZiRPUQ6imbF
J1tHQ1CkP8W7Ey1EF14/xC1GckOzmeDB8rK2wpohbMLoCUPDuqAbw/C53sFmcgrD
R4Y2QmlXycGm2ZpBRtM9QcCd6UGWuy5BunPMQQ7PHUEZJRNCgDHivkNeCUL40s1A
9viLQnqEpcHVt4xC6CzxwXYh10FOCiPBqsQ7Qqv5jEEUk0dChmILQS90KUJa06M/
YDjVQa0dBj8jlN1Ahl04v7Yyk0DKs4FAvsYmQi1gN0HjUm5CVp6BQPKL+0Dtg0hB
Sq+vQYGTy8Hb4YtBmAEWQbL+B8IyU/5BOhGPwQ0sBT9+AnZCUUIVQnpVV0KerT5C
qy6VQoiEUEHjCdJCheikwSNihUJ+IpZBikKjQeC9JkJj/Oa/TUQPwW2RjcCl+7lA
J1SjQTlyJkFWkD5CNvqZwfUZakJCFofBU/9aQrYtoEFQld9BEGUQQq2mDL/wUdJB
hMK0QZu+QUIQS3BCj6WrQZbS60Fg8ONBaxlLQQAzGb8S94JBfE8NQROdFkItX25A
YphvQoD/2T+lE0NCrgHrQBXtDkLZXgZBgi28QcWc7ECgtrVB7EibP9AV10GliwNA
TbO5QY49rUDS1c9BZqdOQDniuEGzC2k/wGlNQi+mS0AGsG9CVqYOQQ5qWUJSdLtA
heygQtIwU0FW8c5CFlZ1QsZh7EKOzp1CFQrVQjn9P0Lu9YdCOe+IQUsQl0Kw1nNB
ri+IQqlfP0Fq5WhCU2xSQQrabUJ2JiZBBm8YQ/Mh0UGEWTZDXfkLQuAv90KKheZB
k6qBQmDkuEJqIH1CQFOQQuvWh0IdiotBKm9WQlgdR0F6/uhC8OLIQW1RGUM9QNBB
dWmFQ/8nRUKiIZdDVZuXQvrqUUPtfE5CdKafQz7sPELObbZDOhdEQuPWg0MRM0ZD
pstLxD1fBERibf/DMWW/QrstkMMte0rCfqzGwroYv8B19BXDOiaUwd2/5cLjeFXB
gqpAwsBiXcFo6g3CVVkVwdnutMGXLjjB2rnqQBqDh8DXTsPApiiwQcoeBcIzCoo/
/nACw7M7EEHHRi3DHmGPvwJfEsOyyarAZYrlwnM/v8DdDTzCw8powNfbpcKEVRXB
7J00wixig8DSTYHB/ni/v3NvIcKV05jAEcs3wlUb1sA2+QXCYtOlwDo5SMLTtPXA
4+qFwgntBMHVsynC9hzEwOB35MHTzl7AMkfCwUVbSMAZ8yfCIOq+wCoulMK+Mi7B
hWtawu5cCsGAMs/Byv5EwJdSTMJCC/TAJaMNwo0qjsAEDbfBc8AewE5BnMEXOA/A
XDONwZ46DsAYTX3BPqcKwO6Y6sGRvZTA9mGEwRMO/r8FRGfBPucgwFuFwMGzs4vA
5t1VwXtnDMBO1SPBBcC7v+UFbcE+YsS/UFhCwZUZx7/4akHBuHn/v/8WlMGywTDA
YlmAwRWzN8B2gE3BcK0FwALXk8Fdg1HAy9i2wRpue8AhVQTBPy+Yv5MlL8F7Aam/
JUqcwe5IS8BOo4TBdshhwDpyNsG4MkTAS7p6wUMWWcDDRnLBSKQ0wMNRysFhdczA
ilKZwQPRncBqshXBrmAywKJTQcHGKVXAxmp7wfBn2L706Q3B5uV6v2PsE0BLjyPB
BuRmwLTRuMDIaI7BjYXNP2hrxsETZ/K/MMB5wfuHVD47FCrBnd3OPd6B/cEanMHA
6hrFwWptOsBTsBvBCJfTv2sXksGKTnjA0ILZwEDkiD/7s4TB5/oXQMyGjcEFSIlA
cgqtwCjopT8My0w/RtcXQE5VWcCYG9o/dZ3AwAW/77+dkNfAUsgWwDqCuMBYWiLA
BkxUwCSWPj9kSITAzfpzvWUUjsDUYci/CwgQwYrnm79P5rPARtdlvzKFEsEKjkTA
XuD+wG4kGcB+TJ/AGhScv+M9ssCOr9y/kNABwaY28b82OzDBzvGovvgFDcECtYy/
5rAnwa5+AMDavP/AGzcVwFHeq8AI5ce/SpstwW3YWcCmmT3BkmIwwBBhz8DWKsu/
PpWAwNtfn7+MBCvAn2q6vnjRJcAmhmi+Zur6wKMH/r+77K3A9jmhv9KDMcCmZ/G+
rJkawIhsxL6pYpLATSBdvygE7cDq4Iq/dnrkwD0Pk78FP1vAY8kwv12K87+Il+S/
TcwPwEZVRL+1+OnAWkvdvfhzvMCzHMq+n0LHwBMHRr4TlFDBUARRvgZIycC7QH++
MvpUwLDaYj2wHavA5eS1PmCDzMB2kL2+hteQwCVWUb+oeSvAaHgDv3qR/sBsk8w+
XbUawFBcMD+SHWvAZrIePB6k58AlMzO+WMn4wPfYOz6vTwzBFKQxv9/ZucD2Jb+/
XYlewNCbkr86mJjA6YYxv6alZsBDgj2/ZrVRwIY35L449w3A4BexvgW8CMDSPg6/
/tEOwAtx8r32Hfi/4kTmvQdvOcCy6Au/OrgYwKcpAL5zT2zA40bdvh+7OcByoGS/
qhZ2wDCzb7/4XuW/en7YvtNsVsAuIxC/4szgwGn7tb+ulgHBaHXDv250Q8BEWyi/
mK6Qv51KkLzgDwXAPRYEvwpYP7+HthO/xTlKwDisHL+ga3jAgLe8vnMp18CjnHW/
SjOcwLcbK79O0o/AA9kHvyB4aMBom+2+ABOjwF7rnr+dXYbAnOeKv9g+KcCYk6W+
RjYCwIhuMb/oLQK/MGsCvzbc/L/m0wS/Ugx3v87z4b18WQXAC3AKvoOCp7+NQ42/
aCzQvyeqIb/QP/O/fXO4vmAKgMDuzpQ+ug3mv81SW7v7iDu/ZpLbvp+anr84vIg+
NC2dwCTJob92BnjALgmqv1CCNMCqvIe/xW3EwI2Gt7+ynJTAHZCBv+5iJ8AaOyK+
cgEVwNY7Jb9iwy7AwjCsvjY+UcAaAIq9pbx0wAU/FL1Cb2HA9qmnvhUF/b+iace+
j6EtwPk6JL9f5Le/YoIEv1rWRMAYi2y/dpd6wDVVb7+qDiLAE+o5v1q7Kr9AHPw8
2gRewMuCcL7BQSvAuT4Nv7ymJMAuBFq/8B53wGVtib8tkJ/Ai9xCvxfsicAU54y/
XXZZwPqoTL8uafq/0hqtvkz0FcAFwFq9pKCywBcXnj5mqkHATWofvLpWDcCGKNI9
kLcPwAa0JD1i0DHAJfqNvgLrOcDpHo2+EqQYwFaDtj6wt16/HtxPPWB47r/Q4dO+
NhkwwAjyCL9N/i3APe8Cv6+YEMCebAu/ng0JvwJbBb3YH+C/SDkTv+3dC8AGri+/
K3qCv73fWb7WYri/Nd/IvmArcb/gmws+Vav8vraErr0ie/q/Fa9sv9VQJ8DgNZq/
CoX/v9LYML+Vb52/XvYvvkEaQcCw2uC+EIk4wOPiQr8C2JG/62LjvnbO/L/jKMW+
Xp/mv5IrPr5cgwHAeDtVvk+UA8Dz6ky9gGPhv5al7j1Y/APAkGjNPlrgGMD+xCY9
khjYv/jPTr/M2qy/Os8Avzumeb+LX8e+1Og9wO7NwL4ecxXAIzVsvtLPpb9cvAW+
ozgDwAkZyL59Dva/rav2vs0Yxr9HBr6+5UN4v8BiELw24he/XVzPvqiPab8Ylfi+
A7juvy59Tb9artC/6oMFv848pL99Z2m84b0twKO2zL7yZK+/M6cEv1o0lb+XkAC+
96fHv0JENz4QC1+/Cg9HPoo/fb9mzaG+Igo1v+CUbj26+3q/ZtZyOdNP8L86o2y9
foxuv0IRvL4anCrANUAEv8ywHcB6l+I9crXnv1iycb42GgS/llyjvu3/+b7Lcza/
sqzEv7voqL/MSYPAVXgHwIFehcDbade/2l7wvxL0Hr+rdky/Mw4yvkSFkL8owZe+
3tuav0agz75OtfG/2gdkv/Uttr8Qydu+amqRvwwbgL5OCq6/zjAcvlHpCsDXCwK/
O08bwNpI9b6b2PG/2B4/v2Hmw79e9T6/MVW5vy7qx76NxMa/cKvPvl+8DcD2ere+
bhDSv860JL4GIYC/yyNmvtqzRL9LrIK+dUsfv+Vynb4XTby+C+WMviD6jL8wqAO+
K+9uv/rBMz4T0Ka/4OySvjDAxL9EuLS+m513v71lrr2624m+g6RtPuNKY7+AvgI8
OkKpvi3a67ySnkK/k5CVvbYGBMBtkQy/ExmYvwc2LL7al7e+Ci3Nvcig3766ddQ8
ghSvvrhdyryQ8Mi+Gn5XvhAKUL6qAom9VdLmvjsXab0G2pa/Y2lwvnoNFL+xc4i+
QtfHvj2F8b64fSG/zbbgvoPPVr/VO0W+i1YwvzROMr5LZJy/q7zTvqfugr9CFsy+
JbiPv/r1Ab9urPC/m6SvvvrxX7+mbqC9w/QZv9rWmr7bXzy/QlgCv6scoL+H+jy/
tRfKv0RnP7+oWqa/nnIuvzr15r6Ea7m+7kx8vz4+kr77Uwe/FaKivaQADL9wFNo9
/luQv84ow71R+rS/3RGVvds93b9aN6C9DbrlvxIPRb1zZrK/szzuvSN3Cb/eoAO+
D6u9voDLFb6idkm/O9bwvT3Knb9c9ii/Gmanvkn/lr4V2rO+xunrvYWLU78Gaty+
Clujv2/yLL+9GwK/aAttvtEgG7+9uiy+qlhZv/0CaL5Tkhy/XGeDvQfYFL+uLAK+
GGCAv5DPbDxmBYi/7aPBuzrULr8VvAy9zuRWvoIAWT5EBYm/I2UlPUpK1b/8d8y9
k+Yfv61nRL5rLpW+1QU9vruG6r46opy+2+XPv6UaBL/zDZ+/NSRKvmNjQr/fnBS9
TIgZvzvxEr6NH4C/5uxvvhqwX78AQgw9H9FFvzA4wr3pGIe/ok9IvzXepL8TqhO/
KuHdv+BAa74K9W+/PVTVvXhXYr5znN+9T/0ZvyvvNb67ZpW/0FyUvrqBbb/XPre+
LI8uv7OzmL7c1x6/CGzPvTbU874DNNI9mkshv00U7T2mGRG/q7akPSGTPr8k5qg9
f7gqv5zlpb0uVga/4DgLvkImFr+DUz2+T3qzvgJVIbw+hXi+w287vWBnBL+29/G+
YsOcvz5OOr9KmJq/C1Mjv4APZL/CvEG+i5e2vy3izL4Ms5C/yqHZvh24Pb9ywRO+
/aTAvrfZpz3EOSm/Sn49PWPiEL/qPHu9WRgAv0KH3b7VVC+/N+ICvxy2mr/7APa+
g41Dv8CZlr7qO4C/HWMQvpaPdL9NEpo6AJoNv3iR0j1q9Vy/g9+4vu4xsb9GnQm/
mKjhvywHp74DHlG/0vybvr7p477osvu+MyM4vw4xEL+mf+e+sxuovudtIL2ifra9
MibevshEO74Noiu/ggY+vrKsLb9O9ea9shuNv8PJwL7JZoG/6ljpvkJtib8GhVq+
k5xXv65z/r5mjba/ntwkv1V2X7/l7Tq+NgeLvlUZ+L124uG+Z2BAvt28Mr/qznG+
WSAsvyIezbzAoy2/RfguvtbXgr+CeMq9mqpCv0AAIbw9AGS/+hiavNZvV79ifye+
uqkFv0xSEr5GtQC/ay+WvvQ4lr4YHFi+Er7LvkNVYD4DMB2/2mgIPmYW877gZMs9
xhhMvzrfKT5NGfS+1oeWvS0y0L4Kcw6/Zj2Jv9xmRr/VUE6/zrGsvfWSZr+WAAQ9
XSQzv5LMBD01BXu/fgSXvsrvG7/6/72+mksrv+P1sL0IUSC/O5waPufom76nIZ09
xdiQvhMlJ72gHp2+Qvadvnj0Tb8O3u2+XZdov6a9Vr77mx6/C8duvkVbHL9opFq+
jH8Xv7rgVb6IwgK//YRqvVZ5o76zrhc93nX9vkjtD765whK/8gbovoXZ6r6vXxO/
X1oBv7bnr74MWZu+nhBhva2+Ab8TKA++0tYNv7p9Cr6cB7q/k7yhvsdINb8CuhY+
4Bzbvuh6Ub1qrNy+swQivroqpb6z4wK+iKo6v12ZNr91sce/oDhHv6lXpL/Wf4q+
grQ+v1Lam779jxm//TlYvqpv574uhle9bMoDv+qYC77CMRO/mnhsvl5plr5ewmC+
HdEHvRq7brz+G6a8niDGvAJNnr4AW1a9MmUfv+SRgb1oZYy/9m9dvuNzRr/tXTm+
2bCbvkI6Ij3lV82+WLl5vnL6nL5BuYa+zheKvc4dS734Fa+9o1h2PCYE3r4w5oI9
Mk23vmRAHL4+KwS+KsW6veYKX7wWIPg9WigWvo3o1jukJSK/9KaovpAVX788Ky++
EYM1v52Pcr2lCw6/wk0rvvMuT78aupa+miFMv5GDFb+XSQ2/LW+AvnpQOb965Ae/
sXoOv9777b5fT6q+yLt/vnM45L55Qru+uQa6vsCLgLsig/q+inh9vHMmjL1H9529
QHaLvqMYwL2u7gi9I0BgvXpIW779UtC+oGMJvzOgi74mSCe/gOlhvpHARb7m82q7
15Csvd2Btjy7dLW+XMiTvjapc7/WqMq+wMBqv2PghL4XZxm/FH2BvkCJSb8Th3m+
eI7gvhJrvz2orgC++sWPvDLdir5FoRE+iJVcvlYsqj5tZwi/M+dXvrBWV7/FYNe+
XTuTv401Vr4wKXO/dwKivWXKV78mGoS+ew5Ev+A90L7Ywii/xkPVvTwHtL3Xici9
BlIkvRD+Ur0MREa+6gOQPC26170dEIy9KKfgvVvNAr4yUD++fo6hvdoUHb8v2yS+
AiYav8qsmL5SFjy+9KGfvasMBb6i7Z89Zte6vTP14zuQQBG/ct6nvdalRb9WZJ29
gJzDvq+fQb36rAu/qYGYviifcr/DZ+y9Hp04v/mfnD2mWvK+ZmmgvuZj+r6jMUq9
8K05vtwqNb1tVmy+WtrrvTsmBb6YSwG+ivN6vp0liL7e2ie/sra4vmICEb8dFbW+
pqdHviqpAr+qE0q+rvTXPL3YEb1YESo9CoCjvoths70H3QO9tu45vTIGE78zDQ2+
oIeOvrlZK771JSS/2pylvkCpHr9jGoy+T9cXv5hVC7xqh7y+lvIQPjqcFL6i5iw+
D56lvsau/j1DD9m+a1RZvbsJer6SOSC+2Gi+vsnbwL0GipS+/icLPh3UzL14cQ4+
Djwyv5qwMDxDjFW/LJkXPgVtqL4Q+dY8IHSNvphVMrwjos6+UuIXvdaVer6bbr+9
Fl2Hvq2rJjyVItC+3ueVvlhhf74f9Ka+FNwjv5gNEr/aQVK/rrcPvyZCHb/mvom+
hKa5vrrgNL55N7m+jdZVvov5u70weHc9AtpPvqoUPr7KIc6+t8GkvtCo0r6Kcau+
AD6Ovh0ttb3ITNy+Uww/PGARjb59BDa8KY2XvqZflL6Y2dy+aryNvYXZHr6WLBS+
Oz9YvtqtZ772Y/C9wgZdPbiwz77lkyS9bg82v5o2Xr29WtS+oy9kvr6eBr+GjYg9
5sTrO7D+Dz7Y0dG9LnMCveYijL5gxEy+34QfvkiCYb6VDGi+ar/uvRD7ab427869
1YmLvjCtKz0lpIO+mqOxvHA+tb4qxKm9Lah3vsYhrT3eRiW+Ob1CvSZMHL7ldDm9
orEgvy7Dwbxw2Sa/OyhPvM0olL6nWb+9QT0MvqNs7z2uur++EdcAPcbVbr4jj3M9
Dj2BvvUtob5bTue+60v3vuEqDr5CQ8i9n+KLPdobmL6VDIu+G7xOvv15j71OcJ29
4jwovnMMDj1qJwC+KqbrvAqde77qJAc+RtXPvrzsLT6Xf7C+6GtBvn6gn77YskO+
sZgrvjgJjb3Xt4G+vIq5PMuV6L1ySZ49domQvhIhU75wmfG+LkVCvm5qh76JY4y+
1q8svvWAnL6O5aO+Q3GMvU066b5dIgk9G72AvpR+wz1gibK+DpM3Puoeub0G/2u9
rW0CvSJxLr02qpY7UBwBvcLDxb046P48WhDtvTMrEr2pvqS+qSqGvTawn764ILQ9
cz+TvnV0ED45tqW+phHbPN7yub0ftYK+gEIwvuV93r6Dkv2+E1l1vkbZF77YLZ29
aKoEv0gia77jxB+/2WS2vsIPWb6ZdJ2+XldRvkzytL1//oO+DcmAvstx+r4TZ22+
OgSJvtC5yr34LUa+4G95vlqGpr4KHrK+usbcvhI7Pb7jVwa/yv/zvfp2y77hd529
A4OAvg+3CL1WiHK+YwHsvXqce77d7im+Fu2tvQpk373Selq+s7o7PWIuab9GANK9
5r5jvzrYkr4mYwq/UjnQvXM0sr5w9se8nMCDvlNdCb7zK/u+DRTnvYu+NL58r5a9
tUyivf79BD0nOB6+ylGZvSgYJL/TJXC+9mPqvozqCr6ux1O9IusfPZbUvb6WY+c9
YkYlv5ofibr/E0q9htHrvfYrDDy+kHW+vcYWv5Z5Gb2DxlK/gPzIvaAJVb92Scs9
5vKjvgApS7wYdz6+VmNzvmjyBb/IIAW+BpIUvro86jzTRsg84L3nvaBWEb7lerS9
iycgvrV01r3ABlm96CalPGthjL0WIPU9IFgtvtPZdj3pr0y+OnEFvvvBiL7qVWm+
p3CtvTt/wb0+OVi95nIlvdIE0L6yMwO86AwRvvZABT7FZo48AOX3vdRIoLwzfIa+
voBDviV8sL7Vxyq/YzoVvw7JAr+HkyG+Q/9dvl0S8rx/GDW+GJRQvtFEpL7IcDO9
eHuvvltUSrzDiDq+Mx/YvVtlzr3GKcy9jQXOvUq8wb6WAHq+iHKXvsqB476aXxW8
+1npvrzwJr4zEOC9OzT/vVtxSb5/cMq9bkTKvjaKg74XThO+/qUcvkiWL76P0yQ9
hrFyvqaZ4zt6WRW+Fbi+vUodRL6fLxG+XcxrvvtSSD1b3Vy+OHsUvqUOLzzKYZW+
wOSNvJoJ8b0u6g69oGcWvgRau76j0Si+evw1v1DPTL7rCOG+PbsCvotLLL6YR8I9
hks8voD8Cb4y4zG+pnMcvs1gwDsGVqO+JtAOvgvx6741DZi+SkggvlocM70NvJO9
efwgvW7jAT1bmNE9wLKTvW8jxT02x3i+YOcGPDGDC70UDD++RnhOPvQ8lL5ujCk+
NTWtvu09YLy4HdS+LASkvQ80sb6b432+gKF8vtprVb7h9Ze+pt5jvgIZgL2eXK2+
AH1lvaXe0L0WVQ++vVqAvtXhEb2ATdC9pvxjvkhnTr7KDFe+EEwWvkrAv72qlW08
tr5APPZGgL3mkFa+5uzVvahoxr46Zno9+iOzvr3FH7wO+eo8s+xRPTD1WL5CiqM9
+1qVvr09jb3rv6m+qYQevnrFH76m/X69kVRBvhATIL0G8M+9sPqHPA7gWL67VP29
5PsmvihYGr60AIS9cVK3vRt1+b07ff68uJeSvi06cTy9382+BVIwvinaib7VKAS+
szQQvuZiHL6/9aS9+O8HPtoc3r41Q6698ojevv5KDr4GPfu+dtCsPZIXgb464gw8
TQZ/voa6RjxtG6W+e7tQvqryhL4eBsk9k7VavtNopjxSlc++A1dsvpMdp75d7lC+
mr8DvgbMBr5zor6+4H+5PObqTj2TLkm9yki+vUV7LD615KW+If4bPbPZx76eFiu+
5qmkvtKFjL3iAoK8rymqPftMF73L0am8Ph85vrwgCr6yMBC+6YKMPfKyYL1yZPS8
Y+xivvG7gD0T91C+m6KFvWwrjr4j89C9knvrvadurjz26D++aw9HvcPRG76+PQk9
Qkw2PU5p3rxbfSi+b4ixvQacM774TgC+mgGIvj1eeL6Vgki+oj8uvCNhEr5KIPS9
uvaDvYuOUr5jVhm+6LiQveL3+L2umpG9tqf9vYe5Db4OnDO+hgpUvKsD8737cs49
y0KIvuKhRz3iTZa+FfZGvsIdXb4IvrC+5NsAvuvbo74OgqO9DYlvvc7KJ776Kyy8
34ALvlu73b0ScKm+S4o6vlLPu74aqLG+ymGUvurG7L3W4Ii9okqdvL2+Xr3BEAE+
ildBvXOoIj6TcDi88/vePbJCSr7axho+6kcKvqgYXz2ATx+99hU/vu51gL2IllC+
fpC/vZuOAL5YXxO+27vCvaMwkjwyF7e+/uIVPSgUZ70zyp29elCGPprQdL7eTv89
smVMvjZuNz1/PQa+xrW4PYOgHL17HdY8Ux9rvS2hMLwyUM+9eECdPcgxWjyt3z29
dUFNvfpmQ74uqm29AfAPvrvFIbubWra8YWgpvl7ipLwz4GK+mjs0POuMNr4L1bI9
BrOAPX0UqTwaiku+I4sVvvvCar6QVFC+DWXwvQRgJb4bbzu+8rs9vpCsVr6d43C+
PXnBvseDLr4qnoy+ZrD4O7KOOb7VlAe9wu1TvpbJg737U3e+Fn4dvVLnKL2+4A4+
OqA0PZVcRr1L6AG+pHkSvbyyEb6SZh4+krC6vQoecT0mEX88ZC8MvgmbQ71EXyK9
DfqDu8NJrj3toiW8U5mjvdPWhDxC0kG9lf6JvWAojL6O8jA970wivv8Bx700Z0K9
mWGCvaVOg72FJJY8w6eavnP9wDtSXQe+qRK6vrLKp72vlIm+mcrCPXjctL5l9So+
rXaJO1Br9D3uaTa9srMMvmNWp74iP+Y9rRXovt5MDj4Lg66+k1hgvq5MDb3aI5q9
bl5Hvn3wer11vli+dUhIPde6Hr4tZwO8q3ukPYLrq717PfA9Yt6IvbOwFL7GmgU9
xSDNvhBAL7wweJa+DcntPEKBTL6GDRC8qzGXvk6ieL5ngBi9UGRyviv/Wz0Z4je+
Cp3FPf7ayL3Ntw2+WgwtPI4rF76eJR09PtHtvSpzoD1ytb08CtQDPgJmK73DMwq9
jqaZvpIiUb4CRIW99Uptvjbysb1KToW+sL00PcvRTL7ee4e9A79QvqqMV76NJaw9
8HU3vt96ST7u7ha+muZ2vTbUHr4d3pk7yhaMvtpABL7LUbC9DxJHvTgE6r322qW9
AT42vg3cUL7WQ5a9gpIWvEhvVr1zGea9PLIBPv3X470ty5W95Xq4Pd2sJL56IxG7
a1EePa5ogr2mpwM8M8U2Pb0Llb6gw4a8arIGvujJOL7faoO83nI5vgxRhL2/LJ29
BMHLvV5Agr32M/+9mpvivDN8pzuYQkq85CIdPXq+qb2ciJW9/XKwvTI3Fb6TP9i9
MzUPvs2kJb4DJnC+2vc+vtjGRL4dW7W9lkt3veJo170hvhO+BWYevurqhr3KxIO9
Ce6RPfJHEL5auvq9q57lvZ7TAL5Dkj++VoebvnraEL52Oim+jf+avB3s6L0uCgY+
0K5ovj7kqr0UBgG/NE6HvqVArr1b2fy9BinsveMa4L0Wf6e9CuAVvjOdSzo2hZy9
jWN8vXEFiryrm769OlJ8vPCazr1elzC9DuWYvWLC2Ty8D749QtK1vSulW74PGTm+
o4FcvuBf0b3AVK+93LNHvbXRj72j4f692g+LvVkgML4IH5G+OaSVvhMK4r7W83S9
vlidvpDVib0Cohq+3jyHvq2gVb0auxO+xsefuxK8tL08YD69hlEavY1ma704t409
krgQvq6tmz2SYYW+BTFSPmgdQ74GpmY+0q1CvrN0kbvmsTe7iLAIvvkXKb52IMC9
MxONvX67Cz3TcNm9UlGzvUJVCr4AqJy9Ul3JvbMktL2Hdaw8RmqQvaUjI77WDgq9
ZU19vrUvwL2ql9S9pn4Jvo5nIL1Om+u9luZCvT5Urr1r/iO9EvPfvStIfjyN0Pu9
Yx8JPQL39L32iGy9loETvgOUlb3y+j2+48C3vEoQVz29u4i+uA7HPS4H074roL48
ZWVDvt5biL3ypL69iXQtPW58t73NdQ47S+Chvc2y2rxy1s69YrZTvOUpfL5w4ge9
FCIzvsrYGL0NGDW8lXrmvZcqub1OSWs9qN1DvnHRoDwyUa29SpfxuxpiqL26+Xu9
cKBhPUCh0L0Gxr69UBbDPbBaSr5Q2We9BhMTvoBtCDuA0V29Gg55O+jtdb2/Uoy9
E7gavTBHTrymLym9dIiVPbj0dzxbJYg9hpevvMCWgTzQzHg9QE9lu4Aacz5eM8a9
FeesvRZHN77lwIa+TsmZvQRPLb7hBaA90+hevWD9bTzKf+O9FlZxvJDIKr7Kg269
24QKvroopb27QBe9Di44vb6bsjynzAW+05qkuz3BGb75JwO+wFmYvTaFfr5tKBw+
EFERv8UZOj2pS8m+cEk+vdeuAL7WvAq+85zfO/Iu6z22No29FdMdPq85KT3OCX69
fkFlParjIb0CIFA9uhF8PCrI7TwjOt89yqeKPZVKdb4SACs+K3GPvvjFZT1c6ri9
uqldvkm9yL2GL+a9vuAmvg1ncbylrTS+tYdEPcjXGz3e3Wq8vv8XvasZNb43OIi+
PNUNvtaSRL7t8I29R7unvU6Bgr7KX6G9VuaOvk2k97xo5D++gCg4vtLH771AM/O8
pva8vLDYmD2jmhO9vmK/vGhp5rx7x6A9sj+UPSbyKj39l848ScCTvW4bqb3o36C9
xsAjvlpR7b3QFfu9JWUKvYJ4Kb5Bjgm+jVfQvOWIvL0eAVm9e56QvAtM6rxyDtq9
9Og6PdYPpr0C+gM9NFwqPesXsD0RATw9vRKWPdpTbT2ada28gh3WvWb8br5m1HK9
dtx/vsaaGjzD5/G9tVsYPSbEOL36tg49i/xzvanjhz3ZZyi+4m21PSqYz7197vo7
Q4GqPF33K7ypla89k7OsPIxeDz0zU9K3im9EPejMgz0dSH89Dk3lvAuNuz2K8J49
QOlKu6cUnD3VwD+9V5Q9vs6Bhr6K/c++jr8uvk2aGb4Glk89VsrovCpclz32Lg6+
CuW2vsDp+b3LJAe/O8mivJUYJL74gw29MW4RvPYs5L1S/sY8xzCavWZXNj206CG+
iP/UPLYHAL4+7a+98a4RvhasJL4NONk9LomPvqMLpTs9lXW9IrBEvbq8kr7indi9
pctKvkBBIrzGT/m90NZ3vSAOA7vkSxW+PjMqPKNNFL5lZyi8pjuyusgtUL3AuQw8
0PJ2PSo9Kj3zuo+9nS3ZPbhJDL7h8Tq+mKUIvRa1lr7yFX4985KhvG9tpj1zSEs7
ABa3uaq4b77+3Oq9sw5VvhReHb66/gY9/k6CviNgET5Mqpy+s87NvYBjBr5cchO+
xRHSvUI1Cb6h8Zy9PlLbvd56ab5lZ509QX6LvXLOuz1WVi277YI5u9GunDyU9AW+
ohkWvYqe9j0zV5S6xqS6PGnqo77AJ76+xuF6vq1T0L4WUFm+unm2vuDXM75vVyu+
whhavgpy9j1qdy2+arScuwZe1bt97Ya+3jVGvSJxQ77Kkd29FQGtvjbq47yNFk++
2BLxPTPZczzzknI+8Ji3PB7zZz6gqIC+6CWVPZosxL569BS+y+fQvE3Por4Sh/m9
LGiBPPD0MLwh/569BXqlve35w73FLSs9TmdMPMn8I707tVs9utx8vo7uPL2GeV++
tZQ3vo3pnr0Tuty9BprXvTiqh70C5xI90mcXvs7XpD3Glw++yMGAvICLgr2lmAS+
3iGBvZ4kBL0Ogaa9eukbO6U1kb11t4S9rTUAPUPgFb1OBqC9uXmlvHNrGb4iKzq8
duVbvg+Ykb1WSnq+Rblzvtjuub3fQkW+wMssva+DID4+fae9gykWPrOC4jvaIFy+
kMDmPcbqnr3NSY28riwavrOBl7xuBF296mU1vsIfEz7ckLa9TZp4vcCokzvohs29
F3QIvT2fI74/3xQ9IgH0vNXPOL1NZKI7hdPAvcY9uLwaxaO9dHw/vcUHiLyJygq+
KnRQvcBUFz0lBf29NrVZPjd6F76meAs+ktOYvbPRYjtOv9Q8ZU/4vQrkhLwu+wy+
cMc/PGPz+b2utp+9E25LvX6EYL4w32m9Ec+/vjjvb76zT2i84eS6vZ0Lv712ysC9
lRvkQQAAAAB2GZdCEia/wm2b/0E9zNzCHm6qQcOniML6xsNBOMt7wca6f0G4+bE/
AISzuxDgy8Cb7DjBjuONwVpwZMBC/mnB02HhwHNSoz5mRozBTaWJPyvpvcEWyyg/
ahWVwDDQ5MDMLZzAHcy0wEoFSkD2+di/vv5rQaq3pMGqeptAxDOJwdi+Ub/mNyrB
Grs9P3DQhsGNRZK+ZgluweqKgkDrmzHBbZemP1W548BtLp6+yDeUwcjnaEG0QwfC
5ucvQX+mGcKchMNAZvvpwUgVDUGD6ZfBlhMSQbrvtsECV2RAtWKXwVeMQkGA3djB
9mNsQbpmC8ISRqNAShHkwTLW3EDNWs3Bu5X1QbAvbcLS5oFBAuU7wosBlEEKBUfC
vCy+QUpVO8IuRNZBvonzwQ3MKkIt7UzCnnQFQumIQsKLQOVBM6gpwqkQNkI10FnC
VmuHQmuWvcJ+eL9CTVHNwu4Rt0ImIorC0BSAQgUzzsL9xoBBbB6jwq3p7UGZtafC
WKUiQgq/mMEg8KdCTZFdwlsUyEItu1HCMuAYQy20mMIQZgBDvWm8wlG9AENch7vC
WgzaQpKkX8LaQslCuv5BwjI420KAhE3CmsLIQkO/JMJcshBDu0wQwuWaEkOTq4pA
pnjlQ/lpicKuexxEAgygwipEPURZu4zCS7vNROJgAEQtUthEpRpkReP5+MQJL4BF
1WtXxaEcAkXD87DENbWxQ9WkgMSWf/VCkpwrxNakPkLdnePDBr/nQT1JqsOzvn1B
VLcUxJUJbEHbp7bDBjSOQdp3acPITKpBsOd0xNU700O9X57EKvaAQ1KLGsTuF//B
An6lw85G3cHg/x/EYJjxwg3PTMTefgbDECyfxLCkasPam7nEat2ew5YWkMQmKjrD
o9i4xI9GrMLL5frEIzLtQnpIxcQwJjnEdv6dRVKocMUQD1NFYGE7xAjeAEXqssBD
yAY/RBdcmkJoLbFEEA9TQ7jZjkTpWAZD+tIuRJQopkK6JypEEsTSQrbKrkR+kEND
1Wf0RJVKmUM+OlxECk12RFK2u8MNNUBD9nylxO4gWkTdirjEYBhNRHMbd8TSkgZE
lw4exKYQv0PgZmbDVk8XQ3+0qsM4CVxDbhAqw+LQAUNoH0fCHdswQuM0+cIQNcxC
uKkEw9Zn40LyO7TCCa+fQlDM+sIrVfdCQowdw2sXHEMoycTC23/CQqC3fcIGhIZC
IBBVwlPbY0Li+q/C0zbCQs3+GcOaSSZDI0PfwqqP9EKzt0rCZltyQj5vyMKGz+VC
5syEwlrMmULulTXCGttNQo34GMLsYC9CXY8IwvjbHEJdg/3BksUSQmY2XcIIn4RC
Bfj0wa1hDkK9QcLB3R/tQUzKLMLQjFRCYNHiwb5B8UGeBovBi+eqQY0V0MHm1/tB
gB2vwcM90EGxxrbBiFbbQQJ2EMJjfCVCQ+0DwrjrEUKKTM7BCK3kQbIpC8K2gB5C
blYywpb5TEKGeozBiVOoQaZ8u8GV98ZBD4wUwssEJkILi/XByQYMQpJluME9hdRB
rSX1wVt1+UF3XwHCo4n0QRA2V8JazVRC/hsUwv9NHkJ+vIvBKa+iQUNf9sHt3OJB
jmtawqMIYEJdEUjCiTIzQrrxV8JxFgpBgxjzweajlEEbYsjB0GraQTQ7R8JD6zlC
kt4EwnOm3kFz86nBVBq/QTu/cMJQ/HZCp1wrwgawM0Lim5DBYBucQUoL/8GFLgdC
pqeQwVbWYEGAa9vBE+C8QcWr9MGmSgdCCqhpwZjtjUEXsBvBtnA0QcaHpcBuL9lA
IeWPwbP1W0FnwqvBoh8cQYLKfsGjjhBBLXdUwVPNgEE0poS/mP+BQJ1FP8Ho5JbB
YOf9we1S3kBN1TW/JfKMQbsVrMGaUIlBHIiuwUVdGkG2x0PBEvQaQcaQmcGsYRhB
xQyvwfM5RUHNxfPB1ASsQab69cF+uUVBtVwLwhgRp0FOFI7B/VamQWP+gcESmjhB
xtLgwRJlNUEqMw/C0xudQRD+ocHmd3ZBBjp6wQhUDUFLpArBs6P7QJqD1sBynrBA
wei2wR26eUF9zXbBMiFOQfp2DMEaRdBAG3AfwcUztkAzvnbBu0ojQVoHy8HNkntB
WFvIwTCYdkHCIFXBooEIQWv7CcExGKVA/UvUwHC3gEBp9y3B0uDxQHO1McG/AgBB
e0NfwXLWKEGFJ/LBmMmiQRC+fMGaFRxB9tMJwdKptEAOxlTBthsTQSUjbsGVqx1B
464xwRKe5EA2g/HAKDubQLN1ssHVamxBnZ7swNMcmkAuiRXBVZnFQLa0mMFUpEVB
DEqkwUgWUEFldMTBVl2AQYTUkcHrIzlB1rMkwVKF2UCDRWTBTgsQQUb8JcHj3MlA
Nq4OwVC1rUBGsb7A9WloQPhPyMAgnnRAs8fPwL7xb0AKtqrAimBTQNIX5cAJ2JZA
lfm0wE7IZUCqkBXB5b2uQNOKBcECn55AETs2wdVA0UBNEKDAzVsqQJ6SC8Ga751A
4hiYwbaGMkFC1L/BMPRWQet8IMHxDKlAKl6ywAPyOkDgJNjA5sGKQOhF7MCNo2dA
zrkqwRtQpUBnbhrBDlKpQG0NkcEOVxdBOC9dwd1N3EAqYEzB7Y/SQNBsKcFGYbhA
S890wUy9BEE2TTzBoErbQPIt7cAKj4dAcCvfwBgXc0BKzjvAQHG+P5+AqcDSGjBA
zYNgwHVV4j/gftbASzRTQP4gisD2KitAGGOOwNnMEUD2uOTAqrFZQDaIPsH1TLVA
PqmxwIZtJ0DFswPABzGgPxp9q8CzXU1Ay9NzwT3l9kAzT0DBHp26QLTCKcFCw6VA
vvSewWl2FkGmll/BTdjOQMZz+MBlb1FAULXYwJPsUEDt/QbBSBlxQIOjMsGPmoxA
d8EqwYC+iUCl+DPBwh2XQILY2cDwXz9AnIkFwSLAb0AwKonAV84GQGbAFcF9sopA
O2w1wZUapkAS8ufA+iVZQD3e5L8mSkU/2CAvwZcBj0BmYhnB8UCEQL4kE8GQ539A
K0AawdXBjkAIsGnBIuXKQKvIZMEIN71Aeg42wTrHnEDrlQDBhV9VQKAq+cD2uBhA
kBt/wYN+lEAg3wjBIhE4QIxwo8D2rPs/nn+6wJAdFEB9cAHB7nxTQH7pIME2ZIBA
vyYIwfL3OEDaZBfAns9jP5JspsDV+fk/lpwMwU7KU0CeMBHBIqBXQJILycAIBSRA
h7/Iv1dILj+Om7vAak4dQNYv58BeBztA+5aRwFZ73j/4eLfACmYbQLIcg8AXbbw/
Y5Tzv+1sKD9buOvA7SxFQNmoKcGl3IlAAODowPosK0BLza7A1kvUP3ZNH8HlYlJA
lZb0wDCNN0DSs4PApim+P1G8zMA39wlA55+mwAYL4j/1PrLA7ZLuP7VktMD+7fA/
lK+NwEgSxj/QaKLA9QbYPxZZyMDGdgBAmeGswO0Q+j8m9azA44/nP82TgMAZuLY/
jmESwSzKTEA2utbAy20VQFa5hcCW+7Y/mrD9wDrRKEBeU/nAjsUfQO/uBMFTdh5A
NtidwIcRrT8JuxDAp085P7MyP8AqRpY/qGLcwMpEI0CixqPABkziP2i0b8BUNY4/
gjglwUi/NkDeBaLAElfFPyU2bsA+S4E/DoWowNVOmz88KajABtGlP+pAssAJE8g/
jQAnwBnlMT8yc+i/ph8EP/I4pMDaPso/VdtHwBt1cz8/5yzBRqdPQPBqGsHGhCJA
5VTmwBA+/D9Y3kLA+vxdPy4t/MDTDn0/cGIkwcBu7MBlmmbAcqIWweDfdcCHXCDA
M41ewG79Hz7OMRfA5U7LPgaZWMDoZ1Y/t1mowDNtsT8LTMfA47bhPzYVeMDsSIE/
xcmFwCBIej+DgtDAADGvP4od/cBCROA/CYMAwbOg6D8HeL7AwpfCPxCOpcBVzKI/
hfSXwKawkD+jmdPAFEW8P2YFDsE4f94/6C6uwFaqmD89hFPAGt9IP6JPS8BOeTQ/
SRE+wIWUQD8KLxDAANcbP4URecAwuTk/OsV2wH33BD8Q7W7AMy5fP67tvsBmubg/
WL+CwF2JZj9WtJm/CX9APlZYHsCHQgc/nXsIwPNa6D7O2S/AZhoIP/JP0sBSG7M/
u5t5wENuWz9LFQbAPlvYPobc1b8JSZg+TvXCvw1Sgj7YoHu/S2lzPtDrT7+14mU+
0hIWwCpm8j46pKHA0rOQP1m4L8Afthk/Zh8VwBOFJj9eEj/AXtM4P7o6QcBtIho/
8+YNwB6Q1D7kZ4HAbp1fP1pbiMCOAnU/+KyKwIMhdD/4fpHAIz5UP2rP9b/usq4+
QvSuv2bWuD7gpBfAQ9EeP0qMlMDeR5U//pmnwHqCmj+OEqbAI5KNP/5P279WSvk+
x2sJwJLTAz/2a7q/Bu9aPqNZmb/ie549i7xPwM2BAj+LIGHAotwSP7u8msCKNYM/
9AuYwIvdUj+WqWrAypE4P6JB17/CE8A+Gh7IvxaMkj65pArAu/DSPri6aMCz4GQ/
Tvitv7pzoz5CQcK/bte7Pjg/ecDYCWA/kDKwwGo3lj/W2TPA1tEkP946JcAGqQA/
vQdOwAX3HD9WiCPAf1jDPmzbL8BGqL4+Ad+DwEin8D5qlx/AGeWSPsUaAcD0CaY+
vKoTwFuOlD44qlzA3Z4DPyXTvcClrlo/NsIvwHO3Aj/giv6/Ih6dPplLHcBjvcs+
+7STwHJmTj/g/XfAUiPTPkOyK8A6s4s+TvAUwJ450T4Nr4XAUl4cP6EvRcByeMw+
U7IMwMvzjT6S8YbAwvw7P8YUr8DrWFo/khSewJS3GD+emSLAljNrPrcmIL+ArB8+
C88ZwJ/tsD46o1vAuADqPlcWIMCLQfk+41wVwEMI9j66+QHAXYVsPnIaA8DPGa09
L98XwJ6kBj7voBPAGsqZPedlKMA1rR4+t6oJwLWSkz4rkdy/HShGPvvv7L8K3G8+
3a7rv1UYXD6WrJK/y0ovPr5sGMDI0cI+eteiwPwSOz89iIrASyc7Pz6iJMDNFro+
mpmVwAVFBj+THILAhmT4PjSJJcCY0Yk+/QSkv4CTmT0q4t2/3aWvPeqT8r/UKZo9
6z79v+WUqz5INCHAoxDzPo+kicDqido+3SA0wHoipT4Gq1rAyFf8PqM0OMCisIs+
4YG4v0Oy3Tzl92nAq/zFPjaPq8CFmAc/Dm3KwCL3CT8FYWLAWDKZPoB3JcCD8Hs+
g1h5wE06zj4NXWLAvW6oPk7Drb+iriI9zsnvvxpGWT7P8h/Ae1KZPnUw978jf1s+
IG1fwPCKtz66/ozAmnL4PmFdg8DNLpY+O+1pwH7RxT7Sn4fAm4XXPvUrSsBoqCY+
rooFwL1RLT4jr9O/dLhHPhCbzr+VvSY+Tarbvx6lBz5pLkLAMrtePvuVg8ACMDk+
BRBJwPCOrDwbABXAE1c+Pb9OFsDl/Fo+yJQYwBuDaj49+My/Nt91PlB57r+IoxU+
sjD0v0jGtr3AV/C/i5aLvcgYBcDmJIY7MJRawK2oGDww7xnAFi28PcC5XMC6/rg+
UGWXwBZE4T7dh2LAGiMKPlbpWsBaGSI9DKMQwNps+7v+wkrAC32UPhrCJ8C5jqA+
tcsQwN9fsD1zev2/oDJqvalRnL94uHS9zjX2v0PbWj3vbwvABTRbPg+2FMC4wKw+
ZLIJwMBU1j2IdPK/wVgOPvGeDsD9whc+fnckwHPoaz1ZjCbA89MBO9pIAMBwMyK9
jujuvz2/zj2TqFvAsliqPuAfW8Cg350+MzYCwMAB7D35nIG/KjbFO9lbqL8SDT09
UdwEwLsnBz7DCcTAPVBmPjqz/r+CTKW9eqVMv1Py5bvLXJq/0yLkPPvpor+2Q4Y9
5vWIwPCp6T6+DZzAt+m+PjbvbcBV7/Y9WOJswK1uVz52R6q/s3BxPdEYjr8gS7S7
mNQnwGTUgT1o9grAppADPUPHZL+zw/a60KJGv3BmU72Ns36/1CILvTia2L8WAQA9
Wnnwv0WwjD0Kg0TAICmnPBFzPsAG87m8Ln/Nv4Obab17cOa/rRR5PfO46r/dmtw9
cAKNv5POsz3GLW2/luqgvChd/r9ArKW9y//lv77mCT2gXFa/VbJrPE46ob/bV4q9
gNofwN3lrb11OUvA/aBVPQWiDcBdDkC81V1fwJR6t73eaRTAqBtUveClMsBNouu8
M9yUwM0FEjyQbTfAFm5xvB0wVcBcxTQ+dL0SwPWdLD5NRr+/6N+/PD7Zx7/juNI9
rjMDwEUJo71gxhfAlNOlvVM1z76tYV89auchvwDJb7rCfkG/NRqyPKDVT78OYx8+
gdynv8JskzwVCgfA7fK+O3KMVb8rDCi98Hv9vj1Q5rwqDvO/dVwPPLjndMDIbeu8
qipVwFJXqr19w+u/HTlVPd3sOMCadyu77enZv+Pykr0bMC2/KhsivVdXir/GpCi+
siGav/OYab6FOC7ArTluvauEjcBllzo8XSt1wCqmrr1is0bAtXM7vv/DQcCikLy9
luJJwGaQ8LuwUR/ANaz3vcXcyb/NrCQ7s6PevkBqMrv7YEe/ve2PvQuwab/egT69
3S5/v+c/izzmnm6/lgOfO2j5jr92gcO8larzv9vufTwTrIa/0+1bvFWWTr/1A+i9
s8LYv6Y8073A+9e/OaetvW4+xb8NCQS++16ivzDJ3r1Gw9q/zRBUvWL007+aHPe9
WH5nv9LKD77g/KO/4jXEPRNMsr+NFjm8LjYKv0DDkLruLR+/e85MvNa8Br9i0gE9
QslNvzxkBz5qWx7Aqy95Pfs5SsADuc+9UuPUvyVgmz1afTC/gnyWvWCokL+T0M29
1jG+v2Xbyb263MW+yiGZuzjwtL8A97290zPTv53mn72em0vAvhc1vtuTLMCrbDi+
iIr1v3M+f76uu02/U1UtvhMjDL/OWge+i3kCwAJ+gL471hLAMB8+vkoyob8jWsq7
6/+/v1CAdr3C/uq/9rFUvgoqnb/eyBa+gtj3vxMxXL5CBPO/ug97vhOOeb+TWc69
paXevl2EX706hzG/PnrQvZrdRL8tCPq8woMmv8saPr0q4hS/74G5PX1okr/DJFc9
egYdwH2wiTzDBhrAgL5zPM6dsL8WZyY8Ctprvxv/sDzWYMm/OCycPBsV7b7WCB+9
Tyc7v9qkTrt0HYm/2O46vCQwsr8oikm9Qya1v/B1y70ifOy/fssnvptut78hni6+
/pWUvwSLub0cj5+/Vggavs/QAb9Qz3Y8XTqCv26SnbxxZ5W/M5Ipvt5Hzb8SDla+
DSbIv9+wSr6xlYO//f0aPOviyr/eoEm+KpWFv+KuGr56HCa/5vlwvSIilL9Vq4S9
qMBVv2YLzTrH2Ie/FhWdva/2QL+1nZu9s2TmvqeyoL3gXD6+gAtnu05/h79174q9
FsObv3v+IL5wede+8yMNvRGCLL+sSqG9zUX8v1PAtL5FQNq/s019vuDNxr+t4+u9
E2GTv5eDOL5jwpi/TuU4vvgVN78Ib869kiSyv1A0t7vDbtS/M9hcOyO3H7+rukC9
IHfXvz2MKr2Se8a/zcinvQMv5L6BMra88FVCvyzME75DbpO/8oIuvmImtL/L7Xi+
AG3Pv6qjob6Pc5i/OD/QvUu3fL+WmXq9n95Gv0qOj72E2pe/aWm0vbF/qb+IozK+
hrCQv+jEMr0RdATAnbcdvhjt9L/KhBS+BWALwEpgGL76Qg7AW2JFvviVC8A75JW+
05KqvxDDgb6myte/oxzWvlrv8b/iKo2+RdJgvwJk7r3m/pK+qtWyuyI9or6SMUS9
zVCuvrdUJryfSpC/QcIQvkU+hr+9M0++bZ0BwLObsr6gkPW/QriMvs3AcL9wD0K9
JBu1v2BfobvguTvAu6KJvuV9aL/Il4a91r2Mv7+rFL4dDAfA7Sl2vjYEcb+tdBi9
Rq87v3Ums70dW7e/ymIFvi2Qv7/oDPq9SphGv9Z4c73WhXi//RM8vCtIzb+x2bm9
HaXmv39rkL5itr2/czdvvnEJpL/rxSO+KexKv5Dc4r1AV0G/FWR8vVs9bL+cKpy9
adQWv8brjL3Ky/e+xM6mvf5Oor8r3T++KDX7v/XuXr7dbNq/8G5yvhAfz79Ql6e+
zlP3v+3ym77o8QLAcPe4vupkPL+Fxq69tfPHvlsGU70r1yS/OMKfvYD19r8uoJS+
u6zjv5CPlb6G8x2/z6gUvmsPmL8eyI6+Ulmxv6Ych74kkom/LNO0vUQskL//dja9
aIrMvy3Gir7Gr/y/QeSivmh1BMDbCPO+B7avv1oFKb7Lec2/GwMAvk1a2b8duoK+
lROMvzqAZb7g7n+/2C8kvjtSk791v0G+fTdBv60a5L1uwSS/LWDmvUXvHr/4yD6+
GdmRv6H+jr4vary/cACYvrWNib8z97q9YTUVv9WwQL21wa6+5VVMvaP0n79WKZ++
M0I0vxABRr7mKUu/K3zMvaq4T7/fboW9wh+Jv8UWub1d3BDAaItnvpsjm7/bk1K+
x/MZv2Ay/L0KA1e/XY0AvmSlkb/dS2O+LBo6v9OW970RtBq/Dgs2vWLXbL9qGuK9
7vmBv7V1Ib1+kMu/K/9bvr3rsr8Qeam+Wn+0v2U7mL71bmK/6xuzvXCHW7+CsSO+
+gWqv9JYVb46VUW/ctyrvSDu+77qDAe+2vYlv97NHL6jLoG/CYIeviXel78CiiG+
KKtCv32jaL5YHCa/AHD9vbkPkL9XRhe+EsEWv+tZm725Eh6/pd8jvfOil78zilW+
0CnmvyVMtL6uy3+/agIwvn0kE78M3Dq+i7qOvzvyRL5mVZe/CPRCvtq1uL/Baiq+
f4Owv83AFr7wNHe/Yps0vjUGDb/3gcq9uvGrvuaq4L1Ygee+6UmkvZqXKL8ujEu9
CTUOvhD2vrxet9O+optCvoEbl78ejaC+pQXlvyM4zb5gI5G/JpaDvnOVn786TFy+
ghhJv/0Co73ORIG/ukvbvYPGh799sdK9tXc8vwo6/L2w32y/ahdavT7+t75aAEm9
4PNsv8ZdFr4YkHe/mko6vpV68L5OYtu94IrdvgYVCr1TWFy/vrtGvsNwWL8s/YK+
NggRv5yZFb6mPTq/WaNEvsIoj7+r5Y6+2jg5vw0DN75FaEa/+u0evqIYML8Fexe+
9ohcv2dkRb6jp3m/8tRivn0miL8mN1O+ulo3vxu+0r3kkCO/xZjKvX5kg786EGi+
qGBqv4OeUr5Qtea+yjoBvXgk675whZ+9i+7zvr5QMb1ezu6+OgkQvqPjnL+PuYu+
LVUfv/Vp/b0LLgK/dvw1vjunYr/Kzl2+UKiKv/INhb7I04W/fRo2vsJCHr+A+Fu+
BLKJvz9aj75Gm5S/lRNPvk5Zjr9KaDq+qnOtvx5Kab7jUyK/wpw3vnIJKL+S0g6+
NjhEv5PrmL5PsqS/BvvOvj0web+a7Du+qkoRvyI1Ar7TlOu+MogKvurjWb7Yljq9
jmzkvlWJwb2ST56/Vfuxvsb/ZL8+Pmi+Q0hVv+gZh773W4S/6+V2vj85I7/EvTW+
nVtcv+I+bb54zFa/dkVbvj1MNb+R3YK+BgcXvwv83r1eNEC/GEz9vQ20475L7JO9
sVglv+Ypl71trFG/5wpMvpvxcr97Yz2+oTstv0b5oL00oIy+27A0veY49r5QwMG9
Oh28vvu1Hr3Wj5C+qOm7vT028L7+XkS+wGSZvuVp/r1RbqG+0hZ+PP48Ab8KAam7
/pDXvi2RbLuNJfO+pY/JvbAkTb8VM3e+LfROv2fpE76dXrm/OzmivpcVp7/AQF2+
jeVbv53JUr7mUxa/bR4EvrnEDb+6UUy+OD37vi4eTb4FkxW/dCBHvjt9fr+1eKm+
mstFvyYUe77TECa/G8esvWrcsr7bvyk83KUWv0sM370ZIJK/EGqmvthDjb/THxq+
zqGDv6PIdr75D0i/3mKnvnPmJr/IZ4O+rof8vv21Vb4fPp++ZEMrvpk5tL4KNee9
k4kCv4a7G74+vBi/gt9WvrdWH79XCCm+SH1Qv5vdIr7omKS/DOWJvqqVn7/2sa6+
GRVEv+pqXb4zmti+7GUVvibDUb+EXoC+moJgv1OVW74l/qi+vT5nvZZ/zL6ltn29
S7wev5PuAb4mJyy/5Awpvi8Air+YRly+FgeLvzv/gr4An1G/5vV+vqmkyb7O6N69
rcKZvqK3gr32BLu+MjDAvZunF789X2W+YCHhvkCpA76u+72+DUTgvQykBr+5h0u+
szwjv10oTr5YERa/vV//vV2yvr59htK9v0IJv+tETL7OzQe/S2LVvfBYjb5Wkz+9
ttWgvzAcYL7IOHu/S1JXviBZhb7gaYa9XQn6vrMBC74lXmW/9Funvc7G6b4aKYG9
pIg1v/puTL5Uwwm/jb96vltiJL+OSKm+roMWv+s2e74tRCW/py4tvrMed79Mx8W+
YKSKv8I74r77tBK/m3TXvWYxr77amES9V7fDvkvyB776XeO+50ZAvmC0Br9T1BS+
ptjsvvOxmr14DxO/eb0Xvuz6rL7OazC+Jb3zvnD+Yb4e5Su/6OyAvr43Hr/1H2C+
PfCCvzj4ib7gkhK/xI8Pvm4Ln741Uds7jKa2vtD+F714HRy/PHk/vosAbL/yAKm+
ipUlv/aXmr4b7l6+ap73vXP9/b7+WSe+Egw8v33yRr42r+O+YIvBvI6J3r7qegu9
JofxvjXZe7w9dri/oG2Vvjo/Sr/+e4i++hIDv8fWjr7WWne/YnedvrJJEL/6V1O+
MhgTv1P5Gb7cgBS/lXQsvpbn577mXv+9PSnrvm4q2736BrG+TQf+vda5E78gp+K9
61jVvoMfi70a5ui+zCxDvjN0Xb/g/pu+UmU7v0ZPTr6NRu++Df9AvgIGHb/AgY6+
xtQAv+byCb7CvP2+2Lv/vSYspr7e/ca9CoLVvl5m072umCm/kHo+vlpxdb9SdJK+
ZkmGv/mfpL7WF72+Bb61vXJxQb58pIO8vigpvoZfeLxOx8W+GvPovW6pxL4OIwa+
clqLvhuc8Lw6cgi/wYeivcW/aL6KuQa9OjvsvgTkEr0+KRO/8peZveaFI7+93e29
B5q/vg4vH74zzaC+Ut8ovk6A2L46VlC+2gEzv8SrLL6W9ES/GuoTvrvCOL+WrDC+
rzwIvyKdKr7ugEa/Ia0ivm4UMr+CLj++efpBvqCpqr3t69y+ik4nviAez757fBK+
CfoTv2C3Zr7cwQO/5te0vfaxC79Dyfy9Yr4jv/8LQL5aUtm+wmP5vcAadb5yh4e9
Jbp2vgdsMrx+s1a/BaGJvvK+M796XIK+z8gRv6W/b748jyu/r2rCvQj83r56sI69
8FPQvgaW5L0Er5e+Y8+4vUo2Kr4Yic69LqHfvdtS671g92G+lmNKvrtrRL7YJTy+
1rOPvrqhCb69ReG+XUHSvQV5Nb/rCWu+m64Zvzq4L76FPpa/B0LIviRki7+FWcC+
bCMqv+sBT75kdhG/urAvvp7Zmb7jGLa9MMfgvjBU4b2jLrq+D2a1vfPPdb7jHle9
ppmfvlqacL2o4by+OYeZvRU2Lb+2pyC+w/M5v92iR76NX+m+lx8OviLptb7OuX69
7EqCvr4Ay73jOxO/fOywvruOK7890q2+urfNvpPDKL5NgyO+uI3+vev2Nr6+yte9
hvUbvqBEUL1Td1G+ECO7vUaiAr8QC1m+zG2RviJI4L2GsWC+LbMtvGZ9t74qb0K+
+GMiv8VGnL4MU4q+LWrqvTqEo77Ncdy9Gmyfvo3El70FlJi+rjYDvnz3m76bNJW9
oCQHvqgT3L26ZDG+hl2UvRApiL7xpgK9rabZvgX1HL7gWOa+c51XviB1fb7Z5RG+
FMkVvsNob72QkIm+mPirvQrrGL/Cl+i9EkMnv7xPO770pse+DOE9vk1qyL7e8Vu+
npOnvtsjBr4eJsC+BdwQvnOx375+RQi+l0W+vqEBA77GZ26+YEO4vSP4x74aGM69
CU1EvzYiQb5QN0a/nuCKvhXvQ7/TDeG+qFZPvzMN774cOYG++mg3vuGaor45Wb29
HoxZvvpW771yq76+euhTvgIqH78KbUa+DyyXvnO43r1V9j2+ZfVBvTsFub7ULRi+
/Rjgvsu8NL0P2Te/GoYIvuSVKb9mcmW+clkDv4iJUr5y4FG/vZyPvnyuL79DYFW+
JC4Vv1aWbb6buqO+6X3CvRD+lL7gBlW9eM6jvuZOn73rXxa+rgO/vDDxhL6lPs+9
GuPWvpVgUL4yuAa/7NUDvhZr+L6F9Sq+gEHQvgOGYL7+hWq+FefOvSZQs74NOVO+
vmaFvnYh8L3DCb2+XlS3vcYasb7y0AC+nO8PvrOWEL068AS+0jETvabYzL6qq9K9
xp/Bvo7m2L0WTXC+7GqWvRPEor790Cq9PU+/vg9syr11q2O+aqcQvvJbbb6t3Ne9
9nDBvur9Nr49ep++uwqkvb9qDr6g5lS9v8OQvlP7Wr74JKe+1oBjvkrnz72yypy9
yUyKvXIrkr2lLH6+SFsPvuIuOr5FEty9R8Q/vpXbmb3qcnC+JhuqvVPTir5t6fG9
0l3DvnWtSr6ubaG+Njn0vZYwar4I5Oi9P+cvvkbRAL4u1de+xYAFvsuhJ7/oAEm+
Vyq/vp2jFr6qmsa+1S0cvkCavb7+6069mHvsvt1oI75gXym/rV6yvumbkb6GQwW+
GNJavpY44LyWLEa+J5UcvavDrr7Dh2S9oUdHvmbyP7z1Ere+OAP3vS21or4gJV6+
gY+LvgIpK75Deqm+228GvjWWC7+NaFO+QLDzvo1uVr7r2BW/3HmGvnXK/r4QlA2+
VxeEvjPhC701zTm+lVCWvQCa2b617h6+gIjnvqreKr7HY5e+V20fvj7Ij74y0MO8
O2Efv0LPC77r7Eq/Bi2bvsuf5L4aW0y+UnuevtRVDb3W29m+2xDSvcXB+r7FXHe+
GA/YvpsNkL7Vp6u+59oJvii7or7IDka9Lcu4vjtJir1h2pK+qLy2va3zh76SdWG+
6uXPvn5Pcr74ZUS+a22YvVrjnr7qHD69hkULv1Hdi74mlR6/V2iMvpLp374t49y9
4CHdvkbHh72mBVe/pjKAvpbiVr8I67u+uoyyvp28lb7UGka+CDblvTref77TsiI8
b2NHvgLEj7yi/eW+FWbFvdJn475QjNC9nLOfvm0M3r3+/yC/qj1gvu4RXL92tim+
Wn0uvwKTob2LvLy+APAbvuCkF762Kgm9owJkvrZYyL14nXu+8xrnvdpSBr+z1pG+
hgL/vl5POL4Sjqu+9aQ2PMOaur4hyQW9CZMIv2MaPr4VkPa+Lq8mvgqbrb4Tyle+
Je9xvpp5Nr7uj5u+qtD4vQ4Vr7643aK9VCuxvm6wFr56p7m+BjlOvnH2pr5L/fu9
SZsIvgSVjr27ppG946DyvAovmr6OO0y+RcTWvvNRSL5zzwm/D9gpvj7lyL6XHpq9
wlTyvg+7mb5A97O+MJN6vjaw6L6Wr/e9lQkRv7IOSr5l0ia+5m+Vukqlkb6I+/K9
qPqFvnhXWL5NhkS+zUxnvUVyib5bMYS9nZiMvm1RGb1mpX2+4OixvbLsZb7QyAK+
MAuGvpoL6L1isOi9fZfjvL6x275V5/O9GjE6v3UItb6IdMK+1TeSvlL9ur4mFXW+
hKWXva4yTb0EYRy+SJw6vfiZDb5wK9W8dMc7vkaekbzk1pG+fTbkvebctb68MEC+
nVcyv8vHjL6jyuW+0sMyvtN90r2KMpW8vmqOQgAAAAAYCEVDuw7OwzAGyUKKfhnE
OqyTQQFtE8TmE+tCSlpHw51ypkIs/izCUMd4w4nQB8KeV2vDizVGwpG+MsImIqvB
IVw8QSDUtT+B3KdBDzTDwD3ICULdTG5BW0BSQWaQTUDKCg9BYq5jwVrdAUENVtbB
zfhMv6sUlcHyZsxBnwQFQbYPacE3hp9BkjJgwXILxMEOopnB0nAEwsCi08CwoeDB
DrQPQbalaMHdamJBK3iYP8FEDcGdRpw/RrGSwW6jDcFT5+bAW1GvQFNm4sAeKf7A
VZelv3uHrMBTlJFAof4/P5pxo74GES+/oEWFv1jU+8C6+jQ/Aq/xwNC6MECroK/A
A61OP5g7IsEi7hVAt+pBwSmkCUBE/RrBug0vP9WYAMFT8xJAJQj0wA85sT6Alu/A
fJUDv6482sAgeeW+5+QLwVPzED9OrzbBM3AyQAM1VsErU+w/mwRQwSNo4T5A1gTB
JyGYP0In68DTKK4/2n7vwGMLkz/1wK/AOOeiP10ej8Aa7Mg/vJIOwTyIG0CuRCbB
S8SFQOpfa8Gb8VtAqDk6wXqDO0CejibB1cYNQDIF6cAOzsM//A3BwKCy/T+lNdXA
xprwP8WyqcCNtAtA84O1wC0x5z9Kb5XA3oR3QDslKcEy7p5AnsBNwfqrnkC4+STB
u94UQfXKScHu5YNB2twBwVczQ0EVG1LBHk65QGdUi8E2EoVA+w5gwTbLlEBzsmrB
KPWLQBF1S8G98XhAGEAiwQYuaUA/zhbBmEoTQU4wq8H+xyRB86GlwX5R4EBF6FbB
08b2QMAvacHHDQFBjsGIwfqYoECOwTDB4BVVQL3b2cCNQrhA3ghJwV3L40ArVXHB
o+0hQS7XpMGCmSJBmnijwXM1v0ByHynBsWjJQM+sL8EQly0/e8Ggv+a28z7ZKIrA
baa9QFi7yMHwUVxB4r6twZOaU0EzbnjBOmfJQOqjA8Ez8WhBckWWwSqjO0FV03PB
4s38QOybGsHQh/pAQk4OwTKCZEGdNlPBsAyNQWvWRMEAgTJBJpk9wDYkgT9zaFjA
k6DxQCU6fsE9/V1BiCjjwafAh0HATvzBC6KHQc365sFqEQRBUhpUwfNWi0HoItzB
vtYbQUgqbsFanYxA4UXMwEpOREHB747BhaV0QSPZrMFwlklBbDSKwYPMokFNUuDB
cFDjQThkGcLdQJ9BcPTPwc4gb0HybJbB1khfQRwXj8EyZdRB3g8FwtH1RUICX3fC
uvIXQhvIPMKqWqZB7pPBwSP3KULzMUvCMs/0Qf6yEMIaGbJBQMfQwWIapkEArL3B
W1qgQVuDtsEWQ6JBVuyzwXnxHEKj9yvCbrywQfdPxMFqDKlB2Hi3wWC5FUK1WSHC
kRy1QRbpw8FlUJhBsreiwZqd7UHCsPfB5afPQRB418EGIPFBxkfzwUtlRUJ+I0jC
8XM5QrkIPcIl4iRCJsIowg4ad0KKMW/CqsSqQvr6psLCXA9CX/QMwm6rS0LNNkTC
MC7DQn4ttMKO2rFC/iSjwuowlkLrvojC+z/XQrajxcKSVQJDXYjZwlYdeEM7v2bD
VdBaQyogMsNG3QtDswf/wqaUgkNet0DDaDoAROWRy8OtvHFERz8nxO7pikVXrazE
4UYrRRYDEsQubAzExViBRK0mO8QnwxBE6g+pw6LckEMmszPD9gQnQ2P2u8Mj1qBD
piWCwx56VEOpVLjCC/+IQlZZDsMDFuBCK0Rpwk7KJEKkALDCPmiQQvVf0MJomaJC
OkQwwtX6AEI7vN3B4hWoQbNNccHkNipBy530waNBuEGGZO/BDraxQSXqwMEqiItB
atqTwVAUV0H/kIrBBZhNQTUecsGHUhxByoDJwXLKiEHyqHLBtiI/QbRLrsGmZnFB
MpCIwcQqQUGjoBTBhi7PQEY6JsE6KuhATixwwYayJkHW/HbBvSItQbjAHMHxz8hA
OPEMwVIYw0Bim5vAat1FQKWHvr+6Tws+TkEGQI6Pzb+Ke6pAuExVwN4ExEBlsZjA
luvhQJpzm8BaJ+RAUtmfwD0G7UAzTLXA6Dr7QdtbmsF47OBB45KBwctttkHgW07B
bYHTQcAFmcEjfmlCbr3nwVAtBEOw+5fClfQgQ1IlvMJmhilD/Q1qwiIXJ0Ny3ozD
u5S4wrP9iMGSrTTEcO41Q7/Om8Mms09Chro9w0CE90J7monDN2UdQ6dDD8NM/o9C
5cRtwuJfD0LAGKbC5mIzQuLWosJG1i9CgNBgwmVP80EkDAfCBnmCQcr3uMLexk1C
VsXpwfhZhkG35Q7C57qZQWhPhsKyiBRCRuOLwkGbFEIv36HCyHEsQjXbYsIe4vJB
ZXDzwQbIhkG1ESnCldiyQX3V88GWgXlBjF7LwZCST0G1ZoHBrqYEQVz1hcGKNwhB
imyKwfNhCkHQjl/BTaLhQH6dnME0jhpBhcNpwYNm4EBzQ7bBcgExQTB8ncE6wBhB
AELUwQ4ITkHnpDnB996zQEIun8EduxZB+L8pwlpuokGQwU3CgubCQS0yo8FbURxB
ZVkqwfrQm0Du/lrBruPJQB5VTsGGnLZAIq2nwT5gFkGCzKPB08QRQQbeEcLVsYNB
E1HZwWLHQ0FlC8jBXJMwQYPPosFOUg9BdrbkwdpKRkGt2LLBo70eQbIoY8F7FcpA
ewlNwapssECt0KjAE+4SQGHrH8FsvolAe1zQwJ1QLEBfaEPBXK2iQDXK+sADz05A
xtL/wFDfSkDehz7B6uObQF4ypcG9VgdBA8ciwT46g0AKcEjABW6vP+WCEMGuwHxA
aJPTwaYTKkFQN6DBZcf9QOK0iMHlYddAEMMDwtBlSkGFW7nBa7IOQbjcTMGKdZ9A
Jis0wfQOikDiLGTBeAKoQB8SjsHoUtRABnOHwUDcy0CNGI7BHUjUQFIdLsH2qX9A
y6JZwZIBn0Ag2eDA7kUjQM7kbcHd2KxAI4WOwc3uy0CaHzHB12CAQEsTLsAqCW4/
gAqFwcpmuEBgP2DBP3SbQB22VsFqYZtAalNtwaozn0CahrHBpQXuQCadqsGIvehA
OgCHwWM9vECyBzfBjvd7QL8LNMHmsWNA4sK/wUW+7EAJnUvBdsqCQGCk/sAWCipA
aKYOwSkmOEDtMEPBNhiCQBosacF9z5xAxjlCwaWigUCIEWjAlkmWP2u57sDodhtA
jrdGwUajgEDUQkvBU0yEQPogDcGt8TRAkYIQwIbMFz8Q6AbBLVwbQGUgJ8G1OEpA
hqnLwEs+6D+I8OnAYoLMP94utcBY/W8/XkTvv3SPkT9NHx3BtOlEQP6jX8HaE4pA
tq4ZwaqkQUCS4+DAGhMDQGqGV8E6oG9AwAEqwSD9RECvjLLAuh7TP3KeCsGOQR9A
tRHhwMuJBkAKgvTAZcYKQNZV9cDY3glA8LTDwA3I3D++D+PAoxYCQP4DCsFygxhA
PcncwNuC6T+WLtrAfiPoP4NepcA2Brs//iJAwRVzWkCWCw/BP8UjQM5UrMApl7U/
2u8cwasvKUBYWh/B+NMiQPLNI8HLQSdAV3++wIW0yT9MHzXABlQ7P+UldcAWqXw/
9MMJwQotC0BN0c7ACinWP97/kcD785o/RvFJwbbiRkB6xcrAllbJPwrxkcCNJoY/
6WbJwOmstz9XO8LAvJu8PxvE0MDlfsA/FiRBwMR9LT9jqhPAXawOPxJWwMC257A/
asBgwL2DOT9ORDLBi9YsQN2gHcF1/gtA/a3mwEFouT921B/AwE3/PsqQl8DjH44/
7hMFwfUa/z9uUJLBSEeGQKLZjMEDNYtA/Zn2wKi1G0DwmnXAOaSaP5oDrcAPuZo/
ZeL4wKhFvz+Z8xbBPU/rP9RIvMBaaKQ/8w6+wIDBmz+kmQrBE87TP1NzKsGyCwVA
6lYuwQJLE0BecQHBUg7pP84X1cBkXMI/NfbEwCD7rj+S6gfBfXDZP7NxNsEIlBdA
MFHmwD15rT+EGY/A0kBAP5bKgsDonlc/9s1owAlpQD9PaTHALxcQP+J2osBGPno/
46KXwNNoZD8lfp7AljVZP6tb9cAY86g/T9WnwIMPdT+ws9W/5HCcPng7UcDY/RE/
dvUlwJa45z4TrlzAsFYaP5pUBsFUCbk/s2KfwGPQVz/2oSPAqCnUPtbqCMB1BaQ+
5S3ov+0Llj7+Tq6/3qxFPrtTe7+4vk0+pL4ywDr43D6dx7/AXT9oPwYoTcDWm/o+
DKUvwCgN3D6ytmvAZsEQP5rEb8DLYxs/jzkxwNC86z4qMqLAbzA9PzNipsA7oU8/
nfSowLq1VD+0vLvAUyVRPzmAH8DWrr0+IMnZvyZNpj7yNzLAQ+sEP49jr8DFkWA/
gozKwDi7fD9JYcXAWm1mP5/5AsDirYw+5BozwArjxz4Qme2/oBiMPg1o179K2D4+
I7V9wPZeFz9GRo7AFb0XP6IfwcAKTUM/vki/wNjLSj8kS5fAKfwkP1ZjBcBNPJM+
Sqvyv6jrjj69bCzAFAOXPjdDjMCbTvs+cPXRv3mrPT7aYvK/TtVyPi75jcCD/gU/
CjjRwOg0VD/aSmDACM32PqwlR8BlcMs+bvxuwLvs+T60oTvABjyvPm20SMB2WMg+
UNCYwOrUDj8cHEXAO6KhPsaQF8BnHo0+OaUhwBq2wT66ZoTA1hHzPpWR28C+8Fk/
wClIwOu4xT4CSxHA2hiFPmrGN8BoPp4+khq6wEkKHD+XHZnA7QT8Pr30S8DSFr0+
ALcxwJrivD6lVJvA+IEEP/OJYsB6cMk+umIpwHVKhT7jzZzAfRvrPsrTx8D+rfo+
TYG5wCq0/j718D/Aa/uHPoorPr/s0ao9DmE4wF00fD6+WIjA/3fEPnK3QsAeHJg+
nR8xwIuKKz4KGxnApFc3Pn0wEMD6eoM+xBItwGQFnj5XUyfA38OFPqk3Q8BkhpM+
iB0gwKAVfj67XP+/06hmPl3xEcADzFU+qYgJwPMtST79BLC/VBXMPZYRLsA0nxo+
Pqq6wFWWyD6mX5/AkyjNPopgP8ByhYc+u5OrwJqH2j4YvpbAjpXAPh49Q8D3z4U+
Xe6/v27LDT42HgjADoAhPs03EcAOABQ+vuQTwBBPJT6vmjfAIK9+PnZqosDK9pc+
eLxZwGTBKz5y9XjAOHiIPvonWcCsa0s+hgrcv/p2iD0YP4TArNiEPk3gwcB+cMQ+
vUznwK7t4z7TIXXATtInPgqIK8CmLQQ+C46EwIVHMz4FOm3AgoIsPuGRtb+TTGQ9
OvoDwACT5T2xZTPArYRXPtqqEcCjIBg+7JuCwOB/bT7VZKDAc3+NPjGhl8DE8os+
KpmCwHx+kj4aLZ/AY7OdPnXIbMCHWEE+aw0NwF0I7j02i9y/zW2cPbv69L9ggu09
UID/v14qBT6ryFHAD8c5Pq3Bj8Bekis+dcZfwAUftT0j7zLAKpMSPjBUNcDS6B0+
4u4pwOOCVj7ruOi/VQ8NPv3G9r/+3Cg9PLgBwK4oJTyxDQnANJWhPSWjFsACdF09
xS12wFMaSj0j1irAMyFWvOoOZsDyrkU9zUinwDsvBD7qgHrA6raMPaBadMAjcEA9
1EAjwEOmfD1C2mfAegnTPX73PMDLW789ZhUjwMo1dD1FihDA461fPbtbqL8mV/g8
IKz3vxp8QTz+zxbAumqmPCgYJsDDSjW8XkwgwJPIKD1qqgrACgy1PcRaHMAqxLA9
ohkxwMFRgz2WLzjAo7pBPYBDDMCKE7Q8RyYEwHjGCDx6I2rAig6qvJIAYcAbt4O8
DCcKwDoVp7yl2Ie/BkCOuy5EyL9bNeE8CkwOwK261Lslr9HAQxpmvf4TEMArG1w9
Sl13v+iYsjzQ+6a/WjeJuhK4q79WwhO9cNeRwHOytbut267AACY3uh7jh8B+S4a8
c1WCwACV97qKQc2/oDv8u96Cob+QiJ68+uAvwC4ewL0+FRjAg1+TveV0gb9qJS69
OONBv2aSQ7rNr3C/aieiu95k3r+iPWO9wJoGwEkQQb11SF3AegA/vcZ9TMAWh2S9
VrnUvxN1sbvzFfu/0PKNvHhXAMDK+nS9ON+fv1CXXrwjRX+/AOD6O8NiCMAaQew8
xQTwv4swhbvqoFu/oJJmvL5mp79G9dS8ltojwO6FSr3zAVXAZlY+ugxdIMAijJK9
IDVuwGLOGr6H2CHAQGLwvbPdRsAYGgS+Ki6bwE0tUb5q1kPARSi6vUvxZMCw6Wm9
u08kwCheYr1Oxs6/RayxvbBA4L/FB6e9XpQLwJKibL0YJRzAsTWxvW1N7b5gdNe8
AB1kv82UQLm3eUu/FoplPaXkZb8E5gu96OTHv0pAkL0ErBnA3cDJvBWjar9A29a8
aCMFv8mZF73prAHA0KX9veaXhMBSyVW+u11qwIWBSL7FKAHAvmQFvu1UUcAB5RO+
kpr5v87lwL3u6i+/oqyfvNHukL+6ek+97NKbv4fXj72E3DvAu+2svblwlcAVkxe+
WGeHwM6kQL6oTFjA1YxTvgDOS8Clh0a+IxhYwCW5X75odS3ATsipvVDfwb+wnYe8
BjrsvorAb7xLXlK/E1APvSV+Z7/qCZO9xXCAvyBwob2YXn2/FeRnvU+UsL8dJdS8
z9UIwAoi/7wytJK/c6AgvUX9WL9iV2q9y7TVvwZnrb2LEfC/JEaYvQtR77+AnSC+
ske8vw2KB74TV/q/zugbvkeoAsBk4za+yQuYv8i22b3DeL2/aLDLvan6y7/DF269
dkMev869JDv+1Dy/odeDvWLoFL9G4TS9GjdnvxFDMr1B/SzAQKbyvUC1V8D6tkm+
MkDdv5eVvL0XFUO/meGJvSSQh78K4ZG9JxfGv+rD7b3bM8i+w/HqvCIz1L9NiuO9
tiDfvwoY7r1IiFPAfgiPvoqtOMAai52+0RIIwCtkhb4NK3e/XeukvT7IEL9S9Ku8
cgMFwHClH77ClxnAyg1HvtLfpL9vDaW99ZbMv3Piqb2CCPO/5tbhvVKkmL+edKO9
GNAFwFgdWb51eA/Ak4VvvsYUmL/ejwC+4kEIv/oOgL2WDFO/c9LYvZUvV7+mn9m9
gilEv+4vpb3Hh0y/ph/lveyBl79bdRW+jrQjwMbDmL6b1SfAXYeNvrbxzr9a+w++
ZtSJv/0wl70G/d+/M5IDvjTFA78ysv28VtFQvwRMvr0dyaC/UkgsvqKEyL8CZGO+
DnK9v/q2Rr464/2/+xhDvngDwb/IW+m9oHSXv6sgwL2EzKe/9nUivgdUA7/iH4q9
le6Av7BW870e2pK//XgJvkPG279WjyC++KLlv3XIDL65nZW/MfYUvg0a4L8TPGq+
ail3v26x8b2zWSC/AARyvQJRmL/q6hi+O3JYv9ZR+L0WIJi/uMUFvp4TWr+C0uC9
0RsUvwp9h72oWKq+S1GavGKEoL8IZx2+sgulvxGJCb7wKN6+FQu9vR/hMb+CwtO9
yFcHwHLRSr4QSfe/IJZPvps3079t5zO+mcOUvzVFLr5F6aW/7upEvuV7Sb/lYbe9
YAu5vwfTO76ikua/rRFWvqz2I79ulRW9MRHKv+0UVb7o68y/xixGvtMa9r6Aj129
YrVLv9tvt73AAZC/OCk4vpB1t7+iIU2+ffXhv1U4eb4lQ6i/RCcovlQGir8ijvy9
yEdKvyWu2L17RZm/WZ04vkoqq7+g8gy+UXyjvzK2Cb5e2A7Arfaxvp45778GJaS+
vBkJwD8omL5AqBHA6haaviRdE8BW8Zy+ePC1v42VSb6gueC/CEF4vlZf4r+ItIO+
ylZVvxaZFr6Qg4G+HBpMvda2pb44bke9uCW8vlN0Qr0pU5q/egn9ve7Gjr+eEQK+
Cu0EwD9Zsb6mW/2/mnyOvjbwd7/6D9S9cvu0v3s6cr6EukLAYxXrvgsRdr8H2AS+
r6uivxEPR77L0w3APNqfvnbthL/NQd+9BRNRvyW7970jo7+/DluQvgCW07/UuIC+
vcddv0pgtb0tkoG/moIZvqOV1b+zt4G+8Nn8v9Gtmb6139W/0kSAvqufq79dFUa+
hqdYvxUI572NHVm/m0X3vcq8er8mI8K9KBAqv7PH872qPwi/mWGPvYIwzL+bVWW+
nW4NwEUlob7Do+W/fWKPvu2Azb/A/Yu+9vrvv9stub4NDAXA9pHTvpakO7+n6BO+
zorHvptPSr0V4iS/dnOdvb+7BcDOqJ2+lWX4v3vTmr4O1xu/BijNvZQpnr/bKkq+
aK/Hv/0odL625oO//J0rvrdZhL+DEjG+tmDdvyz0kr5/KhHAqoWyvjL8EsC12LG+
ayW0v9ayYr4dW8q/YruWvnoS77/ArrW+OH2Ov4xGQ76dQXG/c5QXvp7Kmb9KlU++
/o9Nv3d2BL4mIh6/Ra7kvTtHHr/I9um9KkWRv3pLQ76KEL2/oBeQvrPVk79VD2i+
9l0Uv3Nc2b2XPbS+mpuDvasdqL+uxm2+3js2v2hsBb7V2kq/MdoEvobXVL84iAC+
pymRv6Z2V74lsRrA00vzvn0NqL/la4K+S+0lv2rCDb6OGmS/RNYwvoG1o7+uq1u+
BfRgvzyxEb5pgiq/DnTevTa/ZL94YTm+DhR5vx38Nr7l18q/haeVvtIxwb/OipW+
3TXFv9r/kr6Dk3i/8eA2vgZQbr/2RCu+Vkq3v8tyj77Wv0e/PbIevmBwE7+zMgG+
BvtFv/61Cb5wtoW/JDgjvtrzm7/+vm2+M5ZYv5g5ab6OtzK/NmIXvip+gr+yI2u+
yuEEvwA9CL5zVRy/5wcbvpLLpb9We42+y7P6v72owL5+KIm/6Jh3vp5xIr/O0ie+
EvqVv5B3R76u15u/FiFcvlgSqr8iNaC+vhuov7wFrr51uoO/fQtjvu1WDL8wX+y9
jvmxvuWnmb0qe7u+BhfivYqfG79IsDC+xQkNvn2+4bymYPW+1cnOvYYvk7/u12y+
mjTgvzD1n77tZaC/ExqBvrZaqL9bz5a+o4FQv0bGPb7nnYm/Ngt+vnvWhb8DXXe+
IMg2v5k0Kb76NGO/UF5CvoZ/pr7zr6e9uydpv7eMSb52ynG/66FIvtMx3L6AKtm9
qj3hvtXGs73+oHO//jddvnAac7/QlEa+9jAov47aAb5SLy2/UwYMvi9xjr+2y0++
fvxMv/hW6r1N32G/yEYXviK2L79C4Bq+EzZcv0iATb7L0Gm/5SxTviSdh7+rYZO+
Mnc/vxpldL6OSR2/GqM+vumair/Dknu+90+Iv6oiTL7ovBW/Y0QEvn9UB7/w2Rq+
jnHtvmw/BL6iDwK/blf4vUI0q7+wBqy+kP8/v/OqTr7qPje/6mj5vRYGeL/p9Ty+
UhaTv4Vicb7yS4+/VamIvmzqNr9zKRq+D9qNv5DZeL5R1qS/cwO3vsFJlr9tIKO+
QJ6tvw6FjL63vUu/oM44vqDnEr8MDjK+c5gvv9umHL6A/qS/+2Gqvl0Shr+bRpO+
RSUsvyO3Rb4A8fa+gXPGve4nW77OQ069CqcBv7RwCL65D5a/YC+Zvg5ZXL9rQ1m+
zg9rv8ULXb4974C/Lh6QvgfuJL8aizq+qLNMv4jKVL6wTlq/dX5tvhxVPr+k6yS+
Ju4Kv0Kw/b0tR0+/FQsnvo71BL84as69TkFDv2qqUb7QO1S/7uhXvrNjX78Wvli+
iOEbvxkdIb6A3p6+PlS5vb49Ab9QawO+quzEvgr4s73CPKS+ZSPMvdNYBr9muSS+
2/rhvkC3BL5Giei+pNewvXKYF7/HwgS+4hrgvk5Sz73IwuO+8ALtvdhMUr86dma+
cJhRv14Vbr4Xo8S/nhq4vmrQsL+Lm5y+XZZ8v0BVdr5IThK/OtsovieZB782Bzu+
o7wBvwD0KL6feAa/SgUJvgrqdr/jJHi+Thg+v9CZYb4xZh6/XbcRviEkxr5DI6K9
BJEcv8WRGL46fpS/HpG0viYHfr9v4qG+vqFkvxChgL7G/Ti/2yA+vi5pNb/noyW+
LnMMv9IDA76McKm+pre/vR7Xqr6u2MC9+vz2vvZr3L2ach+/3tsQvu19GL9Vtzy+
S2NAv/okb772uJa/KrGmviKDjr8Q8Zu+iRs9v+VKQb7mWeS+YAW8vfA/Tb/Yy1S+
9mZMv/XdeL49Lsy+GFX+vSuR8L4OEw6+Cu4nv+rCOb7+J0a/Br1XviWmjr/XI5q+
NmGXv9hKp76WtVq/MAdqvsS+y760mgG+hJ6xvgWU4b3N4N++qmgZvu0xFL9JaBa+
/rDEvlX9yb26x7++gMfHvSHKB7/mFAW+B74fv61BOb4kAQ6/wosyvgCHs75rFdu9
UhT1vrc0Dr7yKQq/nWsWvmrZb774pIW9SsWTvzNPzL6ToWq/io+Uvqgzlb7ms5m9
/Wz8vsD17r1urFu/ltxevoW/574ujB2+09RXv54dib7nUx6/C3dXvnqLQb+dAX++
j9ERv8a+Nb7ORSW/jU5PvlT6gb/CFKG+qKeXv0wBtb57Via/foc5vsMpqL4x+K+9
1gr9vp1XFL7amQi/OtIqvg7kCr9eJT2+aCnGvrPH8b1uwPO+Pu0Mvg4fvL77+eu9
G7Acvw6NXL7Cy0a/bSt0vvEcLr8jHUi+ugyLvyJNj74g4Q2/aLtBvs4RjL4pk769
GBSLvjxpsb1lHiO/unoxvggNfr8sMIO+YHU7v92ARr4rSEu+9TNmvaaJ+L4b1Q++
+oJPvxqGe74zF8++Rrb8vVBo475YqRi+giHMvuAM872Ygqm/S8PUvqU0T7/Y03O+
nkAYvwU2Gr6Op3+/ndqHvlI2H79xtzG+eisqvxoMbr6OHxm/wP1XvjM58r6qABu+
gvICvxbxMb5jL7e+CO0BvmslCr+m6lS+UrGcvg2pCb44teK+QEMJvuNgVL+yt5O+
KmQov4qZgL4e0fm+HTYmvqYSRb9IsoS+YTEIv51EPr4qXuW+Wgkdvhk1tL4lyO29
g+Hnvpt/G75z7DK/wNtkvoCFa78e55C+ah15v7IAm76i1Le+8OHbvY39gb546qC9
2Gpfvm5Jhr2tz+G++oYPviX23r4quQ++FTiovm5w4b07/ya/5Ps1vm77hL5iV229
1jfAvsMu5L0S5A6/W1sLvtkQIL91rXW+7nnpvhphPb53lKK+PdbqvXjFz74+GAa+
pGkqv8sre77rRlC/JNOgvphcI7/+AH++HcLsvmZBWr66ODO/iBVxvmvPJb9IlGW+
RflDvmj5yr2Gs8e+hvspvt4uvL5Azh++LKMEv0+TML7yvs2+0rkVvkI7G78uTmK+
8rgyv1e9iL7y79q+9Qs8vmugfb4eFcm9zmWHvvosxr0Dpmi/P16yvlWeV7/5hYK+
HKUpv+j2db7GZSq/a8tzvlydy77aphK+Qqa2viLUEL7+waC+iu/ZvYoWVr5g+GW9
5yhBvrADiL2VuKW+iGEMvpb8gL7LLrq9Bt+ovgauFL4YMtS+Yg0+vtRXNL+VeHy+
msb3vgAJHL5GtYa/k17ovjpagr8TQcm+OnMhv8YcXb6Gnv6+7TYovuG9oL7SnPW9
zuIHv167TL5QiNK+5u0Pvs6Xh749NvO9Y6OhvjIpFr5tQbq+A2YmvgqCFb/gd4m+
FgAivyaYjb4wP+a+WDRGvlCOt77NqR++wxl4vrhsBL47riW/OKN2vqaCSb8Kx5++
wFjpvniyRr5eaTu+6kahvbrFOr4zw7S9DohEvvgOhr2CS3i+s03GvSaPFb8Id3G+
PGewvnJQAb7aHEm++OhcvUsezL664CK+AtE0v+FIg773FZe+xLgIvsHqob4xZgW+
C/iRvl4/xL3jp6m+K0P3vbKXyb5mCBe+VPyCvvOG3b1YO0q+2raavaakg76YHvu9
HgnjvkITUL6tNea+MPUvviXPYr623ra9zhAHvoYROr0QfGK+ppezvU0e3L7WiSW+
mfQiv/4OgL5Cq/u+RQ1VvpAY675a7j6+rt2ZvrDc3L1b3cW+W4s3vtUB7L4AiV6+
7mjSvog4OL7+5IO+w8/gvaOMvL7dvRu+U0gov5RJi747LTm/SHSVvh7PV7/Rvqe+
SnuCvwN71b76D9u+r7Qcvj3hz74D8QS+AvdZvi4DtL3Chbq+TV0cvv4KB7/leki+
8aGHvu2rrr3O0RK+O/6avAVyub44Oa69Y1Huvtv/DL6FyRa/kjtlvt+4Db+Nyi2+
wFEPv/raML4TY0q/yWWMvr/yJb/qQoq+/l4Ev0rJN74QEJu+hWvwvfZ8ur6x4ze+
NM6wvpKpJb4Nyg6+Uh1nvYsvpr65AA2+rd33vgBLcr6p6wi/+2Z3viUn576WjEm+
l97DvrNeE75AZZa+e0WwvXpztb7fqQe+QqA6vuZHnb1K4o++BpoOvuPlt751DSy+
i3A1vsITrr2u3C2+6kFvvfs67r6PmB6+GBG9vni5yb1blnS+UJXOvd6bir6DQQq+
4zWevhddF740sUG+vILMvUUcRr7KbWS9UBu1vhZKBr6ix5O+bhbmvZ2PX76bJZG9
gtTGvjDeC77dJs6+Cs8yvrH2B77Dip29A5CsvaZVB70wdZS+o4XJvYutQb5genC9
FccPvjghzb2q6ka+nAq5vX3ThL5FJqK9WA2kvjOw5r3qvoi+ur/PvW6hPb4A7pG9
cIo5vlvASb2QWtK+b2Isvg0eQL+TQae+AH7jvg6aEb6J4Ky+pp8BvvqOnr4qWQO+
jjkQv7a8ab52XEy/quO/vp4qrL7PJiC+OJJQvuhr5r0Wqzy+xry+vfgcm77I7Qy+
LJVKvg8fpL3oTMu+mZs3vm6Bqb4fTg++qHilvv+cHb72EI6+ffYUvlRCGr8RPoy+
cpUEv5i3ZL5lWQq/AOlevjt5yL7WRiq+XAtJvoniub135RC+MoymvVF4qr6C7BW+
us26vqJcIL77/aO+yQULvh9Oo75Oqgq+yKENvwOYZr7YyjO/Q3CQvgOY0L5zRxy+
hpCQvu5y/b1dK9W+2xRCvje3C7929k6+7zEFv7t1Zb7w1ce+qLpWvua/p75QzyO+
T8ajvq37JL4Neoe+NkPGvRectL46ryC+rfHhvnpATb6OL12+QsnBvWggkb4qIwO+
0nT8voBqYL6D6xG/0+J+vn55Eb9Qil++h5MCvzqDTL4G7VO/HcenvvZFUr+K+Kq+
vsDavsK6PL7rbYi+mSnFvS02hb7ytKi90HxfvgVcnb3Dmdq+NTdKvth3rb5+bQO+
8IJuvuUEz71Gtvm+A+FbvtUAPr/y1J2+aN4gv+Yukb6ezM6+ixsSvgnEjb6Kqc+9
xmpKvtYQkr3Wj1m+FR3XvQu4BL9V5Iu+NiPrvtsogb4UKJq+GqtAvpik5L4AqF2+
RBYrvyabmb6E2Qi/YhtbvpSAyb5uNiG+XTebvqs6Bb7Rcau+0637vT5Tpb6Nowi+
gnamvh1OBb6937K+cJAwvhbpor5LyS++heTSvYWser1tzcm9akAFvVzxpL5O2v29
cxnmvtEYKb4mKhu/4ul9vuoavb6TukS+FQPfvo3WfL4AbsW+ypcvvkht3r7EbTW+
1oAAv8qOXL5clRa+PnKZvTV7dr7SnR++frCPvg3uMb6O6Um+0u7YvX1Cab6NiqS9
dT2PvlAvLb5do16+02H8vSX2bb6Qvde95h2TvkZg+L2uKAO+EriIvYow2b7V0GC+
uv0vv+siqL4tWsK+hYI5vl77vr6Np0i+7Y/ZvQ2DF70h9Ba+TuemvRLPI76tWLS9
+qgpvmEEo72vY4q+9UsNvh5OwL5H2jO+3u49vwbWqb7Sism+0TA6vsZ0D77J5bW9

      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[20]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">2</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">12</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_BF_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_L_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_T_IN1</Param>
    <Param Name="ChannelB[3]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_V_IN1</Param>
    <Param Name="ChannelB[4]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_R_IN1</Param>
    <Param Name="ChannelB[5]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_P_IN1</Param>
    <Param Name="ChannelB[6]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_Y_IN1</Param>
    <Param Name="ChannelB[8]" Type="string" Unit="channel">K1:VIS-BS_F1_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[9]" Type="string" Unit="channel">K1:VIS-BS_F0_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[10]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="ChannelB[11]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="ChannelB[12]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Array Type="floatComplex">
      <Dim>12</Dim>
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
WsaXPwAAAAAmTi8/mnMzvcYm7r+HLwlA7dLRv5UBHL/Aous/WtVlwLeiwD/xA5W/
RFqHwMRHAcDVDYVANc6uQEpuBkF20N5AfgojQI6FnUAWx0lApuCJQGliRkBaC9m/
qUOav2Ux2b8dUmdA1jAewAsVqj/YghPAMiVRQITzmj+C7dhAllwuv7CMz77eYf2/
+ISivzOIgL5FjhXA3asvP0YG/sAA542/4jKhwAVRS0CTWWJAyuTMQO8lA0FMlpDA
5rNkQYJUzMBYz/JBEyz/QFbZUUFC9ufBuls+P1r6isGKxRXB5XiqQT4dFMDYxs9B
cxC+wEnFmkEtagvAA1/sv8COocCA3LrAOkEVwf2gAMFaGgDBV4i/wAs+h0AOLCXA
aNA0QKvcPb/EXDzAit9ZQFufi78bxxnAOBEFQL5+PsCrMYDApcOewAIsysDTd+zA
TsEgwS0j8sAtMczAxMU0wDBA+7+Aa3q/L1OmvwpmdcCCTWdADRGZwF3NZj4AUi6+
Ih7gv3QeLcBmHyS+ggXTvwqqK0CazNw+hzKZQD4QCMADMtm/QIKewE1WRMB6HyzA
thYIwLaTuT97yIi+Yo9YP0/LRL/GwOG/Y/vYPxGpCMAzqiw/nUukv5oXkb+ms0w9
pAImwIAOLz/IEsu/9AqxP4727D2mCAE/k9B/P9sqOz/G+Vq+GtQkwDM/u786Uka+
bQ68v6oXYkCj6O++WkxQPxo2J8Dozom/6hYdwHAx2L9+vXC/yJ4mwP2dAcAtV/E8
jwgUwDMPBEAgWKg90+dRQJ0FCD8tmjFApqrlPY/bnj845uO+Lo1mwOBZ3b9ipca/
nRXDvxJcg777GELA35OLv6r07L+l7Je+lTTWwFAErr6AFLbAXoIkwGZW+T/QfUfA
rclWvxIuor9qKG1Azq5BP86SaUCCAAXA2lrmvknuiMBt16+/GmwKvpWb37/nnKM/
xbWGv6aIGL1NMF5AuQKlvyvIYD/dT7M/2lgEP7Cu3T5MtQ0+I6Levp7+Fb9aLc4+
q+brv3254z9OI1u/HWToP80Cnb/Q2RtARvd0wD0kJz97yUrAQpsCwEZS3z/ypgHA
O/2Hv1tfi79eMRg/lUgywJ0sZkDtvGs9i0GAP5KVHEBFz1+/HoVXPoQxSsBDcKi/
QvCmwIqP6b6jZFnAnU3kvmrNcT+zSK6/frvvv8//C8Cq4M8+cpAjwDj85z8CFqm/
+i6yP3bOVD8Q7HG/m7k8P1a/9b5K+bO/pqRZvzEDJcDmy1G/DiBbwGNPXsA6+lfA
zY6hvF2Idj8AxKo/MEWivhBTWD8GAtI/FbG7vyBApz/DwSk/m6cEPjI0Z78Ncfe9
vB6xPlCBG796RipA+tN8vhDg2j89xf2/ZWQwv1Icqb/KHMo/EgolP6U/JD8r/Wm/
QOuavTCXGsCyTLS/fvyNvsvMEMBjFQBAuk5FwN1zGkCi1JA/6T8Bv6tc6z9AZUzA
dit8P9UybcD9hkK/pd/av1/Woz9AjsS/M0HMPQZ/0j/aukS/wz6QP75iib+PNim/
L8eEP80yFj25kyBA1uwFv2AVpD9AdEHA/Z9sPuBZk78Ls1O/K5mHv8tmbD/uD7K/
IvpoP9psHkC9Qle/RFzLP9h6ib8OqAQ/k55owAikE0Dwf57AkrgnQEYQqMBAJhE/
iw/4v9ocDsAOGHBANJGkv8I+w0BydUPAxG2EQH0OpL2l+J0/G/8zP1buhz9WLgG/
GnVavmpveL8CgyW/6ltPvzNnTkBz0lBAY+8kQCbqgL56UrK+xrBfv/dDRD9yKxe/
sjvVP5K1Gr8NobI/haq7v80fUz9DCqq+3JUHP/JMvL9+/8Y+dT/gv+hTsz/MWTC/
9SYkQGqz5T8Dte0+bIeVP4Ov1j5OkzzAWvaMP2C9mr9tpL4/IAUsPgZogL3gdWy/
zzwJvgVmCMCVridAsqPCv7AA2j7g5E2+k+ItQNZqu77OUzg/hqWSvhVSb7++/lQ/
wMdTP9UU7z8BPS4/HZ7uPnGnML5DZwg+tobFPmpGhj8+NEQ/K0iaP1U3QT/r7pW/
gxKgv3brgL8m9II+8qF6P4Yu/L9m6wI/WMt3v2Ac8L5XOMi+BmO0v1vfmL94a7s/
g5AYwELFDsBGeIi/mH8UwDalh75pzsO/GkL3P1jJEr/qcjRA9sCePgEfyz7j1h2/
AF1NvVbiHT6Ppr0/ufUjwAAHPb+9w36/siwyvyrCPT+AhW4/VWi7v6auPz8q1nfA
QFnGvR8dwr+jWUi/MuJjvzIhzr5AaIK/s5ktPZftDj8lYBI/SqrIvvZOZL+1Jpk+
w90CwDRErT6chyHAOITFP78EL8DgOnG/BVmbPrjZQL+ycTlAqsw1v/YKET9uTh0/
mx+QPgBRsT9QNxA+vYPaP34OQb+cBAVAaEtNv5yUlz9msL+91oUXv5PoYj+ojU6/
7TxwP83vpj6a2r4/8Tk/vwOd+z47BYG+i1Ayvwp6GL/KqJW/cKOKv5oQAD5V86+/
FaOVvcZhqb8Q3Ng+0ElaP4Kh+72Luow+BQ97vlriZr3jqvy+EiGGv8ZBjb/j1NY9
ikp4vv9srz9Sipo+6tkYvtVhCT+OTx/AH4mPPvQtKMBrTVm/npM0wPblt7/SCB6/
M1yrvn721j5aIGA/0FXUPvaMmz+qH5g/Sq1FPivEyT9LlDq/5vwgPhYxKL9g+0S9
iy9Qv61VM78+5v2+9Q7qPolCgr6sK7o+ZuGmPU6SpT/9VdQ/NqCivsOzoz86d9i+
+ldlv1pRZL4whO2+eo9dPpOlzT2mMEc8Oji3vkUu5L7rX/O+XpajP2DkiD0u5By/
4h4uP9bGlL7qTUy/Y82kP96QAb6TdK8+ZUGcP2aroL3twn0/oeUJP4Y0yz7ALhA/
YWETvzvwKj/VOwG/O/jTP4ZceL/rjoE/ME1vvW6a5L/8wy2/RjaNvhThlD+qI3W/
PRemPy/YL797iWW/AADRvEDiXb8K01i+u4yjv6jj6L6Y+eC+2iLFv10YIT/a3Oe+
LXCbvZ1V7T8dD/a/AP6Yvo5YRj+lpWm/gMqvPzavzT/At7u+Y/qyP3LdRb/WEkC/
aydAv0ECx77RipE/YMFgPzLqOz6HHgY+LQIDvxO+gT5G27W/5kb2vsrFB8Aidz++
RuUSvtaNs77CwhA/8DtCvkIBAL+dqdw+ykTAvt12JD/ztVU/IISGPyIHiD9NYJg8
yqXFPmVCor4Qbco+U6Y3PwXjij+Y3hRAEDbGvQVb/T9KvzS+XViLP2/ktb7oOCS/
8A0KvhM5jL92xXM//scoP5qFXLvAHla/49KhP7tgu78SwT4/QvqcvwAgLL1aBRtA
+pd1P5ZV7D9OVug+VJwYP/ogkb4vd0u9ZSvpPn0Kl74GUjM/RudVvqCXxD/IKga/
RjHFP8mFLr7jYf++KkXDPo0q77+AjXM+/JWsvl2PeT/Kko29NmajPzsgnT/2zRo/
MhVuP03Sfb0Wtgi/Ww3SvjDEn74gfyO/dqBWv/4hvL+zrBg/isswv909Bb7lnOc+
qFXzPWCi7D0D7ok/Xsa/vkLGrj+yNRi/CEIgvzMEzb6RuwrAc7E5Pas8tb4NImO/
ttMyv1BxA78WPrK+VgsSv89jsr8hiS4/cxXhvjMEIj/9rco/n1MqP9+DgD94Uwy/
aGqMPivtFT82Yxs/ldmIPlqe9j7beUw/yfsxvxu2FD/F8QfACo2MP8Ylgr9TbtE/
TpuMv/rhhT6nscQ+WidJv5BA379OHTq+O+EEwOMckL1WFGXAm40jvwDfHMCyTwHA
HiUBv0DOMr+7Mya+Ty/CvoNAlL8ozAy/0KQzvw2JOz18Ybm/uVyuP+VfBD8SVpk/
96MIP144ET9RzwBA7VHUPWpXFj8ggSW/du8PvyLc977xQ4u/ytIYPcgu079zB5k+
uzyhvzpVlb5muCe/iEACP1BiVb9LrWw/IuVUv0CMzT6qWY2/BU5vP+ONFr+XSEe+
HoonP7PxEr7uMpA/pH6APzIbVr+WXAQ/dfnOv+NpDr9Au7E9Gr3yPWU03T6yEES+
995DP0a6n7+asyC8sr0Kv12DaL+1rom/por0PP1Uib5NdtO9Eginvt5PpL8STpe+
CHSUvqgL3L4NplI/ylkTPdVZKb0kgb6+qM0IP+apSj7wNjw/PPs0PoJBmD76AG8+
mKJfv5uQ2bxmYUu/vcIxPstwszx/BSS/tuyAvjr2or4nCgY/pWYYPizGtD8F6tc+
neotP7AxIr4G78O+BJSAv020wb3daZW/A0nHPkJYJ74Kl2C+mggavXlap72tXAs/
i65EPmvbcj5APiM//WR4vgyGPD8dQvm+Ukpbv6Uner3mjwK/pp9EPfgil72nAJY9
1ZSVviaN9j5o3LY+CsC0PlAUQz8GWEK/OwetP/8lS7/7u2A/Bfl5vmIRaz6dD/8+
BD2iPgMIrz/WIkY/0Km5Px3/3T76JmM/tg2vvvYCKz+QoUy/SkrTvhuYJT9jneS9
Ej4VPnhelL5QCtG+gtICvxb2iL8lBEA/GE2ZvyjkJz9IMCe+jAyPviaMfD8y0so+
wtovPoTztL0FKls+mlsZvresAT/V8N2+YBhtvbq/i70QCx4/jtoFP9vi9T7wyT0+
lVUWv1PhRj5t4RW/3iMqPzsvqL8LxtE/suq9v4vVjD6tN4+/Mkg8v50YWb4SOuG+
zQTUv4r41z5QTXK/JiHqve4wGz2EH72++lEdv3WHnr7vUJ2+nltzvgraPz64ozC+
jMAMPmwSh78EIDG/EY61vn1D5b4YNLM+h9BEP7YWiz+vjCU/fWF2Pro30z7CrwG+
k2SDP+ixer6eMsU+iqzyPbLvPz7u728/zdVPPqam2D+I7A+/C/gcP9oh+754m28/
48F3v4V51j7E8UW/5uLyPtPHnb6lxU8/ox1PPnuCXz8VsWo+8PkHP/gmrj42QiC/
eqMRvi0ZZ76QIvO+BSQFPzKslz66rJw+G2ehP8J7nz/qgYo/jYeRPvaXQz9aaOu9
A5RBvo6gKr9H0SG/i7SJvrrP575mlJe8uxoPPXLBhb8ZmQg/28DkvtgLPr8Qkuw+
7MAEPoBwT78tujW/LnNuPp0G4L0D/pu+yKyzPm4pe7+dYis+G4svv7uTsj1m8M+/
ynPWPq38Zb+TJWu/8pqsvmqVmr41X3O/ExVCP5sVbb/kk8o+4Ib+vosMdr6G9ME9
K73nvlanmz8DeHC/sQy2PZh0rD6KcQC9e7W0vu5kGD/O2Va/7NyWvsuZTb5u+T2/
9k3VPq0qHb/PxaA+Gk0sv9rYa77GOwA+og+jPSdihD9VsSK+DjhmP4gReb4Sps8+
pqUyPeYktD7wvau+umcqPzZIPj9KwvK9NlQLP5/0Fj/S1jm+m2r6PtYu2r+lqFs+
bvygvgw5lb7NhOy9Q2cdPrjyY78g3a4/GkDVvauYhD8u6js/npUNPqshwD9soAC/
H+UiP4YRGD76PzI/Im8bv7VPTT8xSUS/wmInP6vK1r0tXTg8M2KmPcl8oL8a+Ns+
SXKAP1gpjb8GTPI/BUImP4X30T4wVTo+Ku8dPvJ6Qr/gpQU+ZgC5vkDcoj7WXPq+
AQy/vpA3Xz8ORKG+jSqyPjLDUT7dnaA9rcYdPhhzsr7mjVc++G1NP5btsj2LTzA/
hfUEP+PyZb+bbUQ/ODmcv9Iyub4fE0e/7iGlv6Y3ib4FFQq+WVI/v55hvD7qkTW/
Y3YWP+Bi+D6zd3A/WasnvzvpaT/29kW/U3sTvjOpmL/4ZiW+kB6EPRCNCz8DN24/
PhXdvhZHmD5DMNs+AaEdv4jeqL2pKb29vQARv5Sxrj5S2Q4+Dt0cviLl9T6KmPW9
UAwrPxtVpb8ZBQY/mikdv36KAD+NOCu+9uXVvnDO0j4FxBu/QGpNPmzXqb71bP++
rfR8PdA+KL+Yy4S+DZQ/vZCNmL5W/b++b4qWvkA/ab4E7Ly+mgQZPuWnRr+67dG+
zLGWvj8KlL/tnZQ8AMvbvToah70yvCA/mM52P+aJ9T4TsAU/3aS6vjWG0j3qXD6/
DipKP1gfp77x5hG/r+U7P1Ragb/zrlo+xsiIvhhDvb8c+8K90z5dvzWYrr5mag++
VUZcP/v+RL+2OPU+wkzQvwvRSb+nmgW/ODH1vglYlL8qbVO+AGYbvqbzmr3LFiW+
eyoCPz4wWD+W/x8/iqeGP22xfb4Dim++9vGPPn1kH78aWbC9GtoAvs/HkL/az8I9
C1efv0xwg7+5XyG/EBNdv5Yqnj7I5c286rqcPpNRzj5glw29/cuQvVC0Rb4Xnsq+
P9YtPzYylL/xDZ2/BUmCvk67Rb9AGV0+cgY1vRriYz2aN28/VsHlPvtqLj8rh/U+
5VbmvOVygj67c4U+AoBjP03RbD7mpf+9GJ/HPtnvRr8r0eg+he2Zvk4lib6gFIg8
jSRCvrt1nD7ahIS/j17JvhX1nr/GTBk+oKEIv3bY5z14OIi/vkISvl72RL+Xc70+
Hm9IvgB0PjyW4Qa/1ccLPxCuBr1bOrK9bgh/PmbGfL6AcBW+Hu+6Pj6Upr0OPAM/
5vj0PkEwOz/Trrc+LeT9PodroD4SVhw+pjhLP2les77YZWc/0PF7vs0MLjnaJd0+
dXB/v42raz3mVjK9pqkzvxJQgz4eQ6q+BWIfvnq/W74CL6y+aB+PPotIw7/TgSI/
nKGkPhRWR74VSXe/0RQuP0q2sT5yQvE+cZk3vnZwQb5twqC7UcHGvQuqnr7gkgW+
MgIcvy7hwT1YObW/leEXP5v2vb/Qflo+19mbvXr9Bz9iSAa+Y3G1PkA/e7+GtS29
IKGKv0O//T4VhTK+XWKpvnpaAj892fK9G3JFvvZAVb4KynI+8sKDPyDLWz6CCWo+
Wx4lP56cw742cCK/QJYBvTJg476YExy+LSvVvESVCL9jiVI/UtQSvuUWJD8dpXK+
Kqx2Pg0sWL8A/ES/kONTv4tjTL9/YCO/pkaYvvxRQz8eocm+GxkYPwC9Zb8whgK+
YrZqPmIByz0Ebh8/zTiMPUApyrzeXu4+m13wvgAQi76H+cq+24QMv2ezD77Y550+
gKR1PNobAT/mmQI+yssYvg2G176lg8K+mA84v03B1T7CRoK/vhMPP+A2ur6tNkC+
yHYuP1dZhr7NZVU/XDGRvrKrpz8g6Fe9hYwZPzrvJD+KYu+99ba0PmZZkr7mnqi+
0Jv7vWqwEb/Juom+7gGevxDYpr1gSjY+WrWZPWipQz9t0PW+OEZpP6Lyrr4dmhS+
WzEZvrwWkL6T26q9Jn+iO6baGL3KD7Y+Jh+avrpt3b06Fgm/8dSDvp6rmb5zCVG9
AybLPVjeg70oV/k+YvAMP2MT9T7gNXE+BsOxvvjTXL6yZGi+qg7uPQYfAz2bomo+
oPxlvuoerD1B5yO+9dAQvrqzWr3+mCE/edqIv24QkT9Q9BHAsBNUPxYLq78LDoU/
ojtRvkvpBD8Arp66qJoRPu1k775iha69IkkJv3pi8b4WSq8+dVS8vqaERb1Ve4A+
ESk5v9BZhL6obmy/LtcMP1enND861kE+a+9zP4PRzj5Kipk9sIVpPmNj1j7tpOo9
x4tBPlPxjT1iaOk+U2ENv2fEiz5fFis9cO15viKsFz/iUxw+jgOuvmZYP775yjK/
fPoBP49yBr4zN5s80JfaPeetl7/Aqcc/nJgSv/rt9L6DvXu/TZD8PrCZUT4Eb4k/
jlOxPtYcA75C9Mg+3FRFvj1j075OBSu/UYRJv0NkUr9KrKW+iCh1PYGBs76mk0u9
ah1Ev/7WCL32z0W/h2Ksvnkwlb7AkvO+mUGDPr6ISL9tQew/PhKHv4r2KD/2rmm/
VTaMvtPQUr5X2Kw/20Z2PoC2XD/lf6E+6tNfvgBiJr9zK/6+Y9TNvz0IMD7Lvn+/
EFSxvWXDiD62+yq/PXKxP9LEeT76UBlAgt7CPneqLD/5uKS+hYb8vqLMGr8J/xG+
UmyXv5sn9DwEjIO/s/v3PbefA79W5849FmeMPnrJV74A1pq9yJO3PjW4S77gUyU9
KFZZPV2rKT5eNTg9kNqBvn6Unb7m5AC7k3Vlv+DKdr4DGwU/CUkHva16NT8mxdI7
ew0rP+gMrb6uZMU/Br1OPeRHOj/2WjE+QbSbPs0+MLwYKrW9UmrOvkwJhr/5e54+
isZEv59sJT/e/wG+AtzcPlK6QT+woFi+BWY1PldYwL6zYAc/NvDRvtpYZL5ORg6/
6mXSvepjDj2N14Q/6iDYPj06174rg4E/Mw35viRNlj/V4Lw/eJoLPy70+r4weLA/
0r4Av3CzaD8eODw/zv7hPiXJ7z9QPRK/hvCjPyFSJr+jXSw+UEfWPl5OLL/hVK0+
ZkZCv2A/ar5b2mG/cKwovwGoBr8nFqe+qpssveZMAD4ut9u9zhsVPmhSXj8Aa6U8
Ss4YPqdQtL5bKbk+tdLdvolCAb/6LwE/gPiwO6CUmz/m3Q8/Hpf4PrXuOT9k7RE/
RowEPl5Srj5Txxo9bk6pvrr5sL4WUjG//tIbv1ra9T7IvxQ//Z7jvbUOYz6DVH+/
uBY9Puc7Fb9zJ109QBSRv6b8oz05LoS/OWw5P7oJvL/Nszq7q0Nuv8y9or5qjya/
NoJjP5h4Lr+8wRM/nezTvdmNwL5uCzI/YOtIvnrSnz7+5gY/HZA+vvKy3z9zr7Y8
U0WwP9ulTr/DiJg9jGMGvwuN5jy3UjY/ozqzvsjeTz7jOt29A07/PdefEb9laeM9
PlowPi6k8z4XfsI+o5TUPsonZD792kW+PZhTvVjrLb4gaJQ9QisavsZHYT825l2/
tg5fP5Udur+30TY+3Nm6v7s5Pj4TPOO+rXSOPYwNL76GyY6+kagkv540n72t2Dq9
IO6YPZqBjT52X6Y+eshdPkvHqD8GOSy/1TfDP+wIDb8EbAE/yhWqPlIVGb8uth+/
akUZvr1H4z2aMQg/Lb19P2iHGj4AIhI+vlgSP6Wdazya2me+Y0qHP9VM576QaMw9
Vghqv3Ad075Sq7++LgRWvgrt3D3Wxfq9gunbvWMpcj1OFEC/GozzPtDYh7+VtGE/
x9ANv2RHIj8tS1M+qJz7PhDtBb9ad+K+dot9PvWoYb9DPxS+BBZIvx6Apb2bSRe+
83HLPXqg8L7JXha+lirJvppnpL6T9+W+Sn/HvkakpD1a81A+pk+MPpYHPz+w3GW9
FW0NP+Dx9z4NuUE+4F88PpacSj5WNMO+Osobv5P6zT2OhKc+Aqs5vpsf/j5GoMc+
/mi2vpoXUT+SuQa+QAZJvDObVT9Gcfa+M2gpP6OLqb5iTjQ+3VLWPvIGgr43ZoM/
3kcpPhSJED8up/I+ihQYPzPRN7wYCHa/XiRIPku4n7/df8o868stvx6ovr4yAA2/
Ur0Yv5EAEj4ahpO8L74Bv2YTn7zjlNO+tL8iv2NiD77yWDK/mtdSv03vxLxnase+
gqiRvmbpeL4md2W/gBNtPsNTIj0QQpE+SpicPyCMszyKS20+sy3vvmb2mD3+3GS/
ECsxPjnpPb5l+iC9MyYEP1a5Er9FC2A/pes+PvuEUz/IwWK/2wFsvxJ5Sr/QTtm+
Dj2jvQJOE7/AjZs+Etm/vgv0HT6IBOA+PiCgPNM5PD5KlJm8lm5HPn6QFb66Oz6+
AxAgvm0dOz7Kj7A9QiInP6XWGr+8HYA/guZZvxKWTj+rXhS/gOhIPAaS9L5+9pQ+
AFaRvjiAmD4wgZs+E0VXPSsykb4gGvQ9PbWcvulNir7e9K2/03TtPpVE2r8ApLg6
JYHpvfoEyb4wH3Q9teFkPicqlz9tVU0/Z6KcPxKy+j4WRBg+URDFPgwmJb+G1vY9
QODlvisRfD4QUF8+DWc9viI7vb5vlJG9ZGg6vkJMHj4LGDg+XYF9v5BqGD+mTJe8
rQDRPuAuMD4FrEa+Ot1MP7CSjLx4D4c/6xf9Pk6BDz993rI+ICtUPnN07z1w15m8
iz/9PSk3OD7Q5kE/xre8Pyrbej7LJi69GfK6PXY+6D0F55A/1SWqPkjJdD6jpvK+
LiTFPhsaAz7B/S0/1zcpPjZfoD7TCFE/akFNPoh1GL56JR2/bFydvne2M789nIy+
Jjhcv83a476lzxi/CEJEPsafu72GrLm9Yh+6voeXCz+Ug6O+E2a5P/BjuT7KaKo9
6/m1vVKhk76orSU+6sYqPkpksz4dUWa82YtKvtAX8D2WUhi+0p8GPIDmdr57viA/
JrbrvE16Oz26YvY+4DMEv1DbUz5aFnu+dYuKPppuo7vNjrU+jt20vTPBZbv4FXw+
xFdHP8+tCD8Moyy+PeVevKlyjr6GCPe9AG/7uyd0AL+jFgO/swgev9/Mrb4y4RS+
mXU5P2aaSD/tydY+ndHGPijtvr5qSKO+RlKdvTf2Ob+sxDs+unKKPF3mib+Yjy4/
G0OVv4g5Az93YL++/xVLv5LptD4wM+C+wjjqvqlPgT9K/ka/GvPwPkBq575+9f69
gnu+Prn6Rj4DV5494juWPmknqr3g/ZE9DncIP7bPZ7/9DR4/5jOEv0lqQT52QBy+
vYoaP9M1eb8ai3081W2+vobTc76atCk+VnGdvi/jOD8znQM/gJ5tP/Wasj6d+ng+
7UV7PmqQAD4WAgA+RwTMPepD6T67w4E+FYjdPldYgL8DRF4/+aKcvwv92b0GuJa/
CqAXv5JTvL5PW6u/mxwyP0YTQz6+8PY+za9vP1WhPD4rZSs/E0RMP0oSRz8+K0k+
pQvRPkoLjL1B4aW+4jQdv52Ldr4KiAa/ZpFqvoZ2Jr8gdOw+LcA/v7K02T5aezi/
akEnP6O57j72NwM+2llyP2hRkb1edpw/OROPv65LCT8CWgG/dU3GPq5E6b1zPVE/
AFQQPeFsjz+9Gq29XTsaPw99rT4tomM/4A8Dvrq43z53+xS/ux3OPtaBvL6OMBc+
4Euavonygz5AVb09TRSiO51z4z2j1My+LcBDPjbjC76vtZw+o+osvtQ0gD5u+uK+
G5ehvvWW5L5Ks66+WMrlvV6n5r48Tys+5h0avzWFAL9JmbS+soBPPjr2Gr+NJFU+
1zEhvgVb4L4TYKq+SmXJvRvInb5Acvg+M9ofvM4Gsj8W1QW/XgyPP4017j39Ky4+
QEhCPBvCYD6Sehu/uE4tPxzjxb4gmOw9WnQ2Pj4jYL0teEc+NA7KPuDB4LxoiJM+
a/e8vrv9Bj/SY5i+eOBBP5lOjz4oxyQ/8sJFP6o8Hj7QLJk9pXjGvfg+n742QTA+
s82OvVpJ770ta8E+8oKav53FNb+Wk1+/N6kZPuBBIzynXj4/2hTUvUYFzTwS82Q+
kH1jvl0Slz7g9MC9vZxJvqNWTr7eipi+Yj5OPlaEfr6LbqY+WbUVvkAzQ72l2bK+
94ypvsaY477nSZY+aYM8v+Nb3z5WlO6+PDkFP6JMkD6x8AxAjRs5v8A/TT8WjKI+
7kqgPrOiZz9whwk/yUeevt37Ij9GlTC/8qzQPgvBxL5jqns+ZmTgvgNIST4dxGo+
9cgOP/qtdD5t4fY9VTeFvg3EsT2W17m/EiCLPv4ig79eDQU+2IZgPvSbOr7KPSw/
EUBLPsYlHT9tGvU+vdU/PRu7Jz5jOey9GnnCvIf8hj4wFZ89VTKkvd6bGT8W4v2+
8HUdPo5Zn75XRRE/q9TcvrASRD/ow/m9ocW8PmMvA77DjjS9LSRuPjhOTr8w8IA8
3f2QvgZIgrxjXMS9JviHvuKioT4mZRE/XcPKPRqLqr6Vk0a+dSm8PpoHMbwMAgY+
n8EmPjtiKD69+DC+oFA5vTrzEb4bsL++An4Fv/orDb5OhDi+lguxvhLOub7IACc/
ZnGjvu5eMj6OfWo+anWkPnV/QT8V4ZE/iF1cPxGljT8jO0U9gPJnP4bXlL0SDqo+
gC6pPKOXsj75iAO/pDcaP7MGezxwJps+Xm1aPyjc2j2hFL2+SEXXPvWxUb8Tnf6+
8J4hvrYWWb9TT4m+ZcgAv2Ccz7+Wj02+hSLgvvSyQL/tKCS+wN6YPCbcVb72uLA9
MncePsNKST5l9fi+jnAevyNxmL9qgwG+xSeJvtKRxD7SAfA+ji+FvkYphj4bL7C+
9E2iv0033T62zqm+qjmyvYvK872aYS89Rkr/vlrZLb3EBso+NNSMvs9gkD4tf0C/
akaMvsM3iL4TzGk+KJ8rvs5SXD7B/BK/RstKPpjXPb89js69RQo2vua7i7zlaiG+
+7EbvkAqXD77BJY+i1qRvfJmKz/YNvq9HXCzvs252bvrNdG+kI/YvkXf6r3IX5m+
ijMPP2XU9j2euFm+cMKYvEuQLr95+MC+qMRGvpFYBL8sZ0U/LPI3vmalKT8yjUM+
jjjHPMX6Nz9WeQ2/rtWivlU6oL42692+qxqHv34aQb7Vrle/v8gRvjY/Ib7f0JM+
AiSRPuNgdz6aEvE+uiguPzNPYr2uGRq+/rC/PlaBDL7bulS+Oy4RvoAgz7w6jc6+
5GICvtP3Er4ySX2+5r6Hv1rJNz4iXXK+6Ax9vmA43b0KJUk+ZmnZvgHGvj4wBuO9
ZjWlPZhEir6oDGw+CVwSPivQyT4T5uA+CxiSPiXM8b49/iw/QKmMPNgfVT+lEIE/
oBzqPlp2FD56BjM+pjaovMV22j1eMBM9GhT5Ps3fuj7FRhw/01igPepnKz6flre9
ZqDHPDMptb7NNY++aoEkPvrNAb8GoaA+LFGpvTNj/brM8o49NcoAvnbkLr+eBUa+
09Vev7jbvj605qy+ZeX1PhrnmrxD8Fs/XQ99Prsjuj0jxec+iLnevo0DaT6d4bI9
lpYhPcAxqzwGVbw+FmuKvgM/WT+vmiK+M7dcP7BqH787gSU/fudRvy7kuLwaeUs+
1jbgPk2MEj9JLx6/FmbuvUxAir+z4wO9XsqcPkKGw71TQry8ckm4vrdzS7+iLWe/
dZh4v8OIdr/IXDO+0N0rPuvqXb9q89y+kseKv0nNx72eOiK+AUeGPogmoD4IwOC+
OukZvqo5lL7QE+o9Ru1kvtU+6D5w8o+9vmfMvQDSE72wWaM+7qzbvnC8TD8Tgbu+
ZeetvsM85r6q2Vi/o8JyPth5Pr/Ockk/pjA0vY3xUj/mVIU+cVYFPzW2l771fD29
o45Zv/3F6T09q1q/5kd6P8qiQr7uPG8/gLzovSCT2jzqe5y/QOuAPMoTwb+b5Ys+
/hmZv2gqiT6YFxi+Fes+PkpNrD4u5QM+nnC5vlqKA7zYPEm+s6Y4PQqHtL5WF04/
NbgVP1qMaD86/4g/RspLP0ts/z1oK3E/IZoQP/Y10z5vYDk/UniGvoO0cb2SEw0/
vntMv3E4Cz/SCwW/NsYSPkkAr74qIDq/ltOHvi1wkDwHVMO+AIskP0oKAb+rxY8+
bbN9PiNbWT3YCTq9G7M0vuiUvD6Wzt4+AYXLPg4OCj9WQ948A/OLvgNQQT7zBHm/
js6Sv4Yt/L69Kfi+7YLTvQ2fNz2yJiy+5vkyPd7zMb+an+W+CyWVvi/tlr4Ouko/
hAUZvnPK5DxI+xO9pIWZvoI5oz4yeBo+c3m3PpI2P78Kx9Q+nnOTvo0M/j2NiSy8
NgY3v+iHAT8exJW+gtUUPU0Zzb3vORi/qrmPv3o1c7/okVm9O4m7vhgEUL4I+vs9
dhwJv1QFur3NZcY83uylPmARTz6sER0+CbOJvh15CL4xb5m+bISDvvxEAz7Qyau+
kJOmvr3AJL6Wc8u+uhOEPnPrDL+jMhO9EBz5NgAAAACAEWM4wIretw7uozgK0x84
Vi+wNwLlUDhaC6o23hPLN6q+vLfbtZs3sD41NUVayjbQ9d02cA6bNymsxDYauKA0
6beaNuafBbjaJI008jirt1z9tbbg6243vlfqtbKEsDa66Qc2erIMtyNSgrfOeEm3
XVu+tv75njaDF8w3a++5t7H1tjeN5iM1+u9ANYv//ze2elg3+jGIN5AvyzZywMW3
85hitwbX+DfdBqO3VcMAOKj1GLnKfLI388OduYq1STjrLJu5WrauNrY1irnAv2e4
tjsyuUomAbnWfXe4837guGvzZLga0pc0bvAyuA8KMbctag64DXD8Nu1YY7d6iNs2
6EzTt0Xv1DfazD24a4cxNwiAMrcVNCo4xpQCN7Dt6DdKkSy3c3qTNpOgk7fVdwc4
Iq0xNuXuHjhNUia3y2uqNzxVCLiKHQk3MwGItlpq9zaypM42E8PoNkgNYjdlatE2
097oN2rt8re6d8M3k6PzNyLGjLeuly03pNGXtkbYvjSV4U+25Srbtva0HbeCMiy3
UGiutwDYH7emG1I0BrR+tsUHETdjOqM2acFCt8v/rLZ72QC4cKQGN4JGWbYmgBA3
HWLzN7YaJTezsnq1kiSkN7IMq7dKC+G3tUQoOG6SDbhHWgk4Pqu4txAewLfFiOa3
CiMKuT0q+7cz//+5cOXBOap857nyTr45dmtBOAjaxTnw99o2vjGuOFbMO7lTS+e3
MFgzuU1Fhbhd4PC4AiouuYpTJrkyXws3rg7KucfQnTldMac3xmiKOmiMx7hAgus5
BBk5ucBjPznDitU54DBTOoaM4TnzX0E4XzEMOdwAB7iTDI85oCRnOJaGUDnoitG3
duIjOmB/JLhDsfw5sH56OZRpJ7l7CPI40ysdOP1Xizh1D/S5ku46uq+2lrmWWaW6
/6cJOrwVP7r6o7A4DnceuHS+CrjGhQi2WToiuDr7oLfecCK41tqINoYc3LdMnQi4
xE+EuI0X87dsvzm3RvYhtyYpwjYOCCK40A73NxVR4biRpRi56teiuHpX+Lcyakg5
La7fuBouxjgOwgi5okDbt3Zq1jeGMV+4+IF+t3AkYLf4Vg63GE0SuNpXIzgY1ea2
sDtPNxVf9Tdq4ES3LZIUN3sCE7j6/aG20vNAuL56NzY+Kvy3boMrNjYW/Tb/cB63
GnGAt0rWWbdmg0+1nqpBt2UWHzeL5xu3MiLNNnMu3DVQ+CS3EDxdtHr5FLd/the3
9k9Jtg4YQreOvby2MH9xt8XGjrcVR123jaS2tHN41zbkYas2hZ62tYi5NDY2YLw2
HscJt8pvvzYGVR42+iP0NaAUgrWaZQQ1fewPNnY4jrVdNSo3Cj1StRWwMzZ6NQa3
NGentt1otLZjtlE2BiyHNfjNVTUsBp+22jLfNIExA7ddP+62zfHkNajOgrcjFrE2
632Ct/ofEDeAudu1yvHttcBBEDe+4XC37WqCtVjMdbdoR7e3s1pmt0W7KjcSfyi3
ddm/to1URTdmOYC3evkYN2AJILdCMhY2C240NyrixDc94GU3wqUtODLsnrbjSaC3
N+4AOGauL7gTUws3Jr9st0xFlrh1eg65eDl0OY0qL7pr7h06Ao/auR5rLTlaAqs4
fSptN/73dDkoGWg4ZiassYZ9TrdyGwO41lt2t1ppnjfFTtG3dTwrN7Zk/Djq7uQ2
u2IdOVOIlriE2ZQ4/rgAuVX2qzjXCxq45ntKNpEIiDhVPhI2mgfhNxzGhDnbJCG5
BTlPOVxKnDiwyAs5DZcBOaOlg7fCwEy48NaRtuLLrLfQGiU41p1PuLp+cDdb1Zq3
7ysKt1FFObdDke+3RAioNhqExrYAFbA1FfjXNt16NzdglP01E+zVNaquUTVmsrgy
EmyatuD9pTbCQ8m2nZIaN1dJg7cAKS43k1UCt9rZyTbmxwC29rP9td60J7eAsQe1
ACt4twJ1DjXp9SG3q7XtNuA/NrWDa441MYHANggypraOKha2RlAOtwaDT7Vt1ie1
Wpa9tmomYLbSDvK24vMzt31rVLaixBi2NqmdNubPYTa3gha2stwwtmZPczNJlMA1
Ni/5te0vQTYjowe2C48zNbRbMzWDhXS2+sdANBU7DTej6mK2Ev0FNyZs9rRyU5Y2
kyf6N2ErozcKsSE4uMEYNzoPJTag5F62rFsDNeSXCDVzbpy2Rw6Ltt5Gtbaa3NW0
TmdVNYNxXrVPZrC2W6EINgbdGral9cO2mhBbMivj7bZ1o422ktUvNro41TXD8jE2
mn69M5btszYNHu+zuFGBNqKnp7WTqO60ls/+tZp8mbM07xW2Jm77srVY5LXiKYe2
zjKdNbW+aLVGfMozL8rLtVNVubPcewG261YtNV3iYLVuohG1mox2Mm5yPbbAD6a1
6DMZtj23rbWaM1Y0rdF2tEMWpbXVwg41zQzJtUjTHTSIWrK006qYNSKnmrW1OJ00
MuYAtu4Ad7XP0CC2RlOJtZkPGrYJyI01eH7qtCPtXjX4D5C16hmeNfr65TRWaLI1
SicXtTKpijOTNgO12rbzMwMXibVFA+e0Qy7ttKq04jUosrG1gJp4NRKrEbZ6qeu1
q0jLtW0an7UFD5O1U4K0tDJ9ObXzhXW1QOmktas6TjTANJyyIMZPtXimQLXeIpC1
1UVctUUNiLUdkw21EwSQtGvkubWqRQszOl0HtqMEQ7SktIm1vTWCNU91g7WYL2k1
SnbTszrambOA1t00OIUxtc2siDUznj2150kpNYg4FLS+oYO09twxteKYu7VmS961
Yb4ZtdJpn7W2Pyc1PU+FtPZjEjR4wcOzJi0ZNTqcC7N4L+Y0zUe5s/2QOjUOzta0
cJJUNXKDdLXFihg1trcbtRQElzRu6E40lo0VtMNApTOWmIq1PA4DtcbzTrWFzlW1
7TpcNJA9E7UyEFe0zargMUP/E7WT2uQyt4wjtWt3qjS2T98zVlKZNaC5JzPRhZ41
T9KYtEZPQjTvFKi0dnKEtOw0qDOyQ6O0asBktbP2lTRkGqm1zVmcNdUrArUz6+Iv
VlpjtBL9s7UFMZM0TCQbtZCoBTPqlZW0W5EctSouJbRr5GW14Oo+NV6xLLXWF8W0
nLa4tGURMjXRNDq1Q0jQNbr+TLWSsDk0TQYQtAozJ7VN+OgzHoc1teNrsjJ1AGW0
gND/M344JbX2KrW0Np3utDZ0ObXN6o20o0f2s1ttQrUaX/c0ljwPtMPUYLTCog61
gyIOtjoW3jNmhwO2PXYiNYa/N7UOIxi0lpLwNOsdEbXY/aw08MwxMxrsFjA2N+o0
6lMrNXRaETW9ofqys1M1tYPBnjTCwm80Qh+Cs0lnBbXxlw40xnkptR4Y0rR1H1i1
EEkKtf6xtLTdiTy1znD+NBTEhbV74Jc1VgsZtUAAijWAaCu1EifTNNDQbrVQBYIz
+vDLNNFfuDRIIls1LTI2Nf3uYzSnG5A1VQkNNC7H8LPjsXy1+WeKtS1YXbUVq/+0
RWRztFIqjbU26WqxrrectTpvljToYQW0xpPNM6PJ5rNi1YS0lvOns72lobN1Ldi0
IbMotX6FjTMhUJS13k8gNeyfGDP2AYQ0Cm45tMIQnTTamdOyehqmNN2QfrTlhC01
jc0BseX/wDTgYmS0BV36M23aNrWlTIQ0uKTzs9aKMzTWkm80BZ2StOiK5zQY+tY0
CZyWtD4XCjWzql+1o7RiNUC1ErVGBYk05EaTtfzmCbUzs+q0kgyCtRa4abYxe6u1
/TvTNWs7hbZZLAs3njzftv0AxzbGeKQ11TgnNbp2hzWKF5CzVun5NDO8cjXGZE+z
4O0OtC17RrT8ysw09gYKtbKxsjRu4CW1Fyo0NTHVt7TSC720vlautHNUdrPNDwQz
/XbfM0Z/YzR9hpQz5hPaNG6+1zNoeeY0hgG+s6vJijQrWpC1KvSytNTwrLV3MBa1
2v7CtZKDDjWt5xC1OjgZNVZURbPLyeg08ZAktZBqZTSaw1e1ZgbNMSK/dLQ/rzA0
NtbRM1qe2TI3AJk0faKStLb4jbPI2hS1Vr5dtTnFL7UKYnm1DscZtM/IM7Ugt1i0
XlqctFKDvrMGwh+0iHMDtG722DRhr5k0BnYoNAuogjOOvLC0F/LAtDMyI7ItfVI0
RjYwMyvB6zTDhGizeTYqtT/uALVhgrq0QoBStTY2GrQOQjK0hmPJtGA2SzTe0Ec0
yDuVM89IgzT1ZLkzGr8vs/Ao77RJqkmz69tatBI4LTRKhFu0k2YHs9B0Y7RfLAS0
EoogNXMH1zOud1I1s3uVNM4QDjWD3S20XUzhNOM3/7J4/qI0JxaIs8qMuDLGeoq0
VMa/MxJ6D7VVrgs0Bz1IMzkQPrTF+140zVj4tF62EjTClvGzeBG9s304HLKyo+sz
Ju1oNO0G9jOyQsQ0vgV4NJKaGTSbSQw1WoiXMwB9BDX62xY0zr6ts+KRAzQyPBy1
Mr9aNAspI7NbaNEz9qc0NRbaiDQtoEo1TTs4sS7iyTQND4SyBti+tO37GTQQeK20
gkNINCbNBbXlKV+0cn4JtaWKJrQTJuexGWE4M+MLajO5uJozJvD9NBZZBDTitJez
NVEHtDON9LQVaNKz03oytOTeyrOOB6y0+KZztDpsmrOGsQu0TZWFNHVbrbIHsr20
Zp6rNBbOIbUw2GC0o/fVtOq3kbQwXgOxH4oRtTNgV7NOBCC0dgG8s4JZxbMOnAW0
JcWftGSYtTRj9KEzBp4INHB8hrKTLa2zJq4LNK7QsTRHpMCzapi6NCskBbUUlMI0
8i+BM2bChTRQ4+I0UOG4ND20CDO4+Zu0O/uJskerKbW2edUz5QqPtNgW6rPZwxC1
9JqdtNKlS7UeikE0tVwTtY9qCDW2EDgzlR02M63nzDSwWZG07lGKNIS0ETMS2Vmz
EkymtNOZsbONUnQ0aktINPrsHDSRVxe0GoPosUU5FTQmKx4z8yrZsqNRGLTj51q0
pbxltMM9TbSLitW0UBGPsw6+S7M23ZS0rg2ytOeLDjQY7Zu0P1+ZNA2bfrN1hQo0
YvNAtPZKUjRtFkGzW3aLNPHrFzSnqY4zy3U3NBbRFbLC1Zs0ktk7tCZlhTSwbsy0
A4b2NB4SQzNuWAmzgwhNNB1YbbSu7CM00t7LtI7GhjReLKy0wH9FtHqPz7HAZhK0
HTwXNK73x7I9t7QySlgkMiBaw7TmR2CywxPNtDgAjzPyB+ezk6YeNN20bLSi5Jaz
s4Dts4WJH7RUX5K0U+hlsxhrATSze2i0bZ9DNPM2LbPh4pk0oPuEM7tWyjTC7vIx
dZm/NHsuWzQdjQg0NxAgMwg3PTQShDW0PMcBNbr2tLMkTQ81AdpINIAXETQXmJMz
iMQKMkNCh7TN8AE06GWqs8YgfzQi2BY0mJiYNM0narF6axqxe0LhtPtnyjMmB++y
ev0GNLPZMbS9Ogi0ZR7ntLMWGrTWxoS04qsPtN2UM7MimEQ0Nk+xNOE0BDUKfq80
9U9wNF3nCDTGue0zEseNtF2V4DTHuTe05Wnis6/sDbSgCXgzsNAOMz7MHbQYJI+z
YMxftJoZVrQ6Hze06jQutN0ZojMzldWzxihSs3pbODKt8TSzWF6Ms2IuF7SKe540
e04AtdPhBbINNHq0Hg6qMy5LBrPAEu2xY510tKdKuLQFNwK0zYGmtB6KhjQvssmz
q+JMszM4eDE1lHcz/Sv3NKI8tLPr/RM16UGyMwrpHTRVbbEzgJEHMxLaD7MYLtc0
zoLNs9q+mTRmVa0xQPkWtE1sezRrzZMycITQMxIHBTISjwC01BU3NFsNH7TT13sz
0unHs9P1xrHYMw208vYmtK2rGLQYqquzSw/osrYDzDPMjqcyA9QFNGEIELS4IL40
E/M2spNXTjQiseYz+pAutANPVrMy+ZE0VGKwszJ1nzRT0QwzEIfYMs57grQ00SG0
u+0CtOjU07OKNj+0bTzYMiNsd7S89zy0MndCs5tr4rLLNBGz2l+sNKPjxTKta/+z
r34CtNRlqbQC58qz6gWgM3CCbjSI7QI0dj5RNFZ647PKCps06uo4tKjTIzOa56y0
EJUbM2AeLLV62Cw0/ZhjtPag0bOXXYO02EVwNB2t37TyXDU1wdm5tL1wyrJYywQz
KnmIsx5SL7OuU7gzHroBNBplPbNqc1U0OvwxNFEjGbTG7B40vnl7tF+Hq7LvxgG0
7cVEtMvzfrTCCXi0XbOcs/DXezOzCGKzC0FZtGSiGLRhOcK0GSSJNGlXN7NaHuUz
QvP9M83YPbKiIo4zglUetI53QzSJEBK0AF/BNEOXuLRKxjQ0kwTys24NSDQrDqA0
cIBvM4vYuzTT0020UiDJNPdynLSpVJA00VRDtAqfwTMwcLqzs1X3Mw3D9zJmy7Iz
gpy5M+dGALPW8Cg042HhM6ArgjNAHciydYStsxhk0jOS7xCz05GFs3v3WbRjte8z
023DsnPWdrNQuG8zTb0itDNH5rMNsPsx7o+BtBZerTMm2eOz26Qns4yunTNHr480
Lio+NOujEjQk7wM0rswMNLcPrTNCWkA0AGKtNPCO2zSmzOEz79vBNOWt6TPgU240
im2+NMPpsTI7v+wzgCMftP5q8DMgJ+uza5v5NIZoWLSIqmQ0s15dsZjo9LMavbcx
syCBtO1DCbQ1oTK0lqGLNBuy6bTW1R01rktTtDaqWLIia5CzihAKtdV+sLPj87oz
3Ry/soaMhjTaC1yzEzTaMyTqOTQm6eAz2kL/MeYaqrDrhYSznc+RtI2gCLNMsQu0
NZYNM5CxXjQCBjs08OlPNKa8j7Ni5kQ03+iXszApmbKuTcEzwpTgsiC8IzIO+ZEz
YCwutDNZCbFut7K0iEedNAqu+7IuZAw0Vi9zNC6e0TPeqxUzyrwRNHby+TNaN3Gy
tvaQMqCKibPtjuazUoqCtGtHF7PO+ySzJmAxMu3uGDTuqQC0G6OrNCrstrTDDVo0
s8CYtKgGX7RttWy0AKLItAEBH7TK71m0YOBuMjYzpLMhCAY0w54cs2DLILHFAxY0
Rpa9M0IbhjMXf0wzEqGrs+KB27N1VDS0CFhXs2c5oLNciTqzPXRMMvKEMTMSYEEz
reAcNL3sWDRGcYE0vdoTNLRtBzWTicCzXTQJNebHpbPqqHOzMz4EsKbQJzT0yQA0
Fg+VMwqJVbOtbRMzvRrqMk0P8LOx4aczM4MJs4McXDO+XbQ0YLmYsivDMDS9vPMz
ZgJLNM4LrzO8t6czrYDws+PB/bNt2KCzC24etMMCIrQyHrkznrI+tAQALzQ8kKOz
jc/jM1g/grMzCrix4tIEtAs2/bMIZTi0v21Ks0rmI7TlbcgzM57lsfa9ZDTqBQk0
ejwsNMyQLDQVQQqyDTH3souPb7O+MHEzNg5EM9WzyjNKSh80Y8inM+qd0TTeDjoz
q1NANFbaqDLvT72zOfmUtPJwvLOC4auznxsDNEKkvzPSPw6y2EEwNEZ8JDLOPhs0
PRBtMbWvGbPq5wm0+NK2stm0rTL4S6qzeu7WM6jimTJ+7pY0xqBwMsNX6TOK9Acz
j84pNOPa8zOGBPIyPuadM2bd1LMak/wzEAbRsv5JZrJ6cnWzUib+Mjh7nbL0cxg0
CHGdtEg8aDM6DgS0Ez2BM6rNOjO2pV4yyh+4suZC0jNu96yzEa6ns2DCUzLbX/sz
BRMMswq8rbMWKA80+KJUNDaYIjMaNlk0tbz4Mzu8mjOOwCOzF2oGM/gl+TOzQog0
CwzMMxpo9rEtfPgyTYiqMuvPUjMaV70zIAQJshUYHbTqOoozsORItJ1xbjMoszuz
oasENIyFxrNtNOIymyXrsp8qAbNArCw0li5fMy3YJ7LTP0a0276QM13+OrTL1GQ0
RryCsa8BBTTme/OyVTrmM0WeCrNRsKwz/60QtMrvXbOS1iS0A+k9tHofWLIvu4yz
KuFPtJDLAzRuaQiyJc/UM9ggHjOjzno016exMzMVNzDTnSw08GgWtMY3nzG91fYy
ghNDtJOR3jFyOha04GsgtP8rr7Oy+A+0HOsgs7piKbRQybc0Ej82tEjW0jLRc4sz
OWizs8tuLzLDIQQzcIXFM0gOArTIn/ozMEETtMDNOjS7YQa0zQRXs9qmFDKLCWK0
gyX6swjXvTJY+ai00lLHs5qUCLRgWn+yMuixs5VbjTJ+yz8z1QcONC42PLNltmEz
YIy+Mz2qwLIz6e2zAEPDtPV2mTM+KXi02Se2ssjmfLTLG2YzvqirM9K9tjT6yCw0
Q3wvNMVfCzPHwxK0GzD9s13G+TNglAA0hlKRNH7aqjTbR6yzjaJlsdG9xLL71XG0
KxaAs26ZvbNS3oE0Q5xiNEGaszRiWaU0lmIdsyrZvzOapdmuUwDBM5NnOTNrlgCz
qv3vs450tzOTjkq0MwhwM05XJjOaKuAzJWZbM3sjqbPAQF2yCAsRs5CYdTMbiGYz
kQayMxUceDNyacezsCYlMmYiZLOG5LUyMaews8MuQbSIlMgziSMMtDLlyTSWtMIz
xLKnNF5BgTLYLUazWI0otJArcbPK6+2ze67/M9LjSbPmVsszA3a9shAstjMaApyz
wLDPM2p8MrOFS6myxRTKtF0+lTItPlUzmhwQsSMLBzTCIwqzGsdzs5bu/DMqF3Cz
Gkd3tLut9rN82am00pAPsxqKv7G11ByzwptWNOZedbJM0S8z+uKrs0IXmbOOo1yz
/UyUs8rbnjOtzWyzyrLJMlMvXjOiWfAz5qXtMjDXFDSZSsOzc9kXs234zrNDE9ay
f+yVs6lvF7KUjo2y+uNJsisIgrJM7pczmoyBLxpbKjHgWiozK3tGtIYydjGf/LSz
wP8kMnjf0TPy+oQ0sNhcM/6XuTM3rASzMvXWMpNvtDOahPAyelZyM4LV2LP72n+z
c9xeM6pH4LMpQ70zDgvrso1gwTNV9UO0/78KtMrBPLMa3OayrUslskA0fbNEwBwz
Kux0sn22QrLKqc4zIPZftKEnyzPdtGWztm8etEha7rKdirSzaWgstKagC7Ncgsqy
GvBAsR0zDDP7OIqzc7IYsg0DBrTy3mIz7B02s6t8/TO9PVG0OsWcMyOlv7Nwfisz
eqX1MvZgmTOj5qQzBs5DNLX4wbKjhqkzxAO0s3oxj7JOwHUzTTvtsl6iJLOyDaYz
WpAnM0BCrjH+MOsyym+2s6q1XzQaKY60mq0DMX7RrTKtcNGzGpSCNDXCybOIGFQ0
nVvaMzNhOzOayuMyQkABszuPq7K6e6CzVs9XMvZ0lLPqNCE0QMUes75DzDMbjs6y
PourM7zNrDLbxyA0IiwWs2Ly/jPmd/yw3gJrM8NW0TMLw4MzG6w4M719UjN1xOcz
Gh27sibmCTRqukcyLWQxsWo+1TIy4+OzMrmpszXkcrNmqAGzpjD3MuXBqzJ8KKkz
AEgYMet+tDN+OgC0Tn+mM2WE37Nd61+0/Q3xs1Z3c7Pw+a2zVm5qsuok0jMqFf+z
IBuXM15mHzRL8IszRWK2swZG1TOIwYez84tvsuj5QLLM05ozHREyskSLQjRqOYmz
i7qZM/qV4rIDgfIzoa2bM+X3gLM4wUmzkXOStIlIK7RY9A+0ANH9s+soCLMqVOWy
fZvlMy7BMTSVLdSydfFGNF1xVLPbrAA0ll8MM4YEhrPiQXIzqyaOtJA9PzSa4V60
KLmGNB2ufrKGr5mzdkabMpolFLBmeHswfTKysnpiELNgnjkzeueSMoHxKDNKUl2z
i6wQMzAEVDNFw0gznfL2M7DmejMuZJ0zTU5vMrarFTO0XASyylCTs0b6mTNzVzox
7fR0syP+bjNq6vqztQkOM0KP2LNKUZyzFXiJM6Ne/zIzS0uzPpiOMUEgsLO18Mgy
lcQJtM8xCrT1nHO0SomGtHLMizNXPZ+zabIDM/1BY7JA+p2z8sqos+tk87Mwb2O0
AOeuswsUebNe6eOzsunkM2yHsLO7KwAzDkwJs5rwnLBtNAsz5WPKMyqsCbTiRzQz
YPNesxvPSzO+QLAyUHMqNOClVjN6jdGzsFU6M8NWDjPZhKwzstWHs0YX5DPNlNUz
fTFds2/AF7IVn7ozwJ5ws1CpDjRjET4y5vTssfPVrTDVXPWz2JQ/M6z6qzMzULwy
yWY5MuiwjTMaz8eyec+Vs2agPDQYoggzSpQCNIqotTNDfq2zkyR2swbq2LJvTgi0
sKq2MW0kwTKcdZmzh0BEM3iNrjNYXCaz8j8oM/V8LjOtz9Sy8IP3M8sHLDImqxg0
VX9vNK5F+zOsCkQ0HuEeNFFeSLNnVRAzHBKlsy7Pm7P+BC+0s0ZSsshNWrQtPT0z
QhqMs8ZjEzNlJLEziaOVsx1s/zOIBCa0nGrDM1nnsrPaXjI0OxDHs7723jOd/PGz
mvaXM7ABajMzmn0yLgsMsm6FjrN1Nkuz6qgatB0GUzMzSfOzLontMngL/zKfh7qz
QtsCM61Y/LFz5KEx9sWjsziLDDTb3Kyzd3Y/NKS7srOF5iI0zXssMUaM/DNe/siz
ADljMYtqB7RGjhK03Q9hs1Yvp7PO+sAzOi4lNMgRXTOaefkv2peDMo1CxzFj2O6z
4ln2ssCMpLNiRgy0+O+nM1Cn57LQJVkzBsHlM7AZxTMND5OxJuEpM8WmabPmmQyy
7jbZs/p78rIZzQW0phcWtL/tvLM9K3mzhsWYs74OuTM067azYwPps+PEbTPqPdWz
uKpqM48PgrQmBIYzPqWBs7//LLNHf0wyRZmRMxrlTrOa+aYvI69cs8aiBLKqiruz
1hCpsvo8LDFOS5IzzauCsqqazTPjsIazw22cMs3WebKTEogzWsucM5NEPTLaT5Qz
ygOcs9sZjDT53b+yMwj1MyjnljOMtDi0oIkrMqiipbPdmZqz9d5ZMhf8jbRYXu+z
lrDLsxhvtrIKZdYyliUnsQUejLJIqjwzfAYBNF1dBDKD1fMyQMvrsbVz3LNQ7mEz
86h0tApAZ7Ptywy0fcxMslCmu7JFKzM0sw6lMyLKOTRQBo2xANQBsR0l9DOgkY0z
A3YLNHpTn7OKZ1az9g4AsjD+2LPt5qqyfpw+s+0LazMu8Agz6J9kM9ZmLzOGmxUz
UqfpMyYjAzM63cYyJZYZNEDjWLTgei00hRFps5wryDMg8U6z6lMTs2oo17Nqy/Ky
2vAasdo62DPywN+xrb1bMxbze7Otc1Yzbq24MzrVyjGlimIz3t4hs3t4sTNa/p8z
Q/Dospq3VTOiLYKzvBdBM/PGvrMjyMgx7ju3M04vLTPt468zgEzksqoKZDN4QmWz
SifbM4wCj7N9HFkyjcELtPLVZbNFop6z0H7Ms2V6qLJFpRO07R+Dsr3+HLQm+Ugy
sPuds7Lp2zKSKAKzEyb0MQs0ETOoKBezrfRxsxIM3jNCPe2zMgwrNLPbJ7Mascsz
1ygHs7LThjMD8lWz9YVLM400xLJWh8axsxtoM1W3pTK5miszCsT9MvoVF7LjcC8z
o4dZsnUi+7JOfh2zPRDDs9WPKbR6f+syXqbws20S1zMRR5qzAJD/M0qkdTN78Bs0
sgOCM2SrmTOmUYgySHK1Mpr+sjLDAMiz2jQnswPw9LMgOkwzMvaSsq6LLTRFEt+x
1p9uNGMSRrMaCESyc4HMMz1SYbOF6VE0N/C8s2gxhDL3EAO06bQbszQoCbTlYraz
nI8ntGKvGDTSjE2zrfoENHCUq7MIuvoygCkhMdPS8rGYehwzR2Eis6qi4TOyu/qz
I81Bs/Pq9DLrJICzAN4jsO2VILNlBCI0zWhksQMQxzOG4oozYlCxsm21QjNWcgkz
GhMDsI4vFTPbco6zkmxaM74GxbLm+g+yehFPszkmyTOOx0IzlqsCMxCz6bKTVVkz
mCvosw6CdDJQvNcz1i8HMtgf+jOYkLezDXjQMTVr27Pa2GazinFjs0k7u7My+TCz
Urr0sv8EMrNjbg+zlswOs76oSrOe7oIzSptnsxomTLOVxwQzelkdtHuwUbIy/ISy
kgWlMaJ/HTQ/F6kzhliys1XMWDOQG9izQ8QTsnTKnjJ7eVKyemmOs1uQSLJCxhsz
FZ8ps5qM5zIidPYzl83Gs9dSLjQaWBAy2wQGtMK1BLMKcSu0bSc2tAIeIrRW1Te0
NaKIs6LU1rPWtSkzAI9LMOZugDPgOKUxprwxsT/qgTII8RszoigbNKnnGDSX/jwz
7VsKMbYG8TPqWxqzG/OJMr+1g7OtvLSyPRzdMnPSsjMrFugzZhk8M+a2nzOaj0Az
nsOWs3PNq7EjiFYzcEUjs017/TGGCnwy5s6mMtOiBjQWHoczFAUtM8a94TOJgQwz
wsbJM2CRjbNKndYzli8GtEKg+jKKFM2zCyals0D1h7M4YQszxRYiM/79CLNra9+y
Nm7TswDBhrMXjDK0HbfWs4qQM7TqRqizpavHswt6VbQLdlKztBGus1jsbDMsnQcz
Fk4GM0pErDMUfBwz1lKPs7NqELDOPqKzM7gusKTdObMFYPCz2CnPM9WAebN6+h8x
6lkAszMAtzPo4AKzzVASswEhCLTDqVAy3osatOqBkzP7fOCypv9LsrqjpjM1jSmz
A6yIM2sP0zMhe7izk/uLsZZ5L7OmEqYzRiUHsmaOkrNRZpqzI/gMsl0SjLMoa/sz
NtxDM9FtlTOGymWybcHSM44zpLM9TqIz52wMs/P2BDNNKnGx9kcVs/7K97P6Abuz
eLedsUZ7SjIeBrAxm1cYM0DNbLQ62Aiz5XYttMC9lzGAhe2zRQCEMwYYlbOD+owx
9lSfM8oVxzLNcjE0U45jM4D+bzEqyjIzGvdRM7IAmzIVbx80QzrJMmBjMjMSDcEy
wz7SMvqcGzNuw30zXq7DMyKkzLJzUZYxQG84splsobL9FScz4DD9sj6VgrLlVe4y
0iaUszIIDzRSOUkzMpXcMzbhGDTwKbYzPp9dM835IrMtqumyTi4Qs90YJLJd8vez
Uk6nM2YMBrSNeR0zqzYLsnKWUDNuWWEyE8oMsvJpUzM2aoQyOiyDs4YJkzIQptWz
3bJoshYhqTIFBGkzQoQYMzb1ybLGDyYzJp4Bszt+lLJIVc2z9q4Ys+0uo7MjH58z
PiOxM6a0ljNtvSk00jqyM2i0+TK4xCg0Qb2csvim9jOBeJ8z6RyQM/UOVjQh0hs0
YloDNC2TWDNTbcIwIGZss/oQKTP4mwazxVxRNH3GibHBxD40ejRmsr3l9jNEJL2y
M47RrwU95rK6vCOzh5qEs2f1g7NIWfeyCptIs40qLTNNzgO0xuZQM3rFVLP2NHIz
jkIJs5T0yjOrhewzdwUUM2ZBF7Gb4ZCy/hd9s/lJIDOK4zGztGjJM7yLvrPqkboy
PXdwMsXYEbKCqxuyTmIEs8Cs3LKqNp+z2yskMz/DL7OGdGcz26xfM+osprKtO/6y
Ogses3XrArOK1/qyq/MQM90D1zIq4VWy4Mwps+LGXLKV+x0ykgnuso1hHbBY+Jez
J2qtszN1IjJu7Kqzk5lVMqDNcrL6ADayYUK6M0Zp77MZXZYz5XORs4Ya0rHaM3mz
m3gktGZ7gTPSeayz23E0M5bzY7OWmlyz7mTUs/O5e7NFoaKzV7KDsgNhWbOzgHYz
Oj/esjbu5TKTdPUxSBsQsdVPAjNuIBMxMFkIMyLQuzJ2D50yyn6cMy0HcDNzMzIz
qi5qMoDm0zA9WiI03aiCM3FySDM6sjMykniAs/mchTOOmIOzAliysi0N57NFY7sz
nq8kNwAAAABwzNY3sBqPNgbb0Dd6M+W3w7FouAWMtzdNEeG30jwFuECMxzZQrAO4
5o62NVZOCrYgpLi3DgFkN2NcOLjgk403nvbItvrCYzdjz9C3p00kuN7NR7d4Bpm3
E52RNt2dA7YVGDU35/kmNvogBDZeko426680t3KjQDdErys3DTj9N+h7ojfi9hE3
VusENmVUjDdo4ie3Ia9HN1q4irZRywm4Dvbft4OVXLhihQy4J4YxuAD89DUJOAq4
LM6FOHBHL7jNI5+5IpdfuKsQYrldoHg41ZaGuP0NaTd7uIy4laiNt+qksbflRYa3
03XUtlpkbbheNZ22PPCst0YiBLd2rNM3h3QGt33YsbUvJTO3RnK3tjI3ALddJR83
Dq0AN7yei7eNaPY2jVBnt9ZmvLcKKu415i6ftkOXnTcCYMA2nRPQtkutIjYhvaq3
CMsotSTgkLcR6sA2Yi7hNgmBNzdo4sc2gcuZN1mFGbd9o7s3ZpcJuNKNGji8aA+4
zgMbOO49cLjCybA2KKs8tx232zcQsy039qHgN/Yp1LaVFaS2iC0QtvZcgzfAoZ03
GuSgN2jJGbi97MY3MzJAuOGHoDeaBDy2Y4sQt7ijBTheVDE26BnAtS6stDZ20So2
Ht8ENsWYyDU9ate1nXLytJBOOzWXxKq1Oi7atUDrV7ZzaPe0hQ0VN/IhZzZ6O3U1
y50+No6B9TbWCOC2GnyoNjg8mDZWAx81ymISNlp27DXgX123JvVntTa1sLZd8nu4
5Vo6OQASNLmD5ru4M9VausZj0rnBDi66syRANyVOuDgGme44b9GmOOXdkDjz2Gi4
KqziNyDOxLWY0dE30gshN0oZWDjbsIi3BDK/OLIAE7gmub84zrClN+aZWDjDRU84
68knuAOslDjWQzW4Jq3VN8Ut7bhmbGK1nhn5N2rvYThTdG04nmrwN/J5qrdQF+A3
fS5fuCZkBrfC+Xy3cjEFtwUsbrd9AwM2Eqqctz7gNbct5Rs3ELI5t5NFXzcqAeA2
phAst3KTgjbjy4I2e6c/t0WdMTfCGeW3658QN2MsWbdVXpE2WoWiNej0kbbinYk2
47jgtSpaATYk/qe2GpdUNr5FJ7ZpTEc2ci9Vth0DGDYgsYi1k/YItYi/XTXBYZ40
IFmas8+6tzYA/ga2LogmNymssDV5ZSE17fg4NbraTTYGqQwzlCaVNgToF7ZrIvo1
2LdutcutKLWmV8i169d+tqMUcLZKp/20DSmSND8SLTZTHQs2GrYqNmvE9zXak1E1
Cuo9tWMmYjQa3VC14zbQNRIhZLYr2pM1ldCZtlGqLzYTWvq1knAVtU2/eTTGW9+1
6GszNgvaDTVd9kc2YzcWtjpAATYanPe2zM8tNq2z+7WoRpq0qGyntRpYBrZxtDq1
/bpFNG0+orMDZ/01E3CitRC3u7V723i18DlCtoq6BbYQa+a17iYRNgkhlbSGLFc2
PtCTNWfTpLVQXGq1skSKtmoGHLbdfdm0GvJhtCKsyrXCOZG1kJkBtSuZhbab9HI1
lmB6tktIc7boqvm1fQyztpqE47SU3Ts2u2kBtlKqEzc6wzQ2s5FVNor6WDdtccg3
YukXuC7l9DhtEuK4owGwOLKoG7i2PEG4NlQvt2CtirZiVnk4YuCyOOa/UTc6WBY3
vcsdN4DZ5TYDdwa4ylQptqxmGbiapD42fULhNpNfbDdZjhY4eIKCOAGCujfStJY3
S8DaNuJpiLebPb63vbxeN87AjrfqhwQ5BzSsuOB62bZN2ji44+NXN3o4O7ctcyU3
aSwCNqbxYTeelCg23tf8Nttc6Tb77w+21uYSN9yUkLUG3wE3Bq98tiphFDRK1PS1
cAentg0yVTQuk6C1gTGSNUpTeLbjUko03mUhttsr7DVFHtu15KyKNnr7EDb+1Au1
Ys4etU5tuLWKp7y1ak+itfsrmDUAJu+1gJyjNBbRU7Yt55e1srBUtgfwH7VAJBoz
DfkrtYC0CTUIIms1pcpdNbpAjTJo3w6zuVyANfRrgjXWm2c1DHzFNSrZirSeCaO0
2i2ItSpN+zTQ9ew0On7ZNWDvBbaeBU818l8ItpZ4uLX655C1pTiftYCJlzLNeOA1
9QAstsKNpLU6eqq1lZ7UtZoQdTT0bbC1PEiQtzNnPbdccLG32nfEtsH4m7W72Pc1
0BjrtBOKGrW6xEU1GxxENj4ByDUML7o0gPEGNKusfzXl8cY0+jkVNpLlEzU9HYc2
i66wNZteBza0j7g1gNoVtVorWrSqD421mr2CsyhYGbVLRLi1kSe/tH7FTTX7x/W0
N+4zNRUtk7UWtaI1u7xLtXBf6DRYcqc0M9jcsY4ap7Tq1D01LvTCtPFWHLWQIdAz
l3w7NOfzpLQtTY81Es+AtfLqizWpKS61EMrpNbPQCbWIxQk1JVSQtaajhrVNlkU1
g0AJNI0DijVA3wM13ubYNN8MJLRYFRo0PqiwtNN+/rRdDrI0d72Std6aEzWF4AG0
TZPDMZNzbTUIPpQzQ5p8s7bLojPm1oIy46PdMyAmYTSayD60brprM+josbSP8ik1
8ruktAvOGzVybmC0oEUEtMLIADU7n9K0W98nNTAUG7TwBJI04SSBNaoDOzTFHQY0
Io2ks5VrW7NCAVSzeKmlsnhHh7R2j7m0dInDtLZ2MDSCBr605oR8Mh4cq7SS80G1
mRsEtVydhLVCXgK0lsSKNPui0TRyarM0doyXNIXqkrPbKDm06pR5NC5NqzQbzMk0
iv5ZNDJD8DOYj900SAVtNC+9kLS6RyC1XcLitJ9uN7Waz9GzXmzts45xIrWq598z
DlYstaSsArWKsfUyFc7mtL1IrrTOdj20t3i0tNp2mrM2XZa0TXItMoq9sLSOeJU0
hfeGMyD0GDSm2By1U5CFsx9PyLR+Vmu0c7sutZYLgTRQkUKzmREjNbBV3jVkR6i1
QA7jNAyoArbCXoW1wizwNIXR0LQKVmw1OrqntHaDRjWNoGa1QFocNHUmMbN/jrm0
mkwDtYJ20jRuisG1v9UWNdgUi7W+eLe0mPO5tFIr37SANuozM2DIs93lFDT+w3c0
9muoNAdggTQ73YszHWjMNOb07TCqsfgzTC2DtAZIiDTGWli1f4EsNU6Vo7TqPM40
gkEINJULVjRa9I2zVWigtBKHATQorYy0FpSctO5UTbQEfry0Llt2tDHrgrU6TkK1
GwI2tQO9dLTyZ7e0nR9EtL4RJLVxw4+zzn0gterzBzUIMNO02p7vNHMfcbRZjiE1
QTWnNHoGybOAAMgz0Hs3tG6QyLTrR8uzBl16tbMB7bNqGXG1phLutPr11rN4wnE0
veOiNCaj7TPAP0OygxasMraGi7NOmdgzkQaIs6D4FzQ13i00ncwus0TggDULGCk1
IFP1NMM6ZjS9a6yzyk4kNMf5qDQbZFk0gJifs3rDNzRqh4azUBhftCDW17Mzu6Qy
stFhNJhK0zRyifszLq51NBB5zbNmepWxQrBItMhTa7TuMdwz0QUoNE1z7LMWn5oz
3Sw/s5chGDPDTIO0kT2HtG/sJrXixCq0glqDtEM7K7UaqDO0Cv75tAVpDLWo7uS0
1bcDtXyVkbQR1BqzkH3EtNAiMTO7wNK04T0VtL0On7TjuE2zrSkgsmYcTLLmMmWz
1gdIs2Ou2bEeQMYyyOUHtM7hjDIAPxe0UQYDNKDYzrORVD00U+0ZM6h4urNAn+Mz
Ew57tN1ycrSN/s0zBlzBs7KzoDT4zE201Fs1tAsalLR7/Ay1xXlStX3gErU/0Qi0
yAuitDOhhrFA41S0eo2ZtKDAlTM9wjuzU1osNEePFjXpPCW0ahnhsvqst7QcW6uz
mmY2s5tkODPaK5uydlCkM3umEDSB5kY0sraQswqGwDMnTyq0SnddNGXXzbOR6wo1
NlcXsyBd/jOnWpW0hdvAtDPTdTDM/ZIzio+Ls0Ug5TMedI+0HnOoMzHJBbS29Qsz
wl1btPbKTTO9dlu0LVestI1wtjF4YCK15l2Ks2Nu7LRjWQw0E127tN391jLwS/Cz
+K9wsyXgwTOI26003QkPNB7ctDJzFuI0SO65s/IXQjM8EQy0ZbT6tCMcibSVELm0
bRLvsVsq6rNPNJA0Ex8TNPqO2DKFQUkzwrX0s0aEsrSPk4QzQfyXtETFALQeLjq1
rYd7MzbczrMlk4E0b92JM6KpiTNlCIYzQo4ItI9mHjQyTomyPQ9Os01QHjOt0Iq0
fbZaNODuV7RqCkW04goKM4nIE7SoIIkzk3TMs+tWiLQ2eOEzhk3rtBCz9TO2heS0
OlhAtI7Y4LT7PLG0dhmttK2zGjIGaEu0thKyNL2i2bRay+qyFbykMlUokLI2352z
JjYIs9vpxTPOAEe0jtJJtLksmzOm6AgyW+9Cs6PDuzTGIQ+0PsKTM2uLnzOKG4Cy
0/sVNN0EQbQtl/gzsCYltMLjXjR8nKSz+yeaNBU0gLRte8w0BqzJtG3z8TOShYiy
My11ss6bY7PbX2oyaKkUtNwsDjRA0weye2vGNO3vETS/VEE0BqtmMtZV2zMNAmkz
DXiKM/E9hDMterYzDdaftD9PKbTWVOezSrIetSy/BDS9Pse0Ft8qtAjc+rOm3660
APbDMa2YhrHyGD20Io9oNNvH5DMVB5+zIICdsra+c7TqBW206BdQtLvvSDSWr8iz
spp7NHLRnrMvXoczzko3M/W1XDNg5FizHKlHtLa4xLOwX1UzU08LNGLxEbRrUqW0
MtektK7blbQTpM+zW9qYMhMT+rIglHa0pinfMeodVrRmLaMydUcJMTMxYjNti1k0
OmCGMz7UOTSitQS0piHDM9nPA7Pe+xo0BSnlM7RBkzSzB9Cz69s6NES4xrM6z7Yz
MCFHs91aPTOOIT20TZbNM9VVQbNBeLwyoD56s0hACrSA+Mgx0ezLs7LflTONoJoy
Q5eAMzg1z7OmpUyzNcK0s9rp1LPaWU2zSrV1tMWgi7T9KyW0zW9xM4ByvTHArn4y
1QrbMvKajbOhN6S08I3hsyA3jbQ2/dWzSuQANONM/jKz+FkxTqzzMx1X0bPRGAez
dtjcMr8vgTOVqrczQ8njMzUGtDLMM8KzpqUTNAMBUrQNThS0FvUds9UCI7P43T00
qzcRs+ud6jQeHw80S0ojNIC/RjJTH0KzesNCMQbFFzPN29IxeH0Os1oaeDLnwbsz
Lvi4Mu6liDICDx4zDzs9tAnjlzI6ys6z9dSds7FEN7MpQza0yCSZsyXcH7S4IRQy
ZYjNswaKVLPtaBm0xHaXMgRdwbPWdHIzI7XQs61CTrMOWtYy/eBVtLiCZzPORwS0
0qgtNFIcETNUtiQ0K69WNDnFpjMyENSy+Fi8M8An6LLiQo80rbRaM/hjwDTlkToy
Nmf3M74fIDO6DCU0N1A5M/I9dDQmUtAyIcMxtHQhHrMuksK00kNfM9JfLDRspDo0
heESs10eNbR4wQ20cuBvs6BpnLMwqZYzt3OSs1aGGTR6gA6zagxIM1F9PLO4T3Ox
7a8VtFuHOjRcQI8yrBCGNDD9cbOgAlwzW0vPM5unArNGWaKyz6GgszK5vbP29IC0
cC/rscuJqbTmBjwzGpRAtDjiorTzFs6yDv91tIrtMTRO2awzTU9fNFpwbrGCqaQz
Ju8UNPPtDTDMPkkzM3ActIv2F7SgUHu0IRi5tMCPs7FvpMO0QHKksVbX3LT4D260
YMbjsw6O5DLYcYYzM2Uus4H6xrJj+Byz63pMtBu8NbOuLVa0pU2BMp0w7zI/JSe0
5MWbMehKALMucCeyXIuwsg7NfLNxrp0zZgT8s53RajPo0Zgyc2T4MgSrGzPef4qz
+4vds/C8rDMb1KSzBlwTM54yFjPcyy+yE+xYso2Us7LohwIzSJy0sppv2K8apO8z
BRNUMjVWszPw8voxTpM5M/SAILTGbQAygg4ItPrQVbFJjbmzJjqaM85PPLNd7nQz
+jAKtF4PlLOOarCydj/js7/aiDKBncGyUS+OM/KIizTabnozLjEkNNhiTjKzQC20
auYNNA5YirJLJ2AzfHEANKQWEbPY4xG0ksRRM7yskLQdNXUz8NxltFqKqDMVFpOz
gH8oNIaWlTNmy8Ozkn6CNLAobbItexCzqlX8s7sjKbNUVTu0UiAwtGAlIrNqKvIz
JjrKs1Wv2jOl+RCzzv+PM+MaFLPupKayUnMntJsX7bLfRQW0JgIxNOP037JTm/8y
iIHOszLlALRzc5K0Un4HtCpgz7NdYTKzqhSBMwBGdjOa4xg0BnQBtE221zLjXT6z
1lLGMrUSjzTA06gz0+phNC5pg7NTEJcz27GHM17Uy7NjdgA0ysuIMx5HubN4t0Iz
arGcspRdk7Oa2KGyBcz1skL+8zLG0mQzgHj+M6hQIbMqtrkzKwspMxaR0DLTPxaz
Zahks5FgtLIyewI0qghEs2oIcjN2iWmzhbHHM5Pe8TPjt24zyspRM82GYLOTFXUy
MumYtPt2q7MDfVu0/0URsx257zNNFLEz5Z0Ns8NrAbIDbHa0wA4UtNrAFbTgd7yz
kNj2s9je/TO29BG0crDzM4CKZ7Tap9Sxen9TtOyyBrTm0VGzONYWszZBaDQw7r6z
pq1SNGYlqLJFrdezQ0nzs9pUJrTZAxu00vq3s0VLOrRyX4CzcqfKsw3RBjNWi9Gy
8pVQNCK+VzRdT/mzj9EtNPXhhLNjwpOzw+Lts5PKQrNs6Q+zPSzaM5AqwDMtqOwz
xsjksVvJPjMVgVG0NcPTM/moD7PTPYGz6tPjs3op0rJue2K0boVbsiMD7zMa0v+z
JVNdNHEyorTTx+ozswMTtEsN2jIbcgQzbSpXM2CMtrFTYW+0W9bpsmShNbQAvsyx
SmSmshPxHjNyztmzLZ3bs3O26rM1GJOzr/EStCBtvzJgoF6zgFNSMfgUGTQNMDgz
UY2sM3vAdDMfsMs0NLbKMu5mqDStFmmzxgDpsg1M6jJdI0ay2ubPMlD+YzMehxuy
jRYFM50mCDL23YgyEBpwMmHjPDO6p5izilQds/ZJzjHnUwuzSrC5MxpRlzL2HQ0z
0EnKsnNBOLIW2omz6zt3smb39LP7dZ2zn7FGs2ZOK7TTqk6z1Yqys5Ag77Obizmz
bgObszItrDOGk0+0YwC0M057+7PIRCoz08qss/gbmrN3FJezFi7wsyiOtbJpvMoy
YcQIslbDeDPKqkUzPo5MM9yoDLN111m0DibIMs4TeLPPbZQzK9mms6bLh7ES+Bez
qt6BM83fLbDE/0M0etLps62s+zNqZxC0FziHMz6dlrM6t5gzX101M3EvlrJjcnIz
TTtfs1tIETODdv2yAVmwM7Uz2LJrSWyzXwais898ybLFOI+zc4ofsTI+TLO4vxqz
u9t8szZykLLwblWyh1fJszMrsjOYUNeziJdsM6UgqLMOaCs0JhzBs69/ADSa1Qy0
/Qv+ssM1RbL+BbOzsqAzM0BKdbPrnHgyIoxFs72d0TNTMXEzg0iuM/w4gzEZRbIz
g36isn6tuDObS9gzs3UsM5OZPzIeZha0V3+2MpP72rNNGo0xQ3FyMy0UUzJGUYwz
jja0sw0mVrNr8+qzXrU5s7JFIjOi/lizF4U0NHtdLbSmygc0NnqQsk6gkDLAvDkz
45aYszrcATLTNF2z5T9fM2KLBjPzP4SzIqXrMs3D+LKQbu4z48XPsy2EXDMwn8az
buWjMsaLvrKGb/2z82JCs8AeKrRtecqxW465MzJPC7LcG78zjpRFMyPwMbOltZYz
+4L+s0rjijNCtTazUAo9s2qaprFhkK+yvuK9Mqb8HjDFeWqygAjKsPPrsLLOZDcz
EHqPMsaWcTFj/4SziPWZMw19Z7MzVq8xi1X4M81aSjEDFDQzIhWfsxxyxbIyM94z
voGPMzM8ubHtWYyxg/PCsy5MlDONN1Y0RIuPNLh3trErZ50y3WHrMt0eXbNdivgz
1kcQM6+erDJD0wgz2kedszbfTTMAt9mxlkQkM5FgBTQWxB6y1RoWs+YPBLLy6Dqy
7lmkMowBGzPAZhCzsNnCs22+rLKDGwW0Z5sus61w2jJp9w2yuQa/Mn8QBTNiJMqx
HRXoMsPo/zNTXlgzOucHNLYVUDKwSAwzELvoMn1bATLajRE0ldYFNArINTTN5YIw
I2S7M59YKjOYzggzx98JM/WrpjOA2Guzt3s8M25Np7P2dYOzDvvqsuAEkrNivUsz
FI4DtGZXgbMem5yzceGAtC1DVjM4t0O0oucfM23sarPCs0AznplBtLOw9DOdPsCz
2HQWNOIGorOpp7MzDkrGMk7wMDNyKUaziGqkMwMj17O+kA80FrVBs2a7pTNVyjMz
mKHVsSVxhrNq8NMzzWV0s73oVjLbyHQz+CULs6ajhjPT7M6yIhiWswUh2bPGsliz
693Ds/JIIzPmRXaw7vGTM/BHeTOoFJSzSf9AM/vqFjMNClczRiOMMlicJzNSCoWy
DsEuszNAXDK9ceWzLSKCMz1y1rOElQA0oGX8MmNaTzSA1IEzXt2TNK9eDLNHKQ80
kIHxs2ZFrbPM5ga0w0FXspVyv7OmA4YzOkHtMpjO7DPgJ3czfbxgsmM/e7Lw3uQy
eyevM7AmDTR2jx0ziaQ7sop9hDKVT3yzr/AaM2CKhbICliQ0AyR8M39jFjPdKtUz
egrDMxobTTPW+BQzW/77sqrhhjIYLwgzcaExM9aLcDL+ZbUy03HRstKzdzOmlBay
I9sYMmqJ7TJZ66WyeAmms2rGKrOdLvKz7jwisxIfkLPgaAIykIAFMguPFDSjzQIy
NnP/M8hEHzM6UEgzeOS0M7vJTjPjPFEy+DmSsoBupTFOwYyzPfmDs44QZLNbVCWz
Ih/jMgZhRjPt7IIzBLQnM5W70DPB2UGyZEy0Mxw1K7MaXAc0axdFs/A0zjP6/S6z
sRAmMyPS4zOkK4+yAfguM6LBOjNmtH4zbn+Xs6jVSrN3XR60fXEZMrzioLOgcEkz
pmo+Mh5MJDNlfFizJm2gMoCF/zLlG4Qz8yULM4rpX7NdlvIzAvkBtPvLG7OuEgaz
uXCmMmjsMzPuzsayMFYYtPDm4rManj20uxw3tCOc5bON/+azs0ngsrDuhTIA8iMx
Js/lM/KaxTJg4twz1nsTs+hMyzILcRaz5vWPs6sKvbLOkjO0bcf5sY7+HbRy+JWz
3Vlos+14jrHnWTOzg/tZM3Zq9zKd104zhdsINErForPFdWezvgrnMuuZq7OTj2kz
SxWZs3u0ebIGtL2zu8AQtCnJqbN7Pya0jt6vMs5KbrOyKqwznVcfs8JnrTPurAgz
uzAjNPBQwTO6wAU0gdjAM3CAmDMye8eyJpoIsk2pa7PKzzKzSvBXMaz1nTNMaxcz
TpoHNHUf9zNmuA+yhk9xM+bf47P6ZpmykM/5srut2LJDRMwzIvQms8JgBjQrcAuz
DXnOM+NYmjJavwA0+F5yM9a6kjNdel6yrurGM5gYdbNWZu8yQsqFMY5bNrI0GAsz
yW0oswG5ijMj+0+zqJ+IMvjE6zMCyIQycPyWM3yPGjLofwezUsqvs8ZAa7Noglez
JqZns70qdDRKQ52z1x09NFJyMTOrWZwyMzxdMzGEMTRdpNyy2hI+M+DGcDLdKg6z
IsY9M15IxbIeSSgzisIHtHf3xrMAdDW0K/6Ds9YZS7T9ZgkzQ8letJbudzMNqj2x
ehgMMzObZDMN6AMzKuHtMm2MOjJVci2zayYasubVurI7F1OzdoiUsW3aQjOixYQz
JgDLM12hvzEN1DGzbXuRM8oSLzEN9BGzLhqEM4YOa7PLqiQznuVms16mDDOrIzSz
Ju+NMiheoTMWLMQy0jmmMqHPwzIWzLiy4tkSMyP1IjOWibgxMtjSMCMoRjM2q+Cy
cHCBMyBsbTJ9DQ0ygpmgshU51bGzj9kyKnhIM2b9HTG+Xwsy+0BHs01IJrLNAHuz
gFqOsY4bWjFw6BY0ZjIftCAvYzPMoLmzoDbvMfF6r7JB9xA0gM2zs6bfjjMGJsiz
MBjgMo4OuLPTIp+xGHIBs4PTpTLbEMAzK8tlsvgqgjMlopUxZoLpMb5+AjQ7DFGz
e9fcM2KtlLMQSgWxWOVns5Zc0zKwLVizOvivszaZVLLLR6qzCVyjs6Y8KbMYNAE0
H6CfMm/LEDRDP/IyWryjsm0gaTM/rMsyQ4Y+MsuCTTP06jizNgRYs6K+NTQTO1Iz
DuZvM/v3DDNlOQoyZWaWsxpa8rKHVjKzeGnGMmZNqjLq6Oiys1Ews/vuJbNIaaQz
UGLeMhrnXTKq0bky5hmcs81KZTN64CS0oMbQsbpagLMA+CiwujQ7M/DxkTKzqlkw
gzKnMx3R2rMGUt8zMzkDsxWOvjNjYjszRljrsXBNzTJxdg+z+zWWs5wznTOFl6Sz
GnqFM9MquLO8/RozNjlKsgPDorMm9ScxlljLMm6fGrMj200zHjZls81jZ7FA+Hsy
YOp9smGkqbIfhJ6zyvp2M9azAbOL7A8zTuWoMwHtijLeLRszAys8svjnSLMuRkyz
68kbsyWdP7MsnJUyO9WgMuOZNrMKlakyhQrOs4iInTI2o+gxAL1UMKP6NbKCdqYz
D/o8M4OMyjPeKbcxIlLZM1LTs7MTaUaxGjd0stiGRrNi5wE0Hj2SM2Ja4zM2YUIz
qFoTMw0tpDJ1MFQycMWFMx1zHTNKa2UyE9uJsR2hxrKG0IGyLTNHsp36fTPwg8Cz
IGOOsi2AwrEwnQWy1haist/jtbO8gaQykT44syVjvbKj1hmzEGrOMs4sD7OQ7kyz
XnJ+M5OForKCfEuzfleyMWdzmrP4T9AypQuPMvC8cTPEmAQyWOh1Mzaa9jBajlEz
MpIMs/U9l7OGDOQyPGuEs/eamzNlceGxlVBas5r45C/AoWyyen5Ssx6wyTOpcpYz
w4CSsaMeyjMTNnmzs76gMh3cw7MLIpIyzbNaM+P6YDKdeaAzDdZYsTZgCjPc+0Yz
nUAxM3IjNTOo5NGyxP49s79cQ7PGP9cyzY/YMkDv0TPBaAO0ewEGNC6TzLMWSHUy
ABJZs4T8BzPX9MGz1mbLM5BmRTKAhyiyEyJ9sfSgvrMH07iyZc8wM11il7GaX/Gy
Tie4s3pOXLN9FbKyaHvuMs4USzOmqtwvSUiVslVAZzJmKUUxJvywM00BATOWgXQz
giipMuMpXzLanXazdbTYspjU2LF5/gAzppR0MzlIpjMDCq0zW4dPM6qLCLOzbx8y
G71fM2pjLTLbpmcywM52s+3V2LL1MlizwKG9McPw5jKAP+gyAAAdM12gJrMQgocz
CgxSsyVsgDLShRez9tlSs7ZahLONH2Sz3VcHMQAneTCjHUiwnZwZM1WtuLItvmWz
bniqsus+hrPBT48yPhFQs411CbPXVEOyTSiqMj1z7bMK4EkyMdaosq6kjrL29ZQx
4P4VsvrN4jHzx0WzM7ycMSiSmTKjB4oz91+EM+WH4TJtm+MzpWs9M4s2AzRD+roz
fSBLsiZWLDM2R4Wy4cxLM6ObdzK2v0SxJczeMm72/LJLFvKxmhdTM8q+orJyrSsy
apGEM7DrBzMLKPQzKFkfspUrubL0GqCyaq+VstYbqDJJRgozUxRwshu4DzJJDsaz
ip/qsisUtrOCe0+z8O/lsgLHvLO4JVGzMHxfMWYWrrP7r6IzeOaSs35AGDRNhpox
v3kRNLPEs7DNkU0xOlR0s4kfqLPO09gy5W8Os4BIkDHQGNcz5nOHsUqoDzP1rCYz
MFgrs7CgKTN6dKsxGskqMgNniLGxsa0xK/J6siYQ/LAr/BczqFeQMZXDGzLTAE8z
5tioM2azBDD6XX8zWmkbMqWCqDKPigezavEYsg0jIrIWQ9ay0tWeM2+nIrHahe8y
5tpNMo2Nf7IlS1qzy4qbMR18fLMSwakybfzZssEHlrJduBOyBhepspq+9bAm1pcz
W4baMgslbDOmnnSzDTrTMQK9l7Pw2NOzIol1s98uCrSA+NsymFYWs1NkuDJ7/y6y
EwdEssA2pjIA+BSwUNKGMyZGTLKTKzwyg8OKsoYd6rHYKe2yxuZ6M8kHJzPGC8sy
YEhaMuPmvDIRaZWz7WkyM01gLbPmjzuwbsJbM67xyLKm2B6xNpiOsVoxNrMaMhSz
7fFdswqDALN1FkWy+HE8s5M0BrJWkI6zy3sMMkauarN6WX2xRCaAMw6XAzNNvowz
BbkTM/4kQjNgBokwwArlrwvA9TIJWkOyQezEsY8UxrHNLKQsokoBNDvNarKIGpIz
VfwCswZFQTOzeKsx7j5bsRrjaTI8GwUz2QAtM98zKrONOuIz+pAKshpIjjJWU/Gy
LVmnsAg4+LJ0B0qzndCNsA69s7N+aImyTWxeMx6AFDNKCPIy3gDcM/YOjDMivhEy
+6pXsvuaaLPG//0yQnQps2FJLzOSqnMzDpzCMyhoADNZM50zNpqZsg5PTLJgztaz
DnwEM2ZkGrJ6pz6zKn2GM3YmSDJN6Q4ztX1oMnXVhTO6PU2z+opjM1podLGWCcoy
daECM6vOAzND0ciycnK/Mz2UuzK1JkYzGgLTstJJB7OmDUQyltVvsQqymbIW40Uz
5+6dsu7SsrLqoTyyAzEcMnCqKLLEvooznh4ssuak9TAAR7AvM1d0sc3kKDAj4C+y
0zy0skRqIrKv+sOyY0mTMRVxALLiAY6yA3SFscPJTLJA0nEzhmHxst5RbDJKhj8y
ZdSFM2jPCjI4uUez8NDgsiuHKbOk5TAyhnbqsv+UyjLxepGz/diiMw1qWbKYi9Qy
KzhYM4k/RLLZUyQzdn0xskqmeTMrefSy0VmXM99Zj7OfFiYz50C3sy4EO7Pt5naz
ZinzLvKdmrIwmQAyZmchsbIhMjMUgh4y4DuYMdpyKLPDR3Qy42MVs8tB27In/Y8y
llFdszZSdzMA/QezAldBM7MJkLIzvAkytpEas4JltDMJ7YOyzkSEM/6YazFsc4oy
CwxRMm9AnTLNgNEw5oFgMwI/VDKa3kyxVQULMxtK3rJOqkQz8fGesuebNzKNN5oy
WjkpsXk1s7GUNwgxesTcsig197KDKKUxCjqPswqNhjK2SQizNp0WM02DKbKzCFwz
qrgks8BvmDIjfLGzt0qDM1ViGrPbG+ozg+ffMoVVfTMzW3YyafAJsoVCNDMCXSSz
JG01MqZErbMWiXYxnmrLs/9YIjOjJ1CzPVNWMib41bIN20mzYsMTs72Xp7OrCxQz
PS4NsdZppDNIkLCxxXuvsg0MArEmZosyeoxJsx278DKbd3uzfEcVs0ZdLDO6UiGz
CrzkM9Q6pDKlWMExsLvWMgYbnDO8ZQC0avvhst6PATMGM4CyaIc1M42uWDFahR6y
7EU3MkZxsbBT98gyVg1Us+JoOrOQJhuxepX1McgOXTLWavky3kCTMlVSeLLApxCz
9l8js5IN3rJif1KzmgHeMfv74jKVt0my5t0Fsw6anzLe9O6ySPpHMwacCzPwTeSy
Gh7sMgAbfDGNLq6yaBQLM0C1KzHm9dCxToAdMg5iTjN21xKzHZlSM3YE4bI2PyAy
1ACXsrOqbbK20NgyRBvHsSHQkjM9h0IyMu0lM+hVkjIQPo4y3oznsiH1E7N6R4mx
IAIIsw5xZzMj8JqytkvsMspY97JfhQ0zHYF9s9BWUzPRFy2zihAls/7oibLefm6z
mxfjsip8CrOGeIkzY7x2sv6DSzOCDJQzHeU2NwAAAADnSoI4yyDfucY0LriCW0O5
ej2mtodgKrntD2C2zCdBuT1Bkrha2Su5ssSAuEaUKbkg1A23DUFruY05fTetLHe5
PXQcOPB8PLmubxW2SL2FuJqk4TWX1wK4rrFRNy6f1rYWpNy17hYvt7N/QzaP97C3
DiMoN1AP8LbM2Yc40tUyuF4DLzheBuG3Mt8HOXKSkzdf6jU5Pt+aN1K8mTmz/4g1
1fOEOnCRIDh7lOo6dvvBOAbtgjuFdae4xkxjPB7HP7o+H4I8erENupJgRTzLNCy6
HqcpPEohDrpe0/07LTmhuTtIfDviXiG5aBhDO4GjFbmffoA6mnR3tjrq1zrbzsU4
AmjDOlEKDTiIjlA6PsKuN3r1CDoyBda4W8woOkpEUbneoLA50eqPt4aEYzprqI24
JfIEOm8RQ7iq5Vo5+hBFOO1o0jmufuo2ihagOVotC7iIai85emJFuGHEFzjTJwG4
VPirON2dz7dwpUc5vekIuE5rDjnmydK3sEEVOaroTTi7m0A4uo/cN60dDTktsNE2
XZ8HOeBAAri91cY4mjznt8MeADnW6EW4Zc1LOGbQHDgWs+w4e+BzN/bRZjgDxFM3
cn9WOYaE7DcmuEc5boyUOB/9kDj+a4E4s/iNOB6jZDfLsIc4GmT+NvAPDDgDSlM2
2MyMOEdFjDdurkk5I/riuBN5YzmS0cu4gGaEOJJ2nLj6z2Q4+qaEt7ksijiQolG3
gZmCOJ/drza1Z/84fQEOOECJAjlKdRm4fjltODUnUrhS7BA4uKEMuPRcsziV2I63
IiGiOOAaCrY6v/A4PV6VNdebtTgQTZo2NXqPOHbEbzc6jFI4ya+TtvoSLTjS2MQ3
DmU4ObNz7DfSk5U58+lTuAE9yjmj+Ky4YqsbOfdlyretqrE5F2UZOGFlNDrgYrw5
Fvb8OZKuGzrq31Q5r+QHOLuqJDnwn9W3YGG3OLgrdjelyIc4IEufN5Z/wzj/WgW4
/hKQOPXYYLc/kBY5IOFHOO3tVDnlJwO4np1aOZar0bim+Kk4W8XPuNaL6jj13o84
SzZrN8bDUTgojJa3EsYpNtAFETnI6pi3PRb4OA23DLfkAhM53aACuEmuzDhSUP+3
Ee4eOTbwAjbLt7g4gG97tfYpijhyDQo3c73POBPThrbjYcI4JSkkuMOkfTc0Axe3
WsEIOPJigjby9uA4ykZit6bJMjlotqC3wkONOI5s1bdo/Eg407mUtGvKVTjJ4To2
yWbDOICqjbU78jA5wXsqtwOCMTnTUSs3YrAbOO0Q8Da2MXo4hTRItm7rfTgATaQ0
jsy8OG6XrbdLP/E42tV6t/B2cjjQ0e41LRNWOCakEzcuv6Y4CvftNqajgTil4Y+3
Pd7BONYAzrc+j4Y4qhB0t1pi6TcYiIO2ap1COIbvObde3O84LnRINnZGPTknc683
/HYYOaTSCLe9OtA4vsO/t7iExjhDSWm23lnmOAVB8bejckI5LjDctkpeaDgI0zk2
YhgSOM2hI7co21g4nGqstg1HVzja2MO1CqSpOOZaIbekU5A4elR8toI1hjfOCs80
+2uNN7Z0hrXW8vM3NoKDNsoEUDgWNCM3InmnOChSlTcUT8c4BoE/N9rIizgKYzE3
EIjjOKJnHjiOItU4L2UFOD5Q/ziGO2I3ghqaOKCHbbfE8rg4o+fhtvhZJTkap+i2
Y2zSOIBGQjb1Si841ppnN9v/eDiGwhw27k9JOFetyTaa9nc3UE44NjXCXjjiQw43
lgWaOKgzJzfg4tI3trY1NxPfOji2U403zJoOOE5CgLafkJM4LrMtt+OUiDh2CHq2
TpXrNy3kWLfs/xM43s5vtya0FDi9ak+3cyxOODPvTrZYojM4Sh5dNwJvNzj9YzU2
1CYdOPT/qDZqrNY4PuuIN3yYsTh2dac3Iwx5OML+BzemLxA4KoMYN3lmHjharYw2
RauQOIDRJTckY0s4Zn9rtIvFhDday0G21iS0N9tmMbe19sU3+kAltk70ojZgnt01
vlbGNxqACja23Oo3YkITN4hc1Ddp3pw2cuLWN+s3JDXqCH83YfcOtrjCFzh6WCA3
WxsSOEBfeTfa4BE43RWitQoEFDi3Eru26vbnN2aHsDZdBe83xsQJN0Uz3DdQRNE1
zkdVOGK5ELYGd3w4XgUPt1sGzzaO1aa1tuHbNr3UgDbquqM3s+owtS6UTTdS1I01
UMasNzJXRbYdvRc4IF4+t9PtPjhQiGi1CiyzN4RBETeW+us3toi1NUV5gjfI1581
gRecN93FVDYdjA846hLQNka43DdAla42jzmkN2seaDcQiKI3YPYBN9upHTgKf+s1
4z5UN2ZI5LSu2ys4ndvPNgDIITiaBDW3DDuqN5A/27YFqt83wAMZNTboyzeNrpM1
kpLtN2DeUbYonJ03Y29qtrCt4Teg+Fu0IvLRN8ddlDaD9n03swM7NlLD9zYvTZQ0
UjYeN4VWQDbQJHo36z+vNmIbsDdXoB43Cjk9NxURRTZbXHA3Zq5OsvKWqDeObuk2
EAqZN8AYiTa2F643G+twtpyJzDdq+bi2DhcLN53ZhDYxFg83ZXMtNjADWDfCJoE2
mmLQN0B9z7VFqzA4YAcYt7h+4jeOc9814ztiN/LeRjYsd7U2XuguNUZlUDeddeA2
afKWN3Y3SDeBC0c3drBDNk55fjeJOoy1Rgj1NwdwNTZ3e7Q3eh2Itj0OuDc15lK1
wP7DN72yzjYtfaE3Wg38NoaNYTdYuAI3lRo/N1psZjaVQdE3sIirNn+yBjjOTVo3
nw+iNwUr8DYLBYE3cgHNNagCNTd404Y2hehTNwgShDako5Y2nX19Nsr14zbrENA1
afURN1LoDzbNf042U/wLN4DwADUWH0k2fXLVNmAtAzZb6EU3KPwHNkv2kzesJhs2
W9yCN8hU9ja7npk2OnKDNq+YHTdToGs2UGqYNtCo8zaYDZs2KrRsNdVcMjczmRM0
3n2TNoBzRjb4QxQ1TQUEM4bnPTTbnJa122c8N5urnzXCPaY3ZRyyNh5EVTdNHBM2
dVG+N+5gGzdYGLk3IL/nNQiOBzdftS+2PlKNNg6KArZyCZo2tuU+symDsjbmM661
jQg0N3AmebaJCJw3tlAjtt5utje9myy06hpIN8o7BrbteOk2DYprNO0xdzbSa560
DYD5NvvyozZjQkU3UgOzNpRnjjczxBE3ap0xNxMW3jburQg3jpyfNQ4fhDemLFW1
U2NBN5oyWbYHlwU3TP2gterAGDZ+tFI2yV+NNgbjXDZudd41reauNCULuDVwYZa1
4esdN02unDNCHVI3BXseNrvllja/4D22Pl0WN8L43LWNEvA2bQjzM733SzYC21o2
8lFXNt9HQDb0Gww2MIgfNcMkgjZ65ekzrXn5NmrcYzbmJ6I29kMCNogYvTaeUJ82
HlJPN9bdHDdIUWE3MOIBN9bIDjcgyRw2CJceNy4VbjZt8iU3u1A7NhNCWjcrWS82
rgWgN83ztzYGKW82UAuaNb3vvDXx8ra11GyiNVqVSrWfoAQ3LhSVtdzyhzdCP0E1
lxCkN/sbwDUseyw3yiziterZ8zXWB6K1Uvd9Ni40wDU7JFo16M0rtRf6xzWjZwY2
EBS/Nsg4Zjbj4U030Fq4NQb6mTZk6CA2E3YVN8yGTDY6Bu02LpkhNlZ9tDXe1jo2
grKCtaLBGjbuSDQ1ZOonNrZSODe19Hg2vjgaN4260TZFNQU30yb7NCEqoLR9ZyK1
U+6MNnafV7bmaLQ3sGGvtmOmhDcEOcE2U4C0Nu+xwzbrCsc2hZDmNqpmnjbmYJA2
KEzeNctKUzZaUCA2hguYNhh7/zYlAsY26ZsmNu51OTZ95w+1e1BNNkW2ebVrmII2
VoDONcnAubRdIYs2YUoJthoFzDZQFgO2u6PiNnv1OTYYWpQ2IDgtNn7mgjaluEE1
kUGCNs2kzDVFtYo2sMqutJJ/GjavIo+1omQHNru5sDWl0vo1HecrNoa1YzZmko20
wjKXNnsgKjVrUJI22bKktT3ctDYIYHC2iljmNhc5K7ZYl8U2Y1RbtMZwSTZ+U3w1
U4zcNaDS2TNLNzA2E6hdtYXfjTXpcwS2AyNWtLMKzTXK9YM1AtfsNbx1mTW2Lno1
E+iPM2ZAljVd5PU1fdzwNc642zWMjqA20A1NNkWhaTamJp416oc/Nq1NBjV2yxg1
k0FhsjgOFLWyyIC1sS4ANk30qjWCLzo1oAxpNof5IDR2HSE2XXdVNsqL2jWgCA80
n5UDNwWQ/TWQ3vs2W+m6NeZ9EDb6RP+0sAWltOEXHzZyu+I18BYyNq6S7TWNpboy
1up7NagArTWwVaY0tu0ENCi12zUQ3jW1oJKjNMOLWrRVD0s2QMXVNb2EuTbWXBo2
3uhaNrJVRjbFqvA1dcopNb4/CzZKlKC1bjs7Noai2zSuF3c1PVnnNeMBKDYvAUI2
qM3sNmVegTaulWE269CcNsAW8zVKIYk2NLCHNRqVnDSCV0A2pVUhNpiKHDatRl82
rd78NfaEbDZ7djw2TVuXNvUPdzbGqBE2a4kJNqC1rDSgH082EhpqNaPfTTY3t4M1
/j5hNrWeAbVi7oY2HdwWtcTGtjYWZWw1UpqPNsPS9DUQTsQ17RLCM6Y6Lja6wv+1
jnkoNuiotDSSpUQ17ghBNmSnHzU9LwI2cEnPNXrVqTbV/FY01rLgNWixfzXy1Im1
Gl7INhq/LTMgJXw1y6TNtCigxzVtZvazerEwNu2x/bT+f781fRoENahMrTUNjP41
Yx30NbaVrDUuDUo2JTJsNVynQDYol342u7fwNTNRHDZBXTo15iYINeNDfDX4rQA2
swiVNiOiAjYlkcM2+uQXNrOXezZ+Gtw1nffJNTWbcTVaq7M10jgRNWWzRTWfDwm0
5xmeNQCoVDWl/aw1rQKBMxoC1TXIGKg1XWCfNaKcITVdKu01sLBqNRMTyjUbSa81
NxYrNjB0TTY3pIo2YJ6iNaoGszUA80Y1N6ODNXDIBjUK7vY14hwstVHSBjbA2kw1
gBUTNo0P5rTzoQE2tv88NNXhY7SWMyM1uoSbNTkFvjSqTTY2kmxKNgdpBDZCugw2
RLkGNpDDMTZYw/Y14EUQNk7YBzZQ46A10mBONpNebTX6Ixs2kwC3s8NZbDVnl7q0
MtAxNRZWojUUWBM1Gt1VNSFXmzWQ+n81fqKNNSVWBTWSRZE1VfNhtQPAKjXZaY20
MiJFNZOsCTQOhAw17Aggs3PpQLOz/YEy27FktYBRzDOgW3WzIiIutMD4PzQxZ4E0
smoftIuSYjVs9KezJ5soNXN+MbQ23FIzJ1YJta6wODXI9Ig1phJss4A/cDWxbgy1
M25cNQa/hTXdgEozNcacNbIGArRL2uY0g+zTNM8JmTQWgdU1brawNYLogTQLt9Y1
M13RNVNG+jWmxeI1EG0MNn2o4zU/55c13hjtNLF3ITTwlvk1utmqNd7QlDRS0zk1
MP0dM1KSLzWwKKqz+19ENXcYgbUeBa01cnulNEbaNjWjJfE0ntm0NTjTvrWm8q41
l1RHtYBqr7HmRs0y+60YtZWQETZIfFK1q9nwNdlQFzU0sqw1BxKTtLOK2DWDWOu0
GB3lNWwAmjVS0T41wkSqNDbArjRa2LS033ewtNPSlDMjBri0z6iFNSax/TXep9w0
d8WBNgJ1PbUGWZ02dpbhNbZpSzatwjA2/VYoNQo/WDX62fkzHSGYNGYZAjTcqQu1
8MdkNOh3A7VW9ws15rwTNpLs9TXAh7w146e6NQWdQjW5HAE2HVKVNcbzUTbDNzg1
2byNNff7mrMqpT80crbbM1vvWDVmf7A1C72mNeIcvjX1R/o0MN2rNR+dBTRyJi41
41cDNc100rGAvVg1INESNXO/uDXwY900ewPoNa6xOjR91p41taw/NPa2vDVg230z
xtyUNRuiqTR4trA1aksmtW3/zzUar4a1ZkeUNRCR0rPFVOm09sepNN4k1rOuAM40
nUE9NDBNfDXwpzA0bsQkNJo9cbSjKY00jQGIs23+EDSmUw613TXqsk2Vw7QCvpaz
lURutcWjO7Td4WO1QjWEtG5ZLTR+D32z1OOANXrbFDXAcA42kgC/NU4csTVGx4k1
aA+yNaIVyDTbqmo1QFG5s4JdjjWWZCE1TqjCNQdbpDXjNmaz4sWINUfuRbSjn640
05UWNauCZTV4Xfw13qONNcU0Iza9vW60IicGNaqBzjSaQxIxLWE5s1dikzPIJrC0
NstgNW4mE7Wyz6k1QnSbtBCyCTZdny41KyLeNTuPwjUHoZs1AORzs31wnLQI7za1
WobtNJ6tzjS/3Ag2ion6NSP3hjVXtJs1Pmhos7qeoTTotW00sPqTNcJPfzULidY0
t6QfNPurRjXHR4m0r0uFNZu/0zSz0xe1ln7es2NYa7PIOSQ0k7P6M8qdZTUQ1P01
y9XyNKLA2bR4JNizWgzBs5aPETWIBC41ZipLNSgV5zRGzMGyUMRas9ZWCjSGTX60
bhqcNcv2TzT6/3M1gEdbNaWdH7SM8zc0mnaaNR008bT+vAg0vkJYtPI5I7X4qYSz
gl2zNGsu/jQ0vJo1uiVgM/UPJzSqr7c1QHz3si6GijVVM1I13hYktL3CYzVDTk81
cNJPNRNYlDXQXFY1tKAdtfYdODW27Vs17u4KtCAPEjUY4jS1BssaNRCQ47INSfoz
QtkotI4vtTSU+yg1OySaNT3QILNkrMI0aqhnM6sSADWG+1s0Y8vgM1F2BzXo3E41
mUuwsxBFsTU8Ro+1mIiwNf20FrVa/7w1WnfVNMK3lzUbRW8100nfNJIo2rO7Y1A1
h0eZM6pzbDXoAT40tZBSNddXPbV9zGw1IwmHtE9DATWMlZmz01AGtPLSA7Xy5nw0
Ju9ztFxEhrSyCvo0b0AFtL57izVWG0Q0NDCENE5vlrTQS5ezv1UfNS1M+zPGppU1
JgeWNGherDUCIDQ02hlPNQbj6zNUdaGzALaVMQUvIzW0T5c0os56NarOcTXinfo0
Myx8NKHtHjQghk20m65eNGaKFjF+7dc0OR8QNKsyGDUXtamzk3mSNLs1RDX1hZK0
/RseNXMyfLW/OpA0Fq/2tJgJoDSNKaQ0Do68NNs+izSGSFQ0xXGbNFg4CzXZBQG0
sq9VNCtcljTuKOw0HPwNtEWQrDTG/eO0fTvns8rcDbUVwfuzTqXFtDVp7rMUzxy0
Pl6ANQrcV7SW9XE1ftPZNAp9qDRc7x814uAdNP5VtzPWQek0VzwDtdbYpbPojwG0
TQDjtGqLyDSz8Ri04hIlNS10KjW4d5o0Mz1DskaEEzUaQFC0an4kNfN7mrQzStyz
0LZhtAq0j7Se2RUziMiIM66sqTQdTfu00J/mNIudmbSN1TSyRQwkNSiUGLSTYMM1
psmwNPBo+zQy3lc1dS+HtHawYzUp6y012ijUNNg6IzOb8Fc0ADc8tFc0jTSIg9a0
TAsZtDhyALXuZWk0I0fnsv7zEzUQjXo03oj3NLaTL7Nja2o0s/yCtM3pVjRqy1k1
nZPjMwUqmDVsdYEzIl8UNUJEpDPyekk0JgokNAia3zQxRUq0pTyINEIpoDTCugYy
hrMEM00T3zN7GVY0I6edNGB75DR1F/AzjjShMxu7QbSyJeI0fcDvMyPzcjUYptez
YK6jNCqSBDWXSjy1wodkNUNakrQKv8M0E5dmtKrAnrQNqUE12zSiMsYQaTWL3QE1
uvzeNKqE9zRCXFo05fnvNEYotbQGL1g15hUttNW05jRu73g0ChDvM23tnDSGmmg0
yGiRMypu7zOT07W0IOqVsz6PXrRwVFm1wFWGswD4ALOwioGyjSG7tLWTojSC0JS0
SiOuNMYkZTX+e8azuDD6NB2Z5bPq68g09gxStMPnvTJ2cSE0pkVRNSadFTXyWRc1
DtFvNSjbDLSAo840rk19NMR7wbOVAnc1YHxxsxBATjUAXyqz3nFCNJYcN7OgTXu0
vsJqNDi8krQF91w1zcXlM2r4QTU1tPc0iqcMNcKXoDSn2Rs0pa2gNM2irzQQZmiz
6m9UtAbnYLNzJAUyquujs/tSvzP4KjY1LX/WM/JOYDUieRY0c0GINZNxp7P7goY0
LQsjtPPPVDOF1yk0w3PoszI8OzRi6JK0vR71NP6As7QukYU0Or06tPZkBjXSzps0
g0sUtPpOvjMSeqy0g8ltNNN0zrN631azmgGktGpG6TTLnxkz/XkCNRpYvzOgb0Uz
gF03sfPgZbQNPQA1+GEXNZq2sTLmP1OzmlZSs2qr+LRa7Giyb4Q9tCa1SjR0JC40
+o+hNFqWUjXW8Ii0qaQpNZhxXrWR98o0Q7PbtM1Pgq+uK/UzHu8pNc2JTDN6WBk1
XhbVNKaV8TSxBa8zMNvFNHr7xLNx0he0atVCNOQIJrONdGU00q6RswMqYzQn+S40
eG/YtFAIHDRq5/OzPjMCNAQEIrSL6KY0QEvktAot/TSOciW0cKDvNOA2AzXipYU0
jNlANejAxzTY7hU1GlJFMwOn/jMWweY0MuKdNJL5/zRajCa0FgmIMzI6J7QJZA20
m9UAs1CrLLRQKeI0azoBNe6MsjOTxt8zEiemM4boADX3hhQ0yB7NNNZ1g7P7bs00
xpeNs5lKBDXrSdUzE3X2NC0S3DSHOocze9zlNAKYLrSYFHOyelVDNMt3/TTwzBgz
XnSoNNPaTbRA/hiyOKtXs1+NN7QlUzizBd07tDJwALQqK1mzLpeWMzAP+DTtVQs1
WlOqNO6Q1zSNGwY09jgKtOaqcbITn220+7s/NP03LDOzyiU1/VOPNBqKrTS6cqc0
iAU6MzPim7LO5aCyYu0MtIVLPDOEOsWzoAgTMcBmC7R2IpOzbUYAtBUDOTMuUZ80
/3uttOFPHzVi0MO0vR5/NFjI5rS6QbY0w3p/tF6yEjUTJOSxI1MXM2BI0zPWB980
o9JBNMuaA7PW/SE1Exc0tNNSIDUdlDOzjnkDNZA3djSr7F80sLeXM9LFyTRevUu0
r4cGNI1vcTSW9R40+sokNRZaBDUNaz00S0kfNNh0AjOC5ek0sf+CtMLkHzTVNLyz
g6DUtHdvmDM1Cgq1Zy6JM8Ao1DFFXlQxNdkkNPP0orNhkA80tU4HtNURyrNT/asy
2OHWMtavQTTmlwgz1Me4NDN54TOmqk40qLzrs141ibTSM+izxvaXszq977PA3P2y
ufcstGIXpjQxlhg02nYINYfKmzSq7OEz6onENErV9jIjmegzDLWONNFNBzRWIZM0
mr1CNCpkzrLG/noz2/4UNIfZL7OrVKA0+BKXNFIwjLT2J6404izQtM56tzR+bbq0
0zSyNEqn+7QScBQ0KPyrM03c7LK8Pyg0Nj09tJNhLjSIfdyznpmANBMcFLTwcGo0
Sks8NCCXvDOa9NCzSXUos0qm3rM+u1w0G2ptNGQBsjTdOWgzlpvKs6CZdDSDEqqz
2a6is4ZQFLReAAC0Dr2BtB2HIDRCiK2ywO/SM6dlEDOyqRwzgxlls9K4yjT165kz
W07ENO28BrRzr5A0AEtNtHK6ITWFDgC0FdXaNLU+szTrmBI0iNmdNFoCRTS+Sae0
s6itsv2cpbMGWuCzPPEOtEbXcDMcKMmzwAvOseb3LTEcnZ20nS0uNO+lxLP7oyw0
vjTXNC5RQTSuG6c0/Tn3M0uglTPWXIQ0HFzHMzKeGTQAr3Ezc5NjtAk9OLSIK2Qz
cn+AtEpj0jNmUIu04zHzM6OoMLQ7VdMz1Scas+Zw8zGrVTazg0eZs+3RqDHGmyg1
UL75M2yegzXuvjC0s4arr9YDZDNGU3qzewhotK+4AzRY86Oz8sJ3M/4unjSdDwUz
VjoYNQEZlzNmsJ+xO2kiNBDGOzOfySE0aixws7YVeDNT+04zZEmANJ6zwDO3J8cz
kkJKNAv4w7P2u1g0AGq0s1ZqETTCsGczMCiONJoUtjLPY5I0ao69MyAXHDRcVgOz
qzLsM4YZ4DJapLY08kTwM8tPujMuFLYzriZAtHPfJzTlOE4z6DKeM8narDQgA220
klhKNL58lLPiucM0GmMssTf9AjRYI54ygHvkMbSFlTQgUXYzXQxlNGAzzjPAkGM0
zl5eM6jMejTAPW40QPxmNNU8lDTNUoEyQ7J4MzIKODOGrsSyBcbeszqBRjTyMv2z
4i6hNIolYDPgJ7E0AxBbs8Oa1DPCezA0rWFKtHry0LHmMk+zPT13tKYw/TNmRYm0
xUVvM+55X7TGdS6yFCc1s+6jhrNuo8IzzRossYfotTTGdB40hlOPNN04qjTbU7sz
qviTNC4cY7NrEPUzTcxRMdDsKTQuxyS0iB2HNO6HiLRANX+y5UZStI7OG7T77owz
8sL6s7pQ57J2Y6CzbjM4Mrq6SLT8y54ynAUPtO7h3TOHmw8z7lkTMnOd0jF9WjQz
yitrNAP0mTIYwJwz2KWpsysZYTRuk460cjKOM7QknrP6UWQ0OOG/sw5y+jP2928z
Rlh3NEpQpjQ+2pA0IhbHM7WEUbOGCpwyMFHEs9rnzLPKIBG0CiRqM37KQzPiY5Q0
TrIyNEsNaDQS9ks06n7bM/Ze3DN679Mzrnmqsko49LIWcGAyg/dhtE9NxTQ9beOz
awhrNPBPYTP8A44zcyZCss3laDG+4zE0Ij9JNLq+1TLuPZE0Is1HNDoLdzNTwTW0
cgcTtALrwDOluSwzyUYbNK74izR7w64zAXulNDqiRzSDtn804InzsyYERDRREBay
QH2UswXpbLOIYwI068B4NIsfCjR7dyU0rZO7MwZKHzQiDy00K5nSsmZKujH+XIe0
elYCNDTtEDPuJgI0mguLNI30vTA9gE2zOykmM2IhGrRDC8czyGq/sxI1lzMaA0E0
zYVjszbdCDTCMEa0czPaM6jexTFQUNiy3nW0s8yJJLQ/ARG02fCos2wiArTuIMgy
XW5os6jUcDRgzMczo+Z7NBIv+jJdAV40ihN0s0BusjAo5020+g+gsqaSULRR5RMz
o/D3MS2KQ7PF/9Qzpi2vsoBTOjQTCWQzQBUbsw2loTOSBEMzdgNNM4D/KzRFviy0
JAOgswpPlLSoe3qzbooetDIZTjMzz3E0DtTSsp68QTRfnzK08p8mNP24c7PyNN4z
VkyTM11worL0mcgyE2V2MwZNGrNOtwc0Bllzs563VzRgJR+ywzDANIq+prKD3z00
y+5EsrumQ7SanbgwkBZQtB19ADTe0AazNppAM9joFbQwS7uzNh8TsnupbTMOkIwy
uMhIs1A/ZLPuAdsyhtDhssF7ODTY66Eywj/CMxMJNrQimSO0w4YctJUwlbI2JaOz
gwuqMyZ7fbGdMwE0w1jnMy8WPzTDN84zKi+Vs0CL+zMB3i+zmm/ms1WGg7OXPrmz
ur45tAHLmrRGbR0zfp89tKS5grRoSS+0wLWAtHhtgLTSNUyzUKSVM7IwiTR2/oez
rNOLNAgBbLSSFLAz+vCKs5bJJrMhKJA0PV2rs75JGzV69KUyHJwzNJIMlDM6ljKz
8LmmM1aTJjSpn5kzo/0hNAri6TOckMOz24NRM4K/QbQuYRwzIxBdMkFhnzN2SLgx
zfl1M/B2I7OiE3Y0iLcDsutZ7zMyu7MzkWvIM5bv2rLbJOkzGorZM2LQATO5Lwg0
0tCis7WRTzTGouazcOBKM2bC47AO3wM0omJdNPoU8jS6sis0VwGJNB49P7M+tioz
o3Q+tONPurJj4l+zdnFRtPwsSTRbkz20eD0oNG4/kbPYfaszYNpSs4rzAjNDuVI0
GNVgM/hIezTLvY0zSrS8M7Z9UTSAENyzmXEKNO6oZLPFsdMzI8lTsnqAZDQFptKz
wi8HNL6v5rOKn7qytWI4MwC5szJNzSIxg4wfM5WXhjLXKK2z0M8KMzPSHbQDp/Yz
awSws+br8rFzyOyzDXt7smuUCzPh0JuzNRnus0jgEjSiuLAzaaooNDptNLQaK+sz
AMNntO0V4zQ2rYI0nhc1NDirsDSuuUQy6sKZM1Yj7TK2AjA0PuVHtCN6dzLSneSz
3cWvs3wClDPVInUyk9NMsxOSCzRzDOQxnUKns/bSOjOSKSezovuEM/PBZbBjLfsz
xudys5Kxw7KtprYzPu21s6Z98zPziayz63EeM8zvmrOWLuGz89EmMgP7zLONXPoz
Faezsyo37rOanRmxsEFnM/3AbjNw7KQy7THIscvPn7JomnqzfukGNPP6H7M4LsEz
gXpJtCssAzRykjGzXbJUNLSbgjMVSwQ0CIuQM8WjRDTwev0yw3wlNLoRBrKqr240
Dm2qM2weozNjHnWxltLEMW/WFDNq0AQ0thT0M/pzujNyEqIy8sOCNKcVljPCyksz
gS9GNPAYbDSriW00/awhNNJEwDMf4EG091a5MrqjvbNefAQ0NylCM1bxZrImAAk0
MSi3s2tdFzRuDBW0C85iM7cvrrN+tl6zplggM2mPnTM7RLczCQEjM77E4jJM/MMz
PnpttOalMTPI+z+0Bg7es0FgBDPQ7Jizs3b7Mb4AZrTgEhEzZWHws6pRQjIT9Xkz
MwnwM5XYG7Re6NgzQEBzslJxH7MbLqIzgKAgtIP4uzOsF7mz4yy0spPy/zPrIKGz
jOofNM2x0LKOLa+yW8xLM5ZPzbOGxLAzOwUdM2Z+ATSjLxIzB8yqM26k0bJ9Lscz
0yFoM24EETQr9AM0KiAONHqtvLO9GeCyRWNTs0IBjLP3CyE0FoK1s86WbDNj81+z
3x+wMnhtcTP9YQO0LhUvNJbG57Ma7SSy1pszs8AtDrLbXRGyqyGvMxqZU7OKbxAz
ZjG+M/MCGbQkgjgzAqYHtLJaQbMCcc8zPfCoM+w6OTJH1cUzhhp6MyvYazN3Tws0
aquVsoGeNjTyh46yC8afstjdwDMukfmzRiGANILUVrPi+cQzPlthMxKyAbSjuCoz
2vfes0EKybOhPhA08Pbis2TGDjJgTw8zsgY5s76+NTP9MpuzkAt2MwYxo7OuRvkz
Tue6skPQMzRgEsUy4il1M5qsALInVsIzansfM1PpFbLWKuAym1sps2OikDJSxF8z
O3UFs7bp6DJTFmKzY0O6M7B/UbEn2pkzpuNcM2Y86y/LLTY02lLZM+io2zPuyJmz
FuyYMyMQcDPWuTmziB8jNBJrcDNi2RczqpVwsrIn0bMcmQuz9mnGMjiFxLI17Xoz
KEBmslMJ17IaipGzXcu8s6XIPbSA+5uz4MGgtHapCLSYHN2zE8ptMlXCqLMSSZEy
m/1SsyOaMLO2Q6myC/lQsm7sDjMZwI6znUYQM5258bJtO5+xFFUGs3a2QjPKhBIz
1UYTtKLYDrQAagIyE9PesmMR5rLZQswxK/rgs48GKbPq71S0RfZvMyZ9+rGCUyqy
vA20M9uu4bPBqo6yq+esszu2QjNIUqazoOl4M1H3jLPm+iA08fATtH2wKTSakyO0
mds4M24RPrSj5KMyGnr/st3BB7MW2XizWpv7s0OHezPj7aaydiqiM7CIOjN+Slkz
JvkQNEXA7jPt6QozxvU1tP2cTjJ+gy+0Krs0MtbL8rOL4RizblfHs4qa/bIQyQSz
y1eTMijWnLLIvBCzvXgZs4ZfsLLSfPQzjkgpNNZcQDSik7QzplecsWtpErLSgSe0
MlUaM/fcKLSIPt0zIwglslCMOTMWCV2y5Rfpst1SqrNyHIazJcWRMYVz8TL0mAE0
WC0dOAAAAACl4PQ5DQBCNx2w2Tc+g6Q5ECvUOEKOk7m+pu85QocdOW6NRzmzKms5
f0CeuDobsretqoy4ANV+uFaLIDhN7U85JQvSOWyRETpCeXi3ulurOVLBSbhKxR85
SmVJuAo7YTi62us4bRfVuPN4GDemJCS4pfQ/N6Jjljhwjmg50osfOT1RXLhrCNA3
wkHguHyQATmWZO63tqIsOMKAbTdevOS4s0C3OM2S0rXQknK5k0bjuFxgqbomkby3
ap53u71pBzoxgIm7mo7cOePXJrvuBAK5Uj4uu2C9nrhQYOm6gjQHOvgrmLot+8I5
kpcuumSBMrgiKT65wkc1ONVayrlznhO54J0SuoXpSrnivcG5upBEuc2Ts7mF4Zu4
pRyYuWLeHbnCy464WjEcuW4YTLnmQ0A3zFmDONqN8jivCIg4UryguAEAnTiHOCW5
ykqJuICyZLmdJXY41hyJN3uNOjkyWsA42KQWOm7PlLlG2lM6TSIouuJApDortkq6
+rSfOkJ5zbrqhic5apKauQqncTqGuBI6ZWWBOlrx5DdaUOU43qAdOXqcRTqA6JA6
3ISaOqRbq7owW+M6qEcdux4ckzplxgK5ER6pug1i0jq15uy5dsr8ueOPkDnGXjs3
4wqxOIYFLba6IWK4koW6uAL8ireBpkq4UqJruR3N5TjrJyu6ZtFTOm77LrrqiiE6
mJWPOApYVDne6Jc44Cwetw3hHLfrtwu4/7c+t+qAu7fCY+M4dpqMOMiJUDgim0k5
oIzjOZ7Qn7jKExU5JjOkut8IvLm1xHK66qDuNxN/3Teyvm04B6snudIVprhKz3u5
Jo1BOEJmG7j2OMM4GptitpNpazmNLlS42v2SOcsCDLmwpaY5aPQxuRYwBDkOI2I5
rgiaueudCTpl8zK63XmWOaL5IrsFQY26djc1ulXX4bpTObI5nX6VtzBpsbkpCL45
fr0lukB14rgj0L03jSp4uWD76bgWfqQ3q94tub+AvbhKRQM5HerfuEhL7jgFBlc5
4KR7uaI9oTmThz05mtikOCLQWDm98P65m1NCOe3pZrkVxRo5/OVBOOhBwLhIe1E4
vu0WuILtIDjrt1W4yiiMOK7AFbh+y0w41XnQuLg8STglxs63ahlKN/AII7aGKTk2
4OFPtxhXcjgYt/g2a9rQODGnNDe7cnA3aRvIN2IyGjhott43qgHaOOsbt7fKIdo4
vEEiuPZzTbfK6Rq4AmMeuETaGrjIk4G3P1cLt2K9hzc2/le4tqdSOGAb3rcr50k4
MgkjN4s8HjhwHem2BVTZNqvx3LcUy563kgbVt5gLsbdcWAC4HbZutwPmfTYFSpk2
R6gtN5GfCreW6yO3jYz1tdrMCbhaC4U321iIuNCJlTbYSp24lRIUNj77z7clf9A3
7fomuO1k5rbm1E+41Ue6Nomrg7g4ubu3OweAuBLyNLfeeii4EAPtN3NSa7ezqEE4
ouXxtwURqjf44Aa3924pOFIuXbfTZgA4iDdat4PSbDcltyi1AODoNoOfqDepnwm3
UKmXt1NB1Dds8Ki32+DRN32p6jaCtDc2SxoUt0NoV7eIVTy3Mmd1t0dLnLfSfRO4
YMSpNwMyL7nDTv447t0ZuepyRDi1g+g3bRDkNl4uj7iiCQu519UhuchfVbirnnW3
EmcZt9A/+raQbAg3LqcBNl5KLbemRGs39n67twjszDdGWBe0Lq8iOKJufLXjHPY0
iyggt01IwbcWL/+3yMqnN8oD9Lf2bgo5gL/euKYVu7YjFXa4KmS8Nybl5Lcig0Q3
+tRotmpmfjcCF0a3DdLTNROiUTXC2Y620i85NzOIKTVFX2M3zqQoN0vfdbZ6g+22
g/t8t+4RZbcAmxW1zgaztrIhKLZAu0i2Sk0dt9Zp1TX9Lq23X3+VNrOnaLccZgO3
O61it+KbtrYWCWK2GJ7RtiJrEjcb0ki1jdzyNXI2OTZatxi15o/ztq7fmDb8fpg1
efmctUaSWLZKDwY2RW+2tprcozWN7Dm2msEGMmMmyLWTJ9w1s1H4syN9njU7jqk2
Sw+xM2D5bTZqOYW28gouti7FCLe7Pwu3BTHEtgqX+7ZECwq2xoOrtrOIbbZ4v7G2
sL6itbM4UDU+EvM2zcLcNQQXibW974s1VqJsN1I5cDcSUSs3OupTN1cblTbNyCCz
s/E6NJntBzZa/Nk0+z48tT5y1TW7mWO28MARt7KpEre2yuu2ypwDt1/fpLbQyeS1
prW5tQv94rXyngW3wOfWtY1CwLb9jkA2DCMSt1AX/rUwzhu3TmqctX3mO7eY/6+1
I+VZNMUWv7azg9q2LvQCN3XGgrf+ISo3JctQthaQFLWbCye35ijwNp9OMLdszjw3
a8wMNqYsajajkU02rSJttkPY57XwsZq29mjJtv4BmLZT1h224AeaNiPOjTaORAI1
TgqVNgIBYLZaBHM0y1MFN/s43baAhtQ1jUIqtQshz7X7lZ22C0McNEZkT7e9UK80
MW2htiWe1rWVRYq2YvBKNoaEUrbOr7Y2Rv7VM5+uDzc1yEQ2ty4zNyARljZd2O42
djuPtq3+HjaWigK2Hq9sNrg9FrezdRW0SrNMt2jmGLalZJO2VMy2NqA3ALe+OhY1
C08gtp0c3LU+/4O2qGm3NfGpwbbghc62AASVtk7FJbcSWwy2WpertgLBnrbAqxO0
kmvYtkrRp7ZbQ6m2bvDyNqLfa7ZQnRY3Xv7ztnufIDbqZhO3DdrvNUZiwLVzLwY0
9VuANRI+arUQ/N81NoRfNqIyRbZtM0A3XcUOt91hbjbjxeG2u80NtihiTralIGu1
m/lgtmKA5TVAVF41pliBM0KdirbLazS1KNLItpKbg7TyrAq2Lom4tnO8QLbtN5S1
9aSHNYA70LX9Clu0GgwNNm1v97a6NpE2QM4qt3D4hjUFtXu2Fja6NW3nIrYoch82
cxwJtbjUKjZQT3u2tqwwNbDxhDQzwqMyCtLINQYhpTVtiii2y0e2NmsNrLTj6ow1
fowntjjcdbaGEYK2MIUvtmflkLaid5U22aO7ttv6CTYnpp61IFeMNQhJrLVrJ1q2
wycMttIokzSoniS2MiwNNXMsgbaW5WSzfvrXto2eaTY6kGI085QkNshlCbeEmAI2
0/C1tkB0czb+ZAq2W85JNRN5xrTN6Ok1Z9oENmoJQDUWncM0SFUKtk6AZLb5Osy2
oP0ktSahDrb6RC+2WsyttXWS0LZSCRi2ugQbthhnCLear461sqCEtteljjRZGBo2
tacLNhj1QTXAveO1x8MwtrOEQTRA/OozdZC4Nf48GbY1R8S11seFtrMP3rTNOGC2
K9uVtNbzzLZ9k1Y1wsGVtphgWjUxU7+0DU0DNPNz3rOuMh01WoL0Nb1A0LWwwGw2
1ZpqtrJtGzYihbO2GFIIttriobaiYVe14JrKth6ZQLWePwu3mp5qtiN5iLZ7A7W2
flSjtBaRabWWpFO1Rrv9NTOzrbKra3u1sCLrtT0saLWFAgw2ZlVjNUNyh7SNy2Y2
K1eJNdMygjVmug8znW7tNNPrlbXX7Mc0NmbfteLHCTa63xQ0r/2qNXt5FrXxLTO1
MOZVtuoqkLTy0hk2UP3PNIrP4TbeT8e2I4NqtK7HoLZPE4O2flLPtTiIwbUkMYi1
9aCqtujpqbbeTse2wWaItptnPraurYO1KMlNtYIEczUaQSUzUvNeta3Qo7bzaH01
s44QttAXgbVCU6K2s/XmNeziAjc2pcQ2e1k9toJSdjca+eS3ST+vN/H+prdTD9+2
as55tlsVrbYGOg+2+CV/tr5morZePQu2uI+YtYqjZzXzkvY1Z1AMNpsmiTWrImq2
IEytNbJJDLZyjb81xtUQtsIQyzWWgxW2NicANfMxBDXNWHY0u9DTNSqmWrVyP4w1
A7A6tauD37RKhCc1PryFtZUJK7VC+Je1mA+ftIOQozSbiAy2RmXfNJ7IWrXGeSU0
ZkhBMU0n7rQIdQE2MwVktfJh9TX2OO81CnTPtL1oWTR2t8m1RLWRNSvPprTSukI2
bPMyNt701TV0T7414+7ZM/1KhTQBPSm2e68NNYNlODSmbuM1wrMWNvtvlDVKAIs2
6jCXNNCl1TRztnQ19j2rtdr+uzVKvQC2OxnQNShXULYOp8W084oAtVrY07SzyJi1
IzQMtr48wbXzRtu1762ztaYTFbPzoOm0LptiNWAbZzVqZ581MznaM6GutLXtc+M0
q88EtSVvITWVn0Q0lkcCtg2lh7VWQ+I0cu26tEnhHLaWumg1agbLNbMTv7Qquv01
GAmwNcrpEjSiEww1uk+mNCaD+TOm2Cmz4wTqtZ2YxLXDrEe0q99Ztc3xfTWiLLe1
BTj4tAZzA7VOe9Q0Ul4OtfLqILU6qlW10x/TteeRnrVG8R+02qXFNf4ZgLVyjf01
YO+FMvpHAzYJYpA16poOtQCa7bUV3Jw04G/TtsUzUbXDPWO20E9hthoTtrUG6rm1
k9cMtVawUjXEMgi21UXMtVDFb7a+jy62vaDItFP1AbaiX0s08IrztR2qc7XWbNq0
J84StSiaYbVTwHy1bmhotSoZDLZabIC1aeo8taBIeDUZ+5o0kw6GNtXBRrYzvgU2
pq9gtiZhrLUGOpI0+foENZrNqjMVyos1HbFBtoizPzbee+q1Q3gsNlVIELUsKrM1
hVJuNdSImDXRVx216IyWtXstJrXXIoI0zmVAtjrO3jRGYK419QnHtX68BjUdCAa2
O73EtVidhDU2Ij21RWtGtTP+TzJV8Vu1wK8jtTLc9TQ6rrO1c/rztV60yLR5pkm2
vQekM6Ly7LSjzWG1GjO2NONjirWuawI1KJuQtJ70DbUahcqyNWc/tuzBMbaYIae0
IcRGtuvy3bWQNBK1SKiVtYZDr7KzkDi0qG8UtvaSejUobEe2KJ67NNUx3LVN0iK0
RZJSNTbHE7U65EA0BHbBNaPQ57SA1bA0Zhj5s7b7ybWNA6gzFUJStHUWwjTjrkW1
00oStJrA8bQT+aEyGIZtNZuB0bVITmU1ptErtP7MDjWluaa0tQUktpiIYrVOGYS1
XrB5M21B1LQgmc00Fu8ytYIXpLVq1Qc0AfUnNVCDZbVoTAo1M4UuNRrY+LXAE201
wuNotfKCa7WgrC40enhqtLZdzzMaPDKzJhO3tF78WLSavqO0W49WNRL1bTVKtcU1
7YSCNSDptrMAuVm1aMS4tM4O57QKqR+1ZtA2s/Kev7TF6Ke0vT3wNNYX0bTCNmo1
QLmLM2OdnTRHNCM1D3kzNUqX0bPBpJe0LdihMqqqrLQSUT01PvjSNFcKgDTdWyE1
ltmDtSC2NDMe2Mi1/UNytT5KMjTV1vCzgBZVNhqga7SKPCA2dCgata6JkTU44WG1
LvvIteNjbjWjGbi1/r7HNC8aiLU2sGs09oIAtnRDLTUzqDS2GBnHtP4DUbZVVd60
AK0htXPSYzTz8h22u0ZCNamFMrZ6ickznaLytEpahDRLTEg0W7RKNSaStbOcSoG1
K2ebNLu9WLROdxY2SNyEtMNNMzZYPpc1Uug+NSmYizSzjIizGjWUNFdhozQL6F41
JQyntTaEQrXi6wu2jekMtqlAobWoYugz/k6FNdZqDDb9X3E1GDjxNJ38cLX3EQY1
A4SpNUU6I7XTvpg1fHybtHPbHDNaRoc1zcMSM12n/7Nt1Xi0YfuItW0fTLXtgc61
zc5Fs+DfobR6uis1syjNtPazATbhUoe1CCU7NaMYkrWzzm+1koTAteaw2LRfRAO1
qqkDtBoTl7W6NxG1iKWItbAaD7aUKIG1IBx0tZ9kK7WiMv604NFmtB09gbN++qG1
2myftRqxkbS3mjy1zgvJNAZa0LVqYY21PcCbM96wFrWLmx61MOFWtKtqw7Rz9wUz
GoqTtCKGI7V+DDo1XvYoNQ0cETWAooM1QpCaNUjAWTXpJDQ1Erq1tBrEErRqbIW1
JpoWNQlllbWY3IA09RMxtaUVSrMw/Vc1cxxNtXv5lDWDmNW0wkUyNVlnqDMo05Az
TVEZNdPEezUOukM14NdrNPsWITRzKIo0QPpPNa7vIjUoVFY1TaWjMyiT4jQfjDc1
IAGLNIGGkzU1KpO0ogGctTZIJDSA8mU0a50DtTeAIzWmRdOyLp+DNbRegLQmaikz
fjq5tNlzpLWBQik066pdtc74XTSzWB+0YT5KtTZkirXK/fW1UiSItb4kVbXS5pu1
L0wbtVnKMrUMlIi1QgS4tBlSjLU/akA1zZuptNj+STUdapS06CPAtFO4oLVGmW61
EuzrtV0w5jRjzr+041nStEqk4jRz19CydtQUtc5hy7NJhLK1c7rMtYAR57T+wc21
TmgftY9cxzN2AqU0sMFIteGyHjWL/2G1cpQgtAjcebRqqyS0E5mDtY/SmLRP+EE0
q9M0NStRz7RO4IU1wP/UMS4JgjSta/s0MtsxtVv4BjZoL8GzyY6cNYPE3DREcwM1
krI3tFM5lDTzp/6y58ZANZ2yZzUG8nQ1ns4WNELRdzVwfLm1qybhtaaagbV+UsC1
2PpstHs46jSYFeKzbSo3NMKoPrWaJQg07uXKtTJEDTUYHJK1407MM9ZLSrUGHKa1
/WbktMb+9LQlr8q0JWWBNNKyKrUCYL+0ULv0tEEyGrX6mem00giGNeV8ETXrU7sz
Skz+tDByoLXIXpK1YP1wtEJNeLX2jaI187JUtJv5fLXdrVe16tXNtCWcrbRanZCy
ruzcNPB+YbVID+uzZga5M7pE5bWztk0yWZ+8tZbehrUKzU21yINftFgbGbWd6RK0
WS2gtSfxlLXiHYa1OI9TtSxil7QmLCozP0wgtQJOCzW2AWy0moKFM+6zrzVQDGe1
GpubNZvf2zSmjKg1VZaINV3PO7RCIyM1+DEjtE3NajNiaZk1L/o3NdHFkjUtLdM0
B3olM4ZndrSpSai02us9tKUvzjUziPY0dvd0NSEEizUTaHa03seBNfYHLrVuQU60
oNsMNbJ0CLVtJGM1GTDDs0DN9jP2U7gzMNxANXotZLVv4rs0CAgQtT74P7SByyG1
9p/XtJ2VcDTenpC0c6jNtA11FbWOEXE0wFdyNFcgmTXmIiU1QpOQNXBhZDWqHCs1
G+2aNURKNDTo1r20woqCteJUXTXOKgi2DmgGNRUF1zQiXSs1oEDBM5E2P7VdUP20
CxqftO0G67QKkkK1wcCGNHt4orUAOZ01LnHBtaNlXzQojxO18OW1M2b39TTZ2QC0
w7zfNSL8ajXL4N410MvsNTg8OzW12RM003N2tcDpCjKAS561YkXVNKNFg7WCh0i1
aMQJtd4NLbUtTSM1TeNPtZuwtzXVmzG1NfrzsxAH4jPLYSe1lrIrNOacoLRjqKkz
VsDmtHDeNTQ0aSG1sIvcMvAROrWie++0IxVPtVNxVbSG+Vs0mw8HtfoKNLWSCw01
boAOtKbIljVviqc0y3RDNWg/RbXm0jA1VjkFtY17pDQZzYi1QHjVNMVh9rSwv840
GLY8tDBlATWaG0O1rZ+3Mv0y3TRKxdC1jRutsjUJD7YzoCKyNaWftaJoGjSMtjK1
N6uBNKJHMLUJwxe1zQVXtFrMzjQb5CIzvi2CNSDqc7TXArs1Tg2CtVbhUjWwstS1
0t7WtMUpaTWycUw1ipx5Nf7yPbTx/DQ1WwyCtXrC07Nhj4q1AQu2tVDF87TAf200
QwZUM5qa1TTmD2c0aoFxNLamszQ7/GS0o2fitc78DrXul5u19r5IsffrLLU60Zq0
qodBtUHFKjR6P7i08otPtH5OfzTauP60BowItXG+kbRERJ+0i/PvNPomdTR1Uhc1
Rgl4soCuLDP+VZUzXuxKtYOpb7QEXRa1eA03tUqHhbXuU261cBbhs5z+LbUSnbEz
YpZ8MxK65LTajuK0iW6ltMYTGjP17IizeMwmtWMyBTUSBcq0Jse9NdvL5bTumco1
UjN0s65CFjSr72I0A1GfszI+ZbW2nsm0a4mNtBljMbWNHkw1imiDtZsNDTRJ1pq0
mi59M717ljUZfDg1uNupNZWVMTRKXNy03G+iNP2BZTNSEbs0DpMjNQ3ILjQNrW41
rhyhtDM3+jD4e4C0wVkptbjjZrSlBhy1Iy+XtB642rT961K0jXmbtaqYu7SrpEC1
VdFetWrqBTU+4w0z5WDvNPIX3jSy/IW0yYO8NJY657JQJFq0bd9bsxVkY7XBaBs1
Xs8wteryHjX7xkQ0cNXNNAa48rT6lgo1WqaCtcpESjWAXQI0NoKgNcCPszMNHsw0
gFlhtKb5oLR7Cwe2OjXItO/9EbYSw4+1fXVUtTJodrXSO2410JsztaU2tzWzN3yz
gvdjs/scnjS6yRe0zSTDssU6/zSXYLW0GG2lNEoBCDXC5g+1A7tAs6RPE7XOnga1
yhGQtPigALUT6s6zprGRsq53mDRWgIQ1yE1CM/KribQGToC1OO4OtWjkebUP6540
wM2atE20QDX8rzK0T+SQNI4vxbOmYgS00tBtM8IJMbXrhBC1jZ0ttQMzEjSaIL60
Er06tAIAubWOvJu1RtKGtCLIXbUZhpg0q9yQteJVPDUuxkY1YTaItaM4ZDUdhF61
nRGKNVaVsDPO9JM100L0NMilKzV43mI0k5sYtQA7vzSzSO61PkxVNZvQGbYaZ/G0
4kqktTfdw7Vw46U0HYFntPL0+TQKTJ2zhsQjNIC6dzOzWDG0bcz+s35P47PefLK0
UXy4MzxmEbUAM4k0HwiXtAhTLjVaaf8zM5r+MRDAoTJg0lM0QyIWNEvG1DQDGhW0
oayLtO4OLbT2DSW1unlHtG9gKTSSBMy0VdvDMwrs9bQG38yzkoFlNdKlSbStfz40
MzqJszbNq7SgiFu17rNBNd6E5LVYEoI1bnXZtHCdezRuQYq1am1fNYD2GbUi1g01
LLGYNCAx8zRTGAa0oV4ONJ5OTDS7W8E032GJNDsQBrTzdqU0zsfBtbwjILUiDDm1
urOXtXZWS7XdxyW0ZjOcM8i0bbWLvAW0k76ltM0Z1TFF15Q0OmBvtFrdb7WNkeiz
GkKqNPHcKjTqCBc1ih0Ss0uhD7V3YwG1av4KtXoRhjQdYI4zxc8ENV5b0zStgBqz
8OZ/NHV6BLTawPSy4Ehis/KUVDOmC1O026+vtAMHcjMGZY6yfp++M1sgBjXuf3m0
wBw0tLYEpLP6kVe12pdYMhTVIbT+mxq0Kyh+NAWbuLMNIDg0U2UWtY1p5TReq8G0
C4GoNCQVjrMnZUM0k7JwNGNnarTexjE0fm8WM+OZI7RF9Iy0IaUrNZpv/7NGG0s1
k85es6WqOLWeyBC0bW8ntSDB7DO6YQM1xS7PNDo22zPjlrozwjOrtNbWGDWYD+6x
vuQ9NSbSlDMgKYi0nvrJsyfeNDQZdUG0c/SfNF5KFDSAwQazP5AgtS4Y6DRluDw0
OveotIJ7dDUcs420AkJnNXO4YrTmEXk0K0NuNOuJ07RGzs+0gMNFNDJ/R7WseI00
Q77yNPh+V7TucEYz7HRFtJoVcrSGPwI1fKeJtODeRTOCCQC0/mFNNbGZtjQWDFo1
u++SNX4rB7WAYWqyoJWntMiRsLJWAQ61WCLatGgow7S7UCOz5tFStGubiDP60OWy
0ArltLLaITSQmW4zpaEDtWL65jVSEQ+1OqeoNUHFqzSJgji1Mk2dtcAG0jRzA32z
xifZsiJbqTXABnWyw/WUNf4eCTU61mszBTi+NDrRsLS9HU20VfittaKUD7QoOoK1
BaCgNMajlLS1e4Y09UM/NCnGNzSWjbwyE6mHtKPU3LRQD3O0MJmANBZi+jT4JRk0
f+MGNb3BPjQhzbO0U97/s7qv8bSTm7A04AVoNHlAC7UqdIw1IiWxM8E7KDWdeb60
jhzDM5q9xbIDCO0zDXpGs0arkbSan/owxbc3tLJ9RrQ0WyQ0Q7wAsz67erS4UxKz
aygItQzoirRNnX+1towata2yrzPmnFu0RRfes3uJETPOJQe1ZZ8NtJtWG7XGFMiz
WqsfM/biA7JSuTo1ol4CNDKVgDOACis0NgcVtWcRRTUAOIe00srfNNO7kTP2xEW1
HQJws7AXVLXqPL004+MQNA54irQ+oIQ03FS+tBICgjQyQHw0Bn0yNIi6bzWWTBo0
L0glNaB+/bTd4680Cfy5tBIalDTaWeszUVWHNB36n7SNZAA1BjKOtEpvIjVSh4A1
zZiytLh6CTUD/t606mOWM7YfyrMGLP60eoD2tMqcIrMamccy+JWtNBfpFTQL6DIz
UsmVNDqrNbTycyG0IHRJtDKd0rSOzh20QkzcNCD8IbQiJb0099WWtFKP4zS1/Te0
TpQqNdqjKjSzGdUy1TMps6jVYrQ0UkO1UvOfM2a2BK/TNrcyRgzoNNgtiDQ3f7Wz
uhWzNFMt97Say/0zq3WftOZoHDLAgXG0iAbXtLoZcDQ9auq0QH1vsyrLaLTORY+0
TlSANDoX4DF785K0drAxNErI+rTKbAs1JpGENQIFbjRWMN80mvDXsgqf9LStm940
Xjs+tURVw7OavjqzpAmGNLOKTDWo1IA1OthCNXq+TTVNyhoyC5MVtXrTDTPuGMC0
BSRJNejDojNhaA81aqHTs8VgFDV0EUMze6LwNJri+DTQ8yc1PXm0NI0BczQ2uyo0
S7JmNMa1hrVCgq0161t0tRiSBjWGn3S0dqKTNIOG/jThXg01Zhu+NO6kfzTFhlqz
gJsHNPpU27MCLgs0kzPqNFd1MTQh7CG0mkxJNEdXnbQnwDs1IvQAtUfPEzRVlA21
SpQvsuNDy7QVZ+Y0Yr0GtAc9nrM6bdS0NbjaNKJ7ZbQL2TQ0hpsYtRwyRjTWUFO0
1jQ/Nc0tQ7UwAMY0pZ3CtGFuEDV6LqIzWxgYtDiOBDRNr+UyKmBktdoJLjRVMSq1
6nAFNGhplbTmtBMy5ji+tLAPoDMO3HkzAPBms3BzhrQiVR61nftOtb7WQLWbXbC0
NAIIs+qEgrIy4RQ1cplTtLPygzQuU6S05otatIJUJ7VjZHS0udgMtYCByzOrvj20
ApUeNRnFDDQPixQ1wGHmszrt0jQfJBG0Yg4KNFKCtzOynqq1nRX8sytllLUtF3+z
ylCgNHO8TrTwqkk1cssFtP3SBzUNya8yJYeXM+ZG0rJ5kaK0GxgUM2w1EDXzvdA0
nA0qNf1R+LRNjAM18WoDtRslPTQ5AS+1igOQtMOARbVTavIxdtr8s0aUt7SiclY0
eTokNBi0qDR9Ehc1qsJgM/b3czTeixc0SK8pNKGqmbRLpZc0TXWtMkfXPjXtHrU0
ytMzNcsfITM7LbW0LTlEMl/Bg7SLpvc04M59NNbcnTSKPNK0BcOENGai4rQb0y60
rK1IMk6thbTOKd8z7ZXjNIuGuDTJN0a0bWRMNAAZDzTmt4mxTq7UNIs4NjSMbgq0
y4ECNS5QfbOwgn8z3T9/tHBvQ7Tzn7o0vRmMNOoalDTF0GY1fUfRtFrOWzT+vWO1
SloCM5Iyi7WqLbY0HhjltGOi5DT2Avy0/nHIs87rlrSucoe08xz4s13KDrUoXPkz
q3H4tC3X0jNWUCi07kCss7eGkLR/WYYz7vl5NOMJgjQgMN607Xg7s0rCMLUNsOOy
tQRTtCaMJTSi8Xa1da81tLqZSrVFh0m1+te3NMrQkrT7cUQ1zDwhNUCzzjK2ly01
NXyYtSBri7ONIjy0WnAWtCSipjReaHO16NhdNUY0prTu00g1dnBINHiTAzQlO5o0
L++RMzWYvTM6/9UzbWeeM4qsKjS2KJw0FL6Is4exETSwFwA0kwdbsg1qzzRBBbG0
gJwqNCe+ADRm+liyIH8VtSLEODXXK0m1Bo+9NHUEUzQF9is1f3+us8CZlrKqG/e0
UFpGtP5njDNdh900MrxANRJmkDQqGKgz2EKGNDJ0mjTI5O0zPenmM2A2WjUV0Dc0
Q2oFNClXBjXUTZQ0ADu/NOMx0zSAyI4z03AYtO1i+rRS76KzHyScNFD/tLOc7rS0
qPS7M+UNsLQgFZaz89Q4NApm6bQTn4k0RVksNFOz+bEqjWM1GlAXtVsbKjUCina1
ADweNMJ0SrUmWdOzQCuzsr0DrjRCskw17aNPNQrp9TTuuco0o+Vfs3XfuLOTHNi0
VF8Ktf6mtLQwVk20VsOTtH4qTbQmzT40TctXtRqrpLSOSjw0ciSwtM+pSrTzA9cz
eH+ntFKGdDT6H3q0Nq74MxWJeLTgfXu03pS2NLw9QbX4Rkm0y/hTtPCwsTQMQMiz
9X2RNAaejbOChIM0gIX3sv1Gh7Lr3fE0Bu/zNNfksTQioz41xQL2NKYAFzIsCqu0
KpU+tDqwIDQOrI2zl+I2NWt49bTddj01uuZNtApUr7TqVkkzQnKLtA3fFzQkcyI1
3M4dNZ1b6DSTwVw0na3VNIseLTRVMT00gmwrtLW4FLTIS/O05nKvsi5CLbRA7hK0
TVOXtChrNLSP0bW0IT7HNAKdFLTTgvQ0K2jWM0MNlTQWdc0ygH9JssXI0zRQe+Ey
cs+tMzjo97T5eR81jV0Ks0CrVDTSxwg1fjVztJaYljQ+V7o0KojONLoQ4bOJozM0
NQn+NJxmBLRC7Bk1Oh5GtA3b+TT4zD+0YaUsNO4RtrSD5du0AAhFNB7GvbQtwtw0
/ct+swj6cjQNd5KzWKCPNE4K3jN7ogE1uuvhMs4ruTQg0vm0znSVNGpEyDMIRnc0
hWsUNYulcDQRn0s0U7qIsjwijDPKJMW0/QbCswZMV7RGZ/kz+smtsZqB37AiPLAz
ZhontA+5KDRjJbu0ph0KNM0fgrTqaJKzWIyvNItLjbNmUgk1DjmgsQ3uXTN0boO0
vPwttM2tODGYmKE0x1cutK+ZQDXKbTu15v/aNGMa3rNImuqzZtn8NMKYVjT+KJg1
c/aRNFJ3EDUhhIa0oMqRtKr5RDQDOXC0soUDNBOK9jM7URS0AJVqs8wxlbRzQ5Gz
fkhutMIfpLRK6Ao1kA02tVJx2TSliaq0s70jM5pE+jTO3TI06At4Narm2bNw7z01
jH6dtGV11DR23v+yuuyvNNgJH7QW7UQ0elNNtFmMpbTzogK1sasjtcdeErWHbRW0
H3eqsyO0GTS4VsGyklHIM/Z3J7XvA5k01hBotOZq0bPjqAs1+/v7tH3caDVqMjgz
frCMNaOSi7MVT1s1VipANLrfWTTu4D203E9ANDvvTbSKeSw0g/0HNOB+ijNVWku0
kGtQNFW4irSS+9U0aumONM0URDLNMfmwCl3UszDesTPt2H2y6waCM90SXrRe2S40
UEM6NLe5PzRQ9n+0YLdKNEF5mrS+DIIz7oIetUsI6zRWzJizE4AYsw7hdDNzbxG0
MPEHtCKQCTQtSY60mC+XNLf6hzMOmU41VsNVMgGXSjVmNqczW6PeMwMmjDRY5rGz
HoCxtM4YQLNTYg20TcYqtNhDUzR4c2a1hy2ws1bfPbXgS420Mi3JsxafEzRiPd60
mpeLNGXmBTN7FZ6zrMy4NGhyvLRxiSG0oNdWNNBh4LQbd700yDG6NG6oGDMGij01
rLiFtGO6xLQWpo+zkrNDtUPXrbQyXy+0dvMftOM0hzTqZiA0tqSXMwKsNrOmeoi0
oFWhs3OT8bI6Ja6zQDZCMsqjo7Ka5nu0wN04tQCn6TSdW9c0B7SBNQAKiDSYHDs0
0y+YtKJl1jSF1c20Pu8KNA8XgjXNytK0pgUpOAAAAACtLXC5cMtdulKoG7qwQm44
HlpcuFJStLnjY1W5fkaiuTcJSbm93pS4ZCeIubymgzhmFSY2AB2SOVMQ/Tm7POe3
LYDuOZo72rZwnUI6fe7YOf7e1DkoS165oxkauKNOjrhD26Y5W5RJuSo+ejlfrJ+4
zke1OPPY47Yi7Lk5HeKWuDpYE7l+4kG5alqDuKIm4bjJKh+4xgtMNy1xTTlLtaM4
ETgGO/hPvDk60GU7VXIzungbyTsahg27S7mpPHDNm7oGwMs8Jp/rOHpWmzxtvua6
9kp7PJRJo7renR88Rgz+OXYzpztC7Wg6Qp6BO2i/njpNmsk65e9XueRSBDueicC5
LZ2oOvI0g7mu6905XlSnucYTejqjnqO5FZCMOoeMj7mNjVo5tZO1OX0zjjr2u0K5
U+9jOkqGjbkDKb24tiWruU1ByTdmDUq6zEkUupK5QLq+lQi6+AKquUGPlbn+68K4
iJajucAkMrn66Mk5JqJPutN8nDk3BoS5WrUVty0XmLmet6I4hXzuuDg+GjobmGY5
Il57OgYDR7khSxK5abUvuuaq0rmYFsG5xItGufZ44zmzw+85alEvOXOLkzjk16K5
wpWaOUhe4bkWzak5jsSYuWJuebhFT5Y5dLWcugtsFDqNqFa6EIsrOmr93DmDRhA6
TKQtOy3FajptvA48OAviu87h9Tug6My7a0FiuuBZqrvvdCW5s6abukqMzzrgazE4
cIC1Oi3QJzli60Q6kgZcOjeKFTrCa/+5vqkHOlzWjLqWOwa6pWjMuvHamLkmeVe6
3jJGOb5LmLmTHHo50n2XuaMk9jcf5q84Q2KRNyCusrjzdOI2xKXAuX2ee7nPPwW5
ThSYugpSTrr+XiW6HuPYut1eDDtipym68AuOudbKdLrqNhw85sesOzoW7zxfd8w8
ateUPJJbHj3y15g7qgJqOwP1DDtCAa+6trmbOjNeHzgukF+76kCzOouwULr9mNe6
1dRjuqGaF7qGk5k32gvxOQD2VzoIgce6MsoWO3tmpbvLiqW7Ugpqu/qffLo26OA7
alRKu00wazvggoW7ddsHuhu4RDqqj9K6ts98uWAYirkuqjm5M76Auim5lDqrrwO6
VopaOhbyvjnmJCS2zd+xOD88F7qq0QE3bi86uj7BkDnwiry55gGVOHH+hDhO/XS5
zcKfubaAJrk+HJQ4zyOtuUa2pTmsPY65iFVvOQI0nLcxHIc3SH4MOd7MIjhwHFK4
g+w4uC6sMrnzQI441thiufCb2bjtoK64S5+gOOLsTDiLEvs4sCFouL4IDzkqUok4
oiSGOIhaxjgtRkE5FZQft4ZICzijMrM37cVxOECQ6Lc2NEM5rvCDuANenjjjy++4
YrglOCRum7j8fiY52vYtuKruNziV/qK4tfoROMMZxrgjv8k404vdN0qyEzm+LgY5
aJW5OIDF4jjK0NY4dmURtybqtTgztLS4qgHROMRHQLnHBEA5ah6TuD4P1zjWNbm4
95SwOGo8KDi1OEk4LSKBOKLwiDbQowM4M/PaON9vRTfB6ws5OlssOONLnLc/lam4
NXxaOHJiobiaFVw3Wy8It+5f4LeKDgu5aseXOTfjBLr3ASc6lx2Pue0fTzl9P605
KDQSOahk8jkLChs50uhEOGhwKDn6XbG1EmSsONq8MrjXKsk4JUxXuP7oKzmjel24
3i0QOZIILjge+oM4QqrUOL1YmDgLJIA3uyJ+ODmVC7gTT3O2LpJmt5lTKLjIres4
c7HOt4angri73424qraNuDPaizjkWxI4SzNyOHMqKrfYMqk4TcWTNSAzsjhmPuWy
eI4KOLVj77eIzZ447qRAuHAUyjgIuq+40/0FORr2h7gyrcA4M6TTM7DTfThGVj64
m/RMOGqSvreqtyk5frgIOE397Di2JiA4omOHOGydFbYiaUI4WxSat30rrTh1gSG3
VkE6OZPhBzfaVuc4WokGOMI0NziqHu439hV2OPM0UjQFxB44gHPSNQ5nJTeKhjk3
QXMrOH2PuzaY6kw44/GhN2bRzDc4Htw2XizAN9o0tTWyZRE4bi4GNn05+DfyWAs4
eQMjOGM2KDiuyXA4Ux4/N1Q5gThLGW03XYzkNsazN7etJO034+F1tzq9yjfmP5K0
HZ0SOYOg/zcMbkY5kJ2kNv/hnzcZ2oC3h5YZN62JIze7teI3tC7It/ObaTerJoe2
OI0sOP2Gwjb+zXg4Ft/3t4tLXDhGY7+3CJVWNzAWnjVzb9M3a+6GNQhzmjeXyyC2
fS3pN41v8zbYgFE4Gp2NtsFaBDi+eUQ3Tr0LN9LaCTjaD3k3tuYBOPbtBTj1vzI3
7X4xN8rFTLaPT4E4czquNTPSZTg0DJS2QzcAODjseTau4Bw4aF1nN+06BTiWo6U3
v0gTON7ZIzeQbuI3QuMzt8j7ITjJySy3vrofOLZCMzc2FtI39pn9tRQqHDew3pO1
ehxrNp4ou7Zpe8Q2jYKJtmz3tDeDGTo2bcvCNnvWBre187g3equSNX0H3jfiD5Q3
alu3N4+jOTfqqHg3MSkPtxnlmjcdBTm3DY2cNxCsojb6rJs3orWlNspdjjelbai2
+lzpN/00PrcL8hM4IryZt9iTwzdaXuw02FJ6NzzUIjb1k1w3zTa+MkhLzjfTtE43
as69N0UAkzewbk83AJ0GtGYyTzdlOQC2itPEN9aqBTYGieg3hdF8NjSUAjhLIP02
op4TOKPEtTdyQBQ42zX7NuVtqDftDXU24D8KNw4dBDf18Pw3+EujN0mPNzgg1cU3
tGC2NxY1UTd4EJE3or+CN/1ShjdgZ5s299WdN87CADfIWcI1iDKfN+DQtzaLlNg2
zt16N7BEnLYuzBA3eotON4hKtjYOdpw2k/PQNoZGlTYiwX03C9dhN9MesTdZW0k3
29Z+N0OWkDamX8g1QywLN27rmjcc2oW1NddnNzim8jaDfyQ2MyJsNvDWYzec1js2
7V9Ptr5GpDbzR1W2SoMDt+zTmzZQUda2u46QN66+SDfAmH03EeO+NkqyqzddAY22
q0AYON+yrzcWRrw3tlNYN8pI+bU4K1K2FisJtk5yRrYPb0g3KVKcNoXOHzcabMe0
Ip5sNxAESrXqnJk3luqmtkGMqjeawQE02UGMN62pDberlYM3MCyotqYQJTZTfye0
F5wUN715ojaDjsg3ECQ8NxVvBTjAEhA3kMSCN5kCqja6LWU3LyCdNiVD5jdWK842
Pl4KN6YgDjcyheU2rq4QNxqfrzUzNqS1emW8NqPhsLYYxU834w8YNsOL4rVwWaa2
LtyNN2boZrfq/oM3pGwot2JtKzeomhQ3C1XSN6LNozYpoYo3bligNi253jQzqbc2
eAaqNq3dFzbWVt42VTUJtkYijDfkVca2Zim/N00hLDSD/jo2XgOlNjp77La4CU83
kAxtNzpBxDdl0Jo3OF3UN0KLtTe24Q43RLKvNzOrEjOuL742md2QtsP9TjcwIvO1
2MJON/2WlbX9Ch83WLvEtro0mDaWS2o2xBeBNqsFprVTSLw3Ql00t+ecFziGYii3
dUx/N1A6s7a6hIW3iui+tQiFGrd1FXm384cXtysmurb71AW3xRfhtkPdo7fepME3
W7hnNndPkzftO1k42uhYNr4LuzemYFi3ph7FNz5YZzeiIes3s8aBNWBKrTcumsA3
9bvlt3083DfrtqG4XVaFOMq4preQveI4/kRIuMqspzfmCFS3G8uFuNJKkbniLQm5
jSAcOTA21rmx8EU6RtAhupWAAzojELY4AEuhOHOxdDj9ytg3infmN9wlhjhG8x43
VgmiN40GCDanxRM4Fv4tuGuqJrf/Vq23yexIt0A2zrb7iyW44DbsNvMLKrejEI83
dYdENy8hwDa6Sqs3sJLitsaH6jcab2y3Fk3FN1pXgzWG/EI3mtdotvsOTjdCpyO3
orAlNwq1O7VCehc39o4mtyAN6zbOvZa1enxetnIGVTbKqL62+vS7tcVPUTcK3p62
0EezNzwWlzbCstA2vU+OtsjhTDYQBY22s0WwNkX/hDaqTsU2UFXfNbOF9DZjK9U2
2BX/NWpYDzZHvpA2DWDhNYzlAzfwWSM1gOmMNT1/lDbg/jS246+lNZ3CUzWOxxY2
0t2BtqleJTbKcXu1ZigTNkMhATbar5A2BnXZNqjllTb1Yn82fSt7NqaCvjXlBog2
LQ20siMRETVmuEu2qnlDNph2ara/vw42AliANttm9zU9FqQ2hqP3NgZvPjY9CHI2
+CMtN4pswDaoPTw3CRyLNrYjTDYIjte1esbBtEhdQDb7Ki82i6yCNqN5IjaTfro0
3veiNs2gSDJWhSE2nEM2tc8ACzai10O2dnNJNsGJHLZTOeg2zTx8tjYq1TYwwuo1
Ixn2NRi8zDZC8h01dqivNWFRhDVWQBC2hgEhNfJGPbbY/Qi2I9nbtTllOzbGDDU2
/vEmN27Y0jbmkQk3bZIeN0u0PTa6RQo3wqk8NnNa6zWGKak2+H2cNudqjjamPXY2
EdqYNujxjTZ2dV82lvbeNqWUizVTbiQ20jmaNUpA+bRZaaM2dtr/NdDRoTarSU82
MDG7NuKvNrVl89A24m4GtZVPBjfiyCA2i4YKN34YbjZSdI82QrkbNU92oTYFUqq2
6uymNgYYjLXN0V022a2sNn7UcrX6HnA2f8wGN44qqzYhXJc23lJINudKRTYevZg0
7YMAN3Pe77PAZvc0CqqltYXQ9TV8eKu1T72eNnqI/7X913Y2KLkrNlHgHzZaBYM2
4w71NXMCmTW28ZU2viPCNTbKlzYlQ3w2rpTzNWDTaTZhcoU0Aj61Ncb81TWKXCo2
LeLkNu6sqjVxsxY30wSkNU6s+Tbjmec0M2KCNhkYRDVGz0I25jmStVrVdzTDm1G1
HQffNH2PFbVdODY28IM6toMEEzbdQcA1W/GfNAUSU7Tr8TQ2hjfetBrp3TWg6aI1
sESQNqvlRDZGWpo2+LQMNp2xjDVrjgQ2WaS9NQt0wzWO0Vc2oPTQNJ0/sDaHQCk2
rdtMNkqh6zTDRJ40CnIFtYdKrbWJkL+0rHEqNiBjzzXdur824MuxNkhsXDb1XUk2
ngwdNnaDnTba/gE2W9VeNimqCjaKCDE2rmOlNuZMwjUDRqE2Xt4Ctbv32jUgFc80
ptWXtXYETjbi4Ym1MCkGNsKg/TUSVsA1CJAjNm2vLjXJvCk2CJCAtW2f2jSGaha1
QFDzNW0terQFIbc1FgPgtCJn/DSTmmg0WvQ8tYWziDWATLC0VOolNZ5HNjSQxZU0
I4Bbte7RMTXTDhE0261SNTqrNDSFtve0/jKYtf8VnjUDrck1xu6pNbOzhjWaClKz
XenYNWaharO2IvQy42ootEB9XDQtbUO1jayfNM56/jRTmw82/MKINuMJLjW7Wis2
nazvNT1nRDazTLI1SrdNNo1LYDQt7sg1ObQBNaUQkTT1ekw2nizBNcDC5bI7toE1
5ob4tA7spzVNuPc0fZwYNevMmbV+i/A1U1dEtbUtCjZq3ba1/CCINQU8fLa4RHi0
HDMZttI/0rR/pyC1/yWZNdb/UjbNDvOziHwqNoIMiTVt2OY1PImztarLZjbK8M+1
2baZNQs4qzWjmAY1OLpktSM4IzWuPvW0c70OtqKXtjWQg+e19pvfNf75EzY+CQA2
/kerNpWTgjW9cNo2496JNkiehjY6p4k2gVmlNVNhrTUgd2A1IOxvNdp6NDXTibE0
IDx5NT2z9rNpISk2E7NdNlNpazZC1Q42dqfgNA6yITU+lpE1vonqNMGKjjawQ1M1
XqbLNW+nQLUjPgI1Y2oktHprAbRN9Ao2DCUWNXAHGDYGPTK05salNZMbxzSzhsYx
dn0fNRbtCbStZe41CnSuNSWzITYdqeo0LhYPNl7mCbTGrAk204dZtEcIgjWkOxw1
UxJPNO2r4jUGhzc00vbZNObP7TUOUJO1j9SmNY2QvrIaSfK0oIjPNEBERbVuML81
S6E1tdAb+jW91X00cjRGNUbbALU79s41xkEkM5C22TRECMy1gA9ktL4YcLV/coO0
qkoHttCntbUwhIC1epditKmNKjUxgsy0pnmWNeC3jbTGDOA15k1TNmCaUTUhBwk2
XM0HNj4olTSLrzo1NPwONe/JjDXeSTc1+mfmNW0d5TVlKzc0gl3qNTt0sjTQjUk1
WGDNNRiFZDWS2Rg2zVA9Nm6rMDYF3LY0YvTdMh/gjTVOm321Kn2yNF1xY7V7lFO1
SKC9NWYbjbXxzyA2Jjh6taYPTDYDLpg1FYJUNZtqGTZi8GI1cyuRtDPasrSLREC2
1WvPNWpOPrVKoVg2htAlNn5r5DVG2Ls1rpXoNIW2drRvtIA0GpeyNJbShzUm4Fmz
2pGEMoKfojW2nZC1fBDENWtjYTWO7zC1PnSMM9q30rTLg1M1bvUgNXItuDW9pks2
0u9PNf2wEbWzneE08uwuNWbDPzUqCZ413hOzNQAh/jN63pc1dbGRtF5qf7Sy9US1
GDk2NXumKLXWBow1YWdLNbXJb7VYNBg0dYPstPPTWjJVZxy14zjCtMs0nrVm48y0
O4k0NMpSHLQIDQI2E+T4Mx5qCbVqEr01uvBSte1LCTZGLHU1G0ioNTDyfjUAytU1
Dtf7NQNb8DXz1oQ1tZpmtJpPvjVylQs20dSvNJaGhjW5chK24e+tNWBpYDRAgmk0
5eWgtI5nmzUTKZI1FlmLNfJKBjVqpsGzk+V7NUbVTTTVJXY1erFBtTuaiDVtF6w1
HLyYNLOJ9TQjiHG1o/Q6NOL+LLQTWXk1+pj0NUuynDPd/vQ1FoezNC7HJjQO+YQ1
6EmnNNpRzTW2g+S06syTNVJTybW0sDU1kQS2tFpBLzPlko004CpaNNVIVjXeoZE0
Ufq6NPgdF7UAqjU18b8EterwrTUy8+8y6xAWNRYxqrQu/300H4PJNY1qybT+37M1
sv47NcXc8DVZJhw1j5utNXPaYDQGhD20cjyBtLKECTSIrdg0SpRpNG3J7jV9AwQ0
J1QQNQ7jADWShKC1exg9NZJAFrXasxM1hYEYtKBdvjSFACk1RWoDNLLMqTUjPew0
eOG6NXqCyrUVnn41zzqmtTvjMjV95q01BkLaNOZLOjbG4PE1q9UDNi2H+zXGza80
qgbFNEC8BjTLZis1NpaetKwsFTX219i0VrmpM3PZjrRiCoc1ClcgNJ55UzXqeTu0
CUi6NeqUuLQrAnQ1OldGNTNtgDHoJ2o1fcHoNOkUiDTKq7k07icJtcnojLT2+7Cz
4m93tIZhwrMaO1c0BYZXNB/EKDVHXr204HjltBrjirNArLS1ZpcbMm4Fo7TW57i0
MQ0btUiUYzQ7D2s1A+UjM3DcjTUGioC16iZXNVKCvLQSjuczWgOqNTdCKDVm9/w1
Sq8ANebQxzOzysg1IuQqNW45wzWxjAQ22rNFNbpK2jSYZvA03mg9tRU2GTVL14m1
nUAetQr5xbQtxayzFqcPNJAEKTXBXLi0Mq5vNeYRpjOo2TE1FVNetDaqjzQmaUU1
2KpRtblEojVyUbCzKI+aNfMfkbPWQqI0yQG+NOaFDDX6tjOzFjdUNXL7tDSFsp+0
/hMFNda3MDRWTS01mIdLNYYunTXoKswz4u2gs3hFsLQSJck1pk/uM9PxyzUG+o61
/WQBNeY4ojOxeZ+1Ptk2NfCr1LQb3xM10aQZtZ2yALQPVTw1ZlpKMi8wmzXmHFSy
2pCJNQh4DjRCIIM0XlUUNZOEoLWahUs12hWFtdqcuzN+JAA1l4k1NNMWQDWQlWY0
dlGjNL5sgbPohc8z5i9mtYaaVLTynYi1Wx/mMxoRBzTYXdSzE+95ta0QBzViwJ00
PTJqNZW67TX7fiE1iq1MNC0VErG+bgg1Jghis2ZDHjIaau+0SDlXNeOYrjRtI6E1
AI2mNTjjFjX63f40PCSKNdaPq7RyQAI2KKVOtACF0TUg6SM0Csd7NH1BgLRaqDK1
br5GNCOa+rRN59Y1KzBRNXJBAjZi0jM1OL9jNftswjQVNQ41fuygNYI9QjWomgk0
C+TDs9MeY7SqGpG1szZrs9YeFLWi47w1A1qKNIZB6TVBkIY0MEoHNr4cTzQDtls1
2CK+tDMQyjHmcZU1iKBYtfC0xzVWtWu1NbZHNdg+8rT4d3U0qTwRtboL0zSUhJ40
1u0HtJOJ6zQw1pG0YMLps5qyGDTS+M20fmKaNCnOOzURsS01Rab4NK6qDzXtCeAy
nSRONW5mGrWld9I1I7tpNDA2kzSg3Z+zKivNtN8eGbQyjZc09DMPtHs4LTOWUhK0
QdwHtKLE8TTjsOC0+KOQNZVYWbXtRzQ1UeZFtPwQFjSiJIQ1FsXDNLGmkTVNJw4z
7bzkNcbmIjX+iUc1/uvJMwCQ6TS2OLO0owA9NSp7irV9Yv001f0HteGfBTS7QYY0
c9OItfZOFTVsRxm1PvSGskoXsbRJZyo0oCXxtNUNGzWGbSS1kpuANZZBgzSe1QE1
L+wnNVoHsjQLN0w1OhpYtEX5gzPGN0O0EgG3NG1U1zTrCIq0wtZftFh1+7TzwqUy
RrobtfsSyrMzbkExDSQzM857n7QG2Ru13fFvNPaifrRCMXI0Ba6/NMpdBjI1Pxw1
8DW5NLTKqDRgn9E00hc8NLfPEzUMpQO0ZrplNTuD1LRCdUc01iGKtK2qQDXlLkK1
17s3Nd0kcrXWMMK0upIxsxIMYbUD8+IzyhBNtZZONrNlaw+0cxbIM1H3ADWqtZE1
OPqONKrp0jSTz3wzyoNxtNImb7SVu0W1ltRxNKrTIrWwirc1CFQ0tHXmEzUxuy01
4DdfNHCSOzRJYAQ1u09ytBqEuDPKebG0U7IqMqDQprRujKSzO1mwtA2yFrUAYrMx
KnAotb+zhTSNoUq14jHQNIwVgrVIJSA1EL11NEowgzVDJbc0g8tqsyMBBzOStoc0
FbtyNBCLqbQnw8w00+lRM92z2DWYuE20fSSpNb1e0DQjqic09PuKtHkTRzWI1A+1
YBrvNJM4hjR79OY03vgVNVAhXzUNnDM1EAUANWiRnzS2myM1jgn7tPU98zS1HSE1
GhletKPkcDWK0KW10TuxNJqhArUIt8Gz0qbPtCC0bDMAFA+0UsiwNDHGqrN6ObI0
zckYMorBmLOrwzW0vb1+tKDZprTGeY+yiwE8tabuPrQLL+202sgiM/6/o7NuETS0
ItrAtGVpnjR6dwazLB6HNOYukDS6rhMzUiEqNTuE3LO69fwyonxCNIYkirLrrYmz
xt/SsjNJ0bNFMoW0xtjhNLbM4TQl6AI1TegENSa8JbQ67YizZri4suXY4zOqKd60
68bANHqQebVgmsw0GGkwNLh9ILQViCQ1gceitMobQzWNbIO14ucSNU1KIrUkaUY1
0moINdeckTXavJY0+haRNJpIXDLmDAiyUECoNEamhzR89x01uiXmMujpsjQdSDKz
GslktYulVbX6h1C1KtyptZNVLjQwJ0izhUTJNFBhTTS2Ttozrdn9M7uoizU7hQiz
bF2XNbp9UrXAJek03COWtc0nmjV6yBW1M9x/NfoSSDWA4igyS3hINdh1JTUgzvy0
GoawsQ4svrROZKq08Nv6tK3oeDTzz7W0lX+FM86mDTRAlL0zogKaNeO6rDP/bhk1
bQIAsgfYI7Q2Vwo1ArI5NNjWezR68VM0AHmJMq21t7NzQ4G1N6S+tI9GOLUxcxs1
rX8FtTgbVTQAnfC0iLQDNf1iDbT6TeM0eMvEs2bf8zM+Lwm0YnI7tJsro7Qqtx41
SlUGtDqUgjXDN1G1MGHONIGRE7SAtzc0wTIitXC0czSCUfiziHy4NKYimTQYKe4z
Cc2DNRa9ETQOtiO0qBWONWVK97RuIi416IGhsz5FlzQegao0T4CoNKJE7TSjY9Y0
1kAFNJ1+LTXYEBI0FjcqNSsDOTS6Eg41yGHxNA/8xjKjvlo11vCSNKh7NTRjWq80
Sn4htGQyBbQzx1+xVuLks5DEPDSsyjc07FSvtGrcIzS6ffWz289btAclITWQPXm1
893MNKa5uLStoW400V8AtQQtGjNp+4+zcDiXsp6bNjQazyY0wihwtMoE/DQlMq+0
4kQsM9UiwDTFiQG1crK0tBJr9DT9/wG1LjkJNbaNbzTmcfcxDa+pM7vrNDQmRoUz
KkobNWrJJzQQyqI1/dYwNE72hTUbroo18oCttJT7JDV6f/W02cOWtG1ijrTGr5m0
bRAjtfouwLTlSU60eojRtJB5P7VFGYM0msT1siWfTTUhuTQ1qxowNUgdjzVjY2A1
VjwXNcB6aDX2d7s0fl6+NC4c7jStwp+0rVxTNR2247RgmoY0RZYBtKpTPLWUgrAz
eLIYtdqDkTSnW66z/cBas+Bnt7O9GJg0wCBVMrtACDXczS009RCcM2gVsbRDFnw0
BmKps9gQQ7R97pO073kwtQU+uTTk/wy03etCs+PsijT7iGgzbqELtYbKILPn0RG0
uCdPNLHbHDWazhc1irfVsxPguDMib8K0blJdNJUExrQLmbGz4rgctbNvCzSbqkQ0
yMxINb3wazSCOqE0QKuitGPzYjTOrfSzCs2GszWhu7MgGdIzrEWptOgWEzUkghe0
vWT8Mrd1JTQ+8AU0w0v3sv3JGjWeNBs1E7RINaAlaTXx6AQ1UmC8NYOzBDUAK3Q0
fl7AtAyFADRSfhq0ZuoQNVP++DTwlyAyqoQDNJG4szM+4Gm0k5UttToolLTmR66y
5fWztBJGnLSxz7K0uoZMNW2qfbR6GBw1dVMItX2YNbRjkLQzmEc3tIxdGDU3K4S1
EwbvNAiZPLW3pps0TqYWM8PBgLIGw8a0SySas9DlXLWCRM40gqH6tF4NLjUtLni0
gJuHNKYnjrPuOKe0umVjNIOZR7SVeKAzyryatDZSkrMwjx+0/XVbszhj07QzEBQ0
jFwqtShsKzQgfYi0qna5s0awULSzq/0y08kqtf1ZEDMCQRi19u4/tG4GD7Xg7x61
dsPZtAuPo7Swf440uJt6tMVlTbQz40S0iu1atdLwiLQ2uEi1EEKbM4eCFrTbvAy0
avxHtErNB7WBIoi08FQAtbjfx7RIjQ81W0AMNMPx3TQDXRq0I1oCNOsghjM+zZc0
PTQutI1ww7N6BMe0rqCfs9avRbPABOix6mEItT2nhLKa47a0p6giNUKTxDNpmaQ0
w+UdsvWVeLOejKo0GjvWso1mQzWwanq04myZNFbvI7Wf4cU0FiagspQEmjSTgaY0
Br/tsyi2sjRoXdezINiuM8ZE/DTWetIyy+rdNMoEuLMbCZm0uoUwNCbCsrHe7K80
AnmTM2J4CTQUc5AzCzF7NNZLrTP0KZg0pjQRtViQAbV7ZOO0mhhBtbJIq7RGYSW0
wv1ItGX0KLWlYJ20cunKtK24wbOWGMgzFt09tCPUZbRFq6KzCqeUM2TyJjUEqzO0
RoDUNBVqIrWrLUmzZsc2s1gxDDMiekQ1dmc5NRWkiTUAJ/AzdogNNEKiHbR5qKi0
fkMDNFr/zDP9xZs0ViBItHNGjDS4x92zMypVMxZBqbQKEHs0AMRNtNrfKjQaFOs0
TSaNM9pkATW9xn80AhoZNP4V6TQ8Vpy0UBzXNLutwbTmyXc0DdbdsoqR7TMG0Ta1
UmijtLqZA7XJpKK01lS0tE4PrTRrKdszBeV+NVD2CzWskw811aTqNDO+ujPqXLk0
9TlztKpKvjNwh/g0wLnQswjx6TQZ3Ai0UgSds9Wd7rNSuAS0iQQEtGgtkrTyb9U0
wE5yM/iNlTR2tQY02li2sz2uPDVu1r60HrwJNc4F/LNNTIC0jiwzNO6ePLVq9jG0
IpirtPrJxzJgASIzk9KVNKaBTjTmP1c0MKzys2ogGbOLpnC0ZSz6s3AtvLSafLgz
/QWhswCdTzJWO1K0nfCGs7nGm7MAWSwz03hdtOXoFTWtEAc1c/geNcNIaDTyFMo0
5SZqNCGsQDWQp/w0yh+NMgsYVzXDwPG0bqYCNKBbnrPDXMc0GMhbtD2YMjRPt7Oz
KhUgswNx+DJdCAO0KNGONFJVlrRAUYA1CxeGswI5OjNdFU80Otxds/ufKLT4QyU0
lHa6tIBL1rPTdI6zvwUStCJLATUKOJyzuo3cNPgswrTw24+0MAPEtF6oALTeKZQ0
oimYNGsj2zKac0Y1x6oJNSmUMjWBAY00Vk+RsvWcKrOr3n4zmI8ANXnzmrNNtX40
VmsrtdCu6LN1P/sz+F88NAk8gzQevoM0u9u0NHK+PjX2xNgzmjTTNG6LQLT7ZbQ0
IHogtErZj7Sa/6G0oJgwtQh50bRe0I20npqXs+qQijRKRxW0apK0NL7hwjTeSRKz
dA4HNcyevDS+8Ys1o/qHNIJKATWS3Tm1blbSNDMSs7SwD200o54cNFO1YzTF2RU0
tXMKNOp2FDR2v0Q0q68sNEBjXTO2xe40iIWnNKxWnDQjXdAy2k3TMprlirQ1W++z
rmkxtFMfl7QooNC0UsYftQeWOjSIqZq06nodNX0P9rP2z780dob0ND74RDQZpZg0
/iuQNEqk5rSqn8w00pGitHOdpDNT1Jqy3/8zNHr9DzWYZBo0qvtjNO1psjRWcDu0
prraNA5TmbTTIogzGo1os4tmArRGqVg0cGiNsjvyKjRzUxM0awCrMkBcLjQ4xdMz
Wsazs86dIzRjfoqz2x42s+p597Rz9g4y+svpMwtKGDT+00I1AEATspC2T7QevrO0
wqf4s018UTPbvlq0bczvNHVU8rPwvhs0ztHJM90NBLMDTEQ06OsSNOb2BjRF8YMz
j5QbNHYN+jJaNpyzojvkM0YE9DPwJGg0XYzkM4hi/bNva8AzzuUltB1P2zPSUUy0
yPPKtCVZojPpm6q0tGw6M00OiLNZeqS0hkMDNZMNPbMzs5c00pYLtP2+LbTKnbC0
7e/hM6viNbSYBho01PGOtGq7OrOgjJI0mBsutX4hDjRumua0EDG0s4gc4bQOJIcz
zkUXtcACSzRqXYu0y9RRs85QLrNg0Uaz9bKksTIzzjMrvB6zYjKHMw05S7PmwZyz
UqhYs+MMajTx9LMzGumUM56FrbLKqf2yKjIktJfElTTQ+YY0ZfTyNHmxmTPDscW0
qPFhtMoVubMS1ey0MgceNK4vW7PuJRG03jzAtN+hA7U+p0S0PfP3NLBEQTOqeuQ0
gGSrNK75N7S9jOQ0tO+HtC42i7QGRH2z0y1+tTQoqrQbEqy0Ulxtsw2WX7T4elKz
SApatG1xEzNOlTIzeg1ntDlpILTKoda0at6cM/O7hbSpOBm0+kKus1h/hrTQ7oS0
NuQdtPuuXLS4LKQzluTbs6F3njRG0fO0tU9wtAojj7Nn10i1Pc+VNKoLtLNt3tYy
wNe7M7ZZ4rQgEVAzYJvBtCu7FzQzIwOxPLeTsw2bo7P/a4wzUMWctHMoFjUzqDE0
LXVPNWoTaTOjELg00V65s9guibSa/rO0w7TDs6bNRjOUUsw0u0TLNK7aYzQw6sc0
9hNmM95v3DRzlmIyOJW+tJpvHzCYV960DirOtKvXW7Rbw/20zsYBtAUdM7SWekI0
Y6V7NNLyszTbj1mzgPkWM01JrjJ609I0jf/YNFYWKTXx0y00INWusb5PTDO2WNq0
wNtsNDgc27T2QfQ0BgRVs537djOS1g40AyllNAeGxjN/QLAz3sV5NLtQgjQaBRUy
PaTlOAAAAACducQ5XcIIuoIhPDomA9C5VrCcOLBG3jn6ahO4mLeoOeV38DlKx3U5
770eOiph8Tnr9VO6wrAPOYK8nroVIPy5YlRDuq7V1blNQy+5rmYCuY6jDrkaLmE3
gIAct3rolTgabvi4JlkhOEYmuTeqaEi43RGmOHNXoDnL9oQ6YNrrOdL2HTmJUES5
Kqj3uJMIbLfyzDE5IM8VOVO12Dne4Us5xJsMOtIQMjv5gKO5ChieO3P8kbtseKg7
/j5MvDYzHDz96VK8kBDpO46f/btT7l0745Kmu/ZZxjoTF1G7hkRkOPU+Q7oXkBg5
iZmluVNJ2jg4wpi57TNfOfrVmLkWtHM5kItJuSsW9zgWblW4s02DOHY+MrhF5Jw3
kkb5uHrtJ7gLwFG41Y5+N/a7XrkLERK4OqUCuThhjzhtMSe4VjCTt3+3kriDPuu4
Ylumt1VYzLg66Gq3Tvq6tvLLzbYyl5Q30rZ7uCK9JrjiD6W4AstguNHQqjdmnhwz
llwzN6IZQLgg2362wLW8tjvJwbjVuMC3UMZyuJ2gAbgl2VO4xbCat0jKLbgbHoW4
mqzFt0WqXDdwENu3H17CONghW7eDeOY3HeQvONa6QLgDhqM4hreXt53LUjf/ZzY4
3+gAuBhMiDjTREi2GDxbOFmZBTisKwQ4RyA5ODKwgDeFHQs52jnEuHATFznjOZC4
YkH2NjOCTbhtoUe14AsTt80SUzcCFrU3r5qNNyLV1zYyWjc4Blxvt7VWNjjORpk4
dbBMuDT0njhuXLA3GhzJOQNEaTlSx7I503/8NyAtm7jnEae40J4oucYfhrgrse43
pt+RtyoDBjhmyfa4EMTstoiTs7hNXl04KmKyuXCc7bk4ZY+6StA0u0OefbqICvW6
dkY9OTXQ1blWD1U4UrPgucbTJDrOxqO5fiwbOmyslDlQZYQ4ExdyOCXneDimB7K3
gtc3OCjO5DcZQya4pmyWN9Pr0raufHY2alX0NT2SeLdtvCO2mg5styXvdbcyy3M3
5YpaNuYOorcdmNY2izW4tuPuVTezR4I4cPF2t3Z2zjcd4BS3K7kqt4FXkTan9g24
qcOFt26wKrfeIdu3qqpQtwMK9bflm/a38IljN6NmsrYsnEK2NrhbNxI9rbe2lbk3
gA3it/0IHzge0863Ob4aOMuKBbZsXo62YaCktwc+IzcOqC02vpnmtkAuVbZYHTe3
Vu07tdHlubZFvZe3atPONciau7eKCBS3aKYmuNu7ibeWsP+3aDsBuI6qM7i2IRu4
FsAdNc16ijQiR543HcOttl0exDeA5Nk2O0GZNgIepTeKrj83Gn3INVpiB7cxVyA3
IC6BNppT1LaaYSM4BhUMuMr+3zYFqoi4Ajost90iF7gzwgo4/8U5t/3cVbaqpWq3
LqsFuFq1EbiSgO23U5NcNw71mLdBSoo4UEHytxZ8xDgtb4U30gSDt5cUnLdq2bq4
CXMpuMJy1Lh1aUa48xgouF0jFrZGOpa4laxIOJqFCzjzddC2xvhROMERkrizPum1
jdfoN22mL7jNzs44BY/iuBsvirjI9Vy5nqQauMV7YrjyZOi4EC1duASPyTjBLUq5
kyeLOeXHwzkuh4I5frCLOljsLboQi7Y7AEa+N9J5izsr+Jo4J64eu+bERzplk4G6
mUoJOh4kfDggPW+5crrZObZnl7kw4CM6um6puZ25izlmURW5jlbAt5v1irhWWnQ4
cz8tOJGAQDhyKJc4IJ8sNisgfrnO1cy4yohSuL8xwDhY64Q4EzqgN7J/BrY+Mjs4
zn0ruIIiijiOIL63OGK7OLOj47c2T/g30sp/N8WIgzjG8cA3AlFwOHzVErhSViw4
6nkJuWKwa7ds+kK4NTkLuJhuGDj4t804fo3Ltrs2fjg7r/S3am8AOEFNCTi1kBo4
yulFOEFBmDjq1264LUTTOOa+Prddx6c3tNDFuG4fijg9Rqu3ldn0N21xaTeqdkG4
hHGOuAVjgbiiUxC4ZquJtjPH8LITqRG3zF5IuIRZI7hAL4245vEFuA+dqLbJ7aU4
rfTJODYjrDfqLiG49Ws5uBob6Tgd+bq4jo+aONrAIjYIW6c4GSa8OFDjXTgy4Wy5
GIT0OV0YLjmY+Kw5Nd62OWb5czjgH9A5NVw4O1WJ3ToN1Fo7NqFgOp6oejlI1LW5
wPEWt9YbczhyETI4Q+SOuY281rj5iZC4Mtf3twWOeDiDpDQ3M8aluEqSLLhm8Cm5
XYrvtws1irh6DCC4/nVLt8YZ5rf1mbG35gv3Nq3v1TeAVqm1soQCt0NimbfqomY3
mmIPuJNElTc9m763ttlUOJIIZLi9kTg23cyFtda1hrebvzk4dgHjt/5QiDfVeRw3
pXENNyLMlzfgnDM3JcuXN02LBTf+dr43wO/FNZYoWTfNEm40oBHztgWtKzaIG0e3
bjeONmaV8TXgpQY3YpUZt3Y5i7XZ8TG2+0AktzTdmLZwzne3ZSGPtgY1BLZ+HA63
4KhJtg0g1LYmHxA2MubGNUZxjDVLqVs21rF+tR0Dkza6a7w1zSsEt4+lpDZlJoe1
lvoENuBhAzc1Trk23d/MtnJzuTZiu5S34AAONhbWUbeW2nK2yDMPNlE9k7arxAS1
0Gz8NVpQHzZipOs2M2gENsLn8zbFEeI1jkYrNkRCwDY4/N22pXLOtDNJkba7D0m2
UNDAttgd6rU2NIa2d/ucNoTXhrVdX/M2Qrx9Nmz+KDeluQk2i+pKNn4oAzbTq0W2
Sh3GNOdkLra2Vr02Tqnltb4csTZAJAW2Pk1ItsA4+bWtxl62U0TpNHP+Vra+tk62
U81BNCObbLYO4wk2WIL6NSp+wbUzxSg2k0kdNttwdLZm5R60sLRztaRqtTWdPKI1
zU0VNMH7tTWliti1pU9DNtVe+DQ5CEc2YJ/XNYMdizYejZC1KpyjNt1psja4gAi2
7E8CN0zAxrbelea1ZnX5NYchkLVgliw2rulftu0oP7T6E3G1p0aAtqp+TTb+Y0a2
YqKgteazyjaoBuy25pw0NkaGBbb0f7y26LCdNmDbrLNWy9m1xs0INg9CC7ZiYIA1
0DmXtCXA8DXwEB82JmXiNfI6TzbatDO1BnEVNZxwPDZogYm1aF81NpqJyjAytQ02
HRcPNk0c8jXGXBk0XaN1tDs92zVoWSU05t/HtZI8vbWkmhG2sMoatgJ8LLZnN5m2
Cj1xtieqgDQN0eYzLcAoNBb2xTQ9jSo2+luyNOWGCTfd3AO2hTw4N07S1bZLJJQ3
rT3tNsPu/DT6kEE27x0rNhYGmTQ4YRc1bgottqqsMTYuPLO2eGrVNGpav7VNM6E2
MHZXtZEoizWuU001gCfptPwaMLVtVdU1DYmes0gSlrXoqEU0PpqhtYYJPjZNMf6z
GqG0sxKVRrYDshS2GmmhM5oePTUMtKc1t6eDNVV0szat0tY1n6wfNgrnhDRwcww2
P3gaNpaOMTYGBxg1cdqOtTk2FraamKgzQwS6taLdXLWIsfQ1n/A0Nrte8rVOIS41
pb2Htc0GZ7O+qra0EbKFtkXKTzMluRy29ZmHtXK4l7Xhuw62wCVgM+DqL7bVDm22
936Dtu0iJLYtG8MxUF9Ctp1LrzTGuUS1ZowLtuv/kTSNBgm1TZzeNYScvjV7a/I1
Jq9etQW6lTV3PxG27j+OtUVtFzUuveu0avUBNkISkDXNH+Q1nkyDNjJDVzZreUo2
HVPUNNZBz7SSgry00tHMNNAQ8jXmAuU1kl8BNvOLs7URrqw2sdEBtw27PrUC1sO2
PWYNNhqkELUarFw1ALJrtI3rnbVasxQ1mpQ/NDPMVjZa1YK12ri4tWabQrZdWSI1
YIatsjU0MjbZdIg1DVMQNrrV1TUxyQc2jqUVNY49b7WGaMq1dmkcNQgSabaW10Y2
RPzBtf8tNbUeZpS0jUAftqKlODUITG81Rk3XNXrOoDW+Uh82jgqztVpAdjU6lEm1
aDUmtF7wnDUXBcI1qnkHtvXCjrV7rFy26qU2tpLE9LWTV1a13bbYtLSKuDVHbrQ1
GrrHNaN6DbUansc1T1AWtfomZLW6EGw08oK7tDryAbXhTQG2muUCtnUKFLYdBVW2
DEC/NOYgbbUCUeE1U08BtPGHPTUuMK+0MNmrNaJwE7VWYAQ2U3Ivto0qBLU8ZLy2
6kwLtnAjCLa9fZMzEFeWM9rm5zSQsf40QHUitaY4fzQN1lI13etyNEuOijRSqa60
JQtmNcZG3LWtuB007Q5RNJ9eCzZgRpA1tQtutcB9q7ZjD+A1D6SkthszCzbQPeu0
84uHM0u6VbbmoEy2CNKStkL2RzbQ8iG2uKQhNnBeIrYzaAc1XRRyNS11izSeBl41
UlistDCFljS9Y3i1XupZtlZ4/TQM76m1U34HNZ4tjjWNBeu13tC5NCaQ9LVO+H81
1xYwtVKaETX6xsq1uDtNteYT+bIA2ckzDBI8NOlWmrUW95S1kGWXtnoksrXVNR62
qlbItdDO8rNDZwm14c28NRpzpzPdlp81K2ShNXvGljXCLBU1TKIHtSjDjTQCxR22
+W6VNT9qgbUu/Je12KigNe2PWrRuR081eq6DtUIqvbU985a1H57FtXqVXrRHwAq1
JpfnNHfRIzW9ubG1CySXNYrfUbUY6g61q2iYtdYOLbYRtiU0yDwXtshghTVg4kY1
WDH4Nf+EBbYTB8I1Pr2utHLE6DUzTF41+LhCNWZaE7USxpA1otaENRR5sTTG5bi1
2+cNNaDeFbZqTIA18phONcMcobQXBr61fhMetYMnjrO5oaK1s7zPNWhj/rVS82w1
AkE5tfa69LT9+jm146kPtY3R6zJC1WY1KMEktVOHQTX1Jt+1QElStDiYXbTNwAyx
KC/dNRrG2rSUZic2riADtVl3ATbVa041i8WLNYkyMjQ2oZI1E8bTtZaFIrVGI9gz
mu9YNEydkLXeNcM0PkcYtYaAD7STuzwzqJGbM/LI8bTmEn00vX4QNRCFXTNKi1S0
72coNaqQf7S7D0W1cNlKtcBN0zPPZYs0uHLWNZBwoTURR700KycGNKiIhrVyPJ20
NUmWNJCGQTTABE20StNhNa4/AzUp+TM2MKt1NVArXTZzm++0jTe1NQaKqjTIm9w1
i5RTNWDm9jUqwOC0ZpE/NWLhFrVGqwy1+AKds7bArTP3bZG15hfxtJHjj7XjEqoz
WJphtZXejTXlGm614jV8tRC+vDNTuH+10qWys4aY6TMJaAK1wviGtCbcyLOaL+q0
C9yctJC7I7SidZG0Gn/hND8WybRzYfqzOsXvtbBN/DQNNVu18yUKtSyAhTTAQ1C1
O7ORNXRzgbVJGr+0/fooNfJcp7RUhyW1e+MuNd9aCLbIjFs1OnXotO61izXF9xq1
UHF0NLYUFzXwAti0G4rENcj+CDWlngs2i80FtWhbLLUKB5+1BN6otId/kjWetcA1
oDS5NY0WqbOij5S0SUyWtY08u7Uz+KCzclGYtCZC1TQwjG+0NqFtNdxShDQWCCk1
D50JsyqK2jXTbnu0ShCCNToYv7V4ivM0WtdLsv2407TlTW41U34atJ0k1DXG9Dm1
EIlrNaXFR7V2CRq0Fq7VtSAx/bUtDKY1837itCYw/TU+3mM1JS5PNEDJWDRM5Bi1
j6WLNaM97rSg63S1gLDGtEToF7bWH6u1w+bftQLqYjbyyZS1nk1FNtJ7trU4sAE1
c5UoMnMe2zVWXga1AvQgtaPPSjTonmS1Y2ohNWCL6bKOIBy1w/bbNE1qTTNNRhy1
iosmNVhNybO708U1buHKtQzpoDXoaCC1YdUXteHBLjXox5y0Wr1ktJ4ayTMlbGC1
pb2jNHUaYzUdVfY0Y03ANE3CPzTAEDU0QE/8tO0FB7WuNBm0K+aaNGCmcDRGGmk1
Uag8tUApkjUiLAi1hkoENEqG3LVwImq1UinOtQJdDrYzXnWyxaPNtZsU3DQ2AZUz
5jSNNPt/GLUiObw0sD1ftboiuDQmYl61JNcaNnaQbTTNhsc16THGNGJLlTSvYQW1
/4hDNIi9WbQ1GQq1Zt1ENT4pQDPuf0w0Qnb/NTPavTVeQ9o1NrfDNIB1+zQztVgy
GJLxtDLhnzXIRca1C7gBNsYkibRkhz01L1Q5tcKzFbUb2YG1EJPOtMYnrbXOpFO0
KMZYtBbq8rQG/V81beo0NOzgvrTaSXO0UijStRO/XLUVsMm1dCc6tQBbvzQu9nO1
0vl8NcPg/rUG5Oi07qCxtRsox7RKzQe1YDBdNW6GtDS613M1MIpTtYa29TRxMTC1
I7ZlNWg8EjVlPEU1+G1qNSMhnzSAoeI06uPSs14r5bRare201nmyNODM37U9P++z
KgoetR0K5DMmWtK0LRUttRbxNzU2aEK1xt6TNW1OIrNI9uc0SppRNZpaA7GVK+yz
Wjp1tYLZoDS9hrA0M1kztAMRNjXNGogx9r0mNcKiQzWS7UU1SJxmNan9GLMu8fOz
cmDttULRXbWbjKG1M8gzM3qNETR1myk1sjJ0tUamArVmaeu1eoLQtbRWhbW2/Y21
fmZ4taWwFTUNgZ21mAx3NaJNmrWWaEU1Pwm+tM0bgLTQ3FI0emsktPizMDWwx3U0
QgOMNFXdmjSCQ4a1WpQPNaZclrUN5/4yTmZstQBc+rId2lq18y9ctXY+ALRFr6y0
pNECNZJJ/zTGnMO1jE+ZNBxRgzSa6GY1wJG1sxWsJLVu6h816EokNWXxSzXVwH41
PQHhNB3BPDWlili14uCeNHJTn7SLgPE0rCQdtab83TOmPbW1s4meNFLGwjT2z2e0
QnOHNSBakrVW1vU0lvR2tSbXjrOPH5u0X4kwNGjgwrTTHO20dd7MtNpMQLVNHlWy
usZotRprIjUCjF61MNZotYW6h7V9Ld20smhNtagFHDR7Cte05vaLspOiZjWxGQK0
uYAENbUy2LRpeB42AIsuM5uB3zXSZxe05tJkNHQ3jrV9DBIz0MfqtP4GYjQ6GtI0
a4IctEO1srTvaBG1XoOTNMgo47Py9Ti1whuqtNQ+H7R+nhE0C4QXNfSggTTCRdc0
peuQNFsJ5jM7+o60MvlDtPN3VLVXRy80xQzotMNAaLUQfdOzxNmOtbPIdrQKTBe1
5kotNbpZGjJ4CX21aweYNAbg87QmHSC1Ld9esnB917S7rTs0uwsGtYpjCzMmKRa0
0L/ptA24ebIQNJCzbWenNEOWcjSiTA21z0mQNLJOurT20Cg04Os8tR6xB7QoAIi0
o3uptNp6v7MCflM1AwT2tNr2ITVr/Am1T7akNEqAaLVqkco0piK3tDaJIjOC8oY1
wseytNa04jSVRIc0akY4NJKnITWGEqa0RqK7s7J1Y7QIg2c0qtiINFrVjrSzuH8z
Gi2/tJoMOjJ6Mluz3RU2NAAexLTnwAi1aJSTtVp/SLUGxSe0VplOtBqo+DSb9FA1
dM0vNY4LKzV9uDE1u6Z2tIJUQzTOaDW06xWCNBYVOTVe0YA1wjbFNKZF0rMaBlc1
LVRZM+pGhDXFXFY1JfXItHyOoDNWUGW1MmwMNShYvLXAIYWykiL7MtJ5xzTjtJU0
AT8LtViTnLOVtFm0MrhgNNNoVDV+3Yk0zMqmNUgpX7R1qMo0quSLs+rBVLXs5Bg0
c98mtRJjqTQi6bK0/qcPtSY+prMAefGxAFEFskI+ELRjnfo0kreUtdXmhjT6FXm1
L4MttI3JhLQF1Bu1O4aDtVk4vbQextK1do2MNLcyELW1mpw0NxQANUYLZjROCXU0
3mfxtFyYQDQwUk605j6+tAZ8kjR0Vjq0gTIQNUs6RrKYxAy1eLJCtJgZgLRaFMuz
MzX5NEwWizSNo8izZnaXsBjeWLW9duC0cvFBNP0+6LOAP/g08mwDtTpZMLXUlzo1
552uNJ6udrQAevKzJQzctLPbgDQYOkM1YJjTNf1UorT9Tb20MFW5tGHpnLSGe/Q0
LpuBNZY8MDWsAYM1mDkBtTuh0TSdAwW1tRo2tOk0gDRqtQ617WdgtcMgLjQGbRG1
bfaNNIWaz7QmlnSzVggotY223LRAuQW0Gih+skbXB7NFwwQ16GMpNf1I4bSj5KM0
nt+EtMaxvLNKvII087whs207wbE43pw0aNcbNVKVurS79zA1Nt5JNU0M0DV2HqA0
0dqvNVLCtjRGS2g1liGnM95Q6zVxmI+zts0TNQ6Ur7QixTy0neQ9NP/IArV4rcc0
YPfutA3ijjMKrVq1qZQAtPqBjDM/Dj617kvyNHv5MLVTEQIz4GrytP4gDjRCJ7W0
Qh8qtB7AFrVilFszbbjSs5M997OnybazRlYUteNU0zNcRAI1qLisNCZ8YjUIuR41
qgMLtMVIBjVPLiI1AtSDtNU9mzTju1o1mpY8NYMpNDWL0AW0hh/OtNBE1bSbXhe1
gTAwNI70HjXVRLG0kggjtFPVkzS+tZm15lzNNFGHIzXogTY1u7GVNQFaBDTyVDk1
EW6QtO+KErW7Fme0ACJLseb187PwxWw1Vrr8NBEXqTUrzm41dvGUNX0ip7TDOlA0
YFCnM3UhnrTuJBS12EUEtTaMOrVWyzszUA3NtJOSWTRjDpIzwrIeNLvXljOQWIEz
9gScMx6YHjXexm80TiiKs97jgDRFy180E/pKtBXi9jS9Ekw0AsgPNVOXd7Rik0S0
QMSINLKIyTMmarsyckuTtDDN2LR8SUW0cjuxMnN5sjNSAIC0eAbxtCQovrT2w0y0
g63dtOBL4DMdoFi0h/MBtcNajDQz3Ce16FOrtHjlq7SDIuOzzXFqtLaUTjXOOCiz
q0w4NOS6JTXMGI61B1qONXtjHrXjTgA1jRqysxZo1bN2XzQznTqENEhnELTaTiGy
NZ/dNJTSu7QFL/Oy1lTJs4YvpjQlt+60RuctNXIPq7UmolA1ZuKgtfBjaTVKZ9C0
q0UbNZIYoTSgMby0JpuENHwktbSe5BQ1AIc5tQWuVTRSC8GzdouMNOZxYTTzu40z
45HaNPQFlLSjvFu0ZrcQs4MSKrPAIa60Giyusgb96LRi7gM1O1sitatHG7RA8au0
6/hXNFJ6MLQAtFg1w5rotcuwgrQaEGG1ra5wtZ4sCrXgMHu03Zh3tK6yvTQrRVKz
/gq+tA115zOqIsY0DYi6M/LWojLEIbiz2n6stMA8CDT7Tz21Dc8wNfIARbUdnGY1
+irPtPYcsjRdKrqzUrOPtLhT8TSjzBO1euQdNbAo9rTmz1e0aj4WNVLKgLQjLos0
fiJetJiqvDQNg30yoIAVtfLn+TQ5DkS1C8gBNNidmrSjMCmzBurftAdLIrVqUOs0
oD6jMhXpRDUQbAk1zic2NbJSGzWTlCy1SyheNBEphrVHxoO0uFPnMx0odDPqS7o0
soCWNDqc/TN25B21svqqs87DNbWLQNi0Lvz4s5koqzOQeOw0zqBbNGCfPDVd9SM0
QXyutEx9uzVDjle1bklINTUkrDNN7sM0tgcTNZ61jjUOB2w03t0ANatQ6TPwL/Q0
JnonMt0AJDUC9Ym0FJMUM2vc/zRgg14z8AsJNRqAPzSTVR60DUiCskW1izRSxgm1
nLYHNXo7kzVFwEG1kV1JNcAgzrQOka60to/UNC2f7zSjyMCzUri5NNkKurQNfiW0
8o7DNHRyijObRQe0tXJ6tRuUtLTa2Lu1Y8bTtLHdBrVYWTE0bmpwtaLTQTW7phM1
5fEhNUNIqjSC4BY11oMJtGZ/mTOWl6W0du6CtA6zN7Qe4080YJFcM7rhYTSQQmY0
zYaCNMGdG7TCLtS0aLJ+NHxrJjRONIW0NfLrNMZLJTOSpmYzTmQONMPsyTRHgS60
nqzaNHTtnDRuKxo05NzCtKNqvLS6u+U0qflKswihNDUI14s0fd53s4b2bLQWMzC1
wB6PM4ufNTQSqxy0qD5osxisGrUGFEO0E32atELleLRvt5u0ztjRMxPaKLUyWp8z
E6ZXs6O2QTKmOzgz0CaTtROUGTR9OUC13Xd2M3xlHrRrr2w1oANdtT1MQDXqPYO1
97iRND6BHbX4ZC+0Y7gmtCuKy7MqJGM1YH5qs0IrkzSyzDa0zjXaNFw4NjWGKVo0
u453NQ/XhjOyjX80fN4WNCC3JzQKomw0vrjFtCkDC7VL4m60Nph+tQvMnjSmPwg1
AJBhNXWBSDXYZmY0mKe5tJvXKzW2jDk0nQmjM5QvCDUjzxs0KUuZNDZsSzW9j3M1
zf9vtOwhKjVxhpG0zVH/tNvHI7NGMhW1APrkNEaDorNGBwA14JvptGDq+bQPhig1
Lnnzs4ZZGDRK6iG0i88btQ4VEbXPRES0cRoDtTbJOzXtFoczC48UNRhzgjI+c+o0
8/0jtMDMx7RFy+s0XantsrLXcjVus6006NiRNDJYRDRrLMS0dr/UtAOG8jQolWQz
g4ZaNCo4trOtVMU0tu52tGMW+7QtliWzZS51Mybev7OAHwSzlYGXtIaH2DMmjkC0
nsLJNCCl8rRWK7SzUoCvNLY/YzPSFgA1giMsNQU7OjVqz5YzoakHNcL+h7QFhGG0
wUmKsz+EqTTUtEE0tjtVNHu+CLVdBZc0jMmatZ5oWzQoWFq1nqtQtee2g7XRj7W0
uo5ltIwqKjT7Ka0zwIJjs11XVDSoKe00Anu0NBYUCTX6IOk0itJWNCpqG7SgzjEz
G+TotHFWEbQ2dlizoAWtNIDL6DMzs1QyZcyDtGiYaLUiEyS0FourtHT1GTUyRSa1
QCzTM7KxxzO9VyWzw9wOtb6RurRXBAA16mFZsjrCeDTjpXC07qGhNGMlpjNpyYe0
RltjNe3D17SgusKzRlcQtF5zIbOTLtOz1kOWtAqrGrQ+pLIz5YgLNGqrizTfXCo0
QreItE2wwjIrJhs1s5LGMhoaQ7TCskezZ1EdtQ55j7T99EizYu+wNFI6mTR+Mo01
4NNwNHqxrLJHXwy0WcGTtDBZmbRgq7YzLXH7NMMMWTQYX4g0xuWns5K2S7TbU+80
wrZCs3ebADVW1jy0hpOFsfJjxLMKbqU0SHketFWcQDT2/fqzKtFgNCa82jPQroo0
GpkJs55oBLRdP4AyphwMtOq6DTXIAs4zKJI/NE3JRbVBlEk1gJL9s1vnhjWaAwOz
R92FtOimnrQGLiw0Po4tNABLKDQZDxK0iTmWtDPcxTLgI8y0y4b4NK01gLRaUFw0
CkZ9NLZhjDNzo9uyxAiJtWhRbTTN04q0OD7ZNE8MQTWDMuA0icGVNMCrezQdHNW0
mv2lNNhjvrPqDlc08DjdtH6SDrPiCqK08HHrs9X5dDQb+xY0ZllOMVpPXLTmjLQ0
bvwKtYZbpzNFZ1a1BrP1s8i2/bTeYSO0MLyONCVCFLOdbaM0Pw8TNXaterSafGo0
OwbhtKh2EbV9IFa1lkSntH2CLzTaG700SrrgNGrKHLRUIIE0xqdSNRot5rQWpWQ0
/eYWtP3dXTSDdpmyWii/NNoQa7PGTgs08qxvNEp5o7S21/80GtsdtIDU7jQTIRu0
JmWbNJPCObR6udMym7MRNFp5srS4qby0dmNisy1qX7ROOzezaKIxNJgVtrQO4sgy
g5T/s43eZjIt4dU07UZ6swgRkzPfOR+0zV4KNZ2SWTRxDy81SFWytDqf7jQtapW1
haLBNIOh8rT7N/60R3y9NGFLwrWq4vSzmAhetXZajbQwhoYzTXl0tYefBjRjWA21
Ur0VNG5+wDP6b6M0wEq1NG3UcjOYyeM0VPRGtCaquzSLdTE0ADX4NBpqo7FVBYWz
kDmvtHKpFDV+cZm02bOkNOLDrbSEfbIzrtWqsiJUejOPsYs0mFBetJB6dzVlZnS0
s4d1NTjuebUugwE13uJOs/aRELQyTwq08gwstN0wJLX9KEi0ZvTEtBPW+bON6c8y
3eKHNKKjJ7XOune1VcgCtSOVUrXg5Cm1zaQms+OxTbSdmZK0ago5tK5+UrQ7wRs1
sPOHs1kxwzTbBUcz/UKJtIpMnrTD7nm0vXyYsrSzETXefa00AioaM85QIDSzwriy
Y6HEseVVTzREj4m0PirIM07k/rTOpgK0vcKBtKJ317JqRzS03UxzNPqc9rQSf460
+uhRtViTh7Vacrm04oE/NFImE7U2/4Q0TQThtEBVlTMQide0Plj0swqJ57QKdMC0
XicktTWtvbS7JLO0wBUvtL4LurSLkR61rSaXMvF9yrQFN+60FXYVNUA0ZDPas4w0
EHaANLpAWTRSrhM0ze3VsMhBMTXwHd+yNwUNNRv8k7S2ji8zyiZlNOXLILVqjDc0
+aI4tfOz5TTsMxq0m+3vMoaqTzSgcWe0tT8oNTfZo7RzqfM0+3c3NO+LuLSQ4nM0
8rAVs7WYxrTOnPq0XUp+tIn4QbXiSbs0Bsp/tFpJ/TLl2SO0SnrbNJ0heDQ2hAo0
hnF+NGju4bSmwis0CvSVtCB9SjSKd0U0iytgNB59Q7N7CFC0cZyWtKaDgbTzm1W1
QHjSMzqiErXJ30Azajjlso3ZYLSIPA40jsRus2mjhTTrNGc0YgYRNYU1djR96J40
5Xyes7AKFTRbgGm0NbFwNK+3ujQo4gczMoYaNI4U0bRNM72zsuw0s0OV0LNeZLE0
oOryM2uPD7THJ5Q0CoiftBbTJjTfT7O0suOyNChfGrXuQDE0C/HQs9PjoLMYmXIz
IjNwtP5kizPTNYKz1OaFNNxEnDR2Loa0xcNJNDLuRbQANm40TftPtKPKOrSWar40
wvpvNMLiITUy2ia1+jkTNTOW+LQosG00czBwtPNWwDJ4M5S0Omszs2AYwzHG4sIz
AypXNDYKr7Op1Ycznn0PtPjNRjMtnNm0mUWaNOgu6LNSstszOGj7s498CzSavKEz
/p4QswERxjRq6HcyxTBdtCRmCjWGJagzUyjts/YvnjRv0QA0o91BNO0Pz7TY5ekz
7enUtDP+GbTVVw618yrwMkCYEbUr+180pvENtUvLQTSrbPa05e1htJb83TPWkwiy
TUqSNJTfmLMaxyszOMvps/ObPrR7IRq0yphgtEZWlLTGqZU0m2rjtJOM9TMII4wz
49vOsi3HB7Et6Re0EkgetPvCr7TgLMIy+QsCtRTlLTQddYozhD6bNKyfGjW8cr40
hjD+NAJIzDT6TDy1xQR8NBXok7VQ06CzRifptOu3KbVTaPo0pE4NtXKb6DROLQW1
TUBDtBqgvLQQcaCzM6DZspXt6TR2JeEz81W+NIrpajRuU6y0E5+mNMU587QzJ240
okbetMgxjLP+7V+18lzItPoN7rR2vPGzHWAstBUUfDSOwPm0goiBtAA+djMIy+a0
vqccNW38hTRzwZYyDxOvND15yDR2J8e0RcAOtMYFljIArecxsrqLtNU/gTT1Jke0
UABZNEuA6zNgp4Sym6O9NIyJmzSoTro0Lj5YNRqALrSONqc075MztCayDjIbHYa0
EgeLtOCj8TS6XBK0CkYYNYu3NTUWrA80+fovNWMR7zNmUbyyYEL+M+aClLSLK+Ez
g5d/NJeNtTSO7g+0xvrNM6XKq7NlVpm0Sp2TM/avVTOg4Xa0gLgSs/eitTMQ7/yz
+g5ssg6D5rPtRrs0w/eKM0PQNzXmJcK0ffhFNN/kHrTNIIe0g+C0srtk3rSange0
etirskKEgDTdwn6zGglyNMhbXjRaChM0BN2Is3hGTDTl3/OzjcDNMt0bCLP4O+kz
+vrXM3rfTjKw+GY1UL14tCrq0TSTqC00g0HANwAAAABgDCW3mWADOIqKnDnlEKI5
40qiOdtdjjmzArg2QzKdOc18dbhByRU6jvFXuF17TjpFEpS5lrV4OW3G5LdOg1i5
0CCEOT2Wxzc17hY4nqdhOUPTMLnASQk5nUpquAqUoLhyzWG4A6qAuHLhCbmuFpK4
zZjWtdBHFrh3tQk5wxFVuV+CyThqHum4AICrsobdELmraw65ktGPuPUPkTl4oai5
znGMOiA+Yrp2kvU6XKyauY5lhju4gy257vVgPNs8Erq2mXY8NlwZOsV2Ojy0oIA6
YvU6PH0i7bmOmBs81rQxOlP6TDvyHzg6lpMoO70H2LkXPYQ64QEiOSv94DrFuNQ5
QHHnOiat5zmbilE6qj7mOQokzjlcyMg5EzF1Odja/jhh1LA4EFHXuG2VATrt5364
DsKhOX4bEzj/Mo85dnwFOKYxlzlf/hG4iZIBOUUv8ji/Qxs5wu3LOCpp3jhHnqG4
Ur2uOJMIv7aL/hw5MKlZODOdCjnLS6041EoJt9sKLTjq9Wa3/T2TOG51vjiAtJ44
PTgeOQCuSjfmTag4tjoFOAKHi7ijWG83fSk3OKpO57gWURA43VZVuBJNBjcQgom2
ytlbN/xtC7gCs+c3CtuluOjSvjdWpzc4/nC0t0WDCzjhkJy3TT0POGJRP7dge9y3
eEKmN4JAg7dOYr+3yaUktyR+qbgmZQM47jx6uMw4vTieCaK4ZvWvN3obp7c6kBo4
UZ2iN9/ThjhbLu+3yA7MNxTzArhmA+I2/hUOuJAkkDe1v+G3qBZmt7oNUbjuQoe3
pVXKt+02rzeCsE43Na2mOM69eDcHK8c4WyE4N9wesTiVoPo3+1VgOIRyNrelqmQ4
J9+ruJJgSzkC8yG4s6omOdF2nzi6WuM4yiHoNpnXqze01AG4VnfEODRApTerZ+s4
BHCVOENN5zgIQ983jU+kOLbnlzbLMKU4qnc+uNcqFTj4YzE4P9aROCCbhDg6d684
M4JxNlUMhzjGcxm4EPtwOOpo7DdK+/Y4ZbFMOB9GDjhr+vQ308KNNmU6tzfn5xq3
amIJOG5pITiI5wE36EYAOOP/sjfa2mg424kyOG7eHDiEYAM44U0pODNBSzRoHkw3
ojfEN1pGfDjWD8o3I63gN3oJJzgZkRo3s8RiONtp+jdquHM4KfaKNvaEAjfYzro2
bdUPNk1BO7V2fgk4mgl+N+SdjDhm4mU320wMOBbihTaTLLg3JFKLNt6WfDeYejk3
wlYDOEZijzauRD04I2OXt8pXRzjabHu1hO68NqJKoDeab3I3mjN3tG7upje0A6e3
WDxSN67SB7f4mvE3vhUxt21e4jfGqKi1yDmKN6AlBDd75IM3brZ9tnt1cjeRe7M1
RhAHOH2fejQKhnw3TtNttz8mKDePm8C2fD0iN9vGerb9xVE4g0LAt1tylTj6uK+4
UOThNyn9nLjh2562JkU8uOaP7DYDXT64VPouNx3cB7jpDEE4vDvEuP4csjdCM9q3
m77ONlbfVreacAQ3u0LZt74ukTaljB24NePFtu6FIrjKnTg3lukOuFYpVTfG2Pi1
k8PeNii6CbaxmqI2XU9st3pZ+ja3YhG4pur+N7J/g7hAx143xtOSuOU8ejcrIVi4
JXloOLoauLjjXyw4Vs67uI1SLTYgdfW4YKGRtzggZbjACW40LTyXuBzIR7dfeRW5
8o0Rt/umxLgbLQc3tEs4uMajArcHZ4u4cPXWtYboULjYLv41RB2Vt61FsjVK9oi4
TXY0NyzPtrgPlqs3kYANuO1FjjeSEnq4HfXytrZsGbim1RS43OOQuAgBBLgb+YW4
Q7/lt9FTjrcrwr+33trkt5yKybdO++W3HoWVt/CudLhdiqE2mVuHuNVibbeuD1u4
DaYGt4EAOrhG3zO3ZV0QuT5SojZLQwO5DuOLt4aDwLjmPrY0Gxt3uGrE6raC9mq4
aCJht8CX4rj2VLC3C0OauAUMfLc0pre3i/wVuAyGu7e92ry3YG//t0ZOc7W6pPe2
s9Eft5C0+7eAftq0DdJNuBa64bbNl1W4U1qlt/fmPbiwmnq32ZW6t+bSlrUxi4C4
eKEbNyZ8kri74dK3QM9xuM6/Fbgms1C4Zj1atyLCSbhmIem2g9p0uOPAkbegDFC4
07Y7uNkBr7gycZG4Wl3FuBYX8LZVr0W3tRJfNn3/abdTMLa3Hd4VuNInKbdLEce3
M0Xpt/tL/bcuUGi4jnYyuJKKK7jNaaW40vEdthKPVrijugS4NQRruGZPULdNFcy3
TT+Rt7glEbj6vfu3VV2VuAJO4LfiTG+4sDkaN7PnbLjN3+s16ztZuKJZGrjdtpy4
huFCty4pxrfQSDq4iunDuMogs7hAgXi4U8I7uCCw6LfTlwy4wIpSuKoG7re30Dy4
Mik2uFbaSLgxIxW4oDgUuIb2SbjGxni4pgb7tz0Vc7hvcIC3S+IeuKhIRrcqeXy3
hHYKt9Bt17eoiBO32lMruIXFYrfVUHi4eRkytzLWz7cGdry3vSDTt27bgbcVO3K4
plC4t2sVbLiy/UW4/go6uIjbhbiwDCG4qhuWtRtf4LfwobS2MvG0t1Uflbf3fCS4
rVViuGjTcLgl/924ZmGguC0XVLhq/n24ioumt42IDLiuhr+2GL9Et9a3ALcxwx+4
IHBQtgPQYLg9pnS3NUC4tyYIKrhULgO4ovSDuNT9oLg/C4G4REYduKt+Xrhzgk24
ApALuLuLkbjURJu33T6FuGHrBLcjxF64C7CYt/Z4HrgwTjO4SzukuAP9BLg0mAu5
rhOnt5ztlbjU4Rq4YngsuGJ+gbfSliS4t7ylt7ICMrgaUPs08i+1tz44XbcSq6m3
/omPt3in2LdO4Js3jkP7txQYHTemI8O28Odwt27thbfYzc63teAcuJ4UFbiCq1W4
I/VktwOpa7izkVs1PLCot3Irhrfa3Ry4ds1KN7qLDLhqJhq3vfhTtwAB9LdNv763
gNSPtgrYq7fWbjQ23l7btVOsFLaahZc2epQDuDO1ALg2xzi4jQaDuAeVCLh64B+4
ogkyuHxgt7hTh4m4v02AuA8SGLiy5fe2nbOut+abjLVLM4S3tIgnt02oyLdhyxi3
tYlHuEgtZ7dMWpm4sTEpuN7Oprgi32y4TgxOuPpv0Lc1wt+3SOSot3BddrezffS2
rGFDt43QFbjjV9e3g9dTuOoHG7hE3qa4xRKqtwjwZbgiHfC35YrWt6lehLhO3wi4
Yv5euB0R6LYtdgS4QjMTtzNo0Tb8DIe3VtSNNP5Unbdb+0+2MysstIZ02rbRTJA2
4O0YuJWxpbficUi4butEuMuD2LcmjYA2iZYouKM5KreciAS4A2uXt0qKibVfx7m3
ZmzmMwW2qrebhWW2XnUAt0rUVbebvPi2tNG6t1ToCbjpdYi3g8SSt1QVPLeyTQO4
cs3Rt8akmriSoBW4tfSUuDZ67Lde+gW4fRbjt1T0Krj77iS4OAIouCOka7ibbkS4
EyaXuEBUn7iakTO33cVBt5a8Irc+br42EkwStwp39jXGej24QIxqt81ZpLi6ezu4
o5TAuHg7Ybho8Gy4s1VIt+YlUrc5KIE2xtuIt+dJgLftNf+2msN9Nrr917VHox63
xjOdtyrAAbj65H+4nBEVuGxegrfGBca35JsXuDDSCbg99+u38lTjt4C2pzZ2XIa3
7bpBN0N47rZqw8S2vYsEt7JzargiBiK4nbkbuKaacbigeyy4zfWxt3+ugLeWJBy3
O/zftfj7ZbdiL3C4Xk9GuEgqObi0gEK4crM9t3oyGLj9cHa3tZpLuDrlHrctUQ24
wxlkNtVvmLe1mMI29toFuI6m87e9TmC4qkQbt2pSvLeIhzE380Byt2kAiDdrBaK3
K6kyt5qJujI5sAm4Owm5Ni6dMLgAHNi00tQJuJPFCrjlGpC3Bu3Mt7bVp7ceayu3
ufGQt5XCebeChcS3UBORtkoGm7ct5VQ26oJCt+3aV7f1Iie3GuOOt5J8+LciGqe2
I/Hwt72nR7e+wwu4ek0gNkdTR7ho9pA3xVVsuKJXAzf4vTK4Sv4Jt4U3lbfKQCq3
bNc9ty1QULYedai3MtymNsLkD7fui4g3Mkf/NmK/JLfKpaq1RfBSt50CtrbHFhi3
MweeNt67cbYQIu22YMl5tz/NRzZauh64Sp5ZtxFGArjlMg21vfivt9Zje7aSh5q2
EyAFtrrGgTZ1DUI3in9Mt8P7B7ce5di2mnLZt8A99baQdEq3isXht44eQbfF6Bk2
8P1luD3f3LeCcGu4SmnMt5BsoLfNkEiyvzMVNyizgLdxSr22OqW/tyoqZrc82Rm2
WrdPtr9OBbeVGyi2GlKCNG3Ae7flGHw2T50etp2z8jVwfqS3o21ct046J7inHsa3
4ymltwYi7Lduq0+3RfLDttIeprdiKwY3yEbIt8wyr7YIa9G2c5BSt9tihLcNrtC3
/QVXuIHLJrjJHp+3oFIpuKVOmrZmdRq4CJHStnqk0LYgCpO3A6PTt0VHNbdmgPG3
K7AStyDa8reVKYm3ixspuJXi+regvrm3/UeZt4fcoLawHtG38p5Jtwrt2bduBlW3
A57/t/vhHzbT6h+4szD/NOUPRrjggTe3HK4IuFiGi7cG5EC3BnEAtUj/47fY0483
k6Wmt8a1n7Vmjo01e97dt2iUybXlXp63BcL+tqozQ7hNozy0Rrdwt668UrchTCc3
oHJ7uLInxbabxSm3lgF5NpqZYrcaar00uPbCtwAnvjbNZT23APh3tr5QQbdI2pm3
XfKit201V7ej7P23F1kBt4LOvbfJeRe4jlp0t0rdubeYntW2i0iUtu4a0bblpI63
SpYuuBWum7fiknC4i7XAt6qdDbi2HY+36hY3t2KGvLYT/TW3AARMtiIyALfGsyI2
XNAxt/A3uLay/lu3RsFANSJZiLeOTjm3KZhDt7jXlbbDYIi3ogAKt7WYeLeasVS3
TcDQt5IvA7jxSC+4Zkg8tx8xQLfYH7e2I6Ygt6hTyrauN6y31aHxNjPDpLcmNAm3
+MHDt2B+BzdXKLC3AI5hM0r9hzYqSL62GxNMt9oHRLbg2+a3s8cHuP1bmLceWc+3
lhqlt+Pq0rdDwJa3gjS2t4IqnLcKDiS3Z8wJuDBW+rZipMO3+McQNsONELdzL7A2
m1URtxtiTLfRgQC3lf/ntuqpbbc7ny23HVJgt00LIbbl4mC3zXZrN+aH+LZnJqg2
jvQQtxoUx7Rz6oW2CPTgNb/ZQTZNP501lSg6NzPOfLSI7Yc17RWGNlvl3rXIDLq1
7qqJNm6uFbe42eI17aPjtqs23zWu5NQ0EIfoNk5sqrZIVTy3iUmbNu7QPbcpWjM3
gtoht/t9+LYixRW1bcRjt27OJLXwBmW2eiS3tu5YeLUEvI+3AjU5tw2orbXOiZi3
25qYtx6es7cejaG3xlC7txY2prdhuTW3V5u7tpXoo7X8FMq3Pf4atyojCbb1/3q2
HuGcte7O+rbauy21DT4Qtwo4Njdm2Im3HBGJtnXB3LYy/pG2lo5ft3GdnTcr82a3
O94uN4R9LjY3ZAQ22Y9EN0P84LfzCZc3CG3at5pRjbXalY63olsaN+c6w7cEpCk3
FpzOt/0Xbrf/+hO3tgnAttoIabbuJac2RixkNnMnhTUgF2c2wQs6t/O607eATAs2
HgdbuOKLvzc6EIy4IGRltmbON7hmgsi3HXc0t5Vk3LaO+Xu2v52DtXKykLYdAig3
lnE/toZPDjfnt0G3Gh/ut/CZ9reak123fJ2tt+pxqLWiovC37jKstrkNPLgGpjU2
MPJ6t6F1sDZQElq2ynPotdtGgbfOQYu3akDCt/C5fbcP8h23sKhptyC2bTVigb+2
Lh/FtqUNkDZ+2De33lCItvtooLcaLu2zmxTXt8jpIDZuZJa3Rg7ItFp4orf1y+I2
cruFt9aYQDbaOJ63DdWON5pirLfYCMQ3WiqBt8qVAjeQh942eAhktj2tUrVriY+2
DjcAt2DmZbcOJFO2hJ8Cto4UfzbIFTC2YLAqNibfhjQUQA83ZoiXNHb1njaq9wA2
CiVhNzA+mjYgI2Q3Ukh7Ng27B7bS7gM25FOBt80IwDUbGQ24gooBty3Jvrf/pCG3
Bb2lt9ZL/TUmOVy3uZCwNsRqp7f9Cae2IkbktyFbI7dwiSi2o0NWt5CnmTWg62S2
EtFTt4C81LbmDge4BsSDtdZZBbhnRag3qgzqtq626zUbUik1DYOxNjOh1zPWZeo2
y8kTtwuwXDeL54u3vL8oN1SgD7gmMag0XnkCuB3AX7eQUpS3vZUfN11gDjcgslQ3
kub/toZkV7aCyiq4fmudt9jNpbfpgES3at9ZNpshI7Y6Ca22+DFnt0wiibcTxEW1
hbusthK6E7dY9p21RWFotwjigraVvUc3H7kFNrU+wjUOr/u1QLHCtIuq4LcaX8m3
4O6sthpcKDfwIHg2QARxNh6bQre+P6q28JRAt4K9HLbVmuo1QNYXtVpwPrYQgeM2
0Ni1t4buwza2YZu3uxrFtjDhdjVTa2S2zuR3tzWNazcNgBM1YhWTNgcXRTdjv8y1
mGXgtq3V77Xj3am3vD8RN4QQTLd2L7e3SBYAt9vyXrde+ii3l5M7N/AVg7faGJW2
aqGWtwHnOLeIwhW3uCV0N+bZeLfO5wq3evuPtSq8CLdLdbk2oCA3t6g1FraV4Cm2
YHyUNdR3n7bKBp639p2Itxr/s7UzFvq2ukF1tv6kA7czzoe2KljSNRAXfrc2huC2
Blwcty+cv7cL8AI3cQYAuNo7mTSbV/S3ptVtt0CFjLdDZ5m36nvcNdVBqra9mU63
2KMAt6LydbcC0Qy3nkZXt1DDyDaCt5i3CsgeNUhUBLcCSaw1PS2nNuLSsjaxr6q2
jfP3NqbBQTZwD+u2a00EN/bGqbcuq+Q26++AtdYaETdA9aq0cAENt0bMM7cde4e3
84OBty94jrcYVxG3O9oqtxqsF7aAOcY1KufituBAXLcgEny3Z2qIt7bWpLcLyE+1
AkcBtxq9XDXjCi21gW+qthOYh7ZCcgG3UU4Mt66VHbe6/kK1SBC7tt1yMLdN4383
Bll5tfTWwjdtXVo1nugbN9t7m7Ztl9+1kjultsvk1DbMeEq2QKOdNjj06bYapkw3
OCnctmsv7LXAqxi3RqoPN63u1LWqjT03++0LN0hcIzcmatI2YZIIN67TPzYFjqw1
IYKLt7pHgTcn6rC3YEnqNQuiYLfGYxy3tOCsts3n7TN971O27Sd2N/K2bDZwugs2
sv3CNmtsO7fwgVu22idUt0SXmbfaikM2Y1X6tvkQNLcLqEa2qkJPt45x6jZgeBM1
pDQON6vsrTagPvA0zp+BtS1Yb7VvUUA3QPXUtri5IjdgTOO2Zl80t28HQLdQ9eW3
bqlAt1AxULYm3ke31KmPN1xHyLcmZaI04Z0XtyKpwDZGhce1FunINvsoLzYyN0k3
gr/+NgtKMDdzdnG2Fli6Nh3nXrfeDK02DjDktsSqIDcAIB2xg7EpN0bdcbfIDiu3
LiqRt1DNh7eK+Qa3Y5Irt/Aml7YNbFm2CKgNt0V8s7aGOxK1tgfKtjTDCbcSuqg2
hmZJtiluJbZ40wK33RpWtt5tL7dGg5s27UygtFatuzYAuuy2jrnINphFUrdrhnU3
oqU0t5PQhba2S6W0O0rWt834g7MaEze35Zj7Nm0vTjZKIF63LUxEN4qOzrdVzSQ3
6aKEt7PNMrUkLji3tZmxtsuj3LaCM5e3Ip6etq5iqbY6r+G2bjKbNiWsDrfiBb01
w9wlthj5azVt/co2ZX2hNZt7RDcYuYc3GwxVtfqtkjRDO8E2fpUlN2ZzcTXgtmA3
KpmWt1qBObfKy7C2d49Lt377HLZKlv62lXWNNmC3VbYd22O3nkFYt+UQtbczkJi1
rdlWt979xjdoTQ63GhZwNgqFXLeqtau3SV1Ht9BciLfd8k22Qz6dtuWOKDaFKJQ2
AA1GMxC+NTd23pC3h2+ONxLiurfd+oU2VGiOt/k8qjZKUwm3MPQBtkgNcrYbJ+02
qSO6NvNqUbYzK3YzTueHNjrDX7ctge22Xat0t+5gRLeC5Zu3SuaEt80UJLZW2t62
JDuWNrVp9rWQ1+c0cI9JN4CF07TVPTI3UFZMtn+OizfmwtwzJmM9NwUHc7ejcAE3
kuRENUPChLZtUxs1SuYJtxq/bjZjD/o0eitWNG3oYrdhai+38FX/tl2yOrYwOFA2
9rfmNht03DYysJK30DLjNTiIUDWG5mA2Fu5MNy4HCzeerc42U/7PNTvsBrcNlk80
ehPRtzI5C7cK6du2AVGJtxIwPDdGBbO3rvI2N6hf6LZDKG23UtxFt03IXLejKD23
gAOBtwCFQzV9FR23TeaLtsKctDb+yJE16uEEtplFhTagMwG27UvbNhZKn7YtPyY1
hvfkNmSUJ7c7bZs1aTGXtro0XLVv4R239ZgsNuBhorcjB062FmVNtyZlZbfmv/c2
Bvi8t2BKDTd+Khu38s1dN0JaMreKviq26hByt2PbrzXNRPg1ZoSktkogvzbKq6S1
gAhPNkuL4zX2AaS3nkitNVgzmrWjLNY1+0dtt/ijDLcdrEq3aaWktppT7bbOEhe3
Q8xLt2sMQLeWzVy3uKCrtpA5BLcuCjA3aUs8tnJ6jTfIW522M1eLtLJSMrfaUGk3
nTrntXLwVTcQqD81wyWpNY24hzYi7qy0I1DPNnCbBDVGiLC0MA7gtRoHureL6102
xYGPt7qRqTVmZtcx9oGmNmrLCjfoNkg20NmKtlKXFjbrbbi3JWkcN82kcbeoGgk2
TXJVNZJGczZ+oY026E6TNgbYWDTiOps2Kmc+NtfxpDa9+rg2cbWlNj0YDbe6xss1
/r0ct+qLgLfNBbQyzp4qtyZDIbZuV4K3T0UatxltgrdzNHY0za79s2RHSbcyWbW2
4KSJtqAptTbO+P62ds6wN+pWG7chRIc3c7Jgt6NI0zb4eWG2qn5xNoVdELVq6YA3
9VoZtzfjuLUdzqi3TUQmt1yMM7f2CUM3vgMmtiCM4DaI9VS2rQy3N8ubBTYD0vA2
pWJJN099L7eb5CE34yo3t+bvTLbOkos2011ntvWyDjfFyss0oxTANqEcBjZ0A462
DUaytrJJKrYwjNq2oj6LtgA4d7Zt2Z41I2VVN7eZmDYz3/82Q/Q+te4iyjbwape2
ix2vtgCrPbcfu4K3isGntsNXsbbWE/A24szctq0XLDfm4Se3jc3Ute2bYLeaYZm1
2iaYtlDA2DbDCn22OpBANGOD1bbqvdm2jojJNibPbDf/2gQ3kgGeN85ygTYltag3
8zAIN27ApTfynXW2JQh0Ns5NkrZemC62ki2+tTvOD7fe+sW2imYLt3WKhLam1vq2
sDx7tvIuojaDKiI2TY2Cs87zqbZme+C2Ud5Et5TTjDZemkg290KpNr22rrZAkCQ3
2F/yNS2kEzYg3qE2XZlvNs51JrZNz+s2I2zmtfNHSjbmTvY1cle1NWfWIrf+bgY3
UwAHt4M2iDezAtW1lpB9N86qD7dwx8M3fgWdt675/Ta7RlW3tnLDtUAGFDfrd1A3
9qCINg2xnbSrzS03zvf/tXPkwzZf65k2UrS8NMrPSjUGUos2vlZgty2BIbYFZEG2
YhaBt9aiYzfuOP+2LmgyN8PV+7YzL2s0IjjOtoN+wDWmXjs2TpW+NhrofDUSCKm2
qxMCNoCvELcNTNE1XDYdt1rMUjV0NQO3G4MvNbpBKDVi0wk2R8ULNDW+yrfXekC3
fa4nuGaIdLejFGs23m6ktjUW3zVeCbk2eiXcNVIu2rZ3wME1IzA5tgNSAret3VY3
pbp2t6hhzDdNNOO2BrhZNX4+B7eG70y0bpYotY0D6rWVjVG3OqG5tU3hBrfdr1s2
tlhctdYGJDdmOp40AgT9NjM1ULbA9gA2sx3ZtnL9PTexiqO2tls7N/OKHTS/esg2
1TJ4tmpAOTZ7zSK3vt12N0DLnraisoA2AqcCtmUWMrcGlY+2xmYEtS73FjawOX83
1vvAtcB0BTdBFxa3w7qYN/pAELYaD9I2pTYVt3LJkbaF3Ri3mFpitoJOM7dArwy2
CeghtzDzT7XD2Tq3uogJNyUWT7aotT83fti+tQswXzbErrA2kvS1NRogFTYF9R83
nZ2OtvPhZzejo2s1pveXNzAY67agnbg0bYvBNvJs47aV42k31sFRNtqcRDeqayk3
qoesNq3S1TaTdXy1kvdPtXVQnbbzAQi2QDV6t+XYa7Zr24O3mvruNSg2J7fCxj83
Ojl5tPh9TDfrLdC1mTaaNvJ2CTYeSzI3wxinNmuEkDfJ/RE3Wl+ENSONzbVjUgi3
ew58Nn7DwrVYRA22hT/AtdC/I7YFZgK3+ALjtoo4CreT2GQ00pu4Nc3+pzQ2D5A1
KHA/ttEkRzdqlrA09o2kNsDs1TZKolA3DTzCNVvuSzYTdzE1TvFMN7pocLYeqrE2
+pdGt5vs+jbuz6W2gm9IN04Ob7VTSmq2QBuDNjOUYbasVLO2eRmstoYJLbemlMA1
mropt2HErjYKzgK39nfWNtLM4rbO4vU1Ax+zNUCMS7VK4A037WJDNpjIA7bRN5w3
91nKtmzrSTesJMe1RSENN0L9KbduyQI2SJzFtQ35VTeeLEu3RweNNxsT6DZ07MQ2
TV17ttqlnrZhFMy2G2w0NUUAGbdn0Tg3N9OFtyOJOjcAh1Y03Bo7N+3HVbY2QuQ2
ultlNkrjN7amqF63fv6NNgLVP7dDZ+U24HZPt1aHXDZTClm2fQ7LNnk7yDY668S0
vu7Ktv3GYTaTj2+3g6sOtnpueTUOzZa2GooMNaKcpDanSww1wsvyNqbsaLfoEdI2
sqD5tgAaYbbdl/+1SGwct9voYjZ+HDY25oYvN20pxbSeet82HOiMtqb0sTXgLle2
1HgptwpNwbVG43W3KnGfNgVVX7d4Mv01dtjUNcV9uTX+/wM2maEot1JjS7VkyUu3
CJhJNoJfYTYtf9K0m736Nra+tbaZMjo3jTfftgAwPbUQIvC2aZM+NsKDsTaNfXI3
voWPNzp+IjbDiK82QITgNPuNl7fqUbU11bUht0IGQLbOGZi23poct0DQZrZwzWi2
uv6MNXVtnzZg0Xy2W8aBNa5Cvbb+VzW2U+b5tklQn7a9RKW36u9Et/HIMbfywPK2
NqY7N9AmnjZ7A2Q3unjONeQ+ozZmJAE3/uEwNzJWwDaYAws2dah7thCvazW1E5M2
IuLsNg0ARbVSPas1OAWANi7kvbUd/Qg3mr86N+o6pzaq0DY3wrgmt7W3SzYs16y2
6RKstTbEUTYCudG2SHDuNkIQqLaEI0c3NhQUtyEUKraY2902lfWUNUaeSTbbpAG2
lTKLN2JKjbYmciw3CnoBN3gWQzc7Vlq3WmuHNwRIgbcwvG62bE+ptg1tKjUa4XU3
AlwwNym3mzfVgWU27LENN1+agreY2Ri2cncGuKQ7PLeK9wy3fTyRNlDBNbXipmk3
5EtDt46Y+DYZ4w+3AIDpNd3b0TbSLm82gD9PN1nLBzYNmdi0nUTBNca1QDQLhLc2
poqDNsmDkzbyz3+1bW53NyXW6LYtcP42DqGZNqqODDd4Ma+2hgTcNjrWIreTLnO1
RtVut6hiFbdA58u2gFBetzhrA7d9Wg22mEr4t2WsaTdyDm+33jNXN90y/jUY0Sc2
pmM3Nv8uP7dIr4A3xziLtsmRKjdWKWI3jVX5NXg+Ojd655w2c6/ZNtRoDrf1Or01
BnRDtx3T5DWlCQW3Y0m/Nm0gkzb3FIs3MDlmNpnuEjfjY+g1mGT7NsNn6DYiJ4E3
jZ8dN0oBAzets9i2pjZFtAB+wbNRobw1VrZbtr57LzYF/VG2mJZ8tk0UALe7dxS3
2i+HtesHgrbwo/k1q04et2pSeDaal801PdnTthoNnLZUty+3kI2eNnaurLZp4Sa3
yEbYt62iSbdqWF+37d9uN2bkj7Zidbw3ttBEtr7egTZm7XY3Qt1XN2LAJjeVBCg2
qhuxtg1zxrbmYnE2rS14Nnpf2zW1jmM3WOx5tmgG17YuXZG2ALA9NdP6Ebe3sDY2
s7nEs3L9hba1BG42X4OSNgOWWTaSzxE3rESnNuqDtTZGRoe1TNCqttAyKbcUBLy2
8YsGN3Yq0bb6mUi2An8qtlLttTTliU02V4mdNROOrTXwQE+3M1vQtuDs4LZwQMq2
YqYfty0ubLd8dYG3w97ltliBLrci9Z02Ww6Ktya16DbWR263cO5zNoiclrcihSc2
o0n9ttUhITfGQ6K2/hXrNQ3667ZmWl828HyZtXywADfdvS63mriHtQisV7Wqr+M2
evCXt8DXdzdjd862AxRyNxVfHTfDhAE2kmo8Nl1F1LaNa2m2O+h9NqW7BrdlcNK1
ikYXt74tA7eIng22sO5rtw7lBTcu8962TQNctO8QGjaaC4I1zY/QNkXX07Y5uh02
9lx+teVAjLfbVTA3dXmct+ZN6DbF10m2sMaWNxKcc7ai6kU3O8MyNk7bjLZYWBI1
dcZoNzoSEDfujPM2KYkVN2LIh7VCeoG1LV9MtpIHYbcFjYE2U/oft5ZszjZK7Qo3
aDaDNkGUMze+Ere2hhKUtX7V2bbOjxe3YXQctw5EHzYG3ti2zME0NgUxl7ZQn/+1
tXY0txArkjZ+Nn+3Vt43N5Z5t7Q2zYO2dS5cNkbjrLZu6M82q5oyN0+otDZtp/Q2
iP2ctmqmhzYg+DO39gDmtso8VzUNyQm3tSE2NVKNlLZUSIO2qgeNtVoO6TQ60WG2
j1qNN8oWKjeWrHI3bvHtNqoD87bPdTO22AuAtYB38TZGV1q2QdQiN8BpJ7cTh9Q2
50WntzNXerM7+Ky1uh4ENucePzfmLQ43BuAYN1vjfDet9oi2MDBONkq5ALY8cSm3
KDtcN1LsB7eEMEw39EYEN/NX+bVRiwM2pb2TtraT07VtE6q2CtRvtubdG7e1pnA1
sLYnt7q+AjdOTZy2ZgXjNlG2LbfLkLY1bVbqtHNISDS9iic2JteJtNomsrYAyFo0
4KvvtUOMerZac562txW9tg2H3LbMR7U1kOcMNlqQjjZmt6e08W+nNzY6NDdL9GQ3
HdPhNfCXIje3aky3I48RtU5nQbZ/Tws3+DkUN1CbcLVt2Q+1MoJHtyZiD7fGVge3
DVw2tEhyrrYGCwY3QJ2ktl0AbjZaT2K3qX68NkGGurcSUoW2bqi+to2SprVNAfO2
igKnNt1EXrZIXqs2Kt+FthMuHDciv8a2C+XfNm4wP7Ze3aQ2Y8loNnIr8raV1AE3
a2khNyW3OLcm/O01PfY3Nk73u7bqGAm2SCUWtqnHNrduq+a2rn6Ht2249jV4XOu0
06sIN+4DzDaFRqM2UBH8tP3ewzbTLMM2jJUCN0AtKTf7f503fmV0NxMzpzeO+Vw3
iuKaN4dwrzbWtP81z4mBNihQizamBuA09y4Gt9Dx5bbu/rO2D3aLtmVfjrZGBZ21
TyYutwYXfzcgG1E3j/SONn5GQTeA99szbrAPNxqLWjZOb982Dk+dtZBf+7SanMW0
s+N3Nm1/2zbrX5I2w5t9teVKbrcyMOw1+jSDt2LFjjfNWMW0nXnzNtL7ZTf6tzW0
JXiTN0ljiTY9Tc82JNUwN+vJ+TWgZ3g2DJHLNrgPo7YSL3i2Lh1xthMCR7cTLVc3
3evVtwAAAABNNhu3rX3nuIPRUzk0GQQ6n/SbOMKMlzkAyl656nBoOeZxv7m4nT46
c4EkOg2xNjqGzrY6HtYIO8ojsTqr6uQ6djBwOnFCETpePVI5RpRnOe54cznW/c04
lZGrOLLfD7kogQc5FQedOBLwjjnybG64SJFOuADvOLdiK9A5uLN3uSCC3DmVkce5
b86LOhw6yDn6yvM6s5CSOfjyTDvNnck29aIIPO42Erq9uFE8W8A8ugT6sDw61Dy7
6AiIPR4W57uFyY89Agzfu/6OMT2EZsW7jFQAPUnUrrs4lKw8pm+Ou2bRGjzabc25
4XfAO3PRy7qayb46P0Q4uuD6DzuPGym6fWfpOkpXiLmrmoI6QLJbueBwHzp+GKS5
kwfzOCIZjbmSdV65Y3NdOLLlODhj6JY5PWZeOOC8SDhRuim5aLiauW4V/zf+XPi5
mggPOc36n7kzY+I24gEHuZAU9bgLfCw3Xhb+N/CJlrhw+463jC8nuIjF8bgDb2k3
UxJJuH2/GTkFjKi3yh7CN0hnYbhd4ko50hZbOF3pFTkGnLI4wyRLt3cVCzm9+Pg4
Kze4OG5aPTnOdQW5rdlVOdOjL7jPmxo57cecuAITODmyvx+5PYAsOZiTbLgmu3Y4
iJD5NwulqDg7/Ss43q+wONpwozdOnAE3gG/7Ng0T1rfjY4M29cFxOFZ47zi6gBA5
cpLiOOiIBTlYQig4ajUfOAbpBTgm52U4tUNgOHyYuTjUFSc5MlyUOEHZJTkwa5M3
8BJyOH7jMDd9W9U4c6wdtja/IjkBOB+3xmRfOGgk7jUo7QQ5WuVlOLbCLTlQq5g4
uj/ROL09YTiC7fY4k0JUNgThlDh2uRc46ET0OMyJpTgU6EQ5+k90uBIviTmBdjG5
y9mMOHgCKrnoP0433nT4uPVMGDk83bS4k5hsOercT7guOpk47u8At2ZyDDgQ3y63
sI5QuFLVxrcruGQ4zWLftNrADzk+Y2I4zAYJOP1eYjYIArI3lnoJuVHCpzhNfji2
RfvkOB/WPLns1ko4eltZuSC+zDdAmVC5KvloONlKvDcKVdY3u3mvNzR9NDixBxO4
Lh7GOECHcrjOgBc4BnGtuLqCergzDrm4DcUHt9AkB7jG/vU3vzsKuE3i4Tjy2ni4
8rfMONP6XLewnbA4kfeYuKMxxTbqhtG2Cu4qttB5fri5qwg4IzoOuE1f3zhNs5e4
Cd0xOI9+rLdsxgY47bjYt2bLmjbmSbO0WDECOAriOLegVnc21fkmuS5VmDeOFJq4
imb2t/pIezgNPlG2DYy2tdInVzheIJ+4WknYtxhb+LdLOPE3QOSQNa59ZzimGpk3
2kyrNv9srDd6nBo3OmTUt6f0CzjI7sk3yL5fOBvccTjgGTE3LpASuLlBDziQXRW1
Wjw2NsvddDcrj5I4kLuxt+5IOjlqawe52uO4OMdwArmAaeW3nquhuH7ZObiAq/S4
OEFbNzNUJrbzhyk5zuXVuOOCdjgmJQi43q42OE3gqDXdAWo4Pj15tz4JmzfWtYW4
g6FEuNCK3raDzB43DlSVN4JQ6zdy9ik4VZzOtpoF/zeKVv22RFovOC1H8LZojW82
/xhEOC0ZU7h0aQ43trLut5KSOjgjaM63JefaOOoYJDgq1/437KsaODJysjeBpL64
ut2Ctx3/jLYKcGc4eyWTNmB9bzjYknK4Czy6N/EFTLhlvPA2MwqMt0C8Kjhrck64
ANS7NzeHzLcicnA2a89Qtzpptzfuu7K31MIcODZPtLYiQZ43DqDNNxauLjiYSlA3
E8k3OCYWSbcX2po3gmahNxArxDbiNCg4bfeiNjqiGDg8YUM48pNdN4g/wjeIi883
02iNN6rF0LcC8Yc3BBqnuAaOhLc0sJi4fNWFtrolc7bwdKw3c8cWN+QiizjgAIo2
bBsxOOqoFLiljMY3/XjttwO/JTiogN83yiaYOMK4SjiKtFI4e4SWNlAfLbeaGHq1
DjY0uL1j7LaeVrm3yfwLOBB4djaSaUw3M180OAt56zcCWVg4ut7tt+Pb+TdwTXy4
Q7t4N9RlxrdummI3CuUWuArYSTh9Dm+3w+zHN0YfvTepbLw30um5t+i2aji1ooy4
lUdYt3MpArhzdau229vuNkqGHzhddF24oQQlOK3jfrhQAFc4pIAduL2LWbVEvsu3
rTs7t5opDLVeYsA35fRxt0o1EzjeQ+O3PSx+t/1i+LeNBsu2u9obN/Lypzg2Wzo4
zSYyOEoQ6DflYFI3ZzUmuHK90LfI04W2a1LwtqZ7pzZdHt43AcLBN7xQkjf1OMG2
AJT9NJvdOzffZjE4OttEuJ76RThQ7Fy3RZUpOM0VgzemAVE2HmECOFOMrjYNCQ+2
GjPXN9uXfLfdNg04CgMAuAJCPTja+PO3TG+5OCD6aratSUE4ngAQNob6t7eKo902
iyXKt9P6ATi2ZBM28bMFOAiXhreS4z02PfQ6t2j9hLcVSpE3PrctNxKkMDeM0IA4
L4wNNq6u6TdY/wY35XzVNrRLj7dtf1y36jSTN5RjsbZOivw3HaGZN8D7BzcoCYI3
GIhKN11B6jfK69Q2/fwCN838eLRg77+2CikIOAKsULhQX5w2MEo2uEbtMbayenC2
qtqNN4JopzV1i4Q3jQhFt6iFTzgtGjk2u2eUOItaMDe4diI48FEst6p40TdaouK2
kyGWOO1gwjaB8qI45wALNzQpgTj2cUo3/YxhOAJyUjgwzv03i4S8N/Y9RDdtTDs3
jrQNt1NkezdS7bI3Lfu+N0CPvjfGw1a4wU0OOPKgdrgVZ1E49mANtsS6BziiPRI4
ACZYN7G3LTirxZk3pbLHN4pzzrYQnL22hXTRt+idETdNFpS1S2oYN7dtr7ZbRVC3
AWaStsJRY7fa6vY2DS/0tft27Dd9+uI3mtXttC9EHzhjXyy3d2YFN6aOJLVXicO3
8stZN6NaX7ZVGBc3OgwUNQszzDfoWtE39vdaNrZOKDeG1t02dqYluBtfQTd7MGG3
rt9KN2vZHreaLro2BJ8GuGA4SzdVUwS2rfBwt09WkThvMJe3gKdFONPjEbcioXo3
PfAVNiitMzaD8kQ3Q/oCtvLOIzeR/QS46/HqN83ExLcQ7hg4FdEyt2a6vTe1RlU3
0nG9N0DLiTXr1683YcnMNqZTwzW1xim3QaLAt7LqhrfK38o2OWwoN3Nr+Dc928w2
NUiRN3Ob1jUdHMM3gLd2tkZ2RTjLb4u38DQKNuOgLzY6bW+3LlBKN+2QmDczCAy1
Fd6kN27XFDjhgL02pqetN7ifDzeHHLG29gQ4N6DHXzfAa1Y3jl+ut5hJaTesqQe4
raxRN3nWBDcN+Ge3DiJLNyCn5Ta1vps2qgZuNmZtmzb0io83Ox6gNqJQCze2/Wo2
ntUutwDDZjYbxoo3TwaCt82bEjiOshS4hsQnOEIujbdIyHA3ra5LNcPTEbaKLSm3
ObimN+dui7dTgJ21Tgj0ty0nYjcrED243dxnOGoQBLjY1pI2CliCt24DnLZf0au3
ZJkktwVaFbfCdhu3QknQNho5pjfzXbo2bhyFOKbvEriQC883Wj1guLa2gbdD/Ay3
kvtMN8B8nDVC5RC3SGgxN5a1Crf4yo83j06eN5DfzjYtBac3fmFqNhK1HDeKUDg3
tQiIN8R8zDcDNsq12Pu6NmLOYLfjKXS35p2VNXZArDa+Iwc4mkBQMyaN6zebdjc4
rJ0bN3D8JTfmv0m38wfqtKyusLdKCWo3MSi9tq3w6TZghI231YWLNymsm7fW/HM3
COKrtoO/5jbQg+C2OlnBNrLMj7eg41C2vpOFtdrk7zV4+l03ovQeNkCFejda6Em2
INIitpKHGzUMwJw35WXnNnL9yTUc85k1c4GaNlId6DbWtUQ1S+WkNgPAubadD6e2
MfiBNw2hIzdjotA2FjqhNwqKKbdiLwE3RnJwt25eGDfNpha2+px2t+MUhTc9tw+3
kxxNN/p+TzaaUVK1oGt7N875szZZR603ItIWN3VhejdqBqw3S0CgNtZRNziiKSe2
JhQAOGjqTTdD9pY3jOSzNzNYL7N3Kzk3s8WmtdUBkLdjapC1rQUjt8BuvTUtSX43
6liSN0avjDdzi0+1Yz6KNeLo+jZSG241ToPbtaYrKTfGDk438JcCtmBShjbaq1o2
ViWBt2aeETe7PSu31Sa4N/aJjTbSaiI3rCQeNqWSx7V2w+y2rXbbtjMSZrbbpYy3
mEvYNiVCRrfQQj43KnpiN3jaSjfAB/A3pt0EOECRQzcQRLo3U/fvttLypbaNxyy3
slJwtxDvmTY71T429UTbtSxRD7fG5ce2zrSJt1CrlbawkiK3qy4RNnBV7Tb+ExC3
XtLrtStiiDbUKkk36qAON4U3Tzc6B4u2JohytjKIBLc4e5W3M6u0th0qVbc9imG3
YFXvtsDmD7eSj0W3I/EhNdyZkreU9qe2tsRet1B/ALcOZVW3kFXOt80ZdTbgPtS3
Ug2YNm2g3bcjGRg2shYCt746BrdbclW31F8Ut4bR5zZT/9i2fnlPN1jOwbYfGzS2
co+aNSC2VTSi/LS2oaqet/qC2jbADPa2WNlYN4Od6bYSMk62XnSDt4VChLcAY4u2
PkUxtyD4LTYg54U2+D0ctxDGIrZHnyE3MPF4thpJojXDDxU3G0xLN8ApVLfyTYA3
XgVQtk3FFze9Njg2cNBWN0Zty7UidwK29dLgN36qq7eY83w3iI6HtpOPczdboG03
ukxdN3OgSje04QK3BfiatpS3rLdmn9W3Wtout3t7z7ft/Y81Zlaft7KjNDcaZpMz
2o9KtfW9Bza65je39lcIt26Dj7fgJj02llHaNnTyBje6jZ42MI2cNttFbzYANCy0
eh34Nrgwv7a/WjA3TgHktio61zbG2Cy30xmnNgqmfLcGxVo3jb4Nt8D1RzdZ2ow1
4XtFt63+6zZI5Fm3RauStzI46TYznXS0gtmeNzXagbfNcyc3Zr3KNcIIVTeFrWE3
lJAUN2KYqDYRmKo2jfzCNb1gtbca9gY2BuENuCKDFzd1Piy3uG6ZN20SrbajyNQ2
MjHZthXsSzZDeXu2/p8TN+3z6TXKqCY2Wxd+t2205zfhTwQ3qgQnN1ZW6jdFbPc1
p7GvNzphyTT1+V42iSUMt8GolLZ/CTS2y+tpt+1AVbdm+aa2YzMytyMC4TY/ngK3
XQ0oNZBNCLc99Hi3GtfYt7XpCTdlZRS3nmYHNpYWWzbsmkU2W/29tpoq0TbNolW3
ItkKN6TBm7ZonLU2coEDti2UDDfqwfk2Vr83N791H7YzTdA2muLGtjNGwzS5trO1
3Yf4tmYep7MAfN42YHvGt9WqozZd+3C2TRg2NdAikTc2nnK1LRt3N1FtBbfGQwM2
NvF0NgP5xDaTYuo2V5+Ht7akhTfqQIm2DuqFN62fJzeKhdM3AI1DNZORObc/G5e3
bDwttzhfYrYC50I3amwYN3hA0DbrPdA1eCDWtj738TbIh/o1Ow43N21WEDaSft63
5FqhN58CprfSEYQ3QhwQN0eElTdXzrS3oookNn4IXLfHVw63NeeSNwYIgbYOW8+1
ZkpJtkBNYLci1ho3kD2rNQ64TLYRko43iLkYN6rUzTd8GTu2HcNHNob+DjTliu42
9nU2tpIBDrfjcXs2KrfVtfugpTVzWsE3WpCDNmAynbZX5xK3OhYQNyI+UDeGz7A3
dmE2N+bclra7c1I2CNSft2auwTabFS63gphONjXS7zZgExu31qizNt6IiLZ55EM3
v9uStxP2iDfeus23G1IBNkj8Cba6AaW3LHlDNmXXNrfdgqE2Lxq9thcvmTZdwWg2
O7Olt32Iu7UV1Yy3EBget7VwRDauiDI2rRHMtscjjbfLe9+2WuElt6LplLUzLg83
xv9wNcsSLzdAL422A0VENjwiqzfLpYS2GxK6NyA+NzYY0Fk2AGm0tRBhv7YxLAq3
/hMYt/sfhregfsW2M1IVs0aa+jbNhEmzdZwHt+4EQzbmbH63KExAN4guzLZbPBi2
ytkWtnXGwbaS/IE355INNkLhNjfhUEM29I0hthkExjZLWFy3jZtwNbDF4TVLJGW2
4+msNzsCBLa9beQ3a6S7twjQbDdqvli1mtxBNEsMXrZA1zc3RYHuNr5j4zW0B0c3
JTJKN6YnkzcGLw42QWoqNz1EGDbzE4o14qsRNolMv7a+1JM20knftrQRBzjrYLy3
45N4Nw+iKjZaWAQ2cNMpN9YcT7cA5r41F50gtzUpCzcunLs2ZpAcstMAhzc20RC2
Wu9/N6NllrbWVHW2GI10t45ksLa6c8O37e9vtZ/Om7co1CG2hVhlt5q51jUFetC2
+kcEt20DPjQtcfo2xaDhNcAbJjbCfLG2NjAotzYlCLedY1e3JoS+td8btjbqQ162
Pvz5tmy9OLZavrO3jTHZtrXdDzcDbx82Hy3ENoDRULaYVC02+3KbNkLOkzUggPo2
xlqyNhikZzboWIS2aN3pNirACbaC8B+3BktTtVlgwzV5PTs2NYWQN0pqizUgnfg1
J9EfNk8bIDY+Acy1VmMvt21BMbaaH6e2XrgfN05dBrY+tnU2LUyANi20azabPf82
YkBXNk74XDfgljs3KpfWtZI6SzcADkw0sv4ktqXUjbYbPT03cYQ1tpCDtDfwQUQ2
W5kWN2ZkWLZNdZW3oqx7t3SnlbcaTl22Br9YtziyBzequsm1XsSBN8p2BTaLuQq3
mBzaNm3yybUya8g2dNOTNzLZgrf6u2M3K124tUYYdDdowjs3OlVtNzKYhjfHPjs3
griUNxL3w7bSEIs2284gtxK8xrZchIW2UiF0NpIaD7dIH4g3KB+Ft3tS9jaVjuI2
1tLRNhsnXDdWyji3ZSTztUctG7faIzg1rLzDtsSgr7bYfUO3xjOLts7Lx7bV6xQ3
8O3LtI0m/TWFBZs2rUpVt4LD4Lay9SC3s84RN8qEiLYRoAk3loErtgL5GLdGDoM1
c6dQNXrGyzZ2tZo1u9rQtgYMqrOjBTC3eL0CN+YkSLd100A3svsGt+tMabV23gC3
2OAjNmCZmLZN/lC0IpAhN6oIHTZy02I3hjy6Na2q9DY9cHc2y/YmN/OCQTX9CFo3
Epzvtn70R7cf2JC2vV6rtkshcTcl3gA3M61Ds7ybJTfoB7w2w4vRNpY3BzYe3xG2
Ms0otsA+szQMFii37QUJtplVhbYOODG3OH1wNnBut7XNkao1orIuNsbryjXQaME1
HTFcNoVMIbazbMw02piSNWqf5bU+eQI3cifzti2SmjV4xFm3YtQUNj4oGbfnuRE2
mqjINVgESzXqaYE284ZdtXxhs7X2F1w22O8qtxBfTbYdNSm32qpJtmYg8LZihiK2
1uLnte8EorZigoI2aglTtX18LbY2JVO1n/+7NkZT2LVSAqU3x5WIN3ZYqjf9QTQ3
kALWNvUHJrUaffC1e8nbtu5IgbbG1yM15gnPNoMQw7bmaq20TR2pNKO3PDUlG9I2
DZ8htwa9QzZKZLC1AmEUN0WFcjdDY6O20QqDtg4Un7aao1q3IgGZthkFC7eEFLc2
5vjYNsnOKjcmaRQ3zWmQNslliDbJAJY2Deh0tzViljb+oD63fSRYttM8CTfaW0M2
i6pVNxPXdDWNRM42rUXRNWn0iLau4Eq3AFcRt72E4Lb9mFG30FUYtjOX2bYBLQ43
2qPCNeIbPDb1YgM387PDtl7zoTf1zMO2E4vktg89GjdL54M23qWZtir4tTZQ/Ri3
Q0Y+thvyDDcTq/m1MnE9N6VQRjagXPK0Rom/NrBDebcNxVG3H32Pt/j72rdWU3m2
qHs4NsbU9LZN8ZS29kARNiebAzfYplo3SilYNxMCXbXrazo3E2BUNwCJeTdKCES3
UQWAtso5sDbIWjC2GlqANyEwkTajYl03XqUJNxrVIbZw3o01iK2nNhs3Wjca1I83
gs6BN4KGwTbivCI2kn4GN867lzYmvH02dssQNxgLPbaekAo37TWQNQx3hLaz5Su3
hseHt91bezbq5Fq3Hc9kt/2DCjeN0qe3KKVhNvb1LzUrkNm2lnCeNq19WrdQx+Q2
LSg8t8X8gzaVhtq2Bw40NrYZ/zTN9sQ27s73tcVa9DXmGZy1mqmYN/a4erdLWIc3
wO0btVrnZLW7Cae1SPZTNnJ/MbejTEG24wwFtnIvVLYx5kA3uryQN861Dbb6sD43
WtwgtwU1Azdh24e3hXrzNePm+LazEfq23k2+NtPy8rXNFci0wqfHNipiVTfACok3
ZkixtOZ8hDdKrgq2PoxLts/NRLeaGt8yO4zJtxDrFTZ7Fn62ejU2tYLX3zV2whq1
k+L4NkVFsLaUoYs30/aRNpQtjTfbX6w2djsjN9JrszZDjKY2wLUet4AkFzeScym3
jVO8NozlprYmtf224H0ytoJDzbZN0vG17QhYt8bT/jdGkEM2jie5N9Pc/bUtyp83
2BDktpIWETfPNCm3c6btNkQ2J7bIOM42iDORt9EBFLezS4G1qUmgt4DZRzWiD4M2
25ITNW5LRDeXV7A2iiwTtWcPoLWd9GC1CgDVtmO4bbe25Fw2VfxlNo7s3rY7H9s2
kOItt8Z9WDdt9Mq1Vhq2tKJ10TbdU9I2KJqAN0/UPzZuVNQ3tpvWNn7xoTc+Oxy3
HfT1Nrahr7esLwM3+6nKtuLW0zYa9Eu38MbrtaCP/7aTUGS1m85Ot7Yp3bZjDQO3
se8ENss9ojXaFEO1myeTNnBLAjbwXGY2cEdjttsCuDYwQYa25TAwtq0pW7XiA2S3
gHG/tVfcOrduLGo2zvyMt+Ps6bTDR023m2SKN7iUZbedoFY3dRoEtrBCCjau87Y2
+85Etq3rULfTTq61QCb9tlq+qrRl0Cy22KKbtvBRereecsi2pRv/tm7WiLe9Vcc1
+eOFty1+QbS+20K3eEx/typXKzYqWQa3YpoUt42TJbVsIDu3zWGdN1YWoTZqTcQ2
sqBGN/JJ8TYKD9k1IrxGNuY3Drfq1jO1qOyftQmYvzb+Now26+8HNzhM7DYCV682
FmIoN2OHUrZatCo37dplttOfazYNv9E2Y3kBty2zujU+fye3sGxhNru39Lb6e4k1
GCgktz3yI7c4u+i1cvUht/M2FTM/6A22BX5wNVunHbbT+fu1ep60NdbcCrfGmuM2
IyrFtTUDPLY7qGK2WDG9Nq5RGrdk9qc2W6vgNlqtVTRdosk2nnuONrPRXDZi9gq2
hpt8N1bf0LXasWU3tZqHtSB0bDVDZjU38xdqNSiXhjaVRjo3/lMnt9IfwTTm/582
RiXLtbpgV7UATaK0mtE6t1ZVmbbue1625pErNRpX9DbwtlA2LyavtrruhTVG78m2
+hTaNl7OlLbjESm3qFSaNnasSbeG8Bw38hijtXgRiLaa4B63zfwYNZ6xBrcK/jo1
2r6BNfIaMzbKeTc3aljbNYbpezeSYIs2FnuDNyxcBTcK0hW3CBkqN0sQdbc9YJe1
FdOYtlq0JrdOKJQ1mi9Wt+6TCDZSNxs3Zm8ONhZSD7ZGuZ42ExRyNvPThLabjfY2
7MCVt5pBiDYeWTy39eCLttLzrrZdpHu29cTttrDD3rY71uO1OM4/tpxNLjZmIbE1
K7E/trif6jVaS0I2gr8Jt2aApjbqfYW3RuFhN0BZljQoHw43A2XjtlqFkTML3Oy1
IgazNpryn7Pyvss3zfYotlyYLTdXsBO3XrYJNtxuKrcVRuO2JmucNoMbpjVzC3u1
6hH/Nms7/bU2d6yzetx6MjvStDcSJm+3OLfSNlYUTrduD2a3/pY+tqTCOrfiWGG3
oE6Wt4L2Zbdj1FO1drkYtsPrPLftoCg1ynxrt1hwVbazMVE2+26QNloWQDYcb463
g7EHt+CJ3LRr2m22HqAyN0vTDbegJaG2cDBPt6JTJbfEjxC387a+tpOIYLZsLRu2
3guotjV0J7dgtxY3Gi2BNolhwjZqzUE2ekmdtczRCbfeAy63zQajtyolhrfwVmk2
3qzPNpUErDZuZnQ3+tf0tkcHjjfydju3bfx/Nke5vjal97S2q2/ctY3vFbelHrC2
VA8zt7arcbXhbak1C4gcNw4CTjY7XXw286lbNn27kjWtIC03i+HWNX80FbbaHGq2
kZWdtirQjLbR3UG2/kVotn/SFTefJha3C800NrANJbVwrJe2JpDPNFt80DYuQ8W2
w+OgN3C7VDVOCEg2frLtNvrJ9zSC18o246/lNhpkGje6Kse0Oi2YNq32jbTV4y02
ErKdNb0mRrZjJ/u1eP60Nh7vFLcgNE+2o40TtnYyUbcRpIC2huyaNvM1MbfLB/c2
PCMZt8At8DW6BI23ngvItQrFrbZ9aOw2fH3ENiCicLaA25k2z2dJt6AcKTRawFi3
WARBtgJVEraQoOS2gJCKNrZj57WC8sG1e52NN7rv3jZC0+o2HuSdNnMlB7bHcxK2
5XkIt84YWzY4xvw1amnUNlFHwjadl0m2ICGuNSlBv7cWSx+19Wt0t+CnrzU63LM1
qOWrtkrW3jb2Dx22Qy9kNm181jbngi235h8XN6Dmzrc7hgc3EpyYtaJywzYkoTM2
m85HtioytLZNere1DYf4NanCKzezJDE1jbsENm7VBzZKv5a2WBYwNxXE47agwIM2
q34+t5UyDzc99e62vA4gt652xrbe2Rs2I82+tk7Rl7eGLdu1jJ6Yt8hBibaSXdG2
nsEet5/hrDbCakk2PgtZNqpFdDYNMw439pVhtivS+TboVw23DWkrNbbjSLbLggM2
Y70QN55Z9rXOz5q2rTPVtrqWaLb+j9U1RsMUtm7KvrYT3QW2DW4stiLVsTb2oCM3
WutDNnC66TZeOAW3T+aUNiVcoLZzaw63kMGyNpPqx7bNzg4zsNrxNRrvojZVE+i2
jqA7tdyoQbfAGEi2YDcptj4i8rUzXse1ftkEt8ZLkbbG0gC3DOEutrPmrzVOKKE2
2ekaN9Fry7VGtAM32IUSNn1oh7ZGBY221D8It2tCDjauJ8+25sAmNhp9Lbefxoq2
Ge9AN50pJ7cO0ok2LipCtxplwrJepK62PTRPNfrDczakHRy2+Axut+qhf7YlU9C2
uldptzkOkbb7qjG2ULjeNuc6RjdNbZU2jbnYNodSQjVtISu1pc60tuPz27U9+qe0
dsQFtwHWDLdo/v+2fZ+QtsbaFzZ9zKu2sFKptu3k7bVdDiK3OR2ytX1H5zb4J/i2
xYGqNNprXTaNLgg1cnQWtog7N7ZTXFW3fbdotwhLgLcdSr+2qxowt1YnBbZ+p5k1
fh6NtqVntjYI2Ma2mPcJN70Gu7Z2lTk3rYEqtholS7bQtfQ2dTfTtQam1TbzN8w1
ZmGUNjP52rY2YNG1SIo5t57B97Y6Mq+2ejjoNUZunzaySQe20CFsNnUvFLdNEgk1
hpoet4unuDXWdiW39qEFNmYic7fW6Fw3PB8Et07ZdTdGW+O27cMANmj/Sbe72i63
yGfttr8Dn7ZqX6w2LXPztdspgjZVfxK2UICjtQ2I5zR7PsG2iiOjtawuqrWvPci2
/N8mNkPN0rZe27G0VZCYtkxIgrZl7l828t41N0huMDdy4xQ3j9UDtw68tDZtuzI3
dbB5t5rAWjfLe/223tS1tn63zrWOeZ628D4CNrIHMLdmGy61GNcTtwH3MrXnWDS3
ZZ6XtPBqkrebMZ42ajFQtrUuLzdole429uQwtGCnkrZyszu3gS8KN2ZORDLcZa03
hxk9NjlGBje1CXo2ViT6NuRHrzZiwr81nMqLNlJrrbbJkLy2TihatkIhUzei1Q82
8mFINvctizY0yQ22XfkVN5H+G7amDsw17EVANr3MqjYVo9q29/a+N18eyTZ4FR43
qgIENi4sHDcOkN22eCtKN8oC+LXI+8S1AG+rNpbrEbZlfJW1pm1LNFYn3TWaWWs0
iOLztqpQPbYd/lu2UVeatoDn4TSMPQM3c7LTNjMVyTf/fjM2+AWaN1cBqTbu4GU3
7Xt6tVLVj7U92AK3OsovtiIPCjWxnyE3RRWMNsb+BrdZNzc3CMg1t3Ce0je6RPe2
1rP/N9Dv5bblRZw1Sw0Ft3C+Kbdqmcg26O6tN/PSAjfizXw3dj/SNM4U9DZS14w1
x9sINuO3qzRCSxq24fMMts+hMrdLD5m2EuaHNSjg6zZ9Ig43e1NfNyLC7jWNxiM3
oqpKtixWyzYOxBE2/ZkTtqrWITaTQDe2s2zSM54jKzc968C1KN16N3JUyrVNJ9uz
rohmtm81KDZw7pS2sxrhNu2qB7cI8tU24DLctheKlbUGWzG1IA70tkOhpbVAYVy1
DqEgNzsXiLbVEh43jkKRtF72DTdiIxw2y4QqN1a3Fzc6IRK2zX8NN8+OPretnQy1
xcIdt4RHnTaeH7S2UmxatX0ZOjb+wVs26PKEN2P9VTb7Lmo3MFMdty4gArbDyge1
83N+toYjQTfAzVY2Agbotp6embZInY620BqTtYN8JLcx+6S2PUmctVKxqzUIspE2
EoV/NjoOb7WDqXy2EwWbNiNIADeyolI2w4VVN2Z2FLRDlY20XsjXthomgjRKtzS3
eryztoo41TYYr8u16H2UNq5mjTajsT82vI26ts3MCC7AY2q2F99DtzZ3ZTZdNmy3
zfloNPA/HzYbarY2+g3/tc22Qjazvpa07xJHNorIDjf9CnQ2svcKNg0M7TQqXQC3
y7L/No75xzZPrxs3IClaNyvgOzeYjMU20aI8N1FBQjcqg4w1truFN4OeYzZwusa2
szXrtnqpEbb+6Du3I2h9tuDc8DWd4XO1LpVFNmaCjjXa/YI0U6WwNqt/YrU9fbC1
GNXVNr6zDzX2alO2Mim/NnrVK7djcq80flUIt7D33DZqsxi3U5ODtrvW3rYaZ4U1
sYIFtxhA4LYA2HC0vnCQtvs2cjXKBxE3U82Ht9iTwTbpoIy3/XARNwXoprV2F6m2
epajNsvpBzZWlZ62H4bLtrCldLagMp01PmxvNvIHBzd9c9O2g3o/tgADzLZo0b+2
sonJtsGkL7b+5IW2SGCxNvrxkzYw4y43zaTdNtbXaDYhLCm2Um6LtmWBSjbWuKI1
NonDNhJqhzeYNj+3tcHcNpsFT7eWxrG19pQSt9ZsereK5gK301Z7t+2QKLVgnpy1
0B4HtyZHmDYmKiS2OANHN+d+Czf4rMU2wq9ZNvc2nzYCoje3OzYGN80yWraFSA83
tjQAt9OIhzWOAjW3xfnytoxFw7acLxi2FmNQNjzxnzaG8s22gJj2NpBpN7fGvMU2
edoGNu0G37blK5o2l0GZtmYe+jF+/gg1m43FtmCZdLaYO1I1qPsgt/PMlDaBtTk2
K2NRtgKumzXxubs2QrLyNZpyRTd4XTY1w3YvNtZ0xDa2txC2fHEVNQ09ZjTqXUK2
o5Qgt7axbjY74VK2JZ8jNk1VCrX1K562hSBMtRK7BjfN12u1Gq+INgjNELbCENs2
ID4ttqo3Sjb+d6c2jOQNttZP+jYzJzkz7UcGNZt2+rb7JY+1L7kMt5OsJje8h6W2
3AW2tTBsFjXiyzo1plGetrrF9za+Y3O3jteste2EO7dqY8K1fMiFtn6uKjcvBCq2
+nSKN7dZzLbqFek20FG0NKYzPDVqeQC3CXchNyWhSbZuzww2jCywtqwyOTa1wUu2
z+o3twUnWTe2EJy3mLxdNq5aKrcZfTu2uh23OgAAAAAAHua5tiW5vXZH3TzglOK8
a7fIu1mTSj3dN9W7EfowPLqSgDr0+B68kJ6WOXekIDwKvGa7zUG4OqXJULvVdHe7
ej3pui0kaboCo/k5TdZMOh67/jni0/+4v4o7ufI0urmDVS46rYA1una8sDliPse5
bRwZOuNhDbnTeAo60QOpunDdDbqaykK6An31uE3mhzfFF8C54Ig8OSVEurooVAO5
qqsHuyM3rzpLvo26QhvEOsFxJLrloZQ65vsYO2ZYFjl2oAg8eDkAu1KPlTsrbca6
vUvAOpioiLviTDy7IN57us4iEbuj4Lm77ZmvO4LFQLsygBo7gOvbuEbGkTrs2Qu7
BosouVK9VbujZwa7vxqnuaiLIDusUyI7QLtUO6ZH1TnTFoC6U6LRuZCTy7ovFr86
uycxOZWJTTqbJ3261O/AuROAxLq3IDy6JnWHuhhNXbrGYKA4YIjluRJSoTmzQ1O5
PN1LOlnRwLpx/KA6qrKGOT2QAbkL4RU65e7GuMYAr7ke2Lu4Pt62uXkUvzlFUfM4
aJc3OnYxj7mLCz65/ldQugXq37nINPS5x3zIuYhMH7jVs0G5fdiDuDiP7LjstKC5
BRv6OTrLvLgKDaE59RRtuJ2gUrmr9si4rWrYuRqIiTjK+6S5up2HOVqbrTjA6BA5
xpPQOYpJHzkoFfc5DSGAumDnAzlAxPS5cgrPuQhU9DmW2uK4MIO6OGo07rluD6m5
YxzXubZ/7rnVSBa5ixYiusVKE7o2FA+5MJtgujMX8Tn2IHW5lgawOjq5Q7nVQ4Q6
QHvuuFbd7jl8YpY5cO8zupaxjrkmAe25TAcNumotZrl7CY2612gvumqIbro60KS5
wHiFu5iBfbo4jF+7HNknu/lYRDtSgRe75aqLumCn9LqWA3M8rYTzO7qWKT3AGw09
BG68PBIrWD3eHqw7cL+xOx324Toi2yu6BvQuOq1vFjguE/K65v14OV233rktPR66
8IwTOe+gLLnzOfA3Mo8YOYyGiTnSgJQ4S48MOgBxYjbFDmg60/7buP51EDog1pq6
hv+gOkHwprm1CIg6LMYmOqY8+rk4pf05taRIOerqbzlZSsy4O48VOiKaNrqjsbK4
9xQYuUpo/LkGth053iRfuGh79zkMsoM5ay9QOrBrPjkvkgo6MoMSOS7EHbl+By45
E1NjOQMfnTnaS6G4exqWOZ6PZ7lvoRQ5YRkPubOJ97hfBQA5ukhxuMCBTDhrNCU5
o7M9OKKFjDmKcwQ4JpCjOYuziTnZlcM5pp+YN21rwriNsuO4FmYKN+jfc7iIkAu5
RhsBOTWNt7g1CVi4AGrAtqjVXTjAqgk4lWwkuBDJNDjDhU65dS96t19XEbl4auU4
+jDfN8BK0zhCwbe4YMoauL2jK7jDUis4uizgtn0mFjmC6pI4bFvIN3a9CTnxlaK4
q+xEOb2Nz7i+1GO4VY25N4ZX/7h6rRc5QruauNCPLTkmDr83sKejOP/mlrh9JnM4
1k4ANy2Dj7j2yz04vUBbuFC7Tzg+1xg4hh7stwbHJreyjeS4dmqiNmrHsrgNwe04
VaijtxMBLTg6Ok83CgY1OHqQdLgOy1847QuJuCarL7j1mwW4ja4wN01MBjfReyM5
zccdOTpVbTgKAz45xV0EuQoIYzkGIsO3T02jOJCtnDjC3RK5VlU5ONrrjrmMQso4
PYBYubKstjen5KG4Pp4LOGUYpriqUCo4GBGtNvx5jTcGBGo3Gx7YNg47ZbnY7cG3
jUNTuYoydLi1Ko64+wphuO2ZgbeW4hc4aNuAuA31wTchRKe4DdtrOJDcIrjJPIE3
01VjNtIcJTjLNkA3E8oQOFgfc7hKmgs4elLQuIVmgrjx9Ki32BgouO1YVbi+M7M4
IlhEuHLlFTfzb/e3M4w7uCZXVjcF8g43C3cYNpL6ZDj2M4C4oaIWOCv9hLfgLTe1
0mV8uE3VKLd0pja35gcXti7E1TfjJmq3PvROt6y8KLh28Cy3q2fAtoD57jUuKLC1
BQ7Ctj+CErcIhqq2coc7t5sNV7dNTtA3vmKON9VHjjf6LgI1tUCit67QGTjbxEC3
NfSeN0aXszUGFWY3uyvfN3mGBDjzIjy3ZVHsN80CCThOrLM2cIXWNy2s27b1iG83
l5u+uK2t9rfVcvm4jpWct2pYbLdCO4E3di0RttLgyLZdQse3ysJOOKZUmTchGK43
FREPN6MeALc2S3e3+q7+NxFbmbfyAZI46iLftn0swDeNZWg39SANN7UaujbWwIs3
ugDdNcXO67a9eVi3PaGLNWowjTejorm2DVTQNzK2h7bYdPM3ogOitz0J5zd64qI3
PmvQtumwKDfWzyS4mnGSs8B3lzTjNVu2g5S+tbvPb7fd4oo1dlivtw1uQjeba7K3
MHTpNscJPbdbtDa27qUMN75SQbdzY302KBeAt05+Rbcpc6G3kgELN5JeE7cY75k1
eL3FNrjsKDdOCTI3UjecN73W8rbYb3U36/gEtytXYzcju6C20ugKtwNfIrW+dwi3
GmvKNjahTLVW6gg3KaGoNxPcUbf64bQ3BAsPtrpFN7fyiZK2YGCENvBBVLeW3P83
HnxUtw3w8DeN3Ys2Rhz4N2LHlzdiqQM3ClvTNgPwL7fGBcC2jd77tm6z+La+5hi3
k5wUNigrmrYgZZw26sSQNkJ8YDZyAK218ftANkoQxTavq6c2hKWxts5kQzYLtpy1
8DeMtshc4LbAT/m2eARNNzJm07YzysY1JR/bNmJ+hTaQdwE3Y1x1NuPk6rYTuHe2
86VrtRgBFbaWl/02SDOytjz7qLaWsqU2C4KYthqFYzX9+0Y3c+MntyWTJLVg9+m1
/eltt7Idvba2zSi3/kc1t5WQhrZh1Lm28qy2Nj77PLfdDsc22KB9t2HHIjfFf7i2
3izUNOMzizckAbY2Nd7KNoYkN7f8ohs2Hphct+rhILViZgM32p4bNT7UBjfw0F02
Lr4SN6F+EjbAFS6zOjIRN5Yy87ZDpuY1zLeMNuslkrc+UWA38EOuNqgP97a2gwU3
r9bJtqTBmbfCCEQ2PRUytwpLsDYu8Lc2/uKMNkr7g7Wmxyy3lvDPtuXxPbaBibS1
In3BNggKjrUVF3E3fVzkNvDZbDcCmJQ1TVD7MlJOozUOsYe2LVIuNdb9vTbNiki2
ziyXNrDowbY2+Q623EwQtwBz7LZTZc22DfuXtnhmELVCoJ+1KK3VtprcMTMad5G3
TtF/NpSrD7fwaUM2GgYEsz5NfLalshI38B2otbpnAje/kSy2YhWZtixyH7bFMeE2
CzhUt7ofRjeGZRG3qKvYNpbHZDbujYG3UD2stkN3hbeAo6i1xRWptsP43jWAhku0
uNVYtsJakzVLcMq2jUizNXvvRbfjh102BiNut1C++DXQ7dc1asl3ttOnWzcF1b61
OtyLNjaRlLagHVE1qoMet3Zs+bYbOQe3POW7tv11v7XC1TY2IzHzNZAG+7QG0pw2
4AwsNXJtAjfo+uu1ql4PNm0lOjRgtpq18kUytVadPjWKz+q2mmU4trt1JLeAATu0
5g60tP0riDbDmkA3XZbANo2ybjYZfr82ANyANspALTbaWRS0fYaCNrq0tTYa7n22
4GdJNQrPLLZ6+ea29j0bteKEubYf70s1iL7dtnwAD7eF1x23V9Qgtwciq7ZvYA+3
Iik7NquycbYabEk3Cq+htkMvWTYXHMW2VtY8tZ1cbzWSkpy2GHT6NfwxiDZNQpE2
mJfyNqlJkjZ684M3FAI4N/5bDDcbYYc3eOsONXrUmzZgVvy1vQTPNOwbijZlzaw2
Ysa5Nv+sMzZtXwQ3aueJtrfbA7ZFu9e2uEL1tXCTeLanMgO38FGMNUjtVLZ7oDs2
SIHbNSqXKTYCxeA2YvEJNuDzIDdQg+E1qG/HNhLdATZaRUQ2xlizNarDSzYNTZuz
6zXLNiZDLzRNtO02RYgRtoJGDjbirrI1IzbmtQgnT7Um8WU06hgstiZwwzZgZA42
+wLPNv6XsDUqQyq1o7dGtqOQzrUTZhu24BN3ti4nmjWzWXM1I903NS5YijZ018c2
BqI4Ne7ncjX84iG1o8zONX/VsTY9lFk2M9CRNcAMeLPwk3W1RdMqti4+fLT95xKz
NT2Ats5j4LXtllO2qqSFtv4zFbWo/RW2EUZLNhjiKTWDoAE2gJaTtFNgqLTwdgk2
MDQGNdg3ZjU1dja2g3wZtaARn7aPuzm2cBNEttCV/7RWSiY1uvNnNrmFPjUiiXI2
InOFNVo0GTaW1pI1gi4HNtNvOjVTzsG1mqjvNUYo6rXGY/+1sogBtvojEraavSuz
8NVwNrHPKDZqENM1sh7JNQ7nOzWy3hu16n9UNp494LVAryM2WiUPNvZq0bUjcfc2
lQqltn3BZTZcuLG2M1zktWZTULYCfme21F4etj3qnLZxeoK2wlC8tmYZxrRO8C62
86tQNmr4Z7WejIk26MwZNQOaHzXnKQi2yHxpNfBElrWOfZ41lchtNEHAkDajOwy2
5nhiNn4/ljUthrw0urU3NmAoXraLF5m1MIpwtYIeULWyNZi0Lc1/s/1eN7aArQ2z
uv0TNaCZu7VVNzC2AXmctp7eWrZyqiq229TONSCHJzW99Ok11aBZNV1gkjYGO662
NWKZNh7LFrWLYzw2e0wLNns+mLMTtdM1yhb0Nop2CrZkGZU2laqMNb7wRLQvli02
li6ctWodWDYNAEo0U8bUNSs9B7YaXzs0pvfwtSJmTTY2JxQ1SnFYNr572zV2Tem1
PqpKNWXObbZD8Y61TW64M3BRarZjiJq19p4wtuKmV7VVPWW1aAC/NR1tCTa+hbS1
WnhYNoZPybZiNjs2bWjftbFYEDZ+iQy2ixJ9Ni5s3rXXn0o2Zm43ttA9aTXDoD+2
5kyptLuwSbYmkhQzALBAthA35rSAXqk15AACNdYRibPOsZW1Xm4ctgsTDbXSXrO1
vv1otag2kLagGPC1d0gotoWoPrYlQ6i0cIOQtMJeDTYCOII1xXwJNW1MvzVyvDS1
PnmSNTrHTjYKSPS03tSWNRoNGjaK7CA1tbHQtaZZejULuSg2jQNGM2WRpLXa3SQ1
ZcMJtoMRCjX7zoW1AxWEtFro9TOToKY2dbTKtbqrlDZ+WQC1Uo0kNvN7y7SIrh02
PrsPtpv82DWlyNC1Hiy6NbplNrMi5KQ0wqkvNp5JoLWtThQ2rbbyNX4rSLWa0WSw
SuGgNQdCqrUbqBM2ETqRNb5HDLVSeB425LsCtohyCDaj+Ii1J4gHNbvclLWu2Xu1
zPwFNa2nzbUq3TU2ahvOtapH8zW0khy19ra9Nb1YYbQttUc2mon3ME5uALZ7rW61
Zvq7tVKB4rVLllO1Zj71tfP+EzaTE8e0hIQAtWvV4DXtXrc1puWrtdJwVjaMeY62
rcBCNR5vDra9Nx222+yateGUkbbVFP21ZaYIttX2CDUrYeG1+2yGNqr6HbY94VU2
EOb6ta0K0zRqV7W12lkBNeKq+jUbVAY2I2V4tv67+DVO1EC27cYPtcNtJbVoddo1
rtSTtPzUFjY8M7E1Th+INK6lL7YF0qC1AngwNTrPS7Y2CMM1p4oTtj5XkjXlRo+1
1UZBNsj37DXiTUE2aNgxtZgpCTXaoai0M0QstnzkOTYm9He2oIEoNvY/i7Xzp1o2
ldPKNYPfczTgTR812sQMteKH4zXyI6Q1Db2ZNTMPRzNtqmWz2OBJNVPRJbQ4Fvs0
ZkgQtcDgHTYYczA1ftUAtWCArbS4fXG2GuXzNEBjWDTk/SW2y2niNadXLLXgxDW1
GKMeNvsDnbUdzvk0YcCeNLM+OTPmI98yOgtotWtDgzTXdYI1TTJ6M/r8AjVKUtI1
4LhHM/M4D7UyNQ42rWpItGoxqDVdeMw1DWZRtbwZPzWyCYY1Xb0BtXnHuTWaecIx
wwuaNashg7X9BjI1k/vDtID/qDUAzLY1IkYPNL7ngjat6wW0aK3XNbI7VjSg4Vg0
0J60tPDrQ7QKsoa1B8GnNBJN27VzO341Zk7AtbSRODVrNWU1WTCqtUb8jTSv0q61
ntKQtcNnuTUjTS+1un+HtYDSQjUYqY+1+3ybtZNxxrRTiKq1o0vQNf61GzYy2601
jFadNVPYSzTTrn81BrButXOxhTXAbiI0/tPGNQvUL7Vb9nc0BafstZb+g7R1ORE1
lrPTtVZZaTUbjn21UDeCM7K7XjVCKCs1eF8cNQsL9TVaZpU1W+J7Nd+SlLMmrCW1
LlMOtacevLX2W6613oCrtfgQbrY2MSo0YqmLts4gvzXarQg2hmqTNTNAiDXaDeOz
u/KKtVb9Y7XChMq1itchtmvi0rT0R8i13f/PM5MwC7X+OYg16NH3tZ5aPTV5Cq80
HllbtdItljWFWui1aIcBtPjQ6jQGs8+zWlV+tWCFobUiyYK0hUwntMAr6jQe0740
+HxDNaLVLLQNrLs1QjyzNHvhhjUWMl20jZEysx6np7VgJKY1iy/2tQQNoDQqHsW1
SCDFtbSsL7YLh8W1mO4Dtl4fBLUrq72zI3z2tE/5E7WFEqi00heTtZQ8SLUGvf+1
f3YDtireArZyaYK1borztD6HnDTGyn20u73itJIKQzUKOU2231yrNbAMHbZ92sC0
LiphNU88F7UveQs20CGgtM0fezZw2+I0ioYNtgA2/zX40hA2WuvXM8rpiLUqfQG2
KoETNVIltbTLldEzRsCsNLpplDQzIrc00lD0NagGZTXNTGA2AlX1NLanKjYm9BYz
yGgUNt3m+LQg/2M0Av9Ttfg1a7OqQVO0eOINNp+WOrbIs4I1vpoKNZJo8bVnRas0
mV88tQJkSTWghZQ0EnlstbCfm7UoCYE1+5cftqZKhzWTuoU1Zv9mNGGrKTV6y2az
uLo6NS3gwjRtVrezx/PFtONJALUw0tO0a6gCtTLXsDTd9B40blCXtfodRrWtApO1
dfVANNsj37WF5sc1yOiftYLayDUJiL80JYF1tSeojDTO1861dlYQNa5J6TQbkVC1
1lh9NZKGTDWNDuS0Ta8cNhofkLTdyes0RgxktYb3OrTVRqO132OVtVMr4bPmBFQ1
+/fjNfVuFjVxLyo2WAE4tUw+CDamWLq1XdfgNcAKDbY4GgO1ATIItiCwA7ayJR62
VuV5tdKpW7Wm44a1lliKtSHFKbVWxvQ06NpEtTUYUTWmmdMyRnQ8NrPOaTXTQ1y0
ox5MMzdkBrbg3FW0ZVHItQgdLTWmKXs1et4GtVPiVjULrHC1BsewNKKzK7WO7JI0
cjnktGbZcjQltLg0/DszNaDkrbNmwSg0C19vNPY9PDUKbxW0quiCtVL/cLXeYzS2
TZxVNf2tcrWaDJo0i7T7tBNIjLWQ4JCzW52KtU43FTWS2HuzDCI2Ne2PsjPICPa0
VZbYNRKpE7bSGIA2ex8BtqUXQTbSlA+1t2WNM0iQWbUNLIQyDZkatXd1KTWTyps1
c1jks8BgfTV64uK1CU+PNC7GNbXswwE1DnxTNWCS/zRZYMU0U0hXtOohBLaSf4O0
lmb6tXoovLR4AS61XGaGNKFIq7U+GBk0KKyVtb8vKDWNPte12o2eNR1MPrSL48Kz
ZZkjNRt4EbUAQBcvw0PaNPPsL7UDDMc0vnE4tbAjSzT4JrM1K5kxND1dLTZNm+i1
0xsXNaYspLLQTlY1IPvIM5vuXrWxfqm1phOPtQYjOLVGUcG0dmgjtV2mDLZtznI0
Lcc0NRogJbO6R/w0PvdrtcJxd7QA9zgzWkmENEoKfDUBIwI1BkfZNULhGzWyeLk1
88L+NF3vozVqXAS1bUeBNSu2I7aTwtk19mksteqalDVmEo0yniEvNb6HhzXq1tY0
SuioNUUPmzVySls1/XicNT4fvLM7+2k0QqrcNELnzTOs7Rk1mO4mtaCT+TT7pjm2
lid1tVufgjReKkm1ThrsNbiRMrWVZv81brBDNdJUMDVykY81uorSMlr/HLRafsI0
Zv5vtd7ZdzUkrBa107zSNQPa17Pd+aY16JniNL7WlTWAf0w0UXmkNcGyiTXe0I81
OYqpNSKcADXPDyK1JXv+NN10SLUA2H4xllSptTNF6jQWAw+2mpWRMIZeJLWz+OSy
Zf+UNJoVljGDSRyzmtGNNUjjLDUsXcI1UIEWsxrbnzK7O1yzalM7NHM1LDU9EQI0
li9utXweMDUzo9C1GkGLNWqFxbTdWuI0pgSutGXtHTOsWpa1gG8Atg3KfbRbuR22
aN68tApiQLYO/QK1DtOmtcsalTWCIse1fgBTNR2uG7VqSl01iv75NH54UbUNQp00
6jzAtbgLJTVynq61GVs5tbGhJbWj3s+1e+tONc28CLUGdOAz93+zNVud2LQ9uxQ2
cmyrtdBNezXIlw61TlIRtJZCsbQyOyK0gMoLtH5THzWM9pY0gy9sNDXPkzVrIs01
tRiVNSBGlrVL5mW1I9istVph/rUh5Ze1CGB5tWZZrTN1mg418novNfgtmDUTe0Y0
zYJKMa5+iLWWHBQ0UqqbNNCfhDW5DIg1MjhVtYo6qDTw8Ve1kkSDNZuiE7XFs780
Y66ytYCEkjVNlwG02hLtNFKkPzVo1VI1FkKRtT5ebzXyjoS11580s4s+vTQgzoO0
HelQNW6dDrTrEvg0I+xRtC1U4LTAfNK1SOqptdhHaTSqeZezyFVmNfrrkDVaTcez
YgMjNBbUBjRqmZ+0oW4ZNNBuszXjZ3mz3ei8NP1earVdBAq1wB2jtd7Y0zMKz5G0
i9u4NSi1bzRGJoEzE2LPtCskX7RbtaS1rp2JtQjrZbVL6VS1jlaNNZ4I1LSukSA1
IG/QtGG3DzXQmHW1NnZ2teUV5DQ2pZi17bFIM42mFDTg7mu16X8aNfU8B7XKELM1
gOsGtXKKGDUdOSW1zK6ptApxIrWc7QU10nTiNNhAnLXidY80S7nptQ2gIrP6+dO0
HLw/NDBcbbQPSYM1kkJLtdjZEzQp9kM1jlmwNLvY9jXaMXSzZuvHNE0pz7OgoPW0
6yWCtCfNmzQFIKm0EAPNNGUsYzWG0NWzUr4oNV2jPbXavs619p7mNHv6m7T9f4g1
jvIYtYDR4TVjj5c0CCKVNUCi+zSbV8c0enxGtXbIJDSgEaEzePMmtJIotTOA3DOy
CZSqNChqNjS7jCW0mtHFs2JRLrWtsiu0andPtUMXErUYkWW12vdatL2HArUwTdE0
HVN0NXDM1zQf+cS02xOuNHbyjbWaKhK1OFsHNT7Bx7UyBgi0jUhwtQ48LrWGU/Y0
yxP2tCtKAjMN6+q0cCuntPozdzQg4J+1iX+ytBi2arUP9Jq0biqoNBczjjVGyfE0
GisNM2CchrNDrEi1uzwcNV376rVy0DU0hkR2tX9/A7WCDaq0MmWLNPiYHLVZm780
4/07NQoHFDUzvVA1urMJNdrEqLTgx/WzkklPNENOjTWtLgW1LYHKNBia07R6Wsu0
OL0btltFmzWeahS2AgzfNZlxDbUPD5s19TWitDqRhzNsKEY0opjGtCknDDTe0Vg0
S86AtO9nQTW+BA813rLUNQDbrDXbGaw1gqSANQsvJ7SaDnSxUyFsNXOrs7MM7Cw1
Bu95NcIxNDUjvlY1EFJ/NKBqE7KwRYK0ftTyM6jmZrQ3kBU2Vlmzs2t/1TXmKWcy
Po8iNR17n7W1dLo1CYUSNXm9nTVK+H81Wmu0sr4UmDWAGiCzrnGcNaY7dzX6bw+0
Q6vEso4hBjRzadg0R/0cNdYplzUG2YE1ol4MNRD1MzVerKQ0pa5+NRbkc7X2mf41
WoKctf8eyTW87x+0HuDcNIushbRQIzWz6MC+tHpcVLRuJzu1K0QcNV53s7Smiyi0
eKEINUgmPLUJ4hM03imeNXMG/7TVWIQ08BBuNKt6zLPm1F+1W69PtXlHsLXeUSy1
7HPEtVZ5WLRmaHi1e6wBtZcUR7WrH7+0kzYfsg1d0bKD/iO2CjK7tBoQs7VNwTmy
0C7PNBspWDQclIU0YEdAtMaVGjRNkt+0zAxMtUdaobQkMT61EUqZtOP817RIeme1
aNuRsuV8uDQD3vo1iEo0NU6I6jUqjiU1bXwANQLmczTNeYSxGAAwtW4oQzVa/go0
gHw4NX2JLjP25b00RFuutTiaDDUz3YOyiqbXNJGbkzT7ZKu0b/OPtM8zRDTCa9E0
iQRFtMEyOTVewvk0QMS+NGbGua9ze1u0COZVNK6IDLV4PV40xkADNZrgAzJ2CzM1
687sNCDFITNQRIM0+6kBtaudlDQdE8a109rftC69YbV1RCC1GgdAtQ3keDTakxG1
M2qBNCMhVDXcDQ21pu2FNWYuMbUrAKM0dVpEtYopdbUKXCA13j2BtTYOfzW6mFu0
RrZhNWt+sLQd6vA1YXottSuJgTUgGh+2ryWKNQHRsrRgtx61etwBNs2o2LFWbv20
K0DKNIiga7Vm4vOxNofANLFRqrTZrQ01zktqs77vNzRSNPc0tCyWNAJLqbTGOg21
nfa/tZ5XljQJWZC14VmMNXZTtrMGj6ozdRGXtBNYBjXg5V80fPUctAAw37DnaLA0
BuAKNT2BgTTa0Nu0csqlNOa4ALUfcwo16hJutG4iSzXWfvC0tTymNEjVv7RcYik1
DjLgtALNoTXysrS1Yn8PtR0TmLXYHYWzirUotT7P6jQCNrEzg3NiNLEUELXCAZW0
RVP7tA6WYzXg2DezoLZnMyJky7TQiyC0gHBZs8tFWLWuFTc1bcyTtNrXiDUkaLu0
rSpPs617+zRA8CO0r/bANICRyrLb8y41zxIwNWtesjQqvmk0+qfVtPDpurTyZke1
OlPGMlDCYDRV19c0A2iXtDOTXDXFKj61Vd0oNZZZALUGnFs1TeIdtYrlUTRAsfK0
e7AHNa2xf7R9caI0WRvLs0oMBjQNGxoz2lmbNPpncLQ9Fb20XsloNDZzsrXCf6I0
MC2ltd6s0LRZQBu13gMBtdNBK7XmAbQ0JpEMtZnGsDSmfUoyegLRtD65HDWjP7S0
N8zFtOZMNbUIROY0tVPctG6ktrQzD2o1M3VGslacIzV2Zg00FlaBtcJeSDU9Ko+1
I1T6NI6fkbWy8rk1SOfmtEp4uTXFFiI1iOlpNTipCbUi15g10oKAtbs0LjVuHhS1
RsZZM00XMjNcsA2z7Y4YtMDvzjQLY0Az+g9SNcvEljR+1i01OJ83NQ7CG7TZd5e0
ZS9ZNNrD47TpRps1WvWwM5WgVDPA2C4z7qbitH4py7OV0He1rXGpNF5tmTSjxlI1
I2sNNfoEzzJ+o6K0J/YTtB0slDSfAI80oJX2M8V9zDTzZLEzn4glNeMuWjVAHoc0
WENSs2K8CDUPmKm0x4gTNU2kXzUT4lA14nmzNXVv6TRO5oK0kyzKtPutpLTRjCI1
M+57NYpZaLRTJ/q0690YtbNYG7WPyRu1fjrlNOnkjbQCCe0z1lGZtDhaOLWmPnc0
tYmltF5NxTSmgXUzDcBRNGrvuDSQorez2rO1tON95bSSa5a0rWiNtCIssrReaTw0
U5T8s5COOzRGrQKz60mBNFCGubPImeYzGsoEtS1CUzO+7yy1JqzQM/1mWTTeHWmz
jqmDNUv1lLRmsaQ0ivGLNR1b1LT4Tow0lscHtZ1olrRQCEy0TRlNs/fusrTEmIU0
VisYtFhCzDQWMq40KnihtMsSOjVGVI80moW5Mp6pljNwBQu1AfSZNCZIb7NTtTey
LoTktBVZGrQLM2u1rrwrNCbyiLMOqaI0kt4kND+kBjQAypQ03S1LtA5FfzSgMX20
7tpRNKOoyzQFtOi0ixcSNd1+RLVrXRM1ljdNtdnViTV0xEU022uqNWntFjUDonQ1
Wh2UNJsclLSKQzA14000tRnbQDTDQmG1gh2PtZMrRrLNnna1MFI9terGE7XHWTa2
TS9msp1/TbXzfUK1yd+aNE03n7WauP40VpB7NNYCizUDHQO1mspqsTCd7jNrDdm0
Rt+2tEWviDUTRvSzFS+GNd1kFLO9DE81VWWOM+pXm7OAXcM0Q9MItREGJrTe1go0
IyYZtNCq/LPAro81KjoktQiyqTWC1rs1232HNf1QejZaKqwzzdpbNa7xRDVs9YW1
7tuSNRcRgLVGRwA1WN5JtaDEKjR2mmO0Ph3INDTBD7Xwd7i0sswHtdb0UrUNu9sz
nR9jtaYw1zTTIha18CS7NOwiIbWdDu40U/K2MwO5ILQI38ezRixVs2iJErPVlb40
MlyONXgVf7RrGzU1Bp1xtXNbjzWic4I1ELdLNVv6tjPIO5UzegO5sp07ajO6Uhk1
VhkYtWrOajVg/pm1+ue1siU6lTSTdY4z42xHNa2xUbQNmmc0ci+6s/7unbV9S1+0
W5hMtVDtZDU+1LS0QhJANEtH1TTzHzI01U/jNLqT87Lydxg1q+wUtKgoyjQ2xEg1
+CuPtDqVrzW6PKo0wDJ5NWN96bRhXCs1isOJMzpTJjM/nUQ0qjMMNQCV17OCTo80
JrQlNZhAC7QKOVo1vcNeNP5kszTsoho0zXdaNWZObjT9KPU0poxOs37TC7USENE0
sP6WtIq7mTT9KmQzzVTztFhGzrOru461yKo3NC4Q8LRAeAM1KtmiM4T/DjUzhsU0
2wFStPUD4jRTOYq1c5oFNdpxU7W+r8A0UeuYtLSQPjQwTJG0aorcNL4Kp7Pwwpw0
QNkCtXsuqTI3Cha15/rJtIdJsjTCpr+07eiwNfp2n7Qwyvc0ACXcNLnANTWKj/y0
LkvUtFZvx7WqMui0HmiAtar0rrOaZtO0g3XRs76qgTSA/Nux2DTNs3XWJLTKEmG0
Vj9HNSobwzR5QSQ1E8EnNZLtjDRdPg41UqT8NAASUbO1MtazVc5zs2Bp6LST0Jy0
22NvtaP6eLPTPPazvUnvMyQaojViCxg1JdWINc4uUDXTW980i9C7tE5LBjNamZQz
JsLUtMVaITQ2oYG0rTydtMZP6LSyMjA1jov/tDPdYzUFyIq0O3xYtAohMTWq84I0
6umMNYZLK7T7fBG0UCcKtZ7FlbWrM1K0KaXHtMAYOLIKWKc0ImC/tNt2ATRqJI20
3WQ0tXMnqLRq35e004XVMwVLITWgUaQzDYCANBjqh7SBuZk1GiAVNQvqubTKnAS1
JDk9tVIkzrVC0v+0QJ6ttHNnhbPwiFs10EuHNMh9/zUzZSc07giGNaqbTbUbkJm1
5oT+s5BVJrVXp7c047s/NSs5SzMIaTe0n+kRNapBcLT1fPI1g/BotZV+0jVInxu1
cKzNNE24orKJt7+zESuotCYkpjQTNdi1VrrCMw1MdrVYtBE0aSgktZLnnrRKopE0
UmP9NKDE/7Ty6rQ0FnO7tbbf9jTMjpS0I4jJNP3rrDROs+k0UjkgNVLHrDRbtAu0
y5vqNLtCDbXRQce0673Cs8cdg7UeRnU0GfOMNJo3MLWzXzUzCipPtU0albFrxJa1
K3IyNbtPjrWGxPoz5tuOMlgM5DR03Rw0q/YRNfOAjrM1spM1sFyfNDKNkzUzN7a0
GC8ZtXqeo7MmFGy0u4o2NH1XDjSACNGyPoobNRAiTbRwUnQ0prGBtEt3mbSweD20
6jo8NPUI2DQqtZWzYha4M5pZzi/x0KI0+H5LNZqxVzSotOczSCIUtYuIiLTZBZ+1
HV7CtFwXjrUnSjG1Fmlatfp5AbWqa260GmY7NB6bJbUWY8w0XbaatOj2MTUmnn00
TdDHOAAAAAD6F4u5BQVsuwViXjpmXn26dle0uaqB8zq+C4i5sv+EOfq5UTkJog+6
QBwUuCdbk7lb/oE4GhiCutpc2bfOT066DQsCODjSx7l6Qze6JW61uQ3DR7rmBk85
hyILuO2XkzjDAJi413ctOe2d8rjuO9w4FaGLOWM0h7kQVeM4sg0bupjwMrmi7Z43
0wtKuc3OlbU9Lg85vSyIt5oQOLcwyHQ5qtRXOqoaCrlW2Eo6K/RAuy2F2LrWsIC7
UnJBOhFjPrsj0Cs7qu48uz7jqrqoJQa7VebBupWdQrrNg8E6yiw7OvaLIDtDQ6I6
k/WIOvFOiDoVNpy5GirMN/KTmrrIq8Q5mojLupNSTzoqIUi6XmepObLV77m7L7i6
ZjkkupPzB7rtztc55v4yOgBwbzWqNES6xkODuWNkkbrgwWq6c58buA0AqrqABRy5
4Akqu3kkEDodRPi64mktOmKmhrpGyD45vHkOuwI+HTpSl6S6xxc5u3SePTqa91q6
PFY2uggPF7pB1yu5ooXzuAEGmzqNiTI4ifLEOrchmLqz39i6+E+Duh1j/rqjbjK5
rlBRuT9nvDpJRLo6opLaOUInqrnzQTK6wl6NulJ/+rqK8cy5ULffun0SVrl3hok6
x9iDu0mJMTv48jm7pfwdOzDHxTq0CQI7JcsgPKJdTTtkGgY90oTLvMUd7jyyoru8
eq6/utPQqLyQaM+55RGXu2iBzTtePvY6q/WqO76KGjt2Bso6mKaVOwm5FDtaVzy6
OKwLO6qcL7ulZBK6FgHOutqpqrpFHkm7ug9VuQp4iLrNj8464hMZPOaUlTsuVnw7
awxSO9AVczpo+tc7q1xsO9VEjDu9vd86s+OTPPosgTsGIYk8Ub4ePHN9fbyqi288
fm7dO6gZPTxEhre9U7LHvG4Fkb7OiD++euQ9vusSq777UiK9CEMOvbLrPbwqTbs7
YG2Su02aQTlmgJA8c9NXu8IpmDsNAvQ7NndxO0E9Rjt2CFc6vu2wuk4jOLvqu5Y7
k9MRvK68gTyIwXY8Nk5OPErcVDsqWqq81rUTPF5sPrz1Ck48WmwqOkYAhrp+aqE7
bgGfOq394Tkw0d86ExgoOyCVM7s0UAU7DMMLu7bfbbotNI45PowJunHBAjtbriG6
aoAeO2Zp5bpLQ8c6AjaLur6JAznbl0s6K/emOuAJBzm4ZRg6BpJUOnOA2rhNVWI6
DQ4Yui3uRzkwSTE4ULrUuapLwTn35S05/UVCOtpqrTnW3WA6mGPwOSM6rjog79e4
U11CufOSS7liEiO5bYCYOVaD2rmrL9O4M1ost20S6bk95By52JLoOAq9CjnY+wS5
9rJJOLr1ADkSMpK5ej/XOXgVCTnWHP85Dx+wOVqguzgg5IC53SlTOeFymzhY+1Q5
oOmZOdlwlDn9YhM59eMAuYA/+LbLggW6LfC/N3aoIrpmm5m4U/QyOUwDLzkgqwc6
3SKTORCO8DnS5285sGiKOOjWBTgKn5U5ELBAud4WIbn7NQ+4slMzuZ5dIznAvx64
8+YEudxntjgaPE65/piROdaSJjn+58A5rgnGOJ3j/Dh7ph85JniGtg2I5LYrltI4
ONK9uRqnZLlNIwE4zdHxuPpxVjgtrSG4kirhuPtSw7mSGwE4RLyqucQGxDkHXse5
Y1OgOQZ/WDiqTPm4ypTKOV4yS7njWDw6u7KbueAdwTki3jW5OjarONMQj7hwfkM5
0pfnOJq+FTlD5uw42piitb7W2rmmvnW3cicZuXZqNDk0r8A4b+7CN/68SDggptU4
dMOWuGbs1jhC5ma4gjZzOcsKJbkK29A40wpQOLQ8LjnuEEi5nn1COIVeH7qyYw05
Fg8tuswjlTilM2i54FzLN3AydbjCGIw5O6rsuEVGIDknPB+5lsN3uHWJgDia3IS1
KxCwOBBs3jhzyOy4mzxtOQAxJrkDdXG4QASmuYpMKzcD1ha4gq+RuM2lITerQES5
sxMiuSZmwri6AK24s3W5Np3qRLbQQea3V0mbuDYTVbiOeci4fhjetwZzWDi+Hcg4
K6HuOGOBWrdF2Gi4VqhMuA+0yjiL+Zm4thesOO5ZErcLwYE4IRDLN5qp4DaZyxW5
1QxLOUUrCDjD4Pw45qeqOANdeTiKL5c4NeC6uDJX0zjG0iK51JKWOOYdS7ZYDx04
ZsP5NFmOBLd4NTc3lmokOTMigjiQBOo32o09NxDbOriGmbg17q+uOEOAkThAKjc5
u05COFYAeDiNfGI4LkOFN5geEzi+Gus3nti0t5qtCrjNaGC3VXC4N0Ou6Tfl9RW4
naGcOE8PiLjrLIA4+owBueGPDTnL4vG3QyHwNmqDFDgiXLy41gDPOPMIG7gwJXe3
0rw1uJKRWbi2nkC4l4SLuOKZm7cT4si4U1QKNtYee7jBzYc3wpqUN6LfL7fd1j44
Ik0buJ3nFDcbTiK4FhZsOBAsNbdKeqY3MioXOC347Tb9VXw4akGEN92Npzcmf1c4
6r/tN9CxLzj1rgO4z+zBtwtsm7UTjDu3veM1N7Z3trYOlCw4ykNCNxlSlTh7m3K4
rc62tUOUYrg+EMi2qNoIN15uxDeH8K84xQUYOMCTsDjuL5A47EWaOAU6TzgL5Km2
oA4YNsJyjbf3lhG4yrRxNv3nbbjwy5i3y/Hst72GW7g6yaY3KtSTtzctqzdLjRK3
OLMSOHWDDTeNh/Q2chWmt4bTJDb47IC3DraLt8QaIris0kW48GD1N0fxFLhqOwc4
DqDyN+Dg3LaRn5o2CC0Zt2C7m7ewMKk1LcIwN5MQJrbNBKO1NOhCuE2f4zaiMZw3
5viSt8X7ezeYaYY2PQRAuHrmjLUeWTi34uEFuPoKqzdL+Pu3E76GNXPocrdKeDy3
gR4RN3Ipvbfwaq62BoVOuAAhUTfEcSa40IutNxRsMzgrFqw3c0NItpsMn7fdoSQ4
uMPLtxWgCTjLrcI32gwltwL3yDfRF7e2Tl4dODoekbWKxu83Gs0WODYdILeDBp03
5Ryet94nRLj4Bko4BMmItzi1Ircr++k3kNlRuEg+w7fWEr+2xVsXuH9GxTecXkk3
DSCxN33SzjaB0AS4FnlItzKcnLaG5xm2jvfkNltGRLfCOwI4RYaGtpOAUTiY6n23
JlUFNypr5DYyoy23dKUTN9j8ADcOSmW3FdNNNlXSi7dmv+S3lqOJtwnvtbcDMDM3
5gKDtlDPPDfaxXa3ZfVBt04bNLjisie4PYt3t9YeNril+fG2C73gtxYocze41RI3
xqRoNxFnuzdwt9i32P3EtqVv6DYWX4w3HYl3tzReKTiAitu2kh0EOAlIirfSY1W4
UwMFuAuI/rfNf1a3+6j7thqitzZNGWY0bi8It4OMJTdVlk+3mpwVN/uj27dsLLA3
NfTht5NPajdKBgE38Pcrt5YuCjgX04i3zdYINMt41bd+6rW2Dfbat0ab2bfVWiu2
7FSUtxPtFjcqNWA3vMbJNjuEXDe3KUo3or/YN1VAxjeCIBC3Gt54N2ZkXDXkDzO3
Gg1/tm2ExbWSpp23mqh6NybhrrdT2qE3E9h6N4seojY+ECY4KJhit8uiPzf1/nw3
GgWBN5a/uDaiGig3l78ENx5nxTcN2523znTDNs2ndre2NQu4s7zXtrZJgbfYmno3
1k3htoVbF7dSvje3AKk+sx2GVrfNOTa3YssvN03+arekwBk4QUIRuHOZZzeLtzS4
QL7RN7qHVLftSZk10OmyN5DOZzidMBc2zdDvNwrL8Tf3qhE3A7ZqODat7DYRXq03
fjqCNuvpqzYczcY1uq50Nm7sfjc990Q2Lg4FNy5OhrZ613I3MvLDtw12I7c+YYK3
B18Qt44zvbYAl++3HvCFNmVQx7YulTw3zKYfN7xHoDbCInM3c4OStnYFuDehghm3
ZTybN0NFiTVjnPg2A10ht16iGzeJG463pRMKN6EqBbf7Mzc3xoGEt2QGFjfJW4E1
m/EZt864mjaD1Ku3XhsxtyN+Fzch+yW3lYrGN5IZqTZAL4m1gFzINGsvtrYec402
OOzptpfTnzcb8Kw1QvX9NoaYejfe40c3ZhX7s807gDZtDRQ2IoyENkqelzezu5c0
VXK0NrQrwDbyYEe3Oik7NvBPpTXGIKg2EuHktnaS4rXacxC3aPJFNU/ilLZWkrS1
0jY8N/ARGLYzwiY3Xq2UtvqhkjW6Mgw3g+uHNmpMdTamQ8+2en6otfG0mbddqeO1
4jMFt0pemDZtsO02VENANyaEhjaCql03ao+mtp+uKDYQjSo2ZuzRMzMxErPqyeC2
s+JgtrEeALY7zve2lhrINphFCLeyORA3Rn8uN36kzrXAx9k2FeMEtiZdFrQSN0y1
HLW3NVVY0raOVwG30Nm1tjCUDLdbeQ43aLFotyWoUjfCJii30u+nNn0KWrbfHrq2
tZC1tkXqa7cSWza35ZVqtxVM2bZI8im3pv74NZBbHLeWIRI3HkKENvngEbc10mM2
jp0Otl5kYTbis6c2UxSfNjGUIzfpnTG3gulIN1HpLrcaID42M9EVNlW/ObdiIzG2
ZkLFtVCu1TWwYxO2QwkRNkC8j7Zay8M2E4cwNdqWhTVd/+O2lV6HtucejbbY/Wa1
kMXsNmp4hrb9M682xfIct21BQTdFL6S3gnl+NxA12bbtCUw3fHy5NrbxUjYLeIs2
IHdzN0iMwrabzhQ3ml2btA1PlLIfryw2BQEHNwDxQzUL8GA28+kONj3cjrXgwRo2
AHq5NCBhNDfy2wA3upkFNsashDZtpXi29iQst/DRJLcS9+22AAkytn3iO7boPxs2
CYwlt2Ovlza9B2i2EryetW7XgLbV2CO3E4fGtiPSh7caJ5w2tivRtkZigTbj4By3
wRcVN/mTkrZTW/s2JHSUtvKOFzaguQK3Gpg3tmoTAbflplm2pZJ4tj9CRrZaWcU2
ZijUNbqkIjbtN502xmewtgaxTbZ4wjm2EFhdt2BIK7fnkie3CsV9tU1U1LZzago2
OAMoNgLTuja969Y2u6z0NbsjizbmIOM0JhSds14UITdet5m2TiSpNn2xyzbQbZa2
8D3nsygD+TZwztQ2usRGtvHgBTYeL1o2nscbthANIzcTeXG17dPkNmb+q7LiJWE3
jMA+tlUY4TaK3h43m0+vNcp+ajYaRQM3gGHAtq+cDjfaJEC2cx+VNpadETZNKqq1
m6U6Nvi0RLeRzwM3jbsntkuTNbZGtgk0UPwpNnJBuraukOw2LqDLNRZHODazGrM2
ttUotrq2ozaj7wC21YDGNgLJJTal9YG1YDrItZWcELdaInG0agH3tjQZuDXA3He2
zR9YtW2EdraGEVE1MHLlttZOvLaa/5U106KLtqS0lrbiCNA1O0Rvtg0GbTeSqQq2
fYc+Nqiv6DWurJ00e93JtIiCvDZriS63BmPJs4cyCLdEwsK2M2lOM99HQ7f2kb02
WdqhtiLQ27WucrK2NeVsNpKVvbZImak2HzuXtuIXRDWzVCs1i+iZtSVwKjdi67C2
9YHJtk1VDDdtf3u3pdWYtiYncramqKa1ip2utQ8CxjY3J6W1HTJRNsBiUrUagpA2
xKBFNubeybamoRk2tW8Ttk1+0LVAD4yzekUgtgLFHzY+tme22jS/tvMksbVv2bm2
+PB3tgIUwjbawJ+2DYIVNxilfjazIJY2RIYiN9kvDTbKv2U1pkDRNgLGhrYQL6c2
mKWvtnqkeLb9euq21a2rNlu557aJg8w2qHu+NQL0EDfG7og1msGOM4Oef7bj18C2
FXqCNqd9QLagTui16sSCNjTsgzUbv7011oFfNl4087Vo/7a1Tt+bNQJMZrbhcow1
W7SBtiIlJDdOjG+2kJupNhO/frZ3/5c1HlZaNup7NbYIp3A2BWCitaARADZ7/U42
OiOos1ZTkTYK37Q1bVAGNQb2nDXlMyA2A+TINdrX8TVgayI2NUuDtUrOtDYsnio2
njEiNjqA5TYNJaOzmikBNOMYyTSoJqW2xbTmtmN1g7YqLUG25xkRNkZUJzQKxac2
XXiYtpiCJDYrBIA2yHGNtso24TbCDym1ztUANmeVLzfAwjE1dojXNgDh/jUF69A1
9VW8tjeKvTZG6VO209MrN7bYjjbz3EQ2QZdKNhczCTfFZcE1DSHZNdBneDRmLTc1
KIpjtoa1wrZJMoG24vjRtnN88zVCPLI1GhK8tcibXjYxGj416JhjNVKV7zY2sAq1
7oIDN4iy0TbW/Xc2Gve2NvtlzrUuCTw1B8/AtREwu7WNtm41+kKONcYDMjYImwk2
MIs2tu+qyjZCuOg24ea0NZUPmDYFoHa1nokaNWJfM7QOS7a2jgY5tunziLbz+lG2
TUA2szk9trUtEBW2tnmatl0dArbqHVo1AsAntj4zjjafrTO2Krj9NfORzjUU7JE0
kDf/NRWJsrXzydY2s+88Njvs+TbDq5e1u7s3NnO6v7ShCsA2TnKiNV5BlzZxgQi2
KJitNbMSIDMLjzg2u+H7tY1bCDRtlok1sMcGtfiLIDZWE+g1ZMywtcUoUzWjl1a2
QH4wtsaok7bEExe2/scrtuqu37Uq8m20zimHtpa7NjZwE6C2oji7NXOMCrQ7khW2
jsa9NkNFOrRts6Q1g+5oNi5JH7Vb5fY1+AjfNEZD0jVdbZI1tFGhtZYI9zYwqk62
SlKEtUC9iTNnEow2pX55tiIi2rVm1ca1gB44NYDX5jXDbgA0lvILNd3n2zWiLyM1
L4geNoJkVLX7DtE2y8FZttbJ5jYg1/O09hoqNFOsJLZUP501+v7MtarWwDYoZDs1
9kizNlnMSrX12po0gzDfNX6dD7bu+ns0ts2hNXCwYTUGrES1N26yto2PtrT31Qe2
/UsttkaDqjWlTDA2zcsMNaiOyjXA3nY1ywdCtVblMTYQoZG2324vNf2gV7bjm7g1
kFyxtdgYmDZ4KYg2ohG4NkBGlTbed4M2ifASNrAKVbYWTOU1kI4mtmUrdzaKQ2U1
fahutUgPxrWGHj+287H2tYOuiDS8ABO20OX8NTQdiTVevAo2SpzYNagFmDXFzvy1
2+QjNfKgJ7YNVR20I8W5NeKFBzamkPM1TQZJNqv+DrYeSII2JbEltqYIQjUXXaQ1
ROCFtkUHoDVu5Xa24LiONcAVrbaNoQ0zGsQOtryBSLZdM5o1zdWQtUB/szWQ0ek1
gooBNbq4PzbVR0k1aLGtNk11QDT7RV21FRnONCLuNLZYbko2JZhgtn7ztjVm58I0
PV19NR5USTX7V4c1pm/etLNbRTX9Auu15WbpNUgDAjUFQCA2ZpeENfUl5zWLegA1
o1evtFPpNDTG5uG14VUbtnom8LXwB8e0x4aXNUtMxDXayWA1Zpf6tDqHojSjlpO1
ELbNNQpjM7VKJ0k1nXHSNIOrvzRUzya25/WkNmIegbZeBBY3kGTdtepgrjZD5W22
yU+UNdLu/bUA5zgyjskbtfZt0DU4utUzQCQBNvjE/zURkIC1Zb2rNWI+czXFtoq1
Zb8+NrKOkzW6FpE2vaz7teIvD7Y/Voq1zgVCtnLeBLbtPXM0sdWatdmHlrUzoF21
8AbKtNZKLLXbK8y1i/LbNf4xlbXIAdS0QjyCNWWUD7ZIez61nlqQNRP2WzVe4Do2
W0jmtUdCsDQq8Ae1hc1ptfbCpTaOkLO2JUIJNhqvIzaN0HE233UHtpqbm7JjpI62
VfZ8tVJuCTX26961/iNeNQabMTb+KEY24qonNth0fzbObZg1BsZnNK3y4TWmw1U0
vR1ONrN/VTIvKj42JEmZNWXDVzV679Y1viPytRLuNzav/Ae3Z1NHNvU0FraCsBw2
IvquNWOs9TTx0Li2cVMStrEvjbYhMwu2xuLytKqDFDb+pSE1G1PZNmDxwLXojIE2
wLYDNQuGY7X2v2A2mmqTtobRrLRSnAq3Lu4dtc9RQrYCRsU1rQOsNc7FMzYy3r8z
UMCSNsBW6TT9CG02+JgoNK3FCTY8m760RaUdtfNCyTQO9F0175PEte3hbDVyTwW1
HmSatJIllbVA5hMz0pYTNe1zfjXzhOq0T8IxNhB4ozUylgS2UCP8tFZ6HLZw7eO0
WpIRtiveJjXIIqi23rvGtUuFMrYFJIi1BaLMtZ0Il7QA1oSxOwd3NVZNgzYRFoi1
csBbNmr6ArbNQzQ1jqPotUD+U7ZQWpczNU8MtZIcijVOXtK1HUByNVLDBDVGPA42
PcXUNLDBGLS+RVC2U2TCtbbqDzaaqiy2lsYgNouBPLZDOa62+j8bthMD6zUuI5K2
svgZNk00ULY3EjG2liQ3to0Y4bZCTgE1P9CRtj31jzUqR2Y0iuq1tZzdSDbgYuSz
NJwRNnUi6zWaCSI2RPYXNoNA/DV6Wow0trKDNQuohrWSNjo1qgsTtWI9SrY3OzG1
iCtYtVrWRTU6ZNe1TsGONROZ2DUAKw+2hdoFNV0aerY+hZy1rX3Yta0J0LUTrRO2
W7vKs6OX2LVDwTu1lEBKNTmonDT2Ayc2WuAcNoYAj7UlGQu20FpqNF6B0bX2rkM2
E3wQtXCQ4jUirBy13ntrNjiTSLWOKVw29lw6tgx6gDZD93i0Eio1NhqIDTTHuhE2
ulRAtqivxTWI3bm1xkgItAQHzDXIi++1DVaxNLgmULUYmyK2hj3JNJW0u7aybjK1
ID6PtvVJwDXjes60UqiSNZeAuTP+qSO2vjeXNTjfDbUyq6E0NZvctAqTljUghLAz
qr0RtfRmurXAPVu1iDKWtXWyVbVehA81LeUitdrv3TTd7/20YAESNWvUZLY22Ts2
4tlktu3klzZSnpS1K5GBNo3GH7VuF0Y1fkyqtK4zmTS+GBU1MqM1NrN9n7PopGg1
9prJs5E2hLXtjwq1/wqBtU00kLYwano1awiqtv1Q3TQon4e1chvFtZOb/jVPhBA2
VWsUNADNqTTt+au1ji07ttpLqbRQ7BO1xmD2te/ZFrVojkY1xrVOtkWcvzV1whi1
LnIYNirTdTUz4Xc1XZ/8NJ0yzLRXG7w0mpYqNB3IfLRKNSM2GjlLtWP+cDbAmtm1
JDEMNiu+xrVqmDI1Y5wOtpYY3zW6upE1j++JtZiu4DWGEdm0BvbeNc2ZkjL7hjY0
BJK7tHJDmTUH3JG0PX6bNV3a7jQKmcc1gLGCNZACtbNGAwK1EKNotR0T9LXwT560
InyNtSpJu7VyQqqzPgIQtcZ7y7QgKEE1KJnQNTYDeLQCEoG1/UywNOr3WrUQZZa1
aPu0NbMYy7UAN+001VkINWieGLYaT201CyT/tcu3EjUufSu0LgGStUfYozWKgRG2
FOUltIVArLUQM4q1BhMLtr5oobVFth02Ix+ptRIzZzbzpt+zs1TjNQam3TW+/OU1
7o0kNo1FMLMa36YzGy2WNSZXFjQgD401brWmNcD7AzUiu4k1SvsUNvAYWrS7KHo1
0EHtNBXVFTVi2zQ2ndsxNCZoiTN21QC1HZ8VthE1lbWAV1e0VokvNeMaM7WWrwU2
JUYGteiNATVgrJ40ld6atQYLDDbTx+61c7JANDKHG7Z+Pss15ioONju8rDU+hGY1
FpOttItExDU9aV61U4x5NI5YKLSWJ9a1gK48tDfaRLUV81i07aXytHo+IDTehkw1
LYv0NLAGirQI7Wq1BVPOtcNhuDWadQO2dZkQNnuma7URIx81mgO3sROXfzWOoU21
YghONcLffLWga1O1agU2tVttFzXVPpI08rdHNW2iVjXjvnI2LuXwtGSrgTZUTyE1
MyQMtAg0QjUqvRe0RcZ/tUWp7LXDyV228GUAtmhuHLawnvSzZvuhtYJ/7jVyOSY0
81vKNXN0OrTDby+0QClTstPcoTWVN5E0dhpNND3TirRND661PXLPNc2/pbXiw+e0
phOAtbm3JbWFsbk1ZQnItVUWpjXSdg22YquHtM/pvLUHy8C0WvSztBCsqDHK+a40
RuNZtLIBF7WKlkE0rrh8thq6EjKC43M0pm7AtB7RpbR2cza2Bv+utX1klbX+CbU1
1Y4VtVZbyrRmfaK1MNxbtbYIvrMY3u619IwRtc7cKzSArbo0UFtYNT+PIjUV1nI1
59m8NTry2DWgOc817naiNCCxWLQmXSsyrdBtNQJPq7Uzz841wn0qtodNRbXmz/20
IPz9sjfgATUmEdqz66NvtOirc7UCRHG0nxsnNVbtCrRAaHI0q2LPM6PLcjWxQp21
WiAHtJpZ/jFTabK1/NjANDWJzLQAdVGybg9dtWrOzbQmkGS1M2hQsjOpIbPNrXIx
2e2qte4Fs7VGzvY0wMGwNJZCCzQlMPA0i2X3tIZjMzXyboE1isCcNUoxeDWaDcU0
V19Htc3x5rX+XHy1viYZtePRIDRkEo011dRbtfKm4DX9tJW1rTK/Mz2fJTYaT4s0
XZ0uNgZzPLNIWVE1aCOlNQPtcLXyQ4Q1gEPPNcBTtbU4jAY2m2YltQzMgTW+fqM0
SuFVtWZ4LbWKetKzYsdStcqmBTWzmdsz0wuPteYA3TVmG8q1AvuyNWBL47TDa2Q0
tQnttUzmwzVw6aK0s+lBNby/HTWi4IC0WL50NQFnybX2FMe0HLsotvpeVrSqP5m1
76aOtMvVZrVN5nezarCrtE0iOrXuL5a1s6/CtYKvozWeGwW2NX4ONiOXW7TR7Co2
ia2qNbIckzW2qE42oLEptaWS+jPyN461PjPKtXp7wrW300q1QwQMttu0nrWwL1G1
cM9mtQCbaTRmWP6y/5fCNT4ozrQc6Kg13QsyMyvemTUYdre1y4V4Nao2l7WGZzQ1
c3uqtQi+07VmwZs0ym3xtTKMqDUHGBq2y+guNvQSH7XdPXE1jy+8tDD42DTlG5G1
skX6NF1c/bWTwE40sxpftbLCerQDTOy1AN9pNKKHSLWa+pw1esUDtcTGOjWaSG60
NhYQNd91pbQWAdWyCPEWtCrDMLPe/ic1NTbQs1BTlDRIx+a0w//yMws0xrSq6d00
Gk0/NQPZTTU71vg0QiP7NApn1TTmIikz0jJ/NePUyDV1Dw01WL8AtKFapDXLPBG1
AEoJtMp0JDUmT9k07ihmNRaLAzVrnLe0LhUdNV4+GbaQqXw1+nXetVhiWLUusAi1
iy6ytErTCbSWvIs1zljxtDbq6zQOoYMz+zPHtGfkA7RSUyO0PvJytSYmQrOzmiu1
TQQQNZqlfrW0O6s0do3Uta6MsrTcPqq1POy3tSo3ILWqwyO1A39lM0sJGDXmM2W0
Wj2mNBC34DTjA3K1ymjrNSMQYTWjDck1K+mjtB6CwLM+Nba1pta/sxNQQTN1ZxK1
a6UpNeuqBLUTNls0pE0DNFZKcbT4FcQ08jQDtTMtXjKzA+O02i8AtB0I4LSC16o0
xfIAtZATazWIcoy1KwOpNeUAf7Vw/B80faektdc8QLVuCZC2xgJSNJiZqrVzjmS1
2uBqtO3D47VaIaS1SNzCNPamtbWL5GQ1KL9jtSHlLTReQEm1+s3rNDMk8LSPfYa0
Xh8dtYpygzOwhW60EmksNatxTbXuRR82TVSMtZJiyjXDX9azGEQptTVkKjUKNY+1
gHaBNKEGqLX1uPq0rjkVtYz2KLUKvbIzmWS2tOJUnrSDD5i0y2qvtCpIm7UqG8w0
xPGStDtG0jQG/qa14uCsNMQGtbX34gu10qxMtarWq7St7NqyFegJtAiAhTWDvtg0
ctYTNSZDNjSGN9s09Qb1NBAqBDJVeWe1Ovn5syCBCDX27WU1ehsgtS18/zOt0xO1
Dh8otPIb9rTKnJg0AGilNMTQorPOvWA1Ff8yNfKItjS2ba004n/VNB1jtzVauVq1
Uk+SNRNusrQIj1e07TqKtR7if7UT4Sy2AphmtUBSCbbItIc0xpuJtU2XSzTzdMCz
hfceNZNrV7UAo9A14N0htcL9jjSjrAE1+9qntYYOy7S2WKQ1NuAytR5uzDU2vks1
AxLbtFB2gTV2Xg017eiDNaXwKDZjZMY1nayKNAgTiTXuVwEzM9XwtHtlJTSCwxi1
nHMrtDPB4bQFjuk0DhuxNWPt+TXljU41OJonNa3YorQvgbi10mUjNazZnLUdU400
oK7fNf9TybV2I/Q0dU27tCqkwLP8L4E0njTLNIWaVjU+eoy1dPoFNSjAjrXKj4Y1
dt+hMyZaMDXNYVO0NRtlNPy0p7TKoAY1GU3FtLBjTDVb7lk0/fGJNPCZUTRuJ/gz
eHStNAjgRrQu3Qa1jRYkMnRKlbU71Ga05tljMjvsvDRD99OzB4+mNSKwJ7U79R00
bsuNtd5zErVS56M01dY2NK5jLzXOC0c1APAHNLozKTUaJ0q1+AALtHCFZLURL0W1
igTLM9d1hbWQeQU1fsYlNcZCYzXl+Tk15Sf7NW0x6zQPsp810z1FNZLjQzSbxtq0
etvqtH1MCrXObum036uXtbPxDLMgd++zVXQgtSuuTbX2L4QzoyWJtAIL+DPbx5w0
2qoJM5k8uTTTnVe0+p+qNYGNprT15BgyTbvtM0ijyzTQpFS1rmrSNMtgXLXGvgq0
LxtHtQt7rTQgbd60WgH6tP1a6LOUy4q1GjpNtQKSqDRaNXa1JgvRs6IXtLS+h6O1
CG80td10pbQCxxe1kHcRtDThg7QYBGG0MsmitPraV7V2FMm0SMgatYzWKzOLLiy0
JoJqs1UA3TTcGxo1YyBRtO3GbzU1E4O0+qyXNKCZ6jP6XQE016ihNMYeSTXWl181
vTdONY36GTQGnBo1U7oltUYkhzRO+4G1EnKDtB3C5jSqfzO1biA3NS2tprQq5i+0
zseys45JnLR1HVa1ZRbqM5bRtrVY/Cm0OB3wtW4iBTQiO7q1/rbGNMavADOmIQC1
av3stFzAh7WtgUY1uwYdNU/KxzXuqHk1zc54s43eFjTGO36zAj4NNWbChTO4oaA1
QsKjNKJ2rTUWtTE0TYRusrXgeTX+h201+gm6NeMrAzWP2LA01UdgtKh5D7UNjBay
TvA0NJ0iDjRd/GC0A4jXND5DgLWdZdyzvT0ItT7OdzTW7iW1u9EZNdPkN7XTkOoy
ATvCNGEoSjUUS5g1epbiNBofujWj3dm0HV1eNTpXT7XCwhM0uCZFtSCN4TMek180
TqSUNZVX3zToNqI1xlyTteMbaDXW04y1vMwSNbbDITWAmvI1TvY5NfJiBzYzr5ky
w03DNfVlJ7USMQ00bSuztMNTUbTj2nk0IDm6NOgZ/zSticIyq8I5tC2rRjUHdye1
pqnetIX4mrX1et61LnN/tV1T3LRDoGe1DVMxtQTtSbVoW1q1yro5NGXVwTRahq00
jVSUNXM6YzT18yQ1Xn7zNHbxtDTKTFA19vqcM1bqgzPOPE41e39pM1mYMzXNg4Wx
qLmvtOCq2rSiz2+zHX6pswt7erSqQUW19gUMtXvAI7W5lKS0KvaSNFWY6bTdNIk1
G/RfNZ5W4DViSZk0VeVfNRc2jrSM9ys1Jk1MtYw4pjXqtcc0Qe0ONZY2GTW9wm61
mrkTr3rtwDO28Ey1yEtbNLbdhrWvfKu07Xz+tCPZJDWeHwK1ALTJMoobbLRmRiQy
sJReNZp1ZrROL8g0ywxkM4BeozLKy001aLRaNej9yTWgfQ+zHZrLNDKx6jR2Oii0
2He1NFWKljRMo7E0O+SHtP4WOTT60k00yF7oNP3UbTWakxU12CBsNU0o8bPGmPs0
c3t4NCIiOTXOvf00o5FXM2JAzDSa+TE0ZnwltwAAAAD2YiW6rTptvJ2/pzsGuI+7
YBvluJv2GjxAtCm7jnQ7O4p9xzp1UVi7iUuvO76OIzv+MsC71vnkOm4mArwARa+5
szt5u6ebmboDWHc6M/TKOWO0NDoN8IU61sAQuRxDrzklq4m5Sg47ur1yo7iGGxy6
lYSNuS2xzTnZjZk6iCVEOngjBzq6SVI4IypqOTl4hzjgrtw5/VgsOKBUcDlBXx86
zSzeNn5FODsa3d+5yFaGO94qZrsVDW472dA4vFhn0zteCxm8PUyVO1bFj7tSlYE6
aQAmu+NqKzn6x5y6BZAUOt38qLkAFrw4cGjxN/0dezlhaEK5ljUJOfo8mrmQjTM5
sIwZuQqrlDmOQ5O50IimOPpa1TcWboq4/tYGOTdiorjd1x04hue/OHMySbndHM83
LaH/uKC6cba1HAO5dWP5OBXQTLmM/Bw54LCFuQoGiDlaleO4PIoyOYNY6bci7lY4
EpDZuHKNbDdnAA25Bp3wuKNS37bwD363kofluLAA6zaVEm64Dry4t0kTADhkFsK4
ZYaPty4xMrlIJju5aqSGN5r6CbmZQqc4MNcHODiaojh93eY3pmzdtvTFkbh3cA02
pnKbuLVGn7jDIzS4CKk4uCZj37auVEc4uioFt/7a9jiS3fU3CtO0OL9FADjqSNA2
ccmZOFqtKbjNkZm4W6ceuc0yrLbg7XW4n5eGOMSZPzgW/043U255NwpYjrjadLA4
CdDCuOiljjhArO64zf6gNA0SF7jjmKI46UslOPTFCjkdaxA5QMmaOA2b9Th6LTs4
ai1lOOXxtTdZ+h25K0VFuDpZwrg3pzM4ybg1uBAFfDiGC+e4Dg7qOE1AUbiwI6U4
8GUtudKhmjlGJ225brFhOSufw7hCCOS4tjCeuAtt5Tc0/QK4Ddu+Nng+WbrmmmE3
Q2SguhnFp7nRekG54Ae3ODOew7aWU0E5A1piuAZdkDi1P744n26ZubjJFDkd2HQ3
skCdOPJYh7dA8U63oh8fuIB0/jYD4aI4ZuHsN1YJkjm9OFU5rTseOV3Xtji7aN03
nOeSuIPUOzky2TW5yjvdOLoudLjHxjK5ogznuHDKujd0vhe5Q5Aeuf84ITkww2y5
5kdSOc2TOzit8Ay4W5SUOFpDg7lW4SQ5exiduZuBtjl9E2O5u4ZhOYZaR7iJbhq5
AOeKuabwkjcRTjm52p9Guc0MeTQ6smu5FEYiOUKfaLgmRS82wE4FOcPRILmgFmq4
UliRuRUG4LgmCcC5MIo8ufvlEbotN4M48ou3OLk6mTiY1a44AyIhuQUjcDng03k4
0yHFNj50iTkqfpM4JplEuCCp1bhljrc4+oXzt5rvy7gDXoE5pieruZ03VbhyAdK5
WKt0uaUFhLhCJo85TfP9uMAgGbhFvU65UJ6wuXBqnLnGzGC5REMoOYALrbdKxR86
PY7uuJ6aVjpWsMM4xYibuUqccblOuWa6jqEDujs+YLpqze25bcBMuc1oLbeuxRW6
ucHHOXD5rjmqkoA41nHjOZ2I8rngqkw4CpmtOXk9rrljkUM6bTF1usEsKbryFeS6
quCpuQuODLo4pIa6dnS1uauByjn41s26EtQNO4bqCDtA7Rs7PnnkO2BbKLvx+Bo9
jc3COoVu8DwASoi4i2h8vGLhljs6edS7qOpUO+YCvTi+9rS6u4sZOzMcyLoAxGk7
0NDTuk6A1zo3ryG67iiwOO4jVLm6M8A5v3WGOdBlbTnzJJc5LqhbOJKllLqzyw+5
PVf3uS1P1Dmo7j454vj7OK7zUbiHdjI5xoYtuVZ5hTnQYLG37FCaOTWunLgYmgE5
6sGBOCYhRjkIl5Q4VFVJORdqqrhTRiQ5/H+iuWCigzZmKdG4Jv6AuACB2ThVaFk5
QAhKt32v9jjiwra42DNUOOBsqTfptAA4w2CKOEWzjzheelO4O+bqOKYG1rcgIy03
rp9puCCePjiXtAy4wC6DN+ahAjcTJ363laiENvIsYTZ+kzw3AB1DNl5pGrb6XQE3
xsAFOM4sFDgzOXc4w0qcN3JPO7d9OdG4SnYMuWCPcLeGlac4POWiOIB4U7lzhFM5
CwoeuVqcjbb2EGu5eh9OuedZGrmekic6xTi9ukNp0rmQlo+6FLyHuvP7XLlmE6u6
RCY0vJbVqrs+kFG8FAIEuxSSRrruErk6AJ0tNzjZgrlCp52401WrOuaBBTr4lpA5
I1/WOJp2prnd5iS4QA/zOYrrlznSLG869i4yOZk/qDmodGs5MnqfOBL1OTncRxs5
WrCLuPB827gtnDK4ksjWOEM22TgF8vO4WSOKObaoRLkzlmE5ohbEucrD2Tlmsoa4
tk9UNxAm6TgjvJW5eHmCOarm0LhdNA24/SjTuO3DB7koYNe4ANUouTKu+LdmA3y5
bsOrN3JnILmsXRs4IuxIOA/PM7jQKes404DFuC19HDeTYci4NssCOW44BbiD6Sw4
JEKiOJ4HqTdLJws5dgkoOPGRMDj7zOY4hvhgOOCQyjigQ3i4PCZLuKYydLXqouW3
1NOXNwgwB7cgZIs4dc5ROLmYrjjarlK4UjCnt4aj0bism5O3du2RN0unFTjxLTU5
9U9sOPKBNDm2aAU5iyQZOero2DjNnV614h0oN4p9C7heFYC4QC2OtZBrzrixgRu4
HElKuIYRtbhqMSE4MDHjt9bnGzgGIFu32FF4OOZPnTckpo03om8VuC1GtjZ7K8+3
YTkDuG99iLgVnaG4MxdSONBDbLjjA0s4KMdKOBPy27afxpM3rk9nt25mJLc6pfI2
5rKwNy64ejdmgJq129aRuENVADfTzPE36kvet7Y7yTfq7143unuXuAD8lzQ+/Ju3
GvFYuBZKwjeNGlu4JhDttrPK1rdbwZq3ON5fN5XEIbjOTp+2xoyguBrIwDdGQ3O4
RdH0N9rElDg4BQU47Y2XNVM9Crj63mc44DgwuNoUPTja9hM4CO1LtyOfFjj6g/y1
KF1lOM2/bTUFWhs40P1XOOfskbcGftY3RW+wtxRokLiE7Jw4Jr1ot6Jui7dsizU4
3z2VuOAcK7hm87O2MIZouIrYEzjGLIU3fNEBOG7wujZVbk244LWXtz3v+bZGLx62
+wBwN4Viabd9yFk4rWCftRKVmDgKZ5S3uiYuNyCdAjfrS4O3DkJMN4ZeRTdGB563
Xe29Nse9zLfP/xy4pN3Gt1kvCLjaejk3Ee8Xt/X5bzfnhJ+3yBKpt/o7YLgpsoK4
wD1Ytydshbgr7LY2wtInuEaODziSD+U20yQfN5wUyDe9tQ64I45at5G2ADeYusc3
VIzDt1JvXDgvXyC3Y54rOMNCmLdG8Y64s2AtuPAlNbgKTJC3S1NPtyi6CTc/5je1
VREptz+HPjfQTJC34sAuN8KCGbgDGM03OngjuPD0gjciPjA34GxrtxbuRThmN5+3
8yHrNR3i2bcODgi3ci0IuIJjD7gro/K2r4vAtwmMAjcXKY43lCWfNrdLOTcFLUw3
RqjqNzYi9jf2bUG3GW6oNzNVjLSbOkq3KKBftlfLC7a/PMS3YvuCN86J8Lee37Y3
VwiUNwqfzjbC7VY4pk9nt0BtZDeicpc3JSefN9By9DaZyT83AKw7N9iP6DeFQba3
Y+HiNrb2ibd6yyK4BUHltkrsprfeD5A3Kg8ftwChO7f+dn+30sA0tsYcare2+H+3
cupPN0W+hbdbrR046XIMuJ7YgDemSR24cSq+NxmfILej6bK2apSYN83lEjjRgIm2
gvkzOLcyC7cugqU4QHBttn5NgDhQT/U3huJsNyqyRDe1bmw2ZL7FNrL4yTfDtqU2
ejBtN6DfSbbmz8s3yuoHuO0AfLf1cbO3qJRWt36FD7eofCO4iryyNkmaErfSJ3U3
Iy9XN/qU4DbD46M34he2tgAF7jfY10u3kLTFN0DpATWNgCg3khRMty6JTTcdRKq3
CLB4Nwj4Kre+/5E3gUeqt7k/QTdto9I1aZw8t4KLqjYzHcW3KpRktwKaXDcNzkm3
Fdr7NzKTizZdowW22gkLtpqM6rZGf4Y2nc4VtzmhxTd2ZgU2jVUcN3+fnjdOxoE3
rdwQNYy7lDbF7z8288GoNr1gvzetF6s1PU/cNgqI2zai0Gq3o77wNQ092DWaBNY2
tnwbtwtcr7XwZU23dlKrtfX2vrYi6j+2OqhmNwYs/7XfMUg3w+eltpB4kjW84iU3
NzeXNtoJhDajKhK3NuuFtVP+vbeShkq2Eysjt+yLkzZGiQM3rl9tN+2SgDaUzos3
WOK5tl0CXjYyJlY2eqoQNfPp7LRrKQ63vb9gtkoxJrZ3Rw+3JS3BNqVTKbdInRA3
FmFQN6kvjbUbdP8261bztcbvczVrKam1/gxSNgAz9bapQrq2nM6DtoL/JLfzF1o3
C1OWt9btcjdDu0K3wge+NtoaaLYmZ8i240XetjO+lLco1GG38vGZt3XIA7fm6Ue3
LvdUNrOJM7dFVUE31p+RNpjUDLcrgx42U/mwtfBYeTbCxdM2rdvxNrobUzcSOi+3
KqR6N/rIMbdCST02i2xaNt2hX7ejMnu2OBcCtvBRxjW6JSq2icUfNvJwvLYzTNc2
bh+uNZoAmDVx/xG32vjJtmj337Ym7Ny1mmHwNh0HUra+q9o2ce4Xt9D1ZzdKcLy3
SNuUN84YwraqR3Q3fQbxNqDVRjbZZ6o2e/WjN7P75rZK20U3ANg0srOUPzPFB4s2
hXoLN/IRNDbA3I82hUwsNoVOFrYbths287AMteUaUDcBCxA30/s7NlBtpzaGUp+2
Pz0ltxJhRbeqNQK3zfIGtp96qLbVVvY1qaxGt3MRgzZ18pe2xu5MtcY8NrZa5DC3
No9ytnL2o7fiFMw20bECt9TkljZQCTW34yMnN2tUvLayqgM3sjjYtgo5KTbKhRq3
aj5WtnrcHrfjLFm27Zu6tkNFWLatyPQ2hrvVNVSSEzaw4aA2/S/JtlgCWba1Dk62
moNwty1HWbfYv0q3SlYttuuYCbcD8AU2LOkeNj0x6DadOug2jIAfNrHIoTYaswm0
HmFqNX5ROjdRkpe2wre0Nlsl+zbq0q22EMRkteM0DTfbw/A2CkM5tjqSnDXVREw2
hVk6tvgtKjf9AUC18MH3NoDYzbNooIs3Bu2StqpfGDdt/BQ37jI9Nn3jYzavkxg3
mJfpthodHzfqF3W2/iiuNnY0HzZex421y5CANoKCSbc6rxE3ZtGktQirX7aG/LA0
FelKNt5ry7aKhQk3g9L/NVO1GzZDyN82IKx4ttZozzZ3zSq2q9rVNorZDTbVE7W1
ryygtVqFHLfKNIw1REELtypY/jVAroe2jYIhtUDmcbbSHTY2asTStvbd1LZTP7I1
1kGvti+1o7aOQs41C86Ktk5ngDdCDCm2pZQoNitfNTb8MZU10FOmtQ0r/jZiPVi3
yjVwNF3/Hbcwhuq2hq+LtdjYVreWHJs2sGu5ti04trVCf8u24juyNots37aFN902
JT24tpolczVmZnCuCks8tfPjNzdNk3e2yiUDt5JWITf6boe3KEmttvO8e7ZKIvW1
52aQtchb0jbTBVW1HfhTNhZYGLYjtII2oOZINogm8rY1FyM2M58+trML/bVLMBS1
/VXltR/SOzZeqAS2lRzXtkAZSLXcR7a2FZyGtqbI9za3gMi2djspN3OgXDbm49U2
jjswN/Di5DWiQK01XOnINhOXRrbyxsg2fZ+Rtt2sfraNuPW2VhWuNpu287YaLsw2
U/eANVoxGzdqOZY1CzXktDgXmbYdz/m2vshbNlyjK7Zr9Ve2EnebNtjMCjVwJ3s1
fpWMNlJiKLbi44m1nQ6mNUj8ZLbNb3M1rbWbtggUHTc9dH22XcieNpKBgbYNi801
EHtQNtIRPraaLpE2zQGvteI2EzbmpG021PgktWPNmTZt6gQ2s6wBM11KGjY6tjo2
pcQLNp0K/jWQ+B82nBVHtd6Nsjajd1w2dsoUNj77DTeaOduwwjVMNcCoEDXbtJi2
vRXXts3MdbbWm3i2XjArNqp8obX3L7Y2gpm9ti0wKDa9aIE2Rr6wtgo95TaFK7q1
oHzwNWpcMDdN5+M0gei6NhIuFTb6l2w1BZLGthvUnzZI2022MegnN6o1sza6jmQ2
bQFPNui9BjeNEtI1ocWhNcyhHjU+Koc11IZEtr5rvLY25YC2Pf/mtpSltjUatro1
REsctnigeTYSWNk00nQRNfqcADfm2pOzF3wFN8DT6zZ98ns2tUTFNh+RA7Y6xPwz
hEoQtkIDM7Yz422xYGmqNJ38mDVOqRE27P2Yto136jbufQA3o23hNXeTqDYWH7G1
ukRKNNN+qbTL2cu2Y5xftoD0jrZtA2m2/QIrNUOjyrUsiIy19Reutp2/zbXKyIs1
jncytlEppTbObDe2MPHxNQbQ2zUaFK2y2pCmNcq0/bXjVdA2YjE3NnWb+jbW/q+0
boVXNspcCLXFQ882X+GbNY7nnTag1fu1U/6/NcAenrMzSmM2jgtctu0QJDSzJxYz
nj/ItermkjXWJ3k1YMHvtVgD1zS9kUO2NL4ztqgqm7aadhC27ftVtg3+DbZagmK1
HiKttq2RHTZP1LS2BnueNeDKOzSIayO2Smi/Nmo/KLQAMsgz7tGDNv24zbU2iOk1
V68/NcXDlTU2eg82tjSptfEXFTeF3z+2wQsMtrg2hDUg1rM2o41xtloO8bWLOEC2
qj2XNTVOlTXNnBYwl1oYNUoa2zXGonI1c3dZNiJzWLTGdgE3+nlGtqhKBjcvohe1
x+4YNev8OLZgInQ1/aD/tc8lqTa6vCM1KYW+NuavCbYijkc1Sh7/NTPMMbYzgvc0
j76VNV1ToDVaUvy0tA25tr1hVLWMi8K1ai1jth3A7DXDTGM28+oqNWNkHjYygo01
/ZnyMzGQOjZu3o62Y72NNOjzZbbVRH41A2C+tb/AkDbxs4I2i2CSNrMgiTZwoEs2
K20FNnXwdbYEaRA27CYttjL6lTbD71M1jwFMtZ6FmLWmZjy2cMCXtTMPJTVjcRG2
Md8XNm7G7DWWHfg14AxYNg27XzWSOLO1TZjVM/ldHLayAne1BlpRNUZd8jVFKvs1
atZ1Nl3C6rXi/6o2tJsetv7D6zUY6X81fXFYtgtoXTWc44O2QH1ONW1E0rZIax+1
tpoetj1faraGHy41WBj1tbfQozUzfNE1ewWUNOGTODbO9RA1jzXINro//TTTaWe1
GuwltAMBVrZm7yE248x4tgjTxTUUsho1E9ISNVP4hjVbzEk0thGHtBDgmDTwk+q1
fu+6Nc6q2zT+wSU2qhemNZJ+szVTdw016hVDteoC5zR97BW21zo0tt3HCrZwcb21
PVm+NaTfljX2h2Q1ELr2tCZsfbQIkpO1N5aBNYYmSLTI5Cw1zkxbNZA29TS9Wjq2
2vqpNodVoLYQeSs3/EMstq4jzjZOMne2qrCfNVBVGbYaphUzM3t0tR5H8TUAwiQ1
yuAENoufEDYdI961alG6NSg34jOgUkG1u3A3NkuNrzWYUo82PRP6tU5yP7bbBY61
p6mGtqJaDbYmcpGzW0yRtTsQ4LWu31a19kJNtaBmnbTzNAm2YkYRNmrpirUg8s+0
g7WzNUubKraeNoa18UWlNQopozQFS0Y2tOYMtqIcUTRado40rUP5tHj/yjZlFLq2
Il4cNkP2GDa+iJE2Mk6itZNamrSnTpO2jM3FtUAUkzR9o9m1C8ghNUh7ijW7E042
z3cWNrq/gDZDApA1GsgNM3+cljXKuZg0lMs/Ni1V/TQNgEA2nYXWNRTQhTVuXPo1
8BjVtZ3HPjYyCwW3EPNZNgZrT7aAKWU2nVVHNZ7HjzUuW6i2ls/3tTnHObZDA/G1
hg43NRvKKzaGoG81+vXUNqx6iLXu3YI2ZMUMNVvJY7US+GA2NU+htpPRMjTAzRi3
Z0uAtXWtKbYJTow16VMUNnVLFzYo7pM1xoGeNlpiyTT3vIU2zTzirw1h6jXWq72z
yOWUtb64HjWj7mo1gamvtRKJYTU2QUC01kHfMx3ZDbWaVoozNtqCNWr/mjW6HNg0
ClVXNs5etTWDpvm1G4pZtKJeLbZocx216ucvtuhcQzU1H7a2TcaXtQjIILbcrIa1
3DuNtU1D/bPt2LUzYMrSNQvVgjYqExe1AmBANn6NBbYYItc0W/2+tfLqMLbGshc0
RnpGtd0HljXFbRK2mC6gNbJdwDRAfQ02Js3LNH35YLRuxXS27PkLtgpl8jVC+V22
IO0bNgZ3hrbPAZy2sug5tjL+MDYoUJy2atspNpkpPrYuvw62akYFtoI04bYSqFg1
7tubtsJvxzUde5q0NLLJtb1HKTYOziG1UhMgNtA6vDWo8CY2rrFONkpGxDXTE+w1
1gu4NA4gwLQkIhI1+iSWtGIuNrat2AG10PBZtViJhzXWb761UsehNRqpDTaQ7cW1
0CBnNbqrjLYpvsW1MIwAtlrf/7XIEw22xQZKtPCdm7XNrU20VqqsNfGigTWbAzM2
/dodNrMXtrUk5Qu2hskKM4UawrUuLFE2uB5dtTD48DV2LmW1q9VyNvJ5bbUb8Vc2
oJtNtvzTizbOJi613ixWNrC7LDVm3CI2+1tFtsc8wjUFDNW1/RlDtJ5f5zWgWwC2
gAhONQZ2JLVzDPO1A3cQNSAutraVGrO1rjahttazsTV1Szy15j+xNeDIrzRSnh22
OAWXNSAsCbXL+Lg0ns0ItYbU5jUA2KYzAJaZtLjk0LXF+Xq1CyDctRtHZrWW/dY0
jZ8es/J2BDVm2Im0E3TaNCNoTbbHzQE2Ht5wtlCQcTa4M8S11BiLNoKkS7X9BoI1
UhzZtM9dEjUuaXUzp1UVNu0w0TNAdjg0knETtH8VjbUCIGW1DfpxtXG7grZ7EJY1
OxqZtkb9WDUYaqa1upW5tWwwuTWqNhE2QrQ2Ne62QLTjRYC1sN1ftlEOurTWuT21
6m3RtULOJLXAm501NSJVtkVHqjWAwv+yQMIBNlqd3TXAKmI1AKVENcnLyLSCcQk1
KsrINANe0TPaABk2fkwdtaBvYDa9wuK1cgXhNZCPurXaGva0YufStU4ktTWh1sQ1
Bq1dtXV+IDa1SY00k24TNlqQZjRLPRU1pcUutVATvjXqz1s0YJ2fNS7rNTUKxME1
oN2KNVZGNjRKQbu06swdtdtyEbbgU5azzRGytTPmzrWoHQa1w0YZtT19c7VSEm41
LnreNd0HODQCZHu1M0gRNeOJirWsSa21kDrONToICbbjOQE1ZjJ5MzYeIbYOX3w1
xh8AtjgOCDW7vEu0JhultRYGnzUqdDK2WlnWtHJh2bV6foC1Av79tQvXD7Wr4iI2
Sueqte2YUDaKhQS1jpn4NQO5/zSNNeU16uzONaKHN7QwbgW13YiSNSoedrSQVpA1
CNHYNcbNZjVFW8Y1osMxNnNrp7MuyYE1IFdeNfJYHDXQzio2mit0snBpRLTuyDC1
xeVati3fRbW3+IG1U8l1NairSLXlUg02bugYtYG6EjV7TAQ1ztm8tZ3bBDZwLg62
Gnp2Ml2TFrYEqAI2AX49NioxCDZ9R9Q1QFWis2VNrzW7tW61w65ONYgtFbRF2pC1
G40nNGRwC7VSUZM0aSm/tLj2ZTSLaSc18eEENYWZyLT65vs0aMLVtdpvJTaPoQm2
dCkwNnU3o7Xq+L414I6jNHzGtjXiiBm1ohI3NRABRLXLgC21k//htPQSQTVaoo2z
42URNW3yUjUNVXE2jpTjtOm5iDbdDVM1jV95M1i3dTXL2nkz4zwhtf8EBbb2pTG2
cFggthK/+7XQzI+zmut0tdiP4jWw648z0x3gNct3xbRkGbS0AHo8NJVSVjX7v100
44bDNDAzfrSme5W1Um0QNsKOp7VonIe02OE4td56N7VDtF41+onmtVKFDzUyDSS2
s3JntaKuzLW2nlK11JwptQw3ubRmaCuxwNS4s3O66rRCCW61yOKCtuKuKbW2NiG0
SQOKtOqbpLR9EiC2DQO+tdJxRLWKCW0191VGtUp23rQGvb21/NA1tRa/i7R7Hge2
a8MTtcUuGzQM3541KnNoNcVYvzV16IM1TUjrNTbG0TV9HMc1ZtlQtGrQXjSlHTs0
S0afNeK7drWRJsk1W9lCto40NbWG+760rueeNDF5QTV/bR+0q23ptFAASrWGmxoz
WRPFNLP+Y7KsD4Q0gKwYM6POMjWICpK1Tb+CM8OlpLPQ27W12CRNNWDk/7RD8eE0
gp78tOb2rLStfmu1B3SstP2OZDS9tDO1eyqctUu+27UAr6o0A1T0M0KQFDX1qN40
8pQQtIOLozXLq1M12SjGNUDARzXqp9Q0qphbtbqXDbZFJf+0hCaateC0CjWIkHQ1
+oOWtHIKxTVGbay02sHUtEYJHzaauEC1lmMtNjOVuLQzCPU0+O3wNfLSY7UuhSA1
Og7hNdKX+LX8MgI2CGYAtYIwPzV7DyY1Pg42tWRzE7UdWMwySpwLtdiMazR14EAy
DfHutTq+xzWmQQG2MijbNdME3LSu+3g0fivVteqW3jU910m0GHdDNYq1pzTgHqaz
pcdENXaZcrUuASG17gMItrIXL7UblT61ShzBtGovAbUGs+yzasbJtHu9R7VCS1C1
4zGotXPV2jVG8g62pmHLNQB827RZJQI21rugNVGvhjVm/VI2HpUZtUxqELSF6Yu1
pefmtYvGcLWTcF21ky7ptTl4sbXTG0C1bQFutYhiFrTjWkU0F6q3NfPO7TJ/sYU1
/vYBszMWpjUdhLO1g5SRNfznnrX2OnQ15UJGtf4Iw7V6gYo0Wp79tZi+bjXHVhC2
KuIrNo2AZLTJ5K014qP6tA+eQzVWbMa1KXIlNRYBE7Yu98Y0o22ktW+4Q7RSfwa2
fg0PNcK0VbVaUME13f/itHVgcTWaOIGzU5NXNU00zbTIRVG0SyQAtAqH+rQKnEU1
A63UtIWkKzSqnQK1GvNHMoVFPLWunBc1xcvBNAixfjVCKz81zk7WNEJ1dDV9BQO0
ZUI6NVZTmTWAi181QA+WtJ6mnDVwwxs0G5Y+tPMOgTUzR7o0znGANHbHWzVGolu1
eEdwNepaHbY9dbg1Cw6ztStKyLTS1j+0gMKeMyEZlbTpZbU1HQNRtYI7ITVt8UIz
+uLgtPbwqLH+lA+0RvtKtdhJrTRAWt20Bv5SNb0UObW+wBI1ukWGteIlMbRe+KS1
SniWtf5mS7V4L9SzkKYKNN45MjVqR36zFgvJMbavZzSay6O1iMXaNbguczXtrd81
xsgqtBOX27OGAMO1gAxOtBNjibJq45S0LnELNVjAgbSmXdozViLwNIWCZDTi7EU1
bj7stDqEvjQluDm1WhQCM83zCbRV3Dw1+BGHNJohiTXgPY21lw2MNToOgLV6aBg1
qjg+tfpoZrVryYO2nlnJtCcfprVfVYq1KpUrMt3f0bWw0HC1dgh5NJqyvrVqKCA1
5f+GtdaLgzRSWUu1HroWNTQSwLQAqgK12lg7tS5US7V6p860mtvLNEgHl7VOLBM2
hVmXtW0gsjV2o9azewj/tHDmSTWC1IS13IY4NGKvkbX6K1C1HdfotGJEybSTq2iz
mYQ/NFVL9bSIaqezZsTnMnM3n7VvpJU0bEYHtQD93zQmzqS1g8CrNKvyorV6iBe0
CHoxtU0oTDQ6qpo0p06Msw8+szWTxQQ1q5S+NHYriLOmF2q0GHCRNMsAhrRluXS1
DliPtH+ABTUjGMo0b/UVteZpqrKqvpy0TEOItIjVz7T6dYs0sBDRM0AXI7O+bzI1
PdtmNVyPMDW7ALEzTto+Nc3oZzV+Yh+1/ykGNfVCrbMOD4y0ymootUCOE7UK4hG2
wdFCtdOgCrZDRvs0KoiKtZYesjRWM9e0A0OmM3d3wrTxw501cPXEtJGdxjSKCRy1
0jyYteW2P7VKHYI1/EQAtTp7gTV5TII1NsGwtHoFrDUaFdayoDRcNSu5FDZG2681
wN8sNLrAtzXKrYY0Ovjos/JbkTRgJ8GzBNg1tCamA7X25Is0w+BrNeqlvDU3JzY1
NqYONSP337RqnXa1XZbjNGv2VrVIex814kwTNkqvs7MGog81vsWQNIMB2jQzxEO0
07I6Nf7sizT8I0e1Cp1KNADJXLUAi301uV1KNEj76jTTc/y0MOb6Mq6VSLXaQRI1
ZkJOtdkfRDWS4fezjjUxNBb0DbQ25II0bWqiNKnHgbRurua0KDsXtF29h7VWmZa0
0uEfNQZz/TODQz41WMptNaOlkDS9+DA1m7EVtSrOQLSA02c0ljBFNAk1NzXgqn81
M4IAMcrmgTU2xZi1eTqxszHfhbUychq1WMbEMy3nbbUoK7g0XX4wNQZAADRkRAo1
sXKjNVYWUDUynX41NXNANQrAtjTaDbm0XOnKtMonEbWj21e0TgWZtYC5CjPL7rc0
OgEEtYDmmzIlP6c0MuCSNB+AsLRW4hg17WaqsyARxTTum5G02d7LNVs7sbRQvH00
Nk4kNOZRjzRe6ei0mqX6NBdiFbXDsUYzDuW0tNQrqjQd9520lFLGtA3wv7T6ME61
Y1sNtcNwODWRgi+1O7ectMj0ELWq7tK1C/4AtWzMvrSWO5S0Zpats56QMLSrHMOz
JrMAtWg/LbVixU61SurntIpbp7Tmfpox1RGatGai4DRiBLE0gp+RM/a2YDWtdN2z
ptpeMw1VUbNtaUe0CoeFMxiANzWu5yE1c82sNYNJKTO9c1U1HW7TtEyGFjXgCou1
gA0PtIPKkrSYtjS1LHaWNLMjeLSwT/6z42+RslA8t7PHuCy1LrAatGrsk7WfVKK0
gkWtta6hxTSi7Ja1/iMyNRUUEDRzhm20phRWtKtWc7UooC41TXQWNX64nzVyKww1
KOLxtDYgc7RLb4i06PbWNDzCKDUgW8I1VZJeNcqv7zUuapU00w9StGoNOjWKJn01
LgSLNSLHLzWiJ4k0QBdztIVDILXVgrs07RmMM8jX6TR6WRm0TdNRNM74F7VCzS+0
hg03syAZ/jNz7WW1rKW0NNeeqbVA5p8yZT4iNIoiKzU6uYk183mKM7KCjTVJfRK1
dLemNPvfXbXGfVa0j/M+teMEszTXyyw06UWUNWy2lTOahac14NdttSlAwjTqg3q1
zRIWMzowIrPjzbQ1Pi8FNcgoATZkXhE1/XfUNYCB5TTlRM00KhE3M1zOhLQ1nFq0
4tzbNK3LIzRtsZM0JvtvMg6DVjUrQi+1UKaUs6Wpv7UKfr60ssDmtafpLTV+yb21
O+nwtPCye7Ugume15qKHs7tQvTT2NwO1ovOFNUAgaLT8TyQ1Tep+MwCfNbEAgIs1
TVTVNG3fGDTqwFo1FzMItXTyIjXtayczow1jtIueRrS6BZSytulaNEy9LLRbhRi1
Y+4KtHVqJbWYEZSzsVynNF0nNbVMTow1g+dzNY0YrTWArd80ChrbNGB1/LNmAOAy
wqW6tNp4JDUgDOA0T+wENTO2PjU0tUC15nNmNM31VLKmjvWzVvrmNE0Y5bRlHV20
Det6tWZxKDWnhCq1zfmHM+qpP7QGXdmzwJVkNVZjorRjyxo0lsKgsn7mP7STPl41
w8FDNehs3TVucDq0FdrTNC16rzSL2iU0MwoxNZoR8DTO6580ItfhtND8E7Mb0XK0
azQqNH4qhTS9Jzc0I5itNNkJlrQTpGQ0HrOiNJWGszSVY8406iXesn3UvTQimkg0

      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[26]" Type="Spectrum">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">3</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0.0078125</Param>
    <Time Name="t0" Type="GPS">1280119658.0</Time>
    <Param Name="dt" Type="double" Unit="s">0.0078125</Param>
    <Param Name="BW" Type="double" Unit="Hz">0.0117187</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">1281</Param>
    <Param Name="M" Type="int">12</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">K1:VIS-BS_TM_LOCK_L_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_L_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_T_IN1</Param>
    <Param Name="ChannelB[3]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_V_IN1</Param>
    <Param Name="ChannelB[4]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_R_IN1</Param>
    <Param Name="ChannelB[5]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_P_IN1</Param>
    <Param Name="ChannelB[6]" Type="string" Unit="channel">K1:VIS-BS_IM_DAMP_Y_IN1</Param>
    <Param Name="ChannelB[7]" Type="string" Unit="channel">K1:VIS-BS_BF_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[8]" Type="string" Unit="channel">K1:VIS-BS_F1_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[9]" Type="string" Unit="channel">K1:VIS-BS_F0_DAMP_GAS_IN1</Param>
    <Param Name="ChannelB[10]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_LEN_DIAG</Param>
    <Param Name="ChannelB[11]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_PIT_DIAG</Param>
    <Param Name="ChannelB[12]" Type="string" Unit="channel">K1:VIS-BS_TM_OPLEV_YAW_DIAG</Param>
    <Array Type="float">
      <Dim>12</Dim>
      <Dim>1281</Dim>
      <Stream Encoding="LittleEndian,base64">
YEmEPi/Pdj7iEL89CSc0PvxobT5zD/c+50i/Pou/Dj0vWTw5CxtyPVam9T1X1yE+
erMWP8LMej49DK49hlxDPptkJT4xnoY9JDJUPpZNoz3lzqg9z2aLPr39nD48/TI9
h94MPmC/wj4sIZc9nrDBPumyqD3NNRQ+GFkRPvt3ID5wRr47KxWaPdR8zT0ZGOk9
iODQPls9HT3WCD4+Fb4/Pj/+MDysCFY+fGH3PEGXiz2fJCg+TE4PPjePMz0Rwzg+
hW4EPHgqKT7IyTQ+5SbJPrxwFz55GEA/l+S6PparBT6+Y7w+iNGhPu5IIT/Kr/k+
1N5MPzXYcz/DiWg/a5MlP0GaRz85mC0/7/V7P2Yrez8mtH8//ed+PwapfD+AlXo/
HCVxPx+0Wz+9UyM/eXA2P0tGZj9ThGk/6nRsP4HLeD9+m3M/dmp7P5+9cj/54lo/
OfFXP6EyUz8ZSz4+SfvNPVegMT78Uy0+N8Q1PgeCLT8u6vk+uN4kP4epWj/FdHA/
KMRfPyGHBz9g0q8+L35yP9tyfT+Qf34/0Kd8P/PWcj8Kv3o/bBh6P2kRaD91jXY/
ab50P2svdz87PXg/2jF5P8dgdz/N724/XsxsPwBMcT9wAnQ/JCt3P0H1cj/bzHo/
Yn94P9Wqdz9L03o/2YB2P3DpZT/hBXM/6hhXPwUvTj/vQ2s/w+1IP8eIRz/liWo/
BZ5oP3q6Xz+0gl0/j+NaPy/fXD/U+mo/klZUP7yyRD+x0j8/ISJHPyioAj9ePvM+
ETQZPoSQYT1p/JM+EFhdPuW5zj1hPJQ+WS/lPsZA7j7NeYo+RfPwPTROzD3PBwE+
FQg8Po2nFT+N1Kc+d74iPk+oBj2QGCI+Jn8hPoSN2T1+Gk8+SUb5PcdLzT7DkQE/
QoYUPgpruzz1C6Q+s29+PnbCED3kWeE8l7ZVPZqpjj0m01M6ZVOXPDdQ2zwK/ew9
k7PaPhRxcD5kzG8+cEdbPRiG9j5AE688dkxdPhzTpz57no8+A+YfP18OFD9VlWQ8
AXHUPiP9Wz4B+UM9QTMUP7wfSz9Rj1Q/OaBJP35rJD/IvgI/XulOPOx05j5Uhw0/
p7oWP5wZ1z4rQiM9XlmqPpcUIT9rWzU9vnjoPm3awT0tRZ8+xwvRPkJa3z2xem8+
HzSIPuldZz5x7Tc/onwQP9qMzz6EzDk++JaSPiu+gzu86n0+TEcWPl0Z7j31Q9s8
Eu0GPdDNDz4dKaw+lK+XPShUZD1tE5c+QDECP7RlzD2czfE+PkO+Pi4Jtz7CIMk+
mJqmPugKhjxYX60+kENcPzBCiT2AFHY+LldNPrEL1z50Uck+oSnJPiNg2j4rsrY+
WAnPPReOZj7SIxI9MXEbPmas0D6dkgY+HwmyPvbX9DwSCD0+aJv9PZ42ED43vO8+
iWP5PifMzj4kKYc+2jz2PjP0xD5eafA9AK0+PdAkxz3Potw8wUy4PSw/Bj/lOsM+
NivZPh961z745uU+/73RPfDz3T7G10k+EZXbPgA+mT11/Q0/AI8hPzh0Yz6k7bU+
DSn8Pv5gKz0+zUc+TvU9PCMJ5T7e1Do/J9vOPtJFjT5IZaQ+JIpnPi1mqT0AUSs+
kbfyPnwawT5VHBI+ThAdP0yoRz6oT2g+zVyDPuwvGD/KwTc+O60bPvmySj5jno8+
OIfVPf10hT3v3xI+J0CbPa4i+DwbwvQ8abyOPRGuqz2gsmU927tNPpz2aDyovtw+
FSiHPmU2xD7grcs9CgQePTDWkz5OWMs+RewzPRbYnzxEZPE9nzjgPggHkT3ugq49
jfu7PtujYD5EACE/zgJBPzirEDyDh+8+aiAHPQWC8D6X+lI/ytNBPxuaOT/E0yM/
XEhQPyHYyD5cSv8+1fvOPpGCFT+Q0FY/I+djP887JD+Ukkc/lYn+PvL1WD5sRT87
lXBPPjLXcD7b8ZI+znngPmprHj77cw49oI24OQtFDT4EfEI+UFJUPblRUj7qT/Q+
h4eKPjoMrj4p9nA833hXPLBr3j0rXZM8a/IJPk+CTz1a0RA+az49PiZtaT5sGcY+
qQQyPqGPOT4hnaQ8dOrvPLiaAT/JTG49si/dOVQo1z0Mu+c+3ElWPkyLLj4PdYs+
OMUaP4zQJD2PQII9HTM4PpUbmD63DFo+TKS/Pq4i2T5UldM7Q7qtPt4kLD4T1wU+
1djVPlPDSz4EXyQ+I+wdPiFBSj7YMJU8uD6zPWC+/T10CMI90sUAO+0wvD4FQqQ9
x8CoPVTeyDynT088g9hWPduyPzwQa2o9XebiPYa/kj22EDw+ECPpPfbx2DnSbGA+
F+uePOiwYj76/Yo+T6yLPUpY+j1fTaM78wxsPQpitztqIUE9ehwSP5KHtD5v9Xk9
fJ8KPompIT0U2mc+88u2Psa2ij7gBgY/6hq2PjXvij3B/0Y+uDK7PiTeRD2zg4w9
Mt56Pn6ZlD5KaAU+4jrVPdPxMD4W73U98df1Pvva9TwZEYo+NbXkPWbmXD7mxso+
pRoKPjQWIT5Yfa4+/lsKPkFGtDwZsgw90b8HPIuEPD7jEjc9mdn5O8IrOz6N3K8+
T3UyPrdUPD6TV3A+YOcQP5yeGj6eXBc8xWZzPVuDBD4U/4Y93SMyPtuFXD408LI8
+cvqPvJtVj3dlaU9Yp2hPn8y/z1Pj2o+JvyJPu6wsz0Wnbk9e9VePhNB/z4rJro+
BRZ4Pj9woz3fzMw9UXFNPpDkCT5UtHg+/ykgPzgInj6d4aY+xyxfPh44sT7K6u4+
bt2tPmosiD0mkCY9lNzAO1TxoT3oXk0+NLQ4PUoAcT702HI+kBuFPNavMz4VX4A8
psGjPhj7gT3Fan09s7WOO+XEKD03aug9kpTNPqYGWD5tUM4+d6qYPt/y2j7wBqg+
dkU8PmvgvT5qkOY+EVwXPqBGHj1pHbk+Zo0UPyWLIj2RPKs9o8xHPYRPij57Z8Q7
RgDiPjm11j3r4qw+suaKPmy6GT2iCog+tZpRPneEbD6+PDY+rbFtPiLoEz+C6VI+
8zVjPJXY5T7VW+I9CuEKPdVPaD4b09Q9GQnePqggND9AKuI+20euPkGBmD5HGo0+
uYMnPmIbiT2susg9fFbKPex2nT5uOLE5plfZPeQ5Aj5N0Xg956XePNLyGT+EO78+
piENP0q5NTkSMe09moDFOwUtLj7LeMk8kJS5PeZA+D0fCas+uz7DPvwgcj6F/MU9
G481Pq79iT4x8JQ+Wm+RPm2Ftj3JANw8EMSVPZS3Hz3AU7c+ToWxPM7aND4oQyo9
MsE0PpTn/j2i2CA+4l3VPhYXhz66QrI+ql4DP8t+mDzb7Dg+bHalPhWQDD+haSc/
PaXZPAV1+D6ar7U9bLHIPEUvETxtphE97/QuPXcDVjvZZFs9LaWvPlkcLj4qBvU9
kcYBPX3pFz4MEqo+eHKKPjSrlD6grcQ+3VprPej51T1m1Fc77k8RPERSgD2jo2k9
EPioPbzTcj16Jrw9Dz/1PaFfUT0q/+8+dtSuPbHKiT0ZSxA/dzJbPrR6kT1oGBw9
Mu0gPmjVoD26UJc+NudHPi3bXz766ok8cv+CPmcLjj5h6QE+OA+nPUYWjj7QqkU+
DaL2PgUadj6lyyU+CdW4OwrHBD4C+EQ80HC6PVVPWz6EymU9+8alPOgooz30L2g9
o/KtPhQpmz5XpSQ+UN5ZPdsZbD23BGQ+O6uhPZvnkT3Q97M+wPHBPh7CYj6a6Hg+
CdHfPd0UlD1iwms+YPEYPeETsz77zSU/WvXtPnEEPj6mx7A8EdSXPnxXVzwumKo9
b8cMPUNVrTuJd5I9NP7IPf/DFD0RP6E8j6R/PbvHgD7fZl09Jkm7Pn3zpz60YJo+
8dnePU/tGj7zjCQ8IOEaPinLQT6adBg/FMv6PPe9yD3mEy4+vhxfPYH1EzwuWdM+
yfFIPr/Owz5ILw0/DBuXPHhbRj0uHMs+iu7IPdYl7D3k0Co9xWQwPrz5Fj0pkDM+
zycKPgYbZD6yTK4+GPRZPqzKyz6Tcfw+B+0NPqKD6j0ZEqo8FyBaPagK0T0QbhQ9
KXKhPGr+sT6sq5I+FIbLPi8/kj6g6qY8DoScPSeukj1LNGo9d9eIPk9pgzyH6Rc+
P3I7PlG1rT67Qos+QuwWP5k0Gj7OR0o+rOsaPj9BkD2zgic+ZIj3PCP+oj5pWlg+
NxOQPT8J7j1qgQ0+EC1CPhidDz7vESY+Vh0fPj3wEzzh0zE+G3KJPPxP5T0eufI9
51zSPQwJNT326x8+7lmoPpVmxjxIbN8+FNqmPsWFgD6hroY+4sUiPvhKET8hSZ8+
9m69PGs3Nz3N+YE8bmqqPAE8AT79PBM8gYjxPcg/JT2ZmPE8mQAOPLiT1z3u/d09
vXIHPwslCD8QExc/IvmzPoqX9j7OSmg+O5sCPpQXxj2Dn3c+PaFgPw59/j5GQN88
CvYRPi1JXT31O24+iAdhPa8P4D7UJNc9l49qPgFcBz4V0ZM+NV74PeMGnz7czyA+
rZyBPStQVT4kwC0/jYeNPkto7T3Zd8E8y76PPJBV0Dw2fD88IYZ8Pj+mcz6HPh89
qOsFPtFm4D0wPlk+TJWVPAAAvDxCtwg+mFjJPman2T6MHoM+lbOtPsHdAz/px9o+
+6NCPjN3Tj1aS409OI3KPL6SwT6ypsA+XLIRPlJqDz+prBk+qlicPhbYDTs3ACo+
yRJmPkwBAD6i6gM+9CoGPpoiIj3IQ2Y+ru2ZPON9uD7xI787RrCkPp7t9j5SDSI+
zk+4PjQ2ST7Te3c+Ub44PIDPYj5PDvA8xcKdPRjlTTkzO8o+5JxvPjcNmz7VCf49
uisLP2tcAz1JmcM9+RY7PtPodT2YP7Y7xnGVPTJmDz9FJNA+O+N/PmQRrz0+gPw9
7YR0PuJXxj0WRBI+VIjDPYxsgz2r/s07FaOjPoIRmT0hDb0+2rgSPkWpIT5vh10+
WjWxPow3Iz9Tgsg9t8gkPvNMkTuwK+E8ysANP+qliT2/M+g+nJcEPyBO8z1S/Ck9
QlrxPLj+Wz7fK6A+wedoPY29UT2Ucug9UYyAPtRbvz3W3qw8RfGKPU76aj1zv5k9
93v2PPfiQTyyhgI9fOnDPYWobDyRmSs+y5sCPyClaj6P0rQ9qXyNPGgdWTwASg09
vdvePo3koz0oJrM77INwPpFZAT1lfxk+PpbtPUiysT3nS7o+3oFEP5dKqj0P3Jg9
M1NkPpuGNj6oVck+o7ClPjWZIj3D1oc9VRd0PerkLTzejMo9aTN/PoO8GD0MSiI+
u33rPnTQNT6U6qA+CiBPPl6KTD2OhMs8fp65PrgedT3Nw3k+gu6aPoxxAj4gSac+
+OTWPGIoGD+hOHM+rDOXPsJXID72qeI9u7z7PY+EvT7SaV09OgQoPjb5Jz+0ifE+
jNuKPkR/gz6qJsM9WsMRPx8l3z4x254+cV6pPoI9wD6da+A+LVimPgZpAT4nXBw/
ma+yPjFdtDyBXxE9kCx9PRagij3G8oU+255AP6LfsD4c0/8+ohp+Pd+q5T1tPT4+
weHiPolO8z0eMFk+9o/fPBwnuT0rFIg94TmzPtVs9j78lsE+PMOTPuS/Dj7VoUw+
OwAlPzbbtz6AE4U+IsvXPUK2Oj2dI649WkC3PWdTAD7qO2w+svFOPRU+/D2ltpU8
bwZGPDRi7z7RLzo/A32QPZVJ7T1NLGU+6L5BPd549j47Kuw+lRmxPY7pKz62m3M+
TLZHPndXij2X/HI9PwzePqUtOT994kU9oAc0PpVzlTy13og+WK2UPs/i1z6QJxA/
+RkmPYS9Zz5W8iA9yPEEPW3PaD6cTa8+BiC2PRJvfD4zNJQ+2gzQPnkEXj0Ac/k9
A/ADPbxtQD6aywE/+88AP68TDD8siBA/Uf3UPXTLID3Sors9P/SZPqiATj5a69w9
IBbMPbCJTj7SzMo9OWLkPgCixj68ie88guZCPmaeij4xL2Q9JykDPhGrDjwuuS8+
c4LhPrAwrz4qzKY8Jdv2PdMWlz1wlpE9uCtsPly6NT4T9co+gR3dPnvKVj62hMM+
5VboPjtdDj2e5yY+2DuSPjzwHT9ypU8/HZoRP1kmNjyVtuw+pMfSPWEQ2D2ckmw+
kmJaPWK5UTwqvjQ+dbPPPrUCHT57qFI+s3GLPWFpvj7dQl0+5aaOPJGVxj4ehGw9
q3cOP85w9j7OGIA+nRqmPkq/xjzrb1A+fBWtPafNxz3onB893bTMPaBjoT0xSZ8+
tr2EPDNm6T32JQI8LJiRPjlJpT2EZ+U9+MNHPdiCDD/dqZ0+v4mCPsE+bT0333A9
QGOkPoJsXD4EyZM9N45DPtz9/z3Y0o89h76zPpxMFT7qxoQ+CZExPl4LlD2wqpc8
Z9iVPqOtBj8HfRk+08+YPkMnhD4WjOo9sZscPN5joT7WeBg+YhfIPloqOD/A0NM+
xQA/PhJZTT6qrfM9Fi3wPQxczD5d3y4/CbIHPj8BqT1j3dw9wvfQPYr6Yz46fow+
W8yrPkiqnj5DUgk/bjtIPtIUZD1AHxQ+2T+6Pvf1Gz5bS849OSHRPlhVuT4CXEI+
TtMCPxiz0T7zXpU9s7bqPPsYqz6XyeY9iK7BPqYMpT6LshQ+1mR7PkRnzT68wvo9
k5ywPdeU/T2jzZw+3aVZPik+Fj1fkOE+RFctPu1KCz5OhKE8OK3dPk7WnD4qzps9
uGUVPsspbD1BT4w7IFnwPGYCWj5IdMo97EUOPsrhej6+2rw+EgtOPg36rTvnn6Q7
9YHzPKqPRz1qNCU+ApRwPaEhVD332Rk8J20kPtt3sz3ruPw9HOexPkpPoD6pNPY9
AR/+PqHDsD72P8o9X0cUP15gFj62Rwo/Kg0XP+JUij11bzo9C1A3PVBbXj5x0ZA+
ZnuIPf9k7z4Nt4k+4V2zPoAWrD5gnXo94CwlPs7dDj4tCIU+sIlGPtsdvzyr/9k9
5Et9PWaNGT4M3qE95umuPn1keD11AwY/ANNfPppA7jy80Vg+jESUPlPpmzvvUt89
b4SjPn/ROz7wvR09txqAPk+Shz77JIQ8p22EPs4iUz4rVN8+6dGPPrLz8D2Lyiw7
VdJKPpDy6TuOrAY+WOY4PgmGxj1LioQ+Bj+uPpvcrT5Z+a89dhMtPhPCBT+8nJ8+
LVw8Puaqdz3NV/g+5KqdPVTz0jzHMyw+GgiZPlCnCD8yuPI+0rMwP+QDKT+BmUU/
ZLTvPgYf8j5auR4/kyWvPs+4hz7cGPU+z9wWP+oDhT6OnDk/eB7wPiaVGT9yqyA+
Gd0VP6klRz/ECA0/uoxHP1ASBj85xhg/sCsKPzTSjT7Bsik/0eSMPBJpTz1FXDE8
UmJiOi9fBT1Wte4+atLSPVsqBD4RvzA+xLeVPVSRxj3hfgI5sf/RPh+pqz48ywM/
U27KPjdBDT+NAfE+N8lpPrBn2j4eyhA+kc7rPZLAOT5BHyI+a7fWPS8uqz7SCCY/
cGwvP8/+3D4XrRg/G2MlPwhvHD7Tpgo9QiMbPiEMsD53D6o+ZsDNPf3g4z6QB4Y+
K4SJPe3uNj5TS9g939/FPdLvuj00MQY81RxqPgCKlj12U+U9O8+WPN+wET+slt4+
1PJqPG4M3z0OJsY+AenpPs3v5T2sMw8/WoYyP6JlkT4QMwc+jesjPucAmT55tXU+
lQ6ZPcq+3jxzt5w+vfTIPuXyzz59MsQ+d1vmPa+qOT6teZM9VINEPkrnaj5YPdM+
ytp4Pop4xDsST3c+WEoTPhjpBz2+lOI8PCcEPRrIFj5InIw+4ufSOC82RT6gqKE+
wzm7PfAZAT9qcA4+vyAEPVhq8j52vdg71qp0O0C4kz0Z+0A+vY5KPbCGHTylaK88
hdLDPoKcwz4uZbs8NLgYPiPO8T51who/OP1wPgeN3z7hRp0+C289P7MCCT8Ttrk+
bG/TPpOzOT+qG1c/GwRpP8luPz9qURA/2r2DPEwe6T5rwyc/DJ4wPzfqPj92GBI/
DjGXPQ0qEj8phkA/J3NrPnG6uTugMB0+V0a2PoC2AD5NJKg+m1g/PYeRwT4zuIg9
jA9TPgDViD4kg5g9xk/6PSl3ez7IVKk+ydmxPhb5zT6fHjU9TMnrPkWvID/ME9U+
M1IAP5rPfz5ReVQ4zxokPX2G8D0NWik9sCjKPaHWZD10+Jo+3+9CPZ10CDwt9zY+
z+g8PcjWZD4vl9M+wZD8PonwPT8r4ls/4KWePrU3mDseWPs+qeHFPVh5YTyMoeQ8
aVgjPsGp9D4uPvg+riFhPpRCND2l+ko+i2Z3PmShiT5SOrA94KDcPq42VT5qm687
2dbgPbMtnz79PL4+2krGPn94Dj5WPYg+5sGePhnyaj7gljI9cVLcPCKSWD1j13k+
xSj6PlP7Dz/4EpQ+dam3PhYT5j6SqyQ+t207PqHqOj6QpaU9ovLOPIp6GT3HpD49
NWsuPhWLoTs7LU4+VRwAPzjPzz6qP7A81CEoPuHMmD4Rmqk+A8whPgafVD5Moao+
r1NhPqmD6D1Q/QM+ZxSiPlmkeDw5VZ4+Rd4eP1KB5T5RnpU+sjG9PNWZyzwxYSI+
XhfIPcp4KT4mCI4+WN0rPdVfED5TF7Y94lC3PmD3LD5DlY8++0bTPanRpzyNEzQ+
SEQrPaM8ljwGM2w+o5GNPuSE0T7S84Q+WUkHPsUMvz1Hapo+1fOEPueaCT1ZELo9
z2JUPRV/Sj54lSI+1DZ2PvqTiz4Hzrg+0zEtPn+8VD5S+QQ8kJVOPhkPpj3y4zE/
MeuFPCUtFD4Jv2g+Rwu0PmMiKT9Rqtg9bALePb2Y+juG590+x1ulPNorXz7Q+O07
px0WP+Nq+T6NvIw9H1MQPWCbtDypatI+JKEEP3iE/z69u8U+WmaMPQh77z0HdgE/
3e4UP7Scgzw/6hU+iQvuPbcTjT7HzCU+JTSOPktCgDxnTkk+QzDxPMmZBj6WmSc9
7bvfPIMw9T3TiPg+vR9RPa9VxzwbLKk+GU2xPhz+gT5JqpQ9jJjJPKk4Fz4rFbw9
pdAKPv57TDz6fWo+82g0PZKYQD6AXPs9uw+kPYNM6D0ynDk+L6u3Phmn6z2nTZ48
r37HPlpY3z3thJA+eyVLPvXRPz1tOFc+zTVrPPr6Dz13KZ0+tewSPkmiFj7ebKM9
N716PrZvtT50oAg+8gM3Pdch0T7SN7o+5fgAPo7+uT23tvg9NTL2PW/XiD70c4E+
xPcFPVOiID5fkSE+UwFpPhGA/z2FtL4+kauRPvCRoDy38eE75TGaPfFwTj5vTXw+
JqCVPlSxCD/wHdE98YiUPlP6Lj6Lcj4+1JZhPhCRlj76fgE+/iqNPQcHST7MQUA+
BB3vPL9Kaj4HZeg9+MPMPnacgD4Tg8E+ucCVPqqqLj3y5F0+g3/sPhdT9j2sDUU8
hjppPgoxij6asOU9GUelPpd/2z76ccw9KEBKPE7bKD0QhIg+7lBJPp3z3j0c6Nc9
CmMsPqUbXj7nVVc8886fPYrTXz6OOtY839IiPhK3HT9cyBs+kmjUPeX/hj4o1E4+
HfVFPqCRDjxhmoE9pW3sPcWO4D2Ak5w+rDzAPcRbBz4K8Jc+jgb1POYb4T6R7sk+
fT++PujMtj4kUTw+pCPbPfg2DT60GHM+4uvxPR5d7Tye53w+wqskPwtYVj4eIRA/
2bb6PjRplD4J9IY+5q21Pc0Pij5HE7I9ySu+Pe2waz5fU4A+v23oPsL0rT3YNkk9
aY+VPjlxJT+pGyw9nlspP4+GgTuvRQk7sFWEPW8RQT5meiY+QH69Pt9aAj/hI54+
82oRPTWyVD12Ang+dDlCPy051j4ixIc+uIVOPsq7iD13iY8+dqcFPc6JkT5PfTM/
JBqtO3R9ID73i1U9aNC7PbeeUjzHnuI8p3/1PXKKszyGZVU8nxxzPjVAvD0UHq0+
5vraPX2X9j2Uiu8+BchTPtR+CT/4gQ8+9CuTPTxVyz1mV1Q+JFrFPZMhxT4M/6w+
jorJPXx4qz5fkTc+DQ/KPVWB8j64GFU9kjI/PvfLaz4ARjE9NRnIPiI8kT6WLEs5
4hpKP8lsyj5JoCo+TJngPdVmhD12PtA+emDsPnEUWT7B0ow+/jEjPinyMD1kqgU8
lSUAPtJHqz5OULI+Lt5YPQoRcD7bxJA7CsCGPQr2ZD2+j3g+TQCTPdVlVT1wfYI8
7HQXPkPRPz7wyyU+SZGbPldWKT2SDyU9AJmUO5xxSj0Sg3M9bPAIPv0xnj19ABg+
N5AxPkSm0j777xA+W0qdPJaHSz5X20g9oNAzPZd2/Twvcho+HBDZPmXU3T4N1hg+
WiggPgzIYDuOf9A9nYHkPLkRoz3sSOQ9QC4AP+aoGT8XoI89ar1BPqvYAT9bB9w+
mAkfPnYDxj5nqgg+URevPVlSmj6T6Y89NXadPVqmYz5SWug95bnGPkBuDT5Eq8c9
m62QPi7NwD1AebU9M2+LPmkXhT6yUr89yct4O/sbrT6+kLM+Xm53PiTigTtGNJU+
kkv4PnGOUz4wvrs9JgOXPeZyJT41ZzY+2TrSPb0VKD6DPxE9bHubPaMdoT7KaFM9
RxDXPVJ0Uj5idhI92CUkPq/x2DxyQDc/f9G1PsUHrT7Jb5M86sKCPtS5Sj4y7eo+
KqjGPZaKTTzTMYo8WWLqPJ+Ofz4i5sk+DAQNPrzCwj4lvxg9K6g/PaTyQj6B/JE+
GexpPtDaRT2866Q7DR6EPjR8mT0gvQM+y02RPgjmDDxruoE9+TsSPx6zmj7paKM+
YVOGPex8hD7u5T4+RQeKPsszJz1PRC0+wfHPPnoCQj5z/Qo+XS0GPmeGdD7dPnw+
JkY0PqoAlD6XDKQ9b02aPYTSIj6WT7o+2XqbPUR9GD5JhUA+9vwhPug8pT5cW90+
cU+mPb65DD/Hk2k+FB07Pn9hHD0nN/I95LyDPpAIKTwttjo+AlAOPWC4uzlJAgg8
SD0dPGR03j2qFBA5RSoOPii2Nj6C/z4+1Tt6PghQAD/bSZo+xvcmPiGOKD6FyjY+
r04NP6k8oD3noOI9lTWfPvevFj/sm0o+uopmPp/MGj9J/r89WsQCPgKrZj78KG48
vnWSPZZ19TxUDes9KHcLP/O5PT4bYhg+WEU2Pg8hQz5GDIE8ZhIjP5VZRD10rlI+
q35QPHiG4j1zxIE+t0KJPTi5ED0YgQk96GSAPqPgZz6VKxw8xccpPt9oKj+jIvw9
/fXbPlMejzxe6ZM95RiBPgl/tT3zysA+aCk0Pt3iZj9jjaU+A66OPuYf8jwjcho+
3gWnPqMeFD/T7hQ+/gdOPUtt1D5V4Do+Phu/PQ2cID+2MvI+woSZPveUyj0PztY9
AB3SPjS7yz6+ItA+nI4vPmBTHj6NuX4+S9pEPnx1nzxMY/09gFuQPrjxRT2E3tU+
e+YhP6jGvz7TH0g9f6piPcMUwjwiGh4+wFnnPS1IBj4+AX4+OgAOPs6NhD6W5b07
RsQ4PemMAD+nBKs+0IB6PZJT+T2SxyQ/NG4NPja8Wj4peYY85rMSP4ivizsbAE89
4m+2PckyTT5NcBE/YhPtPT5IST1tEpE9nXeaPWz0Zz73mIM8h/CoPTZS7D0Im5Y8
ZWkrO+aYGj9Hadk+79VSPjeeHT4AeBc+HXXQPTnLfT3n65g+JS2oPs+trj4Op7s+
GyTBPvR+tj5H9Bk+pe0tPiFImT281Aw9NvrBO+RvYjzZdGU9iWBGPhsdmT7yA70+
ulNqPh3UezuLlCI+8HCUPAbuOz5Zq9k+3owKP4/uMD4NrXY9uBCTPo6ZhD4N8nQ+
DS4XPqFqAD5Y8XM+e4xJPu+hRD5Y8Is8RJz9PgPz0jyLgIw8F0rFPFQTmj285Gw+
oItePS8QKj6Kioc+STuEPr9W7z66gsE9J+K0PT0anj7jy3o9FVu2PXUmGj5Msqo+
elHfPkHeaj6qTac+1hk9P4KLkj6jNWE+O7CjPewZND4+hLs91lwrPnzjFD40juA+
OugmPjO16z10Vyw/UXvyPiGJmz329gA8t90UPXpWNT7jAyU+AAEDPS/Xez3LD8I8
SPWlPZZjCD7aHks+xywvPUCSLj4GTSY+WypEPtHb5DyCtLM8X6ggPAoMuj1Py889
bcMQPveIBj9NYHE+3IGCPYpL5z2pKU4+8lrLPsowmj70muo937MsPnRWkz0htUM9
Y49vPg+g0j6ZcZs+nnjfPSV6/T6Us4w+WGqWPGx+0Dw1R5k+LJMWPgjYPj6dJ6U+
kmy8PgdBgz7ofrw+fSiIPkaV8DxAsN08Bx8GPmTcIz2i4Gg8idwuPcAlbz7mChs+
rmBePqJLLj53zy09UwCpPlf32T6jowo+OWr5PSsTBj6xIy0+lpx/PvZuSD4ZfYA+
iCwAPr5TtT3ec2k96mNZPvmW9T2WRfA+e/pkPgXiUT36DCw+kVM3Pok8Cz4tQCg+
bL42PlGk5D3EujQ+7XfzPck4nT33mgY/F5kuPs2yAD/X5uU+RHGfPrzTWz3AeAI/
dvQ/PqHh1T2GOYY8ybMxPdHmUDwLato8b8cwP3qJ3j4ihxY+LZoAPuabrT7c57c+
BCa5OqtzJT4DdBI+0/8FPxVlKD/MRSk+eYeZPaXbazzbT2s9pLlbPdNiET5p8hs+
KF/ZPsEaOD6sQeQ8goiZPtf4WD1B+bg9hDo1PxpaAj9VCSw9aHyLPrneBT9X/KE+
wJc+Pkz7oTypkNg9s6QdPXVR4T6xuWk+vwW9PYpOgD5M0bE9Jj+zPqmfEz4xroA+
mCFbPVuYpj0uuRw9AWNXPky3XD7DOx8+0ZyIPlpu2jzPoic+qySnOvmn0D1xzII9
a2AGPvwscj72rr4+jrqKPddPvz2Pbho9KhCmPeJPRz6hQQ0/aWXBPZVt1j7pJ4Q+
uagHPMZYtT0NdCs+yncLP8pyQz79u+Y8VkWpPGWfwz1eTlY+VYUBPpnb9z4wZMM+
+gxDPmE75T0VK1Y+BwaYPHf0gzzgOUg+kYWLPiGVkz5X3io+tgrQPX5OHD8Yo+w9
nNtzPHEjND5fqB0+HEi+PrSJ3D66qxE+RZQKP/Tg5zwpA9s9gLWgPf5Mjj2Tqas+
+KwTP6oV8j42JAU9/hWZPr4lxD5QXds+yWlFPn0slDzttxY+3y+NPgOIvj3BvfM8
OW21Oyyg1D3AWfQ8+Yu+PlqXCz5eAJM8thOePiS1rz4YIAI9gbvvPUCHED/iVP49
dsIePjzdNj5L1Z4+qFmkPXqXGT/tDUs+XP7EPddhoz1+bcI8/sklPpFQ0z39CKI+
Ct5UPs3Pqz6xWx4/aTuxPa2t4zyVmpA9PAdFPkamlDy+DNs8FBdJPo5uiz6Idjs+
9dvGPn4TOD78wnE+rB8PPqnvhz0jl1w8uRQPPmfGhD70Ow49+g5SPaQ5kj2ZaFk9
Q4a0PXjn8j0z5qA9DhycPW0iSj3WBao+QDOCPn12Gz0MIg8+7FK5PRi5Zz6YBMo9
YnTqPi+Otj6Y+RM9I8I5PrxrPz4GoY8+P1dKPsCehj3O6yU7Uv3cPLmcqj0jG/A9
G/8fPygO1j7WfEI+CGWOPg/6ez6rtso8kTgePzelqz2ZacM9mcwLPfF8wz38DGE8
UQA2PobU/Dr+5ZM8VJjiPUxyTD4RRa4+aGVPP4gwlD4jpY4+51oSP6Ou0T7JG9U9
3+X3PnmJmz41TQw+gA+OPSEJQD7bJag+3sXPPI2vxT0oOIA8Hn9wPqOzhT6H9MU+
eu31PlAZoT55B1U9Q9gdOeZUPT8PPxw/oFoYPtHhVz0gyYY+LjfVPUUs+j0b9/A9
enEvPo9nlz3rt5Y+5fu9PukjWj+7vhg+dtYWPsf6LT5yU1U8nWQEPlH6mj3TF6M9
oKCRPmopcz5lYKo+0aQyPlZ3wT0On0U9sqrAPB2dDz7QLYc+22GWPft/Zz5aafY+
8YGuPiibDT0PVP49kKgKPm95PT70xs08/ZCiPWVjBD43eYQ77cxdPPS1LD5Amn4+
5XU0P3HoBj/IZVY+OUcdPsd0qT6y3Qs+XNE2PlD24j1IHEI+YteRPiIL0z7HQVQ+
kss3Pvim3T1dqN09zQuJPtXBTj0DNWA+h3fbPSDYWj5xewg/eJsVPxPXSD/JbPA+
vwlCP+/ELj9Engo/w/MQP7qABj+lPCU/rJQ5P9JIoT6ikWE+rTn1PWTmCD4l+0M+
MF2XPs4LBT7PaF0977i6Pe+V+D2KoqE+2QdWPrjrGj8LQYg9YYB/PpM9+z5mKEI/
fFXtPs4TDT6Nr2A+9hu4PkzunT4L3Sc/inxpP1a1Rz9sJtg+NTgoPza9JD82brQ+
ttQDPgtdpD4pjww/bRHAPv/mMz4VZnM+BVIBPxd4tT6bgGw9dkO3Pq0dMj4az2M9
RoUbPjxaJT5KNC49MjyBPdkmWD497Wc+6pyhPWeLwT2kSEw+Pmz1PfqbrjziGV86
e2rXPILyaD43DcE+1w7vPUF6dj7bQSQ+GNR2Pn6dbT19HR8+WfO4PpARID3N4bc+
fXeiPnSLET5Bz+A9hhhHPGJCCzzSyWg9CvgbPfUrVj6Vwhs/vXi1Pk5dcj6gaD89
+CguPurxsD11FQg8sLk6PgmX6T6sWXE+SB35Pbh4wT4g37c+WbysPsoXgj13ogg9
Z5ABPmWaxj7nYro+/DkRPxVliT208wU+0djnPoX8Dz55ENE8cs5aPsP3qj7tqd4+
Q6o+P7tEaD6jWYk+V4HkPeR18Du6DYM9PRtVPhEC7j5W/Qk+phw7PuvU4zunbFg+
BIigPph/2j1PXaM9oai6Phopoz6mvm8+Dp9yPcHuVj6aEwc/xvoRPslp1j1wlpc9
HMklPi/CnD4X/Bw+IU5DPsMwYT5vjEU+ftoDPrph+T549Dg8/RS/Pq+XBj4V2Qk/
O3qNPvVkpDwjM2U7mmmxPQm+Qjz/9zQ+dnh6Puv8dz3Fr0A9WMu4Pbd1vj6rEDs9
xICJPWb0tj7f+6Y+2DGePVoi0D37mTU90EvtPSNDDD8Hbb0+6WUHPhSuIz75xUA+
TxQxP3tDKT5lRkM9kQnEOjPhiD5e/2E+2UviOsRROj6iKws/DzbbPr+rgD7hUVo+
dYqyOlA7rz5JHrI+JqSHPrEPpT0HvS076zG1Pr0j8z2yn7w8qWQUPYEMYz5XcCg+
+XAPPZX8mz09Fv88xVVKPdPOsj0efgc+0yiXPSMtuD7ZRis+rWOlPh8B9D4pjbQ+
/nuZPlKKzj69yIA+f+e4PgAe8j2CAhs+j78ePXT6+z0VUgg/Ct8gPwQ39j2TtWI+
kpRAPt51BD3PWYw+/N8RPn0ZHj3ohJA9kSt4PYuR9z5douI9qXMHPq+doT1Aak0+
D7pTPdgh6z2UkQY/2CW+PSZ7Dj3ZMvs8XHasPuOYjz7Wzxw/a075PpjyHz/CGRM+
1rVePthPdD4wvAI/Uh8oP6jyqz7SWgk/k1WnPjhDLj5mJIs9o8OsPhqqRz2wvdM9
UE5ZPhztBj3PiTA9uHQoPnPfWT4A/Js+Gf7xPbDckTwY0wk9TZiQPvUOtj5oaJE7
4LqQPWvRMD9eu4E+AaQKPrkoVD47xos9CQIEP8XOyDymTRA9TK1dPvr+ez7IjIA8
5ueTPviNUT07uQc/3L7APkQi4j5rBmo+s4CXPoPQJT7nvQw+SSi/Plr7Iz+vX18/
nKcJPy8pBz7MuPw+TVVdPRM88z6ufMo9OlwpOnRuvT3p01U+sc0MPsiIQj5E0gA/
PG5jPj/YEj3cxgE/NoS4Pre/qj5Nkg0+CkchPjwTHT3YfzE/skp7PoCBZzxtkhE+
H50GP8pKBj/AgFY+nMAjPDW4Fj7x2Fs9y5bzPfEG+z1+Cl8+CHABPkQRzT4AjKU9
0x6+PtGsvD0ouCw+bYs7PUJsfT5msp87E2K5PdAabD1czO07GWOOPYRPsT3Ozpc+
WAq8PZswEj+q6OY+2GaePSqimj4gYlw9JM9JPHp/lz44cwA/RyKzPjJIij3derw9
k2eFO2IBCD6H4IE+32/HPrCkkj7sKKs9jtKZPp484j6MJRk+yThHPpImkT1T0wk+
Cm2vPTMxhT19tWE+2N9YPG0a0D3LGCs93zDsPSN70T0JERQ/W7f7PuBaIj871Iw+
ussdPgLosj7F760+PFTiPmekbT3sOPc93QlTPgdMFD5+D1g+XYZSPn42uD2W83A+
KsQCP0vknz5UhuM+bqAaPyM/rjrsP0o+jApQPYj0Tj6qArI9teCEPJVjUj7MWF49
jbeuPqgEjT0XCIE+o1LWPvHhWz7dvs48QsVPPsluGTz9pA0+jiLPPJbK8z28t2E9
nHKFPmVMUz2y+949li91Pqlcez5vtaI+ckHiPq4XfD1Z2oY+my7uPmIQIz7rHQs+
BM8rPQ6NED45+1g+2AvnPZXpGj5RxY49Aq3dPoVXUz4Tbcw+C+iPPsT7RT3+SsY+
IshtPoZYgTxGT3s+a3LWPROM0T3PdKw+dxQcP39Arj4KlpQ+5AHnPu0cuD4zYMM+
fJLVPN7gcz75dlY+TaZYPrg56T7ueuM+uUaWPnw0Bj5UMos+Aa6IPhGI3j5nNqg+
k9oZPoVOqD5MtBw99OmjPiTLEz6ypfk781W3PYV0aztmi4w9C8dYPS68UT7lVg0+
w84xPo+Gsj703qc+oax9PgbVGj0dAuw+XjwyPi3vBT6sQMc9+VG6PafSrz7lhUs+
VnnfPcj1TT7vdxA+GlgAPh7zzj17Nu09OjL+PYrPnDqo/U8+nOMZPi3bOj0lmac9
8rtTPntCazy90u09XFNmPSungj76clU9Qzw1PuvGEj2TQ4I9IAKcPkU+CD8NFKg6
LXzTPXg+ijyIUtk9hiB4PUs80z5xqqw8rKPpPtPFUD8Q2zE+as1aPkBIOjzg8jM+
jjpOPTfl3jv1hY4+KgZtPu/RUT668nk8WHi0PoXeMjwsTLo8elg2PgKzqT2tKdo+
OBpPPyjQHT5/SRY+5yfXO09USj4VJsA7cDosPM1NIDzrbFw+zjOtPo9rHz4fL80+
/N+rPkFJbjy8448+CL64Ph5CTzwFLMM+SREJP0zYuD0cBig71721PacbHD5ipxY9
Zkl4PflA3z2pAzc+iyUOPqCrLz5zOyE+uLJHPuG6Ez7/WB4/I3jBPRBYtD3o5nY+
6YYwP6rM5T4kJpY9rD+6PY9ufz0bw6M+nFzYPuUicD6PMH4+Cy8APtR2Fj3lGAQ9
fNC4PGQdrj5hRUY+QObJPbcxkTxL2Jc+WogdPuxB2T7ijvY9QAbMPm6TIj+z3Y0+
BKUoPxssgj4Z9+g+b30uPpbgXT4ICMs+RZqIPpk6ij2xoKM+kOrsPhmbfz7uOqU9
ERViPvkcLz+lRIA+eZV1Pg5Qij77bgI+L1SnPoh6nz7m4xs+wc67PmU6Tz5+/sc+
uEWgPhn2MT0xdEQ9xHoBPYmBvT7FwsQ9sMkBPm5WFD2JGL09v5M3Pg2w1D4n4rk+
aVDHPjO+AD5OKio9XHh+Oyepoj5yW1Q8Qm+QPp512T1JSHY+3HfYPDpNAjzawBU+
dP+1PhYGyD5iqIc+o7w/Pmc+gzuTo8k9iBdjPfv+dT2u2s09frvUPrSUGj88Wqk+
Ae2tOxjPjj7pdlE9bSOGO2FqPz4Nsn8+Og8/PvnxhTvbRWY+UmtHPq1bgT5Vgxk+
dVYiPvasJzuClxU+4KStPfH+ij1TygI+JIANPrdYaj6sgyo+WnYVPtNuWz4ixx8/
+TpiPABKBD69mrE+ifiRPhOJnj3umNI9GNqbPgG1uj38yl84f9WQPg0Rjz5bOH89
YpadPdkyQj6aWSk9GAu3PrgX0D6UMOY+/bspP7NP1D5L+hM/JiRNP+n/7j5I0wQ/
AAM+P9uo6T6cfTw+CiVyPfZP0D2c9fs+yWK1PpcAvz6p9Jk+0TgYPS0rgD4XhZE9
xH5PPdDWyD2PXHI+6IYVPqVfmT25ZlU+fqqYPnTC3DoW1Qk/JfSfPoMWKj5C7+M+
7INSPlQ0UjvBPyI+RpLLPdPJWD05kgk/MLrKPgtlcD6Oz0Q+DBDHPkQBAj+GoRo9
iTN+PDjqST5XR7A9REjAPfgWVD5nXd89p17LPuLB3z5abbY+yooJPV79Pj4zYkc+
MxQmPdRkaD082W0+nHI0PnweLj/z1+s+baX/PjXAKj6mXUg+AgjzPRz5Dz4CKdA8
97zoPaU5vT4YPx4+oEK3PXvhCj4MCI8+IVMiPxQ2dTxlf6k+jKzaPo6MMT7RvNc+
jlHlPpfm6Dm6QVE+TYnkPaBCTz51q2Y+RQJUPW+8FT470iw82XiCO5KXAz8gfgg/
PaUwP1ZmqD5eHKE9mxb4PWOpDD6k5Sw/enqIPvK84T7vRoA+g5Q3P4oiED88Qos+
zOyHPPzpUz1kq5w90zmNPt6jHj6yDtg+GPMuPe2Llj7jUi8/FqwiP7e+rj7dPhI/
GJ5kPulouT4v5w0+HdbXPkyMUT2uMYw+aTtQPA7NgzwKzps+OqftPrBumD24BUE9
PU/sPfLCnT4mqpQ9qNoPPvFpZz76zeE9KYj8PEip7T5IRKs+61jVPuYpXz7zG08+
EWahPqcPlT5DsBU/zzQYPlES1T3yHX0+MV/JPtZnpD3ZIXQ9fwMqP3vk0T7un2A+
jC+lPWScvj517IY+Ix0CPlbHsT0WWpw9BmEdPgShET49pKo+Yb4xP4NQnD7NwV89
MkohPET7CT+aoDw8kTKyPD2Azz5S9Qw/3nwSPgQHWz4JqsE+x3RUPh4noTwcrLY+
Gv6lPkaBHz7FA4Y+RjEEPiNOVT32/sU+ZyGjPeDq8j2gRvU96GeVPi6mrT1kNbY+
qA0RPxw5sT4tmmU+Kv6rPGxfLj70HMc8B5FyPWc50D2Ayvk9QCzdPihtmT0nZv4+
iNuuPBXwDz9JHpY9cgYKPjohwT34EBU/bqSkPgcMZD0N2ho9GWaLPu1qrD59xoA+
wvNLPfks7D1Xokc88ig9PlQ13z40WvY97Vx3Pitr3j1cZ7A8recaP7a20D6nO70+
xLoqPkvT/D2eDnk+YjIsPtwivzwGaLw9IRuFPrHZiz4s2Y891fGTPuqesz5RwCM9
3oBOPv/ZjT4faFs+gAb5PDeMGj7FdQU9mQvdPTIMpz5F7AM/JZiqPvHfCD58nPw+
qtEkPkxiLD67WAg/WUo/PCn/BT3Co7k+PSGwPhhjGDwZmAU7VqL+PUQAqz7wOdI+
F4GIPp8NhT5nOYo+OzzxPthtjj4C/W0+rXGKPigxsjwTioE+tsLpPcuHEz+rTBo/
AMuaPgGMBz/FvME+zzQRP5O6VD7ZwbQ9gTxTPhMjgT5Ch5U+UMx1Pk9vDz6loRI/
fBkhP7IE6D4ZjQ0+u31EP00WmT6o6ac+gE25PshJAj5Hqh4+jI/NPflmPjx7KwI+
MfN6PXWlzD6olTI9pPuqPhLr8j6v8D0+JNQePoG45jxB1z4+iRAtPshzrD5u0QA+
NuJ1Pvf8AD9Ut5w8szimPgtiCDhZD7Y+p0GaPoVfXj6xOxs+O+guPkvUnz6JfJo+
T7hxPkjWhD5pXNo+RqUXPhv4Oz6KC1Y+kbOFPv8ujz4wP+49qwXqPtT03T4cr+s+
YheNPuCv1j4k6Kk9bOFSPfR4hj5jmis9V5CdOt3+YzygI18+nmJcPraBajxdEDw+
G3OLOmJcTT77K1M+cZAxPUnb4jzAFs89QDfXPa694j0Sa7M9frmIPH/kIj7R+gU9
/bUIP2FxvD5n1l4+DG1KPuTLEjzef7s+kxMcPVJIBj7sT7k9cLVDPuU67j1NiQI9
LWWqPY9ijT1Acxo+Vr7aPkJqiT7Zhp0+88TbPgajBz+reic/Pb4oP2pA2j3zgSQ8
8OBcPhS+gT2fG749oaY3PKWmVz7dS5M+QDf7Pd5cuT5i2gY//7aCPTo2dD5JDPA9
fEHrPjfGFzzmD8Y+5Aw7PuiV0z0D7JE9UW8zPpgKwD5yUts+1uYFPwsjoD7Ii4Q+
TM0EPbKtyj614Jc+0q7bO/PggT4QVXY9qTnPPTVxED30P8I+M4e4O6kxPD5HD7M+
LRmoPgPKSD855XM9LukTP5QuLz1cEs0+R64BP6VNBj6zEaw926ZmPqHoLT576ZQ+
pRbVPu9WFDy0+9098TKCPbeEzTzbrwc/slOtPEJGgz4l8N09vnuOPcJrID4dv0U+
ovRDPjFNsT2RSms9ToOnPW44lD2fW6c9tEcJPrLoOj7LUn891bcAPoFhpD6Zw4s+
al4DP6QLTD6TYrA9BC4BPiB2Qj7mqZQ+ufyWPmhKxj117RQ9shY5PrWSGD9TIgc/
5wDJPZFMwj6FjgE/RoaVPaFBaD6APCw+vHxwPkO4tj74FRw+uUusPs+8lD4OnN09
gV4XP8tIsT7M5hA/in6wPlYgtT5pIXU+DcLbPpw06T6riqg+uoA1PuXwgz5KJOM9
v2YzPmlrPz5Cf60+51SFPp3o0zxntqs94PYMPPfP6D0UiEw9++DYPfZfrjzU9jU9
E563PjJ6mz34M5A9GZqTPC9FRT4qATM+W3odPdnyRj4RjYI+yBh2PawQmDz7iXc9
1n8rPoAYqTnu5wM+utafPXrEKj4s/14+YdqiPjpqjz0XQgY+nCK7PfoGoj4Xnjk+
ic7TPu+aET/Vpx8+/sw9PMORzT1A0+E7VywpPViwtj382kM+y8yWPt5q5T64EAo8
D9+9Pn5SIj86FKk+AmmlPH+/Kj6LSeo+kHqdPgGthT5vl50+q3yHO+hokD7r1ow9
JpzdPSKokDvcyaU8x8YuPeTpIj57n7s9v8K/O3cvQz4gL/c+/IiYPTbfWT2pY3o8
DLBVPDRZ4jx76o8+28iMPPDc/zwgCAQ/t4WcPY31iD5lgUM/eX3MPhyheDzibhY+
QFe4PoVMhj5qJRE+su3NPQTL6z7jUL0+sxh2PjlQOz1+6wA/50TMPBz1vjxmFQ4+
KcIDPo2/Cj+8Vjk/ey8CP+4VTz8VxEs/FtIXP7M8LT+VwAM//+49P5m94z49HME+
1c+0PgNutjtUDGc+/ooeP7QVND8cmZk+wXQRP08AvT55vvM9DG0JPwrV3T4jxQA/
W+C8PSdOVD4oW8M+caAUPccnHT5lmiU7m/jSPc7Zjz5ANR4/2EmGPhZo1j5S6wo/
2zVxPmxWMj6nay8/lIZeP7AwET90IdE+9jspP2wlXD9PQk8/4Cs9PxZWNz948Yg9
vQwEPowaTz7IPAc+Y1e4PEugzT6MyrA+Jx8tPzAwGD8YBAo/oOUCP8ICQT2PCu0+
zh5vPhB2vjy2xJI+/SbmPYiImT7Ea9o+Dx1iPse4Zz5S8wM/gHNNPeeh5z6KdJM+
+WOxPQXDsD3hPEU99IgIPNNJDj28sVQ+Z1HGPrKPkD7cF7U+FWEiPvI0WD6FaEI7
exjLPYjOezzKZRQ/6aUmPrsE1D4N5qo+C02HPkvzwT7Ju709i9N/Ph1aeT6ubxM+
aZITPlNRMD78Fmc9pKZBPr6W2z6kOrw90CMFPp2ojDwdt60+JesCPigAtjw8kKk8
nVc0PBofKD4MRSU+22d/PBQf1T4wOl89GUbvPCBvWT1C0kU+sToEPu/hlz4HAsU9
lj45Ps9+LD1XJ4g+BsjZPkPkUT507XM8UoGDPpjt5j5Srws8bskKP000AD9Jz/o9
So3nPXTFGz9PLEk+SDEfOewZIT/30oE+Zl+lPuorTD9fUzQ+ehYVPt190z3qpko+
H//cPCSfij7qFAg/4rQVPjORnj3E+hg++mHKPev6pDwWDUE+MxLrPArIPjxQsbM+
BgsDPx2+7j1y0kY+kcBdPoTgXj7iZfM9xEHtPJK39TsU4509R6ATPIOJoD04LNQ9
79wgPsguCz6hoaU9q+/bPr5OaD1Kd+M9d61OPsP/Iz5glVA9bjGjPlEyiD5GDhM+
Bel4Pp9euj6l7tg8JEshPnACDz7r+dw+S37TPgtqZD7fbJI+VhMgPijUXD4NZAA/
HWSsPk/5oj5vV+A9TN+2PW7alj32HCA+4kagPh1Jiz3IT1g+HALHPWyu+j7/bo4+
k+smPpmHKz6xfwc/npnBPr8BWT5qA7k9IK4LPs4+yj5o34w+NE6pPZ8zbD28fc89
mAX1PcBEkz2D6pU9WdIXPZCYizybD6M9KhbTPsvqYD8YoOg+vUKOPvhvkD7fk2Q+
VqTsPkf66z4ntiI98GZqPi0viz6ds649tT8qPY1Npj17b8E9VyM5PIdJ7z0es8M9
tn5XPotvPTwfXKE8rJi2Psl1RT4lg64+ALFqPmJP6z3gwwA+9m10PdI86j4TH5Y9
gqsAPqTHijz2vtY9DZLRPTbu/z7XOSI/Amy2PS6kqz5F2Ag/h5HsPUlxhT2kdgM+
BmbhOnlriD7pRHg+kNYzPy7Qsz7FfMw9uFIOPWtXoT2jgXg+gRAaPnhhgT1nH/k9
7cn+PRqiQz5EQpM9UNq3PjHgUD6agPk+9JnSPhiRGT/8s2E+CBV5PksTCT4xYZU+
j2OKPfk8Pz7ER5U+wJazPlY+2D6ZE8A+V+HuPoDJBz/Talk/dOU2P5gvCT842yc/
qROfPS5Vjjxa9dY9QE7RPUOm2D6BErc+ER1ePqBNbj4zSqg+QOfoPu63Jj0E1/w+
f6RMPhhEjj71Lq0+uRCyPo7wFT79LDs+/82LPcGReT5Gghc+w8ToPmRi+zyZHdk+
Myv0Pkx0aD6Xvb480XFVPqbC1z3lmNA9pvhtPukH+T0y5SU+fLavO9zvSzxyCGM8
hi0iPWjHLj5t2kU82a6EPVdwkj6QdAQ/nrZUPqFMMj5JZDA9m65NPg8IyD7bbDs9
4Hi3PlLUKT4o8wQ++TutPhr3vD2rEz4+hu6zPc9C0z3aJrQ+o8u5PnQGqT5pgKU9
K8ThPukpJD9o8Pg+SLUuPqq2Zj51eF0+WOm9PmqgKzy6MkY9yF1cPct2PT5e6IM+
B8D5O8xYNT3JdL499ZrhPWopNz0IVws9cYQYPuMqnj6prIM9BxYlPtDSET+3nRA/
J0OrPXrXvT5GBII91SHLPkH/5j2Ppa4+4XBHPtvMyT2Daiw81+EnPm4NGD2d/90+
TH8QPlWuNT5NwnI+i21RPn5feT68U5A+sWM7PnGIVT5VJHc+21HAPt21wz64vAs+
lKOPPpirNT7cIIs9Co3iPQWGFz5sTpg+MwrIPXZWgT1mIq4+3M3JPX1xmD4Hc5Y9
iPBUPsm8JT5s2qM9A5qAPhxBwT7gU10+yviwPJfF7TyxP0Q97PE/PkGkXj01vTc9
4KORPUa66j2Sbwo+7pz/PnWBAD+L0uU+6872PteFxz58nK0+HG2jPH3LET6+I0U9
iaoIPri3gj2abow+AVirPkNfMj6b7RM+/NgNPqmVyDzwuVM9wZmPPrUe1T4Sfdc+
41nnPnIMED9Gra0+BuBjPulxjT5/YDA+Jj/VPPhTzj7+smM9Q79rPgngsz2/XmY+
/SRJPUnldT1QZSQ+PGViPiecnT0ROTo9DR8uP+uV4j4QnRI9t7HmPRUkCT44lXI8
+rrNPrPp+z1/IUc+tnT6PtpUAj9O+Yw+fOLRPsnDXD5orgQ9z4JQPb88zD4jJVg+
6HodP7rE8T4CGpQ+LOT0Pvt9Fj8hKdo+3fdYPQDqaT6YxJ87JNniPX8NdD0uNFk9
YcW/PU9GBj2gkqE9FIqqPQj4Azzg4RA9EyACP43hmD59njw8lPJ0PmLcAz57mP88
CGwdPe+EiD3REPs8dY+FPrPjzj032MI9xRbFPf4ROT27scY+nq+BPgZvUj29H889
6g/1Pp3kKT5qVyA+iY5APhpAnj53YJk+QeUiPfGSlz58K7c+QeCbPjGPtD6GOxk9
sxQhPZzkhD5pqd8+wWTLPY6sLD5jYYw9MpatPeAIfjz+csM+CatFP/1/xT7U8qY8
nTSHPWAleD0P93w+0bMHPzejCD64rcs9DFViPaotoD4W1KQ8VE+VPUU30D2WcIo+
17eDPpYXaj7MiAY9x4EMPfhLbz69sJ47aO5fPW38xT78SKk+TX8dPSBQBz5pHt49
b0WJPLtRST6PQQ0+2laWPVqfCj127vc9nrGpPYi2xTwlbW884M5EPpJobz3ay+o8
WP2nPgsBnz6Pkb09L/O4PAk8iT5Tzu099CWaPstupT60brw9b/uyPpw4KT5QQEY+
kB2dPjbcnT6p6Gs+6hTJPq51nz3y2309bxEjPoReLz4w5H09RrcZP2yXMD7SbTA+
E7iJPZT1RDwVm8I9rK0LPjqhoDzpV9E9hrZ+Pb1+cz54Dm4/TYdtPolQBz7LfZ8+
4HHfPlTEVj7HOPc+P1tUPnFy8z69tfg9WscQPq7BHj0wx8w7Z62cPKsSDz7XekM9
y7xRPv9ynz3VGac9wtsGP3lj9T4SQ8E+xqbmPTrIID0SvLY9A1zaPOC0QT0K+LE+
7bMMP7ZJhT7ykc098hnpPGgF1jvZj2k83CC9PjZxED5Rbyc+CImCPou94T5j0bM9
9nDJPf7X6z6G5jw/hxW+Pp6kYj7rDv07F/zwPPvYXj3gyyY/K11MPuQlqTxe3yg/
cSAwPtz/sz30/54+fVe5PUOTOj4PIPU+obldPZ107jzTyGo96yQAP4orkj79v6A9
UNLPPI8kuT0QZWo8kVFUPpvLBjxGgBw+hY4WO553eT13Zkg+GLxvPQz2KD6mhtw9
j6kxPxNvvj5AvkU8XaAcPXhVhz3tshg9hk4BPrCZ+zwwH/87DqSuPZG3yD3Aw9U+
WDqcPjCUoj4HU58+fOoPPgQ3oj7Ztxw+44ucPnXUaj7Rpr0+UTqJPbiPcj75ZLE+
lZSRPvu8vz6sOe49cEKnPagQOT3N5tk7zIQoPZFUPT6WAIs+hYFEPTozGD6MJy8+
a73cPUXNQD0b+Es+54fEPGhHtz48JYk+7crHPAvwnD0Wuao8D5ErPXc0ZT7J+fI+
8znJPjsjUz6x0tM+PH4nPvIsqzyrjYE9zVQYPuybNj2GzEQ9sfhGPrNbkD7kdxA+
bafXPUp2nT0Mxts96mwwPvJfTz68gY89Z3aiPhY6wD1qRsM9LjPtPfo7LT2wng88
ZkCFPqcKFT9TGd09P49tPtSOkT0WR6Q+M2nePbz7lD4q4gA+YdjRPucA1z3YLSA+
U6HvPguRQT4L6Dw9u16/Pb1vqz7/rrQ+ssUaPkvztD1JOEc+gCTjPZ6Q8D20lJU+
ds98PTQv3D1uN8w+XUAKP0hp0zyfdU4+Cv1PPon+9T1Ynpg+5wKDPgyAPz6wL+c+
l2v4PUcvNj/PmRg+zbt4PWmVIT1G7SA+VHWBPaNgiD025rE9F7e7PSNMGD5X9R0/
REWXPiDr2z0TYFo+bBULPjjOBT9aZS0+atmLPgr/OT4uI/s+ssYKPqhX3T2f/pA+
EUcHPZ629D7OMrc+IcXYPZD60T1BNsQ9xIEaPfgvCT6zfMk+7F7SPRIKmz26xow+
rooAP1Bt+j7Qn28+pi8UPHE/kj1WhQ4/LQzoPvmYGT3ytNs+ami7Pma5RDw6FK8+
O7IYPggGlz7p1s0+/FD8PvAPFz6sio09QFfvPSv7JD9+FBo/yULCPvHIgD5HTKY9
6b7DPuSCjz1iL/497F0mPrz7ODzQJhQ/YabZPs8f0D27XkA+9MioPekDND3iPk4+
RJMGPoyOHT5b9yA9K9GsPqpGTz48c5o9H22GPpVeCD1IKkE5xVyKPuv0Ij0WEV89
UVbmPoipvD5LD4s981DTPIO1Kj6I3GU9vPYtPz37DT7pJpI+xVHBPbMdtz2EX2E+
eaFPPlgiTz0Cy08+F+kOPo3nVT59C6s+3jgHPiNw5D7zKXc80FoHPu5zUT5Jg1A8
AaZnPVtq6T1anN49X5BwPUYbcT5xL4U+cUqAPirGlD4+uP89ILpbPgJD/D1OFBg+
F/kWPhiv/j1uWHM+bQh6PQxbXj5OYcQ9DMmTPvyp5z3z/iI+LxgHPhB/wjye8/M7
dgmDPUU7KTpr/G89HetCPh+z1j6eYM0+TTsgPVPKIT7SiqM7AgfdPU9Ycz7wDLE+
T4qOPutGKz8cebI+L9ksPtbL5z0nSb4+lBEUPnmsbT6tv+Q+xsNiPklNFj+yOsQ8
4P8RPUwMAj/CB9A+m9u/PvSOaTu1NrY+ABTvPgfyDD/6VqY+DKpcPmxLoz7rwdY+
oQwyP3N/4T5X+iw/psdmPTJjzjyU1Vo/QPEtPQJWBT9udJU+y7w8PvW81D0tXPs9
G8gXPtmuOz6/Ri893ninPt98bj44brI8A0JkPaqigz7nHpw+VZQ0PnXMtz5Q+fI9
KrZBPStvej32OaQ9FGeHPRTIFj1uOKw+MfpAPf5t/j5n46U+FPeSPb4CEj+WzL09
7qJxPgGmWD5F+Rw9SH8aPjfd3j44cWo7RHy2PllNvj7kQEM+eZcbPhcC9T5rkZc+
zmMxPhvyWj2luKI+laOcPsEzBD+GkyI+C46gPRomGT8c7gQ/SU6UPVL8Yz5biiY6
/IdkPAdkcD5J5pY8F0OnPjw6Iz7fB8s+/GrRPeaJyD3OsYA+f+iIPZP3YT4EsCg+
4bzDPqNkZz3xpwc75kk+PuNYhz6yP9M+dL/GPr4J4ju91kg9hV3cPSs8gT4W2Ss+
XPAnPyN8vz2CgQI/AbKdPi9EYDyAyew9wnmCPiPHpj6qZAo/ZKI8Phe/kj17p7Y+
PmqZPqDVlD7zV4096LRdPCGcVj4XNQs+hvY7Pn/+nz4B+gM/7U4rP9e09D4Ij1I+
/3/dPqwloD4LYD89dIbHPiS4yj7GLBM9i4gwPQGz/z6z6Q0/FwGEPuA1YDwjP2E9
ODJ3Paj2lj752bo+WI4dPqDb0j46AMo9reCDPvMiTz5ZmGY+9XNaPXw7AT+JqMM+
s2lcPoj20DwqyYA9kK6fPtTDMz4kiqo7q6zCPjH7Oj5ILEA+JtMrPivhTD5Ue6k+
dVGvPae1lD3WEqY+wcLHPucefj6XpJQ9FRy7PV0cyT4c8w07LtYoPhQg2jybdvI9
UYmkPpP7jT3rgFI91l/2PmV00j6KA0Q+Ty6UPf8gqD61ebY+AXW9Ppm70D4BWZE+
7HF0PrLWwz4GoZE+fTYmP7YMKT814OM+JbZTPh3KaT4LFu8+VYmbPpVA+D2hKTU+
8XiNPku8Sj5SEoI+IVdDPkgNIj6su7g+q9eRPh/FcTssQ4w9JS2fPrUArD5nWEM8
gxv5PeZvNz745JE90O57PRLvBj6l83k+xCQwPzGtzz7jS/E+RIWhPuZE4z3PO+I9
jyxzPauE+T78UDM+4jNHPTV+4T1AcWg89vbEPErvGz08Kic+fLARPvVFlD3Uhwc9
bP4APpscFD5gnW0+FqVEPs5l8T1t3Cc+ipgQP8ucEj/DM7k+Q2TIPiR+4j3G8+M8
Cc+7PngZpD2qLjE+PXT4PllxFz/bI2s9rwqpPuRHpD2NpAs+KN24PTlwfTwxfBc/
+tHJPjkxfj5IjXQ9HB5tPlow8T4E7EM+PM5GPZMfFj3f6/09pTYMPr5VCT99/IU+
B+QRPofpjz0ARA8/X3obP0cHsT4gz4M+D8XsPnn4Rj6foH0+YmZdP3u4Vj9z/Cs/
Z6eNPu7eOj8FEhM/uP7bPmE6AD8D5cM+R+ROPytXRT9z4i4+KszPPGylYz4hZ5Q+
hKwUPiDVfz4CQKk+WpUxPpyiXj442QY/gEC9PoNoLj5PQFY+GTf8Ps/mET+fDTw/
dVU3P2QFJz8ItBQ/lskxP8jaYz/qhVA/DfZlP+cxbj8KAk4/8pYAP0HYpz7MMhw/
Two6P2sgQz/armY/B2t5P1m4aj+ixXQ/6HttP6WUPz9sjj8/y09wP/8OcD9Z9V4/
6I90P4DQez/asXQ/fpU5PxsSTj80TSA/zEJ3P9zmbz+t2Xg/Lth4PzDSfT/AAXw/
w8N8P/+BdT8Z12c/uT/9PueMGj9cchs/KxdRP9d3XT8OK1s/edR2P1wubD883EU/
3uRsPybpBT+7CMI8lUhPPkjCAj9G0XU/grp9P7U2fz9tOn8/h2V9PzpxeD+prXw/
WGdmP71lEj9TupM+N0BpPwqLfT/JNn4/aLN6P9fYdj/8Inw/sG54PyjobT/PF3k/
o5B4P4lZdT/Jhno/LVd9PxBRdj/35Gw/TH55P0Sqej+dAHU/UKZ1P1daUD+R7Gk/
uH9zP01Acj8DDXA/qhxjP3O1Sz8DwGI/3hxnPyHJXD8XfWk/RaNAP++YPT8C3lU/
WMs9P3xUFT/JRxo/z75DP04ULz+8nyA/mTNTP6zJwz5ILR0/+lVCPxhESD88mT0/
9Sg2P9S5mz6ZJT0/R2UYP5K9mT71Erg+0z7dPjze1T6Lcx0/8hGNPm8F1z0KmJM+
kRQVO7Eu+z487Rs/fMvnPiLuXj6DqJM+C6prPaSZdDxxhRg+SgTYPq5PBj+OPLo+
UN/7PigUmD7Raas+Tf67Pgol4z3K4bE98UuUPpdfTT7MXQc/d7DuPlnXtj0lGm09
tBWVPpf/6T7P+dQ+qm+kPulUGD6z1a4+5kkMP7sOKD+GKg0/XMY6P6syGz8YQIM+
ZU1HPnN0nj4HPUg+WOI8Pv5h/z00eus+4zPBPu/XYD1dIGw+hwLXPbjgDD8+nig/
fI8KP1fcHT8Snbg+CAfXPunT4z4r1Qw/tggxPoU/UT7irxc/cCz6PlzSdz4hKdA+
qz4MP/ZGAj9PIWU+D79NPsWSGD9hM5w+nuS8Pvx40T4Intk+VT92PYOFwj1PrLs+
4MmTPm3v5T506jQ/pEs7P+oAhj6DrMU+g2CIPghe2j5AZGI+Vs5cPv3nxD3tj1s9
sfaQPms4lT4mpfA+qT5bPjMyBj7TIvw8N+IVP0h2VD+R4ho/neezPttTrD0naHg+
csdpPZYvTj1Q1LE9pou7PVYznD6aKiM/EfxYPq5TZzuIaS4+vHXLPsfo/j49qu49
OtaXPpGeCD6JHwQ+8qrMPgEdGD/vWA8/Ttk9P4q3Pj+99bw+wg+uPjK8pD7mDxM/
qbLtPieWmj7PUmM+wezRPjz8FT994lY/BIkiP7OeBz8FbjU/QkYsP1Xy1j5q0Ug/
gyo2PxHuRz+kiyQ/EyT7PgOCUj4kDJo90yn8PpUTAT/R68I+YsYLP0ZqGD8uuOY+
oS+1Pvm1OT9/uWE/YPQzPwyGWT/1EUA/FtghP/ugbj+eRGo/j31fPzQsHD/bfUU/
9LJJP9yhMj/Sqx4/Ol0sP8JwYj++uWs/LF1DP9p9OD9/ZjM/jCZAP9knQT/i5GI/
TPVyPziwUz+zbRU/SusUP4BsbT9VDU0/zsJFP8skYz9su0I/MRpMP0ilWD8phls/
ht5wPwuIbz/YSmY/dP9yPx7obj9R7HA/XqZoP9K+bD/G930/RMF5P+bOfT+4vXw/
vUt5P1kNSD+/tA4/npXnPi1oEj/REWI/HDB8P/O6dT/+5Hs/qbJyP4fieT+MOng/
WMx4P3R5fD8CRHo/9xd7P4xqdD9Jym0/To1xPzmpcD8uVnk/ox5vP7glRj+PFUQ/
vxJWP3WWIT/kL1Y/+wFFP78gIT983SQ/ACooP3KARz81Oi8/s+IyPw530j5SFj0/
KIk0P7SCIz8xnjk/YADWPncE5T6gHsc9BWgCP7VxAz/FaXM+ERj8PkG9KT9jf7c+
cbQqPjnlAj9WLBQ/8oyXPoiyAD8F1Iw+4mAWPv6LHj98btE+ajEPP3g1Pj/3Q6I+
IVoAPxiMIT5hAu4+18iTPm+40j5YPyI/TN4CP+fFXT5EUcM8QVHoPkSo1D5J1ww+
z3WtPr1XBT/K/qY+G+vEPvmKoT4A6lY90xgjP6PXuT6NX5k9XomaPYXn7T0/etg9
DUfKPoA0Bz4RiAk/R3D+PlFfOj9b4vQ+YZDYPnNNkD6ZAws/Io8sP1Ok2T0dJ+I7
cBJ9PpqD3D4IueY+s2zCOmAi/TxTSpg+tOOVPpvCST0pCW4+mEL8PkjTFj6tEY0+
4s17PfRhRD3Sc/o9coerPkn0sj6tqsk9+BjWPhn/FD7nnso95TRGPdJjLT3lLo4+
lvSyPuE1vD16kGg+G7I6PoOjSjw6N409Xm2BPahpWj67D1Q95aL7PUSmtD4xP90+
244WPun7lD1LnZ8+c5jBPmhulz05D9Y9GTRsPZZ5Cz56ACU8hp+WPkvFUz61ddQ9
dJBQPum0tTwmH4I+sJbDPZ2w0j4HzyY/NHG5Pq7hFD4WhcM+7RcmPvDppT0/Edw+
MWH4PizANz7blEM+XI0OPyTthj5j8ag9f61JPgzm3z2ZuxY++2IcPZAFET6+9KM+
TpUWPjSoCz53l3s+iMF5Pgl6Rj5QO48+6iwfPqqftj7K2Bs98/g4P5J66j5gBx49
MXYrPT7OZT2vk0s8GZahPptBOD5M8bE9+iQjPqYZZT6up3g+fyFXPv95OT3LNeg+
B2KUPgMkwT5YoGE+06eAPbgkuD5vucs73ITTPSHxrT4hehU90qaSPsHEgz6PWCM7
9UqAPohOgT4d3/w99NxZPVE5rz5LTwM9mesFPelFgT4jI8w9y9BYPV/qmD4BQw4+
NRiOPmyKgj1rGOk9HAxkPrSQSz4iUyU+Pkj2PK/qKD5qQ5c+JxaFPUq6mT7UEAI8
S/YNP0gzIj+2th09bwWzPIWv5D1Ky44+1LOnPMrTFD50J4E+CRfQPqLjqzzvXXQ+
DoBaPh40dD3a6sU7xA05PjbAfj0gAqU99n78Pibyzjul/+o8ji0BPUOljj6/2hM+
jotePmUs8j21b+Y9A9SaPl2JxD4AMwE/OSzWPg5dOD7gfvY8W+TtPpXxNz216aQ+
4T6YPjLIDj7B47s96Oc9PiE2AT5dG7U8NLkcPb7vpjwaDaQ89Kv6PWBNoj4JcD8+
WXeQPphVmT7JDds+3trZPnkEwT1BfzQ+q8LAPS7kWD7PkzU+tyzsPh6b5D4B+iY8
idNDPl+ElT6nknE+jtaYPauIJzxvKlQ9BG/7PBxFpD7Y9Io+X0/UPZbMAT32qtQ+
VLV3PeVz8z4WqCc+gK39PuSNyD6eYTw9oYzWPtN9Uj3F2tY+rJS0PYFAFz7MOSc+
mujHPTqebT6Z2Ok+slhHPrBHlz7Ty4A+KXybPrrZPD9OHFU+l8U1PgjGtT6q7NM8
l5NiPvaQ0T5FdZE9iooaPykLKD6RUoo+WDEKPuZdcD6s46I+wcEnPFi5mT3pEss9
nbgkPUoM7T5vYbk9GevaO9ToHT3IPJg+nSggPwr1gj5/MR88uyiZPsjUdD6af5g9
t1LEPgixmz4GirY+mxJyPdS+Mjoz/vg+DzjOPqPkTz5DU+I9AUNAPt/dGj17BQE+
aggnPZma9TyZTZ49yGvNPrRHJj+RTis/ZdsHPvCcYz4FIyQ+pb8ZPaAdlT70Ud4+
MPY/PlsDiT0NVYc+lh8APgGOzj3m8is/VVTFPnuGQjviCw0+wsT8PWF+mT4sen09
d8WBPMlbPT4yqCs+UDlgPWDfxz51lhA+VHG0PkChYT5cSNM+JCOKPYOfjz5QiRk+
E2OcPrbo5D1o3AY9TbTsPSn1Jj4i6zk+vUWFPumgpj4f+wI9J0LEPZWgST62SU8+
eHOXPgwlyD5Irqw+IW11Pkz9VT57dD4/4I9CP+9JBz4PC+c9Wp9LPSwt/D1PmOU8
HjoiPq5zHz17FXI9XDn8PN2B7Dwi3S8+HcrUPUt9rT6dBIs8A5ttPQiWHD2SHBs+
ecaSPmHnFz39f7E+6bCDPnAmxj1AKMg+yEx0Pm4cYDyODvI9Y9gEPrArnD2PAUo+
KhudPnjfSz0m5/w+m2ttPjNyrD7toIY+XWIlPhDf4D5n4iw//HdpPsBFCj45IEU/
zyoeP68k4j5umJU+m4QQPGGqnD4e5cs9c5lcPQz0TT3+4ZM9XfWIPjbi7D7SCe09
p1VfPrxdKz2XUvM+3vpYPLYgjzt0hCk7c17oPXA3rj59VJs+hTJJPR9YQT1yDi49
fUSfPlVGEz/Iraw+xySQPVvw3T6EIZg+4gInP3ZuJD0m9d4+v3WfPUQ7oD6R6t88
5b6GPUYFOz7OlZI9wqE6PUhmDj+yXSc/n2A6PwugjD3TQoQ9tL1BPYvIZjxssrQ+
nRG7PjID6T4qoIY+K/FVPj/8tz5J/is+YE4sPsul+j7aDxo+WX9LPqE36z0AkKw8
Qiv3PecFXT0llFE+zO9uPfMRij1hRTo/Ph/ZPWJssTz4ems+0HYEPwklND5WQxY+
i6UZPrqR2z2ckYQ9aOiEPhN5hD3AcMI9zFZ1PvMdYD6iMkI+O5yZPvtbIDxV7io+
CU+NPRhNVz4if6k+RRZaPtkAvT36bSQ+dGKWPjAoIj4cR8Y+OgN+Pe+Bwz1AlYo9
LC+8PYxtpj7/Q1I8FHK2PgdN9T66lII+WCeCPj2VWj70qRs+CgMoPhh5pT0mPYk8
MFa4Pe39qD6GvCA+snEIPz1TFT+Rovg+WSOVPjayjz11VG8+ft9tPofBmz4qvck+
7fQLPrjtrz3S/4M+hw4sPoa+kz5X8b8+zzAMPl2nez0JqJ8+4+f/PYSKPz6O/AE/
QcC3PTS7oT1MdHw+jtGMPpLA6zx645M+AZ/ZPr5fKj7Szms+tVd3PHm/ijy1Ksw9
6ZrTPMYRzT6dZ00+j1TRPKEqpDwPTtY9L3R4PgVWIT8Mgz4+8PTkPaEtRD19RhM/
ZB5bPrDZvzyvEAA+cvnCPq9rRj9C2Ls+Us0XPA5CsT6vi6E+rd+VPtTOrj4KUaE+
FDUJPrxhDj0WxEc+SpYDPV0YKj3m+Vk+7WI2Pb5ArjwPikw+0phNPk15IT1gv4c+
mcMGPrUksD7UJiA+ZhCzPH5vzz4HY+E9UrgUPdmT4D4QPTI+VxkGPWysvDvoxzg+
UrOmPe6VKT7wyYM+JmHOPd8ymj4t/+4+ZE26PJinHT2RfOA+W2YXPWkAeT4BD3M+
8p2DPZyI2z4x+K4+eqsDP6OsGj8F/JM+7sctP6PVOj/tSz4+2FmfPqmGmD3Rqog+
Nmg5Pheicz2DIgI+Pf/dPB5I1z0RnN89trSTPni/6T3hUZ49ssQ8PcOBID91HP0+
OIjBPucYPD4EHxQ+pyRHPT2bpTwYQow+S2S6PkM7uz5bt7I7ZQUUPooFBz6EsRk/
I00LP18/MT6KHoQ9AIrnPdKQ0z1AQsg9HUl8PsQB2z0fBIQ87eLtPozeSTn0ZIM+
C0oEPzpwBD+HGIc+HQUGPebdfj6sKXk+gd50PculyT4Ne749+vliPOur4z1+ytg+
G7wFPops4z5LCV0+LkSuPNOYFj4lFvU9Oz9MPlCxlT3LwcE9f5IoPstsgz7oBaI+
H6cuPHbgdz1fQRs6vb9RPm7lCz/FxEA+mjf4PTIoiD7S2y4+NGFNPtxb2z1sfZA9
0gCXPfuEPT4oKvQ96n2xPh3ajj3A8js+cmYEP5U+Gz8rQPI8TSISPg4DTj1QvZ49
U7HEPYnPXz5Qz+8+rW3LPsXvlT6Vmq0+xVcwPoQXkj6txg4+NidUPijmEj1xcbw+
YMIlPmNwGT+Lpcg+DQeKPu8GxDvKJso9JavJPaI0+TpLp5w9dQ6CPUWFnj5vv6k+
TW80PxG4CT+QNrg+m1yIPm8Mez5s/6I9+oVlPgrqgD40s+Y9ZIAfPvSdLz11OjI+
ZJwnP7NAnz1cAQc/Wvd9Pu+KmT6mGrY9qjWcPrMFdz7dYYY+NTy6PmmZTj/QNBI+
RJMEPcBmxD1RuCM+1qcAPxJlBj9zGew9V/zfO6I8dD3Uqqs+dNyNPlnx1T56qok9
FEgWPu6a6jyMaSY+5V6KO7lKWD5vfgs9mszIOzvjCj7Hiuc8U6MhP++WOT5OY7M+
hb0GP7Ts0T7k2Zs+YKA2PhPX0D1fN4Y+D5DoPr3kEDtG9Zg+ju4qPxGlqT6PbiY+
qs3FPEsXoT4gUbc+6r+uPomlJz6Q7Us+hnnRPlt1OT4ekN485zlePuA+Dz3TQYI+
FrTFPpaaYjzXJw0+EIyUPq1qwjw5ysk8UOCuPbQUoz5d/WA9OUSHPnwKrz5xxvo9
jf6GPmB0mj4dCZk+ZdlJPnYniD5AHP094z9RPhaMKj62/Fg+Sbp8PRGKYjuENCY+
SwcaPl5c1D6i6ak9hAruPWrdTT7ANmQ+FPy8PlllPj2qvQs+DUctPkT5hT59FD0+
BAhpPVfLpj5eN9o+fyhjPXeQljyZopM8tM8rPvTDeT5QBUg9EZ1YPsbnEzx6sL0+
ErKjPn8rgjxIW3Q9YeGWPnRJpT6a4YQ+gfd3PhOXHT6Vu+Y98DdZPd/CLDzWv048
F6IJPqNnzjx8JtI9utPHPaS1Mz4HrrM+EfyqPlJQNjmGoKc9IpUSPmRONz5lFtU+
9cX5PhSIrj6tjQo+vECuPVUEkT0X8B49ad+sPsRUqz7hdKY+W3JgPEvIgD7MA3U9
WjpqPnCuyT4mD6o+jfKKPhz3CD8Y1TE+DPHiPKpXAz1zCI49ZJdKPJJjBD1csAc/
YY6BPhr3kT2rzIg9T2yrPjIc9z70Wsg+HQSSPmGszT0ExQI95vsXPaHMLT4VYYg+
8LpwPjcfcT50gBw+SCemPYQIAz1Uf3s+HF0AP+l+pz3TNoY+F7rqPlIB4j052u49
BVKFPdbYbD17uSo+61lrPfg9/jrEwLQ+r1iMPAijmDwYc8Q+iPONPsXbmz4n7NY+
EwogPw0zDj421/k+S8BaPefoCjvSsfs9NsqBPUJfCj4k53g+WY3tPnN/4z5xf8A+
8fo/P1dtOD8Z6SA/VsBrP/DRSj9ALQY/riyoPpDTgD0eo2w+ibSrPeNd9T6fJnk9
PjImP7mHUz/0UTc/6mIxP3xyWD9RtDA/DlDgPjdPSztVo44+DWXQPuSVLj8YU7s9
FGNkPdKMpT0pdsc+CVpSPhwqHD8OpRA+hT+kPnpEIj8mnxU/WI36PkL9tj6Zt9c+
6ynaPoskNj/gAjA/AMxmP/l/JD8B9t8+QPbaPlgaXD+SUk0/DmpeP7oQWj/SwEA/
JWs9P+skFz97TAY/17MKP7J8Oz8/U2U/n4BkP5GgRj/KCzY/HS5MPy2BRD93hjE/
+qBHPyjzWD+hO20/bcdbP53hJT/ZEEI/lXgyPycRXD9miV0/nU1eP0NuZz9Fxnc/
pT1xP9U6eT+x8Xo/AGJ9Pya0dT+b6Hw/Eyt6P5ygeD+xBHc/rxh8P877fj/4vX4/
tFp9P2DadT/i4nI/ajVpPxHNBz8LtwE/4+JBPuiR0T7FYmw/KSB0PwbZeD/UKX4/
6BN+Pz5meD8i/Hw/y7BzP5qFcj/nRF4/0fpLPyOecj8vX3c/mDR8P7anfT/oi30/
IzV9P5gFez9hWXo/TOR7P8SGej/q9n0/5al8P2C7ej8XOn0/Eg5/P8cafz+cQ38/
uVF/P+IEfz+mLnw/WYZ9P0nMfT/Us30/VyZ/P2uwfj/NYnw/2lB/PzQ7fz+aaX8/
LC17P/mPfD/4f30/j7d4P7fGdD9CayE/QoMNPC3z6j7jHDs/Ngp1PwKzfD8ajns/
v0d7PxHvfT8Lvn0/4XZ+P79gdj/hm34/c3x4P1EKej84vHs/pzZ5Px0neT/Fl3g/
RAF7PyndfD89WHg/gFd6P0vicj8KM3I/R/tVP3vcCD8/+08/kr5hPy6xbz9WuVk/
wjZ2P7XpcT+re2M/d8pQP9jIHD8FoPY+iRAkP4ZJTj+jygA/r8wUPxntUD+PLGo/
zAMrP/cCmz4SVS4/XLp0P9kJSj+OfEM/RNJRP4uOWj4Mmdo+vuWAPg/IqD7z8g0/
3gPHPj5Iiz2hYGw9EQ0/PmgYiz6yITU/GYQzP+u1CD8nfhg/dcYJP0o7Fj8r6u0+
KdDUPjeyKj9dYEU//84hP4g6DT8Sf9M+0aIBPuzvHz/ApD4+GDm9PjOkUz66R44+
afhqPwGsSD+5dyU/BcBPP5z2bj+yB0Q/oH4EP9iDLD5u0dQ82PIDP14j0j5kLUw+
WJVWPf1dgT3uEZA7Ma/GPgHMqj6LthE9KrblPF3oPT7XLpQ+eVZtPo3kSj7Rz289
9zKTPJQsqT1Q51w9C41VPkEwrT0Oe2Y+RKuEPsdNnD7w6Sk/sg1KPr4TtT7nWR0+
XgAxPcMiNz6Ft8U+d6C1PfaOBT5qD18+KBKsPjtdyD6RXiI+ZfmsPY4WBT/GTjw+
KMEfPYhDpT6nD8A+0gGqPoLJND+vx4o+9UKMPtlSWT4W21M+LzXkPtMfMD4SgEE9
IKtjO5Z2rD2Bh3k+pCCLPjftsz6Jxyg9LKfnO49BzT7YNpU+a4dsPn2otz3AU1o+
B9qcPqmzCz+M1ZQ+Lz0LPlw6iT4bDQE7x6ZEPmTKAT+Oovk+smtPPjBDXz7eJFk+
H4WDPlrQKz/p6mo//lZrPq1tkT0jS1Y9lpuGPpKHTD4gfhU947bzPdCFCD5fEK89
hfztPnbALj/PR74+uFWGPvRDLT52/jM9ZpbrPn1N/DtMwYc+LDlIPrUAkz2jR8U+
6iSSPbJLaD6dSxw/Ff7OPf7mzj4DCEM+qpenPfYlUD02QYE9JMxJPNg9WD5wUaA+
jPXWPXOndT4eGaI+E1UkPog/Aj7DJIQ9xLJhPXDcLT7zB849OFrLPh2ilTqZT1I9
ZkEfPi+fDD1TPxk99J6hPaI3Bz/qs8Q+VOraPWJkCT1jyyI+PPg4PutMEz+jaNQ8
YlsLPf2n0zzpotw+1LqwPjP/jD7e2qI9ThqePUv2JD7f0yQ+GeazPY82fj1W/sU8
RFAYPuFAsD0mu0M+M6A9Puk2OT40tPM+tcJkPcNiIz4HRVY9D+CfPviInT5A8I0+
lpLHPSTfNz6eEbY9pUrbPTVMhD375hA+584SPg/hrj6NwhM+9BTYPC536D0zcpo+
L035PrG06T0cXL0+ni0wPhHcKT5azBc+JY+SPpxh2D5Kasw+ZVghPuHfED9INGY+
+1ptPq5OzjxLskU9BdTJPrKgpD5utOo8GdLSPcJImz5W6JA+rHNYPY0z3z7mPTM+
WgtgPrErKz71GnE+qR4MPtmc4j6G9sQ9EAQwPpBy8z5JhkE+O+ePPq5DuD4+qBg/
jCAmPyaquz6KvXc+c5iwPWhJzT4dDoA+SVxOPcUQcz5N5A4+wUStPdrRxT7LEPo9
ps9MPQHVfT7oDZQ+PyVDPmnaOz5bAdE+O3hsPYio6j3xiWg+N+0vP+72Hz+yjgA9
igmoPmBjCj0xdDw+6yWDPaPYcj7Y6hc9XcWOPeSgkz6mhow+XR+IPSIcuz0RjnU9
apyiPd8EzD4PBUg+p+eIO+58IT7IGmA+16AhPp44cT4AhM09s6r1Pb8mHT6/ngw9
ngY7PdX9zD1CFM07rhIFPyYzAD9ddlg96vKOPubD+j1E2Vw+5DCKPpV8Dj70zNk+
fQ+WPhjqBj7XpT8750dCO161rTxMdDc+jjFyPkrMZD0C0ig8cUBaPiSbEj4tUYY+
8gDRPhXS3Dq3Zp0+XvsKPpAMqj7Wirg+RTAmPga6Aj+K2I89nTKKPKgAeT6bKN49
sxYBPULC1jykgoA+UH0iPjE65z3y3I8+NWgbP8RK3j4Wdgo/YIadOzeGjD6ecRk+
XAO1PhENvj6C8Lc9iAm/PYEiDz6i7w8+HnvXPY0jTj44NL0+Wzm0Pnu/Pz19a6g9
sA3RPZ7XnD0xJbs92M5NPmKtsT2bAtE9uN5/PfkZnz7OnFo+QheRPkkoWz7OlKs8
tuH3PRZkeTyJrZ48a4ZTPc0nIT4bBVw7AzspPc2+4j2cGRE+CJmaPTlNAD+0778+
746uPaGQoT4qLSw8Dn4XPULzeD4ocXw8yRtnPqy9Pz0eyDY9NINTPdUPiD4xMEw9
urZ3PuCclD20d40+9KhhPvRjWz4xu7s+hvfSPi84tD5/olg94enuPIpAJz4hRLQ+
mOcUPxcMwT6cy5M9YDg4PuJKlz6h4Rk+ZqKQPtzavz24j1A+cLCsPfWvcDzTMCo+
FEq0PaLMKj6DFLA9fQ/EPSSofj4SLcY+BZMAPrczOz1Kfps+I1G0Pb2pvj0bI8k+
enJTPjP0Fz1ZQ8I9Q4lxO9lh2j711vg+2cUMPsNSYT2V8pI+w+ucPhgWpj5/kCU7
68gJPrBaCj7Feog9IHO8Pg0qOD5VXpc+iMQTPeTwEj2Q8D4+K8sxP6ahljwwI54+
F6tIPZTkDTwgo5w+Tz4IPsEKvT7ykJI+hEEoO2Nb+D0B8R473tb3PVH8kjyi/9o9
dHLWPk2IPz7GkTg+tqTHO3lokD1SPok8Q50ZPZN7MT0ROBU+ToAIPi49Hj1alO48
uS0OPu0kOT1OTT8+gaQ1Pgv1Jj4C+5c8udLzPMZNYz5Iw6c8gGwqPIud7jodFjg9
w+tzPjyprz7VUgM+G9uHPmEhRD4ev9c+EVBDPtGYmD26zkg+GkvQPY3qPD7df24+
CNiJPq5DBz1oIl48A1OBPlVSvT2iYYg+V8tzPt7rGD29lgw9xxgwPk7TEz3qwrc7
UFqlPLDMND7Gt5E9kX8LPsVdVj62ANU944MTPcdPDD7NsnI+U1lMPcpsgj5zLTI+
XcntPZSaOTzbe0E9og2kPpEXnD7YrKM8NY1kPsFgED/Wd8Y+smmbPi9XjT4ZcU8+
5B7+PHCpLD5Qe5I+GIjhPtIwPT5OwgQ9f222PfV5tTuoMGM7wLyAPseNpT5vcQg8
PJBYPmq9Jj0RFbE9KjqZPmuyUT7qZiQ+nzBsPIJx8j0Nk5Y9/E06Pm1gCT+xtZ8+
+pUSP0x7Cj7ZBxI+lfSXPihmszx7OQE/HovDPUm98j6GwRc9gmU3PflxQj6+kY8+
N553PiAI/z0Sm4o+lR2RPAxWcT4L+o88cdAKPhAtuD06b2Y+0bHPPuYW3T496Gw7
AJ/RPc4bAzx/I7s+DpZxPl8l0z1WoKU+8f1rPutrlD6U854+kbcvPvv9AD1lW3Q+
nFqvPn6/BD6HEDM8tBOMOr6Kgz3cj649FtScPft1hz5lv948Ej8/P3/Ygz5UUZM+
pkcMPVjPdj6y5U0+8OPIPRaHGz4v2Is+AwIKPJ6ccD6p5FQ9ZRFFPq/agz6bBS0/
aIgDP01Arj0/yIU++YvtPtDd5T5QV4M+++QLPiZ4/zvbYHU+nJyjPaMhNz28xGA+
p6O8O7uTij7CHO4+zXs3Pf+Dgz0/rlY9Q8b0Po1lCD+iMuo+G2okPuzXnj2ScUo+
JBkGPyGVVD4twpM+Y4FOPu7baT5n77Q96EegPHMNIT0XVFE98bFzPJV3eD2Hz7k6
wGZMPa/vQD7klXM+thPqPk5ZED5OJa8+v02cPtbF2TxIc7s9cIr8PTLKgT4XnEM+
/A46Pa6QjT69DuE+/Lm4PePJZT54TvA9m552O1Vwrz5HrZA9qG0yPYz/EDy9U6E8
qHaIPQjpqD4Mlm8+xzJ4PSGWBz557lU+zamuPMmjMj7WjuY9UUILPm7dPD0Ssj4/
ekgRP/PyUz553J09cO8nP423bT7xVuc7WlhEPiKmwT6YEkE+25mDPvWZDT7Im0E+
/LzkPjFtiD5Ov1E+NZDAPasbFT47P6w+kkecPr9U7j3SEds99wnHPQNcgj5nm509
SNohPUn7IDxb8Mo6su4sPW04kT7YXsM9KfbCPS78YT2UdRs+yamdPqK4vz6HDx49
jvUVPa9IDT/tc2Q91uLePRyYMj51s50+yO63PmAesD6r/0c+y5cBPtHAmj6agC8+
kw4DO1GGFj8Zw9M8GXh/PcTIGD++u4A9LsB2Pah7Bj3jCWQ+X6HePBMhpD6ylB8+
jmhXPErHLj51t+s9Zu8DPpSG+jwW9qs9w1o9PSK2kT53zLc6qeWvPaWb2DxVpYg+
7sqePtSJnz7p4yY+dibxPBBq3D2UJF874SJGPrFqAj4hcPo8MeeEPsiXyD66OUU+
kGHLPf5Qqz5BIoY+lqWFPegnDz5TXEs9SBYXPpnkYz5lnp09f4SDPbWlqj2K5Vs+
/SntPkakAj9DGsg++F2mPs3aQD4+8Fc+/MrSPgW9Cz+Vn8c+io0PPtAchT2SGXc+
Lm1lPEZaLD1hCkQ9GxNKPsHhOD3GqoI9nOEwPwLFoT20BGo+Eln7PZeAFj576MA+
cGCAPjOChj0PI5Y+PQ5JPo6tmz3ozwo+YhtxPkJfbD65nJ88c1D+PCdPqj4KvJY+
m6QDPrXynTxrYzs96FTsPgJmoT6YhnU+Qrw3Pq96Ej6DzpI9kQpBPaVPVD69e3g+
PENlPqPRVD5m77M9t3Q8PqraDTyouRw9g/0sPckIJz0nvUk9vABFPwSmpj77YCo+
CZLhPUBPgj7Zynk9zqNgO3vGgzyVUKI+EXPAPdh8Bj1/yFU+UPqTPXrolD7ElSo+
lV22PXgPKT4YeFA+t1LRPiYuYzxLKMM9UF9uPnlwDD2zoYw9X48sPi+3Pj/ICcM+
moZTPstPhj4/HWE+FgtLPkPqrj0RSSs+vVtGPrEhYD6uAzA9uMUfPSPHpj69w+k+
NAv8PljEkD5OjFQ+CFgXPn99KD7mc+08s3nAPQOmJj5gtLQ9Jf4DPw1UPj9Se7E9
BDZvPh9fAD1DXGQ++4tXPktlkz3Jm4c9/EkGP/C2mD0HG7E9C9yFPndHiz5xRVc9
xJdlPvmedD7CHGM+Q5bJPhrUBD8/Nxo/tx4HP7PQxz0pcRM+PRcCPvEu1D2Y8Y4+
/72WPv1hmD7ppm4+71CoPMVEgj6NDsQ9ka7zPirlyT1dMTQ+CDafPmsuRz5eTQA+
t2wcPvLFbT7hGH8+rLMROxkydz5gnBY+XrgPPXC4vT0tpQU+NGFPO2G2FT+KTQM+
Ku2DPV3CVzoAYQg+3SfVPWGa+jyC47g9WywzPsZPAT05WUE+F6i2PvzHjzzIN3U+
yHNdPxGTKTydZo8+A4yEPuT8AD498qA8Zr0qPP717T2d/cY9NYWTPiQBED4uZ5Q9
QTy7PFZX7D02HaU99X/sPfSKUz1zTIs96rxZPnHiIT5aPZg+vFMdPnG9lz3dBYA+
FZzTPlpeAz832TI+kIqKPZrP9jysFpo8gyY8PvjNDz2Zuh4+F129Pl1Y3z4xxvM9
2HK1PuHu5D6luJE+Djd/Phd9qD6iIho+QApSPhKDCj0QfZk+B1PDPfM4kz6s+U48
mxxjPf6Piz1nGi8+sg1QPhA5sj4nOik+d/2EPegLDT3OOA49HHwAPm0Tpz6vjYQ9
RqixPn4xmD0jczA/8iASP5z/FT7eES0+LbphPGTKFD5o8oU+8lNyPI2IaD4wdJQ+
raYHP+Ddmj6yut0+OY9lPDlkaz4EJuI9lAHfPiw1zzzw0fM90ILnPLidMz4uv4A9
4dBIPp3mhT5JHQA/ll1rPksuOD92SeA+0sGSPuN/sj6b9Go+1PBKPk/ThD6vUwo+
oRcIPVjimz1/X+U+kY8ePjXN5T1ayTU9PooAPRMrDD5fSYI+NYCVPYmcjD7zFAY/
j+eJPuhfxDzRavs9JSsEPqJDQj7E3rw9zKHNPNKMDz5Wwo08HTqPPVBxtT6enrA+
KhAqP4hGAT9Y9JY+rY4LP90R6j6XWso6ij2PPoIAID7YER0+LFacPtR04j6izpA+
flJnPkJdDj3oPmY+fe0uPtKRQj03Nos9K8A7Pp/5FT6ni848xYW5PYa2jD5z2Pc8
c2RZPolTHD2fRpk+MkvHPrEbbD4rF/c9JwNyPhLSiz7LlzM+VZVcPTYsjz6SYlU+
3PdIPoZK5T4bMxs+MWDNPrU8cj7GsQ8+an1GPeZk+j4fI9c+w5++ProIMz1GSBY+
EQnePXGAzz5Bk8g9APvrPPWIATzrMw88u3ktPp0eKz5lrfU+4mbuPnNisz4mEaU9
jAkEPW/TKT6ZvWM+/2MlPmo+lD3i8/Y+jOQHP2uwmz56Slo+LtWSPgk8Fz6BhtI9
gmj3PaeIIj0+QwQ9gKPzPRipPT53UEI+6zg8PTvQzD3z0GI+GiMXPmZbZzxJYPc8
eMTDPLKYjj7l7E8+zfCMPaBLFT6/ptU9jwq9PqmmRT3HQOw9e86UPqRRMz0nb3w+
Q8YlPqw3lT2FPFM++KAOPuuknT0RIrM9jBzPPCZcFj5aL70+Qp94PaJ4QD72VjI+
lU4EPmL9fz2d+N88UT9TPvui1D7ncoc+8kwyPkOatj6N0ns+UqpIPkqDwT2e2Q89
oz2PPVQRBj74SPk+bXx1Pne80D3boSc+HtGMPuO6Nz4lUjA9fp+cPkfZhz5EVDY+
lhq/Pn7C0D2dnJU+wNMcPlRHnj2HGfI8vwgVPgwkoz5ikw88sYQlPosL1jw+wIs+
OTNsPmwLCD2UC7E8CgnePTZmTz7BNvA+I39DPpjtyj2/e3k+DBm6PVLh6D1iGtA9
eAuyPj9v2z42ZI8++lfOPsPs2j5q2N89QAJfO+s+3z47OCc+TBEEPlQk8j0bmgE/
6CRpPjMKOT4rN2w9z6ctPVDnBD2+/T895ZNbPg7kjD6WGGw+D8WhPSyQvz4RWjk9
lZxYPnzslz5ZRw0/RgZjPpJ1uD2GNTQ+jIsZPkdt6j5v3OA9Sa7zPQRc7D7eITk+
IFnlPcRmHz1q0+E7lfwtPAOsMT7ZiQI+SGC8PpKsjzz5b8Q+jq+hPuyHiD7MVRI+
RuawPPYrMj5OrOc+8W1APpj7CT4Tg6s9gm5SPpqTWT3gJQg9IbZcPr8Tgj6yLBw+
NwZFPo2ckD0/yFo6NGhaPEXPCz5QVkc91KsMPbW/zj4EucQ8I6FWPrwzKj5DK+c9
ii0IPpt1pj4h8mk+H8FxPirGQD60v5I+XrNKPj/gaD7tFvI+dqp6PlgU0z6L6zI+
TmugPr+a9j3Qabo9/dRDPvpqHD4SSm8+GlHQPaivxD4uM6g8oi1WPYWcGz5beW8+
FziKPDUMoD4C45k+5NeFPfuIKT6F79U93cgQPjkYWD4WjRw/MdQKPwZ0Hj4do+o9
2NrwPmrqij6Nywk+qBiTPl8wxz6xO0k/Z1TiPrf/Sz6vm9Y8QpqbPb6qMT6yHwI/
W3HkPnPAkD1fOcU+wAPMPfkKMT60NJI+z2BfPY0LaT3Qc789SmMfPo/Tvj3a5m89
LQRJPArJFT8JTL0+Utz0PPOg4T62LhI/1kUVPv/RCD400OA+x3XjPc5J+D45xaE+
14gCPju9LD7Ywng+mqzpPkEPPj+5+IY+39HuPd+gYz5OVRI/uDf7Pt6o/j7CQwo/
Aaz2PeZRED2+xZY+Qo1rPbdv3z6MJls+H8MoPrimET9EKzk+isaCPi40qD5dLQE/
IAO1PgMJxz17dRg+Q+i5PXCnsT7zP5M+CbuCPjv7ED8WLQg+siwgPz7JujubaAA9
qAKtPhFGOD5X1Cc/6/Q0PeEk/zwQzy4+npCtPfierz5tDjQ+iGNmPsdK/z7VFxQ+
CaWYPgviSj6pptU+Qg50Pt5OAD5YvB8/t5loPv1cPT7XVCU+79yQPL8/3Tvq7kM+
ZnyxPV4pkD6dYow+Fk8jPmvbKj7e/G08w32xPsLlnT0UUME+Ev4FPyzGNj5ctHM9
Tv6oPpI0ED+9YqQ+xXgaPtm5QT4Tep09WQC7Peg8iD7Dtqs+OxagPnc9Fz3IS/c+
YdADPcnbRz1fwmI+8aIDO9djjj4AuX09uN+lPZ3gTj6JwRA/Nui8PkMUBz9aPQ4+
OPi2PgHSvT6oj4o9GePGPRRjAz05pq88fSCNPuTgDz7nNEE9gvg1Pqxuvz36fDY+
5HTFPsmQfz0nh68+Od8cP09/9D1eLYY+HnabPoYZmj7cCB4/EperPuiSOj6UKYY+
KRdZPV3stz5SMP89e+bMPrvBPT62+qc+apB8PjRyID6Ee409Pun0PtAF+j0i1eM+
E5URP1EY8T1VCY08N+wFPhtFmD0b3wY/4tWkPkb3JD6/AL0+txTTPjrjLz7IRQ49
23DXPnGBRz7H3jI+jRjnPnkO2z64tJg+ZwiGPqgbsz62E1I9a57OPox+gz57vB0+
vIMIPQjvFT7qPEs+EjEkPmyhdT3OU/0+8CtsPcNXKzx0Nys/rOxzPmXd4z2Bsg8/
QqKtPvTWZj64NpE+kHxpPu87wTvLJNc+fVl6PlnpMD9rw/k87nZSPg6K/zycbVk9
DzibPkbKOz2xiZs8JI8LPVXXTD70EoM+TJxoPh0BAj94Wwk+zCo+PjzXLj3JLbw9
to5rPqcukD4L/44+SLNAP4RL6DxUhBw/mc2UPVG5Jz3SV0M7O0kOP1HSCz6wXXk+
bz2iPnBilT1PwEg9V7J2PX+mez45hJQ+p2FXPt/57zxm/s49iiTdPRv84T0dxn8+
MgO9PiHZhDtBWOI94fjOPkG5Wj4BO5c+Oe2oPl9C0D45vGU+2lVrPh4jkj5agAE+
u1QyPnT5ej7d66M+Ns+jPtg4oDy8ww880rLJPYQw1D5fUx49LoHePey5oDtyR2M+
Tw/pPrfUWz4q0UU+6uVcPkIxpzutfZg9bmL5PjwKzj6KtAI/ZKDdO4cbkT7k1fQ9
EGByPA/6Qj4xa4M85UmoPn87kz5FCBQ+YDlZPtmDqD6C9CI+Yfk1PX4+jT6rpUo+
0fuFO5xwBD771bU70dcTPm7ulj3ydVs+xZvkPnvChj4pMKM9txRJPp5+Kz+dlQo+
toQ5PrvYED4P6pU9qnFUPcGv5z3CB/U+fkQ9PVkRoD55FBo+Fw+kPQ+4UTxnAFQ+
1kmLPv2IDj+eobc+zSqyPbr68z27tvs+Db6FPqXPVD59vVs+V9RFPbViQT5P5Uo8
/PYBPif5UD6mji4+8cbdPU2iQD4wuoM+dojbPla8cj7zznU+RNrwPcr33T3rV4Y+
++FHPXRKST7XLEw+2MGqPmE7BD+TrAs+hwquPVI/ODyW2vw98+KwPigv/T4pDeY9
gdUnPinCRD6etQA/VUYMP7iMbj37w1A+kY18PjWCyT7e1bI80HRmPhV9qT45+jc9
g3GVPCitCTvWmbQ95N1pPaemXj464DM9NoQFPMQFHD7idC4+9SSDPs8WMz49uUQ9
rqc9PYmQij0wAGs+1Sj5PnRWUD/JmtU+n+fjPRo7DzwlmCA+5bJNPiW/2z2SKpQ9
h/WiPiHQ4j4CXd0+vK+cPktNBz0vqe09JZaVPJHBnT7t7pg9uMGRPhcljj2Od0k+
2hAdPg8A+TocBPY+Ph7EPfYYLz5T6I0+T1ytPet2wj1h89I9qhrQPjQBHD6cMgg+
Wz/5PijVZD5d7Zk+wR0KPqsDLD+xV/U+W63QPTaarT7ObF0+ZtDVPbvA+D5hj8g+
KZaEPeYrpz5E8z0/KaEyPsFYIz4ZYaU9vUptPsVa5D6irCQ+ea0IPkidMD3qGZI8
VouvPN9KED2NSKg8d0KvPo/yjT3sLAA+Aeq+PXW0iz4MLPI+40VQPiyWij2GdSU+
jTeYPvhWTj5OkG0+dIKhPcHD/j28R2M+TRuKO+/IMj7Fqxg+qQ1bPgFXmz67Jqc+
aRFPPlLyLT4CQCw/bvoNP6j7rj0hiFk+762QPnm1hj44Btc93j8jPMbxIz2W/J8+
pdW0PUjihT7r7D8+GKv/PpvxxD0PfVk+4LTpPTE3Oj2pVhk+igZ5Pn598z3AU5E+
eo23PUQWwD4JZ/E+P9hCP5fOgD6P+zk+kmSbPrvWST6Si/o+3PhiPW7mZT3MO9U+
fL8NP0yaGj4t+Fg+VLlQPqWCDT0r1Do+d/PCPbWSeT6my0g9xC9gPMFblTzMfNI+
B9wfP2kaDz+eDm4++kKNPZxGBj+kKVU8fZWePojeez37xpE+8nbLPrrc2z3hZVo+
UVhoPPe5qT5b+Zw87b2EPuJRhz5fM1M+UUphPk8Bkz0d4RU9IWOcPABMWz74Ww0/
jKGVPvfjjz0+StQ9CR5VPisjPj5HlgY9SJWsPcGKUz3FNIc+zgGVPuqpbj1atCA+
3nAuPgcSCz0rBe89GYKBPkQRPD1Bs7o9YEn1PkkK/DvK9o4+dKLNPgBCdj0/fdo+
M1yDPfn47j1B3U4+1obDPgbH3T7lFbA+aG8tPjdaYj2QsUQ9IfK2Plm+Hj9XypA+
YhxiPQvu7D0Y7o08dSegPtmOfD3h5C4/Uu8hPY+YBT7CNpA+kqeRPu7ksz6fToc+
XzmSPXrgkT3epeE9beKBPLP+Rz3ZA4k96PcwPhsUaT7lFrA+eCnxPmuaDj4NCxg+
rsuzPe/bJz39jNQ8WXvPPSjfyD4ZyA4/EocDPq71pT0i/gs/nWbmPgS2vD3iNSM+
82OcPYXpOj2XCu49gcGPPGIWFz7MLY89pNkgPk8Psz4qPbA+BQhuPqI3QT5AjJA8
0dc3Paw2Az/P6cs8RGmrPFW+Wz5nEL89zYzoPR7Zrz7DFaA+TEJjPUjClD7ePsw+
2lD6PsYvWT57aZw70u7TPTQlyz4jgjg91I5gPVti/j0VZRs+3SE0PYHKdjzwOC4+
yaOkOt65Oj6l9cg9H/5GPTJQgj06M7c9HTnhPpZOPjwlZHY9r28JPm3wgT4RBUs9
NCgZPhPhkz17uZY9Bq/iPiiidDy0CJg+24mbPvcWzT7tGa8+Eh0bP5LTlD5MFC8+
o4FbPr49hT3PXRE8eqKMPvIjwz4mESs9bjm6PquQxz0Q+4Y9tvR2PtqMwT5c4YE9
s2JLPVwQiz28kgw+YYqAPkSRKD/njdI+VwB3PpbXfj4gj5g98n6DPr90pD68Y9E+
+hKrPeHwFz6N9xw+0r4jP6h7Lz/AG5E+u5TSPhb1KT+EhtQ+0PfuPhSaVD6yj4o+
5YO3PtwzWz4CO/M+9pM0PnBMjj4MIjM91zODPX5PUzwWV0I+FUIbPeE9VT1V7D8+
TMWAPrRpbT12D4E+cRm4PiILlj0JWgI+ms3kPYvysT3Oevw9QxAKP/QTjT5GcRY8
mrrnPMZ0bT7sKEE9dNOLPespaz57rcs9ikZPPrkyKz5dOdw9fFlDPslbvDtJecI9
Buf4PBPHvT7rnJk+sj7KO9sGUT7h73Y9ldUUPnzBRj3V/i8+adDJPt+GWj4hwSk+
8JIePpq5gD7HczI+0ye7PU4hLz8l3uc9UefHPpstZz7KIgk/uDQOPoHSCj6GUzU9
Er8bPuYtHD0PnRg/MwPiPoQLST3mM4I+VZLdPpx7eD4uKtU88DLUPJKD1DsF4aE+
JtjlPYeIBz/2bA8+xEqEPaPbMj1nN0Y+ZEE8PNIFFz0La1o+rf0bPljq0D3k6CI8
dj+ZPW8aMz0N5x4+aL4DPvCsDD7FILc+gQTXPfqqxj2zcgY/1G3MPhdIPD6yu309
Ftm1PRh3Nj4hI5c8acohP6FJmD7CV6g+4csuPoQxlz1NZbU+UaOFPYo5Nzwecc48
H7MvPunloD4Czxs/i3KpPvGrgT4ELAE928NTPpsKxjyrAKM7uE+UPUUegT0bn1I+
eSdyPSvrnT1kYnY+F+2QPtxxUD3hNIo811aGPR3ILT3XsTk+ZHhCPa7mNj6CW0Q9
6fNEPiWVFz0i3tA+lZqBPuj+9D5dsxY+5s23PuIrhT7f5x8+8BcRP64jCT8oaN89
Ki3NPTIyLT98VsY8ihxdPTurrzyFkBc+7SbVPRhFCz9NqD0+mtyEPZXwSD5IhDc+
ADQPPVJczTxARNo+CYyFPm2OFz7Gas0+b6LvPT6wiDxXRAI8avH5PV8dnD3OSfM8
XVdZPh+4+j2A3gE/2voKPCbqIzzwRjw+n16oPgX9KD4ciLk++hzdPNpH3D3CQSU9
PjF4O5BIrz5I/xI/dPcRPwAOED9EcDs9AgDVPryZaz4+3q0+1mRKPQ7Iij3u9Y8+
ZcnGPorE7zzKDrQ+MQHrPjlkqD1Jwq4+oHCDPT/DVj2NHwc+PcGlO90yvj1MoYY+
amVHPh5AUD7xYLw+Ro2SPt1XOj6rAaE9TpXKPnIwsD7D41Q+8zncOwO/Ez9T0Pk+
EMiNPj/VSDxiHFw9rpntPQIMBT2QLZc+qKpQPkFx2D7JEr0+5syNPtgHeD5h0LA9
sAaPPqokGT7DRIU+BFIHPUF1cj41ECU+pzgCPt4ctj0YSIM+vWcdPm/7wjxrJA8/
wv++PjEGgT1tVtk7jBukPUurbz7E+s0+Eqw9PJKHpz1oNe89plG4PqAxYj5dCE48
0brFPgVCoj1orOQ9kIzMPoXbED6jmwk9NM4KP6mhQT7aF5c9yLZ5PTjKgj04H4w9
RUnVPKQiej2WcjM+Pm2CPdUGKjpjv3g+BbDCPBnckT5+dZI+etc6PhBVhzwvsak8
rza7PqYR9DxBgZk9UOsTPFQU8T2CLcs8ScO9Pc3MbD1Blig+yvDiPXMlzz2XPss+
rachPREdzD1Ksac9A6qKPNMC4z3poPw9a5R7PAXbaj7UlLE+G2CsPm32ej1lSTw+
tFe6Pjf28z5ZFCo+lCrQPsjUaz4XfNk9/DIEPvZOlz7Tlz0+61FdPv7yED9EUlk+
v7XSO1l5lD62078+qVHYPcJuBj0aDYI+PCXCPlWiID7LI7U9hZZgPQjiIzwz40Y8
adUVPW1CUT4A3As+naTlPoEYgT5tWqY9thO8O1c80T3rUlI+mAckPq31LD3HhdQ9
vvYQP8gEBz9HDZc+D93PPntUJT0GvWo+TaoTPmQAdz5His09JE2XPhyfhz7JLsA9
eVENPx5G6z7sMas930Y/P4NwGz9E37Y+7LUjPiCqhD07Tw8+FSDtPRYngD4v7Zc9
prtpPmH/Dz3F+9I78MXnPHo89T3+/yE/z1CZPppw8D7/URk9Fs3XPTN5nDyOdds+
Q3YIPrtLBj7P2/09tptzPn2XuT7uQFw+b9N8Pv5gAj0SZT09Gqi5PbOVcD65eRA/
hmGTPrt/vj7FBJU9JonDPf6gtT3e37A9ez4WPstV3j1vWrs8NpxBPXjGojseh8U9
8TkMPj5xcz0CFw88vYfJPVm0kD0LfgE9vg6qPvY/vj1SgoI+upGrPjFp4T39RLc9
kpIxPoNZTz0+opI9dXzMPV0AaD0xy54+ExSYPvPZfT5kybA8SkuLPXpv2TxNt088
0TUtPnYOvz6ZR28+iO4nPl0ozT6qIJQ+0mGYPqB0xj0KMu48nSn4PUfveD6gS7U+
vnHaPpHxfzy1Wsg9qh0jP5KDGT6XloE8gCY1PgG8kT5lANE+BvA6PyvGST5gcqQ+
G53iPQvJ4jtlyqQ9nX2FPokv5T7bwng+BShIPpbOtDwIsCk+I/5VPtzhuz39NKg9
2+boPpWCkD5D5wc+PNSGPTO4gD5ra+8+mpE8Pra+Ij66JL4934QQPoVHhj4uCa49
TkQGPv3lFT5ETkk+38QlPiSs3j4ctCM8Xo/BPhrODz63ZwM/1WpjPhsJ7zzyQjc7
ACLAPVMSLDyMszQ+kfIZPoeOrzxeVMo8Rpf0PQoevD4UXW09DLFYPbMpoT5GD0s+
xINePVVPxz3q0K4872EIPvcyGj8Qed4+MfAsPqh+lz0yYCw+gwFEP9QPeT44LL89
MrpSPKUbjj4NAIQ+gHrxPLh6rz4I1B0/IC7wPsaiiz6k3Gc+I2JPO1yQoj6gGas+
diTLPuVA/T0xSIQ73q7VPgAzPD5JMLE85G3lPPXWWD70Uhw+rHgBPTx2bT20NZw8
ZZdpPVI0Yj1ZhO49FfkSPe6Bpz4YwRE+1guwPkTHxD5vwV4+QVh5PooXmz4v2ZI+
4BXcPpZNpz09pD4+JvctPTNlqz00ZAM/s4YhP/pUiz0bPjg+CAYmPsaoPD0FaI8+
krYYPv44tDxRRKY9OrU+PS3/0z77pN49Tz4WPt7VgD0wS0U+50UZPc6lpT3XUww/
ZHEbPhqTNzxgpI087G2iPljLgj5COCA/KKjiPp0KHz9p3lM+fg/HPe7gzD2+W9M+
rDofP5Uxoj56TOY+YEK0PvpwHj7VHqc9srjNPpRvtD3pab48JNMWPmMgHT23CuU7
7HAdPoKuSz6H34U+IusQPuWfwzwUTM88MHSSPr+Ytz7aC6M7UJytPSnqMD/ezFQ+
wp43PtnRjT6yl1o9L+MJP6JcJz2PlC49eiBwPkcdVz6aBCs8fPJ1PnLhhT0gJAE/
12sSPmq4Lz7FhPM9FmbIPsJ1mD32+Ng8rsLePaQE+z5FKik/Z8CnPh31SD3CvZY+
5f5ePU+/5z60xvA9jTkLPDDGQD3+TO49PgYfPcrZAD6x8No+6ktGPv04ezwgb+Y+
UYbFPpDMXD4UAMM915btPSiYez1ZWho/OrIePvrBCz3/GAo+WSv6PutSET+kLy0+
Ue+OPEekNj59Wqc9iEYdPgEAKT5jK2k+IvC5PSEhuD4Bkb89XtmlPllthz221E0+
G2ZLPSAHcT7kEZI5qJ7IPVg7GT0lZNE7342+PWguxT3dq6M+U3mgPWd1Bj93YN8+
qMKdPSlwmD6BL4A9ejCGPE/ewT7Xiwg/qpucPutMwDxUn309luKIOphbBD7k9XM+
SO3IPqEVhT7/zOQ9e5WTPmnv0T5aNw0+dy4sPgcBkj3yOeg9Mt9MPcTTjz1WSUM+
CslrPJ0Nzz3Hiho9mqXTPba+1z2DYg0/kAjXPgr6DD8HIJg+lHkKPqpclj6n05g+
CvLfPq9PxD00xPk9aD4RPls4ez6nJmg+rjhRPl2t2j0qgoE+K8oAPwepoT55LsA+
lU0DPw/mGDroUEU+jLwjPUSJGD7CBqk97/9wPSuYYz7Yg9w8zT6oPsU8sD0B328+
TTvwPmGxez4o9Fs80PVkPv+DojyQIw4+v/0dPdScLD75w7g9oNmnPh5FLT235iw+
0wqhPnvWYz7PIoI+79f7PlEcWT3HDDA+pETdPmqWHz5PiOk9zpS1PJb1Ej5Kanw+
g1sjPk6r4D0gIb49LWnbPiDbSj61w+8+1+SzPsR0iT0ppr4+5QJSPoGnWTzvyzk+
ROWnPeu9Ej7P46Q+kY0hP5Bcsz4ZEp4+riH0Phzq3j5XM6k+5V53PT1GqT6Ft4E+
pD6NPjz3Bj8jXt0+pkSIPjFCyD1VLZg+GcyYPmms2z6zepQ+Kfs9Pijigj6+br08
8OahPnDFFT5ZVy88RpLPPcLgtDzfvPI9f5rZPM6rQj7RkQ8+qXsxPvBHmz748cY+
KiOhPuPMAz3+x9c+DVoqPmAiIj64Tc09oAHOPZosuz6Uj4o+c/AOPnGUdT4UlQ8+
FgGdPZ1H4z3ThC8++hAEPo7JszrMeGA+YB/lPTUNhz3q08M9E2xnPu0jKjwbMvA9
3J55PTWpiT40M2o9B2UlPkKKnjw0/FA942KnPv/l+D6y1MM8EiMvPn4nujt0jdM9
SrA7PS1A5T4JLbc8wBnCPi/3Rj+ByF8+r5aZPjkFhTzoduA9n2e+PT+bjj2xtXo+
IktfPlWecD6Xw6o87fWoPlI24Tv61Tg7x0vbPd/18T19Bdk+eqY+Pw2c0T2tRCA+
7KBPPC23Pj5z6Ns7pa1KPDs1ZDtJSjg+BPCRPu872T3Jzbg+uJi+Pvo+yDxYsX8+
t6DcPjPwET1qG9I+njT/Pu5JDT4lGMc7j34QPYlyCz4duzA9YSAPPbz++j2bEzU+
mDIUPgjlIz7wbQ8+LalBPpcx9j385Bc/toK9PSNdwT0ty34+WacuPxOI2z6l5Uo9
urtNPS0+aD0u7K4+I5PXPpD8cz7QEpk+QakRPoD+WjzfM788sXsdPFtHzj7cqVI+
Sr7oPfTAgD2I1Yc+xtIWPoaV2T67DWI9ooTjPtEBMz+q3qY+NRwyP+33gz7bTMY+
qaekPbSaAD4BBN0+qeOaPhtdRj14K5k+HX8HP8CJUj64XU0979eIPsmqKT9A/5M+
I/lLPgT2YT7ckcQ9cNqYPrNixD4exxY+T6+lPrWmNz5eKLo+egmnPhCYTT1XVZA9
qtgGPaL6sz4LRLQ9CXmgPaxzAz06Acc9ThNiPvsgpj63JO4+6R7SPr1nmT3C4DU8
K7FePCaWqD44HDM8uGudPt7a7j3UnpE+wiOjO2OohT2pBkM+pbTFPtOTxz4I9GY+
8V1KPttqJTvFj889aD+qPa/v0D0Ktu89Kbm5PvQTDD/hW5g+nGKPO4V2oT4x/I89
wiLNO2GYWz6aen4+KvYdPoPbnTkj32I+FxEKPmjzSj5vl9A9ZeNePq2gEzyvd5E9
+WPNPKm/FD6KThU+nXauPY+SXT6frzo+WmMWPk8oDj6ZmAE/8OsPOxuS3D1rK58+
Trm5Pozo2T3w6v49Ddy0PvKd4z2m9BQ7rE2oPt6ukD4FaY096k2KPd3ndT5/quc8
VtO2PnTA3D7sAf0+l0g1P9bS0j5RcAA/NaQsP9frJT7L+wk/DzA1PydZBz/r8jI+
BeuuPLaBhD2KihY/mUy7Ppv1xj7F1Z0+jszGPfdLYT6aq4s9W+f4PCIRwz2+4ns+
ngBFPs0okT1jvEQ+AIWwPvTChDuo2/c+Nrm4Pp8aJT4jiAE/WyUyPtGWzzuAvmY+
LwukPTKFHT3TUwE/0P6qPvyUhT5K6kM+pQjkPhcECz98r6I9z/6GPOckFT481eg8
VZ2FPfUEiz51Bjc98RfTPrVTAT8xX6s+CNe2PHA1MT5Gm3I+PPWtPVEUyzw3BX8+
uzFbPi+9NT/G1iA/NTn9PpH6Iz6PqTM+/pvCPUnECT7GYR89O49dPQieqT5+lxY+
YcbqPUTCmj18QFA+/NYSP+kCzDxxarU+kCABP0tUTz6ycqQ+t1HtPm4zwzlUdzU+
OIjOPa9YEz4WG3I+B6avPfFQLD5zxso8875zO53T3z522dk+WPYmP2le3T5cRzw+
laNiPkrsiz4LNgo//g1YPsLAzT445hU+A+UKPyZwGD+pk5Y+D9B3O6Blvj0mfpQ9
53FjPlEvyD2iJec+STNePVJutz4gXkE/CQozP4l1xj5Ikt4+9Hl2Pn+23z66wc49
O3bXPjS9rzxVCaQ+hM1FPDu0djtlD3c+0LmwPqf4ET5rFmY9x7v4PXOplD58gPc9
dIQgPnoAaD48g04+4C2zPS757z6d66Y+uhf0Pj4MIz5qB0Q+BMCgPjVsoD7HgCA/
EGQyPnt+kD0IoxI+bcTAPkOXiz3vkIM9tcwoP32lmz7oDMg9XB74PJLzxD4fvoU+
9zpcPksKAz4IePo9UUEFPtlM8T2ULLA+8SAuPyKLgD5aVbc8Tf53PJjUGz81uOI8
N32IPECM/z5o0v8+U46EPTSD2z5oGsI+Nq8UPosQqTwSl8E+2maCPttp1T3GJD8+
i4kyPjXV5D1ivqI+LXSLPZlmTj6H+2o9nzNcPmwy5j0VhHI+7c4AP4VC8D6C6mE+
n8cTPDympz5k+is9C/piPTWbjj33ig0+X767PpBQtz0pYQg/Z3bfPCAJBz9iJIc9
Voi7PUX/Yj0Jp/c+Np29PhVLOj0kARA9M1GAPjqijz51Fno+lfkgPUeQfT3jMic9
j5CBPWV8nD6s2zs+BARuPvGtyj3leNE9GBgdP0309z7uldg+Oy0RPlEtJT4mZFU+
305RPuiZOT2WK8c91PCDPv3Gej0PFFA9XFwyPn8nZT6knM48Kt4XPvvlrT6SKhw+
TFkXPRuKij7y5cM7fUbrPbN4sj7dIPw+VBObPn6akz2+OPk+MUJiPkdlXz7EKAs/
dWpkPGZljD30XeU+vs67PjYW9zybVMg9rX2UPd9UcD6Je7U+blooPhsB8T3WRbE+
UIbqPpIPXz7wjJw+lC6fPissZj13HA4+/atMPmoWIz+qTDE/L2mHPhti5T4Ysyw+
CrcbP5yhTz60tpY9fQiyPQSDWz6OJzA+x+hsPrgacD1SRs8+2zANPwSq/j7vFVM+
2qUaPye7ij6Ox4g+duhPPmU3Bz5omoA9pMNLPms4rTxlqyc+RukOPR2Ldz5JtHM9
TmtxPlzqCT/rMgQ+0cMhPvYYtj0AOcM+hiu1PRFGhz7GlcE9agtCPt2J8z7u1Kk8
Pd+fPj6gGj2TN5w++aOcPoJatj55jhI+S1dAPgJptj5qtoE+AsxBPu2YyT6fBz0/
WweTPm5Puj2+DwY+C8DgPoOOsj76ACo+LVflPlMntj6JrOs+HR9JPiIfrz4gUz4+
97i4PclQXT6+Pz4+U9ZhPGu9nz3haZM+e52dPmFRQzstkRc+hiN8O9moOz5m0Ek+
pDwcPpIZrzxW4oc9CS7ZPVTMdz3pPyg+Mjg/PYb2oz1O4WE8QrwIPz+J4T7Y+lY+
aiUMPti/2DnEhxs+hBXyPMnhQj00Spk9eKJLPrGaDD4d3oY9n2dtPsg5+D3n7BA+
c2HXPoG70z7vErw+swIIPyw6Cz87ays/IrQLP20Tkj3wDhM9GYw2PjEalz0v3LI9
0KJEO8EXdz5kyMs+j8WyPWDfij6HPfo+h4SvPV9IiD4BVis+U2GgPmUuSjn2YoM+
CeX4PdPQcD3EJ8U9Kw95PngmxT4Yaw4/twC/Pv2pRT6Jysk+s3oTPXPeyj0jnJc+
3gKqPECR8D1tqMU89XbUPUsM4T06AtI+1fUsPNYsfT7gHbE+vHe/Ps9AET/spow9
P2UYP6W9AD4blTA+436TPllRsj2Tskw98GRiPlbF6Du5O5M+dLk2Plet+Dzl05Y+
aNJrPaLE/TtO5xA/EHa1O+CllD5KH7E9hM/iPSTYLj6gEHA+Ooq6PoQXWj1CA0c+
1T4YPpkUzj3IxMU9kzg2Pt2giD5UGPg9IW1lPQi1pj4hrts+KEgDP3AZuj1Z77U8
b03kPM6uvD1enHU+mrisPiJlIz0YTYI961iQPcydCj9Y2N4+dkTVPaXoGD8r5R8/
+szaPRgRZz6EX4w+3YmDPiVYzD5Nbkg+0ZYFPlGBKz5bxbE9z/rJPrqiuj5+U8k+
kaawPrYkjT6wTRk+3J8CP3Ss1j7RCNs+Y0FCPtUrlD5DL2I9frYKPlzIyj6ADeI+
6FRAPpZIRD2OYoY+KPHGPMHujj7ZsHA+YKgePkopgT2tdLs9w8nEPm6Ukz13F8s9
4TFePMI8hz6U5pk+cv/yPWcCXT4F+Ig+XvmUPf8YDzxJfBA+2DLLPStBEDu+Is48
x1xXPkfYwT616b09OtibPi/soz2QmX4+meX2PfABsD6GQHo+PBauPqlj+D5aP1k9
49INP2fv9j1vItg9LryAPorcnD0LN20+irntPmVvTT7BV8k+cvVuPFOHxT1TY+s9
J8ksPWMu0z0BM1A8wA8ePr5F5z3MyDw+Xr3VPlQAlD6dBb0+IVJmPnqmnD2XhpE9
FcTVPOqK6j1ii4o+Sd6ZPYPPPD43hfY+eVLJPnLzXjnsYX0+4KOlPuEOhz0tmFU+
T1ILP3LWGD0ymlM+WtIWPpNDmj7wnN0+WfEzPncwzz15Agg+DHeZPt5lPD2J/iA+
GZDpPqVmDz5m0+s+d3g0PjcTDj3J/yo9AguVPnGaeD3iqPY9Fqf4PYMunj1aotE+
7+sgPwtGnT0EeQM8PedvPoWmiD4wW2g+1Ob5Pir3CD4GJ8E8ugP+PnDWHT51z549
1yCCPUpDwT7QxRs/1yxGPq2XYD7+wS89mBsiPbtc2z5osyM+gRKMPvSazD0lUYo9
rN/cPjxUMjw//Qg+i8k/Pj2Naz6vHh0/i7mZPmiUwT73v7c7l3XgPbV+lz6G57E9
DiCRPqTQTD6mNkc/6P7XPgnuyz3tPY8+wFEDPq8Qdz3udpM9tb4gPhpHTz398vc9
NPSWPeAAiT77WC0+CaaLPstXOTwnF+g8gbaXOptpDj9/OD4/AJToPj8m9j4xVWM+
Wu0NPiUFvj1k2Pk8Usc2PsphND7rZSw9uhGCPpe1DTsS+N49JOAsPf3qQjyKrw49
AjTaO/x6oT50iEs9ot9qPnItqz0xEH0+eDrUPiU+Yz0Zgww9RmMqPkczBD6YT8g9
SF0zPnRFOj3RQD89HImoO3p+GT2XT5M+Jz1uPjtMLTye6sQ99rBHPDlX+D0zzFc8
dvkWPvmM8zzYdZ4+GttJPruiljvBHZE9F8wlPY3YOj0xxko9h+jEPAfC2z0weq49
+32oPo/PMD00nS89yQANPRy79j6ldm4+9LoRP5F3yD5N6hY/TnJ/PnP/Yj1pCaw9
iGaxPdqVgj5nnBc/rUqQPl1BDD5IOlU+DL/iPRXjDz6Xk/Y9Fw4LPiyZ+D4nuSk+
9jHPPqBPOz4PCZo+NReTPaT/0D3YAqQ+WLQjPCPPTzy9uDc/6HbKPtB6GD+gdWI+
1yLZPQCRLD1OCBE8BahpPVzz4D3169I+Mb7uPuJDRz2agi0846VRPpSzCT9X4y8+
NVQ5PKMjIT5PyK4926dDPTDnaz6H5sk+n8/IPQbeED90ChM/l7KDPtophz1EmvY9
CMDLPVlTxz0ar6I99Cr1PWL22j3Oj689HeMHPs4g2j6VIr89gw+5PaotvD2mC709
bampPhLmkT4kzvE9LIP8PZlqQT7U7gw+mbaRPlDn9jxvK4g+Qi/kPsqFhj0pn189
XR7+PAxMLD0oMYM9EF+GPR+AST4cdsA++rQzPgwjzj6yuNo83WDQPbcs/z2KPTI+
qulfPfBm5z6x4q4+iZKsPItKjz6S9ag+auKwPW8d8j1iu0A98YSQPq+oIz4Gl9w+
fbSnPtbVjD7dLS0/ryuIPqGJOD6dT5A+hsQLPQ/O/j2F9v8+rzCDPj6UCj0afvc8
u7fIPhZynz4+1BE+vQAbPlVJKD8PvZA+SBB6PrzdeT58vAg+5CR6PZB24j34nx09
V8iWPngVeT7p5L4+46vPPXbezDzUu2U+emtePlGVrj0dl709y5DUPfTCyj3QCYY+
uaUFPo1jHD+r6R4+BGYhPRIK9Txib7Q8JCm3PveHED8gyRk/on6jPoCh/j5Hlc89
Ud1OPkmjID5x9oQ93VTgPfkZHz/OxwM8jGpEOx2nTD3UGgw+jAC7PMtACz4idCs+
SGqUPhgGnT3uazE+MsgkPpxFhj4R2aY+fNuyPZmx4j0In4Q9v3YJPjH+Uz5FBqE8
UwJbPXXsIT5aACw+MQ+6PsEKyz4S09o+UfmGPgqojj6goTQ+RevYPZsnnjzatoo7
gCkIP38ztD7gbwc/tHMJPgTUbzyuo6g+0IpqPT0pBD0+77Y9KaGEPflhhz2BGBc/
exTmPuGWBj2T6B4+acyZPZWMPT0fL4s9bWCMPjz26TmtJM09luE5PmRGnT51XpY+
UHJUPqfbCz95q7w+mno1PclwVj674gs/HJofP/6lBj7PnKc7fchiPpw9Lj8Q1Kc+
hTUgPdRHBD7bWTc+bE5LPXCc2D39quE8wJ0xPkciiz6bdts8T8SVPE0rAD9UAV0+
Ne6NPO5wTj5y4oY82BaGPY6KRj6A2G09tYhdPsPmYz1xarw9JledPG6WzT20/u47
S6/bPcokPz6lwLs+Sr19PoNNljxR68Q9T0aUPtop2T52ero+iHINPhbp8j2mppU+
ABzGPV3Oqj02Cbg+pExOPqsrcj50XFE9bo1rPeufMT0EZ948i8LiPMAshT5kuiI7
6bFePvVGtDxs94c9ToyiPNQ1DD4l8VQ+0nS5PVywED70DRw9GndePILBiz1DJwc+
dLb2PlsHBT8ZWRM/NLEUPxpajz2jSl4+cCImPhDQoD5CkDw+bXuhPhZWFT+vvwQ9
fTaBPJn/iz4DgPM6G17fO1wtAj3xARg+MfxUPb8JVj7RH4E+QrmTPkRy5z3t8XY9
jnGbPulHHDzYSkY+km29Pd4F5zy2T0M+WQFmPpaxlT1p5bQ+k4UwPukkEj7pza8+
co3DPH0n8jxuvB0+yrgOPiKSuj6hmx8/TK2fPoQOyj2dr44+E6zbPaKMBj4xdSQ9
q2GeOtluLz5mC7s9iHGPPSIiLj7yQ7A9cZeSPWb4LD6Fk7Q+DdzDPlaXeD2/eS4+
2D21PmaP8T2Grr850VYQPXndDj4gvU0+GcO2PuN6jj36l2o9muzNPlWywzwPblo/
/qBdPrlaMj7DJ8I8qbI3PCUB4D1QDwk8i+O3Paik7T6PoJs9J2qLPggk/DtrO54+
I5YYPnXbkD4em6o+Fr5MPnRemTv4yF8+WfuLPljclz22Tqk+nSKgPcsoJj1RTQM7
m4dNPuZlRz7tNrk825soPiEEwz6upS8+tlB9PldGZz5ivPA8Tp2nPcfICz0f+lY+
3rZ4Pezqdz5jooo+bVInPhTkjzwTq5w+XTRFPMhpizx5Zr47uK8sPjzKsT6Ubyg+
+FEKP8PnXj7235M+gJJAPuTGsT2Pr6U90b5APSNWQD6zhw8+nW2XPepyGz0gpQ0+
wc3hPgKLRj/jaN89ysxzPunynj721hc+O/BYPt0iSz7E0sM+yzO0PncqsD5eGNg+
ESQ4Pq7ALz2wrGE9nZIbP0ZWcz4xIg88y02iPoXB/D6YbKg9IhefPdlSHT0dYgw+
lzBHPXkMaD5dBg4+IYoGP3Emwj7Z3nk+Y5oKPxVwGT6fyQ0+W4OWPuLgAj596IM9
C6ssPj5kzj5L5Ao/2HwUPpwCAT7NKFw9gx4EPgPjKD96Cmo+7CIyPFbiuj3yAA8/
xf+pPjgkGT44BOQ+353bPR0Kpj1v0gk+5oq0PPI1BT+Nt7Y+J48WPKPvaz7aAzw+
L1n5PFGLBz6DJhc9dCAMP+JyXj6a9Mo9w2M1Py3YKD50zu09quofP9fa2D599M49
LRRwPXM+dj7PB8U91NwIPqwpPD2X3fw79S75PAtf9j6dygs/xY+wPGvBPTkTZYo+
HHlYPD66cD3nSAc+Yd4aPtQDBT1m9Sw+32WgPiQ/Rz7XEhs/J6C0PrepGz3Gy0I9
dOZvPtyXATw+Fwo+cdu6PhFe3T7qyUE/il82P+m9/j7wYo08dbNdPmEZFT+7VgI/
3LLsPjOsSD9wAWc9XBcKP/XPtz4n1PM+84RePs68qz52Fy096l2HPlaSKT4k49M+
dWpAPi1crT7Z74g9VnmOPUNCwTznb68+HZoTPn+2xz2+F3M9bWA8PYgSjD7eE7I+
FIMlP6rrGT9UEq4+PBq5PWDTpz1BmnA+IK4DPRbHED5J/r4+UebBPNLEuD5NpSA/
D6P7PU5DsD7I7A8+cEOcPvYxKj7RpiA97t1uPhKhdT3xK14+o6gXPwlumD6KAWY+
Y5cQP6rrwj6VJZI6Bc5XPhyCiz5l6dE+vXhnPiDI8jxjh+Y+GdJUPqgUCj74kbs9
PCgXPcp/fT4+JNg+7ZPVPsOBLD4yCUA+IqKPPfulxj0NPn09l48YPNy2Jz6sbpc8
9zOuPP4KazpwwWM89fmYPSVZuDx8ZLY99lqbPDQe6D0pjJE+mJChPohG7z1gaBI+
HHMtPDgDvT3JGeA9t3HnPqA5iT48074+db/wPilFHj7kQEU967IsPjn55T5K544+
A6xYPvQSMD0qRtY9wIjdPRlroj7oaqM+6AobPnQpVzxSzLQ89uazPcibqj3ZjhA+
HBNRPAD2jT7qtjI+KjipPdEv1j1htJ49dt9mPuT3FD2GuM0+sG8DPeuU5j0co0I9
hcQoP5/TqD2e+og+gsI9PoxGvT1Stsw+fzJAPtMBHj4Z7hY+i5Q6PVMKlD4V4Jg+
cn5aO0H8gTuqVWY9tfrEO7Xe0z2JXkE+fJSvPXqyLD4QbXc+wVfxPeffMD5BLXI9
mbH0PUSNhT0WRYk+Klm1PTuSZj4EEAI+jzqFPIsaET+Dl1c/HQx9PluzED3STpY8
zOHOPtTAQD5nFsc+9jWIPkX1Ij0qK0Y+uoIJPW+Ewj4bSJ88WFGHPbVl/js2RZU+
yZMzPzS9CT4z6ic+SsyOPqw6Cj5IsGY9OsYvPv7lsj6jY509pbqQPn2yZz0mEXI9
lnLnPTyfMz6hUaY+i5N/PZqsBz2+8k09bhyxPiy/zz3gqZM8XxTXPuTPxj7d/xs/
hxMuOXGLRj6USlY+l9oiPZqnOT47KLU+uieZPepksD7AKoo+7wJrPog+yj6BN40+
3sGHPvSIhz5ob8M+6giiPYpzsT1XgE09Use3PqWPhz6A6oo9Fqw/PnvFcDxbAac9
hA46P7hJQD63QAA/9/AJPlkNqT5NmQo/kUVyPd4C/zwSJxA/Mc7mPiVFIT4cXOQ9
WEkbPhauFTvYnpA8YkGgPB0p+z3sUN098R2XPfKoBz5TrJg+nZM2PjcrMT6nans+
U8f/PsjW4D52PKg9EeSePNDCjT0kdBE856KkPWtrPz7cpuA+lGwFPp3v2jx9ta89
2B6gPp/qKj4049U+zS0SP/m7lz7aNgI/wk1PPsUAhjygYtE9uSi9PvvRET6d0wg8
V3X1Pr8yLz5aDg0+g8ztPadLsj26DFc+NmKCPYG/jj1Zchg+FAksPho1pD7+DSA/
ng9WPaxkkD2lgfE+oj4QP2ACLj4n1HY+ZC1xPkRyMT0OKLg7tieHPrG0oT3uI98+
UWEUP2JRQj0Z4og+EvUsPvueXz6Nq509nkJ1PTKbGD7QIns9PeTNPfcnkD6wATs+
qFaQPn8g+z1R0wc9fOCwPPVBdT4fZgo/UIB/OyPOCT7wGEM+9WwnP/Fyqz4/ypc+
DpOlPhc4nj7RKAw+TQxgPnUIjT4PRg8+434zPscYsj44+Bk+N+OXPuMb/z5FbJ09
qFEPPYhsbT7ZMqY894sjPdwVpj3oYho/ii8/PViBZz3Vz+Q8udKLPItoLj3OnSo/
c9k5PhDSsz6DuEk96U9XPpEaGj9lF6E+iylnPTungz3NHX89AxcAP0LsnTsawBs/
hxDLPqT1qD1cuFs+58VUPeMrEz/Beo09GBNiPqkyHz2ZGUM9oZ0WPRKToT7un7Q+
y9vfPnFALD7QrSg99eJKPjZXgD7WAQI+RzKUPcev1z2r/LI+B8KzPXdoPD3EQdk6
6Wk4PVcDUT0CCng+9oEUPzwhuD5d0s49TjXoPOjpRj67VPY9kJFcPv3bjjuaGZM+
oUAxPyMjtj4qSwc+sQwXPsRwhzz+55E+BwUhPL322j0bJHI8GJkCPjKIWD5F8BE9
hWiyPfEmsT6eyW49ykJwPoIVFzy7Q/E8FsqHPZ5Vkz2ovdc9gGo1PrThFT7+7E8+
Ck/qPnV1nz1XDPk9r7XGPY4+ET0v8Q0+NoSWPs+q6Tv6LQk8ysaAPdHGnz1pseo9
9c8xPfl2jDytooE+iTWiPSusqjwgdlk9L0qoPjAZgz4mefU+tUCFPlU6qT668GU+
J68XP3W+bT71JLM9sP8hPrrvsT1L6NU9CYAHPkj6bT4hLaY+pgCePTHe1DtmXaE9
K0UKPp6moj7uX9Q+f0E7PvU+9TwGFUY+vi4iPZjOUj0MO8k7XA9DPIOFTz5V8O0+
dGPsPkKfEj9ENtI+mTKuPUrboD5/6xM7dk4jPkgxtD5KYAo9Zok1PXoccD68JdI+
S540PfgqDT6sgjU9WoyLPqKoXTyDBU486lfJPhNHDz/HhYw+LcLxPnjfCD+myIg+
j2NmPiqpGT8vN6Q+fXSDPqnsbz2wAv87+rQyP15Z2D4bFEo+sfxWPuF7gD37ibU9
PuvKPspPxj4uycI+E4uTPrDx0z465Oc+uA+BPgB7Ij5VQI8+DD8DPe/Giz7A7OU9
Ii26PV3Unj0vnXU9bJiLPTnexjp255E++XglPuvgKD0X1Vo+3nS7PsdSpT2Xq5A8
od53PQC6kz7TLdM+SnFFPlx6oz7kXPM+dHJWPpMVoT70l7M+8zDXPsPUYj2Kw00+
dIsOPRMuTT0fBns+P4+bPnun8j6HZ589blIgPBBXrz6FCQs92N3bPrz/8j0OLRA+
zSTMPV0qCz4qsQQ/FSicPmWJWT5JZpg9rg6cPbc3yz5yu0k+dciUPr/SBj9wo3Q8
iTrrPjDAGD6tMYA+NQvXPfU+TD4q+xM9tJDWPkxQ0T20gU8/7LjxPS3Mdz521Cc9
Z8SqPn6gCj4wWBA/GcPrPkpPpj3FNzc93AKbPFnLtj45+tI9raEbPsNDrT4jmJk+
8N4aPoUf8z1gVh47fT/PPKfBAj9V1Pw+5dLfPtE39zve9ew8nnPcPgqswD7RgfY9
zMVWPtxXBT/U4RY+ol8WPaf6/T79Tbo+YYSHPuHdOz6aQzU/293BPmZy0z4UVxI/
yN0vPyWwNT8Kv+o+0adTPzVXTT/rnlU/p8s7P4sAqD3QQRA93AiaPvvP/j7S+bI+
PZ97PjKZyz2PQZo+dxITPQ/P9D4+FAc/btKNPgpCIT8ZCNQ+etCvPkyy/TzNX3M8
cp5bPpRXEz+obzw/q3kFP9pcjz44mbY9yDovPoNRnj4KMKM+Jhk/PnzzuT7UnUE/
ullkP6NScD8vWHA//XBSP8EzRD9LREo/lRhUP7otaT/DznE/kZJ0P9HVfD+S6Xg/
fCBvP05zcD/aslw/p+x4PzZOeD9So3o/dSR6P8fWez+um30/dcB9PxqIeD9eG2w/
6DlPP1oraT94oXk/QEJ3P2MpfD/BLns/O999P6jzez+TgWs/tXp3P//cEz/1wuY8
peIuPvbHtj5UxGY/MHJyP3KxeT8ORXs/mqhvP8olcj/0RF0/L9wSPoVQmz62azc/
AVZ8P5Fpfz9MlX8/4j1/P5XyfD++k38/z7x/P3Nsfj+lPH8/2pV/P+udfj8u9X4/
bzl/P5Rifz8OS38/1e5+P3dIfz/dh38/goR/PzY8fz/4934/LQh/P+fRfj/rKX8/
BsV+P3r6fj+R1n4/D098P0iZfD8sIX8/Rpl8PwnqfD+YYH0/+3Z+P19afT9h+X4/
Ozp/P9FbfD/9KX4/cEB9P9uJdj8/sHs/b0R+P7HGez83Nns/GFR9P2wMfT8TxX4/
/LR9P0MReT95lHo/xutcP72xzT6Hwz0+Jw2XPZP9az+42Ho/APx6P6OueT+IfHs/
Kfh2P6VoPz/IGWQ/2T0yP5WQHz/Fhx8/WQ9qPvZ4sj1F8kk/JBo8P9uYWT9+rWs/
rTZSP9H9Dz8Y9cY+2XQ7P6jAdz+2LXk/gVJnP9XcZT9SZXQ/QSNzPy1qeT//ZnQ/
SIxuP0svdj9HuXI/zvtzP99Hdj9ujHY/FiloPwTZbT/qb2w/on55P0TecD/eaWM/
QoZrP35XbD+Hv3Q/YFt6P6yHdz8doEk/VitiPiJURD+ZBXY/L5x2P3tyeD/V6HQ/
l8tzP7YyeD/+uHI/vaF1P/2vXj+lmWM/JZNGPyKIWD90b3I/rrt5P06geD/0NHs/
aP13P7Cndj9a/Gc/C99rP4yqYD+xEGQ/rVt3P2kzZT/7PnA/hjptP6jJbz96a2g/
cx97P5dMej+A0Xg/bMVzP2koez9SgW0/RZYwPwDrPT80+CQ+lRFBPwSSZz/vHXU/
zRp0P8WNbT8i7Ww/sdZqP4CacT/1v14/gg9QP1eLVj/gzl4/RR40P+0ETT9uZEQ/
km0mP9uqBT/cpF0/yZNQP/spNT8iHjw/uppfP0MBcj8A+WQ/fRh5P19ndj8ucnA/
DRtfP4uTVD/3nmw/rG1uP1FsbT8blW8/v5dhP0wgWD9QB3U/oplzPxCRbz/76ks/
5VlvP2I0aD9qHmE/rhJ5P7+Bej+LNHU/Q9hkPzjiQD9bMlk/3YlqP8YsXD8q+ms/
XExMP2tQZT/Wh3E/O09wPxIrPj9TpGA/skhxP/SAZD9RN1s/EZwcP/7Qcz+opHE/
SSdYP33MKD9beeo+aM3WPlqSZD8s3mo/wbxVP0brJj8xoVU/1j1qPwG/Rj8r1nM/
NDJ5P63Sdj9/52c/G9FjPyaXdj+fR2Y/UGRjPzXsTj/cbDo/UvByPwTPcD8rHE4/
dy1QP97BXz9+gEA/56ImP2bCVT90MVk/CnpiP6oCXz9//WM/mWRwPxfNQz+QXDs/
+25cP7CyTj9u4RA/4pXkPs9uKT8ULEU/SAwsP0sGVD+0iWU/10VJPzTiGD9opiY/
D8NNP2CvdT+VI3I/dVtnP0jkPz/nUkQ//9YxPwlZYj+u8Gg/OTJLP8ekPD/OE2E/
jixZP7OGVT8ic1s/ehdeP3ZuVz+yh2w/6BJrP0J7ZD8ezms/rjhCPyodCz8xsT0/
n+8/P3PwUz/KT0o/Sao7PwJEMz/ebCM/DxSLPsCLWz/SZHc/DUxLP891lT5BfxA/
TEHzPs5tRj99ktc+Ff0kP+hWTT/QpBc/cYNGP/XLKj9SOkg/8QpcP8ZPZj827Vw/
BcJJPyIxXz+Zp2s/9hgxPxMbPj9CiGc/sxV3P93TZT/Irz8/2n1PP9VNBj8Vkys/
0Xk6PzSyTz9udV8/+IJeP8axRD/DlEY/YDlSP8BESz/w1kM/DSAhP6dVDT+9fSc/
ivRUPwFCBz9DWRU/ajJRP1HOMD+gSvI+AxJPP1OQRD/FLhQ/qW+dPutJDj/PByg/
/54eP2EiDz+EmD0/fjtfP/kHPT8TnjE/FJ4SP85vKz8xyiw/btlSP248Yj/lt00/
WSNSP2Y4Qz+dJPk+TFIhP34vOD+GARo/SIUrP9klWD9zuDo/yjwuP9JVDj8gdzg/
FJJXP/VjPz+U9Tg/x9HkPlHjbT4Tdg0/tlI3P9B/XD+L3To/roRgP1Qsbj+s02s/
mosZP2D2ED82hw4/3HhJP4cSYD8heEc/wtgTP4Z1QT+hqGM/fU1EP8KnIT8ZDks/
UZ57P6XcTT8V00Y/qJJSPx3LDT9VOAw+3cAjP1lUOD8ZdlA/ztRPP9x8ND/rqRI/
lQhIP5NmWj/UH0g/hpbkPtlUGz/97GY/Nz9nPzCPKj85wx4/YaseP0wFPz8hOjc/
VpT4Ptr6Nz+td0A+JEKYPrpVKj9iAv8+IBozPyZL0T4w/jc/v05PPzbmDj/Ip0M/
hqMwP/8cSD+L8zc/lJQ6P3h+VT8iLZU+qJwePpoGrD5H0zo/IxRbPx/uTj+jNy8/
7nY/P7yxFj8MypA+QIvvPt9DCT8/6Bw/JHEwPzDa4T79bSs/RSASPwjVQD/eIx0/
u8QfPzzdCj+Dv+Y++2IkPxAVQT9UgSs/Y/8rPxLFRD8RgAI/id+gPoJg+z6RwRg/
S1nsPGEPBz1sFQk/nagxP3ibSD+aBC4/pbzaPs4IUz9mYA0/xa1yPRqxlT2BcA0/
HcwcP/ubhj4GANc9g5W4PXGdIz8jxFU/VmQEP9qVCT92OEw/fpJGP6Y5Lj+I8Ro/
bKBEPyzOOD/FCiQ/sqijPkxIQD+I97U+LaHrPkeVED3xyhs/kbYoP0dcTD9na5I+
WFK1PRgm/j4i6GI/s3ZnP8QRRT887jo/ipQyP9NnND51raM+HrzrPnwEsj63zSA/
NflUP5DQVD8ZPmI/AmVVPwAtID9o9689u+8nPSwGmT5DrBk+fjwuPi6MMz7RUhs/
+b8qP7efpT5atk0+wV+5PDaNwT6Y6DE/SeW1PnDqBz87rz4/bz8kP326wT5mZ7s+
wOfRPmSa/D7leqs+43oQP0rZBT+dSOQ+YZ8DP6KAqj6ZUF89tuewPnZ6dz2vwzo/
3oUUP0X/aj8BFys/DfAJP3CWEz952xE/6vEJP5TZ+j4Bjf0+kroCP/NvrT4qkgQ+
/xoCP68dRz/sdmY/yb0lPwTZOT+43SA/zUvEPiDIQj8L3RE/4tAbP6RvKz8A6Ss/
7SfbPnhbgD78cdY9wbqPPqoU+j5V+hQ/5Vj+PvJdDT8mS6U+HG5FPyF9SD/zwJs+
dmexPjDyAD4z+hM/3LhIPwjuHz8w/e8+/6kQPjMeDD5SUrY+O1mUPm8ulz6GvYw+
XHqpPhd0FD+usaY+0zUvPu0h6j58HKw+x7Y7P3BLJj8jcyU+ZmHpPdd/ET/32pA+
I8fqPizoNz+W5HE+1JajPt/slj6Wnpo9dVUEPtn4wj0fUa0+oaniPiyesj7C7/M+
cRSXPoJinT6rJ7g9rxmdPjzZtD7u6sE+PliLPpLAnj5yQs0+eRRyPh0j5T7XIfc8
hDaqPJXXGD2DRxM/gWC+PrsE+D5dPaY+MnhzPopnnz79uls+oJnMPtsMiz4WGbA9
pUQTPzlSDj+K9hc/RXQcPw16HT8hWjM/x6QQPz4cqT7OdNc+W0ooP7+lOD/cTyQ/
wmvJPuB3zz6+W/I+nOgyPrepoT7MqVw/R7BsP8s+Dj925YI+siVZPnv61j5LTEo+
wZAgPlq8AD/TCwU/v4jGPmH0CD3n6KQ+TEQOP7tgnz0WqCE+A9kKP2bQNj+zzVU/
Pp6PPizWkz5b9iM/rnvOPXbZHj5AZ5A+fvHiPrInRT37ano+xxYcPgwRSz49Z+0+
m8JEPopmLz4D/RM/PqDGPnPRPD5e9AM/Mfs/P4RWVz/mTCI/lqOVPl3Wnz7EWrQ+
nFYSP63DLD8NlKo9dE/GPmCzDz+9XxA/t5ETP3r0gj7Oz8Q+jhIlP1EjvT4k1dg+
wKUBP0SymT7aDrA+iiC9Pkijwz6F5bo+L4g+Puay8T7ifhI/rGJIP7acIz/m7Kk+
f7ZQPhtfLD5r7S0+KbbaPpl7qT531oU9MPdyPcNDFj6Hjpc+2BK/PHYeBz9BkKQ+
CXdAPla5Qz9h1xo//FAnP9/OPD8j3RE/Jq/JPThrDj8Typk+wXTLPorcUT7kKco9
d3N7PnaknT6kS8c+awvmPoCbrzy6QDU+XoykPryLyj6cNRk+JjlCPkwplj0inZE+
eDgmP5nLkj6oMS8+u1fVPlI/Xj/zfhY/jtABPzX+tz5BYv0+j5UeP9Q7Lz+ONtk+
4SOBPmQ/6T4449Y+UeRPPtJP8z6L4rE+W+nmPTi5uj4/+q48it9zPnROID9geF4/
x076PlZUqz1LEqU9s/rhPoostz3rEQw9GxsUPq9y+T0aLeI+aeXBPcXXWD6wvAo+
NnAHPSerdj5vWsc+2PYmP7GfiT4lJ2E+6zyEPj38uT4Gi18+a3HgPp+BPj4Mm3c+
r6IHP5mVBD8tfzI/qPZAP3GQxD0vyX4+4JlePrMKwT6SFgQ/D2diPo6M5zw0uBE+
KpmLPgVnQD6Wndg+syujPvODsD7eSB0/hnKMPpX1pD1fMbM+PQyYPKvexT4xf/Q+
YqCrPrKLcT6H9o88SgOJPepanz2OT1g8sSGfPkCbHj5jkko7qEpJPhgeBj9aDRE+
9QWYPIwlnD56lKk+nByEPhZrpj48ars+wk0eP4WxqT7X5J0+578lPy011T4ukt8+
hs7KPdsa9T6o2jg/nHw0PvnYST57QoU9KMwVPrphqz2Xay09jeZQPkgkRz7ojkI+
jeuMPc3S6z6sSVg+NPUuP/fI8T5SOBM/46MEPsZ7mD2QE1c+MZ+lPgyLCT9+x+w9
E/qTPvVf4D70t3w+zgpMPt/j2D1tbEo+nkAoP5vGtj6Mw3I+4NnWPmFw/T7a3iU/
4zbqPgVKEz7CkE0+vscBPjn03z73IPk8U5DfPj7qGD9ofQo/P460PrcnXT4LvDU+
DE6tPhrhOz4i3PA9ctf+Pr05JT4ePic+vkL5PqvQVj43MGI+4nrTPpb1CT4C9YU+
0rqWPsM0TT0bQ8E+Irr2Prodxz6ky7o+DgAhPiyoqT2GTpI6EyvoPd/OvD7XwRU/
dBI/P9BWKj/PEjY/dGt8PtPAej6ODxE+HoFaPn09iz64D5w+Zz7UPnrzKz6Wgwo+
OVD6PUdVzT7dwZM96MKCPg5+AD5UhJU8gaqCPXk9wD6QnWM+YMQ/PQ/Daz6sw7E+
0m6EPtRnkD0UuIE+UFAlPyaLEz+Bhg0/AWHDPjLY4j4giN4+/NemPsYlqz2AJ6U+
xP7hPlBQED+etCw/daljPmcVXz6h0iM+SFgoPW4Grz3URMo9hmHnPYqyiD6OSfg+
4GX2Pn000T5jrv0+NSgRPzvKhD7QEC0+qDcbPkSQlD40bAQ/e8MRPs6D6z4pxhc/
VAGqPrDUUj4+OSM+xSuTPixv4j6soy8/I6PmPvU5mD4RjQo+Za7IPreokz4Wd7s+
kxhmPt4uZD6wo7A+95WHPo/YuT0t9h4+o5IqPIdNhT2W4AQ+CvsCPSkekz0P0wM/
jsuvPmJgQT/oaug+UYbZPGsloT29ciA+YDpqPrTtPD0SG14+yQUEPt1Hxz1NJ9c+
OYIyPziYIz/mKqc++Tl5PrIUUD7YW5Q9VnjGPSZd4z1nJAg+DHm0PrFGEj+XyIE9
LiszPo8ZxT0SafA9uzTUPIHaHT2LjCw/FST9Pg+bwD4hegU/v6PMPgYi0D7/kCg+
meKyPYyEqTyivWk9cfa1PUIJuj1LKhY+Ymb1PjxQ4z7uMgQ/h6HJPcOhbT38tx0+
lYCyPbWJiT0su7I+Cqg9PpC+Lz7CxyE/0dcAP8w4iz6luEQ+goW7PmKAvT5o7gE/
H/qxPKl+VD6OxiA9mfpDPuIEvz3G3zU+tOvVPd0ywz57eks/MEKzPhzXlT3I2Yc+
pVsXP/2ZRD9mT30+2e0QP/YMej4WMBI/Ja0KP6b1ej57RxI/ILb7PmsbEz486Qs/
z34XPuD1ij2JC9I+jqENP8wVTDu7aqs8p9YKPfCHEz41juM+ghLDPtJpEz3JnMc9
Rt0LPwgVxz5m4PE9c3PmPln4TT99EaA+4FuCPgNLmz6PQ7M+rkedPfYrqTmegg8+
r2S2PT8HiDsDkzw/iIQqP+4syT6u2iQ+rlagPgQpvD70X94+45WQPsog4T5uHZs+
7F4ePipwED9TGN4+Ua0LP70MAj5v7xU/ABA3PEvcgT6SycM9WbSSPHNYDD8DP4E+
jG4vPoIBmj6ue3g91yGQPvfUTj7JEMI+tkiVPXivbj2m3c49NhTNPVOqjT57ktA+
PxbTPnccBz/d4r8+xy50PtNdIz6jcx8+MCxhPTHImD4DL+c8FkG1Pn+H9D19mr89
rMFuPhFZ5TzwJTw9z6VgPqoxez6AG1A+O6+DPO4zCz8SEx4/eJArPsx8lD4pP6U+
VHR3PqWWuT0AXqY+QeDJPhjd4D0KAM0+soaXPqDRyT4vaZ09rVSoPUkU2T4KQAA/
SU4cPckBCT+UyTs/MpH4PXjKkT4wnRg/yGIKPspdsj2j9y89LEYdPxzjGT8vKlc/
C/BKP6PYND85keQ+3FHuPQJ0dD5hqgs/U1RmP8cqZT/ODVk/uUB2P7ysYD/y4G0/
kL5vP97vbD/UiVI/MnFrP8NNbj9lZV4/r7ZtP37/Xz9A22M/YthdP1+NRj+fjF0/
UypiP3wlWD++PyU/FTPhPjz8lD50CPE+4fTrPubeNT+V41o/rpptP8MyYD+H9Xc/
TDNqP0s1Lj+OyDY/T5dTP73XaD9uZmA/RWlyPxwafD+7OnI/k7g0P63wSj/hcx0/
oqN3P/rEcD9fank/Jhx6PyX5ez9Wjng/u6B3P2WHPz9+V/g+Mn5cP3WaeT+EBX4/
uVp/P4t/fz+3j30/Sf59P/j/ez+CKWw/9etjP24yAT/t9pU8JOQpPlIxtz54cWo/
1Ep1P+dTfT+dvn4/UvZ9P5hwez/xt3w/ydhnPweQFj/FaIY+84BqP4mVfT8fNn4/
1yZ8P83vdD9rW30/vG9+P7ibfD8ZgH8/PyB/P5Jnfj88rX4/PaB/P7iCfz+S2X8/
D3V/PxPkfz9TxX8/PuB/P3C8fz8X0n8/KXl/P26vfz+83H8/DPF/PyWdfz9U6n8/
uKd/P4TSfz97LH8/mRV+Py8Hdz/d13w/ozZ9PyCDfj/uan8/9Vh/P+3Qfz/70X8/
frh/P6Oqfj/Qan4/tkh/P7N5fz+Xgn4/X7t+P2Qpfz96s34/X919P5TGdD+lPGo/
OyphPyX6Iz84jyo/j/AIP9PbSD+7EHs/at18P0WWez9/qn0/JGB9PzAgeT/+jXY/
mY9uP/htdz8Ganw/Oo5zP96WZT+0UUc/uupfP3HbYz99az0/tOVeP9xwFjx/2Hs9
lAACPlkN0j5DhDw/FEdKP92kGz86sWU/UoFcP9xAXD9PRyE/cMsRP4qdNT8HRTc/
mFRHP6e7Xz8T22E/Na1wPyg5eT81TlU/CrxyP8JZdD/+8Wk/CgR6P7VIdj8wIno/
ZRl/PxAUfz/3qH0/zrB8PwszfD8PAns/j3t/P4HFfz92/34//+R+P0yxfz/MmX8/
fH5/P/K2fT8dzX4/A7J9P70ofz9MrX8/NbV/PzyZfz+4eH8/Wv9+P3NKfz/tJX4/
Epl+P2u5fj9A134/I+9+P+7xfT/GfH8/E4p+PxSYfj9lEH8/t+F/Pwg9fz+ivn4/
H3J/P6+Vfz8V438/fl9/PzT2eD/xAmE/YwxzP1aXez9pq34/8fZ+P2Ntfj/tvH4/
kHV/P6OVfz/Lr34/rfN8P4dIeT+8tX0/xIx+P9ORfj8bMn4/h6d7PylkfT9xeX4/
B/d9P/pWeT8fqnY/V5V9PxECfj8WOn8/6JR/Pyocfz88A38/M81+P6vMfj9qGn8/
YVN/P0lAfz/1W34/hoh+P+2Ffj+Qv38/Sr1/P6hHfz9sS3k/Gk1/PyaXfz96NX8/
/J5/P4+8fz9KuH8/nY1/Pwc6fz9e53w/lNF+P+ETfj8GwH4/crd9P8d2fj/NMX8/
cu5+PyD3ez9AdX4/l5F/P4qGfz8n7H4/jsl7P5Sjfz9Xt38/XvZ+P/Emfj+6g3o/
WJZ4P+BJfz+IRH8/79l+P+2Dfj+ZmX4/ecZ+PxIUfj9kVH8/NTN/P5Usfz9wNX4/
Pc99P7H/fj/l9H4/Xml9P7fyfT88TX4/TYF/P6vZfj8muns/pYp+P+cdfz8gFX8/
hp9+P+HBfD/qY30/j3p+P7BOfj9UTH8/27p/P9SOfT8PlHw/boF+P3FPfz8IrH4/
kb98PyZwfD/qlH4/fz59P475fj+iZn4/VQh9P22ccz9AhFs/IqQPP0Zjnz737QM/
FeJ6Pxc6ej8dAH4/zBx+PyMafz8Axn0/59F9P7y/fj9Rm38/w2V/P3Svfz+XyH4/
eAB+P/Mqfz/OU38/tYB+PygMfz9gRX8/pah9P6d/fT/vaX4/Ort+P60wfj9wNH8/
qX5+P2Grej+8R3s/CwZ7P6BBfj8lj38/u1V9P9wWeT/QiXs/Mal5PyY2eT8l7nU/
l0x7P0Qsfz8u03w/kuZ8P2stfD9F8Xw/wzZ9Pwkffz+8fn8/tGh/P0zsfj9Km34/
WJ16P+qvfT+VsH8/k69/PyNIfz/6QXs/5GZ8Py6fdT+kpno/iH59P6R/ez/SwXk/
hEt8Pz7Gfj+JCn4/ogd+P1q+fD+UhXw/V9Z7P5tyfT84630/zZJ+PxeCfj+n130/
vs9+P1mMfj8pin0/JKl/PzOafT+G7Xw/LSh8P7hLfD9+mX4/Q6h9P7FIfT/kTn0/
lZ9+P0gWfT8tKn0/ML57P5Hafj8jUX4/4zh9P0jXfj/XPn8/e1F+P3U/fD+H5nE/
sjV9P4w2fj9hbXg/5Ch7P4VVfT/+B34/DAt+P6yXfT/aDH4/dBp+P88ofD/aVXs/
IPB8Pz+jej93XX0/ZK1+PzDVfj/xu3s/ykt+P4Ubfz+TKH4/pml4P8R4ej+9l30/
l8Z9P7ARfj9fhn4/Uyp+P9Rgfj944X0/6Op5P5hqfD8If34/C3Z/P7+mfT8VoX4/
xrx+P7A1fj+BYn0/BHx9PwaAfT/TR3w/FYh9PyfTfj/Czn0/x81+P5rcfT8pQH4/
Zdx8P1lfeT8K5no/yHp+P5Cvfj9oCn4/HZF9PzG2ez/TZ3s/0KV7P0EIfT9um3Q/
5Jt1P4HPfT+biX0/d45+PzZVej+OxHw/fLJ9P1t4fT9t/30/ToV7P9ZZfD/S8Hw/
Fn19P7FSfz9qHXQ/pG54P+X0eD84wHo/H8l6P1CTfj/UH30/gQx/PyfmfT/MmXo/
Xsh5P8OKfj/pAn8/8al9P/oLeT/81Hw/2dR6P3Icfj8/S3g/e05xPw3aeD9Ebno/
rER+P0hsfj9FLH4/MIZ+P0MYej9yvHY/HBF6P3D1eD9lAHk/RJd7P2NKfz8WlX4/
OPB8P1dXfT9yv3w/K8t7PzZdfT8FYH0/jFR9P0+Vej96XX0/Zgd+P/DjfD9b/no/
uod9P4yyfT+YdX0/ecp7P7aTeT8van4/+YB/P0TIfj+GcHw/ZSd+P1kwfz8JqXs/
3tR8P3qJfj98wXA/9MxtP1qwbz8t2XY/QXh6Pyoofz9cvnQ/TWBpP0PjfD/qEX8/
Yx5/P/XTfD+Oz30/Pm9+P9XAeT9MjXU/0JV6P2l+fD/E+30/9g99P6A/fj9FdX4/
101+P6YoeD+l1Xk/3+ZaP3Hdcj8c6Hk/ETl2P0gudT+t3nI/YiZ8PzaHeT8q6XM/
d4F2P2ypdD90X3o/qWR4P9rLeT8AIXk/Y3JxP9ndcz+xs3I/cXRyP1mBdT+HAnA/
umV0P4PneT979Hw/A+x6P1nucz/YWXw/kb13P6rAaD/5HX0/HPV+PzyWfz9TlH0/
1qV7P7kkez/8k3g/eBt9P7qSez+4A3s/vAx6P6WSej+/xXg/UJp4P18uez+eM34/
pspmP0OkZz8UxXc/bTpsP1rubT/ybnQ/uHV7PyYUez/AaXo/yEl6PzneeD9Gc2c/
4ulwPxlUdD+9XXo/tTR8PzdafD+URXo/3UB8P8u/ez+Z2WQ/tSt0Pypbez8Yv30/
UQF7P187cT8zS3g/4Ul5PzxsbT+aA3M/fy1yP2Ysej9p2XI/1aZXP0w+Mz8oFW8/
WrVyPyZddD+vDH0/6xx+P/nteT+5XHc/YWp3P7F8ez8cQXQ/IZt5P4TvfD/X43A/
r/J8P2RgdT8+fl8/yv51P+rgeT/uTno/lAV6P+sbcz8NQXM/EfFzPy1CeT8L6no/
qgVxP+NfeD8YH3s/z419P7FXfD+PLHo/F152P5sJez/+6Hc/+bF0PyIwcT9HAHc/
cpp0P6uwej8DC3Y/ZTp7P+7Kej9wCm8/x3J3P7/BeD8DiGY/qUB3P6WOez9Njng/
sy15Pxqeej9dMno/i/Z1P+lOcj8tvnU/0I58P1H/fT9vp3w/+Wp1P7EleT+gWnc/
kIhtP/oSZT9geXg/mkt+P3R/ej921XU/a157P49LfD+naG0/q09oPw+YdD8ZpXk/
aJ96P4Tnaj8qvnQ/2JR4P5u5cz8OxnA/8GN4P5iOez/YQX4/uih3P3RLdT/n6Xc/
yKhxPzeGdj/6cXw/9d94P2OWdz+/i3g/byp4P2L1eD+ugnM/HRxsPwjwYz+SWXk/
jvN4Pzziez9DGnk/pJF8P+ydfj/aP3o/cyltP7tqbT8GEXk/bc94PwBveD/Z03E/
gwZxP/OVej/pono/NGx7P0qmeD9RMHg/P4J8PwHvcj+4X3A/dzt4PweAez87G3s/
tjx1PwlgbD/FpXc/N/5zPxQwfD9miXg/tvx7P6/Sdj94uHA/0ul2P6l6eD/rEHQ/
qFd3P9+Xdj966Gk/pxFvP1FtaD/ZimM/gC0iP1nTbz8FTHg/f9R4P1t9fD//qHY/
gUV0P4DTfT+tRng/n5BwP05EeT+SQGM/cgR0P6hQbz9uFXE/dNB8Px/reT/f6G8/
PdVmP76ucj9penY/1z1rP0puZj/ucGU/gVB0P7MVdz+t3XY/loF8P7Rhez97XXw/
7Xh2P7nucz8wZHc/r+N4P0Qudj9xJ3o/tJNrPy8hbj/ohHc/W1F3P+gqdj8SPHE/
nnB1P0vDcj8A/XE/q5J2Pzx9XT8/il0/mRFzPzucez9rRHw/PSFtPwCQYj9wJWE/
6vZxP/xFeT8GqHM/CP1mP75Xdj/mK3I/pe53PyZ2dz+6D3I/hzhyP/40dD/icGQ/
Wzt4P+SQeT+s23Y//XRuP3b4XD/jIWo/6RFrP7plQj9HUW0/y91gP628RT80yHQ/
/2twP78bcj9/N3k//8x2P9R2ej9yB3g//DRvP2prcD/VznI/591wP17+dT/ELXo/
Oc98Pya8cj8a6HI/SUVyP819cT+0XXU//ChyP118eD8xSnY/C3ZrP/cQWz+aKFE/
vOlwP0SVaz/wbGk/qDB1PxF0fD818Xg/QkV2Pz9hdz/4dnU/P29zP5rLUT+HX00/
/0RqPwtZbD+3d3U/4Ad4P4+qcD/Sp2M/1VB1P5yrYj+9aHk/Nw52P8+feD/ejno/
WJp5PzeNcD+3zmQ/pAtyP2fobj+oNGU/D5V4PxXSej8GMGA/K5RyP3DAej8Bdm0/
/2x0P6SLaT9DVHc/UtpxP3t7ZD+xhGw/bvVxP2tOaT/dZWM/0GtTP1uebz+NlHI/
oo1wPzgFaD+0iF4/1VBnP+J1dD+Fzng/hbt5Pz9tcj82aHM/mI54PyONbT+cA28/
L5JpP3SBaD/Ar20/vO5vP0MObT+bBWA/1E9nP/Tuej+jSnQ/EOFzP15ldz844GM/
LEVuP8LQeT9YSWs/WJlsP1p9cj+KgXE/PNRxP+NtcT+PNXo/pvF7Px1Ybz+kOG8/
3uF2P8godT9SnXQ/ML10Pxi1cz8QO3g/4gp6P0KSbj95U2o/vVRdP1Dmdj8KvXQ/
IBVfP5nbaT/ueEg/AzZsP5DudD8Uxm0/DnY7P8/NUj9PCFU/tX1YPzUCXD+sVGw/
8ZFnPy5FaT8HGl8/vkdSP3czez/DsW8/wK5qPxm/cD+Qr2c/x2BwP0NvZj/IeVQ/
JXZgP/FMdD+MSHE/0IVqP1oFcz/zY3Q/9SV9P9vEZT/MTWA/6kYvPwu0UD/sIGM/
64tAPzMsaT9qE2M/5+dsP6dzeT9JLHc/C7RxP3jsez8exG4/gMhqP2yJaz8SfVw/
GmtqP78TcT/nwno/h6J0P93BaT++amY/BS9iP31vcT/veW0/MMJlP2mJWj8kAFM/
ZXlfP4K4bz90N3Y/3vtUP5BcVD+nLWA/No92P2pDbj+fmHc/UshvP4bqaD/h3l4/
zWQxP/m4MT80oko/n7xMP9VpYz9QMWQ/8iFJP3hvXD896nY/czhwP2uodT/RcXE/
SsRKP+wUTT8PImU/nbtvP5abQD9gf1M/fDRsP7RDbj9gEnU/fNx5P4fAUD/G7FI/
IXRRP8DrVj9FlHE/f1VwP4yJVD80S2s/nzdsPyw1dj/HBWs/ehxXPzQ3Zz8MtmU/
rEptPwEicT+AQ2k/5NNqP9QEVT8d+lE/xc9nP9jqbD8eemc/Gz5sP6kWNT/LkFU/
3B9MP45IXT984mg/fgtJP0+9Wj8bjHA/XllhP/wITj/bXmE/b2RdP0KaZD+A2HA/
JpZ4P+W0Zj/8+zI/IWpjP2Bpbz+7K1Y/D2JfPz5LaD/qA3A//NVoP7c4aj/YfGo/
1yl1P1FfeD+Jz10/1KhSP/RFbj9bhHQ/x99cPxEVbT96kGU/VpB0Px/Uej+5/14/
xFZ0P9SpWT9iAnA/gM5uPyyYWD+jbHA/iiJQP5u7bD9XvXs/urFZP+wBYj9EVHc/
bWtlP1tLVz+c4WI/mGtbPyWVVj9M8kw/JhJlPyCScD8Tb2Q/IytjPwoPWz96K2E/
nHtxP4HGbD9yy1M/UNRrP5fEYD+vskg/Dq1gPwqtTj8lM1o/zNNoPzbtbj9BumY/
IG9PP5n0aD/1QGk/lTlkPxg/Vj/Ey0Q/KgEgP3nhWT+QMWc/bp5mP/qqfD8hmXU/
G2d0P6PBXT/cOwM/hI9QPwC1Xj9ldHQ/ZzRzP14sXz8hDU0/WFBrPwfGcD+3mVk/
fGpRPwipTz9QIlg/BNtfP7JQYj/naGM/X+xYP2KNKT/9vHI/nQtpP3ELcT/rs24/
B09qP0ykUj/h8k0/sGReP/a+RT8Nhkk/RkNIP+2DCD9khzY/roFBP1SPPz/M0Vg/
RA1qP8ErNT/yBGQ//IhoPyLibD/Ev3c/kYgaPygrPD+70Cc/rXI4PyuPSz8J1ls/
Bx5mP9lnbz+FaCc/t0KPPls2vj6xLwQ+qiiKPqmjAj9MVSY+YbXxPpcMBD+ujps9
eZV0PHrOrT0idFo+YtKrPESTSD3PKn8+rwQdPWq4AT62t68+osnePuLrEz/ZPyw/
8shiPpF68T1eiAk9102uPWaKIT2w/4c+UTk9PpyQHj4AUSE8c0cYP6jpID+qJBc/
X0IzP9R7Qz/qezk/LoUyP3MFcD8LIk4/oeBfP+yaeD+cVXg/Mm15P/sXeT+tX3s/
cHBzP8DOdD8poHs/IU5xPxhceD+53Xw/YQl/P7U+fj9aZX0/G1J8Pyr+dz+WLno/
1XF6P70jfz+BSn4/cnN/P2a5fz8x5X4/c/BzP7yMYz+oKjQ/Kkh6P5ibez+tfn8/
XUd/P2defz8r8n4/HWx/P6zRfj+O2H4/Q+R+P/l4fz9bEX8/NoN/PxScfz/+b38/
JpJ/P3C3fj/apHo/+812P+z8fT1y1388pFyePrHATz+sO34/A4h/PzG3fz98sn8/
CLR+Pzz1fj8e7H4/fod2P3iFOD9bqr0+EAJ4P0pcfz9B038/irN/PwB9fz9I1X8/
ErV/P9Klfz/W2H8/v7N/PzyXfz924n8/Hu9/P+3ffz8C4X8/iNp/P/X2fz938n8/
7/N/P2zqfz9L7H8/0uJ/Pw/mfz+M4H8/Ge1/PzzVfz9F938/X+x/P6PTfz+K6H8/
v9Z/PyXUfz8y438/I7J/P4q5fz+Y0n8/NNl/PxHPfz9bnH8/8d9/P7Ibfz/pbn8/
1qV/PypGfz86EX4/KyV/P5dBfz8Btn4/NBJ+P6Gxez9G5XU/ImNqPxs6Cz/x5wI/
4DtIPhyTxD5IZGs/7fZxP5CXdz+CcH4/xu1+P4VCfj98NH8/vaF8PzYhfz/0RH8/
6Ux/P65Cfz9rvH0/yol/P5O7fj+T+34/RzZ/P2P7fT/0FnU/xw99P91YfT82j38/
0Dh/PyK8fT+gjn0/+HR8P0Lsez8qJXg/h4JxP5IxXj94Z7g+Qrr7Pk81aD+mink/
It1wP2AHeT/Z1XU/1e5+PylFfj/0234/RPR1P40gdz+OBHo/e3VzP/KJcj+8nRs/
yj0pPNlK8T6hHEQ/Vfh2P8jdfT8DW30/7B5+P3GFfz9u834/zAl/PzDZfj+Hu38/
kx9/P17Hfz/L8X8/P6J/P7Xwfz+Y0H8/msp/P8bvfz9d3n8/IOt/P8vqfz+z8n8/
GvZ/P97bfz8l9H8/pfB/P17xfz+1yn8/iPN/P3LZfz8/3X8/XPh/P6j2fz/W8n8/
C8V/P7Rffz8acX4/lXh/P9LMfz/8938/SPZ/P172fz8W/X8/Cvh/P7Dufz98/H8/
get/P2jmfz/N8X8/p9N/P5v6fz8q7H8/Peh/Pzn3fz+P738/ord/P16TfT99UX8/
R9Z/P4Hvfz9x8X8/6fN/Pz34fz/28n8/D+9/P5Pxfz8F938/Veh/P0nyfz+35H8/
dPR/P0/6fz/J8X8/Q+R/Pxvzfz9dcX8/nOB/P+3Xfz9y7X8/rt1/P0bzfz+z9H8/
eup/P13Sfz83oH8/MfJ/P1Xpfz/7x38/yM9/P7rmfz8b038/caN/P2d6fz936n8/
kOd/P5DQfz+4vX8/iWJ/PwB3fz81Wn4/53t9PzRLaz+Oyz0/ztQ5P8bxez/wTn8/
YtJ/P8Rvfz/dk38/0pt/P6zWfz9p938/Hu1/PxzDfz8J1H8/ftt/P+LZfz9uxn8/
VNZ/P4HBfz9+k38/N7V/P1lIfz/8MX8/D9B/P5nVfz+N6X8/Tt9/P1XTfz8D3n8/
kfZ/PyDMfz8euX8/OPV/Pw/Qfz9OxX8/bd1/PxLMfz9Px38/SIx/PxqFfz9Gvn8/
jSN/Pzp4fz9y9n4/4GJ/P26qfz/c4H8/oyN/P2aKfz+SSH0/aQZzP8Uvdz8y4X0/
eEd/PzyCfz+frn8/F95/Px3xfz/T438/8s5/P5S1fz8yen8/4Yd/PyDMfz8x7X8/
Gsp/P/+Xfz9LnH8/GM5/P0Hgfz9a7n8/sNN/P3Ldfz806X8/SMB/P5jofj9rpn8/
qMh/P5fcfz/a7H8/YtB/P/Owfz9ltX8/rpZ/PwpDfz99YX8/NeB/P+/qfz89sH8/
+4V/P9/Rfz8huX8/O1F/P3XFfz9x0H8/b9N/P7yvfz/NIn8//UB+P0mcfj9itH8/
de1/P4Klfz94In8/Srx/P1U9fz8Uz30/71l/P3mBfz+MoX8/wrl/P1S+fz/JnH8/
RI9/P4Trfz/FwH8/VEN/P8nCfj/cOX8/LuJ/P+LIfz85cX8/udB/P9nxfz+T2X8/
HdJ/P5fVfz/I5H8/hEB/P3tSfz8PyH8/w6d/P9RDfz8RYH8/Ctd/P4uefz/KWH8/
AJd/PxHWfz9Y5n8/arV/P8Osfz+O1H8/H/F/P2Tkfz/Vhn8/M9V/P523fz/tpn8/
INB/P0eufz+rk38/psh/P6yafz8/jn8/jp9/P5+Efz9akH8/G7B/P31ffz/Y2n8/
s8h/PzCqfz/5ln8/As9/P43jfz8fvn8/fiR/P8Jefz9fp38/5MJ/P2fTfz/QzH8/
IW1/P1Nefz95eX8/5EN/Pxrcfz/T5H8/iuJ/P4yhfz8bhX8/wMR/P9Pofz+uqX8/
B4B/P/l8fz8oqH8/r6p/P8a1fz+7s38/T55/P2ewfz+Ur38/vEp/P/Z+fz/Een8/
53h/P/Stfz+0fn8/P61/Pxqofz+0ln8/qpx/P+WUfz+VyX8/Nod/P4GUfz8y2X8/
C+9/P2TXfz94s38/T9J/PzWrfz/gr38/YMF/P/rafz/Tb38/uJl/P5HNfz8eaX8/
Akd/PyRHfz9HhX8/rX9/P3q9fz9V238/heF/P9vcfz+cpH8/Ycd/P4C+fz/Hxn8/
Pap/P+wdfz81fX8/CKB/Pz/yfz+qqX8/4i1/P4CRfz+KoH8/JeN/P1q2fz9niX8/
etx/P52Dfz+bwX4/V0V/P0gufz/Cx34/yuR+P38Lfz/uln8/OMN/PyOufz9Ko38/
n/1+Pwt0fz+XQ38/J6V+P8SWfj+sr38/LzN/Pzt+fz9Tkn8/mpF/P4ZXfz+UPn8/
sMF/Pyyafz/2un8/4+l/P/usfz+es38/921/P1oufz+qen8/KrR/P12kfz+Xan0/
2mx9P1QSfj9V6X4/AI1/P+qdfz921H4/Vgt/Py6Nfz9Lvn8/xaZ/P+Zafz/3w38/
ib1/PxyVfj+kW38/CW1/P/m6fz9MyX8/X69/P5uHfz9KeH8/MEF/P8bWfj/m/n0/
4Xl7PzWAfz8/+H4/EaZ+P3TPfT+kYX4/tGV+P9uHfz/9tn8/PNN/P7vEfz9uP38/
iVB/P7iffz8WWn8/vNF+P1SUfz8QmX8/8+5+P+ayfz9oP38/uVR/P6bgfz8F4X8/
jmp/P8zsfT/fmX8/K5F/P6w9fz9bun8/v8N/P6uxfz/InX8/DJ5/Pyaafj9ElXs/
Het+P0F/fz+oeH8/tFd/PxF4fz9Ox34/iMh/Pwo8fz9QGX8/eLd7P5atfT8xzn4/
1Hh9P+s9fD8cAn8/G75/PymTfz81a38/go1/P4avfz/aGnw/W898Pydyfz+Wzn8/
tlB/P7Dzfj+DHH8/Q+V9P+41fj9uJX8/A05/P7j3fj/H6n4/DoB/P9dBfz80b38/
3vZ+P3cqfj/nYn8/7b9+P+KLfz9ti38/Eol+P7DCez8SOn8/u0R/P7TSez8Vzno/
yGR/P9Ldfz9BtH8/a2l+P1W5fj+i334/aHN/Pznmfj+wtns/teF9P7nqfj9y734/
uJ1+P02lfj9tH38/GWZ/PxDOfj89sH4/MQp9Px93fz+7J38/tlR+Px5ofz8vPX8/
izZ/P5ukfz+GxX8/7Gp/P85xfz/can8/ixp/PxBZfD+ZrXs/koZ9P9/Nfz//2n4/
bnl/PxB3fz8bvX4/iEt+P+tpfz8kLn4/o/V9PwASfz/QEX8/uFh+Pz0Cfz/ziX4/
wAR/P1rbfj93QX8/8DN/PwJKfj/gmn4/cYh+PwZLfT9bIH0/+Id8P+BzfD+kkn8/
puJ/P0Xjfz91k38/HRB/P8Oufz+yon4/grx9PyH4fj/MjX8/gpt+P4dWez+gM38/
0Fl/P40Dfz9qp34/W3F/Pzqwfz9B+H4/9Cl/PzZUfz8ge38/lsx+P1cEfz9jj38/
q/5+PyHYfT9PfX4/T69+P9PWfj8pJ38/+ZJ+P/PkfT92v34/pe98P23qfT8YlH4/
P71+PwiKfz+cQX8/53V/PxzWfj+aTH8//+t9P1K+ez/Ho30/3xV/P+Mbfz/U4H4/
puV+P6qQfj/2p34/VkF/P+A/fT/Z9X0/h+F9P/iifj9SNX8/fx5/P0A2fj9bgn0/
p3B7P18TfT+UQX8/uzt/P1FjfT8g/X4/Uk5/P/16fj9Uyn4/5wV/P6GwfD8Np3s/
kS58P8sxej+Qgn0/MUd2PywDfD9uZ34/XnZ/PzE8fz9eBH8/Hu9+P8uDfj9aNn4/
bnF9Py2Jfj8LB3w/hJl+PyBDfz/2k3s/z4x7P5Uofj9l7n4/jdF+PwYOfj8Jn34/
sNl+P/LAfj9bqH0/vNd9PyrHfD8BqXw/8PN8P3dKfD8fqX4/O0F/P/kjfj/d7n0/
sEt8P51+fT+REH8/qmp9PyayfD88aH4/3LV+P6vqfj8aW38/s65+P9d4fj+lE38/
qwB/P8T8fj+oPH8/JgF9PzbyfT/omH4/Tst8P7V9fD8zWXc/M8p6P1MQfj9kJn4/
Q0V/PxGTfj9HaHw/q0d9PxOUfj+8630/xYR8P3t7fj/CG34/ZCx/PxL0fT/1YX4/
nph8P1a6ez/2Un4/k1t7P8Tmej800n4/7Wt9P3w0fj+S8H0/mHp9P4ywfj8xW38/
qmx/PyOAfz/EQ38/gnV/P+Ipfj/QIX4/VvB8P8OKfD9/gn4/3tR6P/oIej8LzHo/
KD19P0mmfz/gQX8/7J99P+hjfT97BH8/icV9P5fEeT++/3g/rN9+P8Cbfj8dQ34/
hJh+P0I7fz8Iy34/40B/P8K9fT+zZH4/qCV/P7mGfD/lU30/Vt96P4aIfT8kqX8/
5NF/P+Bwfj/wCHo/Dyl3P6YffD8DF3w/wmF7P+25fD8F230/p15+P6XrfT9Bonw/
E2F8PwaKfT8cbng/BzF/P2BJfz8iFXw/da59PwFDfj98lXo/Q/V9P8uVfj9XbX8/
Mup9P1uSfT/kYn4/QFp/P/6mfT/ygnw/7Z59PzUZfT+6FX0/VMN9P/uGfj9WCH0/
ny59P5rzfT/USX0/Tnp+PzcAfz+1ano/FY94P2PwfT+gMn4/09B9P4hweD/W+X0/
qjZ8P44WdT/Dgnk/0iZ3P8PufT8J0n0/yHN9P3PqfT8PlX4/NRJ/P0Xtfj+cIn0/
PhR7P5hYdz8393w/kmp7P/VMez9sTX0/Utx9PzkwfD+WQX4/jwx9P32mej/KK3o/
zcB8P4LDfT9PIH8/xTN/P+wAfj+6M3s/Pat7P7+wfT8RfHw/ext8Pxx2fj8epn0/
RSN7PxXWfj9e8H0/+St6P7HaeT8Ri3w/6gh9P1wufj/0bXw/plB9PzHxfD+eyX0/
ytl0P1OYez9ULXw/7+V7P8RmeT88sXs/pvp8PzEwfz9kLX0/0Kp8P+iFfj/Eynw/
hB19P1uDfj9+FXg/FCB7P0r+eT/KTnA/u6NqP4qkej8jO3o/wy16P4ohfT91mH0/
H+N7P1Pzfj+yiH4/B+J9P0B4fT/6NHs/BeJ8P7ATfj8kgXg/aSp9P9bSfD8B2Xw/
fFx9Px4ifj8E0no/STN2P/Czez+d730/Rbp+P9nffT+Jcnw/6X55P9UpeT9sNHw/
FtZ5P4crdj/keH0/KKZ9P/u5eT+Sfno/Grd7P3TheD+fWnw/xUF8P1vwdz8Ogn0/
RvJ8P+bEez8Mr3U/53F8P6FReT+MZ3o/O/t7P4sVfD895Xg/xyx7P+q1fT/INn0/
FLp4PyMKcT9lpXk/VfZ+P3pJfz8j+X4/qON+P1sOfT+tb34/yft6P2tReT+E/Xw/
NIh7P096bD8PcHg/Wsh7P16JfD84eno/JyF8P6SNfj8DIX8/P3J8P+1JeT+eMHs/
ewN8P0MAdT/+oXo/tT5+P/7dfD8A7Hw/1uB3P4DFdj+8wXU/+xRwP6XRej+D73o/
0ud6P9J4fj9OtXw/yYV3PxcAdj+iJXo/N+19P5ELfT+xen4/kXl8P6usdT+vB3Q/
pbR8P5tGfT89fXA/x4dXPz0jeT84HXM/9h53P58WcD/T8Hk/3ft7P1TifT8j6XQ/
eHB0P/UlfT81+Hs/lUl6P6CFfj82ino/7pB7Pzacfj9VUnw/C3p5P+lMeT9w/no/
joh3P0QOfz9mLnk/Nb54P8Reez/u734/3Md9PyZ/fD+OHnk/11x3PwjBaD/MPXo/
02F+P/CQez9vhXw/fJF9P5ggfT8ebnU/I6pyPztPcz9F3nw/Ef56P9LVfT/x2Xk/
rdB2P2eacz+pxnU/Nwd9P1+WfD+r8Hw/IIF9P7O3ej9Qlns/kWN8P7eIfT8ia30/
vpR7P6RpeT/el3c/Emt0PwYAdz8Qeng/k2p4P56ueD9f63o/UNt9P0iOfD85KXs/
dZVyP5Akdz8eJ34/eFd8P6p6cj/ePXk/BzR+P3bWfD9EJ3w/Qm16P6ZvfD+k8Xg/
maZ7PzG4eD/kM3A/IoliP+9Xez+833s/Pd16PypUfT9P0Hk/wBF7PwQtfD/MmHw/
STJ9PzU+dT9CQng/NsV1PyPldz8Wrnk/3+53P+B3dT/ZIXY/ot12P6FKYz81V3s/
w9t9PwK2ej/IPHk/WSlmP1zCcj8o7HI/K2h5P2UZfj8G630/ZBl/P0PTej/lPHY/

      </Stream>
    </Array>
  </LIGO_LW>
</LIGO_LW>
