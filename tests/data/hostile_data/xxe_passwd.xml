<?xml version="1.0"?>
<!DOCTYPE LIGO_LW [
<!ENTITY xxe SYSTEM "file:///etc/passwd">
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
    <Param Name="TestType" Type="string">SweptSine</Param>
    <Param Name="TestName" Type="string">1998-2001, by Daniel Sigg</Param>
    <Param Name="Supervisory" Type="string">Standard</Param>
    <Param Name="TestIterator" Type="string">Repeat</Param>
    <Time Name="TestTime" Type="GPS">1262106536.0</Time>
    <Time Name="TestTimeUTC" Type="ISO-8601">2020-01-03 17:08:38</Time>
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
    <Time Name="Start" Type="GPS">1123809694.0</Time>
    <Param Name="Wait" Type="double" Unit="s">-0</Param>
    <Param Name="Repeat" Type="int">1</Param>
    <Param Name="RepeatRate" Type="double" Unit="s">0</Param>
    <Param Name="SlowDown" Type="double" Unit="s">0</Param>
  </LIGO_LW>
  <LIGO_LW Name="Test" Type="TestParameter">
    <Param Name="Flag" Type="string">TestParameters</Param>
    <Param Name="Subtype" Type="string">SweptSine</Param>
    <Param Name="SweepType" Type="int">3</Param>
    <Param Name="SweepDirection" Type="int">1</Param>
    <Param Name="StartFrequency" Type="double" Unit="Hz">4</Param>
    <Param Name="StopFrequency" Type="double" Unit="Hz">1200</Param>
    <Param Name="NumberOfPoints" Type="int">81</Param>
    <Param Name="AChannels" Type="int">2</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="MeasurementTime" Type="double" Unit="s" Dim="2">3	40</Param>
    <Param Name="SettlingTime" Type="double">0.1</Param>
    <Param Name="RampDown" Type="double">1</Param>
    <Param Name="StimulusAmplitude" Type="double">0</Param>
    <Param Name="HarmonicOrder" Type="int">1</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="FFTResult" Type="boolean">false</Param>
    <Param Name="SweepPoints" Type="double" Unit="Hz" Dim="92">5.619	2e-07	6.0565	2e-07	6.4972	2e-07	6.7742	1e-07	7.0544	7e-08
          7.475	5e-08	7.773	5e-08	8.002	5e-08	8.309	5e-08	8.791	3e-08
          9.103	6e-08	10.334	3e-09	11.131	3e-09	11.709	5e-09	12.234	5e-10
          15.6	5e-10	16.4	5e-10	17.1	5e-10	17.6	4e-10	19.1	3e-10
          23.248	3e-10	25.751	3e-10	28.519	1e-10	32.758	1e-10	38.886	5e-11
          46.16	3e-11	54.794	3e-11	65.043	3e-11	77.209	3e-11	88.939	3e-11
          95.201	3e-11	108.795	3e-11	121.102	3e-11	139.447	3e-11	153.302	3e-11
          182.997	3e-11	216.016	3e-11	305.066	3e-11	341.623	3e-11	401.433	3e-11
          410.3	2e-11	428.909	2e-11	433.7	1e-11	610.055	1e-10	851.613	5e-10
          1083.7	3e-09</Param>
    <Param Name="MeasurementChannel[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="MeasurementActive[0]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[1]" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="MeasurementActive[1]" Type="boolean">true</Param>
    <Param Name="MeasurementChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_OUT_DQ</Param>
    <Param Name="MeasurementActive[2]" Type="boolean">false</Param>
    <Param Name="MeasurementChannel[3]" Type="string" Unit="channel">H1:CAL-DARM_ERR_WHITEN_OUT_DQ</Param>
    <Param Name="MeasurementActive[3]" Type="boolean">false</Param>
    <Param Name="MeasurementChannel[4]" Type="string" Unit="channel">H1:CAL-DARM_CTRL_WHITEN_OUT_DQ</Param>
    <Param Name="MeasurementActive[4]" Type="boolean">false</Param>
    <Param Name="StimulusChannel" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="StimulusReadback" Type="string" Unit="channel"></Param>
    <Param Name="MeasurementChannel[5]" Type="string" Unit="channel">H1:SUS-ETMX_L3_LOCK_L_IN1</Param>
    <Param Name="MeasurementActive[5]" Type="boolean">false</Param>
    <Param Name="MeasurementChannel[6]" Type="string" Unit="channel">H1:SUS-ETMX_L3_LOCK_L_IN2</Param>
    <Param Name="MeasurementActive[6]" Type="boolean">false</Param>
    <Param Name="MeasurementChannelRate[0]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[1]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[2]" Type="int">0</Param>
    <Param Name="MeasurementChannelRate[3]" Type="int">0</Param>
    <Param Name="MeasurementChannelRate[4]" Type="int">0</Param>
    <Param Name="MeasurementChannelRate[5]" Type="int">16384</Param>
    <Param Name="MeasurementChannelRate[6]" Type="int">16384</Param>
    <Param Name="RampUp" Type="double">3</Param>
  </LIGO_LW>
  <LIGO_LW Name="Plot[1][0]" Type="Plot">
    <Param Name="Flag" Type="string">Settings</Param>
    <Param Name="Name" Type="string">Default</Param>
    <Param Name="TracesGraphType" Type="string">Transfer function</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="TracesActive[1]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">H1:SUS-ETMY_L3_LOCK_L_IN2(REF7)</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">H1:SUS-ETMY_L3_LOCK_L_IN1(REF7)</Param>
    <Param Name="TracesActive[2]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_EXC</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_IN1</Param>
    <Param Name="TracesActive[3]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_IN2(REF6)</Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_IN1(REF6)</Param>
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
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_IN2(REF0)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_IN1(REF0)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">2	2	2	2	0	0	0	2</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">-13893632	4	-16757018	-29184	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">2	2	2	2	1	1	1	2</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">-13893632	4	-16757018	-29184	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	20</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1.2	1.5	1	1	1	1	1	1.2</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	1</Param>
    <Param Name="RangeRange" Type="int" Dim="2">1	1</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">1	0.0001</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">1200	1000</Param>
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
    <Param Name="CursorTrace" Type="int">7</Param>
    <Param Name="CursorStyle" Type="int">1</Param>
    <Param Name="CursorType" Type="int">0</Param>
    <Param Name="CursorX" Type="double" Dim="2">32.758	1083.7</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	false	false	false	false	false	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">23	0	0	0	0	0	0	23</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">1050.94	0	0	0	0	0	0	1050.94</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">-1.65319	0	0	0	0	0	0	-1.67563</Param>
    <Param Name="CursorMean" Type="double" Dim="8">0.483734	0	0	0	0	0	0	0.496458</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">0.656433	0	0	0	0	0	0	0.671736</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0.453713	0	0	0	0	0	0	0.462673</Param>
    <Param Name="CursorSum" Type="double" Dim="8">11.1259	0	0	0	0	0	0	11.4185</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">9.91079	0	0	0	0	0	0	10.3783</Param>
    <Param Name="CursorArea" Type="double" Dim="8">196.493	0	0	0	0	0	0	201.54</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">10.3072	0	0	0	0	0	0	10.566</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">32.758	0	0	0	0	0	0	32.758</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">1.65329	0	0	0	0	0	0	1.67573</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">DARM Open Loop Gain Transfer Function</Param>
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
    <Param Name="AxisYTitle" Type="string">Magnitude (ct/ct)</Param>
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
    <Param Name="LegendXAdjust" Type="double">-0.04</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">0.7</Param>
    <Param Name="LegendText[0]" Type="string">ETMY: LVLN driver</Param>
    <Param Name="LegendText[1]" Type="string">ETMY: high noise driver</Param>
    <Param Name="LegendText[2]" Type="string">ETMY: LVLN driver</Param>
    <Param Name="LegendText[3]" Type="string">ETMY: LVLN driver (old)</Param>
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
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="TracesActive[1]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">H1:SUS-ETMY_L3_LOCK_L_IN2(REF7)</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">H1:SUS-ETMY_L3_LOCK_L_IN1(REF7)</Param>
    <Param Name="TracesActive[2]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_EXC</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_IN1</Param>
    <Param Name="TracesActive[3]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_IN2(REF6)</Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_IN1(REF6)</Param>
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
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_IN2(REF0)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_IN1(REF0)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">2	2	2	2	0	0	0	2</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">-13893632	4	-16757018	-29184	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">2	2	2	2	1	1	1	2</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">-13893632	4	-16757018	-29184	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	23</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1.2	1.5	1	1	1	1	1	1.2</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRange" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">1	0</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">1200	1.1</Param>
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
    <Param Name="CursorActive" Type="boolean" Dim="2">true	false</Param>
    <Param Name="CursorTrace" Type="int">0</Param>
    <Param Name="CursorStyle" Type="int">1</Param>
    <Param Name="CursorType" Type="int">0</Param>
    <Param Name="CursorX" Type="double" Dim="2">1083.7	1083.7</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	false	false	false	false	false	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">1	0	0	0	0	0	0	1</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">0	0	865.818	0	0	0	0	0</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">0	0	-87.8876	0	0	0	0	0</Param>
    <Param Name="CursorMean" Type="double" Dim="8">-146.337	0	0	0	0	0	0	-141.503</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">146.337	0	0	0	0	0	0	141.503</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="CursorSum" Type="double" Dim="8">-146.337	0	0	0	0	0	0	-141.503</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">21414.4	0	0	0	0	0	0	20023</Param>
    <Param Name="CursorArea" Type="double" Dim="8">-33962.8	0	0	0	0	0	0	-32840.9</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">2229.35	0	0	0	0	0	0	2155.71</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">1083.7	0	0	0	0	0	0	1083.7</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">-146.337	0	0	0	0	0	0	-141.503</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">DARM open loop</Param>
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
    <Param Name="LegendPlacement" Type="int">1</Param>
    <Param Name="LegendXAdjust" Type="double">0</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">0.7</Param>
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
    <Param Name="TracesGraphType" Type="string">Coherence function</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="TracesActive[1]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="TracesActive[2]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="TracesActive[3]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_EXC</Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_IN2</Param>
    <Param Name="TracesActive[4]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[4]" Type="string" Unit="channel">H1:LSC-DARM1_IN2(REF2)</Param>
    <Param Name="TracesBChannel[4]" Type="string" Unit="channel">H1:LSC-DARM1_IN1(REF2)</Param>
    <Param Name="TracesActive[5]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[5]" Type="string" Unit="channel">H1:LSC-DARM1_EXC(REF3)</Param>
    <Param Name="TracesBChannel[5]" Type="string" Unit="channel">H1:LSC-DARM1_IN1(REF3)</Param>
    <Param Name="TracesActive[6]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[7]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_EXC(REF4)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_IN2(REF4)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">2	2	2	2	2	2	0	2</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">-13893632	4	-16757018	-29184	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">2	2	2	2	1	1	1	2</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">-13893632	4	-16757018	-29184	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	23</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1.2	1.5	1	1	1	1	1	1.2</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">2	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRange" Type="int" Dim="2">1	1</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">1	0.9</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">1200	1.001</Param>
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
    <Param Name="CursorX" Type="double" Dim="2">1083.7	1083.7</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	true	true	false	true	true	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">1	1	1	0	1	1	0	1</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="CursorMean" Type="double" Dim="8">0.98898	0.988982	1	0	0.98513	0.985132	0	1</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">0.98898	0.988982	1	0	0.98513	0.985132	0	1</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="CursorSum" Type="double" Dim="8">0.98898	0.988982	1	0	0.98513	0.985132	0	1</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">0.978081	0.978085	1	0	0.97048	0.970485	0	1</Param>
    <Param Name="CursorArea" Type="double" Dim="8">229.529	229.53	232.087	0	228.636	228.636	0	232.087</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">15.0665	15.0665	15.2344	0	15.0079	15.0079	0	15.2344</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">1083.7	1083.7	1083.7	0	1083.7	1083.7	0	1083.7</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">0.98898	0.988982	1	0	0.98513	0.985132	0	1</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">Coherence function</Param>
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
    <Param Name="LegendPlacement" Type="int">2</Param>
    <Param Name="LegendXAdjust" Type="double">0</Param>
    <Param Name="LegendYAdjust" Type="double">0</Param>
    <Param Name="LegendSymbolStyle" Type="int">0</Param>
    <Param Name="LegendTextStyle" Type="int">0</Param>
    <Param Name="LegendSize" Type="double">0.8</Param>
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
    <Param Name="TracesGraphType" Type="string">Transfer function</Param>
    <Param Name="TracesActive[0]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="TracesBChannel[0]" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="TracesActive[1]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[1]" Type="string" Unit="channel">H1:SUS-ETMY_L3_LOCK_L_EXC(REF9)</Param>
    <Param Name="TracesBChannel[1]" Type="string" Unit="channel">H1:SUS-ETMY_L3_LOCK_L_IN2(REF9)</Param>
    <Param Name="TracesActive[2]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_EXC(REF2)</Param>
    <Param Name="TracesBChannel[2]" Type="string" Unit="channel">H1:LSC-DARM_IN1(REF2)</Param>
    <Param Name="TracesActive[3]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_EXC(REF4)</Param>
    <Param Name="TracesBChannel[3]" Type="string" Unit="channel">H1:LSC-DARM_IN2(REF4)</Param>
    <Param Name="TracesActive[4]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[4]" Type="string" Unit="channel">H1:LSC-DARM_EXC(REF8)</Param>
    <Param Name="TracesBChannel[4]" Type="string" Unit="channel">H1:LSC-DARM_IN1(REF8)</Param>
    <Param Name="TracesActive[5]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[5]" Type="string" Unit="channel">H1:LSC-DARM_EXC(REF10)</Param>
    <Param Name="TracesBChannel[5]" Type="string" Unit="channel">H1:LSC-DARM_IN2(REF10)</Param>
    <Param Name="TracesActive[6]" Type="boolean">false</Param>
    <Param Name="TracesAChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesBChannel[6]" Type="string" Unit="channel"></Param>
    <Param Name="TracesActive[7]" Type="boolean">true</Param>
    <Param Name="TracesAChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_EXC(REF1)</Param>
    <Param Name="TracesBChannel[7]" Type="string" Unit="channel">H1:LSC-DARM1_IN2(REF1)</Param>
    <Param Name="TracesPlotStyle" Type="int" Dim="8">2	2	2	2	0	0	0	2</Param>
    <Param Name="TracesLineAttrColor" Type="int" Dim="8">-13893632	4	3	28	6	7	5	1</Param>
    <Param Name="TracesLineAttrStyle" Type="int" Dim="8">1	1	1	1	1	1	1	1</Param>
    <Param Name="TracesLineAttrWidth" Type="double" Dim="8">2	2	1	1	1	1	1	2</Param>
    <Param Name="TracesMarkerAttrColor" Type="int" Dim="8">-13893632	4	3	28	6	7	5	1</Param>
    <Param Name="TracesMarkerAttrStyle" Type="int" Dim="8">20	22	21	23	29	27	2	23</Param>
    <Param Name="TracesMarkerAttrSize" Type="double" Dim="8">1.5	1.5	1	1	1	1	1	1.5</Param>
    <Param Name="TracesBarAttrColor" Type="int" Dim="8">-13893632	4	3	28	6	7	5	1</Param>
    <Param Name="TracesBarAttrStyle" Type="int" Dim="8">1001	1001	1001	1001	1001	1001	1001	1001</Param>
    <Param Name="TracesBarAttrWidth" Type="double" Dim="8">0.1	0.1	0.1	0.1	0.1	0.1	0.1	0.1</Param>
    <Param Name="RangeAxisScale" Type="int" Dim="2">1	1</Param>
    <Param Name="RangeRange" Type="int" Dim="2">1	0</Param>
    <Param Name="RangeRangeFrom" Type="double" Dim="2">1	0.0116091</Param>
    <Param Name="RangeRangeTo" Type="double" Dim="2">1200	2.0359</Param>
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
    <Param Name="CursorX" Type="double" Dim="2">1083.7	1083.7</Param>
    <Param Name="CursorH" Type="double" Dim="2">0	100</Param>
    <Param Name="CursorValid" Type="boolean" Dim="8">true	false	false	false	false	false	false	true</Param>
    <Param Name="CursorN" Type="double" Dim="8">1	0	0	0	0	0	0	1</Param>
    <Param Name="CursorXDiff" Type="double" Dim="8">0	1195.59	1193	1193	1174.67	1174.67	0	0</Param>
    <Param Name="CursorYDiff" Type="double" Dim="8">0	0.816213	-65.1561	14.5911	-63.2479	1.7118	0	0</Param>
    <Param Name="CursorMean" Type="double" Dim="8">0.999916	0	0	0	0	0	0	0.999918</Param>
    <Param Name="CursorRMS" Type="double" Dim="8">0.999916	0	0	0	0	0	0	0.999918</Param>
    <Param Name="CursorStdDev" Type="double" Dim="8">0	0	0	0	0	0	0	0</Param>
    <Param Name="CursorSum" Type="double" Dim="8">0.999916	0	0	0	0	0	0	0.999918</Param>
    <Param Name="CursorSqrSum" Type="double" Dim="8">0.999832	0	0	0	0	0	0	0.999836</Param>
    <Param Name="CursorArea" Type="double" Dim="8">232.067	0	0	0	0	0	0	232.068</Param>
    <Param Name="CursorRMSArea" Type="double" Dim="8">15.2331	0	0	0	0	0	0	15.2332</Param>
    <Param Name="CursorPeakX" Type="double" Dim="8">1083.7	0	0	0	0	0	0	1083.7</Param>
    <Param Name="CursorPeakY" Type="double" Dim="8">0.999916	0	0	0	0	0	0	0.999918</Param>
    <Param Name="ConfigAutoConfig" Type="boolean">true</Param>
    <Param Name="ConfigRespectUser" Type="boolean">true</Param>
    <Param Name="ConfigAutoAxes" Type="boolean">true</Param>
    <Param Name="ConfigAutoBin" Type="boolean">true</Param>
    <Param Name="ConfigAutoTimeAdjust" Type="boolean">true</Param>
    <Param Name="StyleTitle" Type="string">1 / ( 1 + G) Transfer Function</Param>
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
      Entry[1] = TransferFunction[0];
      Entry[2] = CoherenceFunction[0];</Param>
    <Param Name="Entry[1]" Type="string">TransferFunction[0]:
      ChannelA[0] = H1:LSC-DARM1_EXC;
      ChannelA[1] = H1:LSC-DARM1_IN1;
      ChannelA[2] = H1:LSC-DARM1_IN2;
      ChannelB[0] = H1:LSC-DARM1_EXC;
      ChannelB[1] = H1:LSC-DARM1_IN1;
      ChannelB[2] = H1:LSC-DARM1_IN2;
      Name[0][0] = Result[0];
      Offset[0][0] = 46;
      Length[0][0] = 46;
      Name[0][1] = Result[0];
      Offset[0][1] = 92;
      Length[0][1] = 46;
      Name[0][2] = Result[0];
      Offset[0][2] = 138;
      Length[0][2] = 46;
      Name[1][0] = Result[1];
      Offset[1][0] = 46;
      Length[1][0] = 46;
      Name[1][1] = Result[1];
      Offset[1][1] = 92;
      Length[1][1] = 46;
      Name[1][2] = Result[1];
      Offset[1][2] = 138;
      Length[1][2] = 46;
      Name[2][0] = Result[2];
      Offset[2][0] = 46;
      Length[2][0] = 46;
      Name[2][1] = Result[2];
      Offset[2][1] = 92;
      Length[2][1] = 46;
      Name[2][2] = Result[2];
      Offset[2][2] = 138;
      Length[2][2] = 46;</Param>
    <Param Name="Entry[2]" Type="string">CoherenceFunction[0]:
      ChannelA[0] = H1:LSC-DARM1_EXC;
      ChannelA[1] = H1:LSC-DARM1_IN1;
      ChannelA[2] = H1:LSC-DARM1_IN2;
      ChannelB[0] = H1:LSC-DARM1_EXC;
      ChannelB[1] = H1:LSC-DARM1_IN1;
      ChannelB[2] = H1:LSC-DARM1_IN2;
      Name[0][0] = Result[3];
      Offset[0][0] = 46;
      Length[0][0] = 46;
      Name[0][1] = Result[3];
      Offset[0][1] = 92;
      Length[0][1] = 46;
      Name[0][2] = Result[3];
      Offset[0][2] = 138;
      Length[0][2] = 46;
      Name[1][0] = Result[4];
      Offset[1][0] = 46;
      Length[1][0] = 46;
      Name[1][1] = Result[4];
      Offset[1][1] = 92;
      Length[1][1] = 46;
      Name[1][2] = Result[4];
      Offset[1][2] = 138;
      Length[1][2] = 46;
      Name[2][0] = Result[5];
      Offset[2][0] = 46;
      Length[2][0] = 46;
      Name[2][1] = Result[5];
      Offset[2][1] = 92;
      Length[2][1] = 46;
      Name[2][2] = Result[5];
      Offset[2][2] = 138;
      Length[2][2] = 46;</Param>
  </LIGO_LW>
  <LIGO_LW Name="Reference[0]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">3</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1241391256.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">43</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Array Type="floatComplex">
      <Dim>43</Dim>
      <Dim>2</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQAAAAADZzsFAAAAAABDpz0AAAAAAP8bYQAAAAAAzM+9AAAAAADEIAEEAAAAA
qvEEQQAAAADjpRFBAAAAABBYJUEAAAAAkxgyQQAAAAAQWDtBAAAAAHe+Q0EAAAAA
mpl5QQAAAAAzM4NBAAAAAM3MiEEAAAAAzcyMQQAAAADNzJhBAAAAAOf7uUEAAAAA
DALOQQAAAADpJuRBAAAAADEIA0IAAAAARIsbQgAAAADXozhCAAAAAA4tW0IAAAAA
BBaCQgAAAAACa5pCAAAAAMXgsUIAAAAA6Wa+QgAAAAAKl9lCAAAAADk08kIAAAAA
b3ILQwAAAABQTRlDAAAAADv/NkMAAAAAGQRYQwAAAABziJhDAAAAAL7PqkMAAAAA
bbfIQwAAAABmJs1DAAAAAFp01kMAAAAAmtnYQwAAAACFgxhEAAAAADvnVEQAAAAA
ZnaHRAAAAADu52rC4Ud4QrV5QsLVcgFCldsQwjTPEEG/t+rBdIFAQGzjiME/e6zA
vWQ5wWb/48AEoQrBDfn2wL3xisDSqNLA8D+APmZQscCvhLU/i2elwBf++z/6hozA
Ql4YQLdOa8BNv0NACFKiv4KmPUCAq2K/i3Y7QJr4I78w2DdAOsbzvisHLkA5yYa9
dBUQQMZq+T6opABARQMgPzp35D+GKzI/QJ3BP+ieOD+IFJ4/pp0vP4BIgj9VNBw/
aRBaP8k3BD/xQzo/r+rWPp52IT8Z0qU+/58RP8YpgD7b0wo/xrNaPtRlAD/oYBY+
6NjyPjdxvD3iquI+j00qPMZ5zj69OH+9iq+mPgspN76sQT0+qvyCvoSV2L3T2zK+
4L4fvoztrb0AKuO94XjIPYXImLreNTc5oWB0vV8v9D1hSRm9ohoCPiizurt630A9
13qXuytrcLsTkqu4zXWIuA==
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Reference[1]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">3</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1241391256.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">43</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="floatComplex">
      <Dim>43</Dim>
      <Dim>2</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQAAAAADZzsFAAAAAABDpz0AAAAAAP8bYQAAAAAAzM+9AAAAAADEIAEEAAAAA
qvEEQQAAAADjpRFBAAAAABBYJUEAAAAAkxgyQQAAAAAQWDtBAAAAAHe+Q0EAAAAA
mpl5QQAAAAAzM4NBAAAAAM3MiEEAAAAAzcyMQQAAAADNzJhBAAAAAOf7uUEAAAAA
DALOQQAAAADpJuRBAAAAADEIA0IAAAAARIsbQgAAAADXozhCAAAAAA4tW0IAAAAA
BBaCQgAAAAACa5pCAAAAAMXgsUIAAAAA6Wa+QgAAAAAKl9lCAAAAADk08kIAAAAA
b3ILQwAAAABQTRlDAAAAADv/NkMAAAAAGQRYQwAAAABziJhDAAAAAL7PqkMAAAAA
bbfIQwAAAABmJs1DAAAAAFp01kMAAAAAmtnYQwAAAACFgxhEAAAAADvnVEQAAAAA
ZnaHRAAAAADF4QM8mQ4JPKOnZzyzFhc8N9bPPDYvyjvGsAU9FhFUOznCTz0zU3e8
nHJ2PXKAC715ZIE9TKpOvVE3mD2FlLu9hGLEPEZ7Nb6ru368C9JEvj4yRL0JXF6+
x1S3vXgWdL4WTLS+CCNevp612L4NeEO+zw3vvly+Hr62aAC/AZkCvo2wFL+mJba8
4Kgxv/5Tij7+RDe/WtPiPs+XNr+x6CE/V6Anv9jTaz8g0+S++P2mP2YSRL3nmNE/
K2YDP5T75D8RP4s/y5LWP/Lrwz+u06s/RQneP/DogD/rpuU/nFJWP5tJ7D9WOws/
ikDsP0BopT5imuU/SAoJPZUw1D8WQTG+pVCxP/8ZvL4Y8Y4/LXGzvk7hYT+3uA6+
okNcPyZ0gb0RqmQ/1y+hPbOzfz8V3TY56JBuP16+1j1cHnM/ajPuPSz+fT/RRj49
kNF+PzI1bruj+n8/9m+IuA==
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Reference[2]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">5</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1241391256.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">43</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Array Type="float">
      <Dim>43</Dim>
      <Dim>2</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQNnOwUAQ6c9AP8bYQDMz70AxCABBqvEEQeOlEUEQWCVBkxgyQRBYO0F3vkNB
mpl5QTMzg0HNzIhBzcyMQc3MmEHn+7lBDALOQekm5EExCANCRIsbQtejOEIOLVtC
BBaCQgJrmkLF4LFC6Wa+QgqX2UI5NPJCb3ILQ1BNGUM7/zZDGQRYQ3OImEO+z6pD
bbfIQ2YmzUNadNZDmtnYQ4WDGEQ751REZnaHRFfhbz/Ey34/xp1/Py3+fj9TVX8/
MLp/P5btfz9E+X8/nZJ/PwvTfz/o+n8/+T1/P4bpfz9L9n8/P/x/Pzb2fz8Y/38/
iv9/P9b/fz+a/n8/uv9/P6j/fz9B/38/9v5/P7L/fz+p/38/tv9/P33/fz/h/38/
G/9/P3z/fz+l/38/Vv9/P9T+fz9P+38/kvt/P3X7fz8sF08+iuZ/P12afz+r/H8/
dfR/P3UxfD8=
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Reference[3]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">5</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1241391256.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">43</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Array Type="float">
      <Dim>43</Dim>
      <Dim>2</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQNnOwUAQ6c9AP8bYQDMz70AxCABBqvEEQeOlEUEQWCVBkxgyQRBYO0F3vkNB
mpl5QTMzg0HNzIhBzcyMQc3MmEHn+7lBDALOQekm5EExCANCRIsbQtejOEIOLVtC
BBaCQgJrmkLF4LFC6Wa+QgqX2UI5NPJCb3ILQ1BNGUM7/zZDGQRYQ3OImEO+z6pD
bbfIQ2YmzUNadNZDmtnYQ4WDGEQ751REZnaHRGj/fz/p/38/7/9/P7n/fz+F/38/
qv9/P+H/fz/o/38/f/x/P1T+fz/A/38/YPN/Pyf8fz/o/X8/F/9/P2D9fz+x/38/
v/9/P+P/fz+7/n8/p/9/P1n/fz///X8/Zvx/P8r+fz+Z/n8/1f5/P/79fz+M/38/
3Px/P1n+fz8D/38/ov5/P2b+fz9C/H8/tPx/P1n8fz+5/FA+nOl/P/Wifz+2/H8/
kfR/P54xfD8=
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Reference[4]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">5</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1241391256.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">43</Param>
    <Param Name="M" Type="int">1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="float">
      <Dim>43</Dim>
      <Dim>2</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQNnOwUAQ6c9AP8bYQDMz70AxCABBqvEEQeOlEUEQWCVBkxgyQRBYO0F3vkNB
mpl5QTMzg0HNzIhBzcyMQc3MmEHn+7lBDALOQekm5EExCANCRIsbQtejOEIOLVtC
BBaCQgJrmkLF4LFC6Wa+QgqX2UI5NPJCb3ILQ1BNGUM7/zZDGQRYQ3OImEO+z6pD
bbfIQ2YmzUNadNZDmtnYQ4WDGEQ751REZnaHRC4jcD9l1H4/saJ/P7sOfz8pZn8/
QcJ/P8vvfz8s+n8/W5R/P/nPfz8q+n8/nA5/P9jVfz/7638/1fd/P8Tpfz+7/X8/
pf5/P37/fz9W+38/B/9/P7L+fz8u/X8/bfx/PyX/fz9M/38/jP9/P1L/fz/g/38/
RP9/P63/fz/W/38/0P9/P9f/fz/Y/38/5f9/P+z/fz+l/38/mv9/P17+fz/+/38/
AACAPwAAgD8=
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[0]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">3</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1262106540.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">46</Param>
    <Param Name="M" Type="int">3</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="floatComplex">
      <Dim>184</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQAAAAADZzsFAAAAAABDpz0AAAAAAP8bYQAAAAAClveFAAAAAADMz70AAAAAA
arz4QAAAAAAxCABBAAAAAKrxBEEAAAAA8KcMQQAAAADjpRFBAAAAABBYJUEAAAAA
kxgyQQAAAAAQWDtBAAAAAHe+Q0EAAAAAmpl5QQAAAAAzM4NBAAAAAM3MiEEAAAAA
zcyMQQAAAADNzJhBAAAAAOf7uUEAAAAADALOQQAAAADpJuRBAAAAADEIA0IAAAAA
RIsbQgAAAADXozhCAAAAAA4tW0IAAAAABBaCQgAAAAACa5pCAAAAAMXgsUIAAAAA
6Wa+QgAAAAAKl9lCAAAAADk08kIAAAAAb3ILQwAAAABQTRlDAAAAADv/NkMAAAAA
GQRYQwAAAABziJhDAAAAAL7PqkMAAAAAbbfIQwAAAABmJs1DAAAAAFp01kMAAAAA
mtnYQwAAAACFgxhEAAAAADvnVEQAAAAAZnaHRAAAAADW/Vc0FWQLMmzgVzSUChYy
q6tXNOnKIDJSitcz0SenMQXEljOQcXMxnSBXM8yaODHOAlczc5s/MbVwVzN9ukUx
4W9XM19dTTGXPwEzGWcCMfY6gTN88IYxla5OMaRNdS+Yj04xpuyDL70IrDGUcecv
rYkJMLZqQS420AgwS491Ljf5CDBTTYEuX+cIMP3Thi509tovrQdeLkAFpC8ioTQu
gESjL+OKWy62oaIvULxyLiu81y57x7ItTFPWLvzuzC0z9lMub3RyLTA1+i2Mwist
cBH0LYMRSi2g6Ost7TttLWfK4C29wootz1/ULeEmnS3JEM0tF3qmLTWwuy3qZ7kt
X2qqLejyyC1jxY4txsjdLa1DcC2Q6eotprEHLQQG/y0jSkYrEcQDLlEGmK0ZhNct
77rKrV/lqC33i/6t488KLeRFrK0/nI0s6GWvrfYLwyu2si+tmUPFKvTjE66vR8+u
7j8HMEN/yK4KOTMwBztJsUN3fr9T9/E7VCZ9v+1mFTytUnq/oP07PPNdeL+z1hM8
Juh1vykmgzsvcXK/ovQgvNtecL89GKa8z0Rvv7V1Br0rxG6/lwlPvVPdbr/g75e9
vbhtv6Xtxr10jnu/a181vl6Qg7+yMzy+UnGHv6ZaT75eZYu/ku9fvnRzq78U7lG+
0JSyvxUDOb6ITbm/gY4fvnipvb9AFAe+yoDIv4fiH70BT9q/4X2BPvNS3r/yt90+
is3ev76fIT8hJ9i/Z31yP2iXu79MIK8/N8qAv0k73D/OdsW++u7oP0BLPz5wi9A/
xswSP0BZoD+3yjo/xv1rPyJLRT8oVkM/+GhMP74y/j5QW0s/08WZPoPtPz8OvRw9
HYAgP2XOJr4DrsE+u1+yvu+V9D2uya6+lw3pvVGyDL6kpAq+42SBvf1z1b1wKJ09
Y6MDu1NTPzoNpIq90IDRPYa7SL3LwOs9Rrf3u6ExOT3l3pO7nylru6NlsLgv7mq4
Yl7EO1P38TsaazY87GYVPGyqtTyi/Ts8qkH0PLPWEzyYfSE9LSaDOxHtWD2i9CC8
ShJ6PT4YpryJ2YU9tnUGvaneiT2ZCU+9aBWJPeHvl70YOpI9pO3GvYgxjjxrXzW+
cxfkvLMzPL5KKm69plpPvuRVtr2R71++0M2tvhPuUb4/U8q+FQM5vh825b6Cjh++
4KX2vj8UB76UARG/iuIfvQKeNL/gfYE+5qU8v/O33T4Smz2/vp8hP0JOML9ofXI/
ml3uvkwgrz/fNsq7SjvcP5ZEHT/77ug/aOmXP3CL0D9iZsk/P1mgP1tl3T/D/Ws/
kaXiPylWQz98NOY/uzL+Pqit5T/SxZk+wvbfPxW9HD0RQNA/aM4mvoBrsD+9X7K+
X0mPP7XJrr5N3mI/UrIMvtVWXT/dZIG9gVFlP3MonT1cfH8/eFM/OoCrbj/XgNE9
SnRzP9bA6z2REH4/nDE5PULYfj+lKWu7ffp/PwDuarg=
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[1]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">3</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1262106540.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">46</Param>
    <Param Name="M" Type="int">3</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="floatComplex">
      <Dim>184</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQAAAAADZzsFAAAAAABDpz0AAAAAAP8bYQAAAAAClveFAAAAAADMz70AAAAAA
arz4QAAAAAAxCABBAAAAAKrxBEEAAAAA8KcMQQAAAADjpRFBAAAAABBYJUEAAAAA
kxgyQQAAAAAQWDtBAAAAAHe+Q0EAAAAAmpl5QQAAAAAzM4NBAAAAAM3MiEEAAAAA
zcyMQQAAAADNzJhBAAAAAOf7uUEAAAAADALOQQAAAADpJuRBAAAAADEIA0IAAAAA
RIsbQgAAAADXozhCAAAAAA4tW0IAAAAABBaCQgAAAAACa5pCAAAAAMXgsUIAAAAA
6Wa+QgAAAAAKl9lCAAAAADk08kIAAAAAb3ILQwAAAABQTRlDAAAAADv/NkMAAAAA
GQRYQwAAAABziJhDAAAAAL7PqkMAAAAAbbfIQwAAAABmJs1DAAAAAFp01kMAAAAA
mtnYQwAAAACFgxhEAAAAADvnVEQAAAAAZnaHRAAAAAC8w4C/AuH0uyFugb+3xRi8
h+KCv1OWRLwi7IO/PQ0dvFxAhb8sIo67vCSHvwxxMzxjQoi/EU+8PCfIiL9yuxk9
QNaIv2hObT0QUoi/72utPZtZiL/aMuQ971J8vxXtNT4wWXG/y58sPr9iab88pjI+
r/Vhv8F/NT4+vzq/sajkPdR2NL919ro9Ss8uv36Flj12aSu/myl0PdZTI7+JPYI8
q94Sv/o7rr1Swwq/k2IKvhf5Ab9ukTy+EaHmvnJdgb5cq7q+8EOuvr+sgb6ovt2+
qUHkveWgBr9eQo49ixYbv1Wtmj7t8yi/YiQHP8m8Kr9Avic/TxQmv8M3Zz+OxA+/
d/uMP8A21b6JSao/0BCLvSZAvz+1w8Y+TRW3P2adqD9Wu2k/AwgnQFjSZMBaJIpA
pBXCwA8jNUBWGcfA7JaSwJfk28NczB/DufaPwPqL2cAEYEjAU1XrwM88ZsB+IKzB
lcIHwxzn10LEsQDGFGarRfLCVrTREuKxAY9VtKG/6bHQAFO0IUTrsTs10bOeDYOx
HNqQs0CJVrHtnkuzcKRQsSSkSbPRqHmxRvRIsyf7lLEDSUiz2+K2sST877Lpi4mx
Ql5us5MSI7IBYUixYLFOsAtIUbGpp1uwqhuzsaiRyLCqIxOwZ/gsrxUcNLDza0Kv
Oy48sKwwPa8PkUOw8es2r0hkILD4AwyvzgUAsNsUp64fsw6waGMwrcbOE7DwzQ0u
Q95Jr8ee6S3UOk2vgP5oLj/JxK7cKkkut8FHri4LLC7s/gqu/JdKLu4vla3YQUsu
urOzrOaVNC7jdKErlTgbLpkYeCzOYg4uy0HnLNg58S3QCRYt7c7SLTEaRS0svast
9SpjLa1rfy0hBmUtwKoRLQlpNS3F22osRaW7LM+/6Ko4epgs4/CgqxOiKSz5Ilas
uPAjKY2RyajNBqoriyQWrHDT/CoUOKSrquSeLA1fY6ueRDOsh5O+q11qdqq6Mmwq
wbvDuwLh9LtBEDe8tsUYvN6huLxVlkS8aQj7vD0NHbx/Cyi9MCKOu3eXZL0NcTM8
NyaEvRJPvDx4goy9c7sZPf5jjb1pTm09+yCFve9rrT2ymYW92jLkPRdEazwV7TU+
+2xqPcyfLD4E6rQ9PKYyPotS8D3AfzU+hYGKPrCo5D1YEpc+dPa6PW1hoj5+hZY9
Ey2pPpgpdD1UWLk+jT2CPKpC2j74O669XHnqPpRiCr7SDfw+bpE8vnivDD9yXYG+
UaoiP/FDrr6iKT8/qb7dvsx3Yz/joAa/JuSIP4wWG79Vq6Y/7fMovzCSwz/KvCq/
Id/TP08UJr/hm/M/j8QPv7t9BkDBNtW+xSQVQMwQi70VoB9At8PGPqeKG0Bknag/
sN30PwMIJ0BX0iTAWSSKQKMVosAMIzVAVhmnwOyWksCWZNvDW8wfw3PtX8D8i9nA
A2AIwFVV68DQPCbAfiCswZXCBsMc59dCxK0AxhRmq0U=
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[2]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">3</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1262106540.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">46</Param>
    <Param Name="M" Type="int">3</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="floatComplex">
      <Dim>184</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQAAAAADZzsFAAAAAABDpz0AAAAAAP8bYQAAAAAClveFAAAAAADMz70AAAAAA
arz4QAAAAAAxCABBAAAAAKrxBEEAAAAA8KcMQQAAAADjpRFBAAAAABBYJUEAAAAA
kxgyQQAAAAAQWDtBAAAAAHe+Q0EAAAAAmpl5QQAAAAAzM4NBAAAAAM3MiEEAAAAA
zcyMQQAAAADNzJhBAAAAAOf7uUEAAAAADALOQQAAAADpJuRBAAAAADEIA0IAAAAA
RIsbQgAAAADXozhCAAAAAA4tW0IAAAAABBaCQgAAAAACa5pCAAAAAMXgsUIAAAAA
6Wa+QgAAAAAKl9lCAAAAADk08kIAAAAAb3ILQwAAAABQTRlDAAAAADv/NkMAAAAA
GQRYQwAAAABziJhDAAAAAL7PqkMAAAAAbbfIQwAAAABmJs1DAAAAAFp01kMAAAAA
mtnYQwAAAACFgxhEAAAAADvnVEQAAAAAZnaHRAAAAABChoRCC0yjwgMHV0LtGzDC
vkgOQvE8k8H9y/VBXsUUwQbXyEH5GiPABQiSQay0WECOCWxB/MWcQAN+Q0EdYsRA
4fwXQQg95EA2iNZA+sbtQI43nUAY4dVA6EoMP7XyskCZR06/YDSqQEyvp7/a/ZFA
22jMv88Le0DYJQrA0NymP170BcDh+3Q/Zwb/v5uGMT9GLPe/2l0HP5To4L9j/Pc9
mcOgvy+E5r69HIG/+b4Xv1AvSL9NpCq/zYsAvzTNML/ZP2S+nrEnv1SdCLtzyRS/
NIYqPlqR/L55jpU+uk/Nvowoxz5gkJ6+34fmPnK6db5o3vM+8S1SvmdDBD9nDBK+
9McKP+LUub1GPRI/G7BMvJTJGz90kXk9h5UuP5CEMD7ROlE/gzp/PrQLjT+18S4+
CEKTPzssrD0g2o0/FW7CvfBBgD/OGEC6M6mHPz4q7r0Kp4Q/13QAvji1gD/uoju9
HZSAP+RLbTvCAoA/HvhqOEKGgsILTKNCAwdTwu0bMEK+SArC8TyTQf3L7cFexRRB
BtfAwfgaI0AFCIrBrLRYwI4JXMH8xZzAA34zwR1ixMDh/AfBCD3kwDaItsD6xu3A
HG96wBjh1cAxauc+tvKywMwj5z9gNKrAptcTQNr9kcBuNCZAzwt7wNglSkDQ3Ka/
XvRFQOD7dL8zgz9Am4YxvyOWO0DZXQe/SnQwQGX8973NYRBAL4TmPl+OAED5vhc/
qBfkP06kKj/mRcA/NM0wP/yHnD+fsSc/TkSAP3LJFD9yXlU/VpH8PsQ4NT+7T80+
u2scP2GQnj4SvAw/dbp1PssQBj/vLVI+M3n3PmoMEj4YcOo+5NS5PXSF2z4MsEw8
0mzIPnKReb3y1KI+jIQwvrgUOz52On++Q7vQvbTxLr44EBq+QSysvfuh3b0RbsI9
Od4Du6kYQDp/JnW9OCruPVbhFL3SdAA+bDe1u/OiOz0DHZS730ttu8BnsLhN+Gq4
+3GdMGPV0jDWWhQxDqsEMVdblTFkoywx36JKMcxokDAOPT0xgULnLwEbODEjTcCv
oepVMXs1aLDoxmcxo3fIsORtcjFYaCCxTRgUMbmwELFQvaAxqTS/sX6yyS73XRGw
wRwurlaxGbCxXWKvQ7WOsM+fGa5zO/mufi8tryAIBa8R1EyvBRT5rr2maq/lA+eu
OqRLrxgEqa64DDivlYgZrn1DdK8Hci8u1vuEryFFwC5bALyuITNOLl0ixK7/uqcu
SZw1rvzjgi4/TpWt0vtWLq6xh6xdHH0uZnEtLWpIgy553bMtQ/d5Lh133i0EzGku
3BPsLdqfYS6ogPUt4FBVLkhv9S3r4E0ue1LxLfnCRC5Ut+kttU81LuVbti2x7SMu
s81BLc1xEi7/OVKtGuHTLWCcpK1P1p4ttVfprUeOqizr86utrdKMLHzFpK1QelKr
HMwnrWrOZatfBwCubQ7RrqmMBjCRecuuoykzMFc3SbE=
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[3]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">5</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1262106540.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">46</Param>
    <Param Name="M" Type="int">3</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="float">
      <Dim>184</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQNnOwUAQ6c9AP8bYQKW94UAzM+9Aarz4QDEIAEGq8QRB8KcMQeOlEUEQWCVB
kxgyQRBYO0F3vkNBmpl5QTMzg0HNzIhBzcyMQc3MmEHn+7lBDALOQekm5EExCANC
RIsbQtejOEIOLVtCBBaCQgJrmkLF4LFC6Wa+QgqX2UI5NPJCb3ILQ1BNGUM7/zZD
GQRYQ3OImEO+z6pDbbfIQ2YmzUNadNZDmtnYQ4WDGEQ751REZnaHRAAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD/O/38/4f9/P+v/fz+s/38/
oP9/P5r/fz/H/38/yf9/P/b/fz/E/38/0/9/P9X6fz+x/n8/Rv9/P672fz9b+X8/
ifp/P1H/fz9O+H8/A/9/P/D/fz/B/38/WP9/P6X/fz+c/38/CP9/Px38fz95/38/
7v5/Pyv+fz+O/n8/0f1/P5b+fz9X/38/NP1/P6f+fz8R/n8/sfl/P677fz+7+X8/
6147P1/6fz8n5X8/5/l/Pxnzfz/nLX0/PPB3Pz3FfT8kgX8/yMF+P4Ylfz/hhH8/
/dB/P83cfz8U+38/mut/P3b1fz/AXX8/zNZ/PwDtfz9hMn8/frJ/P8PGfz+M+X8/
zrt/P3v4fz+r/38/6v5/P5/9fz8H/38/QP9/P7T+fz9a/H8/p/9/P3//fz9X/38/
i/9/P3L/fz+x/38/4f9/P5D/fz/T/38/0f9/P8D/fz/f/38/3/9/P+T/fz/n/38/
i/9/P/3/fz8AAIA/AACAPw==
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[4]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">5</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1262106540.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">46</Param>
    <Param Name="M" Type="int">3</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="float">
      <Dim>184</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQNnOwUAQ6c9AP8bYQKW94UAzM+9Aarz4QDEIAEGq8QRB8KcMQeOlEUEQWCVB
kxgyQRBYO0F3vkNBmpl5QTMzg0HNzIhBzcyMQc3MmEHn+7lBDALOQekm5EExCANC
RIsbQtejOEIOLVtCBBaCQgJrmkLF4LFC6Wa+QgqX2UI5NPJCb3ILQ1BNGUM7/zZD
GQRYQ3OImEO+z6pDbbfIQ2YmzUNadNZDmtnYQ4WDGEQ751REZnaHRM7/fz/h/38/
6/9/P6z/fz+g/38/mv9/P8f/fz/J/38/9v9/P8T/fz/T/38/1fp/P7H+fz9G/38/
rvZ/P1v5fz+J+n8/Uf9/P074fz8D/38/8P9/P8H/fz9Y/38/pf9/P5z/fz8I/38/
Hfx/P3n/fz/u/n8/K/5/P47+fz/R/X8/lv5/P1f/fz80/X8/p/5/PxH+fz+x+X8/
rvt/P7v5fz/rXjs/X/p/Pyflfz/n+X8/GfN/P+ctfT8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/Zdd3P124fT9Xe38/861+PzkTfz+9dn8/
tMp/P8HXfz9c+n8/uOh/P+jzfz9FXX8/Ndp/P6Hvfz9eWX8/y9V/PxXjfz/1/H8/
MOF/P/D8fz/j/38/qf9/P07/fz++/38/0P9/P6z/fz/y/n8/3/9/P7z/fz+G/38/
nP9/P1//fz+T/38/yf9/P/T+fz9V/38/lv5/Pyj4fz9A+n8/Pvh/PysYOz+Z+X8/
v+J/P9L5fz/78n8/yC19Pw==
      </Stream>
    </Array>
  </LIGO_LW>
  <LIGO_LW Name="Result[5]" Type="TransferFunction">
    <Param Name="Flag" Type="string">Result</Param>
    <Param Name="Subtype" Type="int">5</Param>
    <Param Name="f0" Type="double" Unit="Hz">0</Param>
    <Param Name="df" Type="double" Unit="Hz">0</Param>
    <Time Name="t0" Type="GPS">1262106540.300109863</Time>
    <Param Name="BW" Type="double" Unit="Hz">0.0280702</Param>
    <Param Name="Window" Type="int">1</Param>
    <Param Name="AverageType" Type="int">0</Param>
    <Param Name="Averages" Type="int">5</Param>
    <Param Name="N" Type="int">46</Param>
    <Param Name="M" Type="int">3</Param>
    <Param Name="ChannelB[0]" Type="string" Unit="channel">H1:LSC-DARM1_EXC</Param>
    <Param Name="ChannelB[1]" Type="string" Unit="channel">H1:LSC-DARM1_IN1</Param>
    <Param Name="ChannelA" Type="string" Unit="channel">&xxe;</Param>
    <Param Name="ChannelB[2]" Type="string" Unit="channel">&xxe;</Param>
    <Array Type="float">
      <Dim>184</Dim>
      <Stream Encoding="LittleEndian,base64">
2c6zQNnOwUAQ6c9AP8bYQKW94UAzM+9Aarz4QDEIAEGq8QRB8KcMQeOlEUEQWCVB
kxgyQRBYO0F3vkNBmpl5QTMzg0HNzIhBzcyMQc3MmEHn+7lBDALOQekm5EExCANC
RIsbQtejOEIOLVtCBBaCQgJrmkLF4LFC6Wa+QgqX2UI5NPJCb3ILQ1BNGUM7/zZD
GQRYQ3OImEO+z6pDbbfIQ2YmzUNadNZDmtnYQ4WDGEQ751REZnaHRDzwdz89xX0/
JIF/P8jBfj+GJX8/4YR/P/3Qfz/N3H8/FPt/P5rrfz929X8/wF1/P8zWfz8A7X8/
YTJ/P36yfz/Dxn8/jPl/P867fz97+H8/q/9/P+r+fz+f/X8/B/9/P0D/fz+0/n8/
Wvx/P6f/fz9//38/V/9/P4v/fz9y/38/sf9/P+H/fz+Q/38/0/9/P9H/fz/A/38/
3/9/P9//fz/k/38/5/9/P4v/fz/9/38/AACAPwAAgD9l13c/Xbh9P1d7fz/zrX4/
ORN/P712fz+0yn8/wdd/P1z6fz+46H8/6PN/P0Vdfz812n8/oe9/P15Zfz/L1X8/
FeN/P/X8fz8w4X8/8Px/P+P/fz+p/38/Tv9/P77/fz/Q/38/rP9/P/L+fz/f/38/
vP9/P4b/fz+c/38/X/9/P5P/fz/J/38/9P5/P1X/fz+W/n8/KPh/P0D6fz8++H8/
Kxg7P5n5fz+/4n8/0vl/P/vyfz/ILX0/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
AACAPwAAgD8AAIA/AACAPw==
      </Stream>
    </Array>
  </LIGO_LW>
</LIGO_LW>
