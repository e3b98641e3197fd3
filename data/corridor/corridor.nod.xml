<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="W" x="0.0" y="0.0" type="priority"/>
    <node id="I1" x="400.0" y="0.0" type="traffic_light" tl="I1"/>
    <node id="N1" x="400.0" y="300.0" type="priority"/>
    <node id="S1" x="400.0" y="-300.0" type="priority"/>
    <node id="I2" x="920.0" y="0.0" type="traffic_light" tl="I2"/>
    <node id="N2" x="920.0" y="300.0" type="priority"/>
    <node id="S2" x="920.0" y="-300.0" type="priority"/>
    <node id="I3" x="1480.0" y="0.0" type="traffic_light" tl="I3"/>
    <node id="N3" x="1480.0" y="300.0" type="priority"/>
    <node id="S3" x="1480.0" y="-300.0" type="priority"/>
    <node id="I4" x="2020.0" y="0.0" type="traffic_light" tl="I4"/>
    <node id="N4" x="2020.0" y="300.0" type="priority"/>
    <node id="S4" x="2020.0" y="-300.0" type="priority"/>
    <node id="I5" x="2560.0" y="0.0" type="traffic_light" tl="I5"/>
    <node id="N5" x="2560.0" y="300.0" type="priority"/>
    <node id="S5" x="2560.0" y="-300.0" type="priority"/>
    <node id="I6" x="3100.0" y="0.0" type="traffic_light" tl="I6"/>
    <node id="N6" x="3100.0" y="300.0" type="priority"/>
    <node id="S6" x="3100.0" y="-300.0" type="priority"/>
    <node id="E" x="3500.0" y="0.0" type="priority"/>
    <node id="W_I1_bay" x="320.0" y="0.0" type="priority"/>
    <node id="I1_I2_bay" x="840.0" y="0.0" type="priority"/>
    <node id="I2_I1_bay" x="480.0" y="0.0" type="priority"/>
    <node id="I2_I3_bay" x="1400.0" y="0.0" type="priority"/>
    <node id="I3_I2_bay" x="1000.0" y="0.0" type="priority"/>
    <node id="I3_I4_bay" x="1940.0" y="0.0" type="priority"/>
    <node id="I4_I3_bay" x="1560.0" y="0.0" type="priority"/>
    <node id="I4_I5_bay" x="2480.0" y="0.0" type="priority"/>
    <node id="I5_I4_bay" x="2100.0" y="0.0" type="priority"/>
    <node id="I5_I6_bay" x="3020.0" y="0.0" type="priority"/>
    <node id="I6_I5_bay" x="2640.0" y="0.0" type="priority"/>
    <node id="E_I6_bay" x="3180.0" y="0.0" type="priority"/>
</nodes>
