<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="background" vClass="passenger" carFollowModel="Krauss" sigma="0.5" tau="1.0" accel="2.6" decel="4.5" emergencyDecel="9.0" length="5.0" minGap="2.5" speedFactor="normc(1.0,0.1,0.8,1.2)"/>
    <vType id="eco" vClass="passenger" carFollowModel="Krauss" sigma="0.0" tau="1.0" accel="2.6" decel="4.5" emergencyDecel="9.0" length="5.0" minGap="2.5" speedFactor="1.0" speedDev="0" color="0,200,0"/>
    <route id="eco_eb" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E"/>
    <route id="eco_wb" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W"/>
    <routeDistribution id="from_W">
        <route id="from_W_0" edges="W_I1 W_I1_bay I1_S1" probability="0.080000"/>
        <route id="from_W_1" edges="W_I1 W_I1_bay I1_N1" probability="0.060000"/>
        <route id="from_W_2" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_S2" probability="0.068800"/>
        <route id="from_W_3" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_N2" probability="0.051600"/>
        <route id="from_W_4" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_S3" probability="0.059168"/>
        <route id="from_W_5" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_N3" probability="0.044376"/>
        <route id="from_W_6" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_S4" probability="0.050884"/>
        <route id="from_W_7" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_N4" probability="0.038163"/>
        <route id="from_W_8" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.043761"/>
        <route id="from_W_9" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.032820"/>
        <route id="from_W_10" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.037634"/>
        <route id="from_W_11" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.028226"/>
        <route id="from_W_12" edges="W_I1 W_I1_bay I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.404567"/>
    </routeDistribution>
    <routeDistribution id="from_E">
        <route id="from_E_0" edges="E_I6 E_I6_bay I6_N6" probability="0.080000"/>
        <route id="from_E_1" edges="E_I6 E_I6_bay I6_S6" probability="0.060000"/>
        <route id="from_E_2" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_N5" probability="0.068800"/>
        <route id="from_E_3" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_S5" probability="0.051600"/>
        <route id="from_E_4" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_N4" probability="0.059168"/>
        <route id="from_E_5" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_S4" probability="0.044376"/>
        <route id="from_E_6" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_N3" probability="0.050884"/>
        <route id="from_E_7" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_S3" probability="0.038163"/>
        <route id="from_E_8" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.043761"/>
        <route id="from_E_9" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.032820"/>
        <route id="from_E_10" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.037634"/>
        <route id="from_E_11" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.028226"/>
        <route id="from_E_12" edges="E_I6 E_I6_bay I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.404567"/>
    </routeDistribution>
    <routeDistribution id="from_N1">
        <route id="from_N1_0" edges="N1_I1 I1_S1" probability="0.350000"/>
        <route id="from_N1_1" edges="N1_I1 I1_W" probability="0.350000"/>
        <route id="from_N1_2" edges="N1_I1 I1_I2 I1_I2_bay I2_S2" probability="0.024000"/>
        <route id="from_N1_3" edges="N1_I1 I1_I2 I1_I2_bay I2_N2" probability="0.018000"/>
        <route id="from_N1_4" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_S3" probability="0.020640"/>
        <route id="from_N1_5" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_N3" probability="0.015480"/>
        <route id="from_N1_6" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_S4" probability="0.017750"/>
        <route id="from_N1_7" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_N4" probability="0.013313"/>
        <route id="from_N1_8" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.015265"/>
        <route id="from_N1_9" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.011449"/>
        <route id="from_N1_10" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.013128"/>
        <route id="from_N1_11" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.009846"/>
        <route id="from_N1_12" edges="N1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.141128"/>
    </routeDistribution>
    <routeDistribution id="from_S1">
        <route id="from_S1_0" edges="S1_I1 I1_N1" probability="0.350000"/>
        <route id="from_S1_1" edges="S1_I1 I1_I2 I1_I2_bay I2_S2" probability="0.028000"/>
        <route id="from_S1_2" edges="S1_I1 I1_I2 I1_I2_bay I2_N2" probability="0.021000"/>
        <route id="from_S1_3" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_S3" probability="0.024080"/>
        <route id="from_S1_4" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_N3" probability="0.018060"/>
        <route id="from_S1_5" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_S4" probability="0.020709"/>
        <route id="from_S1_6" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_N4" probability="0.015532"/>
        <route id="from_S1_7" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.017810"/>
        <route id="from_S1_8" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.013357"/>
        <route id="from_S1_9" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.015316"/>
        <route id="from_S1_10" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.011487"/>
        <route id="from_S1_11" edges="S1_I1 I1_I2 I1_I2_bay I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.164649"/>
        <route id="from_S1_12" edges="S1_I1 I1_W" probability="0.300000"/>
    </routeDistribution>
    <routeDistribution id="from_N2">
        <route id="from_N2_0" edges="N2_I2 I2_S2" probability="0.350000"/>
        <route id="from_N2_1" edges="N2_I2 I2_I1 I2_I1_bay I1_N1" probability="0.028000"/>
        <route id="from_N2_2" edges="N2_I2 I2_I1 I2_I1_bay I1_S1" probability="0.021000"/>
        <route id="from_N2_3" edges="N2_I2 I2_I1 I2_I1_bay I1_W" probability="0.301000"/>
        <route id="from_N2_4" edges="N2_I2 I2_I3 I2_I3_bay I3_S3" probability="0.024000"/>
        <route id="from_N2_5" edges="N2_I2 I2_I3 I2_I3_bay I3_N3" probability="0.018000"/>
        <route id="from_N2_6" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_S4" probability="0.020640"/>
        <route id="from_N2_7" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_N4" probability="0.015480"/>
        <route id="from_N2_8" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.017750"/>
        <route id="from_N2_9" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.013313"/>
        <route id="from_N2_10" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.015265"/>
        <route id="from_N2_11" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.011449"/>
        <route id="from_N2_12" edges="N2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.164102"/>
    </routeDistribution>
    <routeDistribution id="from_S2">
        <route id="from_S2_0" edges="S2_I2 I2_N2" probability="0.350000"/>
        <route id="from_S2_1" edges="S2_I2 I2_I3 I2_I3_bay I3_S3" probability="0.028000"/>
        <route id="from_S2_2" edges="S2_I2 I2_I3 I2_I3_bay I3_N3" probability="0.021000"/>
        <route id="from_S2_3" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_S4" probability="0.024080"/>
        <route id="from_S2_4" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_N4" probability="0.018060"/>
        <route id="from_S2_5" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.020709"/>
        <route id="from_S2_6" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.015532"/>
        <route id="from_S2_7" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.017810"/>
        <route id="from_S2_8" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.013357"/>
        <route id="from_S2_9" edges="S2_I2 I2_I3 I2_I3_bay I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.191453"/>
        <route id="from_S2_10" edges="S2_I2 I2_I1 I2_I1_bay I1_N1" probability="0.024000"/>
        <route id="from_S2_11" edges="S2_I2 I2_I1 I2_I1_bay I1_S1" probability="0.018000"/>
        <route id="from_S2_12" edges="S2_I2 I2_I1 I2_I1_bay I1_W" probability="0.258000"/>
    </routeDistribution>
    <routeDistribution id="from_N3">
        <route id="from_N3_0" edges="N3_I3 I3_S3" probability="0.350000"/>
        <route id="from_N3_1" edges="N3_I3 I3_I2 I3_I2_bay I2_N2" probability="0.028000"/>
        <route id="from_N3_2" edges="N3_I3 I3_I2 I3_I2_bay I2_S2" probability="0.021000"/>
        <route id="from_N3_3" edges="N3_I3 I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.024080"/>
        <route id="from_N3_4" edges="N3_I3 I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.018060"/>
        <route id="from_N3_5" edges="N3_I3 I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.258860"/>
        <route id="from_N3_6" edges="N3_I3 I3_I4 I3_I4_bay I4_S4" probability="0.024000"/>
        <route id="from_N3_7" edges="N3_I3 I3_I4 I3_I4_bay I4_N4" probability="0.018000"/>
        <route id="from_N3_8" edges="N3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.020640"/>
        <route id="from_N3_9" edges="N3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.015480"/>
        <route id="from_N3_10" edges="N3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.017750"/>
        <route id="from_N3_11" edges="N3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.013313"/>
        <route id="from_N3_12" edges="N3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.190817"/>
    </routeDistribution>
    <routeDistribution id="from_S3">
        <route id="from_S3_0" edges="S3_I3 I3_N3" probability="0.350000"/>
        <route id="from_S3_1" edges="S3_I3 I3_I4 I3_I4_bay I4_S4" probability="0.028000"/>
        <route id="from_S3_2" edges="S3_I3 I3_I4 I3_I4_bay I4_N4" probability="0.021000"/>
        <route id="from_S3_3" edges="S3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_S5" probability="0.024080"/>
        <route id="from_S3_4" edges="S3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_N5" probability="0.018060"/>
        <route id="from_S3_5" edges="S3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.020709"/>
        <route id="from_S3_6" edges="S3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.015532"/>
        <route id="from_S3_7" edges="S3_I3 I3_I4 I3_I4_bay I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.222620"/>
        <route id="from_S3_8" edges="S3_I3 I3_I2 I3_I2_bay I2_N2" probability="0.024000"/>
        <route id="from_S3_9" edges="S3_I3 I3_I2 I3_I2_bay I2_S2" probability="0.018000"/>
        <route id="from_S3_10" edges="S3_I3 I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.020640"/>
        <route id="from_S3_11" edges="S3_I3 I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.015480"/>
        <route id="from_S3_12" edges="S3_I3 I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.221880"/>
    </routeDistribution>
    <routeDistribution id="from_N4">
        <route id="from_N4_0" edges="N4_I4 I4_S4" probability="0.350000"/>
        <route id="from_N4_1" edges="N4_I4 I4_I3 I4_I3_bay I3_N3" probability="0.028000"/>
        <route id="from_N4_2" edges="N4_I4 I4_I3 I4_I3_bay I3_S3" probability="0.021000"/>
        <route id="from_N4_3" edges="N4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.024080"/>
        <route id="from_N4_4" edges="N4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.018060"/>
        <route id="from_N4_5" edges="N4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.020709"/>
        <route id="from_N4_6" edges="N4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.015532"/>
        <route id="from_N4_7" edges="N4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.222620"/>
        <route id="from_N4_8" edges="N4_I4 I4_I5 I4_I5_bay I5_S5" probability="0.024000"/>
        <route id="from_N4_9" edges="N4_I4 I4_I5 I4_I5_bay I5_N5" probability="0.018000"/>
        <route id="from_N4_10" edges="N4_I4 I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.020640"/>
        <route id="from_N4_11" edges="N4_I4 I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.015480"/>
        <route id="from_N4_12" edges="N4_I4 I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.221880"/>
    </routeDistribution>
    <routeDistribution id="from_S4">
        <route id="from_S4_0" edges="S4_I4 I4_N4" probability="0.350000"/>
        <route id="from_S4_1" edges="S4_I4 I4_I5 I4_I5_bay I5_S5" probability="0.028000"/>
        <route id="from_S4_2" edges="S4_I4 I4_I5 I4_I5_bay I5_N5" probability="0.021000"/>
        <route id="from_S4_3" edges="S4_I4 I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_S6" probability="0.024080"/>
        <route id="from_S4_4" edges="S4_I4 I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_N6" probability="0.018060"/>
        <route id="from_S4_5" edges="S4_I4 I4_I5 I4_I5_bay I5_I6 I5_I6_bay I6_E" probability="0.258860"/>
        <route id="from_S4_6" edges="S4_I4 I4_I3 I4_I3_bay I3_N3" probability="0.024000"/>
        <route id="from_S4_7" edges="S4_I4 I4_I3 I4_I3_bay I3_S3" probability="0.018000"/>
        <route id="from_S4_8" edges="S4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.020640"/>
        <route id="from_S4_9" edges="S4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.015480"/>
        <route id="from_S4_10" edges="S4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.017750"/>
        <route id="from_S4_11" edges="S4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.013313"/>
        <route id="from_S4_12" edges="S4_I4 I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.190817"/>
    </routeDistribution>
    <routeDistribution id="from_N5">
        <route id="from_N5_0" edges="N5_I5 I5_S5" probability="0.350000"/>
        <route id="from_N5_1" edges="N5_I5 I5_I4 I5_I4_bay I4_N4" probability="0.028000"/>
        <route id="from_N5_2" edges="N5_I5 I5_I4 I5_I4_bay I4_S4" probability="0.021000"/>
        <route id="from_N5_3" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_N3" probability="0.024080"/>
        <route id="from_N5_4" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_S3" probability="0.018060"/>
        <route id="from_N5_5" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.020709"/>
        <route id="from_N5_6" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.015532"/>
        <route id="from_N5_7" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.017810"/>
        <route id="from_N5_8" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.013357"/>
        <route id="from_N5_9" edges="N5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.191453"/>
        <route id="from_N5_10" edges="N5_I5 I5_I6 I5_I6_bay I6_S6" probability="0.024000"/>
        <route id="from_N5_11" edges="N5_I5 I5_I6 I5_I6_bay I6_N6" probability="0.018000"/>
        <route id="from_N5_12" edges="N5_I5 I5_I6 I5_I6_bay I6_E" probability="0.258000"/>
    </routeDistribution>
    <routeDistribution id="from_S5">
        <route id="from_S5_0" edges="S5_I5 I5_N5" probability="0.350000"/>
        <route id="from_S5_1" edges="S5_I5 I5_I6 I5_I6_bay I6_S6" probability="0.028000"/>
        <route id="from_S5_2" edges="S5_I5 I5_I6 I5_I6_bay I6_N6" probability="0.021000"/>
        <route id="from_S5_3" edges="S5_I5 I5_I6 I5_I6_bay I6_E" probability="0.301000"/>
        <route id="from_S5_4" edges="S5_I5 I5_I4 I5_I4_bay I4_N4" probability="0.024000"/>
        <route id="from_S5_5" edges="S5_I5 I5_I4 I5_I4_bay I4_S4" probability="0.018000"/>
        <route id="from_S5_6" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_N3" probability="0.020640"/>
        <route id="from_S5_7" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_S3" probability="0.015480"/>
        <route id="from_S5_8" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.017750"/>
        <route id="from_S5_9" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.013313"/>
        <route id="from_S5_10" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.015265"/>
        <route id="from_S5_11" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.011449"/>
        <route id="from_S5_12" edges="S5_I5 I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.164102"/>
    </routeDistribution>
    <routeDistribution id="from_N6">
        <route id="from_N6_0" edges="N6_I6 I6_S6" probability="0.350000"/>
        <route id="from_N6_1" edges="N6_I6 I6_I5 I6_I5_bay I5_N5" probability="0.028000"/>
        <route id="from_N6_2" edges="N6_I6 I6_I5 I6_I5_bay I5_S5" probability="0.021000"/>
        <route id="from_N6_3" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_N4" probability="0.024080"/>
        <route id="from_N6_4" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_S4" probability="0.018060"/>
        <route id="from_N6_5" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_N3" probability="0.020709"/>
        <route id="from_N6_6" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_S3" probability="0.015532"/>
        <route id="from_N6_7" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.017810"/>
        <route id="from_N6_8" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.013357"/>
        <route id="from_N6_9" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.015316"/>
        <route id="from_N6_10" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.011487"/>
        <route id="from_N6_11" edges="N6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.164649"/>
        <route id="from_N6_12" edges="N6_I6 I6_E" probability="0.300000"/>
    </routeDistribution>
    <routeDistribution id="from_S6">
        <route id="from_S6_0" edges="S6_I6 I6_N6" probability="0.350000"/>
        <route id="from_S6_1" edges="S6_I6 I6_E" probability="0.350000"/>
        <route id="from_S6_2" edges="S6_I6 I6_I5 I6_I5_bay I5_N5" probability="0.024000"/>
        <route id="from_S6_3" edges="S6_I6 I6_I5 I6_I5_bay I5_S5" probability="0.018000"/>
        <route id="from_S6_4" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_N4" probability="0.020640"/>
        <route id="from_S6_5" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_S4" probability="0.015480"/>
        <route id="from_S6_6" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_N3" probability="0.017750"/>
        <route id="from_S6_7" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_S3" probability="0.013313"/>
        <route id="from_S6_8" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_N2" probability="0.015265"/>
        <route id="from_S6_9" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_S2" probability="0.011449"/>
        <route id="from_S6_10" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_N1" probability="0.013128"/>
        <route id="from_S6_11" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_S1" probability="0.009846"/>
        <route id="from_S6_12" edges="S6_I6 I6_I5 I6_I5_bay I5_I4 I5_I4_bay I4_I3 I4_I3_bay I3_I2 I3_I2_bay I2_I1 I2_I1_bay I1_W" probability="0.141128"/>
    </routeDistribution>
    <flow id="bg_W" type="background" route="from_W" begin="0" end="36000" period="exp(0.375000)" departLane="best" departSpeed="desired"/>
    <flow id="bg_E" type="background" route="from_E" begin="0" end="36000" period="exp(0.250000)" departLane="best" departSpeed="desired"/>
    <flow id="bg_N1" type="background" route="from_N1" begin="0" end="36000" period="exp(0.050000)" departLane="best" departSpeed="desired"/>
    <flow id="bg_S1" type="background" route="from_S1" begin="0" end="36000" period="exp(0.061111)" departLane="best" departSpeed="desired"/>
    <flow id="bg_N2" type="background" route="from_N2" begin="0" end="36000" period="exp(0.072222)" departLane="best" departSpeed="desired"/>
    <flow id="bg_S2" type="background" route="from_S2" begin="0" end="36000" period="exp(0.055556)" departLane="best" departSpeed="desired"/>
    <flow id="bg_N3" type="background" route="from_N3" begin="0" end="36000" period="exp(0.105556)" departLane="best" departSpeed="desired"/>
    <flow id="bg_S3" type="background" route="from_S3" begin="0" end="36000" period="exp(0.094444)" departLane="best" departSpeed="desired"/>
    <flow id="bg_N4" type="background" route="from_N4" begin="0" end="36000" period="exp(0.061111)" departLane="best" departSpeed="desired"/>
    <flow id="bg_S4" type="background" route="from_S4" begin="0" end="36000" period="exp(0.066667)" departLane="best" departSpeed="desired"/>
    <flow id="bg_N5" type="background" route="from_N5" begin="0" end="36000" period="exp(0.055556)" departLane="best" departSpeed="desired"/>
    <flow id="bg_S5" type="background" route="from_S5" begin="0" end="36000" period="exp(0.072222)" departLane="best" departSpeed="desired"/>
    <flow id="bg_N6" type="background" route="from_N6" begin="0" end="36000" period="exp(0.066667)" departLane="best" departSpeed="desired"/>
    <flow id="bg_S6" type="background" route="from_S6" begin="0" end="36000" period="exp(0.055556)" departLane="best" departSpeed="desired"/>
</routes>
