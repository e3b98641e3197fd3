<?xml version="1.0" encoding="UTF-8"?>
<tlLogics>
    <tlLogic id="I1" type="static" programID="plan_pm" offset="0">
        <phase duration="58" state="GGGgGGGgrrrrrr"/>
        <phase duration="4" state="yyyyyyyyrrrrrr"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrrrrrGGgGGg"/>
        <phase duration="4" state="rrrrrrrryyyyyy"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="W_I1_bay" to="I1_S1" fromLane="0" toLane="0" tl="I1" linkIndex="0"/>
    <connection from="W_I1_bay" to="I1_I2" fromLane="0" toLane="0" tl="I1" linkIndex="1"/>
    <connection from="W_I1_bay" to="I1_I2" fromLane="1" toLane="1" tl="I1" linkIndex="2"/>
    <connection from="W_I1_bay" to="I1_N1" fromLane="2" toLane="0" tl="I1" linkIndex="3"/>
    <connection from="I2_I1_bay" to="I1_N1" fromLane="0" toLane="0" tl="I1" linkIndex="4"/>
    <connection from="I2_I1_bay" to="I1_W" fromLane="0" toLane="0" tl="I1" linkIndex="5"/>
    <connection from="I2_I1_bay" to="I1_W" fromLane="1" toLane="1" tl="I1" linkIndex="6"/>
    <connection from="I2_I1_bay" to="I1_S1" fromLane="2" toLane="0" tl="I1" linkIndex="7"/>
    <connection from="S1_I1" to="I1_I2" fromLane="0" toLane="0" tl="I1" linkIndex="8"/>
    <connection from="S1_I1" to="I1_N1" fromLane="0" toLane="0" tl="I1" linkIndex="9"/>
    <connection from="S1_I1" to="I1_W" fromLane="0" toLane="1" tl="I1" linkIndex="10"/>
    <connection from="N1_I1" to="I1_W" fromLane="0" toLane="0" tl="I1" linkIndex="11"/>
    <connection from="N1_I1" to="I1_S1" fromLane="0" toLane="0" tl="I1" linkIndex="12"/>
    <connection from="N1_I1" to="I1_I2" fromLane="0" toLane="1" tl="I1" linkIndex="13"/>
    <tlLogic id="I2" type="static" programID="plan_pm" offset="47">
        <phase duration="60" state="GGGgGGGgrrrrrr"/>
        <phase duration="4" state="yyyyyyyyrrrrrr"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
        <phase duration="28" state="rrrrrrrrGGgGGg"/>
        <phase duration="4" state="rrrrrrrryyyyyy"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="I1_I2_bay" to="I2_S2" fromLane="0" toLane="0" tl="I2" linkIndex="0"/>
    <connection from="I1_I2_bay" to="I2_I3" fromLane="0" toLane="0" tl="I2" linkIndex="1"/>
    <connection from="I1_I2_bay" to="I2_I3" fromLane="1" toLane="1" tl="I2" linkIndex="2"/>
    <connection from="I1_I2_bay" to="I2_N2" fromLane="2" toLane="0" tl="I2" linkIndex="3"/>
    <connection from="I3_I2_bay" to="I2_N2" fromLane="0" toLane="0" tl="I2" linkIndex="4"/>
    <connection from="I3_I2_bay" to="I2_I1" fromLane="0" toLane="0" tl="I2" linkIndex="5"/>
    <connection from="I3_I2_bay" to="I2_I1" fromLane="1" toLane="1" tl="I2" linkIndex="6"/>
    <connection from="I3_I2_bay" to="I2_S2" fromLane="2" toLane="0" tl="I2" linkIndex="7"/>
    <connection from="S2_I2" to="I2_I3" fromLane="0" toLane="0" tl="I2" linkIndex="8"/>
    <connection from="S2_I2" to="I2_N2" fromLane="0" toLane="0" tl="I2" linkIndex="9"/>
    <connection from="S2_I2" to="I2_I1" fromLane="0" toLane="1" tl="I2" linkIndex="10"/>
    <connection from="N2_I2" to="I2_I1" fromLane="0" toLane="0" tl="I2" linkIndex="11"/>
    <connection from="N2_I2" to="I2_S2" fromLane="0" toLane="0" tl="I2" linkIndex="12"/>
    <connection from="N2_I2" to="I2_I3" fromLane="0" toLane="1" tl="I2" linkIndex="13"/>
    <tlLogic id="I3" type="static" programID="plan_pm" offset="98">
        <phase duration="52" state="GGGgGGGgrrrrrr"/>
        <phase duration="4" state="yyyyyyyyrrrrrr"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrrrrrGGgGGg"/>
        <phase duration="4" state="rrrrrrrryyyyyy"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="I2_I3_bay" to="I3_S3" fromLane="0" toLane="0" tl="I3" linkIndex="0"/>
    <connection from="I2_I3_bay" to="I3_I4" fromLane="0" toLane="0" tl="I3" linkIndex="1"/>
    <connection from="I2_I3_bay" to="I3_I4" fromLane="1" toLane="1" tl="I3" linkIndex="2"/>
    <connection from="I2_I3_bay" to="I3_N3" fromLane="2" toLane="0" tl="I3" linkIndex="3"/>
    <connection from="I4_I3_bay" to="I3_N3" fromLane="0" toLane="0" tl="I3" linkIndex="4"/>
    <connection from="I4_I3_bay" to="I3_I2" fromLane="0" toLane="0" tl="I3" linkIndex="5"/>
    <connection from="I4_I3_bay" to="I3_I2" fromLane="1" toLane="1" tl="I3" linkIndex="6"/>
    <connection from="I4_I3_bay" to="I3_S3" fromLane="2" toLane="0" tl="I3" linkIndex="7"/>
    <connection from="S3_I3" to="I3_I4" fromLane="0" toLane="0" tl="I3" linkIndex="8"/>
    <connection from="S3_I3" to="I3_N3" fromLane="0" toLane="0" tl="I3" linkIndex="9"/>
    <connection from="S3_I3" to="I3_I2" fromLane="0" toLane="1" tl="I3" linkIndex="10"/>
    <connection from="N3_I3" to="I3_I2" fromLane="0" toLane="0" tl="I3" linkIndex="11"/>
    <connection from="N3_I3" to="I3_S3" fromLane="0" toLane="0" tl="I3" linkIndex="12"/>
    <connection from="N3_I3" to="I3_I4" fromLane="0" toLane="1" tl="I3" linkIndex="13"/>
    <tlLogic id="I4" type="static" programID="plan_pm" offset="47">
        <phase duration="60" state="GGGgGGGgrrrrrr"/>
        <phase duration="4" state="yyyyyyyyrrrrrr"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
        <phase duration="28" state="rrrrrrrrGGgGGg"/>
        <phase duration="4" state="rrrrrrrryyyyyy"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="I3_I4_bay" to="I4_S4" fromLane="0" toLane="0" tl="I4" linkIndex="0"/>
    <connection from="I3_I4_bay" to="I4_I5" fromLane="0" toLane="0" tl="I4" linkIndex="1"/>
    <connection from="I3_I4_bay" to="I4_I5" fromLane="1" toLane="1" tl="I4" linkIndex="2"/>
    <connection from="I3_I4_bay" to="I4_N4" fromLane="2" toLane="0" tl="I4" linkIndex="3"/>
    <connection from="I5_I4_bay" to="I4_N4" fromLane="0" toLane="0" tl="I4" linkIndex="4"/>
    <connection from="I5_I4_bay" to="I4_I3" fromLane="0" toLane="0" tl="I4" linkIndex="5"/>
    <connection from="I5_I4_bay" to="I4_I3" fromLane="1" toLane="1" tl="I4" linkIndex="6"/>
    <connection from="I5_I4_bay" to="I4_S4" fromLane="2" toLane="0" tl="I4" linkIndex="7"/>
    <connection from="S4_I4" to="I4_I5" fromLane="0" toLane="0" tl="I4" linkIndex="8"/>
    <connection from="S4_I4" to="I4_N4" fromLane="0" toLane="0" tl="I4" linkIndex="9"/>
    <connection from="S4_I4" to="I4_I3" fromLane="0" toLane="1" tl="I4" linkIndex="10"/>
    <connection from="N4_I4" to="I4_I3" fromLane="0" toLane="0" tl="I4" linkIndex="11"/>
    <connection from="N4_I4" to="I4_S4" fromLane="0" toLane="0" tl="I4" linkIndex="12"/>
    <connection from="N4_I4" to="I4_I5" fromLane="0" toLane="1" tl="I4" linkIndex="13"/>
    <tlLogic id="I5" type="static" programID="plan_pm" offset="96">
        <phase duration="56" state="GGGgGGGgrrrrrr"/>
        <phase duration="4" state="yyyyyyyyrrrrrr"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
        <phase duration="32" state="rrrrrrrrGGgGGg"/>
        <phase duration="4" state="rrrrrrrryyyyyy"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="I4_I5_bay" to="I5_S5" fromLane="0" toLane="0" tl="I5" linkIndex="0"/>
    <connection from="I4_I5_bay" to="I5_I6" fromLane="0" toLane="0" tl="I5" linkIndex="1"/>
    <connection from="I4_I5_bay" to="I5_I6" fromLane="1" toLane="1" tl="I5" linkIndex="2"/>
    <connection from="I4_I5_bay" to="I5_N5" fromLane="2" toLane="0" tl="I5" linkIndex="3"/>
    <connection from="I6_I5_bay" to="I5_N5" fromLane="0" toLane="0" tl="I5" linkIndex="4"/>
    <connection from="I6_I5_bay" to="I5_I4" fromLane="0" toLane="0" tl="I5" linkIndex="5"/>
    <connection from="I6_I5_bay" to="I5_I4" fromLane="1" toLane="1" tl="I5" linkIndex="6"/>
    <connection from="I6_I5_bay" to="I5_S5" fromLane="2" toLane="0" tl="I5" linkIndex="7"/>
    <connection from="S5_I5" to="I5_I6" fromLane="0" toLane="0" tl="I5" linkIndex="8"/>
    <connection from="S5_I5" to="I5_N5" fromLane="0" toLane="0" tl="I5" linkIndex="9"/>
    <connection from="S5_I5" to="I5_I4" fromLane="0" toLane="1" tl="I5" linkIndex="10"/>
    <connection from="N5_I5" to="I5_I4" fromLane="0" toLane="0" tl="I5" linkIndex="11"/>
    <connection from="N5_I5" to="I5_S5" fromLane="0" toLane="0" tl="I5" linkIndex="12"/>
    <connection from="N5_I5" to="I5_I6" fromLane="0" toLane="1" tl="I5" linkIndex="13"/>
    <tlLogic id="I6" type="static" programID="plan_pm" offset="45">
        <phase duration="58" state="GGGgGGGgrrrrrr"/>
        <phase duration="4" state="yyyyyyyyrrrrrr"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrrrrrGGgGGg"/>
        <phase duration="4" state="rrrrrrrryyyyyy"/>
        <phase duration="2" state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="I5_I6_bay" to="I6_S6" fromLane="0" toLane="0" tl="I6" linkIndex="0"/>
    <connection from="I5_I6_bay" to="I6_E" fromLane="0" toLane="0" tl="I6" linkIndex="1"/>
    <connection from="I5_I6_bay" to="I6_E" fromLane="1" toLane="1" tl="I6" linkIndex="2"/>
    <connection from="I5_I6_bay" to="I6_N6" fromLane="2" toLane="0" tl="I6" linkIndex="3"/>
    <connection from="E_I6_bay" to="I6_N6" fromLane="0" toLane="0" tl="I6" linkIndex="4"/>
    <connection from="E_I6_bay" to="I6_I5" fromLane="0" toLane="0" tl="I6" linkIndex="5"/>
    <connection from="E_I6_bay" to="I6_I5" fromLane="1" toLane="1" tl="I6" linkIndex="6"/>
    <connection from="E_I6_bay" to="I6_S6" fromLane="2" toLane="0" tl="I6" linkIndex="7"/>
    <connection from="S6_I6" to="I6_E" fromLane="0" toLane="0" tl="I6" linkIndex="8"/>
    <connection from="S6_I6" to="I6_N6" fromLane="0" toLane="0" tl="I6" linkIndex="9"/>
    <connection from="S6_I6" to="I6_I5" fromLane="0" toLane="1" tl="I6" linkIndex="10"/>
    <connection from="N6_I6" to="I6_I5" fromLane="0" toLane="0" tl="I6" linkIndex="11"/>
    <connection from="N6_I6" to="I6_S6" fromLane="0" toLane="0" tl="I6" linkIndex="12"/>
    <connection from="N6_I6" to="I6_E" fromLane="0" toLane="1" tl="I6" linkIndex="13"/>
</tlLogics>
