<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T05:54:57.912650+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="most.net.xml"/>
    </input>

    <output>
        <output-file value="monaco.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.in-boundary value="4450,1400,5450,2650"/>
        <keep-edges.components value="1"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.limit-turn-speed value="1.00"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="1.00" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-368143.80,-4841969.60" convBoundary="4323.33,1330.45,5546.71,2825.92" origBoundary="7.362913,43.718985,7.485778,43.775484" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":-107208_0" function="internal">
        <lane id=":-107208_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.41" shape="4538.07,1716.84,8.69 4529.57,1705.21,8.65"/>
    </edge>
    <edge id=":-107208_1" function="internal">
        <lane id=":-107208_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.45" length="4.02" shape="4538.07,1716.84,8.69 4536.27,1713.44,8.66 4536.26,1713.27,8.66"/>
    </edge>
    <edge id=":-107208_6" function="internal">
        <lane id=":-107208_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.45" length="10.22" shape="4536.26,1713.27,8.66 4535.99,1710.24,8.64 4537.21,1707.23,8.62 4539.95,1704.41,8.60"/>
    </edge>
    <edge id=":-107208_2" function="internal">
        <lane id=":-107208_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.82" length="9.19" shape="4541.91,1706.94,8.60 4540.13,1708.76,8.62 4539.33,1710.71,8.64 4539.51,1712.77,8.66 4540.66,1714.95,8.69"/>
    </edge>
    <edge id=":-107208_3" function="internal">
        <lane id=":-107208_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="14.31" shape="4541.91,1706.94,8.60 4538.49,1708.89,8.61 4535.30,1709.26,8.62 4532.32,1708.03,8.63 4529.57,1705.21,8.65"/>
    </edge>
    <edge id=":-107208_4" function="internal">
        <lane id=":-107208_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.75" length="9.03" shape="4532.16,1703.32,8.65 4533.89,1705.10,8.63 4535.77,1705.88,8.62 4537.79,1705.65,8.61 4539.95,1704.41,8.60"/>
    </edge>
    <edge id=":-107208_5" function="internal">
        <lane id=":-107208_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="4532.16,1703.32,8.65 4540.66,1714.95,8.69"/>
    </edge>
    <edge id=":1046_0" function="internal">
        <lane id=":1046_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.38" shape="4966.23,2240.52,67.66 4966.16,2240.44,67.68 4966.09,2240.40,67.70 4966.03,2240.36,67.71 4965.93,2240.31,67.73"/>
    </edge>
    <edge id=":1046_1" function="internal">
        <lane id=":1046_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.49" shape="4967.52,2237.54,67.74 4967.93,2237.77,67.60"/>
    </edge>
    <edge id=":10562_0" function="internal">
        <lane id=":10562_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4978.82,2338.87,71.50 4978.89,2340.31,71.50 4978.48,2341.11,71.50 4977.60,2341.26,71.50 4976.24,2340.77,71.50"/>
    </edge>
    <edge id=":10806_0" function="internal">
        <lane id=":10806_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.37" shape="5281.48,2283.95,34.80 5272.73,2272.56,34.80"/>
    </edge>
    <edge id=":10806_1" function="internal">
        <lane id=":10806_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.31" length="4.14" shape="5281.48,2283.95,34.80 5279.49,2280.32,34.80"/>
    </edge>
    <edge id=":10806_6" function="internal">
        <lane id=":10806_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.31" length="10.65" shape="5279.49,2280.32,34.80 5279.28,2277.07,34.80 5280.83,2274.21,34.80 5284.15,2271.74,34.80"/>
    </edge>
    <edge id=":10806_2" function="internal">
        <lane id=":10806_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.65" length="9.05" shape="5285.67,2274.56,34.80 5283.64,2276.07,34.80 5282.69,2277.82,34.80 5282.82,2279.80,34.80 5284.04,2282.03,34.80"/>
    </edge>
    <edge id=":10806_3" function="internal">
        <lane id=":10806_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.67" length="14.43" shape="5285.67,2274.56,34.80 5281.88,2276.05,34.80 5278.45,2276.21,34.80 5275.40,2275.05,34.80 5272.73,2272.56,34.80"/>
    </edge>
    <edge id=":10806_4" function="internal">
        <lane id=":10806_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.08" length="9.89" shape="5275.24,2270.57,34.80 5277.04,2272.22,34.80 5279.12,2272.97,34.80 5281.49,2272.80,34.80 5284.15,2271.74,34.80"/>
    </edge>
    <edge id=":10806_5" function="internal">
        <lane id=":10806_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.44" shape="5275.24,2270.57,34.80 5284.04,2282.03,34.80"/>
    </edge>
    <edge id=":10889_0" function="internal">
        <lane id=":10889_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5390.40,2588.80,20.00 5389.81,2590.12,20.00 5389.09,2590.65,20.00 5388.24,2590.39,20.00 5387.24,2589.34,20.00"/>
    </edge>
    <edge id=":11071_0" function="internal">
        <lane id=":11071_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.49" length="9.13" shape="5218.96,2202.67,42.72 5217.84,2200.25,42.74 5216.33,2199.09,42.76 5214.44,2199.20,42.78 5212.15,2200.56,42.80"/>
    </edge>
    <edge id=":11071_1" function="internal">
        <lane id=":11071_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.11" shape="5218.96,2202.67,42.72 5217.76,2199.09,42.74 5216.34,2195.58,42.76 5214.64,2192.19,42.78 5212.66,2188.99,42.80"/>
    </edge>
    <edge id=":11071_2" function="internal">
        <lane id=":11071_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.94" length="15.68" shape="5218.96,2202.67,42.72 5218.14,2198.22,42.69 5218.56,2194.43,42.66 5220.23,2191.32,42.64 5223.14,2188.87,42.62"/>
    </edge>
    <edge id=":11071_3" function="internal">
        <lane id=":11071_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="11.40" shape="5224.78,2191.61,42.62 5222.76,2193.35,42.64 5221.63,2195.62,42.66 5221.38,2198.42,42.68 5222.02,2201.74,42.71"/>
    </edge>
    <edge id=":11071_4" function="internal">
        <lane id=":11071_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.49" shape="5224.78,2191.61,42.62 5221.55,2193.65,42.66 5218.32,2195.87,42.71 5215.16,2198.20,42.76 5212.15,2200.56,42.80"/>
    </edge>
    <edge id=":11071_5" function="internal">
        <lane id=":11071_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.47" length="3.79" shape="5224.78,2191.61,42.62 5221.29,2193.08,42.67"/>
    </edge>
    <edge id=":11071_12" function="internal">
        <lane id=":11071_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.47" length="10.16" shape="5221.29,2193.08,42.67 5218.11,2193.14,42.71 5215.23,2191.77,42.75 5212.66,2188.99,42.80"/>
    </edge>
    <edge id=":11071_6" function="internal">
        <lane id=":11071_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.84" length="9.03" shape="5215.29,2187.17,42.72 5216.96,2188.97,42.69 5218.82,2189.85,42.67 5220.88,2189.82,42.65 5223.14,2188.87,42.62"/>
    </edge>
    <edge id=":11071_7" function="internal">
        <lane id=":11071_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.10" shape="5215.29,2187.17,42.72 5217.34,2190.51,42.71 5219.18,2194.20,42.71 5220.76,2198.02,42.71 5222.02,2201.74,42.71"/>
    </edge>
    <edge id=":11071_8" function="internal">
        <lane id=":11071_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.64" length="15.41" shape="5215.29,2187.17,42.72 5216.91,2190.62,42.74 5216.92,2194.00,42.75 5215.34,2197.32,42.77 5212.15,2200.56,42.80"/>
    </edge>
    <edge id=":11071_9" function="internal">
        <lane id=":11071_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.05" length="10.53" shape="5210.14,2198.07,42.80 5212.42,2195.80,42.80 5213.60,2193.52,42.80 5213.68,2191.26,42.80 5212.66,2188.99,42.80"/>
    </edge>
    <edge id=":11071_10" function="internal">
        <lane id=":11071_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.94" shape="5210.14,2198.07,42.80 5213.21,2195.67,42.76 5216.49,2193.26,42.71 5219.85,2190.95,42.66 5223.14,2188.87,42.62"/>
    </edge>
    <edge id=":11071_11" function="internal">
        <lane id=":11071_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="4.65" shape="5210.14,2198.07,42.80 5214.13,2195.68,42.77"/>
    </edge>
    <edge id=":11071_13" function="internal">
        <lane id=":11071_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="11.28" shape="5214.13,2195.68,42.77 5217.44,2195.50,42.76 5220.07,2197.52,42.74 5222.02,2201.74,42.71"/>
    </edge>
    <edge id=":11131_0" function="internal">
        <lane id=":11131_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.12" length="10.89" shape="4708.43,1419.30,11.97 4711.78,1418.70,11.98 4714.18,1417.49,11.99 4715.64,1415.67,12.00 4716.15,1413.25,12.01"/>
    </edge>
    <edge id=":11131_1" function="internal">
        <lane id=":11131_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="14.55" shape="4708.43,1419.30,11.97 4712.46,1419.56,11.95 4715.32,1421.07,11.94 4717.02,1423.83,11.92 4717.54,1427.84,11.90"/>
    </edge>
    <edge id=":11131_2" function="internal">
        <lane id=":11131_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.69" length="9.04" shape="4714.34,1427.79,11.90 4714.01,1425.30,11.92 4712.96,1423.59,11.94 4711.19,1422.65,11.95 4708.68,1422.49,11.97"/>
    </edge>
    <edge id=":11131_3" function="internal">
        <lane id=":11131_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.67" shape="4714.34,1427.79,11.90 4714.64,1424.11,11.93 4715.24,1420.52,11.95 4715.84,1416.93,11.98 4716.15,1413.25,12.01"/>
    </edge>
    <edge id=":11141_0" function="internal">
        <lane id=":11141_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.92" shape="5055.82,2372.97,62.60 5048.71,2362.18,62.78"/>
    </edge>
    <edge id=":11141_1" function="internal">
        <lane id=":11141_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.91" shape="5055.78,2362.24,62.60 5048.80,2373.10,62.60"/>
    </edge>
    <edge id=":11141_2" function="internal">
        <lane id=":11141_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.48" length="9.14" shape="5055.78,2362.24,62.60 5054.00,2364.24,62.65 5052.22,2364.90,62.69 5050.46,2364.21,62.73 5048.71,2362.18,62.78"/>
    </edge>
    <edge id=":11178_0" function="internal">
        <lane id=":11178_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.76" length="9.03" shape="4758.14,2245.46,88.80 4756.27,2243.83,88.80 4754.33,2243.21,88.80 4752.33,2243.58,88.80 4750.27,2244.96,88.80"/>
    </edge>
    <edge id=":11178_1" function="internal">
        <lane id=":11178_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.12" length="11.76" shape="4758.14,2245.46,88.80 4755.88,2242.31,88.80 4754.88,2239.54,88.80 4755.14,2237.14,88.80 4756.65,2235.13,88.80"/>
    </edge>
    <edge id=":11178_2" function="internal">
        <lane id=":11178_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.24" shape="4758.73,2237.56,88.80 4750.27,2244.96,88.80"/>
    </edge>
    <edge id=":11178_3" function="internal">
        <lane id=":11178_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.32" shape="4748.13,2242.58,88.80 4756.65,2235.13,88.80"/>
    </edge>
    <edge id=":11226_0" function="internal">
        <lane id=":11226_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="9.05" shape="4595.65,1608.00,7.20 4593.18,1608.04,7.21 4591.31,1608.87,7.21 4590.04,1610.48,7.21 4589.38,1612.87,7.22"/>
    </edge>
    <edge id=":11226_1" function="internal">
        <lane id=":11226_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.48" shape="4595.65,1608.00,7.20 4581.28,1606.19,7.20"/>
    </edge>
    <edge id=":11226_2" function="internal">
        <lane id=":11226_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.46" length="4.05" shape="4595.65,1608.00,7.20 4591.91,1606.97,7.20 4591.78,1606.87,7.20"/>
    </edge>
    <edge id=":11226_12" function="internal">
        <lane id=":11226_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.46" length="10.25" shape="4591.78,1606.87,7.20 4589.36,1604.98,7.20 4587.99,1602.02,7.20 4587.82,1598.10,7.20"/>
    </edge>
    <edge id=":11226_3" function="internal">
        <lane id=":11226_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.84" length="9.26" shape="4591.00,1598.40,7.20 4591.12,1600.95,7.20 4591.99,1602.87,7.20 4593.64,1604.16,7.20 4596.05,1604.83,7.20"/>
    </edge>
    <edge id=":11226_4" function="internal">
        <lane id=":11226_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.56" shape="4591.00,1598.40,7.20 4589.38,1612.87,7.22"/>
    </edge>
    <edge id=":11226_5" function="internal">
        <lane id=":11226_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="14.30" shape="4591.00,1598.40,7.20 4590.08,1602.23,7.20 4588.15,1604.80,7.20 4585.22,1606.12,7.20 4581.28,1606.19,7.20"/>
    </edge>
    <edge id=":11226_6" function="internal">
        <lane id=":11226_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.75" length="9.03" shape="4581.68,1603.02,7.20 4584.16,1602.97,7.20 4586.02,1602.14,7.20 4587.23,1600.51,7.20 4587.82,1598.10,7.20"/>
    </edge>
    <edge id=":11226_7" function="internal">
        <lane id=":11226_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.49" shape="4581.68,1603.02,7.20 4596.05,1604.83,7.20"/>
    </edge>
    <edge id=":11226_8" function="internal">
        <lane id=":11226_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="4.11" shape="4581.68,1603.02,7.20 4585.47,1604.05,7.21 4585.62,1604.16,7.21"/>
    </edge>
    <edge id=":11226_13" function="internal">
        <lane id=":11226_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="10.16" shape="4585.62,1604.16,7.21 4588.02,1606.03,7.21 4589.32,1608.97,7.21 4589.38,1612.87,7.22"/>
    </edge>
    <edge id=":11226_9" function="internal">
        <lane id=":11226_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="9.09" shape="4586.20,1612.46,7.22 4586.17,1609.98,7.21 4585.33,1608.11,7.21 4583.71,1606.85,7.21 4581.28,1606.19,7.20"/>
    </edge>
    <edge id=":11226_10" function="internal">
        <lane id=":11226_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.45" shape="4586.20,1612.46,7.22 4587.82,1598.10,7.20"/>
    </edge>
    <edge id=":11226_11" function="internal">
        <lane id=":11226_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="14.20" shape="4586.20,1612.46,7.22 4587.24,1608.71,7.21 4589.23,1606.18,7.21 4592.17,1604.89,7.21 4596.05,1604.83,7.20"/>
    </edge>
    <edge id=":11281_0" function="internal">
        <lane id=":11281_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.71" shape="5072.64,2268.91,54.00 5066.65,2255.48,54.13"/>
    </edge>
    <edge id=":11281_1" function="internal">
        <lane id=":11281_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.79" length="3.85" shape="5072.64,2268.91,54.00 5071.67,2265.44,54.00 5071.69,2265.20,54.00"/>
    </edge>
    <edge id=":11281_6" function="internal">
        <lane id=":11281_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.79" length="10.88" shape="5071.69,2265.20,54.00 5072.03,2262.15,54.00 5073.74,2259.02,54.00 5076.79,2256.07,54.00"/>
    </edge>
    <edge id=":11281_2" function="internal">
        <lane id=":11281_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.22" length="10.37" shape="5078.74,2258.61,54.00 5076.51,2260.73,54.00 5075.24,2262.93,54.00 5074.91,2265.21,54.00 5075.54,2267.57,54.00"/>
    </edge>
    <edge id=":11281_3" function="internal">
        <lane id=":11281_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.25" length="15.23" shape="5078.74,2258.61,54.00 5074.97,2260.74,54.04 5071.69,2260.93,54.07 5068.92,2259.17,54.09 5066.65,2255.48,54.13"/>
    </edge>
    <edge id=":11281_4" function="internal">
        <lane id=":11281_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.57" length="9.07" shape="5069.59,2254.21,54.13 5070.94,2256.41,54.09 5072.59,2257.45,54.07 5074.54,2257.34,54.04 5076.79,2256.07,54.00"/>
    </edge>
    <edge id=":11281_5" function="internal">
        <lane id=":11281_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.63" shape="5069.59,2254.21,54.13 5075.54,2267.57,54.00"/>
    </edge>
    <edge id=":11375_0" function="internal">
        <lane id=":11375_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.71" length="8.60" shape="4805.16,1423.14,4.40 4802.90,1424.34,4.39 4801.29,1425.12,4.38 4799.87,1426.13,4.38 4798.20,1428.00,4.37"/>
    </edge>
    <edge id=":11375_1" function="internal">
        <lane id=":11375_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.59" shape="4802.27,1420.47,4.40 4801.22,1422.80,4.39 4800.52,1424.42,4.38 4799.68,1425.94,4.38 4798.20,1428.00,4.37"/>
    </edge>
    <edge id=":11382_0" function="internal">
        <lane id=":11382_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.31" length="8.57" shape="4533.08,1416.47,20.18 4530.57,1416.13,20.23 4528.87,1415.72,20.27 4527.27,1414.99,20.30 4525.09,1413.70,20.35"/>
    </edge>
    <edge id=":11382_1" function="internal">
        <lane id=":11382_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.83" length="7.47" shape="4527.51,1420.16,20.35 4527.81,1418.17,20.35 4527.51,1416.43,20.35 4526.60,1414.94,20.35 4525.09,1413.70,20.35"/>
    </edge>
    <edge id=":11399_0" function="internal">
        <lane id=":11399_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5043.35,2450.68,69.10 5041.96,2451.07,69.10 5041.09,2450.86,69.10 5040.74,2450.03,69.10 5040.91,2448.60,69.10"/>
    </edge>
    <edge id=":11683_0" function="internal">
        <lane id=":11683_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.53" length="9.09" shape="4685.02,2459.91,133.00 4682.78,2458.56,133.00 4680.85,2458.42,133.00 4679.25,2459.49,133.00 4677.97,2461.77,133.00"/>
    </edge>
    <edge id=":11683_1" function="internal">
        <lane id=":11683_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.44" shape="4685.02,2459.91,133.00 4682.21,2457.54,133.00 4679.62,2455.11,133.00 4677.22,2452.48,133.00 4675.02,2449.56,133.00"/>
    </edge>
    <edge id=":11683_2" function="internal">
        <lane id=":11683_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.51" shape="4677.68,2447.77,133.00 4679.77,2450.59,133.00 4681.95,2452.97,133.00 4684.33,2455.17,133.00 4687.04,2457.43,133.00"/>
    </edge>
    <edge id=":11683_3" function="internal">
        <lane id=":11683_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.64" length="3.21" shape="4677.68,2447.77,133.00 4679.06,2450.67,133.00"/>
    </edge>
    <edge id=":11683_6" function="internal">
        <lane id=":11683_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.64" length="11.34" shape="4679.06,2450.67,133.00 4679.57,2453.97,133.00 4679.20,2457.67,133.00 4677.97,2461.77,133.00"/>
    </edge>
    <edge id=":11683_4" function="internal">
        <lane id=":11683_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.14" length="11.47" shape="4674.98,2460.61,133.00 4676.01,2457.28,133.00 4676.36,2454.33,133.00 4676.03,2451.75,133.00 4675.02,2449.56,133.00"/>
    </edge>
    <edge id=":11683_5" function="internal">
        <lane id=":11683_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.22" length="15.54" shape="4674.98,2460.61,133.00 4677.18,2456.71,133.00 4679.92,2454.88,133.00 4683.21,2455.12,133.00 4687.04,2457.43,133.00"/>
    </edge>
    <edge id=":11716_0" function="internal">
        <lane id=":11716_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.17" length="6.33" shape="4552.13,2038.51,69.45 4551.22,2036.86,69.45 4550.59,2035.70,69.46 4550.24,2034.47,69.46 4550.18,2032.63,69.47"/>
    </edge>
    <edge id=":11716_1" function="internal">
        <lane id=":11716_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.39" length="6.34" shape="4547.89,2038.41,69.63 4548.89,2036.80,69.58 4549.57,2035.67,69.55 4549.99,2034.46,69.51 4550.18,2032.63,69.47"/>
    </edge>
    <edge id=":11793_0" function="internal">
        <lane id=":11793_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.80" length="9.12" shape="5053.11,1904.61,1.76 5050.64,1904.64,1.75 5048.76,1905.47,1.73 5047.47,1907.10,1.72 5046.76,1909.51,1.70"/>
    </edge>
    <edge id=":11793_1" function="internal">
        <lane id=":11793_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="5053.11,1904.61,1.76 5038.83,1902.76,1.70"/>
    </edge>
    <edge id=":11793_2" function="internal">
        <lane id=":11793_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="5039.24,1899.58,1.70 5053.52,1901.43,1.76"/>
    </edge>
    <edge id=":11793_3" function="internal">
        <lane id=":11793_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="4.08" shape="5039.24,1899.58,1.70 5043.01,1900.63,1.70 5043.14,1900.73,1.70"/>
    </edge>
    <edge id=":11793_6" function="internal">
        <lane id=":11793_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="10.18" shape="5043.14,1900.73,1.70 5045.53,1902.63,1.70 5046.78,1905.59,1.70 5046.76,1909.51,1.70"/>
    </edge>
    <edge id=":11793_4" function="internal">
        <lane id=":11793_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.76" length="9.03" shape="5043.60,1909.05,1.70 5043.60,1906.57,1.70 5042.81,1904.69,1.70 5041.22,1903.42,1.70 5038.83,1902.76,1.70"/>
    </edge>
    <edge id=":11793_5" function="internal">
        <lane id=":11793_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="14.22" shape="5043.60,1909.05,1.70 5044.70,1905.29,1.72 5046.72,1902.78,1.73 5049.66,1901.49,1.75 5053.52,1901.43,1.76"/>
    </edge>
    <edge id=":11807_0" function="internal">
        <lane id=":11807_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5074.68,2501.41,70.70 5074.06,2502.71,70.70 5073.32,2503.21,70.70 5072.47,2502.93,70.70 5071.52,2501.85,70.70"/>
    </edge>
    <edge id=":11912_0" function="internal">
        <lane id=":11912_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.84" length="17.19" shape="4787.34,2531.14,122.70 4784.04,2528.70,122.72 4780.59,2525.80,122.75 4777.39,2522.64,122.78 4774.85,2519.45,122.80"/>
    </edge>
    <edge id=":11912_1" function="internal">
        <lane id=":11912_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="5.66" shape="4787.34,2531.14,122.70 4783.29,2527.53,122.73 4783.22,2527.31,122.73"/>
    </edge>
    <edge id=":11912_6" function="internal">
        <lane id=":11912_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="11.98" shape="4783.22,2527.31,122.73 4782.21,2524.31,122.75 4784.09,2521.49,122.77 4788.94,2519.06,122.80"/>
    </edge>
    <edge id=":11912_2" function="internal">
        <lane id=":11912_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.37" length="9.38" shape="4790.01,2522.08,122.80 4787.43,2523.37,122.77 4786.43,2524.87,122.75 4787.00,2526.58,122.73 4789.16,2528.50,122.69"/>
    </edge>
    <edge id=":11912_3" function="internal">
        <lane id=":11912_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.05" length="16.64" shape="4790.01,2522.08,122.80 4784.98,2523.35,122.80 4780.78,2523.34,122.80 4777.40,2522.04,122.80 4774.85,2519.45,122.80"/>
    </edge>
    <edge id=":11912_4" function="internal">
        <lane id=":11912_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="12.38" shape="4777.52,2517.68,122.80 4779.32,2519.41,122.80 4781.82,2520.22,122.80 4785.03,2520.10,122.80 4788.94,2519.06,122.80"/>
    </edge>
    <edge id=":11912_5" function="internal">
        <lane id=":11912_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.42" length="15.97" shape="4777.52,2517.68,122.80 4779.92,2520.74,122.77 4782.83,2523.59,122.75 4785.99,2526.20,122.72 4789.16,2528.50,122.69"/>
    </edge>
    <edge id=":12461_0" function="internal">
        <lane id=":12461_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.74" shape="4980.29,1445.85,2.42 4971.84,1443.62,2.47"/>
    </edge>
    <edge id=":12461_1" function="internal">
        <lane id=":12461_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.07" length="7.79" shape="4976.81,1436.81,2.22 4977.36,1439.06,2.28 4978.26,1440.80,2.33 4979.51,1442.04,2.38 4981.11,1442.76,2.42"/>
    </edge>
    <edge id=":12461_2" function="internal">
        <lane id=":12461_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.66" length="10.72" shape="4976.81,1436.81,2.22 4976.97,1440.41,2.30 4976.20,1442.74,2.36 4974.49,1443.81,2.41 4971.84,1443.62,2.47"/>
    </edge>
    <edge id=":12461_3" function="internal">
        <lane id=":12461_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.74" shape="4972.66,1440.52,2.47 4981.11,1442.76,2.42"/>
    </edge>
    <edge id=":12943_0" function="internal">
        <lane id=":12943_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.79" shape="4468.51,1717.83,19.94 4466.32,1716.11,19.78"/>
    </edge>
    <edge id=":12943_1" function="internal">
        <lane id=":12943_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="0.82" shape="4469.32,1715.01,19.78 4469.13,1715.81,19.78"/>
    </edge>
    <edge id=":12943_2" function="internal">
        <lane id=":12943_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="3.85" shape="4469.13,1715.81,19.78 4468.99,1716.42,19.78 4468.37,1717.07,19.78 4467.48,1716.97,19.78 4466.32,1716.11,19.78"/>
    </edge>
    <edge id=":12952_0" function="internal">
        <lane id=":12952_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.95" length="8.82" shape="5340.68,2355.57,28.10 5339.91,2353.22,28.10 5338.84,2351.27,28.10 5337.46,2349.72,28.10 5335.77,2348.56,28.10"/>
    </edge>
    <edge id=":12952_1" function="internal">
        <lane id=":12952_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="3.15" shape="5340.68,2355.57,28.10 5340.36,2352.44,28.10"/>
    </edge>
    <edge id=":12952_6" function="internal">
        <lane id=":12952_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="9.22" shape="5340.36,2352.44,28.10 5340.35,2352.28,28.10 5341.06,2349.49,28.10 5342.83,2347.23,28.10 5345.64,2345.48,28.10"/>
    </edge>
    <edge id=":12952_2" function="internal">
        <lane id=":12952_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="7.88" shape="5346.95,2348.40,28.10 5345.16,2349.51,28.10 5344.03,2350.95,28.10 5343.58,2352.72,28.10 5343.79,2354.82,28.10"/>
    </edge>
    <edge id=":12952_3" function="internal">
        <lane id=":12952_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.36" length="11.57" shape="5346.95,2348.40,28.10 5343.94,2349.44,28.10 5341.07,2349.82,28.10 5338.35,2349.53,28.10 5335.77,2348.56,28.10"/>
    </edge>
    <edge id=":12952_4" function="internal">
        <lane id=":12952_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.80" length="8.69" shape="5337.24,2345.72,28.10 5339.13,2346.41,28.10 5341.16,2346.60,28.10 5343.33,2346.29,28.10 5345.64,2345.48,28.10"/>
    </edge>
    <edge id=":12952_5" function="internal">
        <lane id=":12952_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.50" length="11.56" shape="5337.24,2345.72,28.10 5339.52,2347.26,28.10 5341.37,2349.28,28.10 5342.79,2351.81,28.10 5343.79,2354.82,28.10"/>
    </edge>
    <edge id=":13018_0" function="internal">
        <lane id=":13018_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.80" length="7.46" shape="4636.11,1425.58,16.90 4634.14,1425.86,16.90 4632.59,1426.67,16.90 4631.46,1428.00,16.90 4630.73,1429.84,16.90"/>
    </edge>
    <edge id=":13018_1" function="internal">
        <lane id=":13018_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="2.19" shape="4636.11,1425.58,16.90 4633.96,1425.16,16.90"/>
    </edge>
    <edge id=":13018_4" function="internal">
        <lane id=":13018_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="8.72" shape="4633.96,1425.16,16.90 4633.61,1425.09,16.90 4632.12,1423.57,16.90 4631.63,1421.01,16.90 4632.14,1417.42,16.90"/>
    </edge>
    <edge id=":13018_2" function="internal">
        <lane id=":13018_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.52" shape="4627.62,1429.08,16.90 4628.66,1425.89,16.90 4629.88,1423.25,16.90 4631.10,1420.61,16.90 4632.14,1417.42,16.90"/>
    </edge>
    <edge id=":13018_3" function="internal">
        <lane id=":13018_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.45" length="11.73" shape="4627.62,1429.08,16.90 4628.76,1426.18,16.90 4630.55,1424.09,16.90 4632.99,1422.83,16.90 4636.07,1422.38,16.90"/>
    </edge>
    <edge id=":13054_0" function="internal">
        <lane id=":13054_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.00" length="9.61" shape="4878.99,2069.82,62.08 4877.00,2070.75,62.06 4875.29,2072.19,62.05 4873.83,2074.14,62.03 4872.64,2076.61,62.00"/>
    </edge>
    <edge id=":13054_1" function="internal">
        <lane id=":13054_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.09" length="12.55" shape="4878.99,2069.82,62.08 4875.72,2070.54,62.10 4872.84,2070.50,62.11 4870.01,2069.76,62.12 4866.90,2068.40,62.14"/>
    </edge>
    <edge id=":13054_2" function="internal">
        <lane id=":13054_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.60" length="10.21" shape="4868.30,2065.53,62.14 4871.02,2066.84,62.13 4873.06,2067.51,62.12 4875.15,2067.50,62.10 4878.02,2066.77,62.09"/>
    </edge>
    <edge id=":13054_3" function="internal">
        <lane id=":13054_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="3.61" shape="4868.30,2065.53,62.14 4871.30,2067.55,62.10"/>
    </edge>
    <edge id=":13054_6" function="internal">
        <lane id=":13054_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="9.72" shape="4871.30,2067.55,62.10 4873.02,2070.07,62.07 4873.47,2073.09,62.04 4872.64,2076.61,62.00"/>
    </edge>
    <edge id=":13054_4" function="internal">
        <lane id=":13054_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.49" shape="4869.66,2075.46,62.01 4870.18,2073.22,62.04 4869.90,2071.30,62.07 4868.80,2069.69,62.10 4866.90,2068.40,62.14"/>
    </edge>
    <edge id=":13054_5" function="internal">
        <lane id=":13054_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.53" length="12.47" shape="4869.66,2075.46,62.01 4871.18,2072.33,62.03 4873.08,2069.85,62.05 4875.36,2067.99,62.07 4878.02,2066.77,62.09"/>
    </edge>
    <edge id=":13180_0" function="internal">
        <lane id=":13180_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5261.92,1974.27,6.90 5262.61,1975.54,6.90 5262.58,1976.43,6.90 5261.85,1976.95,6.90 5260.42,1977.09,6.90"/>
    </edge>
    <edge id=":13396_0" function="internal">
        <lane id=":13396_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.71" length="10.25" shape="5188.87,2412.31,54.63 5186.56,2410.78,54.68 5184.43,2410.58,54.71 5182.47,2411.74,54.75 5180.69,2414.23,54.80"/>
    </edge>
    <edge id=":13396_1" function="internal">
        <lane id=":13396_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.72" length="16.14" shape="5188.87,2412.31,54.63 5185.30,2409.61,54.70 5181.64,2407.98,54.76 5177.89,2407.43,54.81 5174.06,2407.97,54.87"/>
    </edge>
    <edge id=":13396_2" function="internal">
        <lane id=":13396_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.83" shape="5188.87,2412.31,54.63 5176.01,2401.45,54.80"/>
    </edge>
    <edge id=":13396_3" function="internal">
        <lane id=":13396_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.21" length="3.93" shape="5188.87,2412.31,54.63 5186.38,2409.27,54.68"/>
    </edge>
    <edge id=":13396_16" function="internal">
        <lane id=":13396_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.21" length="11.83" shape="5186.38,2409.27,54.68 5185.97,2408.78,54.68 5185.28,2405.54,54.72 5186.80,2402.61,54.75 5190.54,2399.97,54.80"/>
    </edge>
    <edge id=":13396_4" function="internal">
        <lane id=":13396_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.51" length="9.11" shape="5192.00,2402.82,54.80 5189.84,2404.34,54.75 5188.96,2406.04,54.72 5189.36,2407.91,54.68 5191.04,2409.95,54.63"/>
    </edge>
    <edge id=":13396_5" function="internal">
        <lane id=":13396_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.93" length="16.26" shape="5192.00,2402.82,54.80 5188.69,2404.94,54.80 5185.56,2407.73,54.80 5182.83,2410.91,54.80 5180.69,2414.23,54.80"/>
    </edge>
    <edge id=":13396_6" function="internal">
        <lane id=":13396_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.70" shape="5192.00,2402.82,54.80 5188.00,2404.40,54.82 5183.17,2405.75,54.83 5178.27,2406.92,54.85 5174.06,2407.97,54.87"/>
    </edge>
    <edge id=":13396_7" function="internal">
        <lane id=":13396_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="17.02" shape="5192.00,2402.82,54.80 5187.80,2404.38,54.80 5183.73,2404.67,54.80 5179.80,2403.70,54.80 5176.01,2401.45,54.80"/>
    </edge>
    <edge id=":13396_8" function="internal">
        <lane id=":13396_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.02" length="13.38" shape="5177.97,2398.92,54.80 5180.94,2400.68,54.80 5184.03,2401.44,54.80 5187.23,2401.20,54.80 5190.54,2399.97,54.80"/>
    </edge>
    <edge id=":13396_9" function="internal">
        <lane id=":13396_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.11" shape="5177.97,2398.92,54.80 5191.04,2409.95,54.63"/>
    </edge>
    <edge id=":13396_10" function="internal">
        <lane id=":13396_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.98" length="4.80" shape="5177.97,2398.92,54.80 5181.03,2402.11,54.80 5181.17,2402.46,54.80"/>
    </edge>
    <edge id=":13396_11" function="internal">
        <lane id=":13396_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.84" length="3.92" shape="5177.97,2398.92,54.80 5180.57,2401.68,54.82 5180.58,2401.80,54.82"/>
    </edge>
    <edge id=":13396_17" function="internal">
        <lane id=":13396_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.98" length="12.34" shape="5181.17,2402.46,54.80 5182.50,2405.73,54.80 5182.39,2409.77,54.80 5180.69,2414.23,54.80"/>
    </edge>
    <edge id=":13396_18" function="internal">
        <lane id=":13396_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.84" length="10.22" shape="5180.58,2401.80,54.82 5180.78,2404.11,54.83 5178.61,2406.21,54.84 5174.06,2407.97,54.87"/>
    </edge>
    <edge id=":13396_12" function="internal">
        <lane id=":13396_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.34" length="9.66" shape="5177.87,2412.73,54.80 5178.99,2409.87,54.82 5178.73,2408.13,54.83 5177.09,2407.49,54.85 5174.06,2407.97,54.87"/>
    </edge>
    <edge id=":13396_13" function="internal">
        <lane id=":13396_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.44" length="12.59" shape="5177.87,2412.73,54.80 5179.15,2409.41,54.80 5179.26,2406.42,54.80 5178.22,2403.77,54.80 5176.01,2401.45,54.80"/>
    </edge>
    <edge id=":13396_14" function="internal">
        <lane id=":13396_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.31" length="18.16" shape="5177.87,2412.73,54.80 5180.22,2409.19,54.80 5183.42,2405.55,54.80 5187.01,2402.31,54.80 5190.54,2399.97,54.80"/>
    </edge>
    <edge id=":13396_15" function="internal">
        <lane id=":13396_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.36" length="16.43" shape="5177.87,2412.73,54.80 5180.69,2408.81,54.75 5183.82,2407.04,54.71 5187.27,2407.42,54.68 5191.04,2409.95,54.63"/>
    </edge>
    <edge id=":13441_0" function="internal">
        <lane id=":13441_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.34" shape="4862.83,2191.08,75.40 4854.28,2187.33,75.40"/>
    </edge>
    <edge id=":13441_1" function="internal">
        <lane id=":13441_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.23" shape="4855.62,2184.43,75.40 4864.08,2188.13,75.40"/>
    </edge>
    <edge id=":13441_2" function="internal">
        <lane id=":13441_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="8.06" shape="4857.33,2194.12,75.40 4857.45,2191.82,75.40 4856.98,2189.92,75.40 4855.92,2188.43,75.40 4854.28,2187.33,75.40"/>
    </edge>
    <edge id=":13441_3" function="internal">
        <lane id=":13441_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="10.78" shape="4857.33,2194.12,75.40 4858.26,2190.64,75.40 4859.70,2188.49,75.40 4861.63,2187.65,75.40 4864.08,2188.13,75.40"/>
    </edge>
    <edge id=":13445_0" function="internal">
        <lane id=":13445_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.69" shape="5439.83,2340.59,8.76 5440.19,2342.92,8.72 5441.21,2344.62,8.68 5442.88,2345.68,8.64 5445.21,2346.11,8.60"/>
    </edge>
    <edge id=":13445_1" function="internal">
        <lane id=":13445_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.72" length="10.16" shape="5435.29,2347.62,8.48 5438.11,2346.62,8.51 5440.13,2346.14,8.54 5442.21,2346.02,8.56 5445.21,2346.11,8.60"/>
    </edge>
    <edge id=":13459_0" function="internal">
        <lane id=":13459_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.72" shape="5030.38,2310.53,60.60 5032.12,2312.14,60.60 5033.98,2312.84,60.60 5035.96,2312.63,60.60 5038.05,2311.50,60.60"/>
    </edge>
    <edge id=":13459_1" function="internal">
        <lane id=":13459_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.49" shape="5030.38,2310.53,60.60 5032.29,2312.91,60.60 5033.57,2314.69,60.60 5034.70,2316.58,60.60 5036.11,2319.27,60.60"/>
    </edge>
    <edge id=":13480_0" function="internal">
        <lane id=":13480_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.68" shape="4544.45,2049.49,69.85 4543.32,2047.18,69.80 4542.63,2045.55,69.77 4542.04,2043.89,69.74 4541.21,2041.45,69.70"/>
    </edge>
    <edge id=":13480_1" function="internal">
        <lane id=":13480_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.44" length="8.03" shape="4544.45,2049.49,69.85 4544.03,2048.00,69.81 4544.13,2046.24,69.77 4544.75,2044.20,69.72 4545.90,2041.88,69.66"/>
    </edge>
    <edge id=":13499_0" function="internal">
        <lane id=":13499_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.11" length="10.04" shape="4538.33,2194.64,95.30 4536.84,2192.11,95.32 4535.04,2190.48,95.34 4532.93,2189.76,95.36 4530.49,2189.94,95.38"/>
    </edge>
    <edge id=":13499_1" function="internal">
        <lane id=":13499_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.29" length="14.95" shape="4538.33,2194.64,95.30 4537.18,2190.59,95.29 4537.73,2187.37,95.28 4539.96,2184.99,95.27 4543.89,2183.45,95.26"/>
    </edge>
    <edge id=":13499_2" function="internal">
        <lane id=":13499_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.62" length="9.06" shape="4544.62,2186.57,95.26 4542.24,2187.50,95.27 4540.89,2188.94,95.28 4540.56,2190.89,95.29 4541.25,2193.35,95.30"/>
    </edge>
    <edge id=":13499_3" function="internal">
        <lane id=":13499_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.52" shape="4544.62,2186.57,95.26 4530.49,2189.94,95.38"/>
    </edge>
    <edge id=":13499_4" function="internal">
        <lane id=":13499_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.54" shape="4529.74,2186.83,95.38 4543.89,2183.45,95.26"/>
    </edge>
    <edge id=":13499_5" function="internal">
        <lane id=":13499_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.70" length="3.83" shape="4529.74,2186.83,95.38 4533.38,2186.53,95.36 4533.55,2186.58,95.36"/>
    </edge>
    <edge id=":13499_6" function="internal">
        <lane id=":13499_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.70" length="10.71" shape="4533.55,2186.58,95.36 4536.51,2187.51,95.34 4539.13,2189.79,95.32 4541.25,2193.35,95.30"/>
    </edge>
    <edge id=":13525_0" function="internal">
        <lane id=":13525_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.91" shape="5001.77,2500.14,78.70 4993.80,2492.69,78.59"/>
    </edge>
    <edge id=":13525_1" function="internal">
        <lane id=":13525_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="3.99" shape="5001.66,2492.51,78.70 4999.70,2493.97,78.67 4998.21,2494.36,78.65"/>
    </edge>
    <edge id=":13525_2" function="internal">
        <lane id=":13525_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="4.90" shape="4998.21,2494.36,78.65 4997.73,2494.49,78.64 4995.77,2494.06,78.62 4993.80,2492.69,78.59"/>
    </edge>
    <edge id=":1353_0" function="internal">
        <lane id=":1353_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="9.03" shape="4811.33,1642.27,1.98 4808.85,1642.21,1.99 4806.95,1642.95,2.00 4805.63,1644.51,2.01 4804.88,1646.86,2.02"/>
    </edge>
    <edge id=":1353_1" function="internal">
        <lane id=":1353_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="14.20" shape="4811.33,1642.27,1.98 4807.62,1641.09,1.96 4805.18,1639.01,1.95 4804.01,1636.02,1.94 4804.11,1632.13,1.92"/>
    </edge>
    <edge id=":1353_2" function="internal">
        <lane id=":1353_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="9.03" shape="4807.26,1632.66,1.92 4807.20,1635.14,1.94 4807.95,1637.04,1.95 4809.50,1638.36,1.97 4811.86,1639.11,1.98"/>
    </edge>
    <edge id=":1353_3" function="internal">
        <lane id=":1353_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="4807.26,1632.66,1.92 4804.88,1646.86,2.02"/>
    </edge>
    <edge id=":1353_4" function="internal">
        <lane id=":1353_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="4801.72,1646.33,2.02 4804.11,1632.13,1.92"/>
    </edge>
    <edge id=":1353_5" function="internal">
        <lane id=":1353_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="4.07" shape="4801.72,1646.33,2.02 4802.90,1642.63,2.01 4803.02,1642.49,2.01"/>
    </edge>
    <edge id=":1353_6" function="internal">
        <lane id=":1353_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="10.13" shape="4803.02,1642.49,2.01 4804.98,1640.19,2.00 4807.97,1639.02,1.99 4811.86,1639.11,1.98"/>
    </edge>
    <edge id=":13692_0" function="internal">
        <lane id=":13692_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.59" length="9.16" shape="4876.95,2664.93,137.38 4878.75,2666.80,137.54 4879.36,2668.68,137.66 4878.77,2670.57,137.78 4877.00,2672.46,137.94"/>
    </edge>
    <edge id=":13692_1" function="internal">
        <lane id=":13692_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.67" length="3.10" shape="4875.00,2669.97,137.95 4875.59,2669.33,137.79 4875.78,2668.70,137.67 4875.58,2668.08,137.55 4874.98,2667.45,137.40"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="1.44" shape="5419.65,2602.91,17.73 5420.19,2601.57,17.73"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="3.23" shape="5420.19,2601.57,17.73 5420.89,2601.02,17.73 5421.75,2601.25,17.73 5422.78,2602.26,17.73"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.34" shape="5422.47,2598.95,17.80 5422.46,2599.94,17.78 5422.49,2600.62,17.76 5422.58,2601.29,17.75 5422.78,2602.26,17.73"/>
    </edge>
    <edge id=":14035_0" function="internal">
        <lane id=":14035_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4555.30,2399.22,162.50 4556.25,2400.30,162.50 4556.44,2401.18,162.50 4555.85,2401.85,162.50 4554.48,2402.32,162.50"/>
    </edge>
    <edge id=":14056_0" function="internal">
        <lane id=":14056_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.01" length="9.86" shape="4676.12,1618.02,4.80 4673.52,1618.14,4.79 4671.47,1619.07,4.77 4669.99,1620.81,4.76 4669.07,1623.37,4.74"/>
    </edge>
    <edge id=":14056_1" function="internal">
        <lane id=":14056_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.77" shape="4676.12,1618.02,4.80 4661.45,1616.35,4.80"/>
    </edge>
    <edge id=":14056_2" function="internal">
        <lane id=":14056_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="4.18" shape="4676.12,1618.02,4.80 4672.33,1617.08,4.85 4672.11,1616.92,4.85"/>
    </edge>
    <edge id=":14056_12" function="internal">
        <lane id=":14056_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="10.07" shape="4672.11,1616.92,4.85 4669.76,1615.16,4.89 4668.41,1612.24,4.93 4668.29,1608.33,4.99"/>
    </edge>
    <edge id=":14056_3" function="internal">
        <lane id=":14056_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="9.04" shape="4671.47,1608.68,4.99 4671.55,1611.16,4.93 4672.40,1613.02,4.89 4674.03,1614.24,4.85 4676.44,1614.83,4.80"/>
    </edge>
    <edge id=":14056_4" function="internal">
        <lane id=":14056_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.89" shape="4671.47,1608.68,4.99 4671.01,1612.39,4.93 4670.46,1616.05,4.87 4669.81,1619.71,4.81 4669.07,1623.37,4.74"/>
    </edge>
    <edge id=":14056_5" function="internal">
        <lane id=":14056_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="14.44" shape="4671.47,1608.68,4.99 4670.48,1612.47,4.94 4668.48,1615.01,4.89 4665.47,1616.31,4.85 4661.45,1616.35,4.80"/>
    </edge>
    <edge id=":14056_6" function="internal">
        <lane id=":14056_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="9.23" shape="4661.85,1613.18,4.80 4664.44,1613.15,4.85 4666.37,1612.34,4.89 4667.66,1610.73,4.94 4668.29,1608.33,4.99"/>
    </edge>
    <edge id=":14056_7" function="internal">
        <lane id=":14056_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.68" shape="4661.85,1613.18,4.80 4676.44,1614.83,4.80"/>
    </edge>
    <edge id=":14056_8" function="internal">
        <lane id=":14056_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="4.03" shape="4661.85,1613.18,4.80 4665.74,1614.25,4.78"/>
    </edge>
    <edge id=":14056_13" function="internal">
        <lane id=":14056_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="10.50" shape="4665.74,1614.25,4.78 4668.24,1616.31,4.77 4669.35,1619.35,4.76 4669.07,1623.37,4.74"/>
    </edge>
    <edge id=":14056_9" function="internal">
        <lane id=":14056_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.70" length="9.04" shape="4665.94,1622.69,4.74 4666.11,1620.19,4.76 4665.42,1618.30,4.77 4663.87,1617.02,4.78 4661.45,1616.35,4.80"/>
    </edge>
    <edge id=":14056_10" function="internal">
        <lane id=":14056_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.56" shape="4665.94,1622.69,4.74 4666.67,1619.08,4.81 4667.30,1615.54,4.87 4667.84,1611.98,4.92 4668.29,1608.33,4.99"/>
    </edge>
    <edge id=":14056_11" function="internal">
        <lane id=":14056_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.61" length="14.61" shape="4665.94,1622.69,4.74 4667.30,1618.93,4.76 4669.50,1616.37,4.77 4672.55,1615.00,4.79 4676.44,1614.83,4.80"/>
    </edge>
    <edge id=":14222_0" function="internal">
        <lane id=":14222_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.50" length="9.12" shape="4734.61,2304.89,101.24 4732.34,2303.51,101.28 4730.44,2303.39,101.31 4728.91,2304.52,101.34 4727.74,2306.90,101.38"/>
    </edge>
    <edge id=":14222_1" function="internal">
        <lane id=":14222_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.86" shape="4734.61,2304.89,101.24 4723.12,2295.46,101.18"/>
    </edge>
    <edge id=":14222_2" function="internal">
        <lane id=":14222_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.85" shape="4725.15,2292.99,101.17 4736.64,2302.41,101.24"/>
    </edge>
    <edge id=":14222_3" function="internal">
        <lane id=":14222_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.11" length="3.62" shape="4725.15,2292.99,101.17 4727.42,2295.60,101.22 4727.48,2295.75,101.22"/>
    </edge>
    <edge id=":14222_6" function="internal">
        <lane id=":14222_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.11" length="11.46" shape="4727.48,2295.75,101.22 4728.61,2298.78,101.27 4728.71,2302.55,101.32 4727.74,2306.90,101.38"/>
    </edge>
    <edge id=":14222_4" function="internal">
        <lane id=":14222_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.58" length="11.24" shape="4724.70,2305.91,101.37 4725.48,2302.55,101.31 4725.48,2299.69,101.26 4724.69,2297.33,101.22 4723.12,2295.46,101.18"/>
    </edge>
    <edge id=":14222_5" function="internal">
        <lane id=":14222_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.20" length="15.85" shape="4724.70,2305.91,101.37 4726.73,2301.76,101.33 4729.39,2299.80,101.31 4732.69,2300.02,101.28 4736.64,2302.41,101.24"/>
    </edge>
    <edge id=":14330_0" function="internal">
        <lane id=":14330_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.63" length="9.05" shape="4640.64,1548.63,6.30 4638.11,1548.41,6.31 4636.25,1549.10,6.32 4635.07,1550.69,6.34 4634.56,1553.18,6.35"/>
    </edge>
    <edge id=":14330_1" function="internal">
        <lane id=":14330_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.49" shape="4640.64,1548.63,6.30 4626.52,1545.36,6.30"/>
    </edge>
    <edge id=":14330_2" function="internal">
        <lane id=":14330_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.50" shape="4627.24,1542.24,6.30 4641.37,1545.51,6.30"/>
    </edge>
    <edge id=":14330_3" function="internal">
        <lane id=":14330_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.68" length="3.82" shape="4627.24,1542.24,6.30 4630.64,1543.61,6.31 4630.76,1543.72,6.31"/>
    </edge>
    <edge id=":14330_6" function="internal">
        <lane id=":14330_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.68" length="10.68" shape="4630.76,1543.72,6.31 4632.99,1545.88,6.32 4634.30,1549.08,6.34 4634.56,1553.18,6.35"/>
    </edge>
    <edge id=":14330_4" function="internal">
        <lane id=":14330_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.09" length="9.96" shape="4631.36,1553.00,6.35 4631.20,1550.11,6.33 4630.34,1547.87,6.32 4628.78,1546.29,6.31 4626.52,1545.36,6.30"/>
    </edge>
    <edge id=":14330_5" function="internal">
        <lane id=":14330_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.30" length="14.88" shape="4631.36,1553.00,6.35 4632.20,1548.90,6.34 4634.14,1546.29,6.32 4637.20,1545.16,6.31 4641.37,1545.51,6.30"/>
    </edge>
    <edge id=":14365_0" function="internal">
        <lane id=":14365_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.65" length="9.05" shape="5038.64,2397.41,66.10 5040.23,2399.38,66.12 5042.01,2400.27,66.15 5043.99,2400.07,66.17 5046.17,2398.79,66.20"/>
    </edge>
    <edge id=":14365_1" function="internal">
        <lane id=":14365_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="10.00" shape="5035.28,2408.17,66.20 5036.77,2406.25,66.17 5037.37,2404.08,66.15 5037.07,2401.68,66.12 5035.88,2399.03,66.09"/>
    </edge>
    <edge id=":14365_2" function="internal">
        <lane id=":14365_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.38" shape="5035.28,2408.17,66.20 5046.17,2398.79,66.20"/>
    </edge>
    <edge id=":14435_0" function="internal">
        <lane id=":14435_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.71" shape="4873.02,2507.72,100.25 4870.44,2504.85,100.24 4867.91,2501.75,100.22 4865.56,2498.52,100.21 4863.49,2495.26,100.20"/>
    </edge>
    <edge id=":14435_1" function="internal">
        <lane id=":14435_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.21" length="4.73" shape="4873.02,2507.72,100.25 4870.39,2504.00,100.23 4870.36,2503.83,100.23"/>
    </edge>
    <edge id=":14435_6" function="internal">
        <lane id=":14435_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.21" length="10.99" shape="4870.36,2503.83,100.23 4869.93,2500.73,100.22 4871.63,2497.90,100.21 4875.51,2495.52,100.20"/>
    </edge>
    <edge id=":14435_2" function="internal">
        <lane id=":14435_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.51" length="9.11" shape="4876.79,2498.45,100.20 4874.54,2499.83,100.21 4873.55,2501.47,100.22 4873.82,2503.37,100.23 4875.35,2505.52,100.25"/>
    </edge>
    <edge id=":14435_3" function="internal">
        <lane id=":14435_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.68" length="15.20" shape="4876.79,2498.45,100.20 4872.53,2499.75,100.20 4868.89,2499.65,100.20 4865.88,2498.15,100.20 4863.49,2495.26,100.20"/>
    </edge>
    <edge id=":14435_4" function="internal">
        <lane id=":14435_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.09" length="10.46" shape="4866.27,2493.66,100.20 4867.86,2495.54,100.20 4869.94,2496.48,100.20 4872.49,2496.47,100.20 4875.51,2495.52,100.20"/>
    </edge>
    <edge id=":14435_5" function="internal">
        <lane id=":14435_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.97" shape="4866.27,2493.66,100.20 4868.26,2496.83,100.21 4870.46,2499.85,100.22 4872.83,2502.74,100.24 4875.35,2505.52,100.25"/>
    </edge>
    <edge id=":146_0" function="internal">
        <lane id=":146_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4968.55,2497.42,83.90 4968.84,2498.84,83.90 4968.56,2499.69,83.90 4967.71,2499.97,83.90 4966.29,2499.70,83.90"/>
    </edge>
    <edge id=":14809_0" function="internal">
        <lane id=":14809_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.76" length="9.03" shape="5102.06,2513.13,69.40 5100.14,2511.56,69.43 5098.19,2510.98,69.45 5096.20,2511.41,69.47 5094.17,2512.84,69.50"/>
    </edge>
    <edge id=":14809_1" function="internal">
        <lane id=":14809_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.81" length="9.13" shape="5104.61,2502.93,69.32 5103.09,2504.87,69.34 5102.55,2506.86,69.36 5103.00,2508.89,69.38 5104.42,2510.97,69.40"/>
    </edge>
    <edge id=":14809_2" function="internal">
        <lane id=":14809_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.39" shape="5104.61,2502.93,69.32 5094.17,2512.84,69.50"/>
    </edge>
    <edge id=":15020_0" function="internal">
        <lane id=":15020_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4892.75,1584.76,2.20 4893.75,1583.72,2.20 4894.60,1583.47,2.20 4895.32,1584.00,2.20 4895.89,1585.32,2.20"/>
    </edge>
    <edge id=":15148_0" function="internal">
        <lane id=":15148_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.88" length="8.36" shape="4895.43,1423.28,2.47 4893.18,1422.98,2.42 4891.27,1423.38,2.38 4889.69,1424.49,2.34 4888.45,1426.30,2.30"/>
    </edge>
    <edge id=":15148_1" function="internal">
        <lane id=":15148_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="12.91" shape="4895.43,1423.28,2.47 4892.23,1421.91,2.42 4890.09,1419.85,2.38 4889.02,1417.07,2.35 4889.01,1413.59,2.30"/>
    </edge>
    <edge id=":15148_2" function="internal">
        <lane id=":15148_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="8.22" shape="4892.18,1414.02,2.30 4892.19,1416.24,2.35 4892.87,1418.00,2.38 4894.23,1419.32,2.42 4896.27,1420.19,2.47"/>
    </edge>
    <edge id=":15148_3" function="internal">
        <lane id=":15148_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.90" shape="4892.18,1414.02,2.30 4891.63,1417.40,2.30 4890.89,1420.34,2.30 4889.87,1423.19,2.30 4888.45,1426.30,2.30"/>
    </edge>
    <edge id=":15148_4" function="internal">
        <lane id=":15148_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.87" length="11.87" shape="4885.58,1424.88,2.30 4886.96,1421.92,2.30 4887.87,1419.41,2.30 4888.50,1416.81,2.30 4889.01,1413.59,2.30"/>
    </edge>
    <edge id=":15148_5" function="internal">
        <lane id=":15148_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.51" length="3.55" shape="4885.58,1424.88,2.30 4887.49,1422.08,2.34 4887.62,1421.98,2.35"/>
    </edge>
    <edge id=":15148_6" function="internal">
        <lane id=":15148_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.51" length="9.26" shape="4887.62,1421.98,2.35 4889.91,1420.36,2.38 4892.83,1419.73,2.42 4896.27,1420.19,2.47"/>
    </edge>
    <edge id=":15257_0" function="internal">
        <lane id=":15257_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.40" length="9.30" shape="5314.08,2469.59,42.11 5313.10,2466.95,42.19 5311.71,2465.77,42.24 5309.91,2466.05,42.28 5307.69,2467.81,42.36"/>
    </edge>
    <edge id=":15257_1" function="internal">
        <lane id=":15257_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.62" shape="5314.08,2469.59,42.11 5310.58,2454.37,42.39"/>
    </edge>
    <edge id=":15257_2" function="internal">
        <lane id=":15257_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.63" shape="5313.70,2453.65,42.39 5317.20,2468.88,42.11"/>
    </edge>
    <edge id=":15257_3" function="internal">
        <lane id=":15257_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.75" length="3.53" shape="5313.70,2453.65,42.39 5313.88,2456.96,42.38 5313.82,2457.17,42.38"/>
    </edge>
    <edge id=":15257_6" function="internal">
        <lane id=":15257_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.75" length="12.46" shape="5313.82,2457.17,42.38 5312.94,2460.42,42.37 5310.88,2464.03,42.37 5307.69,2467.81,42.36"/>
    </edge>
    <edge id=":15257_4" function="internal">
        <lane id=":15257_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.27" length="12.81" shape="5305.40,2465.58,42.35 5308.08,2462.46,42.37 5309.83,2459.55,42.37 5310.67,2456.85,42.38 5310.58,2454.37,42.39"/>
    </edge>
    <edge id=":15257_5" function="internal">
        <lane id=":15257_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="17.18" shape="5305.40,2465.58,42.35 5309.49,2462.34,42.28 5312.82,2461.81,42.23 5315.39,2463.99,42.19 5317.20,2468.88,42.11"/>
    </edge>
    <edge id=":15335_0" function="internal">
        <lane id=":15335_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.72" length="9.04" shape="5025.96,2330.26,64.80 5024.17,2328.52,64.80 5022.27,2327.82,64.80 5020.28,2328.15,64.80 5018.19,2329.52,64.80"/>
    </edge>
    <edge id=":15335_1" function="internal">
        <lane id=":15335_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.25" shape="5025.96,2330.26,64.80 5023.77,2327.36,64.80 5021.75,2324.51,64.80 5019.81,2321.60,64.80 5017.90,2318.52,64.80"/>
    </edge>
    <edge id=":15335_2" function="internal">
        <lane id=":15335_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.06" length="9.67" shape="5016.07,2327.12,64.80 5017.90,2325.07,64.80 5018.82,2322.95,64.80 5018.82,2320.77,64.80 5017.90,2318.52,64.80"/>
    </edge>
    <edge id=":1575_0" function="internal">
        <lane id=":1575_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.38" shape="4601.93,1969.84,72.05 4602.24,1969.62,72.09"/>
    </edge>
    <edge id=":1575_1" function="internal">
        <lane id=":1575_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" shape="4599.94,1967.27,72.08 4599.99,1967.25,72.07 4600.03,1967.24,72.07 4600.06,1967.23,72.06 4600.11,1967.20,72.05"/>
    </edge>
    <edge id=":15780_0" function="internal">
        <lane id=":15780_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.35" shape="4925.53,2379.39,82.60 4913.94,2389.38,83.82"/>
    </edge>
    <edge id=":15780_1" function="internal">
        <lane id=":15780_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.56" length="4.77" shape="4925.53,2379.39,82.60 4922.52,2381.75,82.60 4921.60,2381.98,82.60"/>
    </edge>
    <edge id=":15780_6" function="internal">
        <lane id=":15780_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.56" length="10.17" shape="4921.60,2381.98,82.60 4919.31,2382.55,82.60 4915.89,2381.79,82.60 4912.27,2379.46,82.60"/>
    </edge>
    <edge id=":15780_2" function="internal">
        <lane id=":15780_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.95" length="9.97" shape="4914.32,2377.00,82.67 4916.79,2378.62,82.65 4919.09,2379.19,82.63 4921.22,2378.72,82.62 4923.18,2377.22,82.60"/>
    </edge>
    <edge id=":15780_3" function="internal">
        <lane id=":15780_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.95" length="12.44" shape="4914.32,2377.00,82.67 4913.94,2389.38,83.82"/>
    </edge>
    <edge id=":15780_4" function="internal">
        <lane id=":15780_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.33" length="7.41" shape="4912.10,2386.77,83.82 4912.27,2379.46,82.60"/>
    </edge>
    <edge id=":15780_5" function="internal">
        <lane id=":15780_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.68" shape="4912.10,2386.77,83.82 4923.18,2377.22,82.60"/>
    </edge>
    <edge id=":15875_0" function="internal">
        <lane id=":15875_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.94" shape="4905.46,2297.02,75.52 4903.70,2295.32,75.49 4901.81,2294.59,75.46 4899.80,2294.82,75.43 4897.66,2296.00,75.40"/>
    </edge>
    <edge id=":15875_1" function="internal">
        <lane id=":15875_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="14.04" shape="4905.46,2297.02,75.52 4903.54,2293.69,75.49 4903.14,2290.53,75.46 4904.24,2287.55,75.43 4906.84,2284.73,75.40"/>
    </edge>
    <edge id=":15875_2" function="internal">
        <lane id=":15875_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.95" shape="4908.86,2287.22,75.40 4907.20,2289.01,75.43 4906.50,2290.91,75.46 4906.76,2292.93,75.49 4907.98,2295.05,75.52"/>
    </edge>
    <edge id=":15875_3" function="internal">
        <lane id=":15875_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.23" shape="4908.86,2287.22,75.40 4897.66,2296.00,75.40"/>
    </edge>
    <edge id=":15875_4" function="internal">
        <lane id=":15875_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.13" shape="4895.73,2293.45,75.40 4906.84,2284.73,75.40"/>
    </edge>
    <edge id=":15875_5" function="internal">
        <lane id=":15875_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="3.84" shape="4895.73,2293.45,75.40 4899.09,2291.59,75.43"/>
    </edge>
    <edge id=":15875_6" function="internal">
        <lane id=":15875_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="10.20" shape="4899.09,2291.59,75.43 4902.25,2291.23,75.46 4905.21,2292.39,75.49 4907.98,2295.05,75.52"/>
    </edge>
    <edge id=":16117_0" function="internal">
        <lane id=":16117_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.43" length="10.02" shape="4677.47,2305.78,114.81 4674.18,2304.46,114.82 4671.99,2304.45,114.82 4670.92,2305.75,114.83 4670.94,2308.35,114.83"/>
    </edge>
    <edge id=":16117_1" function="internal">
        <lane id=":16117_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.27" shape="4677.47,2305.78,114.81 4674.26,2304.07,114.78 4671.24,2302.30,114.76 4668.32,2300.38,114.73 4665.40,2298.21,114.70"/>
    </edge>
    <edge id=":16117_2" function="internal">
        <lane id=":16117_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.65" shape="4667.38,2295.70,114.70 4670.21,2297.81,114.73 4672.96,2299.62,114.75 4675.80,2301.27,114.78 4678.93,2302.93,114.81"/>
    </edge>
    <edge id=":16117_3" function="internal">
        <lane id=":16117_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="2.91" shape="4667.38,2295.70,114.70 4669.20,2297.96,114.73"/>
    </edge>
    <edge id=":16117_6" function="internal">
        <lane id=":16117_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="10.63" shape="4669.20,2297.96,114.73 4669.47,2298.29,114.73 4670.30,2301.34,114.76 4670.57,2304.73,114.80 4670.94,2308.35,114.83"/>
    </edge>
    <edge id=":16117_4" function="internal">
        <lane id=":16117_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.75" length="10.15" shape="4667.56,2307.62,114.89 4667.40,2304.57,114.83 4667.59,2302.26,114.79 4667.22,2300.28,114.75 4665.40,2298.21,114.70"/>
    </edge>
    <edge id=":16117_5" function="internal">
        <lane id=":16117_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.13" length="17.62" shape="4667.56,2307.62,114.89 4667.50,2302.99,114.87 4669.38,2300.66,114.86 4673.18,2300.64,114.84 4678.93,2302.93,114.81"/>
    </edge>
    <edge id=":16315_0" function="internal">
        <lane id=":16315_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4945.03,2207.52,66.40 4943.60,2207.33,66.40 4942.88,2206.79,66.40 4942.89,2205.89,66.40 4943.61,2204.64,66.40"/>
    </edge>
    <edge id=":16376_0" function="internal">
        <lane id=":16376_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4484.24,2227.18,106.60 4482.84,2226.85,106.60 4482.18,2226.24,106.60 4482.28,2225.35,106.60 4483.12,2224.18,106.60"/>
    </edge>
    <edge id=":16504_0" function="internal">
        <lane id=":16504_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5268.74,2326.64,38.60 5268.76,2328.08,38.60 5268.32,2328.86,38.60 5267.43,2328.98,38.60 5266.10,2328.44,38.60"/>
    </edge>
    <edge id=":16925_0" function="internal">
        <lane id=":16925_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.59" shape="4596.74,1539.97,8.50 4595.41,1553.50,8.53"/>
    </edge>
    <edge id=":16925_1" function="internal">
        <lane id=":16925_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.25" length="3.71" shape="4596.74,1539.97,8.50 4595.81,1543.57,8.50"/>
    </edge>
    <edge id=":16925_6" function="internal">
        <lane id=":16925_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.25" length="10.29" shape="4595.81,1543.57,8.50 4593.83,1545.85,8.50 4590.80,1546.80,8.50 4586.72,1546.44,8.50"/>
    </edge>
    <edge id=":16925_2" function="internal">
        <lane id=":16925_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.64" length="8.82" shape="4587.42,1543.31,8.50 4589.93,1543.52,8.50 4591.80,1542.89,8.50 4593.03,1541.41,8.50 4593.61,1539.08,8.50"/>
    </edge>
    <edge id=":16925_3" function="internal">
        <lane id=":16925_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.59" length="14.41" shape="4587.42,1543.31,8.50 4591.23,1544.69,8.51 4593.83,1546.84,8.51 4595.22,1549.78,8.52 4595.41,1553.50,8.53"/>
    </edge>
    <edge id=":16925_4" function="internal">
        <lane id=":16925_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.99" length="9.68" shape="4592.23,1553.18,8.53 4592.09,1550.73,8.52 4591.12,1548.80,8.51 4589.34,1547.36,8.51 4586.72,1546.44,8.50"/>
    </edge>
    <edge id=":16925_5" function="internal">
        <lane id=":16925_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.16" shape="4592.23,1553.18,8.53 4593.61,1539.08,8.50"/>
    </edge>
    <edge id=":17002_0" function="internal">
        <lane id=":17002_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.74" length="10.10" shape="4499.93,1605.09,15.00 4498.55,1602.43,15.05 4497.73,1600.54,15.08 4497.25,1598.53,15.12 4496.85,1595.58,15.17"/>
    </edge>
    <edge id=":17002_1" function="internal">
        <lane id=":17002_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.49" length="8.73" shape="4499.93,1605.09,15.00 4498.78,1602.31,14.98 4498.61,1600.21,14.97 4499.44,1598.78,14.96 4501.25,1598.02,14.94"/>
    </edge>
    <edge id=":17002_2" function="internal">
        <lane id=":17002_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.65" length="8.55" shape="4501.83,1601.17,14.94 4499.94,1601.11,14.99 4498.47,1600.16,15.04 4497.45,1598.31,15.09 4496.85,1595.58,15.17"/>
    </edge>
    <edge id=":17065_0" function="internal">
        <lane id=":17065_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4811.22,1971.23,33.30 4812.65,1971.04,33.30 4813.48,1971.37,33.30 4813.71,1972.24,33.30 4813.34,1973.63,33.30"/>
    </edge>
    <edge id=":17518_0" function="internal">
        <lane id=":17518_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.88" length="5.84" shape="4586.96,2106.19,73.15 4585.47,2105.89,73.13 4584.07,2105.98,73.11 4582.75,2106.46,73.09 4581.51,2107.32,73.06"/>
    </edge>
    <edge id=":17615_0" function="internal">
        <lane id=":17615_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.56" length="9.07" shape="5189.80,2577.42,67.40 5188.32,2575.30,67.43 5186.62,2574.36,67.45 5184.69,2574.60,67.47 5182.53,2576.02,67.49"/>
    </edge>
    <edge id=":17615_1" function="internal">
        <lane id=":17615_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.62" shape="5189.80,2577.42,67.40 5183.24,2564.35,67.40"/>
    </edge>
    <edge id=":17615_2" function="internal">
        <lane id=":17615_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.61" shape="5186.10,2562.92,67.40 5192.66,2575.98,67.40"/>
    </edge>
    <edge id=":17615_3" function="internal">
        <lane id=":17615_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.86" length="3.71" shape="5186.10,2562.92,67.40 5187.17,2566.32,67.42 5187.16,2566.47,67.42"/>
    </edge>
    <edge id=":17615_6" function="internal">
        <lane id=":17615_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.86" length="11.01" shape="5187.16,2566.47,67.42 5186.93,2569.63,67.44 5185.38,2572.87,67.47 5182.53,2576.02,67.49"/>
    </edge>
    <edge id=":17615_4" function="internal">
        <lane id=":17615_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="11.48" shape="5180.40,2573.59,67.50 5183.01,2572.29,67.47 5184.36,2570.32,67.45 5184.44,2567.68,67.43 5183.24,2564.35,67.40"/>
    </edge>
    <edge id=":17615_5" function="internal">
        <lane id=":17615_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.58" length="13.57" shape="5180.40,2573.59,67.50 5184.77,2572.67,67.47 5188.28,2572.77,67.44 5190.90,2573.87,67.42 5192.66,2575.98,67.40"/>
    </edge>
    <edge id=":17787_0" function="internal">
        <lane id=":17787_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4829.65,1956.45,31.70 4828.21,1956.50,31.70 4827.42,1956.08,31.70 4827.28,1955.20,31.70 4827.79,1953.85,31.70"/>
    </edge>
    <edge id=":18516_0" function="internal">
        <lane id=":18516_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.85" shape="5234.64,2282.16,40.80 5233.01,2280.38,40.80 5231.19,2279.52,40.80 5229.18,2279.59,40.80 5226.98,2280.60,40.80"/>
    </edge>
    <edge id=":18516_1" function="internal">
        <lane id=":18516_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="13.79" shape="5234.64,2282.16,40.80 5232.95,2278.78,40.80 5232.61,2275.60,40.80 5233.61,2272.61,40.80 5235.97,2269.82,40.80"/>
    </edge>
    <edge id=":18516_2" function="internal">
        <lane id=":18516_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="9.09" shape="5238.10,2272.22,40.80 5236.56,2274.04,40.80 5235.91,2276.01,40.80 5236.15,2278.12,40.80 5237.28,2280.36,40.80"/>
    </edge>
    <edge id=":18516_3" function="internal">
        <lane id=":18516_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.93" shape="5238.10,2272.22,40.80 5235.37,2274.55,40.80 5232.72,2276.64,40.80 5229.97,2278.62,40.80 5226.98,2280.60,40.80"/>
    </edge>
    <edge id=":18516_4" function="internal">
        <lane id=":18516_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.43" shape="5225.26,2277.90,40.80 5228.18,2275.97,40.80 5230.79,2274.10,40.80 5233.31,2272.11,40.80 5235.97,2269.82,40.80"/>
    </edge>
    <edge id=":18516_5" function="internal">
        <lane id=":18516_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="3.80" shape="5225.26,2277.90,40.80 5228.71,2276.32,40.80"/>
    </edge>
    <edge id=":18516_6" function="internal">
        <lane id=":18516_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="10.11" shape="5228.71,2276.32,40.80 5231.87,2276.21,40.80 5234.73,2277.55,40.80 5237.28,2280.36,40.80"/>
    </edge>
    <edge id=":18700_0" function="internal">
        <lane id=":18700_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.59" length="8.52" shape="4447.51,2403.45,158.65 4445.13,2403.33,158.50 4443.47,2402.47,158.39 4442.51,2400.85,158.27 4442.26,2398.49,158.12"/>
    </edge>
    <edge id=":18700_1" function="internal">
        <lane id=":18700_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.66" length="2.88" shape="4445.46,2398.61,158.13 4445.54,2399.40,158.27 4445.86,2399.94,158.39 4446.41,2400.22,158.51 4447.21,2400.26,158.66"/>
    </edge>
    <edge id=":18739_0" function="internal">
        <lane id=":18739_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.35" length="12.09" shape="4478.39,2280.43,130.50 4475.11,2280.95,130.47 4472.42,2281.62,130.44 4469.95,2282.78,130.41 4467.32,2284.73,130.38"/>
    </edge>
    <edge id=":18739_1" function="internal">
        <lane id=":18739_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.28" length="15.02" shape="4478.39,2280.43,130.50 4474.15,2280.45,130.50 4471.20,2279.05,130.50 4469.53,2276.24,130.50 4469.16,2272.01,130.50"/>
    </edge>
    <edge id=":18739_2" function="internal">
        <lane id=":18739_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.61" length="9.06" shape="4472.36,2272.19,130.50 4472.58,2274.74,130.50 4473.58,2276.43,130.50 4475.36,2277.27,130.50 4477.92,2277.26,130.50"/>
    </edge>
    <edge id=":18739_3" function="internal">
        <lane id=":18739_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.15" length="3.29" shape="4472.36,2272.19,130.50 4471.95,2275.45,130.47"/>
    </edge>
    <edge id=":18739_6" function="internal">
        <lane id=":18739_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.15" length="10.57" shape="4471.95,2275.45,130.47 4471.86,2276.19,130.47 4470.86,2279.62,130.43 4469.35,2282.46,130.41 4467.32,2284.73,130.38"/>
    </edge>
    <edge id=":18739_4" function="internal">
        <lane id=":18739_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.67" length="11.31" shape="4465.23,2282.31,130.38 4466.80,2280.52,130.40 4467.98,2278.20,130.43 4468.76,2275.37,130.46 4469.16,2272.01,130.50"/>
    </edge>
    <edge id=":18739_5" function="internal">
        <lane id=":18739_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.79" length="13.86" shape="4465.23,2282.31,130.38 4468.11,2280.24,130.41 4471.14,2278.83,130.44 4474.38,2277.90,130.47 4477.92,2277.26,130.50"/>
    </edge>
    <edge id=":18850_0" function="internal">
        <lane id=":18850_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4950.26,2525.53,90.80 4949.76,2524.18,90.80 4949.90,2523.29,90.80 4950.69,2522.88,90.80 4952.14,2522.93,90.80"/>
    </edge>
    <edge id=":1917_0" function="internal">
        <lane id=":1917_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.44" shape="4638.51,1579.26,6.36 4624.14,1577.92,6.50"/>
    </edge>
    <edge id=":1917_1" function="internal">
        <lane id=":1917_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.46" length="4.04" shape="4638.51,1579.26,6.36 4634.77,1578.37,6.39 4634.62,1578.25,6.39"/>
    </edge>
    <edge id=":1917_6" function="internal">
        <lane id=":1917_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.46" length="10.22" shape="4634.62,1578.25,6.39 4632.18,1576.46,6.41 4630.72,1573.55,6.43 4630.40,1569.62,6.45"/>
    </edge>
    <edge id=":1917_2" function="internal">
        <lane id=":1917_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.83" length="9.21" shape="4633.60,1569.81,6.45 4633.80,1572.36,6.43 4634.73,1574.26,6.41 4636.40,1575.49,6.39 4638.79,1576.07,6.36"/>
    </edge>
    <edge id=":1917_3" function="internal">
        <lane id=":1917_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.38" length="14.34" shape="4633.60,1569.81,6.45 4632.81,1573.68,6.47 4630.97,1576.32,6.48 4628.08,1577.74,6.49 4624.14,1577.92,6.50"/>
    </edge>
    <edge id=":1917_4" function="internal">
        <lane id=":1917_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.74" length="9.04" shape="4624.44,1574.74,6.50 4626.93,1574.62,6.49 4628.75,1573.73,6.48 4629.91,1572.06,6.47 4630.40,1569.62,6.45"/>
    </edge>
    <edge id=":1917_5" function="internal">
        <lane id=":1917_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.42" shape="4624.44,1574.74,6.50 4638.79,1576.07,6.36"/>
    </edge>
    <edge id=":19265_0" function="internal">
        <lane id=":19265_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="9.56" shape="4782.39,2215.96,85.20 4780.84,2218.28,85.20 4780.39,2220.43,85.20 4781.01,2222.41,85.20 4782.72,2224.24,85.20"/>
    </edge>
    <edge id=":19265_1" function="internal">
        <lane id=":19265_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.52" shape="4782.39,2215.96,85.20 4779.80,2218.79,85.20 4777.02,2221.56,85.20 4774.15,2224.24,85.20 4771.28,2226.78,85.20"/>
    </edge>
    <edge id=":19265_2" function="internal">
        <lane id=":19265_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.94" length="3.81" shape="4782.39,2215.96,85.20 4779.62,2218.22,85.20 4779.39,2218.29,85.20"/>
    </edge>
    <edge id=":19265_9" function="internal">
        <lane id=":19265_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.94" length="11.55" shape="4779.39,2218.29,85.20 4776.34,2219.20,85.20 4772.55,2218.91,85.20 4768.26,2217.36,85.20"/>
    </edge>
    <edge id=":19265_3" function="internal">
        <lane id=":19265_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="11.16" shape="4769.65,2214.48,85.20 4772.88,2215.68,85.20 4775.68,2215.98,85.20 4778.04,2215.38,85.20 4779.97,2213.86,85.20"/>
    </edge>
    <edge id=":19265_4" function="internal">
        <lane id=":19265_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.35" shape="4769.65,2214.48,85.20 4773.03,2216.49,85.20 4776.39,2219.02,85.20 4779.64,2221.73,85.20 4782.72,2224.24,85.20"/>
    </edge>
    <edge id=":19265_5" function="internal">
        <lane id=":19265_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="16.07" shape="4769.65,2214.48,85.20 4773.57,2217.09,85.20 4775.15,2220.01,85.20 4774.39,2223.24,85.20 4771.28,2226.78,85.20"/>
    </edge>
    <edge id=":19265_6" function="internal">
        <lane id=":19265_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.47" length="9.14" shape="4769.19,2224.36,85.20 4770.96,2222.35,85.20 4771.39,2220.51,85.20 4770.49,2218.84,85.20 4768.26,2217.36,85.20"/>
    </edge>
    <edge id=":19265_7" function="internal">
        <lane id=":19265_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.07" shape="4769.19,2224.36,85.20 4772.01,2221.87,85.20 4774.77,2219.30,85.20 4777.43,2216.63,85.20 4779.97,2213.86,85.20"/>
    </edge>
    <edge id=":19265_8" function="internal">
        <lane id=":19265_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.77" length="4.02" shape="4769.19,2224.36,85.20 4772.46,2222.26,85.20 4772.58,2222.23,85.20"/>
    </edge>
    <edge id=":19265_10" function="internal">
        <lane id=":19265_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.77" length="10.83" shape="4772.58,2222.23,85.20 4775.81,2221.54,85.20 4779.23,2222.20,85.20 4782.72,2224.24,85.20"/>
    </edge>
    <edge id=":19418_0" function="internal">
        <lane id=":19418_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.89" length="13.60" shape="4829.54,2176.11,77.30 4826.10,2175.17,77.30 4822.88,2175.32,77.30 4819.89,2176.53,77.30 4817.13,2178.82,77.30"/>
    </edge>
    <edge id=":19418_1" function="internal">
        <lane id=":19418_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.58" shape="4829.54,2176.11,77.30 4813.16,2169.75,77.33"/>
    </edge>
    <edge id=":19418_2" function="internal">
        <lane id=":19418_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="4.45" shape="4829.54,2176.11,77.30 4825.70,2173.85,77.30"/>
    </edge>
    <edge id=":19418_12" function="internal">
        <lane id=":19418_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="11.53" shape="4825.70,2173.85,77.30 4825.51,2173.74,77.30 4823.76,2170.92,77.30 4824.29,2167.65,77.30 4827.11,2163.92,77.30"/>
    </edge>
    <edge id=":19418_3" function="internal">
        <lane id=":19418_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.48" length="9.13" shape="4829.38,2166.18,77.30 4827.76,2168.32,77.30 4827.46,2170.19,77.30 4828.46,2171.80,77.30 4830.76,2173.15,77.30"/>
    </edge>
    <edge id=":19418_4" function="internal">
        <lane id=":19418_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.60" shape="4829.38,2166.18,77.30 4817.13,2178.82,77.30"/>
    </edge>
    <edge id=":19418_5" function="internal">
        <lane id=":19418_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.53" length="4.69" shape="4829.38,2166.18,77.30 4826.03,2168.44,77.31 4825.41,2168.65,77.31"/>
    </edge>
    <edge id=":19418_13" function="internal">
        <lane id=":19418_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.53" length="12.54" shape="4825.41,2168.65,77.31 4821.70,2169.90,77.31 4817.16,2170.39,77.32 4813.16,2169.75,77.33"/>
    </edge>
    <edge id=":19418_6" function="internal">
        <lane id=":19418_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="13.96" shape="4814.25,2166.74,77.33 4817.81,2167.57,77.32 4821.15,2167.37,77.31 4824.25,2166.16,77.31 4827.11,2163.92,77.30"/>
    </edge>
    <edge id=":19418_7" function="internal">
        <lane id=":19418_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.71" shape="4814.25,2166.74,77.33 4830.76,2173.15,77.30"/>
    </edge>
    <edge id=":19418_8" function="internal">
        <lane id=":19418_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="4.70" shape="4814.25,2166.74,77.33 4818.40,2168.94,77.32"/>
    </edge>
    <edge id=":19418_14" function="internal">
        <lane id=":19418_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="11.34" shape="4818.40,2168.94,77.32 4820.27,2171.69,77.31 4819.84,2174.98,77.31 4817.13,2178.82,77.30"/>
    </edge>
    <edge id=":19418_9" function="internal">
        <lane id=":19418_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.48" length="9.14" shape="4814.80,2176.63,77.30 4816.34,2174.44,77.31 4816.58,2172.57,77.31 4815.52,2171.00,77.32 4813.16,2169.75,77.33"/>
    </edge>
    <edge id=":19418_10" function="internal">
        <lane id=":19418_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.70" shape="4814.80,2176.63,77.30 4827.11,2163.92,77.30"/>
    </edge>
    <edge id=":19418_11" function="internal">
        <lane id=":19418_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.39" length="5.01" shape="4814.80,2176.63,77.30 4818.35,2173.69,77.30 4818.71,2173.54,77.30"/>
    </edge>
    <edge id=":19418_15" function="internal">
        <lane id=":19418_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.39" length="12.49" shape="4818.71,2173.54,77.30 4822.19,2172.13,77.30 4826.33,2171.95,77.30 4830.76,2173.15,77.30"/>
    </edge>
    <edge id=":19637_0" function="internal">
        <lane id=":19637_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4790.77,2498.59,121.10 4790.80,2500.03,121.10 4790.38,2500.82,121.10 4789.49,2500.95,121.10 4788.15,2500.43,121.10"/>
    </edge>
    <edge id=":19808_0" function="internal">
        <lane id=":19808_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5257.55,2013.02,32.80 5256.95,2011.71,32.80 5257.03,2010.82,32.80 5257.79,2010.35,32.80 5259.23,2010.30,32.80"/>
    </edge>
    <edge id=":19837_0" function="internal">
        <lane id=":19837_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.58" length="9.95" shape="5411.50,2363.13,9.40 5414.07,2363.82,9.40 5415.93,2363.23,9.40 5417.10,2361.39,9.40 5417.57,2358.27,9.40"/>
    </edge>
    <edge id=":19837_1" function="internal">
        <lane id=":19837_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.50" length="12.73" shape="5411.50,2363.13,9.40 5414.72,2364.08,9.35 5417.66,2363.88,9.31 5420.31,2362.52,9.27 5422.68,2360.02,9.22"/>
    </edge>
    <edge id=":19837_2" function="internal">
        <lane id=":19837_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.64" length="11.39" shape="5417.04,2374.30,9.52 5416.68,2371.88,9.49 5415.41,2369.70,9.47 5413.25,2367.75,9.44 5410.18,2366.04,9.40"/>
    </edge>
    <edge id=":19837_3" function="internal">
        <lane id=":19837_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.03" shape="5417.04,2374.30,9.52 5417.57,2358.27,9.40"/>
    </edge>
    <edge id=":19837_4" function="internal">
        <lane id=":19837_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.91" length="15.55" shape="5417.04,2374.30,9.52 5417.58,2370.53,9.44 5418.83,2366.80,9.37 5420.59,2363.26,9.29 5422.68,2360.02,9.22"/>
    </edge>
    <edge id=":20341_0" function="internal">
        <lane id=":20341_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.49" shape="4680.31,1549.41,5.20 4677.76,1563.67,5.34"/>
    </edge>
    <edge id=":20341_1" function="internal">
        <lane id=":20341_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="4.20" shape="4680.31,1549.41,5.20 4679.06,1553.26,5.20 4678.96,1553.37,5.20"/>
    </edge>
    <edge id=":20341_6" function="internal">
        <lane id=":20341_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="10.36" shape="4678.96,1553.37,5.20 4676.90,1555.66,5.20 4673.81,1556.62,5.20 4669.79,1556.14,5.20"/>
    </edge>
    <edge id=":20341_2" function="internal">
        <lane id=":20341_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.69" length="9.04" shape="4670.62,1553.05,5.20 4673.11,1553.35,5.20 4675.03,1552.75,5.20 4676.38,1551.26,5.20 4677.15,1548.87,5.20"/>
    </edge>
    <edge id=":20341_3" function="internal">
        <lane id=":20341_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="14.35" shape="4670.62,1553.05,5.20 4674.32,1554.59,5.24 4676.75,1556.87,5.27 4677.89,1559.90,5.30 4677.76,1563.67,5.34"/>
    </edge>
    <edge id=":20341_4" function="internal">
        <lane id=":20341_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="9.48" shape="4674.62,1563.09,5.34 4674.69,1560.64,5.30 4673.91,1558.66,5.27 4672.28,1557.16,5.24 4669.79,1556.14,5.20"/>
    </edge>
    <edge id=":20341_5" function="internal">
        <lane id=":20341_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.45" shape="4674.62,1563.09,5.34 4677.15,1548.87,5.20"/>
    </edge>
    <edge id=":20360_0" function="internal">
        <lane id=":20360_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4952.38,2451.21,83.10 4952.46,2452.65,83.10 4952.06,2453.45,83.10 4951.18,2453.61,83.10 4949.82,2453.13,83.10"/>
    </edge>
    <edge id=":20676_0" function="internal">
        <lane id=":20676_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.80" length="7.71" shape="5339.94,1562.30,0.90 5338.40,1560.93,0.90 5336.74,1560.26,0.90 5334.94,1560.29,0.90 5333.01,1561.02,0.90"/>
    </edge>
    <edge id=":20676_1" function="internal">
        <lane id=":20676_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="12.00" shape="5339.94,1562.30,0.90 5338.18,1559.61,0.90 5337.46,1556.87,0.90 5337.78,1554.08,0.90 5339.14,1551.25,0.90"/>
    </edge>
    <edge id=":20676_2" function="internal">
        <lane id=":20676_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.90" length="7.83" shape="5341.81,1553.01,0.90 5340.93,1554.85,0.90 5340.73,1556.67,0.90 5341.21,1558.46,0.90 5342.37,1560.22,0.90"/>
    </edge>
    <edge id=":20676_3" function="internal">
        <lane id=":20676_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.31" length="12.06" shape="5341.81,1553.01,0.90 5339.90,1555.69,0.90 5338.03,1557.69,0.90 5335.86,1559.35,0.90 5333.01,1561.02,0.90"/>
    </edge>
    <edge id=":20676_4" function="internal">
        <lane id=":20676_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.83" length="10.52" shape="5331.49,1558.20,0.90 5334.15,1556.70,0.90 5335.93,1555.40,0.90 5337.40,1553.76,0.90 5339.14,1551.25,0.90"/>
    </edge>
    <edge id=":20676_5" function="internal">
        <lane id=":20676_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.44" length="3.44" shape="5331.49,1558.20,0.90 5334.52,1557.06,0.90 5334.72,1557.06,0.90"/>
    </edge>
    <edge id=":20676_6" function="internal">
        <lane id=":20676_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.44" length="8.67" shape="5334.72,1557.06,0.90 5337.34,1557.02,0.90 5339.95,1558.07,0.90 5342.37,1560.22,0.90"/>
    </edge>
    <edge id=":2082_0" function="internal">
        <lane id=":2082_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5220.81,1652.39,0.50 5219.82,1653.44,0.50 5218.97,1653.71,0.50 5218.24,1653.18,0.50 5217.65,1651.87,0.50"/>
    </edge>
    <edge id=":20827_0" function="internal">
        <lane id=":20827_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4848.69,2507.65,108.30 4848.73,2509.10,108.30 4848.31,2509.89,108.30 4847.42,2510.02,108.30 4846.07,2509.51,108.30"/>
    </edge>
    <edge id=":20835_0" function="internal">
        <lane id=":20835_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.37" length="9.08" shape="5068.44,2409.68,63.60 5069.86,2411.95,63.66 5071.00,2413.41,63.70 5072.37,2414.66,63.74 5074.49,2416.32,63.80"/>
    </edge>
    <edge id=":20835_1" function="internal">
        <lane id=":20835_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.18" length="7.91" shape="5068.44,2409.68,63.60 5069.72,2412.09,63.72 5070.44,2414.12,63.81 5070.58,2415.78,63.88 5070.16,2417.07,63.93"/>
    </edge>
    <edge id=":20835_2" function="internal">
        <lane id=":20835_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.55" length="8.02" shape="5067.47,2415.34,63.94 5068.62,2414.28,63.91 5070.18,2414.09,63.88 5072.13,2414.77,63.85 5074.49,2416.32,63.80"/>
    </edge>
    <edge id=":20957_0" function="internal">
        <lane id=":20957_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4898.29,2282.87,74.80 4898.25,2284.31,74.80 4897.78,2285.08,74.80 4896.89,2285.16,74.80 4895.57,2284.57,74.80"/>
    </edge>
    <edge id=":20959_0" function="internal">
        <lane id=":20959_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.34" shape="4885.00,1645.75,1.84 4882.54,1659.88,1.84"/>
    </edge>
    <edge id=":20959_1" function="internal">
        <lane id=":20959_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="4.01" shape="4885.00,1645.75,1.84 4883.78,1649.42,1.84 4883.69,1649.52,1.84"/>
    </edge>
    <edge id=":20959_6" function="internal">
        <lane id=":20959_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="10.17" shape="4883.69,1649.52,1.84 4881.67,1651.84,1.83 4878.67,1653.00,1.82 4874.78,1652.90,1.82"/>
    </edge>
    <edge id=":20959_2" function="internal">
        <lane id=":20959_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="9.06" shape="4875.31,1649.74,1.82 4877.80,1649.81,1.82 4879.72,1649.07,1.83 4881.07,1647.52,1.84 4881.85,1645.18,1.84"/>
    </edge>
    <edge id=":20959_3" function="internal">
        <lane id=":20959_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="14.19" shape="4875.31,1649.74,1.82 4879.02,1650.92,1.82 4881.46,1653.00,1.83 4882.63,1655.99,1.84 4882.54,1659.88,1.84"/>
    </edge>
    <edge id=":20959_4" function="internal">
        <lane id=":20959_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="9.03" shape="4879.38,1659.35,1.84 4879.44,1656.87,1.84 4878.69,1654.97,1.83 4877.14,1653.65,1.82 4874.78,1652.90,1.82"/>
    </edge>
    <edge id=":20959_5" function="internal">
        <lane id=":20959_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.38" shape="4879.38,1659.35,1.84 4881.85,1645.18,1.84"/>
    </edge>
    <edge id=":21139_0" function="internal">
        <lane id=":21139_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.45" length="9.56" shape="5419.34,2403.21,9.90 5418.07,2400.65,9.89 5417.11,2398.89,9.88 5416.52,2397.05,9.88 5416.38,2394.29,9.87"/>
    </edge>
    <edge id=":21139_1" function="internal">
        <lane id=":21139_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.54" shape="5415.53,2403.79,9.90 5416.38,2394.29,9.87"/>
    </edge>
    <edge id=":21223_0" function="internal">
        <lane id=":21223_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4685.62,1510.74,5.60 4686.67,1509.75,5.60 4687.54,1509.54,5.60 4688.23,1510.11,5.60 4688.74,1511.46,5.60"/>
    </edge>
    <edge id=":21293_0" function="internal">
        <lane id=":21293_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5337.98,2584.09,44.30 5337.59,2585.48,44.30 5336.96,2586.11,44.30 5336.07,2585.98,44.30 5334.94,2585.09,44.30"/>
    </edge>
    <edge id=":21434_0" function="internal">
        <lane id=":21434_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.82" length="17.95" shape="4633.82,2368.79,139.40 4629.31,2363.33,139.40 4626.68,2361.54,139.40 4625.94,2363.42,139.40 4627.07,2368.97,139.40"/>
    </edge>
    <edge id=":21434_1" function="internal">
        <lane id=":21434_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.24" shape="4633.82,2368.79,139.40 4631.37,2365.70,139.43 4628.60,2362.57,139.47 4625.69,2359.58,139.50 4622.78,2356.92,139.53"/>
    </edge>
    <edge id=":21434_2" function="internal">
        <lane id=":21434_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="4.48" shape="4633.82,2368.79,139.40 4631.55,2364.92,139.40"/>
    </edge>
    <edge id=":21434_12" function="internal">
        <lane id=":21434_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="12.16" shape="4631.55,2364.92,139.40 4630.52,2361.02,139.40 4630.70,2357.10,139.40 4632.12,2353.14,139.40"/>
    </edge>
    <edge id=":21434_3" function="internal">
        <lane id=":21434_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.03" length="13.15" shape="4635.01,2354.52,139.40 4633.90,2357.63,139.40 4633.76,2360.73,139.40 4634.58,2363.81,139.40 4636.38,2366.88,139.40"/>
    </edge>
    <edge id=":21434_4" function="internal">
        <lane id=":21434_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.97" length="16.88" shape="4635.01,2354.52,139.40 4632.62,2357.98,139.40 4629.68,2361.61,139.40 4627.42,2365.30,139.40 4627.07,2368.97,139.40"/>
    </edge>
    <edge id=":21434_5" function="internal">
        <lane id=":21434_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.26" length="15.13" shape="4635.01,2354.52,139.40 4632.53,2358.02,139.44 4629.67,2359.58,139.47 4626.42,2359.22,139.49 4622.78,2356.92,139.53"/>
    </edge>
    <edge id=":21434_6" function="internal">
        <lane id=":21434_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.57" length="8.97" shape="4624.85,2354.48,139.53 4627.03,2355.86,139.49 4628.96,2356.10,139.46 4630.66,2355.19,139.44 4632.12,2353.14,139.40"/>
    </edge>
    <edge id=":21434_7" function="internal">
        <lane id=":21434_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.96" shape="4624.85,2354.48,139.53 4627.84,2357.22,139.50 4630.92,2360.39,139.47 4633.85,2363.71,139.43 4636.38,2366.88,139.40"/>
    </edge>
    <edge id=":21434_8" function="internal">
        <lane id=":21434_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.80" length="2.55" shape="4624.85,2354.48,139.53 4626.16,2356.67,139.51"/>
    </edge>
    <edge id=":21434_13" function="internal">
        <lane id=":21434_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.80" length="12.45" shape="4626.16,2356.67,139.51 4626.61,2357.44,139.50 4626.88,2361.13,139.47 4626.69,2365.13,139.43 4627.07,2368.97,139.40"/>
    </edge>
    <edge id=":21434_9" function="internal">
        <lane id=":21434_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.26" length="11.53" shape="4623.99,2367.25,139.40 4625.36,2364.35,139.44 4625.61,2361.66,139.47 4624.75,2359.18,139.50 4622.78,2356.92,139.53"/>
    </edge>
    <edge id=":21434_10" function="internal">
        <lane id=":21434_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.28" shape="4623.99,2367.25,139.40 4626.08,2363.89,139.40 4628.21,2360.28,139.40 4630.27,2356.63,139.40 4632.12,2353.14,139.40"/>
    </edge>
    <edge id=":21434_11" function="internal">
        <lane id=":21434_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.20" length="15.73" shape="4623.99,2367.25,139.40 4626.96,2363.80,139.40 4630.01,2362.59,139.40 4633.15,2363.61,139.40 4636.38,2366.88,139.40"/>
    </edge>
    <edge id=":21586_0" function="internal">
        <lane id=":21586_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.07" shape="5434.71,2601.48,7.40 5434.15,2594.75,7.36 5433.40,2584.45,7.30 5432.92,2574.16,7.24 5433.12,2567.47,7.21"/>
    </edge>
    <edge id=":21586_1" function="internal">
        <lane id=":21586_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.53" length="2.03" shape="5434.71,2601.48,7.40 5435.31,2599.54,7.40"/>
    </edge>
    <edge id=":21586_6" function="internal">
        <lane id=":21586_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.53" length="12.66" shape="5435.31,2599.54,7.40 5435.83,2597.89,7.40 5438.93,2596.10,7.40 5442.50,2596.44,7.40 5445.01,2599.23,7.40"/>
    </edge>
    <edge id=":21586_2" function="internal">
        <lane id=":21586_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.70" length="17.00" shape="5441.99,2600.31,7.40 5439.66,2594.55,7.40 5438.20,2592.78,7.40 5437.62,2595.00,7.40 5437.90,2601.20,7.40"/>
    </edge>
    <edge id=":21586_3" function="internal">
        <lane id=":21586_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.33" length="34.11" shape="5441.99,2600.31,7.40 5439.77,2593.88,7.36 5436.58,2583.97,7.30 5433.88,2574.01,7.24 5433.12,2567.47,7.21"/>
    </edge>
    <edge id=":21586_4" function="internal">
        <lane id=":21586_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.06" length="32.48" shape="5436.26,2568.06,7.20 5437.00,2574.34,7.24 5439.66,2583.72,7.30 5442.80,2593.07,7.36 5445.01,2599.23,7.40"/>
    </edge>
    <edge id=":21586_5" function="internal">
        <lane id=":21586_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.21" shape="5436.26,2568.06,7.20 5436.07,2574.61,7.24 5436.57,2584.61,7.30 5437.33,2594.61,7.36 5437.90,2601.20,7.40"/>
    </edge>
    <edge id=":21592_0" function="internal">
        <lane id=":21592_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.62" shape="4920.96,2085.72,61.00 4918.22,2083.49,61.04 4915.61,2081.51,61.08 4912.90,2079.67,61.13 4909.89,2077.83,61.17"/>
    </edge>
    <edge id=":21592_1" function="internal">
        <lane id=":21592_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.38" length="3.96" shape="4920.96,2085.72,61.00 4918.33,2082.77,61.00"/>
    </edge>
    <edge id=":21592_6" function="internal">
        <lane id=":21592_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.38" length="10.40" shape="4918.33,2082.77,61.00 4917.32,2079.71,61.00 4917.93,2076.55,61.00 4920.17,2073.28,61.00"/>
    </edge>
    <edge id=":21592_2" function="internal">
        <lane id=":21592_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.74" length="9.04" shape="4922.52,2075.45,61.00 4921.12,2077.50,61.00 4920.73,2079.49,61.00 4921.37,2081.42,61.00 4923.02,2083.28,61.00"/>
    </edge>
    <edge id=":21592_3" function="internal">
        <lane id=":21592_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.69" length="14.06" shape="4922.52,2075.45,61.00 4919.54,2077.98,61.05 4916.45,2079.22,61.09 4913.23,2079.17,61.13 4909.89,2077.83,61.17"/>
    </edge>
    <edge id=":21592_4" function="internal">
        <lane id=":21592_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.10" length="9.67" shape="4911.51,2075.06,61.16 4913.76,2075.96,61.12 4915.96,2075.96,61.09 4918.09,2075.06,61.05 4920.17,2073.28,61.00"/>
    </edge>
    <edge id=":21592_5" function="internal">
        <lane id=":21592_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.16" shape="4911.51,2075.06,61.16 4914.59,2076.96,61.12 4917.45,2078.91,61.08 4920.22,2080.99,61.04 4923.02,2083.28,61.00"/>
    </edge>
    <edge id=":21620_0" function="internal">
        <lane id=":21620_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.50" shape="5135.68,2215.16,48.00 5122.57,2225.17,48.00"/>
    </edge>
    <edge id=":21620_1" function="internal">
        <lane id=":21620_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="5.66" shape="5135.68,2215.16,48.00 5130.81,2218.04,48.00"/>
    </edge>
    <edge id=":21620_6" function="internal">
        <lane id=":21620_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="12.83" shape="5130.81,2218.04,48.00 5130.68,2218.12,48.00 5127.25,2218.16,48.00 5125.37,2215.28,48.00 5125.04,2209.48,48.00"/>
    </edge>
    <edge id=":21620_2" function="internal">
        <lane id=":21620_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.35" length="9.55" shape="5128.24,2209.68,48.00 5128.40,2212.68,48.00 5129.38,2214.17,48.00 5131.15,2214.15,48.00 5133.73,2212.62,48.00"/>
    </edge>
    <edge id=":21620_3" function="internal">
        <lane id=":21620_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.40" length="16.93" shape="5128.24,2209.68,48.00 5127.61,2215.05,48.00 5126.45,2219.42,48.00 5124.77,2222.80,48.00 5122.57,2225.17,48.00"/>
    </edge>
    <edge id=":21620_4" function="internal">
        <lane id=":21620_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.96" length="14.20" shape="5120.63,2222.62,48.00 5122.32,2220.73,48.00 5123.62,2217.91,48.00 5124.53,2214.16,48.00 5125.04,2209.48,48.00"/>
    </edge>
    <edge id=":21620_5" function="internal">
        <lane id=":21620_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.49" shape="5120.63,2222.62,48.00 5133.73,2212.62,48.00"/>
    </edge>
    <edge id=":21723_0" function="internal">
        <lane id=":21723_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4458.40,1468.82,28.60 4458.05,1470.22,28.60 4457.43,1470.87,28.60 4456.54,1470.76,28.60 4455.38,1469.90,28.60"/>
    </edge>
    <edge id=":21911_0" function="internal">
        <lane id=":21911_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.04" length="8.49" shape="4855.32,2228.12,77.80 4853.95,2227.03,77.80 4853.10,2225.41,77.80 4852.79,2223.24,77.80 4853.01,2220.53,77.80"/>
    </edge>
    <edge id=":21911_1" function="internal">
        <lane id=":21911_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.70" shape="4851.44,2230.10,77.80 4853.01,2220.53,77.80"/>
    </edge>
    <edge id=":21911_2" function="internal">
        <lane id=":21911_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.49" length="8.71" shape="4851.44,2230.10,77.80 4852.20,2227.20,77.80 4853.34,2225.43,77.80 4854.85,2224.78,77.80 4856.75,2225.26,77.80"/>
    </edge>
    <edge id=":22465_0" function="internal">
        <lane id=":22465_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5081.51,2635.05,90.25 5081.83,2636.46,90.25 5081.57,2637.31,90.25 5080.73,2637.62,90.25 5079.31,2637.37,90.25"/>
    </edge>
    <edge id=":22601_0" function="internal">
        <lane id=":22601_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.57" length="7.90" shape="4424.59,2055.93,96.00 4425.32,2054.62,96.01 4426.71,2053.94,96.02 4428.77,2053.89,96.03 4431.50,2054.48,96.04"/>
    </edge>
    <edge id=":22734_0" function="internal">
        <lane id=":22734_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.29" length="8.68" shape="4835.06,2263.42,80.89 4837.65,2263.53,80.85 4839.51,2263.68,80.83 4841.22,2263.39,80.80 4843.41,2262.21,80.77"/>
    </edge>
    <edge id=":22734_1" function="internal">
        <lane id=":22734_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.47" length="10.38" shape="4835.06,2263.42,80.89 4838.61,2263.72,80.92 4840.54,2264.76,80.94 4840.87,2266.53,80.96 4839.57,2269.04,80.99"/>
    </edge>
    <edge id=":22734_2" function="internal">
        <lane id=":22734_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.97" length="8.19" shape="4836.99,2267.15,81.00 4838.53,2265.32,80.93 4839.84,2264.31,80.88 4841.33,2263.48,80.84 4843.41,2262.21,80.77"/>
    </edge>
    <edge id=":22740_0" function="internal">
        <lane id=":22740_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.95" shape="4576.28,1720.02,8.56 4569.05,1710.51,8.44"/>
    </edge>
    <edge id=":22740_1" function="internal">
        <lane id=":22740_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.68" length="11.32" shape="4576.28,1720.02,8.56 4574.57,1717.38,8.46 4573.46,1714.74,8.38 4572.95,1712.11,8.30 4573.03,1709.48,8.22"/>
    </edge>
    <edge id=":22740_2" function="internal">
        <lane id=":22740_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.50" length="11.36" shape="4576.20,1709.95,8.22 4575.29,1713.12,8.28 4573.79,1714.26,8.32 4571.71,1713.39,8.36 4569.05,1710.51,8.44"/>
    </edge>
    <edge id=":22836_0" function="internal">
        <lane id=":22836_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.20" shape="4762.19,1494.10,3.97 4759.13,1503.83,4.00"/>
    </edge>
    <edge id=":22836_1" function="internal">
        <lane id=":22836_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="10.24" shape="4758.39,1493.85,4.00 4759.09,1496.83,4.00 4759.70,1498.93,4.00 4759.84,1500.98,4.00 4759.13,1503.83,4.00"/>
    </edge>
    <edge id=":2308_0" function="internal">
        <lane id=":2308_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.33" length="10.79" shape="4462.86,2343.64,153.01 4459.59,2343.53,153.04 4456.97,2344.13,153.06 4454.99,2345.47,153.08 4453.67,2347.52,153.10"/>
    </edge>
    <edge id=":2308_1" function="internal">
        <lane id=":2308_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.21" length="15.64" shape="4462.86,2343.64,153.01 4458.51,2342.43,153.04 4456.08,2340.18,153.05 4455.59,2336.92,153.07 4457.02,2332.63,153.10"/>
    </edge>
    <edge id=":2308_2" function="internal">
        <lane id=":2308_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.52" length="9.10" shape="4459.89,2334.07,153.10 4459.05,2336.56,153.07 4459.34,2338.46,153.05 4460.75,2339.76,153.03 4463.28,2340.47,153.01"/>
    </edge>
    <edge id=":2308_3" function="internal">
        <lane id=":2308_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.82" shape="4459.89,2334.07,153.10 4453.67,2347.52,153.10"/>
    </edge>
    <edge id=":2308_4" function="internal">
        <lane id=":2308_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.05" shape="4450.71,2346.29,153.10 4457.02,2332.63,153.10"/>
    </edge>
    <edge id=":2308_5" function="internal">
        <lane id=":2308_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.89" length="3.97" shape="4450.71,2346.29,153.10 4452.60,2343.27,153.08 4452.93,2343.03,153.08"/>
    </edge>
    <edge id=":2308_6" function="internal">
        <lane id=":2308_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.89" length="11.05" shape="4452.93,2343.03,153.08 4455.32,2341.29,153.06 4458.89,2340.36,153.03 4463.28,2340.47,153.01"/>
    </edge>
    <edge id=":23097_0" function="internal">
        <lane id=":23097_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.60" length="7.20" shape="4446.22,1951.59,88.73 4444.87,1950.18,88.74 4444.25,1948.65,88.74 4444.35,1947.01,88.75 4445.16,1945.24,88.76"/>
    </edge>
    <edge id=":23097_1" function="internal">
        <lane id=":23097_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.67" length="2.40" shape="4447.85,1946.97,88.76 4447.58,1947.56,88.75 4447.55,1948.11,88.74 4447.76,1948.62,88.74 4448.20,1949.09,88.73"/>
    </edge>
    <edge id=":23413_0" function="internal">
        <lane id=":23413_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.04" length="9.82" shape="5183.99,2161.52,43.90 5182.02,2160.06,43.90 5179.89,2159.56,43.90 5177.58,2160.00,43.90 5175.11,2161.40,43.90"/>
    </edge>
    <edge id=":23413_1" function="internal">
        <lane id=":23413_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.48" shape="5183.99,2161.52,43.90 5173.82,2151.20,43.90"/>
    </edge>
    <edge id=":23413_2" function="internal">
        <lane id=":23413_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.51" shape="5176.10,2148.94,43.90 5186.28,2159.28,43.90"/>
    </edge>
    <edge id=":23413_3" function="internal">
        <lane id=":23413_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.31" length="4.15" shape="5176.10,2148.94,43.90 5178.57,2152.27,43.90"/>
    </edge>
    <edge id=":23413_6" function="internal">
        <lane id=":23413_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.31" length="10.65" shape="5178.57,2152.27,43.90 5179.22,2155.46,43.90 5178.07,2158.50,43.90 5175.11,2161.40,43.90"/>
    </edge>
    <edge id=":23413_4" function="internal">
        <lane id=":23413_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.65" length="9.05" shape="5173.22,2158.82,43.90 5175.03,2157.04,43.90 5175.74,2155.18,43.90 5175.34,2153.23,43.90 5173.82,2151.20,43.90"/>
    </edge>
    <edge id=":23413_5" function="internal">
        <lane id=":23413_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.63" length="14.47" shape="5173.22,2158.82,43.90 5176.80,2156.83,43.90 5180.16,2156.24,43.90 5183.32,2157.06,43.90 5186.28,2159.28,43.90"/>
    </edge>
    <edge id=":2353_0" function="internal">
        <lane id=":2353_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.85" length="9.26" shape="5085.86,2594.74,84.70 5083.99,2593.13,84.70 5082.01,2592.50,84.70 5079.90,2592.84,84.70 5077.68,2594.16,84.70"/>
    </edge>
    <edge id=":2353_1" function="internal">
        <lane id=":2353_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.41" shape="5085.86,2594.74,84.70 5076.44,2583.84,84.70"/>
    </edge>
    <edge id=":2353_2" function="internal">
        <lane id=":2353_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.73" length="9.04" shape="5075.70,2591.65,84.70 5077.41,2589.84,84.70 5078.11,2587.94,84.70 5077.78,2585.94,84.70 5076.44,2583.84,84.70"/>
    </edge>
    <edge id=":23580_0" function="internal">
        <lane id=":23580_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.99" shape="4560.80,1699.65,8.51 4559.05,1697.92,8.52 4557.17,1697.16,8.53 4555.14,1697.37,8.54 4552.98,1698.55,8.55"/>
    </edge>
    <edge id=":23580_1" function="internal">
        <lane id=":23580_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.27" shape="4560.80,1699.65,8.51 4552.46,1688.07,8.55"/>
    </edge>
    <edge id=":23580_2" function="internal">
        <lane id=":23580_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.83" length="9.09" shape="4551.06,1695.99,8.55 4552.84,1694.23,8.55 4553.67,1692.32,8.55 4553.54,1690.27,8.55 4552.46,1688.07,8.55"/>
    </edge>
    <edge id=":23587_0" function="internal">
        <lane id=":23587_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4782.61,2331.75,96.50 4782.55,2330.31,96.50 4782.96,2329.52,96.50 4783.84,2329.37,96.50 4785.19,2329.87,96.50"/>
    </edge>
    <edge id=":23636_0" function="internal">
        <lane id=":23636_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.64" length="7.82" shape="4509.54,1530.10,15.60 4508.25,1529.43,15.61 4507.47,1528.08,15.61 4507.20,1526.04,15.62 4507.44,1523.30,15.63"/>
    </edge>
    <edge id=":23636_1" function="internal">
        <lane id=":23636_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.40" shape="4505.93,1532.58,15.61 4507.44,1523.30,15.63"/>
    </edge>
    <edge id=":23636_2" function="internal">
        <lane id=":23636_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.58" length="7.87" shape="4505.93,1532.58,15.61 4506.58,1529.88,15.61 4507.51,1528.04,15.60 4508.71,1527.07,15.60 4510.19,1526.96,15.60"/>
    </edge>
    <edge id=":23774_0" function="internal">
        <lane id=":23774_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.26" length="6.18" shape="4569.16,2039.11,69.64 4568.51,2040.28,69.64 4568.19,2041.66,69.64 4568.18,2043.26,69.64 4568.49,2045.06,69.64"/>
    </edge>
    <edge id=":23774_1" function="internal">
        <lane id=":23774_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.03" length="6.55" shape="4569.16,2039.11,69.64 4567.94,2040.60,69.66 4566.95,2041.49,69.67 4565.79,2042.17,69.69 4564.05,2043.05,69.71"/>
    </edge>
    <edge id=":23923_0" function="internal">
        <lane id=":23923_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.98" length="10.43" shape="4740.14,2254.07,93.20 4738.00,2256.45,93.18 4737.00,2258.76,93.17 4737.14,2260.98,93.15 4738.40,2263.12,93.14"/>
    </edge>
    <edge id=":23923_1" function="internal">
        <lane id=":23923_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="14.23" shape="4740.14,2254.07,93.20 4736.89,2256.24,93.21 4733.74,2256.84,93.22 4730.68,2255.88,93.22 4727.71,2253.35,93.23"/>
    </edge>
    <edge id=":23923_2" function="internal">
        <lane id=":23923_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="9.03" shape="4730.11,2251.23,93.23 4731.99,2252.84,93.22 4733.94,2253.45,93.22 4735.94,2253.07,93.21 4738.00,2251.69,93.20"/>
    </edge>
    <edge id=":23923_3" function="internal">
        <lane id=":23923_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.51" shape="4730.11,2251.23,93.23 4732.34,2254.14,93.21 4734.26,2257.17,93.18 4736.18,2260.20,93.16 4738.40,2263.12,93.14"/>
    </edge>
    <edge id=":23975_0" function="internal">
        <lane id=":23975_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.54" length="9.09" shape="4512.64,1627.94,13.95 4510.97,1625.93,14.01 4509.19,1625.16,14.05 4507.32,1625.64,14.09 4505.34,1627.35,14.15"/>
    </edge>
    <edge id=":23975_1" function="internal">
        <lane id=":23975_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.66" shape="4512.64,1627.94,13.95 4505.32,1615.24,14.15"/>
    </edge>
    <edge id=":23975_2" function="internal">
        <lane id=":23975_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="10.97" shape="4502.93,1625.25,14.15 4504.87,1622.56,14.15 4505.91,1620.00,14.15 4506.06,1617.56,14.15 4505.32,1615.24,14.15"/>
    </edge>
    <edge id=":24012_0" function="internal">
        <lane id=":24012_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.75" length="9.03" shape="4880.81,1882.31,3.30 4878.33,1882.35,3.30 4876.47,1883.17,3.30 4875.24,1884.79,3.30 4874.64,1887.20,3.30"/>
    </edge>
    <edge id=":24012_1" function="internal">
        <lane id=":24012_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.43" shape="4880.81,1882.31,3.30 4866.49,1880.58,3.23"/>
    </edge>
    <edge id=":24012_2" function="internal">
        <lane id=":24012_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.49" shape="4866.84,1877.40,3.23 4881.22,1879.14,3.30"/>
    </edge>
    <edge id=":24012_3" function="internal">
        <lane id=":24012_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="4.11" shape="4866.84,1877.40,3.23 4870.59,1878.38,3.25 4870.78,1878.52,3.25"/>
    </edge>
    <edge id=":24012_6" function="internal">
        <lane id=":24012_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="10.14" shape="4870.78,1878.52,3.25 4873.14,1880.34,3.27 4874.49,1883.28,3.28 4874.64,1887.20,3.30"/>
    </edge>
    <edge id=":24012_4" function="internal">
        <lane id=":24012_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.80" length="9.13" shape="4871.46,1886.88,3.30 4871.37,1884.36,3.28 4870.51,1882.47,3.27 4868.88,1881.21,3.25 4866.49,1880.58,3.23"/>
    </edge>
    <edge id=":24012_5" function="internal">
        <lane id=":24012_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="14.30" shape="4871.46,1886.88,3.30 4872.41,1883.06,3.30 4874.35,1880.50,3.30 4877.29,1879.19,3.30 4881.22,1879.14,3.30"/>
    </edge>
    <edge id=":24207_0" function="internal">
        <lane id=":24207_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="10.67" shape="5454.85,2421.16,8.40 5452.41,2420.25,8.40 5449.97,2420.24,8.40 5447.54,2421.14,8.40 5445.11,2422.94,8.40"/>
    </edge>
    <edge id=":24207_1" function="internal">
        <lane id=":24207_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="12.07" shape="5454.85,2421.16,8.40 5451.92,2419.68,8.40 5449.33,2418.78,8.40 5446.63,2418.28,8.40 5443.34,2417.99,8.40"/>
    </edge>
    <edge id=":24207_2" function="internal">
        <lane id=":24207_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.21" shape="5454.71,2415.43,8.40 5451.94,2417.25,8.40 5449.69,2418.90,8.40 5447.56,2420.70,8.40 5445.11,2422.94,8.40"/>
    </edge>
    <edge id=":24207_3" function="internal">
        <lane id=":24207_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.79" length="11.91" shape="5454.71,2415.43,8.40 5451.85,2417.00,8.40 5449.31,2417.83,8.40 5446.63,2418.10,8.40 5443.34,2417.99,8.40"/>
    </edge>
    <edge id=":24569_0" function="internal">
        <lane id=":24569_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="12.84" shape="4704.35,2229.98,97.70 4701.01,2229.44,97.70 4698.03,2229.55,97.70 4695.06,2230.15,97.70 4691.73,2231.04,97.70"/>
    </edge>
    <edge id=":24569_1" function="internal">
        <lane id=":24569_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.15" length="3.11" shape="4704.35,2229.98,97.70 4701.46,2228.83,97.67"/>
    </edge>
    <edge id=":24569_6" function="internal">
        <lane id=":24569_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.15" length="11.40" shape="4701.46,2228.83,97.67 4700.99,2228.64,97.67 4698.07,2226.61,97.63 4695.49,2224.08,97.60 4693.11,2221.22,97.56"/>
    </edge>
    <edge id=":24569_2" function="internal">
        <lane id=":24569_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.71" length="12.49" shape="4695.62,2219.25,97.57 4697.73,2221.92,97.60 4699.73,2224.07,97.63 4702.05,2225.72,97.66 4705.14,2226.88,97.70"/>
    </edge>
    <edge id=":24569_3" function="internal">
        <lane id=":24569_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="16.01" shape="4695.62,2219.25,97.57 4697.98,2223.29,97.61 4698.12,2226.61,97.63 4696.04,2229.19,97.66 4691.73,2231.04,97.70"/>
    </edge>
    <edge id=":24569_4" function="internal">
        <lane id=":24569_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.48" length="9.14" shape="4690.89,2227.96,97.70 4693.34,2226.90,97.66 4694.53,2225.43,97.63 4694.45,2223.53,97.60 4693.11,2221.22,97.56"/>
    </edge>
    <edge id=":24569_5" function="internal">
        <lane id=":24569_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.58" length="14.46" shape="4690.89,2227.96,97.70 4694.47,2227.06,97.70 4698.01,2226.46,97.70 4701.55,2226.34,97.70 4705.14,2226.88,97.70"/>
    </edge>
    <edge id=":24688_0" function="internal">
        <lane id=":24688_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.20" shape="5059.27,2618.36,88.40 5048.75,2608.82,88.40"/>
    </edge>
    <edge id=":24688_1" function="internal">
        <lane id=":24688_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="4.02" shape="5059.27,2618.36,88.40 5056.78,2615.21,88.40"/>
    </edge>
    <edge id=":24688_6" function="internal">
        <lane id=":24688_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="10.49" shape="5056.78,2615.21,88.40 5055.97,2612.07,88.40 5056.86,2608.97,88.40 5059.45,2605.88,88.40"/>
    </edge>
    <edge id=":24688_2" function="internal">
        <lane id=":24688_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.70" length="9.04" shape="5061.58,2608.27,88.40 5059.97,2610.19,88.40 5059.42,2612.12,88.40 5059.92,2614.07,88.40 5061.47,2616.04,88.40"/>
    </edge>
    <edge id=":24688_3" function="internal">
        <lane id=":24688_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.59" length="14.27" shape="5061.58,2608.27,88.40 5058.30,2610.52,88.40 5055.07,2611.37,88.40 5051.88,2610.80,88.40 5048.75,2608.82,88.40"/>
    </edge>
    <edge id=":24688_4" function="internal">
        <lane id=":24688_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.98" length="9.57" shape="5050.84,2606.40,88.40 5052.91,2607.69,88.40 5055.04,2608.03,88.40 5057.21,2607.43,88.40 5059.45,2605.88,88.40"/>
    </edge>
    <edge id=":24688_5" function="internal">
        <lane id=":24688_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.36" shape="5050.84,2606.40,88.40 5061.47,2616.04,88.40"/>
    </edge>
    <edge id=":24750_0" function="internal">
        <lane id=":24750_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="8.88" shape="5080.69,2525.55,73.00 5079.16,2527.46,73.00 5078.58,2529.40,73.00 5078.93,2531.38,73.00 5080.23,2533.39,73.00"/>
    </edge>
    <edge id=":24750_1" function="internal">
        <lane id=":24750_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.71" length="8.79" shape="5080.69,2525.55,73.00 5078.71,2526.95,72.97 5076.78,2527.35,72.94 5074.89,2526.77,72.91 5073.05,2525.20,72.88"/>
    </edge>
    <edge id=":24760_0" function="internal">
        <lane id=":24760_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.69" shape="4551.15,2217.34,103.70 4547.64,2216.91,103.66 4544.34,2216.69,103.62 4541.04,2216.64,103.59 4537.50,2216.72,103.55"/>
    </edge>
    <edge id=":24760_1" function="internal">
        <lane id=":24760_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.97" length="3.45" shape="4551.15,2217.34,103.70 4547.86,2216.32,103.70"/>
    </edge>
    <edge id=":24760_6" function="internal">
        <lane id=":24760_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.97" length="10.85" shape="4547.86,2216.32,103.70 4545.25,2214.35,103.70 4543.32,2211.42,103.70 4542.08,2207.54,103.70"/>
    </edge>
    <edge id=":24760_2" function="internal">
        <lane id=":24760_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="10.38" shape="4545.21,2206.89,103.70 4546.12,2209.80,103.70 4547.49,2211.98,103.70 4549.32,2213.44,103.70 4551.62,2214.17,103.70"/>
    </edge>
    <edge id=":24760_3" function="internal">
        <lane id=":24760_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.30" length="14.87" shape="4545.21,2206.89,103.70 4545.46,2211.06,103.66 4544.26,2214.09,103.62 4541.61,2215.98,103.59 4537.50,2216.72,103.55"/>
    </edge>
    <edge id=":24760_4" function="internal">
        <lane id=":24760_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.63" length="9.05" shape="4537.38,2213.52,103.55 4539.88,2213.07,103.59 4541.50,2211.92,103.63 4542.23,2210.08,103.66 4542.08,2207.54,103.70"/>
    </edge>
    <edge id=":24760_5" function="internal">
        <lane id=":24760_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.28" shape="4537.38,2213.52,103.55 4541.02,2213.45,103.59 4544.52,2213.50,103.63 4548.01,2213.74,103.66 4551.62,2214.17,103.70"/>
    </edge>
    <edge id=":24825_0" function="internal">
        <lane id=":24825_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.26" shape="5111.44,2106.22,49.70 5100.64,2115.54,49.83"/>
    </edge>
    <edge id=":24825_1" function="internal">
        <lane id=":24825_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.38" length="3.96" shape="5111.44,2106.22,49.70 5108.07,2108.31,49.68"/>
    </edge>
    <edge id=":24825_6" function="internal">
        <lane id=":24825_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.38" length="10.40" shape="5108.07,2108.31,49.68 5104.88,2108.77,49.67 5101.88,2107.62,49.66 5099.05,2104.84,49.64"/>
    </edge>
    <edge id=":24825_2" function="internal">
        <lane id=":24825_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.73" length="9.04" shape="5101.59,2102.90,49.64 5103.37,2104.65,49.66 5105.26,2105.37,49.67 5107.27,2105.08,49.68 5109.39,2103.77,49.70"/>
    </edge>
    <edge id=":24825_3" function="internal">
        <lane id=":24825_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.51" length="14.22" shape="5101.59,2102.90,49.64 5103.54,2106.32,49.69 5104.03,2109.57,49.74 5103.07,2112.64,49.78 5100.64,2115.54,49.83"/>
    </edge>
    <edge id=":24825_4" function="internal">
        <lane id=":24825_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.89" length="9.34" shape="5098.51,2113.15,49.83 5100.08,2111.26,49.78 5100.69,2109.25,49.74 5100.35,2107.11,49.69 5099.05,2104.84,49.64"/>
    </edge>
    <edge id=":24825_5" function="internal">
        <lane id=":24825_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.36" shape="5098.51,2113.15,49.83 5109.39,2103.77,49.70"/>
    </edge>
    <edge id=":24848_0" function="internal">
        <lane id=":24848_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.57" length="9.07" shape="4450.75,1433.86,25.50 4453.03,1432.64,25.51 4454.17,1431.05,25.51 4454.17,1429.10,25.52 4453.02,1426.78,25.53"/>
    </edge>
    <edge id=":24848_1" function="internal">
        <lane id=":24848_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.86" shape="4450.75,1433.86,25.50 4453.88,1432.98,25.50 4456.53,1432.59,25.50 4459.18,1432.19,25.50 4462.30,1431.28,25.50"/>
    </edge>
    <edge id=":25062_0" function="internal">
        <lane id=":25062_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.54" shape="5050.62,1923.57,2.40 5036.16,1922.05,2.44"/>
    </edge>
    <edge id=":25062_1" function="internal">
        <lane id=":25062_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.37" length="4.22" shape="5050.62,1923.57,2.40 5046.75,1922.65,2.40 5046.56,1922.51,2.40"/>
    </edge>
    <edge id=":25062_6" function="internal">
        <lane id=":25062_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.37" length="10.18" shape="5046.56,1922.51,2.40 5044.18,1920.71,2.40 5042.89,1917.75,2.40 5042.90,1913.78,2.40"/>
    </edge>
    <edge id=":25062_2" function="internal">
        <lane id=":25062_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.73" length="9.04" shape="5046.07,1914.24,2.40 5046.06,1916.74,2.40 5046.87,1918.59,2.40 5048.49,1919.81,2.40 5050.91,1920.39,2.40"/>
    </edge>
    <edge id=":25062_3" function="internal">
        <lane id=":25062_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.46" length="14.31" shape="5046.07,1914.24,2.40 5044.97,1918.05,2.41 5042.95,1920.61,2.42 5040.01,1921.95,2.43 5036.16,1922.05,2.44"/>
    </edge>
    <edge id=":25062_4" function="internal">
        <lane id=":25062_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.83" length="9.24" shape="5036.54,1918.87,2.44 5039.01,1918.80,2.43 5040.89,1917.93,2.42 5042.19,1916.25,2.41 5042.90,1913.78,2.40"/>
    </edge>
    <edge id=":25062_5" function="internal">
        <lane id=":25062_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.45" shape="5036.54,1918.87,2.44 5050.91,1920.39,2.40"/>
    </edge>
    <edge id=":25170_0" function="internal">
        <lane id=":25170_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5344.94,1542.46,3.10 5346.27,1541.90,3.10 5347.16,1542.00,3.10 5347.61,1542.78,3.10 5347.62,1544.22,3.10"/>
    </edge>
    <edge id=":25252_0" function="internal">
        <lane id=":25252_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4872.24,1721.20,2.20 4871.25,1722.26,2.20 4870.40,1722.52,2.20 4869.67,1721.99,2.20 4869.08,1720.68,2.20"/>
    </edge>
    <edge id=":2553_0" function="internal">
        <lane id=":2553_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.98" length="8.32" shape="5455.51,2705.24,19.10 5456.58,2708.01,19.10 5456.67,2709.01,19.10 5455.78,2708.24,19.10 5453.92,2705.68,19.10"/>
    </edge>
    <edge id=":25733_0" function="internal">
        <lane id=":25733_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.48" length="12.17" shape="4502.01,1878.24,80.45 4499.58,1877.71,80.45 4497.06,1878.33,80.45 4494.46,1880.09,80.45 4491.78,1883.00,80.45"/>
    </edge>
    <edge id=":25733_1" function="internal">
        <lane id=":25733_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.08" length="15.84" shape="4502.01,1878.24,80.45 4498.39,1876.90,80.44 4494.46,1875.98,80.43 4490.45,1875.38,80.42 4486.57,1875.05,80.41"/>
    </edge>
    <edge id=":25733_2" function="internal">
        <lane id=":25733_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.52" length="17.02" shape="4486.77,1871.86,80.41 4490.82,1872.23,80.42 4495.23,1872.92,80.43 4499.54,1873.95,80.44 4503.35,1875.33,80.45"/>
    </edge>
    <edge id=":25733_3" function="internal">
        <lane id=":25733_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="5.55" shape="4486.77,1871.86,80.41 4492.00,1872.85,80.42 4492.17,1872.99,80.42"/>
    </edge>
    <edge id=":25733_6" function="internal">
        <lane id=":25733_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="11.87" shape="4492.17,1872.99,80.42 4494.58,1875.04,80.43 4494.51,1878.42,80.44 4491.78,1883.00,80.45"/>
    </edge>
    <edge id=":25733_4" function="internal">
        <lane id=":25733_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.38" length="9.34" shape="4489.26,1881.02,80.45 4490.72,1878.57,80.44 4490.76,1876.76,80.43 4489.38,1875.58,80.42 4486.57,1875.05,80.41"/>
    </edge>
    <edge id=":25733_5" function="internal">
        <lane id=":25733_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.01" length="16.47" shape="4489.26,1881.02,80.45 4492.77,1877.31,80.45 4496.29,1875.13,80.45 4499.81,1874.47,80.45 4503.35,1875.33,80.45"/>
    </edge>
    <edge id=":25766_0" function="internal">
        <lane id=":25766_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4696.57,2549.63,150.20 4696.06,2548.28,150.20 4696.20,2547.40,150.20 4696.99,2546.98,150.20 4698.43,2547.03,150.20"/>
    </edge>
    <edge id=":26023_0" function="internal">
        <lane id=":26023_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5463.37,2650.70,11.00 5463.02,2652.10,11.00 5462.40,2652.75,11.00 5461.51,2652.64,11.00 5460.35,2651.78,11.00"/>
    </edge>
    <edge id=":26127_0" function="internal">
        <lane id=":26127_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.74" shape="5248.50,1518.02,0.62 5246.11,1518.07,0.59 5244.29,1518.86,0.56 5243.02,1520.39,0.53 5242.30,1522.66,0.50"/>
    </edge>
    <edge id=":26127_1" function="internal">
        <lane id=":26127_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.80" shape="5248.50,1518.02,0.62 5244.96,1517.54,0.63 5241.68,1516.97,0.64 5238.41,1516.25,0.65 5234.97,1515.36,0.66"/>
    </edge>
    <edge id=":26127_2" function="internal">
        <lane id=":26127_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.32" shape="5235.82,1512.27,0.66 5239.20,1513.16,0.65 5242.30,1513.84,0.64 5245.42,1514.38,0.63 5248.88,1514.84,0.62"/>
    </edge>
    <edge id=":26127_3" function="internal">
        <lane id=":26127_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.49" length="3.79" shape="5235.82,1512.27,0.66 5239.17,1513.74,0.62 5239.26,1513.84,0.62"/>
    </edge>
    <edge id=":26127_6" function="internal">
        <lane id=":26127_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.49" length="9.87" shape="5239.26,1513.84,0.62 5241.36,1515.96,0.58 5242.41,1518.94,0.54 5242.30,1522.66,0.50"/>
    </edge>
    <edge id=":26127_4" function="internal">
        <lane id=":26127_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.86" length="8.89" shape="5239.15,1522.14,0.50 5239.22,1519.70,0.54 5238.55,1517.76,0.58 5237.13,1516.31,0.62 5234.97,1515.36,0.66"/>
    </edge>
    <edge id=":26127_5" function="internal">
        <lane id=":26127_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="13.74" shape="5239.15,1522.14,0.50 5240.27,1518.57,0.53 5242.27,1516.17,0.56 5245.14,1514.92,0.59 5248.88,1514.84,0.62"/>
    </edge>
    <edge id=":26241_0" function="internal">
        <lane id=":26241_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.59" length="11.35" shape="4946.00,2227.92,70.80 4943.68,2227.16,70.82 4941.18,2227.34,70.83 4938.50,2228.44,70.85 4935.65,2230.47,70.87"/>
    </edge>
    <edge id=":26241_1" function="internal">
        <lane id=":26241_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.96" shape="4946.00,2227.92,70.80 4932.76,2220.98,70.88"/>
    </edge>
    <edge id=":26241_2" function="internal">
        <lane id=":26241_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.04" shape="4934.21,2218.12,70.88 4947.54,2225.11,70.80"/>
    </edge>
    <edge id=":26241_3" function="internal">
        <lane id=":26241_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="4.68" shape="4934.21,2218.12,70.88 4938.05,2220.81,70.88"/>
    </edge>
    <edge id=":26241_6" function="internal">
        <lane id=":26241_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="11.31" shape="4938.05,2220.81,70.88 4939.56,2223.76,70.87 4938.76,2226.98,70.87 4935.65,2230.47,70.87"/>
    </edge>
    <edge id=":26241_4" function="internal">
        <lane id=":26241_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.48" length="9.14" shape="4933.58,2228.02,70.87 4935.36,2226.03,70.87 4935.82,2224.19,70.87 4934.95,2222.51,70.88 4932.76,2220.98,70.88"/>
    </edge>
    <edge id=":26241_5" function="internal">
        <lane id=":26241_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.12" length="15.21" shape="4933.58,2228.02,70.87 4937.28,2225.44,70.85 4940.84,2224.09,70.83 4944.26,2223.98,70.82 4947.54,2225.11,70.80"/>
    </edge>
    <edge id=":2634_0" function="internal">
        <lane id=":2634_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.83" shape="4548.31,1392.66,20.56 4546.40,1394.14,20.58 4545.41,1395.88,20.60 4545.32,1397.89,20.62 4546.13,1400.15,20.63"/>
    </edge>
    <edge id=":275_0" function="internal">
        <lane id=":275_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.54" shape="4878.54,1902.47,2.75 4864.17,1900.24,2.80"/>
    </edge>
    <edge id=":275_1" function="internal">
        <lane id=":275_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.47" length="4.10" shape="4878.54,1902.47,2.75 4874.86,1901.39,2.76 4874.66,1901.22,2.77"/>
    </edge>
    <edge id=":275_6" function="internal">
        <lane id=":275_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.47" length="10.23" shape="4874.66,1901.22,2.77 4872.36,1899.34,2.78 4871.04,1896.33,2.79 4870.91,1892.36,2.80"/>
    </edge>
    <edge id=":275_2" function="internal">
        <lane id=":275_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.85" length="9.31" shape="4874.09,1892.68,2.80 4874.17,1895.29,2.79 4875.02,1897.26,2.77 4876.62,1898.60,2.76 4878.98,1899.30,2.75"/>
    </edge>
    <edge id=":275_3" function="internal">
        <lane id=":275_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.36" length="14.45" shape="4874.09,1892.68,2.80 4873.12,1896.56,2.80 4871.15,1899.11,2.80 4868.16,1900.34,2.80 4864.17,1900.24,2.80"/>
    </edge>
    <edge id=":275_4" function="internal">
        <lane id=":275_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.72" length="9.04" shape="4864.70,1897.09,2.80 4867.20,1897.15,2.80 4869.07,1896.38,2.80 4870.30,1894.78,2.80 4870.91,1892.36,2.80"/>
    </edge>
    <edge id=":275_5" function="internal">
        <lane id=":275_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.45" shape="4864.70,1897.09,2.80 4878.98,1899.30,2.75"/>
    </edge>
    <edge id=":2934_0" function="internal">
        <lane id=":2934_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="9.04" shape="4598.83,1575.48,8.60 4596.35,1575.60,8.60 4594.51,1576.47,8.60 4593.29,1578.12,8.60 4592.71,1580.52,8.60"/>
    </edge>
    <edge id=":2934_1" function="internal">
        <lane id=":2934_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="14.21" shape="4598.83,1575.48,8.60 4595.04,1574.57,8.59 4592.46,1572.65,8.59 4591.10,1569.75,8.58 4590.94,1565.86,8.57"/>
    </edge>
    <edge id=":2934_2" function="internal">
        <lane id=":2934_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="9.03" shape="4594.12,1566.18,8.57 4594.22,1568.66,8.58 4595.09,1570.50,8.59 4596.73,1571.72,8.59 4599.14,1572.30,8.60"/>
    </edge>
    <edge id=":2934_3" function="internal">
        <lane id=":2934_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.41" shape="4594.12,1566.18,8.57 4592.71,1580.52,8.60"/>
    </edge>
    <edge id=":2934_4" function="internal">
        <lane id=":2934_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.43" shape="4589.52,1580.22,8.60 4590.94,1565.86,8.57"/>
    </edge>
    <edge id=":2934_5" function="internal">
        <lane id=":2934_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="4.09" shape="4589.52,1580.22,8.60 4590.44,1576.44,8.60 4590.56,1576.28,8.60"/>
    </edge>
    <edge id=":2934_6" function="internal">
        <lane id=":2934_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="10.12" shape="4590.56,1576.28,8.60 4592.34,1573.86,8.60 4595.24,1572.48,8.60 4599.14,1572.30,8.60"/>
    </edge>
    <edge id=":3088_0" function="internal">
        <lane id=":3088_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5462.57,2684.07,17.10 5462.47,2685.51,17.10 5461.98,2686.26,17.10 5461.08,2686.31,17.10 5459.79,2685.67,17.10"/>
    </edge>
    <edge id=":3149_0" function="internal">
        <lane id=":3149_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.12" length="8.68" shape="4523.71,1412.46,21.10 4522.24,1410.36,21.12 4521.41,1408.79,21.13 4520.94,1407.07,21.14 4520.58,1404.53,21.16"/>
    </edge>
    <edge id=":3149_1" function="internal">
        <lane id=":3149_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.80" length="7.56" shape="4517.01,1410.48,21.10 4518.78,1409.52,21.11 4519.97,1408.21,21.13 4520.57,1406.55,21.14 4520.58,1404.53,21.16"/>
    </edge>
    <edge id=":3197_0" function="internal">
        <lane id=":3197_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.20" length="12.03" shape="4960.65,1942.89,22.90 4958.21,1943.07,22.92 4955.73,1944.09,22.94 4953.19,1945.96,22.96 4950.60,1948.68,22.99"/>
    </edge>
    <edge id=":3197_1" function="internal">
        <lane id=":3197_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" shape="4960.65,1942.89,22.90 4956.93,1942.41,22.86 4953.24,1941.75,22.82 4949.58,1940.95,22.78 4945.93,1940.07,22.73"/>
    </edge>
    <edge id=":3197_2" function="internal">
        <lane id=":3197_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.53" shape="4946.71,1936.97,22.73 4950.28,1937.84,22.78 4953.79,1938.60,22.82 4957.32,1939.24,22.86 4960.97,1939.70,22.90"/>
    </edge>
    <edge id=":3197_3" function="internal">
        <lane id=":3197_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.17" length="4.65" shape="4946.71,1936.97,22.73 4951.03,1938.70,22.81"/>
    </edge>
    <edge id=":3197_6" function="internal">
        <lane id=":3197_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.17" length="11.60" shape="4951.03,1938.70,22.81 4951.19,1938.76,22.81 4953.33,1941.31,22.86 4953.13,1944.62,22.91 4950.60,1948.68,22.99"/>
    </edge>
    <edge id=":3197_4" function="internal">
        <lane id=":3197_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.01" length="21.38" shape="4948.09,1946.35,23.01 4955.08,1945.60,22.92 4957.06,1944.30,22.89 4954.01,1942.45,22.84 4945.93,1940.07,22.73"/>
    </edge>
    <edge id=":3197_5" function="internal">
        <lane id=":3197_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.76" shape="4948.09,1946.35,23.01 4951.51,1945.14,22.98 4954.54,1942.75,22.95 4957.56,1940.50,22.93 4960.97,1939.70,22.90"/>
    </edge>
    <edge id=":3328_0" function="internal">
        <lane id=":3328_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.89" shape="4687.70,2250.79,98.20 4685.55,2247.75,98.20 4683.18,2244.90,98.20 4680.64,2242.18,98.20 4678.02,2239.51,98.20"/>
    </edge>
    <edge id=":3328_1" function="internal">
        <lane id=":3328_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.70" length="15.82" shape="4687.70,2250.79,98.20 4686.26,2247.29,98.19 4685.78,2243.33,98.17 4685.98,2239.23,98.15 4686.59,2235.34,98.14"/>
    </edge>
    <edge id=":3328_2" function="internal">
        <lane id=":3328_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.28" length="13.50" shape="4689.73,2235.96,98.13 4689.05,2239.49,98.15 4688.70,2242.78,98.17 4689.03,2245.94,98.18 4690.40,2249.08,98.20"/>
    </edge>
    <edge id=":3328_3" function="internal">
        <lane id=":3328_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="4.14" shape="4689.73,2235.96,98.13 4688.41,2239.89,98.15"/>
    </edge>
    <edge id=":3328_6" function="internal">
        <lane id=":3328_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="13.19" shape="4688.41,2239.89,98.15 4688.05,2240.98,98.15 4685.54,2243.24,98.17 4682.20,2242.75,98.18 4678.02,2239.51,98.20"/>
    </edge>
    <edge id=":3328_4" function="internal">
        <lane id=":3328_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.39" length="9.33" shape="4680.29,2237.25,98.20 4682.54,2239.00,98.18 4684.33,2239.26,98.17 4685.69,2238.04,98.16 4686.59,2235.34,98.14"/>
    </edge>
    <edge id=":3328_5" function="internal">
        <lane id=":3328_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.59" shape="4680.29,2237.25,98.20 4682.98,2240.00,98.20 4685.66,2242.91,98.20 4688.19,2245.95,98.20 4690.40,2249.08,98.20"/>
    </edge>
    <edge id=":3391_0" function="internal">
        <lane id=":3391_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.48" length="5.54" shape="5248.45,2136.91,41.40 5247.13,2135.96,41.46 5246.09,2135.48,41.50 5244.95,2135.35,41.54 5243.33,2135.46,41.60"/>
    </edge>
    <edge id=":3391_1" function="internal">
        <lane id=":3391_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.20" length="7.12" shape="5247.14,2128.37,41.60 5247.22,2129.97,41.56 5247.79,2131.51,41.51 5248.85,2132.97,41.47 5250.38,2134.36,41.41"/>
    </edge>
    <edge id=":3391_2" function="internal">
        <lane id=":3391_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="8.63" shape="5247.14,2128.37,41.60 5246.65,2131.35,41.60 5245.86,2133.53,41.60 5244.75,2134.90,41.60 5243.33,2135.46,41.60"/>
    </edge>
    <edge id=":3391_3" function="internal">
        <lane id=":3391_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.14" length="7.98" shape="5243.01,2132.28,41.40 5245.34,2132.11,41.40 5246.98,2132.30,41.41 5248.48,2133.00,41.41 5250.38,2134.36,41.41"/>
    </edge>
    <edge id=":347_0" function="internal">
        <lane id=":347_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.60" length="7.16" shape="4442.41,1626.68,26.88 4440.98,1625.38,26.86 4440.24,1623.91,26.85 4440.21,1622.26,26.84 4440.88,1620.45,26.82"/>
    </edge>
    <edge id=":347_1" function="internal">
        <lane id=":347_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.67" length="2.39" shape="4443.70,1621.96,26.82 4443.48,1622.56,26.84 4443.49,1623.11,26.85 4443.73,1623.60,26.87 4444.21,1624.03,26.89"/>
    </edge>
    <edge id=":3487_0" function="internal">
        <lane id=":3487_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.75" length="9.24" shape="5203.48,2301.49,43.85 5201.64,2299.64,43.86 5199.71,2298.84,43.87 5197.68,2299.10,43.89 5195.56,2300.42,43.90"/>
    </edge>
    <edge id=":3487_1" function="internal">
        <lane id=":3487_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.32" length="14.72" shape="5203.48,2301.49,43.85 5201.50,2297.88,43.86 5201.27,2294.64,43.87 5202.79,2291.77,43.89 5206.05,2289.27,43.90"/>
    </edge>
    <edge id=":3487_2" function="internal">
        <lane id=":3487_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.66" length="9.05" shape="5207.62,2292.06,43.90 5205.61,2293.60,43.89 5204.68,2295.36,43.87 5204.82,2297.35,43.86 5206.04,2299.57,43.85"/>
    </edge>
    <edge id=":3487_3" function="internal">
        <lane id=":3487_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.70" shape="5207.62,2292.06,43.90 5204.43,2293.94,43.90 5201.38,2295.94,43.90 5198.44,2298.09,43.90 5195.56,2300.42,43.90"/>
    </edge>
    <edge id=":3487_4" function="internal">
        <lane id=":3487_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.31" shape="5193.49,2297.98,43.90 5196.44,2295.60,43.90 5199.56,2293.33,43.90 5202.78,2291.21,43.90 5206.05,2289.27,43.90"/>
    </edge>
    <edge id=":3487_5" function="internal">
        <lane id=":3487_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="4.29" shape="5193.49,2297.98,43.90 5196.87,2295.87,43.89 5197.17,2295.83,43.88"/>
    </edge>
    <edge id=":3487_6" function="internal">
        <lane id=":3487_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="10.34" shape="5197.17,2295.83,43.88 5200.09,2295.43,43.87 5203.15,2296.67,43.86 5206.04,2299.57,43.85"/>
    </edge>
    <edge id=":3859_0" function="internal">
        <lane id=":3859_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.26" shape="4717.00,1725.73,4.18 4716.57,1734.98,4.12"/>
    </edge>
    <edge id=":3859_1" function="internal">
        <lane id=":3859_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.63" length="7.67" shape="4717.00,1725.73,4.18 4716.58,1728.43,4.19 4715.85,1730.35,4.19 4714.84,1731.48,4.20 4713.52,1731.83,4.20"/>
    </edge>
    <edge id=":3859_2" function="internal">
        <lane id=":3859_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.61" length="7.69" shape="4713.62,1728.63,4.20 4714.92,1729.06,4.19 4715.85,1730.26,4.17 4716.40,1732.24,4.15 4716.57,1734.98,4.12"/>
    </edge>
    <edge id=":4132_0" function="internal">
        <lane id=":4132_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.17" shape="4727.43,1617.48,3.81 4726.78,1620.12,3.81 4726.39,1621.95,3.81 4726.15,1623.80,3.81 4725.89,1626.51,3.82"/>
    </edge>
    <edge id=":4132_1" function="internal">
        <lane id=":4132_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.60" length="7.74" shape="4727.43,1617.48,3.81 4726.57,1620.11,3.79 4725.54,1621.88,3.77 4724.32,1622.79,3.76 4722.92,1622.86,3.75"/>
    </edge>
    <edge id=":4132_2" function="internal">
        <lane id=":4132_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.72" length="7.67" shape="4723.68,1619.75,3.76 4724.85,1620.42,3.77 4725.61,1621.77,3.78 4725.96,1623.80,3.80 4725.89,1626.51,3.82"/>
    </edge>
    <edge id=":4403_0" function="internal">
        <lane id=":4403_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.48" shape="4798.64,1872.53,2.80 4782.39,1869.78,2.74"/>
    </edge>
    <edge id=":4403_1" function="internal">
        <lane id=":4403_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.32" length="3.58" shape="4798.64,1872.53,2.80 4795.57,1871.48,2.79 4795.30,1871.28,2.79"/>
    </edge>
    <edge id=":4403_6" function="internal">
        <lane id=":4403_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.32" length="13.31" shape="4795.30,1871.28,2.79 4792.51,1869.28,2.77 4789.49,1865.95,2.76 4786.48,1861.48,2.74"/>
    </edge>
    <edge id=":4403_2" function="internal">
        <lane id=":4403_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.87" length="14.11" shape="4789.23,1859.85,2.74 4791.81,1863.74,2.76 4794.32,1866.62,2.77 4796.76,1868.50,2.79 4799.14,1869.37,2.80"/>
    </edge>
    <edge id=":4403_3" function="internal">
        <lane id=":4403_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="18.41" shape="4789.23,1859.85,2.74 4791.57,1865.13,2.74 4791.21,1868.54,2.74 4788.15,1870.09,2.74 4782.39,1869.78,2.74"/>
    </edge>
    <edge id=":4403_4" function="internal">
        <lane id=":4403_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.35" length="9.53" shape="4782.94,1866.63,2.73 4785.93,1866.79,2.73 4787.51,1865.99,2.73 4787.69,1864.22,2.74 4786.48,1861.48,2.74"/>
    </edge>
    <edge id=":4403_5" function="internal">
        <lane id=":4403_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.43" shape="4782.94,1866.63,2.73 4799.14,1869.37,2.80"/>
    </edge>
    <edge id=":4484_0" function="internal">
        <lane id=":4484_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="13.13" shape="5376.71,2177.01,34.03 5375.93,2173.69,34.04 5374.54,2170.95,34.06 5372.66,2168.43,34.08 5370.39,2165.76,34.10"/>
    </edge>
    <edge id=":4484_1" function="internal">
        <lane id=":4484_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.26" length="14.90" shape="5376.71,2177.01,34.03 5376.66,2173.31,34.08 5377.25,2169.66,34.14 5378.28,2166.06,34.20 5379.56,2162.53,34.25"/>
    </edge>
    <edge id=":4484_2" function="internal">
        <lane id=":4484_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.83" length="13.39" shape="5382.55,2163.66,34.25 5381.30,2166.96,34.19 5380.33,2170.04,34.14 5379.80,2173.16,34.08 5379.89,2176.63,34.03"/>
    </edge>
    <edge id=":4484_3" function="internal">
        <lane id=":4484_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.16" length="4.46" shape="5382.55,2163.66,34.25 5380.42,2167.59,34.21"/>
    </edge>
    <edge id=":4484_6" function="internal">
        <lane id=":4484_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.16" length="12.19" shape="5380.42,2167.59,34.21 5380.17,2168.04,34.20 5377.36,2169.85,34.17 5374.10,2169.09,34.14 5370.39,2165.76,34.10"/>
    </edge>
    <edge id=":4484_4" function="internal">
        <lane id=":4484_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.43" length="9.22" shape="5372.83,2163.69,34.10 5374.88,2165.53,34.15 5376.68,2165.95,34.18 5378.24,2164.95,34.21 5379.56,2162.53,34.25"/>
    </edge>
    <edge id=":4484_5" function="internal">
        <lane id=":4484_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.85" length="14.95" shape="5372.83,2163.69,34.10 5375.22,2166.62,34.08 5377.35,2169.72,34.06 5378.99,2173.05,34.04 5379.89,2176.63,34.03"/>
    </edge>
    <edge id=":4731_0" function="internal">
        <lane id=":4731_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.75" length="8.14" shape="4791.38,2289.57,90.20 4790.59,2288.61,90.23 4789.97,2287.02,90.27 4789.51,2284.78,90.32 4789.21,2281.90,90.39"/>
    </edge>
    <edge id=":4731_1" function="internal">
        <lane id=":4731_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.45" length="9.09" shape="4787.10,2290.51,90.20 4788.38,2288.15,90.26 4789.08,2286.41,90.30 4789.31,2284.56,90.33 4789.21,2281.90,90.39"/>
    </edge>
    <edge id=":4731_2" function="internal">
        <lane id=":4731_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.54" length="8.10" shape="4787.10,2290.51,90.20 4788.68,2288.15,90.20 4790.23,2286.78,90.20 4791.76,2286.39,90.20 4793.27,2286.98,90.20"/>
    </edge>
    <edge id=":4811_0" function="internal">
        <lane id=":4811_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.05" shape="5176.67,1921.97,1.90 5173.40,1920.87,1.90 5170.43,1920.06,1.90 5167.41,1919.45,1.90 5164.00,1918.95,1.90"/>
    </edge>
    <edge id=":4811_1" function="internal">
        <lane id=":4811_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.59" length="3.68" shape="5176.67,1921.97,1.90 5173.52,1920.29,1.90 5173.45,1920.21,1.90"/>
    </edge>
    <edge id=":4811_6" function="internal">
        <lane id=":4811_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.59" length="9.94" shape="5173.45,1920.21,1.90 5171.47,1917.93,1.90 5170.51,1914.88,1.90 5170.65,1911.15,1.90"/>
    </edge>
    <edge id=":4811_2" function="internal">
        <lane id=":4811_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.98" length="9.11" shape="5173.81,1911.68,1.90 5173.71,1914.20,1.90 5174.33,1916.26,1.90 5175.68,1917.85,1.90 5177.76,1918.96,1.90"/>
    </edge>
    <edge id=":4811_3" function="internal">
        <lane id=":4811_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="13.80" shape="5173.81,1911.68,1.90 5172.67,1915.27,1.90 5170.65,1917.67,1.90 5167.76,1918.90,1.90 5164.00,1918.95,1.90"/>
    </edge>
    <edge id=":4811_4" function="internal">
        <lane id=":4811_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.78" shape="5164.41,1915.77,1.90 5166.81,1915.74,1.90 5168.64,1914.96,1.90 5169.93,1913.43,1.90 5170.65,1911.15,1.90"/>
    </edge>
    <edge id=":4811_5" function="internal">
        <lane id=":4811_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.75" shape="5164.41,1915.77,1.90 5167.93,1916.30,1.90 5171.18,1916.97,1.90 5174.38,1917.84,1.90 5177.76,1918.96,1.90"/>
    </edge>
    <edge id=":5074_0" function="internal">
        <lane id=":5074_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.34" length="9.64" shape="5254.86,2251.15,38.50 5252.56,2249.14,38.50 5250.83,2248.80,38.50 5249.66,2250.12,38.50 5249.05,2253.11,38.50"/>
    </edge>
    <edge id=":5074_1" function="internal">
        <lane id=":5074_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.71" shape="5254.86,2251.15,38.50 5252.17,2248.17,38.50 5249.31,2244.90,38.50 5246.53,2241.58,38.50 5244.07,2238.41,38.50"/>
    </edge>
    <edge id=":5074_2" function="internal">
        <lane id=":5074_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.38" shape="5246.65,2236.52,38.50 5249.08,2239.65,38.50 5251.79,2242.89,38.50 5254.58,2246.06,38.50 5257.23,2249.01,38.50"/>
    </edge>
    <edge id=":5074_3" function="internal">
        <lane id=":5074_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.18" length="3.27" shape="5246.65,2236.52,38.50 5248.04,2239.48,38.50"/>
    </edge>
    <edge id=":5074_6" function="internal">
        <lane id=":5074_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.18" length="13.77" shape="5248.04,2239.48,38.50 5248.33,2240.11,38.50 5249.12,2244.46,38.50 5249.27,2248.98,38.50 5249.05,2253.11,38.50"/>
    </edge>
    <edge id=":5074_4" function="internal">
        <lane id=":5074_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.78" length="14.85" shape="5245.86,2252.83,38.50 5246.18,2249.05,38.50 5246.23,2245.27,38.50 5245.65,2241.66,38.50 5244.07,2238.41,38.50"/>
    </edge>
    <edge id=":5074_5" function="internal">
        <lane id=":5074_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.16" length="18.87" shape="5245.86,2252.83,38.50 5247.06,2246.98,38.50 5249.35,2244.39,38.50 5252.74,2245.07,38.50 5257.23,2249.01,38.50"/>
    </edge>
    <edge id=":5138_0" function="internal">
        <lane id=":5138_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.76" length="9.03" shape="5075.18,1907.47,1.90 5072.70,1907.50,1.90 5070.84,1908.32,1.90 5069.59,1909.93,1.90 5068.96,1912.33,1.90"/>
    </edge>
    <edge id=":5138_1" function="internal">
        <lane id=":5138_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="5075.18,1907.47,1.90 5060.90,1905.62,1.84"/>
    </edge>
    <edge id=":5138_2" function="internal">
        <lane id=":5138_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.40" shape="5061.31,1902.44,1.84 5075.59,1904.29,1.90"/>
    </edge>
    <edge id=":5138_3" function="internal">
        <lane id=":5138_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="4.04" shape="5061.31,1902.44,1.84 5065.04,1903.48,1.85 5065.17,1903.59,1.85"/>
    </edge>
    <edge id=":5138_6" function="internal">
        <lane id=":5138_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.43" length="10.17" shape="5065.17,1903.59,1.85 5067.55,1905.48,1.87 5068.86,1908.43,1.88 5068.96,1912.33,1.90"/>
    </edge>
    <edge id=":5138_4" function="internal">
        <lane id=":5138_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.80" length="9.10" shape="5065.78,1911.96,1.90 5065.72,1909.46,1.88 5064.88,1907.56,1.87 5063.28,1906.28,1.85 5060.90,1905.62,1.84"/>
    </edge>
    <edge id=":5138_5" function="internal">
        <lane id=":5138_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="14.24" shape="5065.78,1911.96,1.90 5066.77,1908.18,1.90 5068.74,1905.64,1.90 5071.68,1904.35,1.90 5075.59,1904.29,1.90"/>
    </edge>
    <edge id=":5800_0" function="internal">
        <lane id=":5800_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.50" length="11.45" shape="5084.59,2083.65,50.50 5082.56,2081.26,50.50 5080.24,2079.79,50.50 5077.64,2079.26,50.50 5074.76,2079.65,50.50"/>
    </edge>
    <edge id=":5800_1" function="internal">
        <lane id=":5800_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.77" shape="5084.59,2083.65,50.50 5082.55,2080.36,50.51 5080.62,2076.84,50.51 5078.88,2073.22,50.52 5077.42,2069.63,50.53"/>
    </edge>
    <edge id=":5800_2" function="internal">
        <lane id=":5800_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.26" length="15.13" shape="5084.59,2083.65,50.50 5082.76,2079.77,50.50 5082.79,2076.50,50.50 5084.68,2073.83,50.50 5088.45,2071.77,50.50"/>
    </edge>
    <edge id=":5800_3" function="internal">
        <lane id=":5800_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.59" length="9.07" shape="5089.57,2074.76,50.50 5087.32,2076.00,50.50 5086.18,2077.60,50.50 5086.16,2079.56,50.50 5087.26,2081.88,50.50"/>
    </edge>
    <edge id=":5800_4" function="internal">
        <lane id=":5800_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.60" shape="5089.57,2074.76,50.50 5074.76,2079.65,50.50"/>
    </edge>
    <edge id=":5800_5" function="internal">
        <lane id=":5800_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.50" length="4.77" shape="5089.57,2074.76,50.50 5085.43,2075.71,50.51 5084.91,2075.63,50.51"/>
    </edge>
    <edge id=":5800_12" function="internal">
        <lane id=":5800_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.50" length="10.28" shape="5084.91,2075.63,50.51 5082.02,2075.17,50.52 5079.35,2073.15,50.52 5077.42,2069.63,50.53"/>
    </edge>
    <edge id=":5800_6" function="internal">
        <lane id=":5800_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.88" length="9.88" shape="5080.42,2068.53,50.53 5081.68,2070.79,50.52 5083.44,2072.08,50.52 5085.69,2072.41,50.51 5088.45,2071.77,50.50"/>
    </edge>
    <edge id=":5800_7" function="internal">
        <lane id=":5800_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.04" shape="5080.42,2068.53,50.53 5081.83,2072.01,50.52 5083.45,2075.40,50.51 5085.27,2078.70,50.51 5087.26,2081.88,50.50"/>
    </edge>
    <edge id=":5800_8" function="internal">
        <lane id=":5800_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.35" length="14.50" shape="5080.42,2068.53,50.53 5081.26,2072.46,50.52 5080.59,2075.62,50.51 5078.43,2078.02,50.51 5074.76,2079.65,50.50"/>
    </edge>
    <edge id=":5800_9" function="internal">
        <lane id=":5800_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.71" length="9.04" shape="5073.89,2076.57,50.50 5076.17,2075.55,50.51 5077.53,2074.06,50.51 5077.94,2072.08,50.52 5077.42,2069.63,50.53"/>
    </edge>
    <edge id=":5800_10" function="internal">
        <lane id=":5800_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.33" shape="5073.89,2076.57,50.50 5088.45,2071.77,50.50"/>
    </edge>
    <edge id=":5800_11" function="internal">
        <lane id=":5800_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.04" length="3.88" shape="5073.89,2076.57,50.50 5077.73,2076.04,50.50"/>
    </edge>
    <edge id=":5800_13" function="internal">
        <lane id=":5800_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.04" length="11.64" shape="5077.73,2076.04,50.50 5077.84,2076.02,50.50 5081.38,2076.72,50.50 5084.52,2078.68,50.50 5087.26,2081.88,50.50"/>
    </edge>
    <edge id=":5817_0" function="internal">
        <lane id=":5817_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5345.39,2132.97,36.40 5345.42,2131.53,36.40 5345.89,2130.77,36.40 5346.78,2130.68,36.40 5348.09,2131.27,36.40"/>
    </edge>
    <edge id=":5837_0" function="internal">
        <lane id=":5837_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.06" shape="4675.80,1574.24,5.56 4673.76,1588.14,5.51"/>
    </edge>
    <edge id=":5837_1" function="internal">
        <lane id=":5837_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="3.75" shape="4675.80,1574.24,5.56 4674.59,1577.79,5.63"/>
    </edge>
    <edge id=":5837_6" function="internal">
        <lane id=":5837_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.53" length="10.39" shape="4674.59,1577.79,5.63 4672.49,1580.21,5.70 4669.48,1581.51,5.76 4665.59,1581.68,5.84"/>
    </edge>
    <edge id=":5837_2" function="internal">
        <lane id=":5837_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.91" length="9.32" shape="4665.87,1578.50,5.84 4668.47,1578.39,5.76 4670.46,1577.55,5.70 4671.86,1575.97,5.63 4672.66,1573.65,5.56"/>
    </edge>
    <edge id=":5837_3" function="internal">
        <lane id=":5837_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="14.28" shape="4665.87,1578.50,5.84 4669.69,1579.40,5.75 4672.28,1581.31,5.68 4673.63,1584.22,5.60 4673.76,1588.14,5.51"/>
    </edge>
    <edge id=":5837_4" function="internal">
        <lane id=":5837_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.75" length="9.04" shape="4670.58,1587.79,5.51 4670.50,1585.31,5.60 4669.64,1583.46,5.68 4668.00,1582.25,5.75 4665.59,1581.68,5.84"/>
    </edge>
    <edge id=":5837_5" function="internal">
        <lane id=":5837_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.29" shape="4670.58,1587.79,5.51 4672.66,1573.65,5.56"/>
    </edge>
    <edge id=":5851_0" function="internal">
        <lane id=":5851_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.82" length="7.33" shape="4545.80,1406.49,19.70 4545.53,1408.40,19.72 4545.86,1410.09,19.73 4546.78,1411.55,19.75 4548.30,1412.78,19.77"/>
    </edge>
    <edge id=":5851_1" function="internal">
        <lane id=":5851_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.74" length="8.35" shape="4545.80,1406.49,19.70 4545.10,1408.85,19.68 4544.40,1410.41,19.66 4543.36,1411.77,19.65 4541.63,1413.53,19.63"/>
    </edge>
    <edge id=":5889_0" function="internal">
        <lane id=":5889_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.14" length="10.38" shape="4761.97,2379.18,108.01 4759.94,2377.00,108.06 4757.81,2375.45,108.11 4755.58,2374.51,108.16 4753.26,2374.20,108.20"/>
    </edge>
    <edge id=":5889_1" function="internal">
        <lane id=":5889_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="14.11" shape="4761.97,2379.18,108.01 4760.02,2375.85,108.06 4759.59,2372.69,108.10 4760.68,2369.69,108.15 4763.31,2366.86,108.20"/>
    </edge>
    <edge id=":5889_2" function="internal">
        <lane id=":5889_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.98" shape="4765.33,2369.34,108.20 4763.65,2371.15,108.15 4762.96,2373.05,108.10 4763.23,2375.07,108.06 4764.48,2377.19,108.00"/>
    </edge>
    <edge id=":5889_3" function="internal">
        <lane id=":5889_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.70" length="13.30" shape="4765.33,2369.34,108.20 4762.51,2371.43,108.20 4759.71,2372.95,108.20 4756.71,2373.88,108.20 4753.26,2374.20,108.20"/>
    </edge>
    <edge id=":5889_4" function="internal">
        <lane id=":5889_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.24" length="11.20" shape="4753.26,2371.00,108.20 4756.39,2370.80,108.20 4758.70,2370.11,108.20 4760.81,2368.83,108.20 4763.31,2366.86,108.20"/>
    </edge>
    <edge id=":5889_5" function="internal">
        <lane id=":5889_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.65" length="3.08" shape="4753.26,2371.00,108.20 4756.32,2371.39,108.15"/>
    </edge>
    <edge id=":5889_6" function="internal">
        <lane id=":5889_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.65" length="10.17" shape="4756.32,2371.39,108.15 4759.20,2372.55,108.11 4761.92,2374.48,108.06 4764.48,2377.19,108.00"/>
    </edge>
    <edge id=":5963_0" function="internal">
        <lane id=":5963_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.47" length="9.15" shape="4926.16,2272.82,72.59 4924.29,2270.90,72.62 4922.49,2270.32,72.64 4920.77,2271.10,72.67 4919.13,2273.23,72.70"/>
    </edge>
    <edge id=":5963_1" function="internal">
        <lane id=":5963_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.31" length="14.57" shape="4926.16,2272.82,72.59 4924.02,2269.79,72.61 4922.15,2266.69,72.64 4920.68,2263.42,72.67 4919.76,2259.88,72.70"/>
    </edge>
    <edge id=":5963_2" function="internal">
        <lane id=":5963_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.88" length="13.08" shape="4922.92,2259.37,72.70 4923.75,2262.69,72.67 4925.02,2265.49,72.64 4926.69,2268.11,72.62 4928.74,2270.92,72.59"/>
    </edge>
    <edge id=":5963_3" function="internal">
        <lane id=":5963_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.00" length="3.13" shape="4922.92,2259.37,72.70 4923.00,2262.50,72.70"/>
    </edge>
    <edge id=":5963_6" function="internal">
        <lane id=":5963_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.00" length="11.52" shape="4923.00,2262.50,72.70 4923.02,2263.01,72.70 4922.25,2266.52,72.70 4920.88,2269.93,72.70 4919.13,2273.23,72.70"/>
    </edge>
    <edge id=":5963_4" function="internal">
        <lane id=":5963_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.57" length="12.56" shape="4916.35,2271.65,72.70 4918.04,2268.67,72.70 4919.29,2265.99,72.70 4919.92,2263.19,72.70 4919.76,2259.88,72.70"/>
    </edge>
    <edge id=":5963_5" function="internal">
        <lane id=":5963_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.18" length="16.12" shape="4916.35,2271.65,72.70 4919.24,2267.89,72.67 4922.27,2266.52,72.64 4925.43,2267.53,72.62 4928.74,2270.92,72.59"/>
    </edge>
    <edge id=":5975_0" function="internal">
        <lane id=":5975_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.42" shape="5073.06,1926.03,2.90 5058.72,1924.47,2.90"/>
    </edge>
    <edge id=":5975_1" function="internal">
        <lane id=":5975_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="4.09" shape="5073.06,1926.03,2.90 5069.27,1925.07,2.90 5069.13,1924.95,2.90"/>
    </edge>
    <edge id=":5975_6" function="internal">
        <lane id=":5975_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.41" length="10.14" shape="5069.13,1924.95,2.90 5066.72,1923.13,2.90 5065.39,1920.21,2.90 5065.28,1916.31,2.90"/>
    </edge>
    <edge id=":5975_2" function="internal">
        <lane id=":5975_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="9.03" shape="5068.46,1916.67,2.90 5068.53,1919.15,2.90 5069.37,1921.00,2.90 5070.99,1922.24,2.90 5073.40,1922.84,2.90"/>
    </edge>
    <edge id=":5975_3" function="internal">
        <lane id=":5975_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="14.21" shape="5068.46,1916.67,2.90 5067.47,1920.45,2.90 5065.52,1923.00,2.90 5062.60,1924.34,2.90 5058.72,1924.47,2.90"/>
    </edge>
    <edge id=":5975_4" function="internal">
        <lane id=":5975_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="9.07" shape="5059.07,1921.29,2.90 5061.55,1921.21,2.90 5063.40,1920.35,2.90 5064.65,1918.72,2.90 5065.28,1916.31,2.90"/>
    </edge>
    <edge id=":5975_5" function="internal">
        <lane id=":5975_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.41" shape="5059.07,1921.29,2.90 5073.40,1922.84,2.90"/>
    </edge>
    <edge id=":6142_0" function="internal">
        <lane id=":6142_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.57" length="6.22" shape="4481.43,2140.68,76.10 4480.98,2138.33,76.10 4481.32,2135.98,76.10 4481.95,2134.67,76.10"/>
    </edge>
    <edge id=":6142_2" function="internal">
        <lane id=":6142_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.57" length="4.13" shape="4481.95,2134.67,76.10 4482.44,2133.65,76.10 4484.36,2131.34,76.10"/>
    </edge>
    <edge id=":6142_1" function="internal">
        <lane id=":6142_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.46" length="9.17" shape="4477.55,2129.80,76.10 4478.80,2132.21,76.10 4480.35,2133.26,76.10 4482.20,2132.97,76.10 4484.36,2131.34,76.10"/>
    </edge>
    <edge id=":6224_0" function="internal">
        <lane id=":6224_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.06" shape="4609.97,1984.96,65.00 4607.79,1987.00,65.04 4606.27,1988.37,65.07 4604.83,1989.82,65.09 4602.90,1992.09,65.13"/>
    </edge>
    <edge id=":6224_1" function="internal">
        <lane id=":6224_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.23" shape="4603.46,1985.62,65.03 4604.81,1984.86,65.02 4605.74,1984.33,65.02 4606.60,1983.71,65.01 4607.74,1982.66,65.00"/>
    </edge>
    <edge id=":6359_0" function="internal">
        <lane id=":6359_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.55" length="18.53" shape="4798.31,1683.58,1.85 4795.89,1687.10,1.88 4792.54,1690.75,1.92 4788.88,1694.14,1.96 4785.54,1696.88,1.99"/>
    </edge>
    <edge id=":6359_1" function="internal">
        <lane id=":6359_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.49" length="4.08" shape="4798.31,1683.58,1.85 4796.02,1686.31,1.84 4795.55,1686.55,1.83"/>
    </edge>
    <edge id=":6359_6" function="internal">
        <lane id=":6359_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.49" length="14.01" shape="4795.55,1686.55,1.83 4792.53,1688.06,1.82 4787.85,1688.83,1.80 4781.97,1688.62,1.78"/>
    </edge>
    <edge id=":6359_2" function="internal">
        <lane id=":6359_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.01" length="14.29" shape="4782.31,1685.43,1.78 4787.18,1685.66,1.80 4791.00,1685.18,1.82 4793.77,1684.00,1.84 4795.48,1682.10,1.85"/>
    </edge>
    <edge id=":6359_3" function="internal">
        <lane id=":6359_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.17" length="19.58" shape="4782.31,1685.43,1.78 4788.45,1686.79,1.85 4791.04,1689.15,1.89 4790.07,1692.52,1.93 4785.54,1696.88,1.99"/>
    </edge>
    <edge id=":6359_4" function="internal">
        <lane id=":6359_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.33" length="9.80" shape="4783.59,1694.35,1.99 4785.85,1692.16,1.92 4786.34,1690.48,1.89 4785.04,1689.30,1.85 4781.97,1688.62,1.78"/>
    </edge>
    <edge id=":6359_5" function="internal">
        <lane id=":6359_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.16" length="17.18" shape="4783.59,1694.35,1.99 4786.79,1691.77,1.96 4790.14,1688.74,1.92 4793.19,1685.45,1.88 4795.48,1682.10,1.85"/>
    </edge>
    <edge id=":6447_0" function="internal">
        <lane id=":6447_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5547.92,1797.56,1.80 5548.10,1798.99,1.80 5547.76,1799.82,1.80 5546.89,1800.04,1.80 5545.50,1799.66,1.80"/>
    </edge>
    <edge id=":6746_0" function="internal">
        <lane id=":6746_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.60" length="7.26" shape="4445.46,1440.43,26.45 4445.23,1438.48,26.38 4445.65,1436.87,26.32 4446.73,1435.61,26.25 4448.46,1434.69,26.18"/>
    </edge>
    <edge id=":6746_1" function="internal">
        <lane id=":6746_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.67" length="2.48" shape="4449.56,1437.69,25.91 4448.98,1438.00,26.06 4448.62,1438.42,26.18 4448.48,1438.96,26.31 4448.56,1439.61,26.45"/>
    </edge>
    <edge id=":7021_0" function="internal">
        <lane id=":7021_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.68" shape="5100.22,2436.34,66.30 5102.48,2438.11,66.30 5103.98,2439.38,66.30 5105.41,2440.74,66.30 5107.44,2442.77,66.30"/>
    </edge>
    <edge id=":7021_1" function="internal">
        <lane id=":7021_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.74" length="8.22" shape="5100.22,2436.34,66.30 5102.23,2438.19,66.30 5103.38,2439.95,66.30 5103.66,2441.63,66.30 5103.09,2443.21,66.30"/>
    </edge>
    <edge id=":7021_2" function="internal">
        <lane id=":7021_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.52" length="8.39" shape="5100.41,2441.45,66.30 5101.70,2440.24,66.30 5103.31,2440.05,66.30 5105.22,2440.90,66.30 5107.44,2442.77,66.30"/>
    </edge>
    <edge id=":7138_0" function="internal">
        <lane id=":7138_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="8.54" shape="4658.19,2203.97,99.80 4655.89,2203.56,99.80 4653.98,2203.95,99.80 4652.44,2205.15,99.80 4651.29,2207.15,99.80"/>
    </edge>
    <edge id=":7138_1" function="internal">
        <lane id=":7138_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.81" length="13.26" shape="4658.19,2203.97,99.80 4654.91,2202.79,99.80 4652.05,2201.47,99.80 4649.36,2199.84,99.80 4646.59,2197.74,99.80"/>
    </edge>
    <edge id=":7138_2" function="internal">
        <lane id=":7138_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.32" length="12.07" shape="4648.62,2195.27,99.80 4651.23,2197.28,99.80 4653.56,2198.71,99.80 4656.06,2199.84,99.80 4659.18,2200.92,99.80"/>
    </edge>
    <edge id=":7138_3" function="internal">
        <lane id=":7138_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.73" length="3.47" shape="4648.62,2195.27,99.80 4650.88,2197.74,99.80 4650.93,2197.85,99.80"/>
    </edge>
    <edge id=":7138_6" function="internal">
        <lane id=":7138_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.73" length="9.66" shape="4650.93,2197.85,99.80 4652.08,2200.54,99.80 4652.22,2203.68,99.80 4651.29,2207.15,99.80"/>
    </edge>
    <edge id=":7138_4" function="internal">
        <lane id=":7138_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.14" length="9.09" shape="4648.30,2205.99,99.63 4648.97,2203.55,99.68 4648.91,2201.36,99.72 4648.11,2199.42,99.76 4646.59,2197.74,99.80"/>
    </edge>
    <edge id=":7138_5" function="internal">
        <lane id=":7138_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.42" length="13.48" shape="4648.30,2205.99,99.63 4650.13,2202.82,99.67 4652.55,2200.92,99.71 4655.57,2200.29,99.75 4659.18,2200.92,99.80"/>
    </edge>
    <edge id=":7351_0" function="internal">
        <lane id=":7351_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4425.58,2354.81,132.70 4424.61,2355.88,132.70 4423.76,2356.15,132.70 4423.03,2355.64,132.70 4422.42,2354.33,132.70"/>
    </edge>
    <edge id=":7355_0" function="internal">
        <lane id=":7355_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.71" length="1.75" shape="4556.82,2077.09,70.72 4557.03,2076.69,70.70 4557.11,2076.28,70.69 4557.07,2075.86,70.67 4556.90,2075.44,70.65"/>
    </edge>
    <edge id=":7416_0" function="internal">
        <lane id=":7416_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4695.58,2501.43,137.90 4694.67,2500.31,137.90 4694.54,2499.43,137.90 4695.16,2498.78,137.90 4696.54,2498.39,137.90"/>
    </edge>
    <edge id=":7488_0" function="internal">
        <lane id=":7488_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5192.86,1779.19,1.90 5193.85,1778.14,1.90 5194.71,1777.88,1.90 5195.43,1778.41,1.90 5196.02,1779.73,1.90"/>
    </edge>
    <edge id=":7562_0" function="internal">
        <lane id=":7562_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.42" shape="4634.79,2102.56,75.30 4631.29,2102.86,75.30 4628.11,2103.31,75.30 4624.99,2104.05,75.30 4621.70,2105.21,75.30"/>
    </edge>
    <edge id=":7562_1" function="internal">
        <lane id=":7562_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.23" length="4.26" shape="4634.79,2102.56,75.30 4630.53,2102.27,75.30"/>
    </edge>
    <edge id=":7562_6" function="internal">
        <lane id=":7562_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.23" length="11.25" shape="4630.53,2102.27,75.30 4630.33,2102.26,75.30 4627.50,2100.58,75.30 4626.28,2097.52,75.30 4626.68,2093.08,75.30"/>
    </edge>
    <edge id=":7562_2" function="internal">
        <lane id=":7562_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.54" length="9.09" shape="4629.80,2093.81,75.30 4629.56,2096.41,75.30 4630.27,2098.21,75.30 4631.94,2099.19,75.30 4634.55,2099.36,75.30"/>
    </edge>
    <edge id=":7562_3" function="internal">
        <lane id=":7562_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.67" length="14.52" shape="4629.80,2093.81,75.30 4628.50,2097.88,75.30 4626.72,2101.13,75.30 4624.45,2103.58,75.30 4621.70,2105.21,75.30"/>
    </edge>
    <edge id=":7562_4" function="internal">
        <lane id=":7562_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.17" length="11.47" shape="4620.49,2102.24,75.30 4622.55,2100.99,75.30 4624.27,2099.04,75.30 4625.65,2096.40,75.30 4626.68,2093.08,75.30"/>
    </edge>
    <edge id=":7562_5" function="internal">
        <lane id=":7562_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.41" shape="4620.49,2102.24,75.30 4623.93,2101.05,75.30 4627.38,2100.24,75.30 4630.90,2099.71,75.30 4634.55,2099.36,75.30"/>
    </edge>
    <edge id=":7791_0" function="internal">
        <lane id=":7791_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.58" length="9.08" shape="5130.08,2483.66,67.29 5127.96,2482.18,67.21 5126.03,2481.88,67.15 5124.29,2482.76,67.08 5122.73,2484.82,67.00"/>
    </edge>
    <edge id=":7791_1" function="internal">
        <lane id=":7791_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.01" length="14.36" shape="5123.11,2470.40,67.13 5124.87,2473.56,67.17 5127.07,2476.30,67.21 5129.58,2478.82,67.25 5132.27,2481.33,67.29"/>
    </edge>
    <edge id=":7791_2" function="internal">
        <lane id=":7791_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.86" length="14.95" shape="5123.11,2470.40,67.13 5124.34,2474.18,67.09 5124.69,2477.84,67.06 5124.15,2481.39,67.03 5122.73,2484.82,67.00"/>
    </edge>
    <edge id=":7882_0" function="internal">
        <lane id=":7882_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="5291.98,1960.22,1.90 5292.84,1961.38,1.90 5292.94,1962.26,1.90 5292.30,1962.88,1.90 5290.90,1963.22,1.90"/>
    </edge>
    <edge id=":8342_0" function="internal">
        <lane id=":8342_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.16" shape="5157.23,2000.99,39.10 5153.85,1999.28,39.07 5150.45,1997.54,39.05 5147.00,1995.97,39.02 5143.43,1994.80,38.99"/>
    </edge>
    <edge id=":8342_1" function="internal">
        <lane id=":8342_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="7.39" shape="5157.23,2000.99,39.10 5151.41,1997.75,39.10 5150.98,1997.16,39.10"/>
    </edge>
    <edge id=":8342_4" function="internal">
        <lane id=":8342_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.92" length="11.82" shape="5150.98,1997.16,39.10 5149.85,1995.59,39.10 5152.56,1994.50,39.10 5159.52,1994.50,39.10"/>
    </edge>
    <edge id=":8342_2" function="internal">
        <lane id=":8342_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.61" shape="5144.19,1991.69,38.99 5147.93,1992.59,39.02 5151.80,1993.43,39.05 5155.70,1994.10,39.07 5159.52,1994.50,39.10"/>
    </edge>
    <edge id=":8342_3" function="internal">
        <lane id=":8342_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.80" shape="5144.19,1991.69,38.99 5147.85,1992.89,39.02 5151.52,1994.54,39.05 5155.13,1996.36,39.07 5158.60,1998.10,39.10"/>
    </edge>
    <edge id=":8382_0" function="internal">
        <lane id=":8382_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.72" length="11.55" shape="5319.89,2620.64,52.30 5318.43,2618.68,52.30 5316.27,2617.32,52.30 5313.40,2616.55,52.30 5309.83,2616.38,52.30"/>
    </edge>
    <edge id=":8382_1" function="internal">
        <lane id=":8382_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.97" shape="5319.89,2620.64,52.30 5313.41,2607.15,52.30"/>
    </edge>
    <edge id=":8382_2" function="internal">
        <lane id=":8382_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.93" shape="5316.30,2605.78,52.30 5322.77,2619.23,52.30"/>
    </edge>
    <edge id=":8382_3" function="internal">
        <lane id=":8382_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="4.61" shape="5316.30,2605.78,52.30 5317.68,2610.17,52.30"/>
    </edge>
    <edge id=":8382_6" function="internal">
        <lane id=":8382_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.19" length="11.47" shape="5317.68,2610.17,52.30 5317.71,2610.28,52.30 5317.11,2613.54,52.30 5314.48,2615.58,52.30 5309.83,2616.38,52.30"/>
    </edge>
    <edge id=":8382_4" function="internal">
        <lane id=":8382_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.47" length="9.14" shape="5309.73,2613.18,52.30 5312.37,2612.72,52.30 5313.87,2611.57,52.30 5314.21,2609.71,52.30 5313.41,2607.15,52.30"/>
    </edge>
    <edge id=":8382_5" function="internal">
        <lane id=":8382_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.24" length="15.22" shape="5309.73,2613.18,52.30 5314.26,2613.44,52.30 5317.94,2614.53,52.30 5320.78,2616.46,52.30 5322.77,2619.23,52.30"/>
    </edge>
    <edge id=":848_0" function="internal">
        <lane id=":848_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="1.56" length="4.67" shape="4574.56,1759.27,8.60 4574.65,1760.71,8.60 4574.26,1761.51,8.60 4573.38,1761.68,8.60 4572.02,1761.21,8.60"/>
    </edge>
    <edge id=":8612_0" function="internal">
        <lane id=":8612_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.62" shape="4574.07,2052.14,69.30 4572.71,2053.56,69.36 4571.79,2054.55,69.40 4570.98,2055.61,69.44 4569.94,2057.27,69.49"/>
    </edge>
    <edge id=":8612_1" function="internal">
        <lane id=":8612_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.68" length="6.48" shape="4569.96,2051.08,69.44 4570.49,2052.94,69.46 4570.82,2054.30,69.47 4570.71,2055.60,69.48 4569.94,2057.27,69.49"/>
    </edge>
    <edge id=":9257_0" function="internal">
        <lane id=":9257_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="5.16" shape="5050.42,2391.85,62.68 5051.10,2393.21,62.70 5051.73,2394.08,62.72 5052.59,2394.71,62.74 5053.96,2395.32,62.77"/>
    </edge>
    <edge id=":9257_1" function="internal">
        <lane id=":9257_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.62" length="1.44" shape="5049.44,2396.17,62.70 5050.55,2395.45,62.72 5050.66,2395.42,62.72"/>
    </edge>
    <edge id=":9257_2" function="internal">
        <lane id=":9257_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.62" length="3.39" shape="5050.66,2395.42,62.72 5051.68,2395.07,62.74 5052.81,2395.03,62.75 5053.96,2395.32,62.77"/>
    </edge>
    <edge id=":932_0" function="internal">
        <lane id=":932_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.37" length="11.37" shape="4999.68,2112.69,55.32 4998.27,2110.18,55.32 4996.26,2108.53,55.31 4993.67,2107.72,55.31 4990.49,2107.76,55.30"/>
    </edge>
    <edge id=":932_1" function="internal">
        <lane id=":932_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.72" shape="4999.68,2112.69,55.32 4993.67,2098.17,55.16"/>
    </edge>
    <edge id=":932_2" function="internal">
        <lane id=":932_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.34" length="4.05" shape="4999.68,2112.69,55.32 4998.79,2108.73,55.29"/>
    </edge>
    <edge id=":932_12" function="internal">
        <lane id=":932_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.34" length="10.53" shape="4998.79,2108.73,55.29 4999.43,2105.56,55.26 5001.61,2103.16,55.23 5005.32,2101.55,55.20"/>
    </edge>
    <edge id=":932_3" function="internal">
        <lane id=":932_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.69" length="9.04" shape="5006.17,2104.63,55.20 5003.86,2105.64,55.23 5002.51,2107.12,55.26 5002.12,2109.09,55.29 5002.67,2111.54,55.32"/>
    </edge>
    <edge id=":932_4" function="internal">
        <lane id=":932_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.99" shape="5006.17,2104.63,55.20 5002.38,2105.59,55.22 4998.38,2106.44,55.25 4994.36,2107.18,55.28 4990.49,2107.76,55.30"/>
    </edge>
    <edge id=":932_5" function="internal">
        <lane id=":932_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.77" length="15.57" shape="5006.17,2104.63,55.20 5002.16,2105.11,55.19 4998.75,2104.19,55.18 4995.91,2101.88,55.17 4993.67,2098.17,55.16"/>
    </edge>
    <edge id=":932_6" function="internal">
        <lane id=":932_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.20" length="10.95" shape="4996.59,2096.87,55.16 4998.18,2099.53,55.17 5000.17,2101.19,55.18 5002.55,2101.87,55.19 5005.32,2101.55,55.20"/>
    </edge>
    <edge id=":932_7" function="internal">
        <lane id=":932_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.88" shape="4996.59,2096.87,55.16 5002.67,2111.54,55.32"/>
    </edge>
    <edge id=":932_8" function="internal">
        <lane id=":932_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.24" length="4.59" shape="4996.59,2096.87,55.16 4997.79,2101.12,55.20 4997.76,2101.29,55.20"/>
    </edge>
    <edge id=":932_13" function="internal">
        <lane id=":932_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.24" length="10.82" shape="4997.76,2101.29,55.20 4997.18,2104.35,55.23 4994.74,2106.56,55.26 4990.49,2107.76,55.30"/>
    </edge>
    <edge id=":932_9" function="internal">
        <lane id=":932_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.55" length="9.08" shape="4990.07,2104.59,55.30 4992.58,2103.88,55.26 4994.01,2102.58,55.23 4994.37,2100.67,55.20 4993.67,2098.17,55.16"/>
    </edge>
    <edge id=":932_10" function="internal">
        <lane id=":932_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.56" shape="4990.07,2104.59,55.30 4993.87,2104.02,55.27 4997.75,2103.31,55.25 5001.60,2102.49,55.22 5005.32,2101.55,55.20"/>
    </edge>
    <edge id=":932_11" function="internal">
        <lane id=":932_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.92" length="15.69" shape="4990.07,2104.59,55.30 4994.40,2104.55,55.31 4997.95,2105.70,55.31 5000.70,2108.03,55.32 5002.67,2111.54,55.32"/>
    </edge>
    <edge id=":9337_0" function="internal">
        <lane id=":9337_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.46" shape="4844.88,2343.76,87.10 4834.93,2333.27,87.10"/>
    </edge>
    <edge id=":9337_1" function="internal">
        <lane id=":9337_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.33" length="4.18" shape="4844.88,2343.76,87.10 4842.52,2340.43,87.10 4842.50,2340.33,87.10"/>
    </edge>
    <edge id=":9337_6" function="internal">
        <lane id=":9337_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.33" length="10.46" shape="4842.50,2340.33,87.10 4841.90,2337.25,87.10 4843.03,2334.21,87.10 4845.90,2331.31,87.10"/>
    </edge>
    <edge id=":9337_2" function="internal">
        <lane id=":9337_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.68" length="9.04" shape="4847.83,2333.86,87.10 4846.05,2335.65,87.10 4845.36,2337.53,87.10 4845.74,2339.50,87.10 4847.20,2341.55,87.10"/>
    </edge>
    <edge id=":9337_3" function="internal">
        <lane id=":9337_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.58" length="14.38" shape="4847.83,2333.86,87.10 4844.32,2335.87,87.10 4841.01,2336.43,87.10 4837.88,2335.57,87.10 4834.93,2333.27,87.10"/>
    </edge>
    <edge id=":9337_4" function="internal">
        <lane id=":9337_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.97" length="9.63" shape="4837.26,2331.07,87.10 4839.20,2332.57,87.10 4841.28,2333.10,87.10 4843.52,2332.69,87.10 4845.90,2331.31,87.10"/>
    </edge>
    <edge id=":9337_5" function="internal">
        <lane id=":9337_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.45" shape="4837.26,2331.07,87.10 4847.20,2341.55,87.10"/>
    </edge>
    <edge id=":9401_0" function="internal">
        <lane id=":9401_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.74" length="3.85" shape="4852.37,1391.06,4.37 4851.25,1390.88,4.31 4850.46,1390.87,4.27 4849.69,1391.04,4.22 4848.63,1391.44,4.16"/>
    </edge>
    <edge id=":9424_0" function="internal">
        <lane id=":9424_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.33" shape="4764.65,1905.35,6.80 4759.72,1904.26,6.81 4753.34,1902.51,6.83 4747.00,1900.63,6.85 4742.15,1899.17,6.86"/>
    </edge>
    <edge id=":9424_1" function="internal">
        <lane id=":9424_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.34" length="7.09" shape="4764.65,1905.35,6.80 4758.55,1903.63,6.77 4757.92,1903.21,6.77"/>
    </edge>
    <edge id=":9424_7" function="internal">
        <lane id=":9424_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.34" length="13.57" shape="4757.92,1903.21,6.77 4754.13,1900.71,6.75 4752.59,1896.93,6.74 4755.10,1892.67,6.72"/>
    </edge>
    <edge id=":9424_2" function="internal">
        <lane id=":9424_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.82" length="14.29" shape="4757.23,1895.06,6.72 4755.59,1897.40,6.73 4756.37,1899.37,6.74 4759.57,1900.97,6.77 4765.18,1902.19,6.80"/>
    </edge>
    <edge id=":9424_3" function="internal">
        <lane id=":9424_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.74" length="16.35" shape="4757.23,1895.06,6.72 4753.57,1897.73,6.76 4749.84,1899.30,6.79 4746.04,1899.78,6.83 4742.15,1899.17,6.86"/>
    </edge>
    <edge id=":9424_4" function="internal">
        <lane id=":9424_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.52" length="10.92" shape="4747.59,1891.67,6.83 4748.23,1894.46,6.80 4749.70,1895.55,6.78 4751.99,1894.95,6.76 4755.10,1892.67,6.72"/>
    </edge>
    <edge id=":9424_5" function="internal">
        <lane id=":9424_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.57" length="21.91" shape="4747.59,1891.67,6.83 4748.88,1895.30,6.82 4752.24,1898.26,6.82 4757.67,1900.56,6.81 4765.18,1902.19,6.80"/>
    </edge>
    <edge id=":9424_6" function="internal">
        <lane id=":9424_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="7.33" shape="4747.59,1891.67,6.83 4747.47,1895.62,6.84 4746.53,1898.19,6.85 4746.00,1898.55,6.85"/>
    </edge>
    <edge id=":9424_8" function="internal">
        <lane id=":9424_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.77" length="4.10" shape="4746.00,1898.55,6.85 4744.76,1899.37,6.85 4742.15,1899.17,6.86"/>
    </edge>
    <edge id=":9441_0" function="internal">
        <lane id=":9441_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.22" shape="4804.37,2191.84,81.80 4801.72,2194.32,81.80 4799.27,2196.79,81.80 4796.90,2199.34,81.80 4794.49,2202.06,81.80"/>
    </edge>
    <edge id=":9441_1" function="internal">
        <lane id=":9441_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.22" length="3.50" shape="4804.37,2191.84,81.80 4801.53,2193.67,81.83 4801.41,2193.70,81.83"/>
    </edge>
    <edge id=":9441_6" function="internal">
        <lane id=":9441_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.22" length="11.27" shape="4801.41,2193.70,81.83 4798.26,2194.44,81.85 4794.57,2194.17,81.88 4790.45,2192.86,81.92"/>
    </edge>
    <edge id=":9441_2" function="internal">
        <lane id=":9441_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.69" length="11.14" shape="4791.70,2189.91,81.92 4794.91,2190.97,81.88 4797.73,2191.24,81.85 4800.18,2190.74,81.83 4802.24,2189.46,81.80"/>
    </edge>
    <edge id=":9441_3" function="internal">
        <lane id=":9441_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.22" length="15.56" shape="4791.70,2189.91,81.92 4795.53,2192.23,81.88 4797.28,2195.02,81.86 4796.93,2198.30,81.83 4794.49,2202.06,81.80"/>
    </edge>
    <edge id=":9441_4" function="internal">
        <lane id=":9441_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.53" length="9.10" shape="4792.08,2199.96,81.80 4793.51,2197.76,81.83 4793.71,2195.84,81.86 4792.69,2194.21,81.88 4790.45,2192.86,81.92"/>
    </edge>
    <edge id=":9441_5" function="internal">
        <lane id=":9441_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.62" shape="4792.08,2199.96,81.80 4794.53,2197.20,81.80 4796.99,2194.54,81.80 4799.54,2191.97,81.80 4802.24,2189.46,81.80"/>
    </edge>
    <edge id=":9592_0" function="internal">
        <lane id=":9592_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.28" shape="4626.81,1472.21,12.70 4623.05,1471.71,12.65 4619.27,1471.03,12.61 4615.52,1470.18,12.56 4611.86,1469.17,12.52"/>
    </edge>
    <edge id=":9592_1" function="internal">
        <lane id=":9592_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.32" length="4.38" shape="4626.81,1472.21,12.70 4622.85,1471.19,12.70 4622.63,1471.01,12.70"/>
    </edge>
    <edge id=":9592_6" function="internal">
        <lane id=":9592_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.32" length="10.31" shape="4622.63,1471.01,12.70 4620.32,1469.14,12.70 4619.24,1466.08,12.70 4619.61,1462.00,12.70"/>
    </edge>
    <edge id=":9592_2" function="internal">
        <lane id=":9592_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.67" length="9.05" shape="4622.72,1462.74,12.70 4622.50,1465.25,12.70 4623.16,1467.14,12.70 4624.72,1468.40,12.70 4627.16,1469.03,12.70"/>
    </edge>
    <edge id=":9592_3" function="internal">
        <lane id=":9592_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.38" length="14.61" shape="4622.72,1462.74,12.70 4621.24,1466.55,12.65 4618.93,1468.89,12.61 4615.81,1469.76,12.57 4611.86,1469.17,12.52"/>
    </edge>
    <edge id=":9592_4" function="internal">
        <lane id=":9592_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.74" length="9.21" shape="4612.79,1466.11,12.52 4615.26,1466.47,12.57 4617.22,1465.91,12.61 4618.67,1464.42,12.65 4619.61,1462.00,12.70"/>
    </edge>
    <edge id=":9592_5" function="internal">
        <lane id=":9592_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.69" shape="4612.79,1466.11,12.52 4616.35,1467.10,12.56 4619.91,1467.91,12.61 4623.49,1468.55,12.65 4627.16,1469.03,12.70"/>
    </edge>
    <edge id=":9694_0" function="internal">
        <lane id=":9694_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.94" shape="4552.02,1926.79,80.20 4549.27,1929.09,80.20 4546.74,1931.34,80.20 4544.27,1933.65,80.20 4541.73,1936.18,80.20"/>
    </edge>
    <edge id=":9694_1" function="internal">
        <lane id=":9694_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.34" length="4.06" shape="4552.02,1926.79,80.20 4548.55,1928.90,80.19"/>
    </edge>
    <edge id=":9694_6" function="internal">
        <lane id=":9694_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.34" length="10.54" shape="4548.55,1928.90,80.19 4545.34,1929.29,80.18 4542.38,1927.98,80.18 4539.67,1924.96,80.17"/>
    </edge>
    <edge id=":9694_2" function="internal">
        <lane id=":9694_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.68" length="9.04" shape="4542.33,1923.18,80.17 4544.01,1925.06,80.18 4545.85,1925.87,80.18 4547.84,1925.62,80.19 4549.99,1924.32,80.20"/>
    </edge>
    <edge id=":9694_3" function="internal">
        <lane id=":9694_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.71" length="14.24" shape="4542.33,1923.18,80.17 4544.13,1926.75,80.18 4544.63,1930.11,80.19 4543.83,1933.25,80.19 4541.73,1936.18,80.20"/>
    </edge>
    <edge id=":9694_4" function="internal">
        <lane id=":9694_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.12" length="9.84" shape="4539.44,1933.95,80.20 4540.84,1931.97,80.19 4541.34,1929.81,80.19 4540.95,1927.47,80.18 4539.67,1924.96,80.17"/>
    </edge>
    <edge id=":9694_5" function="internal">
        <lane id=":9694_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.29" shape="4539.44,1933.95,80.20 4542.01,1931.38,80.20 4544.57,1928.98,80.20 4547.20,1926.66,80.20 4549.99,1924.32,80.20"/>
    </edge>
    <edge id=":9768_0" function="internal">
        <lane id=":9768_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.81" length="9.14" shape="4584.61,1889.48,59.81 4582.55,1887.98,59.78 4580.52,1887.46,59.76 4578.52,1887.93,59.73 4576.56,1889.38,59.70"/>
    </edge>
    <edge id=":9768_1" function="internal">
        <lane id=":9768_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.25" shape="4584.61,1889.48,59.81 4576.63,1881.55,59.70"/>
    </edge>
    <edge id=":9768_2" function="internal">
        <lane id=":9768_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.79" length="9.02" shape="4578.94,1879.32,59.70 4580.87,1880.82,59.65 4582.83,1881.34,59.61 4584.84,1880.89,59.57 4586.88,1879.46,59.52"/>
    </edge>
    <edge id=":9768_3" function="internal">
        <lane id=":9768_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.12" shape="4578.94,1879.32,59.70 4586.82,1887.16,59.81"/>
    </edge>
    <edge id=":cluster_10266_13918_0" function="internal">
        <lane id=":cluster_10266_13918_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.07" length="21.41" shape="5206.33,2179.85,42.58 5202.01,2174.93,42.58 5197.59,2172.45,42.58 5193.04,2172.41,42.58 5188.37,2174.81,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_1" function="internal">
        <lane id=":cluster_10266_13918_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.68" shape="5206.33,2179.85,42.58 5202.59,2176.23,42.58 5196.90,2172.02,42.58 5191.08,2167.90,42.58 5186.98,2164.58,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_2" function="internal">
        <lane id=":cluster_10266_13918_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.14" length="2.27" shape="5206.33,2179.85,42.58 5205.25,2177.85,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_12" function="internal">
        <lane id=":cluster_10266_13918_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.14" length="9.90" shape="5205.25,2177.85,42.58 5204.83,2177.08,42.58 5204.14,2174.22,42.58 5204.24,2171.29,42.58 5205.14,2168.27,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_3" function="internal">
        <lane id=":cluster_10266_13918_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.58" length="8.94" shape="5208.08,2169.52,42.58 5207.42,2171.74,42.58 5207.35,2173.89,42.58 5207.86,2175.99,42.58 5208.96,2178.03,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_4" function="internal">
        <lane id=":cluster_10266_13918_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.08" length="20.78" shape="5208.08,2169.52,42.58 5204.74,2171.86,42.58 5198.98,2172.75,42.58 5192.85,2173.34,42.58 5188.37,2174.81,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_5" function="internal">
        <lane id=":cluster_10266_13918_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.83" length="23.71" shape="5208.08,2169.52,42.58 5204.45,2171.93,42.58 5198.50,2171.17,42.58 5192.06,2168.35,42.58 5186.98,2164.58,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_6" function="internal">
        <lane id=":cluster_10266_13918_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.52" length="19.71" shape="5189.27,2162.35,42.58 5195.07,2167.64,42.58 5199.64,2170.39,42.58 5203.00,2170.60,42.58 5205.14,2168.27,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_7" function="internal">
        <lane id=":cluster_10266_13918_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.20" shape="5189.27,2162.35,42.58 5193.42,2165.73,42.58 5199.36,2169.99,42.58 5205.17,2174.35,42.58 5208.96,2178.03,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_8" function="internal">
        <lane id=":cluster_10266_13918_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.33" length="2.75" shape="5189.27,2162.35,42.58 5190.89,2164.57,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_13" function="internal">
        <lane id=":cluster_10266_13918_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.33" length="11.91" shape="5190.89,2164.57,42.58 5191.68,2165.65,42.58 5192.33,2168.83,42.58 5191.23,2171.88,42.58 5188.37,2174.81,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_9" function="internal">
        <lane id=":cluster_10266_13918_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.67" length="9.04" shape="5186.43,2172.27,42.58 5188.19,2170.46,42.58 5188.87,2168.58,42.58 5188.47,2166.62,42.58 5186.98,2164.58,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_10" function="internal">
        <lane id=":cluster_10266_13918_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.81" length="19.56" shape="5186.43,2172.27,42.58 5190.75,2171.01,42.58 5196.54,2170.85,42.58 5201.95,2170.41,42.58 5205.14,2168.27,42.58"/>
    </edge>
    <edge id=":cluster_10266_13918_11" function="internal">
        <lane id=":cluster_10266_13918_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.40" length="25.18" shape="5186.43,2172.27,42.58 5191.88,2170.31,42.58 5198.31,2171.02,42.58 5204.43,2173.79,42.58 5208.96,2178.03,42.58"/>
    </edge>
    <edge id=":cluster_12076_9428_0" function="internal">
        <lane id=":cluster_12076_9428_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.95" length="13.38" shape="4527.47,1445.44,19.80 4518.11,1435.91,20.56"/>
    </edge>
    <edge id=":cluster_12076_9428_1" function="internal">
        <lane id=":cluster_12076_9428_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.22" length="21.80" shape="4527.47,1445.44,19.80 4525.17,1443.55,19.80 4524.20,1439.52,19.80 4524.55,1433.34,19.80 4526.23,1425.02,19.80"/>
    </edge>
    <edge id=":cluster_12076_9428_2" function="internal">
        <lane id=":cluster_12076_9428_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.38" length="12.65" shape="4516.93,1432.93,20.55 4520.56,1431.22,20.31 4523.32,1429.34,20.11 4525.21,1427.27,19.95 4526.23,1425.02,19.80"/>
    </edge>
    <edge id=":cluster_12076_9428_3" function="internal">
        <lane id=":cluster_12076_9428_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.08" length="16.80" shape="4520.65,1449.40,19.80 4522.03,1442.51,20.12 4522.06,1437.96,20.32 4520.76,1435.76,20.44 4518.11,1435.91,20.56"/>
    </edge>
    <edge id=":cluster_12076_9428_4" function="internal">
        <lane id=":cluster_12076_9428_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.01" shape="4520.65,1449.40,19.80 4526.23,1425.02,19.80"/>
    </edge>
    <edge id=":cluster_12076_9428_5" function="internal">
        <lane id=":cluster_12076_9428_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.11" length="11.76" shape="4520.65,1449.40,19.80 4521.95,1445.75,19.80 4523.65,1443.36,19.80 4525.78,1442.23,19.80 4528.32,1442.36,19.80"/>
    </edge>
    <edge id=":cluster_12458_18735_0" function="internal">
        <lane id=":cluster_12458_18735_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.22" length="10.36" shape="4858.22,2334.33,83.30 4855.67,2332.62,83.30 4853.25,2331.85,83.30 4850.95,2332.02,83.30 4848.78,2333.14,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_1" function="internal">
        <lane id=":cluster_12458_18735_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.82" shape="4858.22,2334.33,83.30 4856.49,2330.88,83.00 4856.21,2326.09,82.62 4856.13,2321.13,82.23 4854.98,2317.15,81.91"/>
    </edge>
    <edge id=":cluster_12458_18735_2" function="internal">
        <lane id=":cluster_12458_18735_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.77" length="20.52" shape="4858.22,2334.33,83.30 4857.00,2330.75,83.30 4858.45,2325.72,83.30 4861.56,2320.56,83.30 4865.35,2316.61,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_3" function="internal">
        <lane id=":cluster_12458_18735_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.39" length="16.33" shape="4867.29,2319.15,83.30 4862.49,2323.27,83.30 4859.72,2326.77,83.30 4858.99,2329.64,83.30 4860.27,2331.88,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_4" function="internal">
        <lane id=":cluster_12458_18735_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.20" shape="4867.29,2319.15,83.30 4848.78,2333.14,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_5" function="internal">
        <lane id=":cluster_12458_18735_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.37" length="4.15" shape="4867.29,2319.15,83.30 4863.81,2321.09,82.92 4863.66,2321.10,82.90"/>
    </edge>
    <edge id=":cluster_12458_18735_12" function="internal">
        <lane id=":cluster_12458_18735_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.37" length="10.32" shape="4863.66,2321.10,82.90 4860.60,2321.40,82.60 4857.66,2320.09,82.29 4854.98,2317.15,81.91"/>
    </edge>
    <edge id=":cluster_12458_18735_6" function="internal">
        <lane id=":cluster_12458_18735_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.72" length="9.14" shape="4857.62,2315.35,81.91 4859.31,2317.20,82.29 4861.15,2318.02,82.60 4863.17,2317.82,82.92 4865.35,2316.61,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_7" function="internal">
        <lane id=":cluster_12458_18735_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.10" shape="4857.62,2315.35,81.91 4858.68,2319.23,82.24 4858.56,2323.96,82.62 4858.64,2328.52,83.00 4860.27,2331.88,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_8" function="internal">
        <lane id=":cluster_12458_18735_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.17" length="20.88" shape="4857.62,2315.35,81.91 4858.04,2319.12,82.16 4856.12,2324.13,82.52 4852.74,2329.19,82.93 4848.78,2333.14,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_9" function="internal">
        <lane id=":cluster_12458_18735_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.78" length="17.05" shape="4846.86,2330.59,83.30 4851.64,2326.52,82.79 4854.59,2322.92,82.40 4855.70,2319.80,82.13 4854.98,2317.15,81.91"/>
    </edge>
    <edge id=":cluster_12458_18735_10" function="internal">
        <lane id=":cluster_12458_18735_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.18" shape="4846.86,2330.59,83.30 4865.35,2316.61,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_11" function="internal">
        <lane id=":cluster_12458_18735_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.79" length="3.75" shape="4846.86,2330.59,83.30 4850.03,2328.90,83.30 4850.18,2328.89,83.30"/>
    </edge>
    <edge id=":cluster_12458_18735_13" function="internal">
        <lane id=":cluster_12458_18735_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.79" length="10.95" shape="4850.18,2328.89,83.30 4853.33,2328.55,83.30 4856.74,2329.55,83.30 4860.27,2331.88,83.30"/>
    </edge>
    <edge id=":cluster_1364_5551_0" function="internal">
        <lane id=":cluster_1364_5551_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.56" length="22.84" shape="4769.42,2511.21,123.70 4764.35,2504.31,123.70 4759.85,2499.77,123.70 4755.91,2497.60,123.70 4752.52,2497.80,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_1" function="internal">
        <lane id=":cluster_1364_5551_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.86" shape="4769.42,2511.21,123.70 4766.11,2506.30,123.74 4761.27,2499.28,123.81 4756.27,2492.39,123.87 4752.53,2487.83,123.92"/>
    </edge>
    <edge id=":cluster_1364_5551_2" function="internal">
        <lane id=":cluster_1364_5551_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.47" length="3.91" shape="4769.42,2511.21,123.70 4767.85,2507.63,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_12" function="internal">
        <lane id=":cluster_1364_5551_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.47" length="12.32" shape="4767.85,2507.63,123.70 4767.77,2507.44,123.70 4768.06,2504.04,123.70 4770.28,2501.00,123.70 4774.44,2498.34,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_3" function="internal">
        <lane id=":cluster_1364_5551_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.85" length="10.57" shape="4775.84,2501.22,123.70 4772.99,2503.00,123.70 4771.42,2504.96,123.70 4771.12,2507.11,123.70 4772.09,2509.45,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_4" function="internal">
        <lane id=":cluster_1364_5551_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.77" shape="4775.84,2501.22,123.70 4770.94,2501.32,123.70 4764.20,2499.57,123.70 4757.46,2497.78,123.70 4752.52,2497.80,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_5" function="internal">
        <lane id=":cluster_1364_5551_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.38" length="27.36" shape="4775.84,2501.22,123.70 4771.68,2500.69,123.73 4765.30,2497.48,123.79 4758.36,2492.80,123.86 4752.53,2487.83,123.92"/>
    </edge>
    <edge id=":cluster_1364_5551_6" function="internal">
        <lane id=":cluster_1364_5551_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.06" length="24.14" shape="4754.79,2485.57,123.91 4761.66,2491.99,123.83 4767.22,2496.27,123.77 4771.48,2498.38,123.73 4774.44,2498.34,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_7" function="internal">
        <lane id=":cluster_1364_5551_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.50" shape="4754.79,2485.57,123.91 4758.60,2490.20,123.87 4763.73,2497.27,123.81 4768.72,2504.46,123.74 4772.09,2509.45,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_8" function="internal">
        <lane id=":cluster_1364_5551_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.20" length="5.40" shape="4754.79,2485.57,123.91 4757.57,2489.24,123.85 4757.70,2490.03,123.84"/>
    </edge>
    <edge id=":cluster_1364_5551_13" function="internal">
        <lane id=":cluster_1364_5551_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.20" length="10.44" shape="4757.70,2490.03,123.84 4758.11,2492.51,123.81 4756.43,2495.36,123.76 4752.52,2497.80,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_9" function="internal">
        <lane id=":cluster_1364_5551_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.50" length="9.12" shape="4751.22,2494.88,123.70 4753.48,2493.47,123.76 4754.44,2491.83,123.81 4754.13,2489.95,123.85 4752.53,2487.83,123.92"/>
    </edge>
    <edge id=":cluster_1364_5551_10" function="internal">
        <lane id=":cluster_1364_5551_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.69" shape="4751.22,2494.88,123.70 4756.15,2494.87,123.70 4762.86,2496.66,123.70 4769.56,2498.43,123.70 4774.44,2498.34,123.70"/>
    </edge>
    <edge id=":cluster_1364_5551_11" function="internal">
        <lane id=":cluster_1364_5551_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.88" length="26.32" shape="4751.22,2494.88,123.70 4755.66,2495.34,123.70 4761.53,2498.78,123.70 4767.47,2503.92,123.70 4772.09,2509.45,123.70"/>
    </edge>
    <edge id=":cluster_136_17440_0" function="internal">
        <lane id=":cluster_136_17440_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.33" length="15.06" shape="4910.00,2398.92,84.82 4907.01,2395.55,84.89 4903.94,2394.03,84.94 4900.77,2394.36,84.99 4897.50,2396.55,85.05"/>
    </edge>
    <edge id=":cluster_136_17440_1" function="internal">
        <lane id=":cluster_136_17440_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.51" shape="4910.00,2398.92,84.82 4907.01,2395.69,84.89 4902.90,2392.36,84.99 4898.58,2389.23,85.08 4894.97,2386.58,85.16"/>
    </edge>
    <edge id=":cluster_136_17440_2" function="internal">
        <lane id=":cluster_136_17440_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.21" length="12.36" shape="4910.00,2398.92,84.82 4912.08,2386.78,83.82"/>
    </edge>
    <edge id=":cluster_136_17440_3" function="internal">
        <lane id=":cluster_136_17440_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.61" length="7.89" shape="4913.92,2389.40,83.82 4912.64,2397.12,84.82"/>
    </edge>
    <edge id=":cluster_136_17440_4" function="internal">
        <lane id=":cluster_136_17440_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.95" shape="4913.92,2389.40,83.82 4897.50,2396.55,85.05"/>
    </edge>
    <edge id=":cluster_136_17440_5" function="internal">
        <lane id=":cluster_136_17440_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.43" length="1.46" shape="4913.92,2389.40,83.82 4912.48,2389.18,83.93"/>
    </edge>
    <edge id=":cluster_136_17440_12" function="internal">
        <lane id=":cluster_136_17440_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.43" length="17.75" shape="4912.48,2389.18,83.93 4894.97,2386.58,85.16"/>
    </edge>
    <edge id=":cluster_136_17440_6" function="internal">
        <lane id=":cluster_136_17440_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.99" length="15.44" shape="4896.94,2384.06,85.16 4912.08,2386.78,83.82"/>
    </edge>
    <edge id=":cluster_136_17440_7" function="internal">
        <lane id=":cluster_136_17440_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.47" shape="4896.94,2384.06,85.16 4900.66,2386.83,85.08 4905.21,2390.20,84.99 4909.55,2393.77,84.89 4912.64,2397.12,84.82"/>
    </edge>
    <edge id=":cluster_136_17440_8" function="internal">
        <lane id=":cluster_136_17440_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.31" length="14.80" shape="4896.94,2384.06,85.16 4899.80,2387.06,85.13 4900.85,2390.14,85.10 4900.09,2393.30,85.08 4897.50,2396.55,85.05"/>
    </edge>
    <edge id=":cluster_136_17440_9" function="internal">
        <lane id=":cluster_136_17440_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.65" length="9.05" shape="4895.31,2394.22,85.05 4896.89,2392.23,85.08 4897.36,2390.30,85.10 4896.72,2388.42,85.13 4894.97,2386.58,85.16"/>
    </edge>
    <edge id=":cluster_136_17440_10" function="internal">
        <lane id=":cluster_136_17440_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.39" shape="4895.31,2394.22,85.05 4912.08,2386.78,83.82"/>
    </edge>
    <edge id=":cluster_136_17440_11" function="internal">
        <lane id=":cluster_136_17440_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.87" length="9.82" shape="4895.31,2394.22,85.05 4899.90,2391.10,84.99 4904.14,2390.57,84.94"/>
    </edge>
    <edge id=":cluster_136_17440_13" function="internal">
        <lane id=":cluster_136_17440_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.87" length="10.99" shape="4904.14,2390.57,84.94 4904.31,2390.55,84.94 4908.56,2392.55,84.89 4912.64,2397.12,84.82"/>
    </edge>
    <edge id=":cluster_15970_16747_0" function="internal">
        <lane id=":cluster_15970_16747_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.99" length="25.42" shape="5045.47,2210.43,54.70 5041.09,2202.94,54.70 5036.80,2197.47,54.70 5032.60,2194.02,54.70 5028.48,2192.58,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_1" function="internal">
        <lane id=":cluster_15970_16747_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.42" shape="5045.47,2210.43,54.70 5032.70,2183.92,54.97"/>
    </edge>
    <edge id=":cluster_15970_16747_2" function="internal">
        <lane id=":cluster_15970_16747_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.68" length="14.64" shape="5045.47,2210.43,54.70 5044.30,2206.94,54.70 5044.53,2203.65,54.70 5046.17,2200.57,54.70 5049.21,2197.69,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_3" function="internal">
        <lane id=":cluster_15970_16747_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.09" length="10.06" shape="5051.12,2200.26,54.70 5048.96,2202.28,54.70 5047.77,2204.40,54.70 5047.55,2206.62,54.70 5048.31,2208.95,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_4" function="internal">
        <lane id=":cluster_15970_16747_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="24.27" shape="5051.12,2200.26,54.70 5046.59,2200.39,54.70 5040.16,2197.73,54.70 5033.55,2194.42,54.70 5028.48,2192.58,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_5" function="internal">
        <lane id=":cluster_15970_16747_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.24" length="1.63" shape="5051.12,2200.26,54.70 5049.49,2200.15,54.72"/>
    </edge>
    <edge id=":cluster_15970_16747_12" function="internal">
        <lane id=":cluster_15970_16747_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.24" length="24.22" shape="5049.49,2200.15,54.72 5047.06,2199.99,54.74 5041.74,2195.98,54.81 5036.50,2190.02,54.89 5032.70,2183.92,54.97"/>
    </edge>
    <edge id=":cluster_15970_16747_6" function="internal">
        <lane id=":cluster_15970_16747_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.92" length="21.94" shape="5035.59,2182.56,54.97 5039.76,2190.51,54.86 5043.42,2195.68,54.78 5046.57,2198.08,54.73 5049.21,2197.69,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_7" function="internal">
        <lane id=":cluster_15970_16747_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.30" shape="5035.59,2182.56,54.97 5048.31,2208.95,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_8" function="internal">
        <lane id=":cluster_15970_16747_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.15" length="16.97" shape="5035.59,2182.56,54.97 5037.16,2187.43,54.89 5036.50,2190.73,54.83 5033.60,2192.44,54.78 5028.48,2192.58,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_9" function="internal">
        <lane id=":cluster_15970_16747_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.41" length="9.27" shape="5028.82,2189.40,54.70 5031.61,2189.32,54.78 5033.19,2188.39,54.83 5033.56,2186.59,54.89 5032.70,2183.92,54.97"/>
    </edge>
    <edge id=":cluster_15970_16747_10" function="internal">
        <lane id=":cluster_15970_16747_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.88" length="22.44" shape="5028.82,2189.40,54.70 5033.54,2191.33,54.70 5039.37,2194.86,54.70 5045.03,2197.73,54.70 5049.21,2197.69,54.70"/>
    </edge>
    <edge id=":cluster_15970_16747_11" function="internal">
        <lane id=":cluster_15970_16747_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.29" length="28.08" shape="5028.82,2189.40,54.70 5033.29,2191.55,54.70 5038.81,2196.40,54.70 5044.20,2202.64,54.70 5048.31,2208.95,54.70"/>
    </edge>
    <edge id=":cluster_16672_19169_20280_7622_0" function="internal">
        <lane id=":cluster_16672_19169_20280_7622_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.78" length="8.57" shape="5473.92,2525.81,5.89 5476.10,2525.02,5.86 5477.57,2523.72,5.84 5478.30,2521.90,5.82 5478.32,2519.58,5.80"/>
    </edge>
    <edge id=":cluster_17017_4504_0" function="internal">
        <lane id=":cluster_17017_4504_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.80" length="26.30" shape="4972.77,2060.30,54.30 4966.11,2052.52,54.30 4960.52,2047.46,54.30 4956.02,2045.12,54.30 4952.59,2045.50,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_1" function="internal">
        <lane id=":cluster_17017_4504_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.51" shape="4972.77,2060.30,54.30 4968.69,2055.25,54.30 4962.49,2047.70,54.30 4956.23,2040.20,54.30 4951.96,2035.32,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_2" function="internal">
        <lane id=":cluster_17017_4504_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.27" length="15.05" shape="4972.77,2060.30,54.30 4970.63,2056.61,54.30 4970.38,2053.35,54.30 4972.01,2050.52,54.30 4975.52,2048.11,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_3" function="internal">
        <lane id=":cluster_17017_4504_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.60" length="9.06" shape="4976.94,2050.98,54.30 4974.83,2052.43,54.30 4973.84,2054.13,54.30 4974.00,2056.10,54.30 4975.28,2058.31,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_4" function="internal">
        <lane id=":cluster_17017_4504_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.25" shape="4976.94,2050.98,54.30 4971.85,2050.69,54.30 4964.69,2048.10,54.30 4957.57,2045.58,54.30 4952.59,2045.50,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_5" function="internal">
        <lane id=":cluster_17017_4504_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.51" length="5.67" shape="4976.94,2050.98,54.30 4972.57,2050.10,54.30 4971.51,2049.50,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_12" function="internal">
        <lane id=":cluster_17017_4504_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.51" length="24.24" shape="4971.51,2049.50,54.30 4965.56,2046.15,54.30 4958.00,2040.71,54.30 4951.96,2035.32,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_6" function="internal">
        <lane id=":cluster_17017_4504_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.22" length="26.75" shape="4954.29,2033.12,54.30 4961.77,2040.57,54.30 4967.80,2045.55,54.30 4972.38,2048.07,54.30 4975.52,2048.11,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_7" function="internal">
        <lane id=":cluster_17017_4504_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.79" shape="4954.29,2033.12,54.30 4958.58,2038.04,54.30 4964.91,2045.61,54.30 4971.18,2053.23,54.30 4975.28,2058.31,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_8" function="internal">
        <lane id=":cluster_17017_4504_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.27" length="15.08" shape="4954.29,2033.12,54.30 4956.75,2036.61,54.30 4957.28,2039.84,54.30 4955.90,2042.80,54.30 4952.59,2045.50,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_9" function="internal">
        <lane id=":cluster_17017_4504_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.60" length="9.06" shape="4950.94,2042.76,54.30 4952.93,2041.14,54.30 4953.76,2039.36,54.30 4953.44,2037.42,54.30 4951.96,2035.32,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_10" function="internal">
        <lane id=":cluster_17017_4504_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.44" shape="4950.94,2042.76,54.30 4955.96,2042.82,54.30 4963.16,2045.30,54.30 4970.39,2047.84,54.30 4975.52,2048.11,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_11" function="internal">
        <lane id=":cluster_17017_4504_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.08" length="6.14" shape="4950.94,2042.76,54.30 4955.56,2043.25,54.30 4956.87,2043.97,54.30"/>
    </edge>
    <edge id=":cluster_17017_4504_13" function="internal">
        <lane id=":cluster_17017_4504_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.08" length="23.49" shape="4956.87,2043.97,54.30 4962.46,2047.07,54.30 4969.69,2052.62,54.30 4975.28,2058.31,54.30"/>
    </edge>
    <edge id=":cluster_23464_7796_0" function="internal">
        <lane id=":cluster_23464_7796_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="2.90" length="9.14" shape="5133.56,2098.08,46.90 5131.82,2096.31,47.04 5129.90,2095.43,47.15 5127.82,2095.44,47.27 5125.56,2096.36,47.40"/>
    </edge>
    <edge id=":cluster_23464_7796_1" function="internal">
        <lane id=":cluster_23464_7796_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.81" shape="5133.56,2098.08,46.90 5134.31,2093.16,46.90 5138.58,2086.02,46.90 5142.67,2079.04,46.90 5142.90,2074.62,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_2" function="internal">
        <lane id=":cluster_23464_7796_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.11" length="32.97" shape="5133.56,2098.08,46.90 5134.73,2093.58,46.90 5139.91,2086.09,46.90 5146.82,2078.13,46.90 5153.18,2072.23,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_3" function="internal">
        <lane id=":cluster_23464_7796_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.86" length="29.64" shape="5155.11,2074.78,46.90 5145.56,2082.46,46.90 5139.21,2088.58,46.90 5136.07,2093.16,46.90 5136.13,2096.17,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_4" function="internal">
        <lane id=":cluster_23464_7796_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.60" shape="5155.11,2074.78,46.90 5149.42,2079.08,47.00 5140.46,2085.76,47.15 5131.44,2092.35,47.30 5125.56,2096.36,47.40"/>
    </edge>
    <edge id=":cluster_23464_7796_5" function="internal">
        <lane id=":cluster_23464_7796_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.97" shape="5155.11,2074.78,46.90 5152.04,2076.53,46.90 5151.61,2076.60,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_12" function="internal">
        <lane id=":cluster_23464_7796_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="9.32" shape="5151.61,2076.60,46.90 5148.97,2077.08,46.90 5145.93,2076.44,46.90 5142.90,2074.62,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_6" function="internal">
        <lane id=":cluster_23464_7796_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.05" length="9.01" shape="5144.90,2072.12,46.90 5146.96,2073.36,46.90 5149.02,2073.79,46.90 5151.09,2073.41,46.90 5153.18,2072.23,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_7" function="internal">
        <lane id=":cluster_23464_7796_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.14" shape="5144.90,2072.12,46.90 5144.76,2076.63,46.90 5140.86,2083.82,46.90 5136.79,2091.16,46.90 5136.13,2096.17,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_8" function="internal">
        <lane id=":cluster_23464_7796_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.47" length="32.19" shape="5144.90,2072.12,46.90 5144.67,2076.65,46.97 5139.63,2083.78,47.11 5132.39,2091.14,47.27 5125.56,2096.36,47.40"/>
    </edge>
    <edge id=":cluster_23464_7796_9" function="internal">
        <lane id=":cluster_23464_7796_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.25" length="28.97" shape="5123.95,2093.59,47.40 5134.40,2087.02,47.19 5141.04,2081.67,47.04 5143.88,2077.53,46.95 5142.90,2074.62,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_10" function="internal">
        <lane id=":cluster_23464_7796_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.21" shape="5123.95,2093.59,47.40 5129.78,2089.62,47.30 5138.69,2083.10,47.15 5147.54,2076.49,47.00 5153.18,2072.23,46.90"/>
    </edge>
    <edge id=":cluster_23464_7796_11" function="internal">
        <lane id=":cluster_23464_7796_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.52" length="3.38" shape="5123.95,2093.59,47.40 5127.08,2092.32,47.28"/>
    </edge>
    <edge id=":cluster_23464_7796_13" function="internal">
        <lane id=":cluster_23464_7796_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.52" length="10.50" shape="5127.08,2092.32,47.28 5127.40,2092.19,47.27 5130.58,2092.16,47.15 5133.49,2093.48,47.04 5136.13,2096.17,46.90"/>
    </edge>
    <edge id=":cluster_5604_5747_0" function="internal">
        <lane id=":cluster_5604_5747_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.83" shape="5089.05,2302.41,54.38 5076.62,2277.53,55.15"/>
    </edge>
    <edge id=":cluster_5604_5747_1" function="internal">
        <lane id=":cluster_5604_5747_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.66" length="3.89" shape="5089.05,2302.41,54.38 5087.91,2298.97,54.36 5087.93,2298.71,54.36"/>
    </edge>
    <edge id=":cluster_5604_5747_9" function="internal">
        <lane id=":cluster_5604_5747_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.66" length="10.24" shape="5087.93,2298.71,54.36 5088.09,2295.75,54.34 5089.57,2292.76,54.33 5092.36,2289.99,54.31"/>
    </edge>
    <edge id=":cluster_5604_5747_2" function="internal">
        <lane id=":cluster_5604_5747_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.07" length="9.64" shape="5094.32,2292.53,54.31 5092.36,2294.44,54.33 5091.31,2296.49,54.34 5091.16,2298.66,54.36 5091.91,2300.98,54.38"/>
    </edge>
    <edge id=":cluster_5604_5747_3" function="internal">
        <lane id=":cluster_5604_5747_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="5.20" shape="5094.32,2292.53,54.31 5090.33,2292.46,54.44 5089.35,2291.76,54.49"/>
    </edge>
    <edge id=":cluster_5604_5747_10" function="internal">
        <lane id=":cluster_5604_5747_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="19.32" shape="5089.35,2291.76,54.49 5085.20,2288.80,54.66 5080.20,2283.26,54.92 5076.62,2277.53,55.15"/>
    </edge>
    <edge id=":cluster_5604_5747_4" function="internal">
        <lane id=":cluster_5604_5747_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.77" length="20.55" shape="5079.53,2276.19,55.15 5083.36,2283.60,54.81 5086.78,2288.37,54.57 5089.78,2290.50,54.41 5092.36,2289.99,54.31"/>
    </edge>
    <edge id=":cluster_5604_5747_5" function="internal">
        <lane id=":cluster_5604_5747_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.72" shape="5079.53,2276.19,55.15 5091.91,2300.98,54.38"/>
    </edge>
    <edge id=":cluster_5604_5747_6" function="internal">
        <lane id=":cluster_5604_5747_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.00" length="9.35" shape="5074.13,2285.64,55.15 5076.06,2283.91,55.15 5077.12,2281.98,55.15 5077.31,2279.86,55.15 5076.62,2277.53,55.15"/>
    </edge>
    <edge id=":cluster_5604_5747_7" function="internal">
        <lane id=":cluster_5604_5747_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.26" shape="5074.13,2285.64,55.15 5078.16,2285.55,54.97 5083.31,2287.90,54.73 5088.42,2290.20,54.48 5092.36,2289.99,54.31"/>
    </edge>
    <edge id=":cluster_5604_5747_8" function="internal">
        <lane id=":cluster_5604_5747_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.22" length="20.41" shape="5074.13,2285.64,55.15 5077.99,2285.97,55.03 5083.10,2289.72,54.83 5088.17,2295.27,54.59 5089.63,2297.50,54.51"/>
    </edge>
    <edge id=":cluster_5604_5747_11" function="internal">
        <lane id=":cluster_5604_5747_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.22" length="4.16" shape="5089.63,2297.50,54.51 5091.91,2300.98,54.38"/>
    </edge>

    <edge id="--427879" from="11131" to="9592" priority="3" type="highway.residential" shape="4716.04,1420.31,11.90 4715.63,1450.76,9.61 4715.37,1465.81,8.10 4715.13,1480.23,8.10 4619.41,1469.79,12.70">
        <lane id="--427879_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="144.91" shape="4717.54,1427.84,11.90 4717.23,1450.78,9.61 4716.97,1465.84,8.10 4716.70,1482.01,8.10 4626.81,1472.21,12.70"/>
    </edge>
    <edge id="--427880#1" from="9592" to="13018" priority="3" type="highway.residential" shape="4619.41,1469.79,12.70 4623.45,1452.73,13.30 4625.13,1445.91,14.36 4630.51,1424.04,16.90">
        <lane id="--427880#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.17" shape="4619.61,1462.00,12.70 4621.89,1452.36,13.30 4623.58,1445.53,14.36 4627.62,1429.08,16.90"/>
    </edge>
    <edge id="--427912" from="9768" to="6224" priority="11" type="highway.secondary" shape="4581.58,1884.37,59.70 4592.56,1894.85,60.00 4623.84,1925.94,61.90 4631.16,1938.02,62.60 4633.14,1945.70,62.70 4633.19,1954.32,62.90 4626.20,1967.97,63.40 4620.52,1972.86,63.40 4617.25,1975.67,63.83 4612.22,1980.55,65.00">
        <lane id="--427912_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="4586.82,1887.16,59.81 4593.68,1893.70,60.00 4625.11,1924.94,61.90 4632.65,1937.39,62.60 4634.74,1945.49,62.70 4634.79,1954.70,62.90 4627.48,1968.98,63.40 4621.56,1974.07,63.40 4618.33,1976.85,63.83 4609.97,1984.96,65.00"/>
    </edge>
    <edge id="-1305#0" from="17615" to="7791" priority="3" type="highway.residential" shape="5187.56,2569.41,67.40 5180.60,2555.50,68.34 5179.16,2551.88,68.75 5177.51,2547.72,68.80 5174.30,2530.31,68.60 5168.75,2519.21,68.60 5164.10,2513.34,68.60 5126.46,2478.08,67.10">
        <lane id="-1305#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="99.71" shape="5183.24,2564.35,67.40 5179.14,2556.15,68.34 5177.67,2552.47,68.75 5175.96,2548.16,68.80 5172.77,2530.82,68.60 5167.39,2520.07,68.60 5162.92,2514.43,68.60 5130.08,2483.66,67.29"/>
    </edge>
    <edge id="-1305#5" from="17191" to="17615" priority="3" type="highway.residential" shape="5298.94,2745.35,72.20 5296.56,2718.11,72.40 5293.74,2696.69,72.40 5289.72,2679.68,71.70 5286.33,2668.44,70.60 5282.93,2661.89,72.30 5274.80,2649.86,71.90 5255.37,2628.57,71.00 5246.05,2617.94,70.60 5244.76,2616.93,70.95 5233.14,2607.69,69.80 5213.46,2595.23,66.80 5207.87,2591.65,66.60 5195.78,2584.03,66.40 5192.86,2579.94,67.80 5187.56,2569.41,67.40">
        <lane id="-1305#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="212.56" shape="5297.35,2745.49,72.20 5294.97,2718.28,72.40 5292.16,2696.98,72.40 5288.17,2680.10,71.70 5284.84,2669.04,70.60 5281.55,2662.71,72.30 5273.54,2650.85,71.90 5254.18,2629.64,71.00 5244.95,2619.11,70.60 5243.77,2618.19,70.95 5232.21,2609.00,69.80 5212.60,2596.58,66.80 5207.01,2593.00,66.60 5194.66,2585.22,66.40 5191.49,2580.77,67.80 5189.80,2577.42,67.40"/>
    </edge>
    <edge id="-1313#0" from="cluster_10266_13918" to="11071" priority="3" type="highway.residential" shape="5204.36,2174.20,41.90 5217.96,2193.83,42.80">
        <lane id="-1313#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.13" shape="5208.96,2178.03,42.58 5215.29,2187.17,42.72"/>
    </edge>
    <edge id="-1313#1" from="3391" to="cluster_10266_13918" priority="3" type="highway.residential" shape="5246.64,2133.52,41.60 5238.25,2134.36,41.10 5221.89,2143.32,41.20 5215.88,2150.08,41.20 5211.43,2157.53,41.20 5204.36,2174.20,41.90">
        <lane id="-1313#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.04" shape="5243.33,2135.46,41.60 5238.73,2135.92,41.10 5222.90,2144.59,41.20 5217.18,2151.03,41.20 5212.86,2158.26,41.20 5208.08,2169.52,42.58"/>
    </edge>
    <edge id="-1313#2" from="11071" to="3391" priority="3" type="highway.residential" shape="5217.96,2193.83,42.80 5225.63,2189.24,42.57 5229.05,2187.06,42.09 5240.94,2179.47,41.70 5252.88,2170.25,41.40 5258.81,2163.79,41.10 5261.76,2157.76,41.10 5260.22,2147.85,41.10 5253.84,2139.00,41.10 5246.64,2133.52,41.60">
        <lane id="-1313#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="74.05" shape="5223.14,2188.87,42.62 5224.79,2187.88,42.57 5228.19,2185.71,42.09 5240.02,2178.16,41.70 5251.79,2169.07,41.40 5257.47,2162.88,41.10 5260.10,2157.51,41.10 5258.70,2148.47,41.10 5252.68,2140.13,41.10 5248.45,2136.91,41.40"/>
    </edge>
    <edge id="-1318" from="8382" to="13396" priority="3" type="highway.residential" shape="5318.66,2614.49,52.30 5302.26,2615.02,53.37 5286.91,2609.03,55.71 5283.98,2607.88,55.90 5278.55,2603.67,56.50 5269.31,2584.71,57.90 5262.54,2566.21,57.90 5258.12,2553.28,58.10 5249.85,2529.94,58.10 5248.75,2524.62,58.10 5251.90,2517.16,57.60 5253.39,2511.73,58.00 5252.78,2506.27,58.00 5250.26,2502.05,58.00 5244.46,2495.47,57.70 5239.88,2493.31,57.20 5230.64,2491.80,58.80 5226.79,2488.47,60.80 5192.39,2458.88,58.00 5188.93,2455.64,57.80 5183.71,2448.91,57.10 5179.06,2436.34,56.30 5177.16,2425.06,55.60 5177.91,2418.19,55.38 5178.20,2415.51,55.07 5183.63,2405.32,54.80">
        <lane id="-1318_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="270.94" shape="5309.83,2616.38,52.30 5301.98,2616.63,53.37 5286.33,2610.52,55.71 5283.18,2609.29,55.90 5277.28,2604.71,56.50 5267.84,2585.34,57.90 5261.03,2566.74,57.90 5256.61,2553.81,58.10 5248.31,2530.37,58.10 5247.08,2524.46,58.10 5250.38,2516.63,57.60 5251.77,2511.60,58.00 5251.23,2506.79,58.00 5248.96,2503.00,58.00 5243.48,2496.78,57.70 5239.40,2494.85,57.20 5229.94,2493.31,58.80 5225.74,2489.68,60.80 5191.32,2460.07,58.00 5187.74,2456.72,57.80 5182.29,2449.70,57.10 5177.51,2436.75,56.30 5175.55,2425.11,55.60 5176.32,2418.02,55.38 5176.64,2415.03,55.07 5177.87,2412.73,54.80"/>
    </edge>
    <edge id="-1325#2" from="11071" to="cluster_5604_5747" priority="3" type="highway.residential" shape="5217.96,2193.83,42.80 5170.33,2232.19,48.10 5128.33,2264.32,50.50 5118.68,2271.75,51.01 5100.19,2285.99,54.08 5087.49,2295.76,54.50">
        <lane id="-1325#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="150.02" shape="5212.15,2200.56,42.80 5171.32,2233.45,48.10 5129.30,2265.59,50.50 5119.66,2273.02,51.01 5101.17,2287.26,54.08 5094.32,2292.53,54.31"/>
    </edge>
    <edge id="-1326#0" from="21586" to="3088" priority="3" type="highway.residential" shape="5433.79,2572.55,7.40 5437.43,2614.28,9.20 5443.35,2649.12,12.50 5452.64,2669.98,15.80 5461.18,2684.87,17.10">
        <lane id="-1326#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="88.20" shape="5437.90,2601.20,7.40 5439.02,2614.08,9.20 5444.89,2648.65,12.50 5454.07,2669.25,15.80 5462.57,2684.07,17.10"/>
    </edge>
    <edge id="-1326#1" from="cluster_16672_19169_20280_7622" to="21586" priority="3" type="highway.residential" shape="5479.23,2526.33,5.80 5456.83,2531.03,6.20 5449.10,2533.41,6.20 5442.43,2538.02,6.20 5439.31,2543.27,6.20 5433.79,2572.55,7.40">
        <lane id="-1326#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.15" shape="5474.58,2528.94,5.89 5457.23,2532.58,6.20 5449.81,2534.87,6.20 5443.63,2539.14,6.20 5440.83,2543.84,6.20 5436.26,2568.06,7.20"/>
    </edge>
    <edge id="-1338#4" from="15257" to="26131" priority="3" type="highway.residential" shape="5313.43,2459.61,42.30 5316.97,2475.01,42.00 5320.14,2487.57,42.00 5327.83,2520.57,41.80 5344.61,2571.64,40.90 5347.53,2579.84,39.75 5349.68,2585.79,40.80 5366.19,2630.66,37.40 5370.73,2643.15,36.50 5405.04,2730.09,30.40 5416.51,2745.37,28.00 5448.32,2779.16,24.70 5492.80,2825.92,20.30">
        <lane id="-1338#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="406.25" shape="5317.20,2468.88,42.11 5318.53,2474.63,42.00 5321.69,2487.19,42.00 5329.37,2520.14,41.80 5346.12,2571.12,40.90 5349.04,2579.30,39.75 5351.18,2585.24,40.80 5367.69,2630.11,37.40 5372.23,2642.58,36.50 5406.45,2729.30,30.40 5417.74,2744.34,28.00 5449.48,2778.06,24.70 5493.96,2824.82,20.30"/>
    </edge>
    <edge id="-1338#6" from="3487" to="15257" priority="3" type="highway.residential" shape="5200.16,2294.41,43.90 5279.48,2400.01,43.00 5281.72,2403.25,44.70 5303.61,2434.38,42.50 5310.45,2446.70,42.50 5313.43,2459.61,42.30">
        <lane id="-1338#6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="189.10" shape="5206.04,2299.57,43.85 5280.78,2399.07,43.00 5283.03,2402.33,44.70 5304.97,2433.53,42.50 5311.96,2446.12,42.50 5313.70,2453.65,42.39"/>
    </edge>
    <edge id="-1341" from="24825" to="5800" priority="3" type="highway.residential" shape="5104.78,2109.71,49.70 5097.11,2099.67,49.60 5081.50,2076.08,50.50">
        <lane id="-1341_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.69" shape="5099.05,2104.84,49.64 5095.81,2100.60,49.60 5084.59,2083.65,50.50"/>
    </edge>
    <edge id="-1342" from="16504" to="18516" priority="3" type="highway.residential">
        <lane id="-1342_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.00" shape="5266.10,2328.44,38.60 5234.64,2282.16,40.80"/>
    </edge>
    <edge id="-1345#10" from="2449" to="8382" priority="11" type="highway.secondary" shape="5382.12,2773.31,54.10 5357.03,2703.52,52.30 5352.61,2692.18,52.21 5336.79,2651.62,52.26 5334.77,2647.36,52.27 5318.66,2614.49,52.30">
        <lane id="-1345#10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="164.97" shape="5380.61,2773.85,54.10 5355.53,2704.08,52.30 5351.12,2692.76,52.21 5335.32,2652.25,52.26 5333.33,2648.05,52.27 5319.89,2620.64,52.30"/>
    </edge>
    <edge id="-1345#3" from="13396" to="cluster_5604_5747" priority="11" type="highway.secondary" shape="5183.63,2405.32,54.80 5160.23,2387.23,53.90 5127.87,2354.48,54.40 5115.76,2342.36,54.40 5107.92,2332.23,54.00 5099.51,2319.62,54.00 5087.49,2295.76,54.50">
        <lane id="-1345#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.14" shape="5176.01,2401.45,54.80 5159.17,2388.43,53.90 5126.73,2355.61,54.40 5114.56,2343.42,54.40 5106.62,2333.16,54.00 5098.12,2320.43,54.00 5089.05,2302.41,54.38"/>
    </edge>
    <edge id="-1345#8" from="8382" to="13396" priority="11" type="highway.secondary" shape="5318.66,2614.49,52.30 5309.84,2595.90,52.80 5307.93,2591.74,52.90 5287.02,2532.30,53.90 5278.17,2510.57,53.90 5272.03,2498.30,54.00 5267.51,2488.92,54.00 5262.75,2481.57,54.10 5260.37,2479.13,54.00 5233.68,2452.18,54.50 5212.96,2431.27,54.60 5199.70,2419.73,53.89 5192.39,2413.37,54.57 5183.63,2405.32,54.80">
        <lane id="-1345#8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="236.43" shape="5313.41,2607.15,52.30 5308.39,2596.58,52.80 5306.45,2592.34,52.90 5285.52,2532.87,53.90 5276.71,2511.23,53.90 5270.59,2499.01,54.00 5266.11,2489.71,54.00 5261.49,2482.57,54.10 5259.23,2480.25,54.00 5232.54,2453.31,54.50 5211.87,2432.44,54.60 5198.65,2420.94,53.89 5191.32,2414.56,54.57 5188.87,2412.31,54.63"/>
    </edge>
    <edge id="-1346#0" from="18516" to="5074" priority="3" type="highway.residential" shape="5232.02,2275.47,40.80 5240.29,2268.13,40.14 5243.56,2263.68,39.30 5247.25,2255.37,38.80 5248.43,2241.66,38.50">
        <lane id="-1346#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.31" shape="5235.97,2269.82,40.80 5239.10,2267.05,40.14 5242.17,2262.87,39.30 5245.68,2254.97,38.80 5245.86,2252.83,38.50"/>
    </edge>
    <edge id="-1346#1" from="3487" to="18516" priority="3" type="highway.residential" shape="5200.16,2294.41,43.90 5216.61,2285.17,42.34 5218.72,2283.99,42.01 5232.02,2275.47,40.80">
        <lane id="-1346#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.54" shape="5206.05,2289.27,43.90 5215.83,2283.77,42.34 5217.90,2282.62,42.01 5225.26,2277.90,40.80"/>
    </edge>
    <edge id="-1346#2" from="13396" to="3487" priority="3" type="highway.residential" shape="5183.63,2405.32,54.80 5194.84,2399.56,54.32 5197.88,2393.41,53.51 5198.64,2391.42,53.25 5200.48,2386.60,52.90 5200.64,2378.07,50.90 5192.93,2366.12,51.40 5185.38,2355.07,50.20 5180.34,2340.11,49.10 5179.77,2324.51,47.60 5182.15,2314.81,46.60 5185.54,2307.93,45.90 5192.91,2300.57,44.24 5200.16,2294.41,43.90">
        <lane id="-1346#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="116.23" shape="5190.54,2399.97,54.80 5193.64,2398.38,54.32 5196.41,2392.77,53.51 5197.15,2390.85,53.25 5198.89,2386.29,52.90 5199.03,2378.53,50.90 5191.60,2367.01,51.40 5183.93,2355.79,50.20 5178.75,2340.40,49.10 5178.16,2324.35,47.60 5180.64,2314.26,46.60 5184.22,2306.99,45.90 5191.82,2299.39,44.24 5193.49,2297.98,43.90"/>
    </edge>
    <edge id="-1362#0" from="2553" to="14" priority="10" type="highway.tertiary" shape="5454.04,2705.86,19.10 5447.45,2690.31,19.30 5427.67,2633.86,18.70 5422.33,2608.00,17.90">
        <lane id="-1362#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.87" shape="5452.53,2706.39,19.10 5445.96,2690.89,19.30 5426.12,2634.29,18.70 5419.65,2602.91,17.73"/>
    </edge>
    <edge id="-1373" from="26023" to="21586" priority="3" type="highway.residential">
        <lane id="-1373_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="54.77" shape="5460.35,2651.78,11.00 5441.99,2600.31,7.40"/>
    </edge>
    <edge id="-1376#1" from="23413" to="cluster_10266_13918" priority="3" type="highway.residential" shape="5180.40,2155.55,43.90 5193.44,2168.91,43.25">
        <lane id="-1376#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.48" shape="5186.28,2159.28,43.90 5189.27,2162.35,42.58"/>
    </edge>
    <edge id="-1376#2" from="cluster_23464_7796" to="23413" priority="3" type="highway.residential" shape="5130.68,2091.53,47.40 5170.95,2145.62,44.58 5172.16,2147.25,44.35 5180.40,2155.55,43.90">
        <lane id="-1376#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.32" shape="5136.13,2096.17,46.90 5172.23,2144.66,44.58 5173.38,2146.20,44.35 5176.10,2148.94,43.90"/>
    </edge>
    <edge id="-1382#1" from="15257" to="21293" priority="3" type="highway.residential" shape="5313.43,2459.61,42.30 5301.24,2472.15,42.40 5300.86,2480.40,42.80 5305.57,2492.38,43.60 5308.86,2500.15,44.20 5336.46,2584.59,44.30">
        <lane id="-1382#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="124.27" shape="5307.69,2467.81,42.36 5302.81,2472.83,42.40 5302.47,2480.13,42.80 5307.05,2491.78,43.60 5310.36,2499.59,44.20 5337.98,2584.09,44.30"/>
    </edge>
    <edge id="-1388#2" from="4484" to="10806" priority="3" type="highway.residential" shape="5377.71,2171.89,34.10 5379.30,2185.11,33.90 5381.71,2202.57,31.60 5381.30,2211.72,30.40 5377.63,2228.24,30.00 5376.33,2233.65,29.60 5371.93,2244.40,29.60 5366.56,2253.02,29.10 5361.73,2259.40,29.00 5349.81,2268.92,29.10 5337.45,2273.86,31.10 5327.60,2274.80,31.30 5317.82,2274.03,31.90 5302.88,2269.94,33.10 5297.45,2269.75,34.30 5295.04,2269.73,33.40 5288.05,2271.45,34.34 5278.13,2276.82,34.80">
        <lane id="-1388#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="172.56" shape="5379.89,2176.63,34.03 5380.89,2184.91,33.90 5383.31,2202.50,31.60 5382.89,2211.93,30.40 5379.19,2228.59,30.00 5377.86,2234.14,29.60 5373.36,2245.13,29.60 5367.88,2253.93,29.10 5362.88,2260.53,29.00 5350.62,2270.32,29.10 5337.83,2275.43,31.10 5327.61,2276.41,31.30 5317.54,2275.61,31.90 5302.64,2271.53,33.10 5297.41,2271.35,34.30 5295.23,2271.33,33.40 5288.63,2272.95,34.34 5285.67,2274.56,34.80"/>
    </edge>
    <edge id="-1388#4" from="19808" to="4484" priority="3" type="highway.residential" shape="5258.39,2011.66,32.80 5282.99,2026.85,33.40 5301.75,2040.38,33.50 5310.69,2049.93,33.60 5319.32,2059.41,33.70 5327.30,2070.83,33.90 5334.51,2077.31,33.70 5345.15,2090.84,33.50 5360.47,2112.05,33.90 5361.25,2113.09,32.90 5378.97,2142.03,34.00 5382.47,2151.38,34.30 5382.14,2160.23,34.30 5377.71,2171.89,34.10">
        <lane id="-1388#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="204.67" shape="5259.23,2010.30,32.80 5283.88,2025.52,33.40 5302.81,2039.17,33.50 5311.87,2048.84,33.60 5320.57,2058.41,33.70 5328.51,2069.76,33.90 5335.68,2076.21,33.70 5346.43,2089.88,33.50 5361.77,2111.11,33.90 5362.58,2112.19,32.90 5380.41,2141.33,34.00 5384.08,2151.12,34.30 5383.73,2160.55,34.30 5382.55,2163.66,34.25"/>
    </edge>
    <edge id="-1392#2" from="12952" to="19837" priority="3" type="highway.residential" shape="5340.83,2349.38,28.10 5352.66,2344.09,27.60 5357.29,2340.33,27.00 5364.36,2325.16,25.40 5365.38,2318.67,25.00 5368.98,2297.15,23.70 5384.12,2274.65,21.00 5392.78,2253.86,19.70 5397.13,2248.92,19.50 5399.88,2248.21,19.30 5402.83,2247.39,19.00 5407.36,2249.06,18.90 5411.53,2253.86,18.90 5412.31,2258.81,18.70 5411.45,2263.48,18.30 5400.81,2275.21,16.70 5384.12,2299.23,15.50 5378.89,2306.33,14.20 5378.18,2310.19,14.20 5378.10,2317.11,13.80 5379.28,2320.93,13.40 5385.63,2333.41,13.30 5394.89,2342.52,11.70 5401.15,2350.57,9.40 5404.38,2357.18,10.00 5406.46,2362.60,9.40 5417.27,2367.50,9.40">
        <lane id="-1392#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="267.48" shape="5345.64,2345.48,28.10 5351.81,2342.72,27.60 5356.00,2339.32,27.00 5362.81,2324.69,25.40 5363.80,2318.41,25.00 5367.46,2296.54,23.70 5382.70,2273.89,21.00 5391.40,2253.00,19.70 5396.25,2247.49,19.50 5399.47,2246.66,19.30 5402.90,2245.71,19.00 5408.30,2247.70,18.90 5413.04,2253.16,18.90 5413.93,2258.83,18.70 5412.94,2264.22,18.30 5402.06,2276.21,16.70 5385.42,2300.16,15.50 5380.40,2306.98,14.20 5379.78,2310.35,14.20 5379.70,2316.88,13.80 5380.77,2320.33,13.40 5386.94,2332.45,13.30 5396.09,2341.45,11.70 5402.51,2349.72,9.40 5405.85,2356.54,10.00 5407.72,2361.41,9.40 5411.50,2363.13,9.40"/>
    </edge>
    <edge id="-1392#3" from="10806" to="12952" priority="3" type="highway.residential" shape="5278.13,2276.82,34.80 5316.11,2327.39,30.60 5322.15,2336.62,29.90 5324.96,2339.52,29.71 5328.13,2342.81,29.19 5340.83,2349.38,28.10">
        <lane id="-1392#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="84.16" shape="5284.04,2282.03,34.80 5317.42,2326.47,30.60 5323.41,2335.62,29.90 5326.11,2338.41,29.71 5329.10,2341.51,29.19 5337.24,2345.72,28.10"/>
    </edge>
    <edge id="-1392#4" from="5074" to="10806" priority="3" type="highway.residential" shape="5248.43,2241.66,38.50 5263.80,2258.66,38.50 5265.31,2260.57,37.95 5278.13,2276.82,34.80">
        <lane id="-1392#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.52" shape="5257.23,2249.01,38.50 5265.02,2257.63,38.50 5266.57,2259.58,37.95 5275.24,2270.57,34.80"/>
    </edge>
    <edge id="-1392#5" from="11071" to="5074" priority="3" type="highway.residential" shape="5217.96,2193.83,42.80 5220.89,2203.53,42.70 5230.68,2219.51,42.50 5237.37,2227.22,40.66 5240.50,2230.83,39.87 5248.43,2241.66,38.50">
        <lane id="-1392#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.13" shape="5222.02,2201.74,42.71 5222.36,2202.87,42.70 5231.98,2218.56,42.50 5238.58,2226.17,40.66 5241.75,2229.83,39.87 5246.65,2236.52,38.50"/>
    </edge>
    <edge id="-1414" from="2353" to="24688" priority="3" type="highway.residential" shape="5081.20,2589.34,84.70 5073.63,2595.32,85.38 5071.32,2597.39,85.93 5068.53,2599.89,86.57 5054.95,2612.06,88.40">
        <lane id="-1414_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.73" shape="5077.68,2594.16,84.70 5074.66,2596.54,85.38 5072.39,2598.58,85.93 5069.60,2601.08,86.57 5061.58,2608.27,88.40"/>
    </edge>
    <edge id="-1416#2" from="20827" to="5889" priority="3" type="highway.residential" shape="4847.38,2508.58,108.30 4843.00,2502.40,109.00 4839.07,2491.37,109.10 4836.67,2484.83,109.20 4824.33,2460.69,109.20 4825.47,2449.08,108.60 4825.58,2447.97,108.60 4824.18,2443.97,108.40 4818.19,2436.30,108.40 4803.42,2422.57,108.10 4785.99,2401.33,107.70 4772.92,2388.78,107.90 4765.63,2381.20,107.90 4758.77,2372.60,108.20">
        <lane id="-1416#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="160.23" shape="4846.07,2509.51,108.30 4841.57,2503.15,109.00 4837.56,2491.91,109.10 4835.20,2485.47,109.20 4822.69,2461.00,109.20 4823.88,2448.92,108.60 4823.95,2448.16,108.60 4822.76,2444.75,108.40 4817.01,2437.39,108.40 4802.25,2423.67,108.10 4784.81,2402.42,107.70 4771.79,2389.91,107.90 4764.43,2382.26,107.90 4761.97,2379.18,108.01"/>
    </edge>
    <edge id="-1419" from="11807" to="7021" priority="3" type="highway.residential" shape="5073.10,2501.63,70.70 5072.24,2495.48,71.40 5067.70,2487.10,74.60 5088.42,2459.99,74.60 5100.56,2444.14,67.11 5103.84,2439.15,66.30">
        <lane id="-1419_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.41" shape="5071.52,2501.85,70.70 5070.70,2495.99,71.40 5065.80,2486.95,74.60 5087.15,2459.02,74.60 5099.25,2443.21,67.11 5100.41,2441.45,66.30"/>
    </edge>
    <edge id="-1420" from="15335" to="14365" priority="3" type="highway.residential" shape="5021.49,2324.48,64.80 5004.19,2339.71,66.64 5003.88,2344.95,67.20 5006.50,2351.78,67.40 5009.85,2357.63,67.00 5019.27,2372.27,67.80 5032.87,2391.54,65.81 5035.65,2395.49,66.04 5040.35,2403.45,66.20">
        <lane id="-1420_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.51" shape="5018.19,2329.52,64.80 5005.75,2340.47,66.64 5005.50,2344.70,67.20 5007.95,2351.09,67.40 5011.22,2356.80,67.00 5020.60,2371.38,67.80 5034.18,2390.62,65.81 5037.00,2394.62,66.04 5038.64,2397.41,66.10"/>
    </edge>
    <edge id="-1424#0" from="cluster_136_17440" to="23587" priority="3" type="highway.residential" shape="4902.03,2390.09,85.10 4890.32,2401.11,86.42 4883.54,2406.92,87.88 4880.37,2408.67,88.47 4880.08,2408.89,88.53 4877.35,2408.60,88.98 4875.20,2407.36,89.38 4871.80,2405.40,89.20 4838.12,2380.17,90.20 4822.65,2369.01,93.20 4815.88,2365.60,95.20 4807.93,2363.90,96.00 4783.90,2330.81,96.50">
        <lane id="-1424#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="151.92" shape="4897.50,2396.55,85.05 4891.39,2402.30,86.42 4884.46,2408.24,87.88 4881.16,2410.06,88.47 4880.54,2410.55,88.53 4876.84,2410.16,88.98 4874.40,2408.75,89.38 4870.92,2406.74,89.20 4837.17,2381.46,90.20 4821.82,2370.38,93.20 4815.34,2367.12,95.20 4807.00,2365.34,96.00 4782.61,2331.75,96.50"/>
    </edge>
    <edge id="-1424#2" from="15780" to="cluster_136_17440" priority="3" type="highway.residential" shape="4919.57,2383.47,82.60 4907.28,2392.11,85.00">
        <lane id="-1424#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" shape="4913.94,2389.38,83.82 4913.92,2389.40,83.82"/>
    </edge>
    <edge id="-1425" from="20835" to="11399" priority="3" type="highway.residential" shape="5070.65,2413.34,63.80 5067.91,2417.62,64.00 5064.95,2421.15,65.40 5052.81,2437.10,67.00 5042.13,2449.64,69.10">
        <lane id="-1425_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.43" shape="5070.16,2417.07,63.93 5069.20,2418.57,64.00 5066.20,2422.15,65.40 5054.06,2438.10,67.00 5043.35,2450.68,69.10"/>
    </edge>
    <edge id="-1427#0" from="21620" to="cluster_10266_13918" priority="3" type="highway.residential" shape="5125.95,2220.59,48.00 5193.44,2168.91,43.25">
        <lane id="-1427#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.59" shape="5133.73,2212.62,48.00 5186.43,2172.27,42.58"/>
    </edge>
    <edge id="-1427#2" from="11281" to="21620" priority="3" type="highway.residential" shape="5071.34,2262.29,54.00 5081.01,2254.84,53.50 5107.27,2234.79,50.06 5109.26,2233.27,49.77 5125.95,2220.59,48.00">
        <lane id="-1427#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.47" shape="5076.79,2256.07,54.00 5080.04,2253.57,53.50 5106.30,2233.52,50.06 5108.29,2232.00,49.77 5120.63,2222.62,48.00"/>
    </edge>
    <edge id="-1436" from="19637" to="cluster_1364_5551" priority="3" type="highway.residential" shape="4789.46,2499.51,121.10 4785.98,2494.55,120.50 4783.29,2495.85,121.29 4766.53,2503.94,123.60">
        <lane id="-1436_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.91" shape="4788.15,2500.43,121.10 4785.45,2496.58,120.50 4783.99,2497.29,121.29 4775.84,2501.22,123.70"/>
    </edge>
    <edge id="-1438" from="14035" to="18700" priority="3" type="highway.residential" shape="4554.89,2400.77,162.50 4504.68,2387.59,161.40 4488.58,2390.91,160.60 4463.83,2400.29,159.80 4443.72,2402.20,158.40">
        <lane id="-1438_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.87" shape="4554.48,2402.32,162.50 4504.64,2389.23,161.40 4489.03,2392.45,160.60 4464.20,2401.86,159.80 4447.51,2403.45,158.65"/>
    </edge>
    <edge id="-1439" from="7351" to="18739" priority="3" type="highway.residential" shape="4424.00,2354.57,132.70 4427.01,2334.59,131.40 4431.37,2329.86,131.60 4434.91,2311.65,131.40 4436.41,2306.32,131.40 4441.84,2299.70,130.30 4447.94,2294.22,129.80 4452.34,2291.89,129.54 4463.36,2286.05,130.29 4470.32,2280.01,130.50">
        <lane id="-1439_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="90.10" shape="4422.42,2354.33,132.70 4425.50,2333.87,131.40 4429.89,2329.11,131.60 4433.35,2311.28,131.40 4434.96,2305.56,131.40 4440.68,2298.59,130.30 4447.02,2292.90,129.80 4451.59,2290.48,129.54 4462.45,2284.72,130.29 4465.23,2282.31,130.38"/>
    </edge>
    <edge id="-1441" from="7416" to="11683" priority="3" type="highway.residential" shape="4696.06,2499.91,137.90 4703.02,2502.12,137.80 4708.45,2498.53,137.60 4707.31,2491.04,137.60 4700.79,2483.17,137.50 4690.97,2472.98,136.90 4678.83,2467.46,133.80 4677.11,2465.02,133.69 4675.74,2463.08,133.42 4679.52,2453.37,133.00">
        <lane id="-1441_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.29" shape="4696.54,2498.39,137.90 4702.78,2500.36,137.80 4706.71,2497.76,137.60 4705.79,2491.72,137.60 4699.60,2484.24,137.50 4690.03,2474.31,136.90 4677.77,2468.74,133.80 4675.80,2465.94,133.69 4673.94,2463.30,133.42 4674.98,2460.61,133.00"/>
    </edge>
    <edge id="-1443#1" from="9337" to="4731" priority="3" type="highway.residential" shape="4840.81,2337.16,87.10 4799.63,2293.55,90.20 4795.08,2290.28,90.20 4789.50,2286.22,90.20">
        <lane id="-1443#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="61.92" shape="4834.93,2333.27,87.10 4798.57,2294.76,90.20 4794.14,2291.58,90.20 4791.38,2289.57,90.20"/>
    </edge>
    <edge id="-1443#2" from="cluster_136_17440" to="9337" priority="3" type="highway.residential" shape="4902.03,2390.09,85.10 4880.82,2373.45,85.30 4873.19,2369.21,85.30 4866.71,2364.39,85.30 4840.81,2337.16,87.10">
        <lane id="-1443#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.32" shape="4894.97,2386.58,85.16 4879.93,2374.79,85.30 4872.32,2370.56,85.30 4865.65,2365.59,85.30 4844.88,2343.76,87.10"/>
    </edge>
    <edge id="-1446#1" from="23587" to="cluster_136_17440" priority="3" type="highway.residential" shape="4783.90,2330.81,96.50 4807.93,2363.90,96.00 4815.88,2365.60,95.20 4822.65,2369.01,93.20 4838.12,2380.17,90.20 4871.80,2405.40,89.20 4875.20,2407.36,89.38 4877.35,2408.60,88.98 4880.08,2408.89,88.53 4880.37,2408.67,88.47 4883.54,2406.92,87.88 4890.32,2401.11,86.42 4902.03,2390.09,85.10">
        <lane id="-1446#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="146.58" shape="4785.19,2329.87,96.50 4808.86,2362.46,96.00 4816.42,2364.08,95.20 4823.48,2367.64,93.20 4839.07,2378.88,90.20 4872.68,2404.06,89.20 4876.00,2405.97,89.38 4877.86,2407.04,88.98 4879.62,2407.23,88.53 4879.50,2407.33,88.47 4882.62,2405.60,87.88 4889.25,2399.92,86.42 4895.31,2394.22,85.05"/>
    </edge>
    <edge id="-1448" from="15780" to="cluster_12458_18735" priority="3" type="highway.residential" shape="4919.57,2383.47,82.60 4853.04,2327.92,84.80">
        <lane id="-1448_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="70.41" shape="4912.27,2379.46,82.60 4858.22,2334.33,83.30"/>
    </edge>
    <edge id="-1449" from="15875" to="15780" priority="3" type="highway.residential" shape="4902.35,2290.44,75.40 4919.87,2312.87,75.90 4937.76,2336.08,77.50 4946.00,2349.60,78.60 4947.36,2357.22,80.00 4944.99,2361.61,80.00 4937.68,2367.07,80.40 4933.43,2370.49,80.77 4926.15,2376.36,82.20 4919.57,2383.47,82.60">
        <lane id="-1449_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.48" shape="4907.98,2295.05,75.52 4921.13,2311.89,75.90 4939.08,2335.17,77.50 4947.52,2349.02,78.60 4949.03,2357.49,80.00 4946.23,2362.68,80.00 4938.66,2368.33,80.40 4934.43,2371.74,80.77 4927.25,2377.53,82.20 4925.53,2379.39,82.60"/>
    </edge>
    <edge id="-1450" from="22465" to="24688" priority="3" type="highway.residential">
        <lane id="-1450_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.68" shape="5079.31,2637.37,90.25 5059.27,2618.36,88.40"/>
    </edge>
    <edge id="-1451" from="10562" to="5963" priority="3" type="highway.residential">
        <lane id="-1451_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="84.42" shape="4976.24,2340.77,71.50 4926.16,2272.82,72.59"/>
    </edge>
    <edge id="-1453#0" from="7562" to="17518" priority="11" type="highway.secondary" shape="4626.32,2101.59,75.30 4616.11,2105.76,74.90 4611.40,2107.21,74.70 4604.64,2107.92,74.40 4599.30,2107.62,74.10 4592.29,2106.25,73.50 4585.30,2103.97,73.00">
        <lane id="-1453#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.88" shape="4621.70,2105.21,75.30 4616.65,2107.27,74.90 4611.72,2108.78,74.70 4604.68,2109.52,74.40 4599.10,2109.21,74.10 4591.89,2107.80,73.50 4586.96,2106.19,73.15"/>
    </edge>
    <edge id="-1453#2" from="19418" to="7562" priority="11" type="highway.secondary" shape="4822.02,2171.27,77.30 4793.26,2160.80,77.40 4673.30,2109.18,76.60 4663.05,2104.84,76.60 4657.28,2102.76,76.40 4651.59,2101.79,76.40 4639.17,2100.62,75.70 4626.32,2101.59,75.30">
        <lane id="-1453#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="191.74" shape="4813.16,2169.75,77.33 4792.67,2162.29,77.40 4672.67,2110.65,76.60 4662.47,2106.33,76.60 4656.87,2104.31,76.40 4651.38,2103.38,76.40 4639.16,2102.23,75.70 4634.79,2102.56,75.30"/>
    </edge>
    <edge id="-1453#3" from="13441" to="19418" priority="11" type="highway.secondary" shape="4858.42,2187.48,75.40 4842.58,2180.18,75.40 4833.84,2176.15,76.74 4822.02,2171.27,77.30">
        <lane id="-1453#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.30" shape="4854.28,2187.33,75.40 4841.91,2181.63,75.40 4833.20,2177.62,76.74 4829.54,2176.11,77.30"/>
    </edge>
    <edge id="-1453#4" from="26241" to="13441" priority="11" type="highway.secondary" shape="4941.33,2223.55,70.80 4931.21,2218.39,70.90 4891.67,2200.81,73.90 4880.56,2196.84,73.90 4858.42,2187.48,75.40">
        <lane id="-1453#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="76.24" shape="4932.76,2220.98,70.88 4930.52,2219.83,70.90 4891.07,2202.30,73.90 4879.98,2198.33,73.90 4862.83,2191.08,75.40"/>
    </edge>
    <edge id="-1453#5" from="1046" to="26241" priority="11" type="highway.secondary" shape="4967.19,2239.19,67.60 4961.61,2235.98,69.20 4954.22,2230.58,70.00 4941.33,2223.55,70.80">
        <lane id="-1453#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.75" shape="4965.93,2240.31,67.73 4960.74,2237.32,69.20 4953.36,2231.93,70.00 4946.00,2227.92,70.80"/>
    </edge>
    <edge id="-1456#0" from="11281" to="cluster_5604_5747" priority="11" type="highway.secondary" shape="5071.34,2262.29,54.00 5080.21,2281.47,55.80">
        <lane id="-1456#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.56" shape="5075.54,2267.57,54.00 5079.53,2276.19,55.15"/>
    </edge>
    <edge id="-1456#1" from="cluster_15970_16747" to="11281" priority="11" type="highway.secondary" shape="5043.78,2203.72,54.60 5057.14,2229.38,53.40 5059.21,2234.24,54.50 5071.34,2262.29,54.00">
        <lane id="-1456#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.20" shape="5048.31,2208.95,54.70 5058.59,2228.70,53.40 5060.68,2233.61,54.50 5069.59,2254.21,54.13"/>
    </edge>
    <edge id="-1463#0" from="11178" to="23923" priority="10" type="highway.tertiary">
        <lane id="-1463#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.31" shape="4750.27,2244.96,88.80 4740.14,2254.07,93.20"/>
    </edge>
    <edge id="-1463#1" from="19265" to="11178" priority="10" type="highway.tertiary" shape="4776.95,2219.77,85.20 4763.59,2231.31,86.20 4753.41,2239.99,88.80">
        <lane id="-1463#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.02" shape="4771.28,2226.78,85.20 4764.63,2232.52,86.20 4758.73,2237.56,88.80"/>
    </edge>
    <edge id="-1463#2" from="9441" to="19265" priority="10" type="highway.tertiary">
        <lane id="-1463#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.75" shape="4794.49,2202.06,81.80 4782.39,2215.96,85.20"/>
    </edge>
    <edge id="-1463#3" from="19418" to="9441" priority="10" type="highway.tertiary" shape="4822.02,2171.27,77.30 4809.77,2184.32,78.87 4806.52,2187.78,80.41 4798.81,2194.67,81.80">
        <lane id="-1463#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.83" shape="4817.13,2178.82,77.30 4810.94,2185.42,78.87 4807.64,2188.93,80.41 4804.37,2191.84,81.80"/>
    </edge>
    <edge id="-1468#1" from="9441" to="22601" priority="3" type="highway.residential" shape="4798.81,2194.67,81.80 4681.71,2144.94,83.60 4644.32,2129.00,84.30 4634.81,2126.61,84.40 4613.33,2131.53,85.10 4597.77,2137.82,85.20 4583.28,2146.42,86.20 4562.37,2158.91,86.10 4554.21,2163.85,86.10 4538.35,2167.44,86.10 4491.15,2174.39,86.90 4474.13,2178.69,86.80 4462.30,2179.98,87.30 4447.60,2177.77,88.00 4426.51,2173.14,88.70 4404.89,2168.25,89.50 4397.33,2165.11,89.50 4395.44,2159.95,89.70 4392.14,2150.76,90.20 4390.89,2147.45,90.50 4390.65,2140.25,90.50 4393.09,2133.96,91.30 4421.85,2115.25,93.20 4423.76,2110.00,93.60 4419.10,2093.31,94.80 4423.08,2069.04,95.60 4426.91,2053.13,96.10">
        <lane id="-1468#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="549.37" shape="4790.45,2192.86,81.92 4681.08,2146.41,83.60 4643.81,2130.52,84.30 4634.79,2128.26,84.40 4613.81,2133.06,85.10 4598.48,2139.26,85.20 4584.10,2147.79,86.20 4563.19,2160.28,86.10 4554.82,2165.35,86.10 4538.64,2169.01,86.10 4491.46,2175.96,86.90 4474.41,2180.27,86.80 4462.27,2181.59,87.30 4447.31,2179.34,88.00 4426.16,2174.70,88.70 4404.40,2169.78,89.50 4396.07,2166.32,89.50 4393.94,2160.49,89.70 4390.64,2151.31,90.20 4389.30,2147.77,90.50 4389.04,2139.98,90.50 4391.78,2132.90,91.30 4420.53,2114.20,93.20 4422.08,2109.94,93.60 4417.46,2093.40,94.80 4421.51,2068.72,95.60 4424.59,2055.93,96.00"/>
    </edge>
    <edge id="-1473" from="21911" to="20957" priority="3" type="highway.residential" shape="4852.31,2224.83,77.80 4858.24,2227.79,77.80 4861.62,2232.75,76.20 4865.12,2237.91,76.30 4875.60,2253.35,73.10 4890.45,2273.39,74.20 4896.93,2283.72,74.80">
        <lane id="-1473_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.90" shape="4856.75,2225.26,77.80 4859.33,2226.54,77.80 4862.94,2231.85,76.20 4866.44,2237.01,76.30 4876.91,2252.42,73.10 4891.77,2272.49,74.20 4898.29,2282.87,74.80"/>
    </edge>
    <edge id="-1476" from="cluster_12458_18735" to="22734" priority="3" type="highway.residential" shape="4860.45,2322.36,81.80 4833.62,2282.87,82.50 4831.87,2279.33,82.20 4833.10,2273.42,81.80 4836.74,2270.20,81.08 4841.77,2263.32,80.80">
        <lane id="-1476_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="59.93" shape="4854.98,2317.15,81.91 4832.23,2283.68,82.50 4830.19,2279.54,82.20 4831.64,2272.57,81.80 4835.55,2269.12,81.08 4836.99,2267.15,81.00"/>
    </edge>
    <edge id="-1478" from="16315" to="cluster_15970_16747" priority="3" type="highway.residential" shape="4944.32,2206.08,66.40 4960.66,2198.03,62.70 4975.61,2192.91,61.00 4988.40,2188.43,59.50 5002.58,2187.67,58.20 5023.24,2190.42,55.40 5038.29,2192.00,54.80">
        <lane id="-1478_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.79" shape="4943.61,2204.64,66.40 4960.04,2196.55,62.70 4975.09,2191.40,61.00 4988.09,2186.84,59.50 5002.64,2186.06,58.20 5023.43,2188.83,55.40 5028.82,2189.40,54.70"/>
    </edge>
    <edge id="-1484" from="5800" to="932" priority="3" type="highway.residential" shape="5081.50,2076.08,50.50 5058.73,2082.51,51.90 5012.62,2101.21,55.10 4998.48,2105.08,55.30">
        <lane id="-1484_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.26" shape="5074.76,2079.65,50.50 5059.25,2084.03,51.90 5013.13,2102.73,55.10 5006.17,2104.63,55.20"/>
    </edge>
    <edge id="-1593" from="13180" to="5975" priority="3" type="highway.residential" shape="5261.17,1975.68,6.90 5251.95,1970.75,8.90 5171.59,1941.10,7.20 5141.05,1933.48,6.90 5103.63,1927.67,4.20 5066.04,1923.67,2.90">
        <lane id="-1593_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="195.75" shape="5260.42,1977.09,6.90 5251.29,1972.21,8.90 5171.12,1942.63,7.20 5140.73,1935.05,6.90 5103.42,1929.26,4.20 5073.06,1926.03,2.90"/>
    </edge>
    <edge id="-1599#1" from="16925" to="23636" priority="3" type="highway.residential" shape="4594.51,1546.53,8.50 4555.46,1537.85,11.80 4550.59,1536.91,12.60 4506.70,1527.88,15.60">
        <lane id="-1599#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="79.23" shape="4586.72,1546.44,8.50 4555.13,1539.42,11.80 4550.28,1538.48,12.60 4509.54,1530.10,15.60"/>
    </edge>
    <edge id="-1600#1" from="13054" to="7562" priority="3" type="highway.residential" shape="4873.54,2069.87,62.20 4863.76,2065.09,62.10 4851.07,2061.63,60.40 4825.88,2060.02,62.20 4760.97,2055.28,62.80 4744.87,2054.47,63.60 4688.14,2050.62,67.80 4676.36,2051.21,68.80 4668.77,2052.88,69.10 4662.35,2055.57,69.60 4652.79,2060.29,70.50 4644.12,2067.67,71.70 4636.97,2075.22,72.90 4632.31,2082.58,73.20 4630.94,2085.93,73.70 4628.75,2091.27,74.85 4626.32,2101.59,75.30">
        <lane id="-1600#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="257.96" shape="4866.90,2068.40,62.14 4863.19,2066.59,62.10 4850.81,2063.22,60.40 4825.77,2061.62,62.20 4760.87,2056.88,62.80 4744.78,2056.07,63.60 4688.13,2052.22,67.80 4676.57,2052.80,68.80 4669.25,2054.41,69.10 4663.01,2057.03,69.60 4653.68,2061.64,70.50 4645.22,2068.83,71.70 4638.24,2076.21,72.90 4633.74,2083.32,73.20 4632.42,2086.54,73.70 4630.28,2091.76,74.85 4629.80,2093.81,75.30"/>
    </edge>
    <edge id="-1600#2" from="21592" to="13054" priority="3" type="highway.residential" shape="4916.38,2079.77,61.00 4899.40,2069.83,61.50 4882.25,2067.10,62.00 4873.54,2069.87,62.20">
        <lane id="-1600#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.05" shape="4909.89,2077.83,61.17 4898.85,2071.36,61.50 4882.37,2068.74,62.00 4878.99,2069.82,62.08"/>
    </edge>
    <edge id="-1600#3" from="932" to="21592" priority="3" type="highway.residential" shape="4998.48,2105.08,55.30 4972.78,2108.51,57.24 4969.47,2108.03,57.61 4955.44,2106.01,58.50 4938.43,2098.36,59.10 4916.38,2079.77,61.00">
        <lane id="-1600#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="76.92" shape="4990.49,2107.76,55.30 4972.77,2110.13,57.24 4969.24,2109.61,57.61 4954.99,2107.56,58.50 4937.57,2099.73,59.10 4920.96,2085.72,61.00"/>
    </edge>
    <edge id="-1601" from="13018" to="11131" priority="3" type="highway.residential" shape="4630.51,1424.04,16.90 4673.98,1423.58,12.30 4716.04,1420.31,11.90">
        <lane id="-1601_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.74" shape="4636.07,1422.38,16.90 4673.91,1421.98,12.30 4708.43,1419.30,11.97"/>
    </edge>
    <edge id="-1609#0" from="cluster_23464_7796" to="8342" priority="11" type="highway.secondary" shape="5148.97,2077.43,46.40 5172.77,2059.40,45.10 5182.33,2042.54,43.00 5183.96,2034.90,42.10 5183.50,2026.11,41.10 5181.92,2019.82,40.30 5179.10,2014.32,40.20 5168.34,2004.50,39.60 5145.58,1993.68,39.10">
        <lane id="-1609#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.21" shape="5153.18,2072.23,46.90 5171.54,2058.32,45.10 5180.82,2041.97,43.00 5182.35,2034.77,42.10 5181.91,2026.35,41.10 5180.41,2020.39,40.30 5177.81,2015.31,40.20 5167.44,2005.84,39.60 5157.23,2000.99,39.10"/>
    </edge>
    <edge id="-1609#2" from="24825" to="cluster_23464_7796" priority="11" type="highway.secondary" shape="5104.78,2109.71,49.70 5117.02,2099.47,47.40 5130.68,2091.53,47.40">
        <lane id="-1609#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.13" shape="5109.39,2103.77,49.70 5116.10,2098.16,47.40 5123.95,2093.59,47.40"/>
    </edge>
    <edge id="-1609#5" from="cluster_15970_16747" to="24825" priority="11" type="highway.secondary" shape="5043.78,2203.72,54.60 5059.54,2192.01,53.48 5061.59,2190.94,53.24 5075.65,2183.58,52.80 5083.02,2178.82,51.00 5087.97,2174.13,50.50 5090.41,2170.54,50.60 5093.01,2166.53,50.30 5092.85,2149.70,50.00 5090.18,2131.46,50.10 5090.57,2125.92,50.10 5092.85,2120.34,50.00 5104.78,2109.71,49.70">
        <lane id="-1609#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.59" shape="5049.21,2197.69,54.70 5058.69,2190.65,53.48 5060.85,2189.52,53.24 5074.84,2182.20,52.80 5082.03,2177.56,51.00 5086.74,2173.09,50.50 5089.08,2169.65,50.60 5091.41,2166.06,50.30 5091.25,2149.82,50.00 5088.57,2131.52,50.10 5088.99,2125.55,50.10 5091.51,2119.39,50.00 5098.51,2113.15,49.83"/>
    </edge>
    <edge id="-1625" from="13054" to="19418" priority="3" type="highway.residential" shape="4873.54,2069.87,62.20 4871.10,2076.17,62.00 4867.33,2087.27,64.20 4865.60,2096.33,66.10 4863.17,2114.65,67.00 4858.10,2129.87,68.70 4855.35,2135.99,69.20 4841.22,2152.09,73.56 4822.02,2171.27,77.30">
        <lane id="-1625_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="104.10" shape="4872.64,2076.61,62.00 4872.60,2076.72,62.00 4868.88,2087.68,64.20 4867.18,2096.59,66.10 4864.74,2115.01,67.00 4859.59,2130.45,68.70 4856.71,2136.86,69.20 4842.39,2153.18,73.56 4829.38,2166.18,77.30"/>
    </edge>
    <edge id="-1626" from="cluster_17017_4504" to="5800" priority="3" type="highway.residential" shape="4969.10,2053.06,54.40 5015.89,2029.99,51.40 5043.91,2017.36,51.60 5049.33,2016.15,51.60 5054.88,2016.63,51.70 5058.27,2020.39,51.80 5072.69,2052.18,50.60 5081.50,2076.08,50.50">
        <lane id="-1626_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="146.93" shape="4975.52,2048.11,54.30 5015.21,2028.54,51.40 5043.40,2015.83,51.60 5049.22,2014.53,51.60 5055.65,2015.09,51.70 5059.62,2019.50,51.80 5074.17,2051.57,50.60 5080.42,2068.53,50.53"/>
    </edge>
    <edge id="-1632#0" from="1917" to="2934" priority="3" type="highway.residential">
        <lane id="-1632#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.51" shape="4624.14,1577.92,6.50 4598.83,1575.48,8.60"/>
    </edge>
    <edge id="-1632#1" from="5837" to="1917" priority="3" type="highway.residential">
        <lane id="-1632#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.19" shape="4665.59,1581.68,5.84 4638.51,1579.26,6.36"/>
    </edge>
    <edge id="-1634#0" from="14330" to="16925" priority="3" type="highway.residential" shape="4633.41,1545.31,6.30 4595.46,1536.54,8.00 4594.51,1546.53,8.50">
        <lane id="-1634#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.02" shape="4626.52,1545.36,6.30 4596.88,1538.51,8.00 4596.74,1539.97,8.50"/>
    </edge>
    <edge id="-1634#1" from="20341" to="14330" priority="3" type="highway.residential" shape="4677.46,1556.54,5.20 4649.13,1548.95,6.80 4633.41,1545.31,6.30">
        <lane id="-1634#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.18" shape="4669.79,1556.14,5.20 4648.74,1550.50,6.80 4640.64,1548.63,6.30"/>
    </edge>
    <edge id="-1643" from="21723" to="6746" priority="3" type="highway.residential" shape="4456.89,1469.36,28.60 4454.98,1464.00,27.30 4452.41,1457.67,27.00 4449.95,1450.34,26.90 4448.76,1446.62,26.58 4446.26,1437.19,26.40">
        <lane id="-1643_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.29" shape="4455.38,1469.90,28.60 4453.48,1464.57,27.30 4450.91,1458.23,27.00 4448.43,1450.84,26.90 4447.22,1447.07,26.58 4445.46,1440.43,26.45"/>
    </edge>
    <edge id="-1645#0" from="275" to="9424" priority="3" type="highway.residential" shape="4871.75,1899.90,2.80 4790.02,1886.12,6.60 4771.44,1885.89,6.80 4762.31,1889.21,7.30 4757.67,1892.52,6.70 4748.19,1900.96,6.80">
        <lane id="-1645#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.18" shape="4864.17,1900.24,2.80 4789.88,1887.72,6.60 4771.71,1887.49,6.80 4763.06,1890.64,7.30 4758.67,1893.77,6.70 4757.23,1895.06,6.72"/>
    </edge>
    <edge id="-1645#1" from="25062" to="275" priority="3" type="highway.residential" shape="5043.42,1921.31,2.40 4947.92,1909.79,2.90 4886.07,1901.91,2.70 4871.75,1899.90,2.80">
        <lane id="-1645#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="158.84" shape="5036.16,1922.05,2.44 4947.72,1911.38,2.90 4885.86,1903.50,2.70 4878.54,1902.47,2.75"/>
    </edge>
    <edge id="-1645#2" from="5975" to="25062" priority="3" type="highway.residential" shape="5066.04,1923.67,2.90 5050.97,1922.00,2.40 5043.42,1921.31,2.40">
        <lane id="-1645#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.17" shape="5058.72,1924.47,2.90 5050.81,1923.59,2.40 5050.62,1923.57,2.40"/>
    </edge>
    <edge id="-1648#0" from="15148" to="9401" priority="3" type="highway.residential" shape="4889.74,1420.08,2.30 4891.61,1406.42,3.20 4891.31,1402.32,3.20 4887.90,1398.28,3.30 4883.44,1396.30,3.60 4869.96,1393.11,4.20 4860.58,1390.91,4.60 4850.32,1389.07,4.30">
        <lane id="-1648#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.87" shape="4889.01,1413.59,2.30 4890.00,1406.37,3.20 4889.75,1402.95,3.20 4886.91,1399.59,3.30 4882.93,1397.82,3.60 4869.59,1394.67,4.20 4860.26,1392.48,4.60 4852.37,1391.06,4.37"/>
    </edge>
    <edge id="-1648#1" from="1353" to="15148" priority="3" type="highway.residential" shape="4804.49,1639.50,2.00 4810.52,1603.67,1.60 4808.87,1591.06,1.20 4806.07,1584.56,0.80 4804.31,1575.77,0.60 4805.54,1561.54,0.60 4807.68,1552.56,0.80 4810.34,1544.04,0.80 4812.74,1535.94,0.80 4817.58,1521.54,0.80 4824.42,1497.97,0.80 4833.16,1479.57 4841.17,1468.75,0.30 4851.68,1456.53,0.60 4863.43,1447.53,0.90 4874.06,1439.61,1.30 4881.16,1432.56,1.40 4883.05,1430.83,1.49 4885.56,1428.52,1.88 4889.74,1420.08,2.30">
        <lane id="-1648#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="236.35" shape="4804.11,1632.13,1.92 4808.90,1603.64,1.60 4807.31,1591.49,1.20 4804.53,1585.04,0.80 4802.70,1575.86,0.60 4803.96,1561.28,0.60 4806.14,1552.14,0.80 4808.81,1543.57,0.80 4811.21,1535.46,0.80 4816.05,1521.06,0.80 4822.92,1497.40,0.80 4831.78,1478.74 4839.92,1467.75,0.30 4850.58,1455.36,0.60 4862.47,1446.25,0.90 4873.01,1438.39,1.30 4880.06,1431.40,1.40 4881.97,1429.65,1.49 4884.26,1427.54,1.88 4885.58,1424.88,2.30"/>
    </edge>
    <edge id="-1648#2" from="6359" to="1353" priority="3" type="highway.residential" shape="4794.02,1688.31,1.85 4797.36,1681.95,2.10 4804.49,1639.50,2.00">
        <lane id="-1648#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.38" shape="4795.48,1682.10,1.85 4795.82,1681.43,2.10 4801.72,1646.33,2.02"/>
    </edge>
    <edge id="-1648#3" from="4403" to="6359" priority="3" type="highway.residential" shape="4793.46,1870.09,2.80 4784.62,1855.22,2.70 4773.45,1830.60,1.90 4766.76,1808.25,1.90 4762.34,1785.52,1.90 4761.29,1740.99,2.10 4763.56,1720.37,2.10 4766.81,1711.61,2.10 4777.63,1700.97,2.10 4794.02,1688.31,1.85">
        <lane id="-1648#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="180.77" shape="4786.48,1861.48,2.74 4783.20,1855.96,2.70 4771.95,1831.16,1.90 4765.20,1808.63,1.90 4760.74,1785.69,1.90 4759.69,1740.92,2.10 4761.99,1720.00,2.10 4765.43,1710.72,2.10 4776.58,1699.76,2.10 4783.59,1694.35,1.99"/>
    </edge>
    <edge id="-1648#4" from="24012" to="4403" priority="3" type="highway.residential" shape="4873.79,1879.79,3.30 4822.28,1874.04,2.80 4800.63,1871.23,2.80 4793.46,1870.09,2.80">
        <lane id="-1648#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.33" shape="4866.49,1880.58,3.23 4822.09,1875.63,2.80 4800.40,1872.81,2.80 4798.64,1872.53,2.80"/>
    </edge>
    <edge id="-1663#0" from="6746" to="24848" priority="11" type="highway.secondary">
        <lane id="-1663#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.52" shape="4448.46,1434.69,26.18 4450.75,1433.86,25.50"/>
    </edge>
    <edge id="-1666#1" from="347" to="12943" priority="3" type="highway.residential" shape="4440.93,1623.74,27.00 4450.58,1630.30,26.54 4453.56,1642.25,24.81 4455.87,1655.48,22.93 4456.99,1661.85,22.60 4460.36,1679.26,23.20 4461.86,1696.17,21.60 4463.79,1703.80,20.10 4464.71,1707.09,19.70 4466.25,1711.27,19.70 4468.23,1716.68,19.80">
        <lane id="-1666#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="97.59" shape="4444.21,1624.03,26.89 4451.98,1629.32,26.54 4455.13,1641.92,24.81 4457.45,1655.20,22.93 4458.56,1661.56,22.60 4461.95,1679.04,23.20 4463.44,1695.90,21.60 4465.34,1703.40,20.10 4466.23,1706.60,19.70 4467.75,1710.72,19.70 4469.32,1715.01,19.78"/>
    </edge>
    <edge id="-1670#0" from="20959" to="25252" priority="3" type="highway.residential">
        <lane id="-1670#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="62.19" shape="4882.54,1659.88,1.84 4872.24,1721.20,2.20"/>
    </edge>
    <edge id="-1670#1" from="15020" to="20959" priority="3" type="highway.residential">
        <lane id="-1670#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="61.40" shape="4895.89,1585.32,2.20 4885.00,1645.75,1.84"/>
    </edge>
    <edge id="-1671" from="14330" to="1917" priority="3" type="highway.residential">
        <lane id="-1671_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.65" shape="4634.56,1553.18,6.35 4633.60,1569.81,6.45"/>
    </edge>
    <edge id="-1686" from="3197" to="17787" priority="3" type="highway.residential" shape="4955.14,1940.73,22.90 4949.17,1947.90,23.00 4940.59,1948.34,23.30 4918.26,1946.11,24.60 4906.02,1944.62,26.30 4859.26,1948.04,29.20 4848.92,1949.02,29.30 4838.00,1950.54,29.30 4834.05,1951.34,30.60 4828.72,1955.15,31.70">
        <lane id="-1686_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="123.61" shape="4950.60,1948.68,22.99 4949.95,1949.46,23.00 4940.55,1949.94,23.30 4918.08,1947.70,24.60 4905.98,1946.23,26.30 4859.39,1949.63,29.20 4849.11,1950.61,29.30 4838.27,1952.12,29.30 4834.70,1952.84,30.60 4829.65,1956.45,31.70"/>
    </edge>
    <edge id="-1687#0" from="11226" to="22740" priority="3" type="highway.residential" shape="4588.72,1605.51,7.20 4579.13,1679.31,7.40 4573.61,1716.51,8.40">
        <lane id="-1687#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="97.99" shape="4589.38,1612.87,7.22 4580.71,1679.53,7.40 4576.20,1709.95,8.22"/>
    </edge>
    <edge id="-1687#1" from="2934" to="11226" priority="3" type="highway.residential">
        <lane id="-1687#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.01" shape="4592.71,1580.52,8.60 4591.00,1598.40,7.20"/>
    </edge>
    <edge id="-1687#2" from="16925" to="2934" priority="3" type="highway.residential">
        <lane id="-1687#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.75" shape="4595.41,1553.50,8.53 4594.12,1566.18,8.57"/>
    </edge>
    <edge id="-1692" from="25733" to="23097" priority="3" type="highway.residential" shape="4496.75,1874.06,80.45 4476.07,1900.46,83.45 4470.75,1908.67,84.69 4453.99,1934.51,87.49 4450.92,1939.25,88.37 4444.94,1948.54,88.90">
        <lane id="-1692_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="78.14" shape="4491.78,1883.00,80.45 4477.37,1901.39,83.45 4472.09,1909.54,84.69 4455.33,1935.38,87.49 4452.26,1940.12,88.37 4447.85,1946.97,88.76"/>
    </edge>
    <edge id="-1701#0" from="3197" to="8342" priority="11" type="highway.secondary" shape="4955.14,1940.73,22.90 4987.66,1943.96,26.03 5009.83,1947.16,28.64 5025.94,1951.19,30.56 5029.48,1952.08,30.60 5044.23,1957.69,31.40 5072.75,1971.58,33.80 5100.42,1982.33,36.20 5120.55,1987.54,37.60 5145.58,1993.68,39.10">
        <lane id="-1701#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="192.53" shape="4960.97,1939.70,22.90 4987.85,1942.37,26.03 5010.14,1945.59,28.64 5026.33,1949.64,30.56 5029.96,1950.55,30.60 5044.87,1956.22,31.40 5073.39,1970.11,33.80 5100.91,1980.80,36.20 5120.94,1985.99,37.60 5144.19,1991.69,38.99"/>
    </edge>
    <edge id="-1701#2" from="9424" to="3197" priority="11" type="highway.secondary" shape="4748.19,1900.96,6.80 4764.86,1903.76,7.30 4773.07,1905.01,7.10 4804.41,1910.42,7.60 4835.65,1912.72,8.60 4868.50,1917.57,15.80 4906.21,1927.17,20.20 4923.23,1932.73,22.30 4955.14,1940.73,22.90">
        <lane id="-1701#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="186.50" shape="4765.18,1902.19,6.80 4773.33,1903.43,7.10 4804.61,1908.83,7.60 4835.83,1911.13,8.60 4868.82,1916.00,15.80 4906.66,1925.63,20.20 4923.67,1931.19,22.30 4946.71,1936.97,22.73"/>
    </edge>
    <edge id="-1705" from="3859" to="14056" priority="3" type="highway.residential" shape="4716.59,1730.32,4.20 4709.86,1730.12,4.20 4681.92,1727.81,3.60 4654.34,1724.97,4.10 4651.66,1723.98,4.20 4649.71,1714.09,4.10 4653.10,1701.81,4.10 4663.64,1643.28,3.90 4664.84,1635.28,4.10 4666.83,1626.15,4.41 4667.37,1623.65,4.74 4669.08,1615.71,4.80">
        <lane id="-1705_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="168.27" shape="4713.52,1731.83,4.20 4709.77,1731.72,4.20 4681.77,1729.40,3.60 4653.98,1726.54,4.10 4650.26,1725.17,4.20 4648.07,1714.03,4.10 4651.54,1701.45,4.10 4662.06,1643.02,3.90 4663.27,1634.99,4.10 4665.27,1625.81,4.41 4665.81,1623.31,4.74 4665.94,1622.69,4.74"/>
    </edge>
    <edge id="-1718#10" from="9694" to="23097" priority="11" type="highway.secondary" shape="4545.18,1930.35,80.20 4527.77,1948.21,82.10 4501.10,1971.96,84.90 4496.22,1975.14,85.50 4484.81,1976.59,85.50 4473.77,1972.61,86.20 4465.79,1965.09,87.30 4444.94,1948.54,88.90">
        <lane id="-1718#10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="120.55" shape="4541.73,1936.18,80.20 4528.88,1949.37,82.10 4502.07,1973.23,84.90 4496.79,1976.68,85.50 4484.63,1978.23,85.50 4472.91,1974.00,86.20 4464.74,1966.30,87.30 4446.22,1951.59,88.73"/>
    </edge>
    <edge id="-1718#11" from="1575" to="9694" priority="11" type="highway.secondary" shape="4601.25,1968.36,72.10 4606.39,1964.83,73.20 4610.81,1961.38,73.70 4613.29,1956.65,73.60 4612.91,1951.85,73.50 4610.40,1947.12,73.60 4604.54,1937.12,74.50 4593.71,1925.14,76.00 4583.48,1918.29,77.00 4577.27,1915.74,77.60 4564.82,1915.48,77.70 4553.06,1923.86,79.81 4545.18,1930.35,80.20">
        <lane id="-1718#11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="99.19" shape="4600.11,1967.20,72.05 4605.44,1963.54,73.20 4609.55,1960.33,73.70 4611.66,1956.32,73.60 4611.34,1952.31,73.50 4609.00,1947.90,73.60 4603.24,1938.07,74.50 4592.66,1926.36,76.00 4582.72,1919.71,77.00 4576.94,1917.33,77.60 4565.32,1917.09,77.70 4554.03,1925.13,79.81 4552.02,1926.79,80.20"/>
    </edge>
    <edge id="-1728#3" from="2634" to="16979" priority="3" type="highway.residential" shape="4542.84,1393.94,20.50 4557.35,1385.67,20.70 4572.82,1379.71,20.00 4583.35,1376.31,21.70 4603.29,1371.53,21.70 4636.49,1363.54,22.70 4672.84,1352.40,23.50 4717.29,1341.03,25.00 4724.86,1339.06,25.20 4738.45,1335.74,25.80 4766.66,1332.31,27.50 4802.01,1330.45,28.90 4839.79,1331.72,31.20 4856.68,1333.76,31.80 4871.94,1335.42,31.80 4900.32,1339.50,33.20 4912.27,1341.10,34.60 5060.03,1371.89,41.40 5112.32,1383.40,45.80 5156.22,1392.73,46.60 5179.46,1400.41,47.30 5181.96,1400.32,48.00 5187.34,1399.92,47.30 5195.40,1396.50,47.90 5199.74,1386.25,49.60 5196.78,1374.75,49.50 5186.25,1356.10,49.80 5175.49,1343.67,51.13">
        <lane id="-1728#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="723.65" shape="4546.72,1389.88,20.56 4556.66,1384.22,20.70 4572.29,1378.20,20.00 4582.92,1374.77,21.70 4602.92,1369.97,21.70 4636.07,1362.00,22.70 4672.41,1350.86,23.50 4716.89,1339.48,25.00 4724.47,1337.51,25.20 4738.16,1334.16,25.80 4766.52,1330.72,27.50 4801.99,1328.85,28.90 4839.91,1330.12,31.20 4856.86,1332.17,31.80 4872.14,1333.83,31.80 4900.54,1337.92,33.20 4912.54,1339.52,34.60 5060.37,1370.33,41.40 5112.66,1381.84,45.80 5156.64,1391.18,46.60 5179.69,1398.80,47.30 5181.87,1398.72,48.00 5186.96,1398.34,47.30 5194.18,1395.28,47.90 5198.06,1386.12,49.60 5195.28,1375.35,49.50 5184.94,1357.03,49.80 5174.28,1344.72,51.13"/>
    </edge>
    <edge id="-1760#1" from="cluster_12076_9428" to="347" priority="3" type="highway.residential" shape="4524.59,1431.61,20.40 4510.95,1437.03,20.70 4491.00,1448.05,22.40 4485.29,1453.98,22.20 4480.11,1460.81,22.00 4477.92,1466.29,21.90 4476.04,1486.78,21.40 4466.92,1562.75,22.90 4463.47,1579.54,22.40 4462.02,1586.87,22.30 4456.98,1594.08,23.50 4453.61,1598.91,24.26 4451.26,1603.01,24.87 4449.85,1607.75,25.52 4447.28,1611.87,26.15 4440.93,1623.74,27.00">
        <lane id="-1760#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="213.32" shape="4518.11,1435.91,20.56 4511.63,1438.48,20.70 4491.99,1449.33,22.40 4486.51,1455.02,22.20 4481.52,1461.60,22.00 4479.49,1466.67,21.90 4477.63,1486.95,21.40 4468.50,1563.01,22.90 4465.04,1579.86,22.40 4463.52,1587.51,22.30 4458.29,1595.00,23.50 4454.96,1599.77,24.26 4452.74,1603.64,24.87 4451.32,1608.41,25.52 4448.67,1612.67,26.15 4443.70,1621.96,26.82"/>
    </edge>
    <edge id="-1770" from="20959" to="1353" priority="3" type="highway.residential">
        <lane id="-1770_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.34" shape="4874.78,1652.90,1.82 4811.33,1642.27,1.98"/>
    </edge>
    <edge id="-1778#0" from="14056" to="4132" priority="3" type="highway.residential" shape="4669.08,1615.71,4.80 4696.65,1618.45,3.50 4719.65,1620.42,3.70 4726.29,1622.03,3.80">
        <lane id="-1778#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.57" shape="4676.44,1614.83,4.80 4696.80,1616.86,3.50 4719.91,1618.84,3.70 4723.68,1619.75,3.76"/>
    </edge>
    <edge id="-1778#1" from="11226" to="14056" priority="3" type="highway.residential">
        <lane id="-1778#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.37" shape="4596.05,1604.83,7.20 4661.85,1613.18,4.80"/>
    </edge>
    <edge id="-1778#2" from="17002" to="11226" priority="3" type="highway.residential" shape="4497.42,1600.35,15.00 4512.15,1597.64,14.80 4555.13,1601.32,9.90 4588.72,1605.51,7.20">
        <lane id="-1778#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="81.39" shape="4501.25,1598.02,14.94 4512.07,1596.03,14.80 4555.30,1599.73,9.90 4581.68,1603.02,7.20"/>
    </edge>
    <edge id="-2063" from="24012" to="275" priority="3" type="highway.residential" shape="4873.79,1879.79,3.30 4872.67,1890.81,3.30 4871.75,1899.90,2.80">
        <lane id="-2063_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.58" shape="4874.64,1887.20,3.30 4874.26,1890.97,3.30 4874.09,1892.68,2.80"/>
    </edge>
    <edge id="-2070#2" from="cluster_17017_4504" to="17065" priority="3" type="highway.residential" shape="4958.60,2040.02,54.20 4947.38,2028.13,52.79 4938.04,2019.63,50.51 4932.43,2014.52,49.50 4913.42,2001.81,47.70 4894.93,1993.07,45.70 4877.86,1988.74,44.50 4865.90,1987.04,43.50 4851.68,1987.11,41.60 4800.68,1994.35,37.20 4795.13,1995.06,37.20 4790.34,1993.75,35.80 4788.30,1991.46,35.40 4788.72,1987.76,34.70 4791.65,1985.04,34.70 4803.45,1980.31,33.60 4806.92,1977.14,34.00 4812.28,1972.43,33.30">
        <lane id="-2070#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="217.28" shape="4951.96,2035.32,54.30 4946.26,2029.27,52.79 4936.96,2020.81,50.51 4931.44,2015.78,49.50 4912.63,2003.21,47.70 4894.39,1994.58,45.70 4877.55,1990.31,44.50 4865.79,1988.64,43.50 4851.80,1988.71,41.60 4800.90,1995.93,37.20 4795.02,1996.69,37.20 4789.46,1995.17,35.80 4786.63,1991.99,35.40 4787.20,1986.99,34.70 4790.78,1983.67,34.70 4802.59,1978.93,33.60 4805.85,1975.95,34.00 4811.22,1971.23,33.30"/>
    </edge>
    <edge id="-2070#4" from="932" to="cluster_17017_4504" priority="3" type="highway.residential" shape="4998.48,2105.08,55.30 4989.06,2083.83,54.90 4977.97,2064.31,54.80 4969.10,2053.06,54.40">
        <lane id="-2070#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.42" shape="4993.67,2098.17,55.16 4987.63,2084.55,54.90 4976.64,2065.21,54.80 4972.77,2060.30,54.30"/>
    </edge>
    <edge id="-2070#5" from="cluster_15970_16747" to="932" priority="3" type="highway.residential" shape="5038.29,2192.00,54.80 5030.78,2176.12,55.10 5027.39,2169.67,55.20 5011.82,2139.86,55.40 4998.48,2105.08,55.30">
        <lane id="-2070#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="78.63" shape="5032.70,2183.92,54.97 5029.35,2176.83,55.10 5025.97,2170.41,55.20 5010.36,2140.52,55.40 4999.68,2112.69,55.32"/>
    </edge>
    <edge id="-2081#1" from="25733" to="9294" priority="3" type="highway.residential" shape="4496.75,1874.06,80.45 4431.59,1870.14,80.20 4415.51,1864.22,81.80 4413.25,1863.49,80.30 4391.16,1832.28,80.80 4367.24,1792.97,80.80 4364.45,1785.60,81.20">
        <lane id="-2081#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="169.16" shape="4486.57,1875.05,80.41 4431.26,1871.72,80.20 4414.96,1865.72,81.80 4412.25,1864.85,80.30 4389.82,1833.16,80.80 4365.80,1793.68,80.80 4362.95,1786.17,81.20"/>
    </edge>
    <edge id="-2081#2" from="9694" to="25733" priority="3" type="highway.residential" shape="4545.18,1930.35,80.20 4531.40,1909.64,80.10 4512.71,1883.88,80.00 4505.36,1878.02,80.00 4496.75,1874.06,80.45">
        <lane id="-2081#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="60.65" shape="4539.67,1924.96,80.17 4530.09,1910.55,80.10 4511.54,1885.00,80.00 4504.51,1879.39,80.00 4502.01,1878.24,80.45"/>
    </edge>
    <edge id="-2087#2" from="21620" to="23413" priority="3" type="highway.residential" shape="5125.95,2220.59,48.00 5126.91,2205.28,48.34 5128.19,2201.29,48.67 5129.34,2197.68,48.50 5134.54,2190.87,47.50 5137.54,2188.15,47.00 5155.03,2174.10,45.60 5180.40,2155.55,43.90">
        <lane id="-2087#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.68" shape="5125.04,2209.48,48.00 5125.33,2204.98,48.34 5126.67,2200.80,48.67 5127.90,2196.93,48.50 5133.36,2189.78,47.50 5136.50,2186.93,47.00 5154.06,2172.83,45.60 5173.22,2158.82,43.90"/>
    </edge>
    <edge id="-2184#3" from="24884" to="9768" priority="11" type="highway.secondary" shape="4389.46,1599.52,42.50 4382.83,1618.58,42.60 4381.65,1654.98,42.70 4382.28,1672.86,45.60 4383.37,1683.40,45.90 4390.08,1707.35,46.80 4397.26,1718.85,48.30 4408.32,1736.56,49.20 4434.87,1773.76,51.20 4448.37,1789.38,52.00 4454.51,1793.73,52.20 4495.57,1806.37,54.70 4508.64,1812.41,54.80 4525.48,1825.68,55.60 4559.55,1861.52,58.00 4581.58,1884.37,59.70">
        <lane id="-2184#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="371.64" shape="4390.97,1600.05,42.50 4384.42,1618.88,42.60 4383.25,1654.98,42.70 4383.88,1672.75,45.60 4384.95,1683.10,45.90 4391.56,1706.70,46.80 4398.62,1718.00,48.30 4409.65,1735.67,49.20 4436.13,1772.77,51.20 4449.45,1788.19,52.00 4455.23,1792.28,52.20 4496.14,1804.87,54.70 4509.48,1811.04,54.80 4526.56,1824.49,55.60 4560.71,1860.41,58.00 4578.94,1879.32,59.70"/>
    </edge>
    <edge id="-2192#4" from="22601" to="9441" priority="3" type="highway.residential" shape="4426.91,2053.13,96.10 4423.08,2069.04,95.60 4419.10,2093.31,94.80 4423.76,2110.00,93.60 4421.85,2115.25,93.20 4393.09,2133.96,91.30 4390.65,2140.25,90.50 4390.89,2147.45,90.50 4392.14,2150.76,90.20 4395.44,2159.95,89.70 4397.33,2165.11,89.50 4404.89,2168.25,89.50 4426.51,2173.14,88.70 4447.60,2177.77,88.00 4462.30,2179.98,87.30 4474.13,2178.69,86.80 4491.15,2174.39,86.90 4538.35,2167.44,86.10 4554.21,2163.85,86.10 4562.37,2158.91,86.10 4583.28,2146.42,86.20 4597.77,2137.82,85.20 4613.33,2131.53,85.10 4634.81,2126.61,84.40 4644.32,2129.00,84.30 4681.71,2144.94,83.60 4798.81,2194.67,81.80">
        <lane id="-2192#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="544.76" shape="4427.70,2056.68,96.00 4424.65,2069.36,95.60 4420.74,2093.22,94.80 4425.44,2110.06,93.60 4423.17,2116.30,93.20 4394.40,2135.02,91.30 4392.26,2140.52,90.50 4392.48,2147.13,90.50 4393.64,2150.21,90.20 4396.94,2159.41,89.70 4398.59,2163.90,89.50 4405.38,2166.72,89.50 4426.86,2171.58,88.70 4447.89,2176.20,88.00 4462.33,2178.37,87.30 4473.85,2177.11,86.80 4490.84,2172.82,86.90 4538.06,2165.87,86.10 4553.60,2162.35,86.10 4561.55,2157.54,86.10 4582.46,2145.05,86.20 4597.06,2136.38,85.20 4612.85,2130.00,85.10 4634.83,2124.96,84.40 4644.83,2127.48,84.30 4682.34,2143.47,83.60 4791.70,2189.91,81.92"/>
    </edge>
    <edge id="-2320#8" from="18621" to="11912" priority="3" type="highway.residential" shape="5219.23,2767.92,98.30 5211.07,2772.74,98.50 5197.72,2779.16,100.10 5194.51,2779.20,100.30 5190.01,2776.63,100.70 5168.95,2761.78,104.40 5150.49,2749.53,106.00 5135.65,2741.62,107.30 5107.95,2723.76,109.00 5095.15,2714.89,109.20 5072.94,2699.53,109.80 5070.62,2697.89,109.80 5069.34,2696.88,109.90 5050.62,2682.66,110.40 5043.21,2677.30,110.60 5042.03,2676.39,110.70 5040.33,2675.11,110.90 5025.38,2666.81,111.90 5011.31,2658.35,111.60 5002.93,2652.26,112.00 4998.95,2650.06,112.50 4989.86,2645.12,113.50 4984.41,2641.92,113.60 4968.91,2633.06,114.10 4965.14,2630.95,113.80 4945.62,2624.70,115.00 4941.64,2622.38,114.60 4939.14,2621.08,115.00 4895.23,2587.69,115.10 4867.31,2568.43,115.40 4860.45,2561.03,116.20 4858.38,2558.98,116.40 4853.91,2554.10,116.90 4842.73,2538.70,117.50 4831.85,2524.69,118.50 4824.37,2518.53,119.30 4813.44,2515.75,120.00 4803.06,2516.43,120.70 4795.19,2518.75,121.74 4791.68,2519.79,122.39 4779.77,2523.99,122.80">
        <lane id="-2320#8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="521.37" shape="5220.04,2769.30,98.30 5211.82,2774.15,98.50 5198.09,2780.76,100.10 5194.09,2780.81,100.30 5189.15,2777.98,100.70 5168.05,2763.10,104.40 5149.67,2750.91,106.00 5134.84,2743.00,107.30 5107.06,2725.09,109.00 5094.24,2716.21,109.20 5072.03,2700.85,109.80 5069.67,2699.18,109.80 5068.36,2698.15,109.90 5049.67,2683.95,110.40 5042.27,2678.59,110.60 5041.06,2677.66,110.70 5039.46,2676.45,110.90 5024.58,2668.20,111.90 5010.43,2659.69,111.60 5002.07,2653.61,112.00 4998.18,2651.46,112.50 4989.07,2646.51,113.50 4983.61,2643.30,113.60 4968.12,2634.45,114.10 4964.50,2632.42,113.80 4944.97,2626.17,115.00 4940.87,2623.78,114.60 4938.28,2622.44,115.00 4894.29,2588.99,115.10 4866.26,2569.65,115.40 4859.30,2562.14,116.20 4857.23,2560.09,116.40 4852.67,2555.11,116.90 4841.45,2539.66,117.50 4830.70,2525.81,118.50 4823.63,2519.99,119.30 4813.29,2517.36,120.00 4803.34,2518.01,120.70 4795.64,2520.28,121.74 4792.17,2521.31,122.39 4790.01,2522.08,122.80"/>
    </edge>
    <edge id="-2326" from="24569" to="3328" priority="10" type="highway.tertiary" shape="4699.82,2227.17,97.70 4689.26,2230.06,98.10 4686.22,2245.48,98.20">
        <lane id="-2326_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.91" shape="4691.73,2231.04,97.70 4690.64,2231.34,98.10 4689.73,2235.96,98.13"/>
    </edge>
    <edge id="-2329" from="23923" to="24569" priority="10" type="highway.tertiary" shape="4733.69,2257.71,93.20 4718.68,2240.69,93.30 4708.91,2229.49,96.71 4699.82,2227.17,97.70">
        <lane id="-2329_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.16" shape="4727.71,2253.35,93.23 4717.48,2241.75,93.30 4708.03,2230.92,96.71 4704.35,2229.98,97.70"/>
    </edge>
    <edge id="-2816#0" from="9592" to="11131" priority="3" type="highway.residential" shape="4619.41,1469.79,12.70 4715.13,1480.23,8.10 4715.37,1465.81,8.10 4715.63,1450.76,9.61 4716.04,1420.31,11.90">
        <lane id="-2816#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="137.88" shape="4627.16,1469.03,12.70 4713.56,1478.45,8.10 4713.77,1465.78,8.10 4714.03,1450.74,9.61 4714.34,1427.79,11.90"/>
    </edge>
    <edge id="-2816#2" from="cluster_12076_9428" to="9592" priority="3" type="highway.residential" shape="4522.43,1442.39,19.20 4570.17,1455.57,15.38 4587.22,1460.28,13.60 4604.03,1465.12,12.30 4619.41,1469.79,12.70">
        <lane id="-2816#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="88.11" shape="4528.32,1442.36,19.80 4570.60,1454.03,15.38 4587.65,1458.74,13.60 4604.48,1463.59,12.30 4612.79,1466.11,12.52"/>
    </edge>
    <edge id="-284" from="5975" to="5138" priority="3" type="highway.residential">
        <lane id="-284_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.48" shape="5065.28,1916.31,2.90 5065.78,1911.96,1.90"/>
    </edge>
    <edge id="-2961#1" from="13692" to="25766" priority="3" type="highway.residential" shape="4879.16,2668.68,137.90 4873.21,2673.45,137.99 4868.82,2673.65,138.65 4864.61,2673.84,138.90 4841.84,2663.07,140.40 4830.29,2653.36,142.40 4820.43,2641.82,143.40 4809.36,2632.69,143.80 4798.31,2624.38,146.80 4788.28,2618.04,148.70 4779.81,2611.20,148.80 4764.55,2600.12,149.00 4742.02,2580.56,150.40 4716.92,2559.89,149.50 4702.69,2552.04,149.30 4697.50,2548.33,150.20">
        <lane id="-2961#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="225.38" shape="4877.00,2672.46,137.94 4873.80,2675.02,137.99 4868.89,2675.25,138.65 4864.29,2675.46,138.90 4840.97,2664.43,140.40 4829.16,2654.50,142.40 4819.30,2642.97,143.40 4808.37,2633.95,143.80 4797.40,2625.70,146.80 4787.35,2619.34,148.70 4778.84,2612.47,148.80 4763.55,2601.37,149.00 4740.99,2581.78,150.40 4716.02,2561.22,149.50 4701.84,2553.40,149.30 4696.57,2549.63,150.20"/>
    </edge>
    <edge id="-2968#2" from="cluster_1364_5551" to="16117" priority="10" type="highway.tertiary" shape="4759.79,2492.82,123.80 4751.76,2484.80,123.95 4747.50,2481.41,124.00 4741.42,2469.94,122.70 4715.22,2410.66,120.60 4695.85,2371.82,118.60 4695.70,2364.51,118.30 4708.85,2346.09,115.90 4708.05,2340.90,115.50 4704.41,2335.04,114.00 4691.69,2326.95,114.00 4680.36,2317.48,114.30 4676.12,2314.58,114.20 4673.97,2312.72,114.50 4671.47,2311.50,114.80 4669.51,2309.44,114.80 4669.16,2307.47,114.90 4671.27,2300.80,114.70">
        <lane id="-2968#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="218.49" shape="4752.53,2487.83,123.92 4750.69,2486.00,123.95 4746.24,2482.45,124.00 4739.98,2470.64,122.70 4713.77,2411.34,120.60 4694.26,2372.21,118.60 4694.09,2364.01,118.30 4707.17,2345.69,115.90 4706.52,2341.47,115.50 4703.24,2336.19,114.00 4690.74,2328.24,114.00 4679.39,2318.76,114.30 4675.14,2315.85,114.20 4673.08,2314.07,114.50 4670.51,2312.81,114.80 4668.02,2310.19,114.80 4667.56,2307.62,114.89"/>
    </edge>
    <edge id="-2968#4" from="11912" to="cluster_1364_5551" priority="10" type="highway.tertiary" shape="4779.77,2523.99,122.80 4766.53,2503.94,123.60">
        <lane id="-2968#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.91" shape="4774.85,2519.45,122.80 4769.42,2511.21,123.70"/>
    </edge>
    <edge id="-2968#8" from="13692" to="11912" priority="10" type="highway.tertiary" shape="4879.16,2668.68,137.90 4866.47,2658.80,135.87 4861.66,2652.54,134.15 4862.31,2649.67,133.51 4864.86,2646.41,132.61 4868.75,2644.91,131.70 4873.07,2640.98,130.42 4874.79,2638.54,129.77 4879.20,2632.19,128.08 4884.11,2625.11,127.40 4884.34,2621.49,127.00 4880.81,2616.26,126.00 4843.02,2577.17,123.10 4816.93,2548.86,122.50 4807.36,2540.37,122.50 4798.12,2536.04,122.60 4795.95,2535.11,122.60 4779.77,2523.99,122.80">
        <lane id="-2968#8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="194.95" shape="4874.98,2667.45,137.40 4865.33,2659.94,135.87 4859.93,2652.92,134.15 4860.83,2648.97,133.51 4863.87,2645.08,132.61 4867.89,2643.52,131.70 4871.86,2639.91,130.42 4873.48,2637.62,129.77 4877.89,2631.28,128.08 4882.54,2624.56,127.40 4882.71,2621.93,127.00 4879.56,2617.27,126.00 4841.86,2578.27,123.10 4815.81,2550.00,122.50 4806.47,2541.72,122.50 4797.45,2537.49,122.60 4795.17,2536.52,122.60 4787.34,2531.14,122.70"/>
    </edge>
    <edge id="-3542" from="14809" to="17615" priority="3" type="highway.residential" shape="5099.43,2507.88,69.50 5110.57,2520.07,69.20 5132.19,2540.90,68.70 5164.91,2573.42,68.10 5172.63,2577.55,67.50 5181.27,2575.00,67.50 5187.56,2569.41,67.40">
        <lane id="-3542_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="102.52" shape="5104.42,2510.97,69.40 5111.72,2518.95,69.20 5133.31,2539.76,68.70 5165.87,2572.12,68.10 5172.81,2575.83,67.50 5180.40,2573.59,67.50"/>
    </edge>
    <edge id="-3552#0" from="13499" to="19265" priority="3" type="highway.residential" shape="4536.60,2186.81,95.30 4573.53,2178.12,95.10 4583.17,2172.89,94.80 4600.70,2163.46,94.30 4620.92,2152.41,93.80 4629.72,2154.76,93.80 4691.14,2181.01,90.60 4731.60,2197.92,88.50 4776.95,2219.77,85.20">
        <lane id="-3552#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="246.63" shape="4543.89,2183.45,95.26 4572.96,2176.61,95.10 4582.41,2171.48,94.80 4599.94,2162.05,94.30 4620.71,2150.70,93.80 4630.24,2153.24,93.80 4691.76,2179.54,90.60 4732.26,2196.46,88.50 4769.65,2214.48,85.20"/>
    </edge>
    <edge id="-3552#3" from="2803" to="13499" priority="3" type="highway.residential" shape="4323.33,2184.81,99.60 4348.27,2180.42,99.00 4375.33,2180.49,96.70 4396.32,2182.33,96.20 4415.38,2187.81,95.60 4419.65,2188.69,95.50 4421.22,2189.47,95.50 4428.24,2200.28,94.80 4436.18,2205.80,94.20 4447.26,2206.56,94.10 4475.12,2201.07,93.90 4520.35,2190.75,95.50 4536.60,2186.81,95.30">
        <lane id="-3552#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="217.98" shape="4323.05,2183.23,99.60 4348.13,2178.82,99.00 4375.40,2178.89,96.70 4396.61,2180.75,96.20 4415.76,2186.26,95.60 4420.18,2187.16,95.50 4422.32,2188.23,95.50 4429.41,2199.15,94.80 4436.73,2204.23,94.20 4447.16,2204.95,94.10 4474.79,2199.50,93.90 4519.98,2189.19,95.50 4529.74,2186.83,95.38"/>
    </edge>
    <edge id="-3598" from="16376" to="24760" priority="3" type="highway.residential" shape="4483.68,2225.68,106.60 4509.13,2216.15,103.00 4545.22,2214.84,103.70">
        <lane id="-3598_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.26" shape="4483.12,2224.18,106.60 4508.81,2214.56,103.00 4537.38,2213.52,103.55"/>
    </edge>
    <edge id="-3600" from="21434" to="2308" priority="3" type="highway.residential" shape="4629.94,2360.92,139.40 4625.22,2368.30,139.67 4626.12,2371.51,140.21 4627.83,2377.56,140.80 4635.02,2393.37,141.20 4641.19,2401.07,141.90 4642.10,2408.50,142.10 4639.51,2412.95,142.20 4630.65,2415.22,142.80 4627.58,2412.94,143.00 4619.87,2398.38,145.00 4617.57,2395.46,145.70 4614.52,2392.57,145.80 4607.81,2387.36,146.80 4606.03,2386.39,147.10 4600.06,2382.93,148.80 4567.41,2360.63,150.30 4549.44,2352.25,151.50 4548.40,2351.74,151.50 4522.75,2345.34,152.10 4513.76,2343.11,152.20 4493.96,2341.09,152.50 4469.72,2341.94,152.42 4463.77,2342.15,153.00 4454.66,2340.94,153.10">
        <lane id="-3600_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="254.38" shape="4627.07,2368.97,139.40 4627.66,2371.08,140.21 4629.34,2377.01,140.80 4636.39,2392.53,141.20 4642.72,2400.42,141.90 4643.75,2408.84,142.10 4640.56,2414.33,142.20 4630.31,2416.96,142.80 4626.34,2414.01,143.00 4618.52,2399.26,145.00 4616.39,2396.54,145.70 4613.48,2393.79,145.80 4606.93,2388.70,146.80 4605.25,2387.78,147.10 4599.21,2384.28,148.80 4566.62,2362.02,150.30 4548.76,2353.70,151.50 4547.85,2353.25,151.50 4522.36,2346.89,152.10 4513.48,2344.69,152.20 4493.91,2342.69,152.50 4469.78,2343.54,152.42 4463.69,2343.75,153.00 4462.86,2343.64,153.01"/>
    </edge>
    <edge id="-3605#4" from="2308" to="18700" priority="10" type="highway.tertiary" shape="4454.66,2340.94,153.10 4446.26,2361.22,154.40 4443.71,2372.63,155.30 4443.94,2377.78,155.87 4444.32,2386.12,157.19 4443.72,2402.20,158.40">
        <lane id="-3605#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.82" shape="4453.67,2347.52,153.10 4447.79,2361.70,154.40 4445.32,2372.77,155.30 4445.54,2377.71,155.87 4445.92,2386.11,157.19 4445.46,2398.61,158.13"/>
    </edge>
    <edge id="-3605#6" from="21434" to="2308" priority="10" type="highway.tertiary" shape="4629.94,2360.92,139.40 4620.59,2352.95,139.60 4616.72,2349.80,140.10 4607.86,2343.96,140.50 4599.54,2338.76,141.30 4585.87,2332.88,142.90 4564.40,2329.88,144.40 4559.04,2329.38,144.80 4480.67,2320.23,149.60 4472.08,2321.98,150.60 4467.16,2324.92,151.12 4460.76,2328.74,152.26 4454.66,2340.94,153.10">
        <lane id="-3605#6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="175.28" shape="4622.78,2356.92,139.53 4619.57,2354.18,139.60 4615.77,2351.09,140.10 4607.00,2345.31,140.50 4598.80,2340.18,141.30 4585.44,2334.43,142.90 4564.21,2331.47,144.40 4558.87,2330.97,144.80 4480.74,2321.85,149.60 4472.67,2323.49,150.60 4467.98,2326.29,151.12 4461.98,2329.87,152.26 4459.89,2334.07,153.10"/>
    </edge>
    <edge id="-3605#8" from="11683" to="21434" priority="10" type="highway.tertiary" shape="4679.52,2453.37,133.00 4672.76,2443.33,133.50 4664.97,2427.06,134.70 4642.13,2377.26,138.80 4629.94,2360.92,139.40">
        <lane id="-3605#8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.16" shape="4675.02,2449.56,133.00 4671.37,2444.13,133.50 4663.52,2427.74,134.70 4640.75,2378.08,138.80 4633.82,2368.79,139.40"/>
    </edge>
    <edge id="-3605#9" from="cluster_1364_5551" to="11683" priority="10" type="highway.tertiary" shape="4759.79,2492.82,123.80 4749.51,2497.39,124.20 4746.97,2497.09,124.63 4739.98,2496.01,125.80 4726.19,2488.63,127.30 4716.73,2482.82,128.60 4704.75,2474.20,130.00 4693.65,2464.96,131.32 4688.72,2460.86,132.30 4679.52,2453.37,133.00">
        <lane id="-3605#9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.41" shape="4752.52,2497.80,123.70 4749.76,2499.03,124.20 4746.75,2498.68,124.63 4739.47,2497.55,125.80 4725.39,2490.02,127.30 4715.84,2484.15,128.60 4703.77,2475.47,130.00 4692.63,2466.19,131.32 4687.70,2462.10,132.30 4685.02,2459.91,133.00"/>
    </edge>
    <edge id="-3616#13" from="14222" to="14435" priority="10" type="highway.tertiary" shape="4728.91,2298.16,101.30 4739.70,2306.98,101.20 4746.29,2313.40,102.40 4751.57,2318.31,101.90 4753.23,2320.29,101.80 4757.56,2325.88,102.30 4766.43,2338.55,103.20 4773.43,2355.66,103.30 4779.28,2364.86,102.40 4781.95,2368.96,101.50 4786.99,2374.69,101.30 4791.42,2378.87,101.50 4796.23,2384.22,100.00 4805.83,2394.53,99.90 4805.93,2394.61,99.90 4840.85,2432.39,99.90 4846.62,2438.47,99.90 4849.51,2446.37,99.90 4851.10,2451.47,100.10 4853.14,2459.93,100.30 4859.10,2484.45,100.80 4868.31,2500.40,100.20">
        <lane id="-3616#13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="236.32" shape="4736.64,2302.41,101.24 4740.77,2305.79,101.20 4747.39,2312.24,102.40 4752.73,2317.21,101.90 4754.48,2319.29,101.80 4758.85,2324.93,102.30 4767.84,2337.78,103.20 4774.86,2354.92,103.30 4780.63,2364.00,102.40 4783.23,2367.99,101.50 4788.14,2373.58,101.30 4792.57,2377.75,101.50 4797.41,2383.14,100.00 4807.00,2393.44,99.90 4842.02,2431.30,99.90 4848.01,2437.61,99.90 4851.03,2445.86,99.90 4852.64,2451.04,100.10 4854.69,2459.55,100.30 4860.60,2483.85,100.80 4866.27,2493.66,100.20"/>
    </edge>
    <edge id="-3616#16" from="3328" to="14222" priority="10" type="highway.tertiary" shape="4686.22,2245.48,98.20 4703.20,2272.23,100.00 4707.94,2279.29,100.60 4709.37,2280.88,100.30 4713.63,2285.58,100.90 4728.91,2298.16,101.30">
        <lane id="-3616#16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.63" shape="4690.40,2249.08,98.20 4704.54,2271.36,100.00 4709.21,2278.30,100.60 4710.56,2279.81,100.30 4714.74,2284.42,100.90 4725.15,2292.99,101.17"/>
    </edge>
    <edge id="-3616#8" from="14435" to="5884" priority="10" type="highway.tertiary" shape="4868.31,2500.40,100.20 4892.71,2526.23,100.40 4893.99,2527.13,100.50 4906.00,2537.66,100.80 4910.03,2540.57,100.80 4941.36,2563.97,101.10 4945.38,2566.87,101.10 4950.82,2572.48,101.80 4974.98,2596.43,101.60 4992.42,2609.75,102.00 5009.10,2622.23,101.60 5027.90,2636.35,101.20 5040.38,2646.44,102.30 5041.22,2646.88,103.40 5057.85,2657.46,101.90 5063.22,2659.46,101.50 5068.92,2662.04,101.40 5081.68,2667.70,99.70 5100.14,2675.93,99.20 5119.50,2685.40,97.10 5162.75,2710.02,95.20 5172.04,2715.75,95.00 5185.63,2723.53,94.80 5197.67,2733.62,95.30">
        <lane id="-3616#8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="398.90" shape="4875.35,2505.52,100.25 4893.76,2525.01,100.40 4894.98,2525.87,100.50 4907.00,2536.41,100.80 4910.98,2539.28,100.80 4942.32,2562.69,101.10 4946.43,2565.65,101.10 4951.96,2571.35,101.80 4976.03,2595.22,101.60 4993.38,2608.47,102.00 5010.06,2620.95,101.60 5028.88,2635.09,101.20 5041.26,2645.10,102.30 5042.02,2645.49,103.40 5058.57,2656.02,101.90 5063.83,2657.98,101.50 5069.57,2660.58,101.40 5082.33,2666.24,99.70 5100.82,2674.48,99.20 5120.25,2683.98,97.10 5163.57,2708.64,95.20 5172.86,2714.37,95.00 5186.55,2722.21,94.80 5198.70,2732.39,95.30"/>
    </edge>
    <edge id="-3621#2" from="24688" to="18850" priority="3" type="highway.residential" shape="5054.95,2612.06,88.40 5020.96,2582.74,90.10 4986.62,2551.34,87.60 4977.91,2543.48,86.90 4951.20,2524.23,90.80">
        <lane id="-3621#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.48" shape="5048.75,2608.82,88.40 5019.90,2583.94,90.10 4985.54,2552.52,87.60 4976.90,2544.73,86.90 4950.26,2525.53,90.80"/>
    </edge>
    <edge id="-3625#0" from="5889" to="14222" priority="10" type="highway.tertiary" shape="4758.77,2372.60,108.20 4765.85,2366.86,107.78 4767.42,2362.43,106.96 4766.53,2359.66,106.46 4764.83,2354.36,105.80 4760.42,2346.48,104.50 4750.80,2334.57,103.30 4743.27,2326.57,102.30 4736.15,2320.62,102.30 4728.37,2313.64,102.50 4726.09,2310.01,101.85 4726.06,2306.89,101.38 4728.91,2298.16,101.30">
        <lane id="-3625#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="77.67" shape="4763.31,2366.86,108.20 4764.49,2365.90,107.78 4765.73,2362.40,106.96 4765.01,2360.15,106.46 4763.36,2355.00,105.80 4759.09,2347.38,104.50 4749.59,2335.62,103.30 4742.17,2327.74,102.30 4735.10,2321.83,102.30 4727.13,2314.68,102.50 4724.49,2310.48,101.85 4724.46,2306.64,101.38 4724.70,2305.91,101.37"/>
    </edge>
    <edge id="-3625#1" from="16117" to="5889" priority="10" type="highway.tertiary" shape="4671.27,2300.80,114.70 4683.88,2307.27,114.90 4695.79,2316.39,114.00 4716.97,2333.94,111.90 4727.96,2345.45,111.60 4733.34,2351.75,110.80 4740.63,2362.04,110.00 4745.21,2367.50,109.52 4747.35,2370.05,109.08 4750.75,2372.60,108.52 4758.77,2372.60,108.20">
        <lane id="-3625#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="102.41" shape="4678.93,2302.93,114.81 4684.74,2305.91,114.90 4696.79,2315.14,114.00 4718.06,2332.77,111.90 4729.15,2344.38,111.60 4734.60,2350.77,110.80 4741.90,2361.06,110.00 4746.44,2366.47,109.52 4748.46,2368.88,109.08 4751.28,2371.00,108.52 4753.26,2371.00,108.20"/>
    </edge>
    <edge id="-3625#3" from="18739" to="16117" priority="10" type="highway.tertiary" shape="4470.32,2280.01,130.50 4470.96,2268.44,129.61 4475.02,2263.82,128.50 4487.57,2257.47,127.30 4509.63,2253.40,125.20 4532.95,2258.37,123.60 4569.87,2250.68,122.40 4583.23,2249.78,121.10 4592.44,2252.19,120.10 4597.65,2253.60,119.20 4630.68,2268.86,117.00 4671.27,2300.80,114.70">
        <lane id="-3625#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="222.25" shape="4469.16,2272.01,130.50 4469.39,2267.80,129.61 4474.02,2262.53,128.50 4487.05,2255.94,127.30 4509.65,2251.77,125.20 4532.95,2256.73,123.60 4569.65,2249.09,122.40 4583.38,2248.17,121.10 4592.85,2250.64,120.10 4598.20,2252.09,119.20 4631.52,2267.49,117.00 4667.38,2295.70,114.70"/>
    </edge>
    <edge id="-3625#5" from="21434" to="18739" priority="10" type="highway.tertiary" shape="4629.94,2360.92,139.40 4634.22,2352.55,139.80 4632.43,2349.50,139.80 4626.45,2344.29,139.40 4616.87,2334.74,139.20 4608.78,2326.94,138.70 4596.89,2315.40,138.70 4578.82,2303.04,137.40 4569.83,2298.20,137.00 4557.60,2291.50,135.70 4521.95,2275.93,132.90 4512.18,2274.07,132.10 4499.19,2274.64,131.10 4481.23,2278.39,130.80 4470.32,2280.01,130.50">
        <lane id="-3625#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="180.41" shape="4632.12,2353.14,139.40 4632.40,2352.60,139.80 4631.18,2350.53,139.80 4625.36,2345.46,139.40 4615.75,2335.88,139.20 4607.67,2328.09,138.70 4595.87,2316.64,138.70 4577.99,2304.41,137.40 4569.07,2299.61,137.00 4556.89,2292.94,135.70 4521.47,2277.47,132.90 4512.06,2275.68,132.10 4499.39,2276.23,131.10 4481.51,2279.97,130.80 4478.39,2280.43,130.50"/>
    </edge>
    <edge id="-3635" from="20360" to="cluster_136_17440" priority="3" type="highway.residential" shape="4951.10,2452.17,83.10 4920.58,2411.56,84.40 4907.28,2392.11,85.00">
        <lane id="-3635_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="67.30" shape="4949.82,2453.13,83.10 4919.28,2412.49,84.40 4910.00,2398.92,84.82"/>
    </edge>
    <edge id="-4115#0" from="11793" to="24012" priority="3" type="highway.residential" shape="5046.23,1902.10,1.70 5025.47,1899.42,3.07 5023.17,1899.12,3.30 4873.79,1879.79,3.30">
        <lane id="-4115#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="159.41" shape="5038.83,1902.76,1.70 5025.26,1901.01,3.07 5022.96,1900.71,3.30 4880.81,1882.31,3.30"/>
    </edge>
    <edge id="-4115#1" from="5138" to="11793" priority="3" type="highway.residential">
        <lane id="-4115#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.85" shape="5060.90,1905.62,1.84 5053.11,1904.61,1.76"/>
    </edge>
    <edge id="-4115#2" from="4811" to="5138" priority="3" type="highway.residential">
        <lane id="-4115#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.56" shape="5164.00,1918.95,1.90 5075.18,1907.47,1.90"/>
    </edge>
    <edge id="-4121" from="7488" to="4811" priority="3" type="highway.residential" shape="5194.44,1779.46,1.90 5181.20,1858.08,1.90 5171.08,1918.25,1.90">
        <lane id="-4121_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.81" shape="5196.02,1779.73,1.90 5182.78,1858.35,1.90 5173.81,1911.68,1.90"/>
    </edge>
    <edge id="-4124" from="7882" to="4811" priority="3" type="highway.residential" shape="5291.44,1961.72,1.90 5210.04,1932.33,1.90 5171.08,1918.25,1.90">
        <lane id="-4124_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="121.45" shape="5290.90,1963.22,1.90 5209.50,1933.83,1.90 5176.67,1921.97,1.90"/>
    </edge>
    <edge id="-4129" from="26127" to="2082" priority="3" type="highway.residential">
        <lane id="-4129_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="131.50" shape="5242.30,1522.66,0.50 5220.81,1652.39,0.50"/>
    </edge>
    <edge id="-4131#0" from="24760" to="13499" priority="3" type="highway.residential" shape="4545.22,2214.84,103.70 4541.90,2198.75,97.90 4536.60,2186.81,95.30">
        <lane id="-4131#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.93" shape="4542.08,2207.54,103.70 4540.37,2199.24,97.90 4538.33,2194.64,95.30"/>
    </edge>
    <edge id="-4131#2" from="7138" to="24760" priority="3" type="highway.residential" shape="4652.29,2200.37,99.80 4644.06,2193.58,100.19 4638.93,2190.31,100.80 4631.53,2185.59,100.80 4619.74,2182.07,100.30 4614.52,2181.96,103.70 4598.19,2192.72,103.70 4576.35,2203.58,103.70 4562.26,2212.26,103.70 4554.65,2216.24,103.70 4545.22,2214.84,103.70">
        <lane id="-4131#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="109.69" shape="4646.59,2197.74,99.80 4643.12,2194.88,100.19 4638.07,2191.66,100.80 4630.86,2187.06,100.80 4619.49,2183.67,100.30 4614.98,2183.57,103.70 4598.99,2194.11,103.70 4577.13,2204.98,103.70 4563.05,2213.65,103.70 4554.93,2217.90,103.70 4551.15,2217.34,103.70"/>
    </edge>
    <edge id="-4131#3" from="24569" to="7138" priority="3" type="highway.residential" shape="4699.82,2227.17,97.70 4691.78,2216.95,97.50 4675.71,2208.57,98.70 4663.76,2204.18,99.13 4661.78,2203.45,99.36 4652.29,2200.37,99.80">
        <lane id="-4131#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.54" shape="4693.11,2221.22,97.56 4690.74,2218.21,97.50 4675.06,2210.04,98.70 4663.21,2205.68,99.13 4661.26,2204.96,99.36 4658.19,2203.97,99.80"/>
    </edge>
    <edge id="-4135" from="7138" to="3328" priority="3" type="highway.residential" shape="4652.29,2200.37,99.80 4649.25,2207.92,99.57 4651.31,2211.27,99.17 4657.93,2218.00,98.20 4670.21,2229.40,98.20 4686.22,2245.48,98.20">
        <lane id="-4135_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.41" shape="4651.29,2207.15,99.80 4651.04,2207.77,99.57 4652.58,2210.28,99.17 4659.05,2216.85,98.20 4671.32,2228.25,98.20 4680.29,2237.25,98.20"/>
    </edge>
    <edge id="-423" from="6447" to="20676" priority="3" type="highway.residential" shape="5546.71,1798.61,1.80 5358.80,1581.89,0.90 5337.37,1556.84,0.90">
        <lane id="-423_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="314.00" shape="5545.50,1799.66,1.80 5357.59,1582.93,0.90 5339.94,1562.30,0.90"/>
    </edge>
    <edge id="-425" from="cluster_23464_7796" to="5800" priority="3" type="highway.residential" shape="5148.97,2077.43,46.40 5139.47,2069.82,46.80 5130.53,2062.87,47.90 5124.35,2060.73,48.40 5117.96,2062.41,49.00 5081.50,2076.08,50.50">
        <lane id="-425_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="59.53" shape="5142.90,2074.62,46.90 5138.48,2071.08,46.80 5129.76,2064.30,47.90 5124.29,2062.40,48.40 5118.45,2063.94,49.00 5089.57,2074.76,50.50"/>
    </edge>
    <edge id="-427880#0" from="13018" to="9592" priority="3" type="highway.residential" shape="4630.51,1424.04,16.90 4625.13,1445.91,14.36 4623.45,1452.73,13.30 4619.41,1469.79,12.70">
        <lane id="-427880#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.15" shape="4630.73,1429.84,16.90 4626.68,1446.29,14.36 4625.01,1453.11,13.30 4622.72,1462.74,12.70"/>
    </edge>
    <edge id="-427912" from="6224" to="9768" priority="11" type="highway.secondary" shape="4612.22,1980.55,65.00 4617.25,1975.67,63.83 4620.52,1972.86,63.40 4626.20,1967.97,63.40 4633.19,1954.32,62.90 4633.14,1945.70,62.70 4631.16,1938.02,62.60 4623.84,1925.94,61.90 4592.56,1894.85,60.00 4581.58,1884.37,59.70">
        <lane id="-427912_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="120.62" shape="4607.74,1982.66,65.00 4616.17,1974.49,63.83 4619.48,1971.65,63.40 4624.92,1966.96,63.40 4631.59,1953.94,62.90 4631.54,1945.91,62.70 4629.67,1938.65,62.60 4622.57,1926.94,61.90 4591.44,1896.00,60.00 4584.61,1889.48,59.81"/>
    </edge>
    <edge id="-427919#0" from="11141" to="15335" priority="11" type="highway.secondary" spreadType="center" shape="5052.20,2367.58,62.60 5038.83,2346.89,63.30 5021.49,2324.48,64.80">
        <lane id="-427919#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.29" shape="5048.71,2362.18,62.78 5038.83,2346.89,63.30 5025.96,2330.26,64.80"/>
    </edge>
    <edge id="-427919#1" from="15335" to="1046" priority="11" type="highway.secondary" spreadType="center" shape="5021.49,2324.48,64.80 4991.72,2275.09,67.40 4975.41,2251.42,69.20 4965.86,2240.08,67.60">
        <lane id="-427919#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="93.91" shape="5017.90,2318.52,64.80 4991.72,2275.09,67.40 4975.41,2251.42,69.20 4966.23,2240.52,67.66"/>
    </edge>
    <edge id="-427920" from="11141" to="9257" priority="10" type="highway.tertiary" spreadType="center" shape="5052.20,2367.58,62.60 5047.08,2375.89,62.60 5046.08,2379.88,62.60 5046.70,2384.14,62.60 5051.65,2394.40,62.70">
        <lane id="-427920_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.25" shape="5048.80,2373.10,62.60 5047.08,2375.89,62.60 5046.08,2379.88,62.60 5046.70,2384.14,62.60 5050.42,2391.85,62.68"/>
    </edge>
    <edge id="-429#0" from="20676" to="26127" priority="3" type="highway.residential" shape="5337.37,1556.84,0.90 5325.33,1563.36,0.90 5317.65,1562.54,0.90 5311.44,1559.99,1.00 5305.34,1556.02,1.00 5275.73,1519.68,1.10 5241.85,1515.61,0.50">
        <lane id="-429#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="104.67" shape="5333.01,1561.02,0.90 5325.65,1565.00,0.90 5317.25,1564.11,0.90 5310.69,1561.41,1.00 5304.26,1557.22,1.00 5274.90,1521.19,1.10 5248.50,1518.02,0.62"/>
    </edge>
    <edge id="-429#1" from="25170" to="20676" priority="3" type="highway.residential">
        <lane id="-429#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.76" shape="5347.62,1544.22,3.10 5341.81,1553.01,0.90"/>
    </edge>
    <edge id="-434#0" from="14056" to="3859" priority="3" type="highway.residential" shape="4669.08,1615.71,4.80 4667.37,1623.65,4.74 4666.83,1626.15,4.41 4664.84,1635.28,4.10 4663.64,1643.28,3.90 4653.10,1701.81,4.10 4649.71,1714.09,4.10 4651.66,1723.98,4.20 4654.34,1724.97,4.10 4681.92,1727.81,3.60 4709.86,1730.12,4.20 4716.59,1730.32,4.20">
        <lane id="-434#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="162.31" shape="4669.07,1623.37,4.74 4668.93,1623.99,4.74 4668.39,1626.49,4.41 4666.41,1635.57,4.10 4665.22,1643.54,3.90 4654.66,1702.17,4.10 4651.35,1714.15,4.10 4653.06,1722.79,4.20 4654.70,1723.40,4.10 4682.07,1726.22,3.60 4709.95,1728.52,4.20 4713.62,1728.63,4.20"/>
    </edge>
    <edge id="-434#1" from="5837" to="14056" priority="3" type="highway.residential">
        <lane id="-434#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.67" shape="4673.76,1588.14,5.51 4671.47,1608.68,4.99"/>
    </edge>
    <edge id="-434#2" from="20341" to="5837" priority="3" type="highway.residential">
        <lane id="-434#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.74" shape="4677.76,1563.67,5.34 4675.80,1574.24,5.56"/>
    </edge>
    <edge id="-434#3" from="21223" to="20341" priority="3" type="highway.residential" shape="4687.18,1511.10,5.60 4685.06,1520.28,5.00 4681.30,1534.19,4.10 4677.46,1556.54,5.20">
        <lane id="-434#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.00" shape="4688.74,1511.46,5.60 4686.61,1520.67,5.00 4682.86,1534.53,4.10 4680.31,1549.41,5.20"/>
    </edge>
    <edge id="-545" from="11793" to="25062" priority="3" type="highway.residential">
        <lane id="-545_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.83" shape="5046.76,1909.51,1.70 5046.07,1914.24,2.40"/>
    </edge>
    <edge id="-547#0" from="12461" to="15148" priority="3" type="highway.residential" shape="4977.81,1443.54,2.40 4918.97,1427.99,3.10 4889.74,1420.08,2.30">
        <lane id="-547#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="79.08" shape="4971.84,1443.62,2.47 4918.56,1429.54,3.10 4895.43,1423.28,2.47"/>
    </edge>
    <edge id="-547#1" from="26127" to="12461" priority="3" type="highway.residential" shape="5241.85,1515.61,0.50 5189.64,1501.09,1.80 5191.17,1478.92,1.40 5107.82,1456.91,1.40 5055.89,1443.38,1.90 5040.64,1452.65,1.80 5031.61,1457.84,2.80 4977.81,1443.54,2.40">
        <lane id="-547#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="290.55" shape="5234.97,1515.36,0.66 5187.95,1502.28,1.80 5189.48,1480.13,1.40 5107.41,1458.46,1.40 5056.14,1445.10,1.90 5041.45,1454.03,1.80 5031.84,1459.56,2.80 4980.29,1445.85,2.42"/>
    </edge>
    <edge id="-726" from="-107208" to="23580" priority="3" type="highway.residential" shape="4535.17,1710.16,8.60 4542.07,1704.79,8.60 4546.19,1701.68,8.60 4551.03,1698.02,8.55 4556.47,1693.94,8.55">
        <lane id="-726_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.95" shape="4539.95,1704.41,8.60 4541.09,1703.52,8.60 4545.23,1700.40,8.60 4550.07,1696.74,8.55 4551.06,1695.99,8.55"/>
    </edge>
    <edge id="-731#0" from="-107208" to="848" priority="3" type="highway.residential" shape="4535.17,1710.16,8.60 4540.05,1716.83,8.70 4573.29,1760.24,8.60">
        <lane id="-731#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.80" shape="4540.66,1714.95,8.69 4541.33,1715.87,8.70 4574.56,1759.27,8.60"/>
    </edge>
    <edge id="-731#1" from="23975" to="-107208" priority="3" type="highway.residential" shape="4508.51,1621.26,14.15 4499.01,1632.21,13.16 4492.41,1640.42,11.82 4490.92,1644.29,11.29 4490.06,1646.51,11.00 4490.10,1648.41,11.00 4490.81,1649.86,11.00 4527.33,1699.47,9.35 4530.67,1704.00,8.65 4535.17,1710.16,8.60">
        <lane id="-731#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.05" shape="4505.34,1627.35,14.15 4500.24,1633.24,13.16 4493.81,1641.23,11.82 4492.41,1644.87,11.29 4491.67,1646.79,11.00 4491.69,1648.02,11.00 4492.18,1649.03,11.00 4528.62,1698.52,9.35 4531.96,1703.05,8.65 4532.16,1703.32,8.65"/>
    </edge>
    <edge id="-732" from="6359" to="4403" priority="3" type="highway.residential" shape="4794.02,1688.31,1.85 4768.86,1685.59,1.70 4751.76,1687.47,1.80 4745.65,1696.86,1.90 4744.70,1721.59,2.00 4745.64,1774.04,2.30 4750.91,1808.13,2.30 4765.62,1846.52,2.30 4771.42,1857.01,2.30 4776.56,1863.99,2.30 4778.55,1865.48,2.30 4782.01,1868.09,2.73 4793.46,1870.09,2.80">
        <lane id="-732_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="217.68" shape="4781.97,1688.62,1.78 4768.86,1687.20,1.70 4752.69,1688.98,1.80 4747.23,1697.36,1.90 4746.30,1721.61,2.00 4747.24,1773.90,2.30 4752.47,1807.72,2.30 4767.07,1845.84,2.30 4772.77,1856.14,2.30 4777.71,1862.85,2.30 4779.51,1864.20,2.30 4782.67,1866.58,2.73 4782.94,1866.63,2.73"/>
    </edge>
    <edge id="-756#1" from="5817" to="4484" priority="3" type="highway.residential" shape="5346.74,2132.12,36.40 5354.94,2145.14,36.20 5377.71,2171.89,34.10">
        <lane id="-756#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.96" shape="5348.09,2131.27,36.40 5356.23,2144.19,36.20 5372.83,2163.69,34.10"/>
    </edge>
    <edge id="-785#0" from="5963" to="26241" priority="3" type="highway.residential" shape="4922.16,2264.69,72.70 4920.66,2255.38,72.18 4921.04,2252.06,71.81 4921.87,2244.76,71.60 4922.22,2244.13,71.70 4925.89,2238.14,71.30 4927.08,2236.75,70.20 4931.99,2231.47,70.90 4941.33,2223.55,70.80">
        <lane id="-785#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.26" shape="4919.76,2259.88,72.70 4919.05,2255.42,72.18 4919.45,2251.88,71.81 4920.32,2244.26,71.60 4920.84,2243.32,71.70 4924.59,2237.20,71.30 4925.89,2235.68,70.20 4930.88,2230.31,70.90 4933.58,2228.02,70.87"/>
    </edge>
    <edge id="-785#1" from="15875" to="5963" priority="3" type="highway.residential" shape="4902.35,2290.44,75.40 4911.89,2282.70,74.70 4922.16,2264.69,72.70">
        <lane id="-785#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.64" shape="4906.84,2284.73,75.40 4910.65,2281.65,74.70 4916.35,2271.65,72.70"/>
    </edge>
    <edge id="-785#3" from="cluster_12458_18735" to="15875" priority="3" type="highway.residential" shape="4860.45,2322.36,81.80 4881.49,2306.28,79.39 4886.51,2302.45,78.07 4902.35,2290.44,75.40">
        <lane id="-785#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.01" shape="4865.35,2316.61,83.30 4880.52,2305.01,79.39 4885.54,2301.18,78.07 4895.73,2293.45,75.40"/>
    </edge>
    <edge id="-785#5" from="9337" to="cluster_12458_18735" priority="3" type="highway.residential" shape="4840.81,2337.16,87.10 4853.04,2327.92,84.80">
        <lane id="-785#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.99" shape="4845.90,2331.31,87.10 4846.86,2330.59,83.30"/>
    </edge>
    <edge id="-995" from="21592" to="cluster_17017_4504" priority="3" type="highway.residential" shape="4916.38,2079.77,61.00 4935.93,2058.48,58.08 4938.34,2055.86,57.60 4945.84,2047.69,55.57 4958.60,2040.02,54.20">
        <lane id="-995_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.11" shape="4920.17,2073.28,61.00 4934.75,2057.40,58.08 4937.16,2054.78,57.60 4944.82,2046.44,55.57 4950.94,2042.76,54.30"/>
    </edge>
    <edge id="1303#0" from="7021" to="7791" priority="10" type="highway.tertiary" spreadType="center" shape="5103.84,2439.15,66.30 5113.87,2449.25,67.20 5126.46,2478.08,67.10">
        <lane id="1303#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.25" shape="5107.44,2442.77,66.30 5113.87,2449.25,67.20 5123.11,2470.40,67.13"/>
    </edge>
    <edge id="1303#1" from="7791" to="14809" priority="10" type="highway.tertiary" spreadType="center" shape="5126.46,2478.08,67.10 5122.58,2485.08,67.00 5111.03,2496.78,69.10 5099.43,2507.88,69.50">
        <lane id="1303#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.77" shape="5122.73,2484.82,67.00 5122.58,2485.08,67.00 5111.03,2496.78,69.10 5104.61,2502.93,69.32"/>
    </edge>
    <edge id="1303#2" from="14809" to="24750" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="1303#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.86" shape="5094.17,2512.84,69.50 5080.69,2525.55,73.00"/>
    </edge>
    <edge id="1305#0" from="7791" to="17615" priority="3" type="highway.residential" shape="5126.46,2478.08,67.10 5164.10,2513.34,68.60 5168.75,2519.21,68.60 5174.30,2530.31,68.60 5177.51,2547.72,68.80 5179.16,2551.88,68.75 5180.60,2555.50,68.34 5187.56,2569.41,67.40">
        <lane id="1305#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="100.86" shape="5132.27,2481.33,67.29 5165.28,2512.25,68.60 5170.11,2518.35,68.60 5175.83,2529.80,68.60 5179.06,2547.28,68.80 5180.65,2551.29,68.75 5182.06,2554.85,68.34 5186.10,2562.92,67.40"/>
    </edge>
    <edge id="1305#1" from="17615" to="17191" priority="3" type="highway.residential" shape="5187.56,2569.41,67.40 5192.86,2579.94,67.80 5195.78,2584.03,66.40 5207.87,2591.65,66.60 5213.46,2595.23,66.80 5233.14,2607.69,69.80 5244.76,2616.93,70.95 5246.05,2617.94,70.60 5255.37,2628.57,71.00 5274.80,2649.86,71.90 5282.93,2661.89,72.30 5286.33,2668.44,70.60 5289.72,2679.68,71.70 5293.74,2696.69,72.40 5296.56,2718.11,72.40 5298.94,2745.35,72.20">
        <lane id="1305#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="213.77" shape="5192.66,2575.98,67.40 5194.23,2579.11,67.80 5196.90,2582.84,66.40 5208.73,2590.30,66.60 5214.32,2593.88,66.80 5234.07,2606.38,69.80 5245.75,2615.68,70.95 5247.15,2616.77,70.60 5256.56,2627.50,71.00 5276.06,2648.87,71.90 5284.31,2661.07,72.30 5287.82,2667.84,70.60 5291.27,2679.26,71.70 5295.32,2696.40,72.40 5298.15,2717.94,72.40 5300.53,2745.21,72.20"/>
    </edge>
    <edge id="1307#1" from="14665" to="2353" priority="10" type="highway.tertiary" spreadType="center" shape="5177.36,2696.66,94.20 5166.83,2685.53,93.30 5155.53,2675.21,93.15 5114.02,2628.92,88.20 5097.45,2608.17,86.10 5081.20,2589.34,84.70">
        <lane id="1307#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="137.46" shape="5177.36,2696.66,94.20 5166.83,2685.53,93.30 5155.53,2675.21,93.15 5114.02,2628.92,88.20 5097.45,2608.17,86.10 5085.86,2594.74,84.70"/>
    </edge>
    <edge id="1307#3" from="2353" to="13525" priority="10" type="highway.tertiary" spreadType="center" shape="5081.20,2589.34,84.70 5062.21,2567.42,82.70 5050.71,2554.45,81.90 5008.64,2506.98,79.60 5007.10,2505.10,79.50 4997.73,2496.38,78.70">
        <lane id="1307#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="112.40" shape="5076.44,2583.84,84.70 5062.21,2567.42,82.70 5050.71,2554.45,81.90 5008.64,2506.98,79.60 5007.10,2505.10,79.50 5001.77,2500.14,78.70"/>
    </edge>
    <edge id="1313#0" from="11071" to="cluster_10266_13918" priority="3" type="highway.residential" shape="5217.96,2193.83,42.80 5204.36,2174.20,41.90">
        <lane id="1313#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.13" shape="5212.66,2188.99,42.80 5206.33,2179.85,42.58"/>
    </edge>
    <edge id="1313#1" from="cluster_10266_13918" to="3391" priority="3" type="highway.residential" shape="5204.36,2174.20,41.90 5211.43,2157.53,41.20 5215.88,2150.08,41.20 5221.89,2143.32,41.20 5238.25,2134.36,41.10 5246.64,2133.52,41.60">
        <lane id="1313#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.48" shape="5205.14,2168.27,42.58 5210.00,2156.80,41.20 5214.58,2149.13,41.20 5220.88,2142.05,41.20 5237.77,2132.80,41.10 5243.01,2132.28,41.40"/>
    </edge>
    <edge id="1313#2" from="3391" to="11071" priority="3" type="highway.residential" shape="5246.64,2133.52,41.60 5253.84,2139.00,41.10 5260.22,2147.85,41.10 5261.76,2157.76,41.10 5258.81,2163.79,41.10 5252.88,2170.25,41.40 5240.94,2179.47,41.70 5229.05,2187.06,42.09 5225.63,2189.24,42.57 5217.96,2193.83,42.80">
        <lane id="1313#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.40" shape="5250.38,2134.36,41.41 5255.00,2137.87,41.10 5261.74,2147.23,41.10 5263.42,2158.01,41.10 5260.15,2164.70,41.10 5253.97,2171.43,41.40 5241.86,2180.78,41.70 5229.91,2188.41,42.09 5226.47,2190.60,42.57 5224.78,2191.61,42.62"/>
    </edge>
    <edge id="1319#0" from="19837" to="13445" priority="3" type="highway.residential" spreadType="center" shape="5417.27,2367.50,9.40 5426.17,2355.20,9.10 5432.30,2348.74,8.40 5439.90,2345.90,8.60">
        <lane id="1319#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.08" shape="5422.68,2360.02,9.22 5426.17,2355.20,9.10 5432.30,2348.74,8.40 5435.29,2347.62,8.48"/>
    </edge>
    <edge id="1319#1" from="13445" to="22304" priority="3" type="highway.residential" spreadType="center" shape="5439.90,2345.90,8.60 5451.93,2346.37,8.00 5462.27,2350.76,8.00">
        <lane id="1319#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.99" shape="5445.21,2346.11,8.60 5451.93,2346.37,8.00 5462.27,2350.76,8.00"/>
    </edge>
    <edge id="1319#3" from="10544" to="24207" priority="3" type="highway.residential" spreadType="center" shape="5474.22,2398.93,7.20 5467.55,2405.65,7.20 5463.04,2409.50,7.14 5459.97,2412.12,7.64 5449.95,2418.42,8.40">
        <lane id="1319#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.73" shape="5474.22,2398.93,7.20 5467.55,2405.65,7.20 5463.04,2409.50,7.14 5459.97,2412.12,7.64 5454.71,2415.43,8.40"/>
    </edge>
    <edge id="1319#4" from="24207" to="21139" priority="3" type="highway.residential" spreadType="center" shape="5449.95,2418.42,8.40 5436.67,2417.56,9.14 5434.61,2416.51,9.39 5425.41,2411.80,9.80 5419.84,2404.39,9.90 5416.32,2396.14,9.90">
        <lane id="1319#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.95" shape="5443.34,2417.99,8.40 5436.67,2417.56,9.14 5434.61,2416.51,9.39 5425.41,2411.80,9.80 5419.84,2404.39,9.90 5419.34,2403.21,9.90"/>
    </edge>
    <edge id="1321" from="24207" to="14" priority="3" type="highway.residential" spreadType="center" shape="5449.95,2418.42,8.40 5443.60,2424.36,8.40 5441.52,2426.02,9.30 5438.18,2428.28,9.60 5434.83,2433.04,10.10 5431.03,2466.50,12.90 5425.46,2524.36,15.40 5423.92,2549.24,16.50 5422.86,2572.47,17.50 5422.33,2608.00,17.90">
        <lane id="1321_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="181.45" shape="5445.11,2422.94,8.40 5443.60,2424.36,8.40 5441.52,2426.02,9.30 5438.18,2428.28,9.60 5434.83,2433.04,10.10 5431.03,2466.50,12.90 5425.46,2524.36,15.40 5423.92,2549.24,16.50 5422.86,2572.47,17.50 5422.47,2598.95,17.80"/>
    </edge>
    <edge id="1325#0" from="cluster_5604_5747" to="11071" priority="3" type="highway.residential" shape="5087.49,2295.76,54.50 5100.19,2285.99,54.08 5118.68,2271.75,51.01 5128.33,2264.32,50.50 5170.33,2232.19,48.10 5217.96,2193.83,42.80">
        <lane id="1325#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="149.95" shape="5092.36,2289.99,54.31 5099.21,2284.72,54.08 5117.70,2270.48,51.01 5127.36,2263.05,50.50 5169.34,2230.93,48.10 5210.14,2198.07,42.80"/>
    </edge>
    <edge id="1326#0" from="3088" to="21586" priority="3" type="highway.residential" shape="5461.18,2684.87,17.10 5452.64,2669.98,15.80 5443.35,2649.12,12.50 5437.43,2614.28,9.20 5433.79,2572.55,7.40">
        <lane id="1326#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.58" shape="5459.79,2685.67,17.10 5451.21,2670.71,15.80 5441.81,2649.59,12.50 5435.84,2614.48,9.20 5434.71,2601.48,7.40"/>
    </edge>
    <edge id="1326#1" from="21586" to="cluster_16672_19169_20280_7622" priority="3" type="highway.residential" shape="5433.79,2572.55,7.40 5439.31,2543.27,6.20 5442.43,2538.02,6.20 5449.10,2533.41,6.20 5456.83,2531.03,6.20 5479.23,2526.33,5.80">
        <lane id="1326#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.96" shape="5433.12,2567.47,7.21 5437.79,2542.70,6.20 5441.23,2536.90,6.20 5448.39,2531.95,6.20 5456.43,2529.48,6.20 5473.92,2525.81,5.89"/>
    </edge>
    <edge id="1328#0" from="12952" to="10889" priority="3" type="highway.residential" shape="5340.83,2349.38,28.10 5343.59,2360.81,27.40 5349.35,2385.33,27.30 5350.77,2420.31,27.30 5356.41,2457.98,25.40 5356.85,2459.75,25.20 5361.32,2477.96,23.60 5363.16,2485.14,22.90 5364.94,2488.73,22.90 5366.32,2491.41,22.90 5380.86,2543.26,22.10 5388.82,2589.07,20.00">
        <lane id="1328#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="239.77" shape="5343.79,2354.82,28.10 5345.15,2360.44,27.40 5350.94,2385.11,27.30 5352.37,2420.16,27.30 5357.98,2457.67,25.40 5358.40,2459.37,25.20 5362.87,2477.57,23.60 5364.67,2484.58,22.90 5366.37,2488.01,22.90 5367.82,2490.82,22.90 5382.42,2542.91,22.10 5390.40,2588.80,20.00"/>
    </edge>
    <edge id="1329" from="13396" to="8382" priority="3" type="highway.residential" shape="5183.63,2405.32,54.80 5178.20,2415.51,55.07 5177.91,2418.19,55.38 5177.16,2425.06,55.60 5179.06,2436.34,56.30 5183.71,2448.91,57.10 5188.93,2455.64,57.80 5192.39,2458.88,58.00 5226.79,2488.47,60.80 5230.64,2491.80,58.80 5239.88,2493.31,57.20 5244.46,2495.47,57.70 5250.26,2502.05,58.00 5252.78,2506.27,58.00 5253.39,2511.73,58.00 5251.90,2517.16,57.60 5248.75,2524.62,58.10 5249.85,2529.94,58.10 5258.12,2553.28,58.10 5262.54,2566.21,57.90 5269.31,2584.71,57.90 5278.55,2603.67,56.50 5283.98,2607.88,55.90 5286.91,2609.03,55.71 5302.26,2615.02,53.37 5318.66,2614.49,52.30">
        <lane id="1329_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="264.22" shape="5180.69,2414.23,54.80 5179.76,2415.99,55.07 5179.50,2418.36,55.38 5178.77,2425.01,55.60 5180.61,2435.93,56.30 5185.13,2448.12,57.10 5190.12,2454.56,57.80 5193.46,2457.69,58.00 5227.83,2487.26,60.80 5231.34,2490.29,58.80 5240.36,2491.77,57.20 5245.44,2494.16,57.70 5251.56,2501.10,58.00 5254.33,2505.75,58.00 5255.01,2511.86,58.00 5253.42,2517.69,57.60 5250.42,2524.78,58.10 5251.39,2529.51,58.10 5259.63,2552.75,58.10 5264.05,2565.68,57.90 5270.78,2584.08,57.90 5279.82,2602.63,56.50 5284.78,2606.47,55.90 5287.49,2607.54,55.71 5302.54,2613.41,53.37 5309.73,2613.18,52.30"/>
    </edge>
    <edge id="1334" from="10889" to="12952" priority="3" type="highway.residential" shape="5388.82,2589.07,20.00 5380.86,2543.26,22.10 5366.32,2491.41,22.90 5364.94,2488.73,22.90 5363.16,2485.14,22.90 5361.32,2477.96,23.60 5356.85,2459.75,25.20 5356.41,2457.98,25.40 5350.77,2420.31,27.30 5349.35,2385.33,27.30 5343.59,2360.81,27.40 5340.83,2349.38,28.10">
        <lane id="1334_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="239.56" shape="5387.24,2589.34,20.00 5379.30,2543.61,22.10 5364.82,2492.00,22.90 5363.51,2489.45,22.90 5361.65,2485.70,22.90 5359.77,2478.35,23.60 5355.30,2460.13,25.20 5354.84,2458.29,25.40 5349.17,2420.46,27.30 5347.76,2385.55,27.30 5342.03,2361.18,27.40 5340.68,2355.57,28.10"/>
    </edge>
    <edge id="1338#0" from="26131" to="15257" priority="3" type="highway.residential" shape="5492.80,2825.92,20.30 5448.32,2779.16,24.70 5416.51,2745.37,28.00 5405.04,2730.09,30.40 5370.73,2643.15,36.50 5366.19,2630.66,37.40 5349.68,2585.79,40.80 5347.53,2579.84,39.75 5344.61,2571.64,40.90 5327.83,2520.57,41.80 5320.14,2487.57,42.00 5316.97,2475.01,42.00 5313.43,2459.61,42.30">
        <lane id="1338#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="407.96" shape="5491.64,2827.02,20.30 5447.16,2780.26,24.70 5415.28,2746.40,28.00 5403.63,2730.88,30.40 5369.23,2643.72,36.50 5364.69,2631.21,37.40 5348.18,2586.34,40.80 5346.02,2580.38,39.75 5343.10,2572.16,40.90 5326.29,2521.00,41.80 5318.59,2487.95,42.00 5315.41,2475.39,42.00 5314.08,2469.59,42.11"/>
    </edge>
    <edge id="1338#5" from="15257" to="3487" priority="3" type="highway.residential" shape="5313.43,2459.61,42.30 5310.45,2446.70,42.50 5303.61,2434.38,42.50 5281.72,2403.25,44.70 5279.48,2400.01,43.00 5200.16,2294.41,43.90">
        <lane id="1338#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="187.76" shape="5310.58,2454.37,42.39 5308.94,2447.28,42.50 5302.25,2435.23,42.50 5280.41,2404.17,44.70 5278.18,2400.95,43.00 5203.48,2301.49,43.85"/>
    </edge>
    <edge id="1341" from="5800" to="24825" priority="3" type="highway.residential" shape="5081.50,2076.08,50.50 5097.11,2099.67,49.60 5104.78,2109.71,49.70">
        <lane id="1341_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.47" shape="5087.26,2081.88,50.50 5098.41,2098.74,49.60 5101.59,2102.90,49.64"/>
    </edge>
    <edge id="1342" from="18516" to="16504" priority="3" type="highway.residential">
        <lane id="1342_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.00" shape="5237.28,2280.36,40.80 5268.74,2326.64,38.60"/>
    </edge>
    <edge id="1345#1" from="cluster_5604_5747" to="13396" priority="11" type="highway.secondary" shape="5087.49,2295.76,54.50 5099.51,2319.62,54.00 5107.92,2332.23,54.00 5115.76,2342.36,54.40 5127.87,2354.48,54.40 5160.23,2387.23,53.90 5183.63,2405.32,54.80">
        <lane id="1345#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="131.71" shape="5091.91,2300.98,54.38 5100.90,2318.81,54.00 5109.22,2331.30,54.00 5116.96,2341.30,54.40 5129.00,2353.35,54.40 5161.29,2386.03,53.90 5177.97,2398.92,54.80"/>
    </edge>
    <edge id="1345#4" from="13396" to="8382" priority="11" type="highway.secondary" shape="5183.63,2405.32,54.80 5192.39,2413.37,54.57 5199.70,2419.73,53.89 5212.96,2431.27,54.60 5233.68,2452.18,54.50 5260.37,2479.13,54.00 5262.75,2481.57,54.10 5267.51,2488.92,54.00 5272.03,2498.30,54.00 5278.17,2510.57,53.90 5287.02,2532.30,53.90 5307.93,2591.74,52.90 5309.84,2595.90,52.80 5318.66,2614.49,52.30">
        <lane id="1345#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="237.67" shape="5191.04,2409.95,54.63 5193.46,2412.18,54.57 5200.75,2418.52,53.89 5214.05,2430.10,54.60 5234.82,2451.05,54.50 5261.51,2478.00,54.00 5264.01,2480.57,54.10 5268.91,2488.13,54.00 5273.47,2497.59,54.00 5279.63,2509.91,53.90 5288.52,2531.73,53.90 5309.41,2591.14,52.90 5311.29,2595.22,52.80 5316.30,2605.78,52.30"/>
    </edge>
    <edge id="1345#9" from="8382" to="2449" priority="11" type="highway.secondary" shape="5318.66,2614.49,52.30 5334.77,2647.36,52.27 5336.79,2651.62,52.26 5352.61,2692.18,52.21 5357.03,2703.52,52.30 5382.12,2773.31,54.10">
        <lane id="1345#9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="165.32" shape="5322.77,2619.23,52.30 5336.21,2646.66,52.27 5338.26,2650.99,52.26 5354.10,2691.60,52.21 5358.53,2702.96,52.30 5383.63,2772.77,54.10"/>
    </edge>
    <edge id="1346#0" from="5074" to="18516" priority="3" type="highway.residential" shape="5248.43,2241.66,38.50 5247.25,2255.37,38.80 5243.56,2263.68,39.30 5240.29,2268.13,40.14 5232.02,2275.47,40.80">
        <lane id="1346#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.74" shape="5249.05,2253.11,38.50 5248.82,2255.77,38.80 5244.95,2264.49,39.30 5241.48,2269.21,40.14 5238.10,2272.22,40.80"/>
    </edge>
    <edge id="1346#1" from="18516" to="3487" priority="3" type="highway.residential" shape="5232.02,2275.47,40.80 5218.72,2283.99,42.01 5216.61,2285.17,42.34 5200.16,2294.41,43.90">
        <lane id="1346#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.72" shape="5226.98,2280.60,40.80 5219.54,2285.36,42.01 5217.39,2286.57,42.34 5207.62,2292.06,43.90"/>
    </edge>
    <edge id="1346#2" from="3487" to="13396" priority="3" type="highway.residential" shape="5200.16,2294.41,43.90 5192.91,2300.57,44.24 5185.54,2307.93,45.90 5182.15,2314.81,46.60 5179.77,2324.51,47.60 5180.34,2340.11,49.10 5185.38,2355.07,50.20 5192.93,2366.12,51.40 5200.64,2378.07,50.90 5200.48,2386.60,52.90 5198.64,2391.42,53.25 5197.88,2393.41,53.51 5194.84,2399.56,54.32 5183.63,2405.32,54.80">
        <lane id="1346#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="117.04" shape="5195.56,2300.42,43.90 5194.00,2301.75,44.24 5186.86,2308.87,45.90 5183.66,2315.36,46.60 5181.38,2324.67,47.60 5181.93,2339.82,49.10 5186.83,2354.35,50.20 5194.26,2365.23,51.40 5202.25,2377.61,50.90 5202.07,2386.91,52.90 5200.13,2391.99,53.25 5199.35,2394.05,53.51 5196.04,2400.74,54.32 5192.00,2402.82,54.80"/>
    </edge>
    <edge id="1362#0" from="14" to="2553" priority="10" type="highway.tertiary" shape="5422.33,2608.00,17.90 5427.67,2633.86,18.70 5447.45,2690.31,19.30 5454.04,2705.86,19.10">
        <lane id="1362#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.34" shape="5422.78,2602.26,17.73 5429.22,2633.43,18.70 5448.94,2689.73,19.30 5455.51,2705.24,19.10"/>
    </edge>
    <edge id="1363#0" from="2553" to="21139" priority="10" type="highway.tertiary" spreadType="center" shape="5454.04,2705.86,19.10 5443.23,2690.03,19.30 5420.89,2630.26,16.20 5411.09,2591.90,15.10 5409.65,2582.09,15.70 5407.04,2564.74,12.80 5405.32,2541.82,12.20 5405.94,2508.78,11.70 5408.04,2486.08,32.75 5413.98,2419.67,11.60 5414.74,2411.75,10.99 5415.10,2407.96,10.47 5416.32,2396.14,9.90">
        <lane id="1363#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="323.24" shape="5453.92,2705.68,19.10 5443.23,2690.03,19.30 5420.89,2630.26,16.20 5411.09,2591.90,15.10 5409.65,2582.09,15.70 5407.04,2564.74,12.80 5405.32,2541.82,12.20 5405.94,2508.78,11.70 5408.04,2486.08,32.75 5413.98,2419.67,11.60 5414.74,2411.75,10.99 5415.10,2407.96,10.47 5415.53,2403.79,9.90"/>
    </edge>
    <edge id="1363#3" from="21139" to="19837" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="1363#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.00" shape="5416.38,2394.29,9.87 5417.04,2374.30,9.52"/>
    </edge>
    <edge id="1363#4" from="19837" to="10712" priority="10" type="highway.tertiary" spreadType="center" shape="5417.27,2367.50,9.40 5418.95,2316.55,10.70 5421.97,2286.05,10.70">
        <lane id="1363#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.41" shape="5417.57,2358.27,9.40 5418.95,2316.55,10.70 5421.97,2286.05,10.70"/>
    </edge>
    <edge id="1373" from="21586" to="26023" priority="3" type="highway.residential">
        <lane id="1373_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="54.77" shape="5445.01,2599.23,7.40 5463.37,2650.70,11.00"/>
    </edge>
    <edge id="1376#1" from="cluster_10266_13918" to="23413" priority="3" type="highway.residential" shape="5193.44,2168.91,43.25 5180.40,2155.55,43.90">
        <lane id="1376#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.48" shape="5186.98,2164.58,42.58 5183.99,2161.52,43.90"/>
    </edge>
    <edge id="1376#2" from="23413" to="cluster_23464_7796" priority="3" type="highway.residential" shape="5180.40,2155.55,43.90 5172.16,2147.25,44.35 5170.95,2145.62,44.58 5130.68,2091.53,47.40">
        <lane id="1376#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.77" shape="5173.82,2151.20,43.90 5170.94,2148.30,44.35 5169.67,2146.58,44.58 5133.56,2098.08,46.90"/>
    </edge>
    <edge id="1382#0" from="21293" to="15257" priority="3" type="highway.residential" shape="5336.46,2584.59,44.30 5308.86,2500.15,44.20 5305.57,2492.38,43.60 5300.86,2480.40,42.80 5301.24,2472.15,42.40 5313.43,2459.61,42.30">
        <lane id="1382#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="127.87" shape="5334.94,2585.09,44.30 5307.36,2500.71,44.20 5304.09,2492.98,43.60 5299.25,2480.67,42.80 5299.67,2471.47,42.40 5305.40,2465.58,42.35"/>
    </edge>
    <edge id="1383" from="6059" to="13445" priority="3" type="highway.residential" spreadType="center" shape="5436.20,2291.39,17.60 5438.61,2315.95,11.71 5439.64,2326.42,9.20 5439.90,2345.90,8.60">
        <lane id="1383_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.36" shape="5436.20,2291.39,17.60 5438.61,2315.95,11.71 5439.64,2326.42,9.20 5439.83,2340.59,8.76"/>
    </edge>
    <edge id="1388#0" from="10806" to="4484" priority="3" type="highway.residential" shape="5278.13,2276.82,34.80 5288.05,2271.45,34.34 5295.04,2269.73,33.40 5297.45,2269.75,34.30 5302.88,2269.94,33.10 5317.82,2274.03,31.90 5327.60,2274.80,31.30 5337.45,2273.86,31.10 5349.81,2268.92,29.10 5361.73,2259.40,29.00 5366.56,2253.02,29.10 5371.93,2244.40,29.60 5376.33,2233.65,29.60 5377.63,2228.24,30.00 5381.30,2211.72,30.40 5381.71,2202.57,31.60 5379.30,2185.11,33.90 5377.71,2171.89,34.10">
        <lane id="1388#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="168.70" shape="5284.15,2271.74,34.80 5287.47,2269.95,34.34 5294.85,2268.13,33.40 5297.48,2268.15,34.30 5303.12,2268.35,33.10 5318.10,2272.45,31.90 5327.59,2273.19,31.30 5337.07,2272.29,31.10 5349.00,2267.52,29.10 5360.58,2258.27,29.00 5365.24,2252.11,29.10 5370.50,2243.67,29.60 5374.80,2233.16,29.60 5376.07,2227.88,30.00 5379.71,2211.51,30.40 5380.11,2202.64,31.60 5377.71,2185.31,33.90 5376.71,2177.01,34.03"/>
    </edge>
    <edge id="1388#3" from="4484" to="19808" priority="3" type="highway.residential" shape="5377.71,2171.89,34.10 5382.14,2160.23,34.30 5382.47,2151.38,34.30 5378.97,2142.03,34.00 5361.25,2113.09,32.90 5360.47,2112.05,33.90 5345.15,2090.84,33.50 5334.51,2077.31,33.70 5327.30,2070.83,33.90 5319.32,2059.41,33.70 5310.69,2049.93,33.60 5301.75,2040.38,33.50 5282.99,2026.85,33.40 5258.39,2011.66,32.80">
        <lane id="1388#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="200.25" shape="5379.56,2162.53,34.25 5380.55,2159.91,34.30 5380.86,2151.64,34.30 5377.53,2142.73,34.00 5359.92,2113.99,32.90 5359.18,2113.00,33.90 5343.87,2091.80,33.50 5333.34,2078.41,33.70 5326.09,2071.90,33.90 5318.07,2060.41,33.70 5309.51,2051.02,33.60 5300.69,2041.59,33.50 5282.10,2028.18,33.40 5257.55,2013.02,32.80"/>
    </edge>
    <edge id="1392#0" from="19837" to="12952" priority="3" type="highway.residential" shape="5417.27,2367.50,9.40 5406.46,2362.60,9.40 5404.38,2357.18,10.00 5401.15,2350.57,9.40 5394.89,2342.52,11.70 5385.63,2333.41,13.30 5379.28,2320.93,13.40 5378.10,2317.11,13.80 5378.18,2310.19,14.20 5378.89,2306.33,14.20 5384.12,2299.23,15.50 5400.81,2275.21,16.70 5411.45,2263.48,18.30 5412.31,2258.81,18.70 5411.53,2253.86,18.90 5407.36,2249.06,18.90 5402.83,2247.39,19.00 5399.88,2248.21,19.30 5397.13,2248.92,19.50 5392.78,2253.86,19.70 5384.12,2274.65,21.00 5368.98,2297.15,23.70 5365.38,2318.67,25.00 5364.36,2325.16,25.40 5357.29,2340.33,27.00 5352.66,2344.09,27.60 5340.83,2349.38,28.10">
        <lane id="1392#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="264.69" shape="5410.18,2366.04,9.40 5405.20,2363.79,9.40 5402.91,2357.82,10.00 5399.79,2351.42,9.40 5393.69,2343.59,11.70 5384.32,2334.37,13.30 5377.79,2321.53,13.40 5376.50,2317.34,13.80 5376.58,2310.03,14.20 5377.38,2305.68,14.20 5382.82,2298.30,15.50 5399.56,2274.21,16.70 5409.96,2262.74,18.30 5410.69,2258.79,18.70 5410.02,2254.56,18.90 5406.42,2250.42,18.90 5402.76,2249.07,19.00 5400.29,2249.76,19.30 5398.01,2250.35,19.50 5394.16,2254.72,19.70 5385.54,2275.41,21.00 5370.50,2297.76,23.70 5366.96,2318.93,25.00 5365.91,2325.63,25.40 5358.58,2341.34,27.00 5353.51,2345.46,27.60 5346.95,2348.40,28.10"/>
    </edge>
    <edge id="1392#3" from="12952" to="10806" priority="3" type="highway.residential" shape="5340.83,2349.38,28.10 5328.13,2342.81,29.19 5324.96,2339.52,29.71 5322.15,2336.62,29.90 5316.11,2327.39,30.60 5278.13,2276.82,34.80">
        <lane id="1392#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="85.60" shape="5335.77,2348.56,28.10 5327.16,2344.11,29.19 5323.81,2340.63,29.71 5320.89,2337.62,29.90 5314.80,2328.31,30.60 5281.48,2283.95,34.80"/>
    </edge>
    <edge id="1392#4" from="10806" to="5074" priority="3" type="highway.residential" shape="5278.13,2276.82,34.80 5265.31,2260.57,37.95 5263.80,2258.66,38.50 5248.43,2241.66,38.50">
        <lane id="1392#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.31" shape="5272.73,2272.56,34.80 5264.05,2261.56,37.95 5262.58,2259.69,38.50 5254.86,2251.15,38.50"/>
    </edge>
    <edge id="1392#5" from="5074" to="11071" priority="3" type="highway.residential" shape="5248.43,2241.66,38.50 5240.50,2230.83,39.87 5237.37,2227.22,40.66 5230.68,2219.51,42.50 5220.89,2203.53,42.70 5217.96,2193.83,42.80">
        <lane id="1392#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.22" shape="5244.07,2238.41,38.50 5239.25,2231.83,39.87 5236.16,2228.27,40.66 5229.38,2220.46,42.50 5219.42,2204.19,42.70 5218.96,2202.67,42.72"/>
    </edge>
    <edge id="1401" from="9257" to="20835" priority="10" type="highway.tertiary" spreadType="center" shape="5051.65,2394.40,62.70 5061.60,2398.37,63.00 5070.65,2413.34,63.80">
        <lane id="1401_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.46" shape="5053.96,2395.32,62.77 5061.60,2398.37,63.00 5068.44,2409.68,63.60"/>
    </edge>
    <edge id="1402" from="14365" to="9257" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="1402_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.46" shape="5046.17,2398.79,66.20 5049.44,2396.17,62.70"/>
    </edge>
    <edge id="1414" from="24688" to="2353" priority="3" type="highway.residential" shape="5054.95,2612.06,88.40 5068.53,2599.89,86.57 5071.32,2597.39,85.93 5073.63,2595.32,85.38 5081.20,2589.34,84.70">
        <lane id="1414_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.93" shape="5059.45,2605.88,88.40 5067.46,2598.70,86.57 5070.25,2596.20,85.93 5072.60,2594.10,85.38 5075.70,2591.65,84.70"/>
    </edge>
    <edge id="1416#0" from="5889" to="20827" priority="3" type="highway.residential" shape="4758.77,2372.60,108.20 4765.63,2381.20,107.90 4772.92,2388.78,107.90 4785.99,2401.33,107.70 4803.42,2422.57,108.10 4818.19,2436.30,108.40 4824.18,2443.97,108.40 4825.58,2447.97,108.60 4825.47,2449.08,108.60 4824.33,2460.69,109.20 4836.67,2484.83,109.20 4839.07,2491.37,109.10 4843.00,2502.40,109.00 4847.38,2508.58,108.30">
        <lane id="1416#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="160.39" shape="4764.48,2377.19,108.00 4766.83,2380.14,107.90 4774.05,2387.65,107.90 4787.17,2400.24,107.70 4804.59,2421.47,108.10 4819.37,2435.21,108.40 4825.60,2443.19,108.40 4827.21,2447.78,108.60 4827.06,2449.24,108.60 4825.97,2460.38,109.20 4838.14,2484.19,109.20 4840.57,2490.83,109.10 4844.43,2501.65,109.00 4848.69,2507.65,108.30"/>
    </edge>
    <edge id="1419" from="7021" to="11807" priority="3" type="highway.residential" shape="5103.84,2439.15,66.30 5100.56,2444.14,67.11 5088.42,2459.99,74.60 5067.70,2487.10,74.60 5072.24,2495.48,71.40 5073.10,2501.63,70.70">
        <lane id="1419_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.71" shape="5103.09,2443.21,66.30 5101.87,2445.07,67.11 5089.69,2460.96,74.60 5069.60,2487.25,74.60 5073.78,2494.97,71.40 5074.68,2501.41,70.70"/>
    </edge>
    <edge id="1424#2" from="cluster_136_17440" to="15780" priority="3" type="highway.residential" shape="4907.28,2392.11,85.00 4919.57,2383.47,82.60">
        <lane id="1424#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" shape="4912.08,2386.78,83.82 4912.10,2386.77,83.82"/>
    </edge>
    <edge id="1424#3" from="15780" to="15875" priority="3" type="highway.residential" shape="4919.57,2383.47,82.60 4926.15,2376.36,82.20 4933.43,2370.49,80.77 4937.68,2367.07,80.40 4944.99,2361.61,80.00 4947.36,2357.22,80.00 4946.00,2349.60,78.60 4937.76,2336.08,77.50 4919.87,2312.87,75.90 4902.35,2290.44,75.40">
        <lane id="1424#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="103.88" shape="4923.18,2377.22,82.60 4925.05,2375.19,82.20 4932.43,2369.24,80.77 4936.70,2365.81,80.40 4943.75,2360.54,80.00 4945.69,2356.95,80.00 4944.48,2350.18,78.60 4936.44,2336.99,77.50 4918.61,2313.85,75.90 4905.46,2297.02,75.52"/>
    </edge>
    <edge id="1425" from="11399" to="20835" priority="3" type="highway.residential" shape="5042.13,2449.64,69.10 5052.81,2437.10,67.00 5064.95,2421.15,65.40 5067.91,2417.62,64.00 5070.65,2413.34,63.80">
        <lane id="1425_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.00" shape="5040.91,2448.60,69.10 5051.56,2436.10,67.00 5063.70,2420.15,65.40 5066.62,2416.67,64.00 5067.47,2415.34,63.94"/>
    </edge>
    <edge id="1427#0" from="cluster_10266_13918" to="21620" priority="3" type="highway.residential" shape="5193.44,2168.91,43.25 5125.95,2220.59,48.00">
        <lane id="1427#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.59" shape="5188.37,2174.81,42.58 5135.68,2215.16,48.00"/>
    </edge>
    <edge id="1427#1" from="21620" to="11281" priority="3" type="highway.residential" shape="5125.95,2220.59,48.00 5109.26,2233.27,49.77 5107.27,2234.79,50.06 5081.01,2254.84,53.50 5071.34,2262.29,54.00">
        <lane id="1427#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.45" shape="5122.57,2225.17,48.00 5110.23,2234.54,49.77 5108.24,2236.06,50.06 5081.98,2256.11,53.50 5078.74,2258.61,54.00"/>
    </edge>
    <edge id="1436" from="cluster_1364_5551" to="19637" priority="3" type="highway.residential" shape="4766.53,2503.94,123.60 4783.29,2495.85,121.29 4785.98,2494.55,120.50 4789.46,2499.51,121.10">
        <lane id="1436_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.23" shape="4774.44,2498.34,123.70 4782.59,2494.41,121.29 4786.51,2492.52,120.50 4790.77,2498.59,121.10"/>
    </edge>
    <edge id="1438" from="18700" to="14035" priority="3" type="highway.residential" shape="4443.72,2402.20,158.40 4463.83,2400.29,159.80 4488.58,2390.91,160.60 4504.68,2387.59,161.40 4554.89,2400.77,162.50">
        <lane id="1438_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="112.02" shape="4447.21,2400.26,158.66 4463.46,2398.72,159.80 4488.13,2389.37,160.60 4504.72,2385.95,161.40 4555.30,2399.22,162.50"/>
    </edge>
    <edge id="1439" from="18739" to="7351" priority="3" type="highway.residential" shape="4470.32,2280.01,130.50 4463.36,2286.05,130.29 4452.34,2291.89,129.54 4447.94,2294.22,129.80 4441.84,2299.70,130.30 4436.41,2306.32,131.40 4434.91,2311.65,131.40 4431.37,2329.86,131.60 4427.01,2334.59,131.40 4424.00,2354.57,132.70">
        <lane id="1439_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="87.82" shape="4467.32,2284.73,130.38 4464.27,2287.38,130.29 4453.09,2293.30,129.54 4448.86,2295.54,129.80 4443.00,2300.81,130.30 4437.86,2307.08,131.40 4436.47,2312.02,131.40 4432.85,2330.61,131.60 4428.52,2335.31,131.40 4425.58,2354.81,132.70"/>
    </edge>
    <edge id="1441" from="11683" to="7416" priority="3" type="highway.residential" shape="4679.52,2453.37,133.00 4675.74,2463.08,133.42 4677.11,2465.02,133.69 4678.83,2467.46,133.80 4690.97,2472.98,136.90 4700.79,2483.17,137.50 4707.31,2491.04,137.60 4708.45,2498.53,137.60 4703.02,2502.12,137.80 4696.06,2499.91,137.90">
        <lane id="1441_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="69.56" shape="4677.97,2461.77,133.00 4677.54,2462.86,133.42 4678.42,2464.10,133.69 4679.89,2466.18,133.80 4691.91,2471.65,136.90 4701.98,2482.10,137.50 4708.83,2490.36,137.60 4710.19,2499.30,137.60 4703.26,2503.88,137.80 4695.58,2501.43,137.90"/>
    </edge>
    <edge id="1443#0" from="4731" to="9337" priority="3" type="highway.residential" shape="4789.50,2286.22,90.20 4795.08,2290.28,90.20 4799.63,2293.55,90.20 4840.81,2337.16,87.10">
        <lane id="1443#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="62.51" shape="4793.27,2286.98,90.20 4796.02,2288.98,90.20 4800.69,2292.34,90.20 4837.26,2331.07,87.10"/>
    </edge>
    <edge id="1443#2" from="9337" to="cluster_136_17440" priority="3" type="highway.residential" shape="4840.81,2337.16,87.10 4866.71,2364.39,85.30 4873.19,2369.21,85.30 4880.82,2373.45,85.30 4902.03,2390.09,85.10">
        <lane id="1443#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="65.86" shape="4847.20,2341.55,87.10 4867.77,2363.19,85.30 4874.06,2367.86,85.30 4881.71,2372.11,85.30 4896.94,2384.06,85.16"/>
    </edge>
    <edge id="1448" from="cluster_12458_18735" to="15780" priority="3" type="highway.residential" shape="4853.04,2327.92,84.80 4919.57,2383.47,82.60">
        <lane id="1448_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="70.41" shape="4860.27,2331.88,83.30 4914.32,2377.00,82.67"/>
    </edge>
    <edge id="1450" from="24688" to="22465" priority="3" type="highway.residential">
        <lane id="1450_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.68" shape="5061.47,2616.04,88.40 5081.51,2635.05,90.25"/>
    </edge>
    <edge id="1451" from="5963" to="10562" priority="3" type="highway.residential">
        <lane id="1451_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="84.42" shape="4928.74,2270.92,72.59 4978.82,2338.87,71.50"/>
    </edge>
    <edge id="1453#0" from="17518" to="7562" priority="11" type="highway.secondary" shape="4585.30,2103.97,73.00 4592.29,2106.25,73.50 4599.30,2107.62,74.10 4604.64,2107.92,74.40 4611.40,2107.21,74.70 4616.11,2105.76,74.90 4626.32,2101.59,75.30">
        <lane id="1453#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.63" shape="4587.95,2103.15,73.16 4592.69,2104.70,73.50 4599.50,2106.03,74.10 4604.60,2106.32,74.40 4611.08,2105.64,74.70 4615.57,2104.25,74.90 4620.49,2102.24,75.30"/>
    </edge>
    <edge id="1453#1" from="7562" to="19418" priority="11" type="highway.secondary" shape="4626.32,2101.59,75.30 4639.17,2100.62,75.70 4651.59,2101.79,76.40 4657.28,2102.76,76.40 4663.05,2104.84,76.60 4673.30,2109.18,76.60 4793.26,2160.80,77.40 4822.02,2171.27,77.30">
        <lane id="1453#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="193.10" shape="4634.55,2099.36,75.30 4639.18,2099.01,75.70 4651.80,2100.20,76.40 4657.69,2101.21,76.40 4663.63,2103.35,76.60 4673.93,2107.71,76.60 4793.85,2159.31,77.40 4814.25,2166.74,77.33"/>
    </edge>
    <edge id="1453#3" from="19418" to="13441" priority="11" type="highway.secondary" shape="4822.02,2171.27,77.30 4833.84,2176.15,76.74 4842.58,2180.18,75.40 4858.42,2187.48,75.40">
        <lane id="1453#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.43" shape="4830.76,2173.15,77.30 4834.48,2174.68,76.74 4843.25,2178.73,75.40 4855.62,2184.43,75.40"/>
    </edge>
    <edge id="1453#4" from="13441" to="26241" priority="11" type="highway.secondary" shape="4858.42,2187.48,75.40 4880.56,2196.84,73.90 4891.67,2200.81,73.90 4931.21,2218.39,70.90 4941.33,2223.55,70.80">
        <lane id="1453#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="76.47" shape="4864.08,2188.13,75.40 4881.14,2195.35,73.90 4892.27,2199.32,73.90 4931.90,2216.95,70.90 4934.21,2218.12,70.88"/>
    </edge>
    <edge id="1453#5" from="26241" to="1046" priority="11" type="highway.secondary" shape="4941.33,2223.55,70.80 4954.22,2230.58,70.00 4961.61,2235.98,69.20 4967.19,2239.19,67.60">
        <lane id="1453#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.83" shape="4947.54,2225.11,70.80 4955.08,2229.23,70.00 4962.48,2234.64,69.20 4967.52,2237.54,67.74"/>
    </edge>
    <edge id="1456#0" from="cluster_5604_5747" to="11281" priority="11" type="highway.secondary" shape="5080.21,2281.47,55.80 5071.34,2262.29,54.00">
        <lane id="1456#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.56" shape="5076.62,2277.53,55.15 5072.64,2268.91,54.00"/>
    </edge>
    <edge id="1456#1" from="11281" to="cluster_15970_16747" priority="11" type="highway.secondary" shape="5071.34,2262.29,54.00 5059.21,2234.24,54.50 5057.14,2229.38,53.40 5043.78,2203.72,54.60">
        <lane id="1456#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.97" shape="5066.65,2255.48,54.13 5057.74,2234.87,54.50 5055.69,2230.06,53.40 5045.47,2210.43,54.70"/>
    </edge>
    <edge id="1457" from="1046" to="13459" priority="11" type="highway.secondary" spreadType="center" shape="4967.93,2237.77,67.60 4986.09,2248.98,67.00 5013.47,2286.80,62.70 5019.00,2295.35,62.58 5022.79,2301.21,61.85 5033.75,2314.67,60.60">
        <lane id="1457_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="97.52" shape="4967.93,2237.77,67.60 4986.09,2248.98,67.00 5013.47,2286.80,62.70 5019.00,2295.35,62.58 5022.79,2301.21,61.85 5030.38,2310.53,60.60"/>
    </edge>
    <edge id="1458" from="13459" to="cluster_5604_5747" priority="11" type="highway.secondary" spreadType="center" shape="5033.75,2314.67,60.60 5055.94,2298.30,57.67 5059.99,2295.32,57.00 5080.21,2281.47,55.80">
        <lane id="1458_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.74" shape="5038.05,2311.50,60.60 5055.94,2298.30,57.67 5059.99,2295.32,57.00 5074.13,2285.64,55.15"/>
    </edge>
    <edge id="1459#0" from="13459" to="11141" priority="10" type="highway.tertiary" spreadType="center" shape="5033.75,2314.67,60.60 5046.94,2340.36,62.10 5053.48,2355.09,62.20 5056.51,2361.16,62.60 5052.20,2367.58,62.60">
        <lane id="1459#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.97" shape="5036.11,2319.27,60.60 5046.94,2340.36,62.10 5053.48,2355.09,62.20 5056.51,2361.16,62.60 5055.78,2362.24,62.60"/>
    </edge>
    <edge id="1463#0" from="23923" to="11178" priority="10" type="highway.tertiary">
        <lane id="1463#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.31" shape="4738.00,2251.69,93.20 4748.13,2242.58,88.80"/>
    </edge>
    <edge id="1463#1" from="11178" to="19265" priority="10" type="highway.tertiary" shape="4753.41,2239.99,88.80 4763.59,2231.31,86.20 4776.95,2219.77,85.20">
        <lane id="1463#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.00" shape="4756.65,2235.13,88.80 4762.55,2230.10,86.20 4769.19,2224.36,85.20"/>
    </edge>
    <edge id="1463#2" from="19265" to="9441" priority="10" type="highway.tertiary">
        <lane id="1463#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.75" shape="4779.97,2213.86,85.20 4792.08,2199.96,81.80"/>
    </edge>
    <edge id="1463#3" from="9441" to="19418" priority="10" type="highway.tertiary" shape="4798.81,2194.67,81.80 4806.52,2187.78,80.41 4809.77,2184.32,78.87 4822.02,2171.27,77.30">
        <lane id="1463#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.57" shape="4802.24,2189.46,81.80 4805.40,2186.63,80.41 4808.60,2183.22,78.87 4814.80,2176.63,77.30"/>
    </edge>
    <edge id="1467#0" from="19265" to="13499" priority="3" type="highway.residential" shape="4776.95,2219.77,85.20 4731.60,2197.92,88.50 4691.14,2181.01,90.60 4629.72,2154.76,93.80 4620.92,2152.41,93.80 4600.70,2163.46,94.30 4583.17,2172.89,94.80 4573.53,2178.12,95.10 4536.60,2186.81,95.30">
        <lane id="1467#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="244.34" shape="4768.26,2217.36,85.20 4730.94,2199.38,88.50 4690.52,2182.48,90.60 4629.20,2156.28,93.80 4621.13,2154.12,93.80 4601.46,2164.87,94.30 4583.93,2174.30,94.80 4574.10,2179.63,95.10 4544.62,2186.57,95.26"/>
    </edge>
    <edge id="1470#2" from="4731" to="11178" priority="10" type="highway.tertiary" spreadType="center" shape="4789.50,2286.22,90.20 4789.05,2279.41,90.50 4766.87,2256.41,89.00 4760.75,2248.36,88.90 4758.83,2246.26,88.80 4753.41,2239.99,88.80">
        <lane id="1470#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.50" shape="4789.21,2281.90,90.39 4789.05,2279.41,90.50 4766.87,2256.41,89.00 4760.75,2248.36,88.90 4758.83,2246.26,88.80 4758.14,2245.46,88.80"/>
    </edge>
    <edge id="1473" from="20957" to="21911" priority="3" type="highway.residential" shape="4896.93,2283.72,74.80 4890.45,2273.39,74.20 4875.60,2253.35,73.10 4865.12,2237.91,76.30 4861.62,2232.75,76.20 4858.24,2227.79,77.80 4852.31,2224.83,77.80">
        <lane id="1473_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="70.14" shape="4895.57,2284.57,74.80 4889.13,2274.29,74.20 4874.29,2254.28,73.10 4863.80,2238.81,76.30 4860.30,2233.65,76.20 4857.15,2229.04,77.80 4855.32,2228.12,77.80"/>
    </edge>
    <edge id="1474#1" from="22734" to="21911" priority="10" type="highway.tertiary" spreadType="center" shape="4841.77,2263.32,80.80 4844.18,2261.69,80.75 4845.45,2260.23,80.67 4846.35,2257.48,80.55 4847.73,2253.25,80.00 4848.20,2250.20,79.80 4849.51,2241.95,79.25 4850.10,2238.22,78.79 4852.31,2224.83,77.80">
        <lane id="1474#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.80" shape="4843.41,2262.21,80.77 4844.18,2261.69,80.75 4845.45,2260.23,80.67 4846.35,2257.48,80.55 4847.73,2253.25,80.00 4848.20,2250.20,79.80 4849.51,2241.95,79.25 4850.10,2238.22,78.79 4851.44,2230.10,77.80"/>
    </edge>
    <edge id="1474#3" from="21911" to="13441" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="1474#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.87" shape="4853.01,2220.53,77.80 4857.33,2194.12,75.40"/>
    </edge>
    <edge id="1476" from="22734" to="cluster_12458_18735" priority="3" type="highway.residential" shape="4841.77,2263.32,80.80 4836.74,2270.20,81.08 4833.10,2273.42,81.80 4831.87,2279.33,82.20 4833.62,2282.87,82.50 4860.45,2322.36,81.80">
        <lane id="1476_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.86" shape="4839.57,2269.04,80.99 4837.93,2271.28,81.08 4834.56,2274.27,81.80 4833.55,2279.12,82.20 4835.01,2282.06,82.50 4857.62,2315.35,81.91"/>
    </edge>
    <edge id="1478" from="cluster_15970_16747" to="16315" priority="3" type="highway.residential" shape="5038.29,2192.00,54.80 5023.24,2190.42,55.40 5002.58,2187.67,58.20 4988.40,2188.43,59.50 4975.61,2192.91,61.00 4960.66,2198.03,62.70 4944.32,2206.08,66.40">
        <lane id="1478_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="87.99" shape="5028.48,2192.58,54.70 5023.05,2192.01,55.40 5002.52,2189.28,58.20 4988.71,2190.02,59.50 4976.13,2194.42,61.00 4961.28,2199.51,62.70 4945.03,2207.52,66.40"/>
    </edge>
    <edge id="1481" from="13396" to="11141" priority="11" type="highway.secondary" spreadType="center" shape="5183.63,2405.32,54.80 5169.20,2409.31,54.90 5161.31,2410.90,54.90 5111.05,2418.38,57.90 5096.44,2416.07,58.60 5086.93,2410.88,59.60 5079.16,2404.85,60.30 5065.52,2386.91,60.79 5062.58,2383.04,61.31 5052.20,2367.58,62.60">
        <lane id="1481_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="139.17" shape="5174.06,2407.97,54.87 5169.20,2409.31,54.90 5161.31,2410.90,54.90 5111.05,2418.38,57.90 5096.44,2416.07,58.60 5086.93,2410.88,59.60 5079.16,2404.85,60.30 5065.52,2386.91,60.79 5062.58,2383.04,61.31 5055.82,2372.97,62.60"/>
    </edge>
    <edge id="1482" from="19265" to="22734" priority="10" type="highway.tertiary" spreadType="center" shape="4776.95,2219.77,85.20 4801.96,2239.14,83.50 4826.34,2258.05,82.00 4833.36,2263.44,80.91 4841.77,2263.32,80.80">
        <lane id="1482_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="65.90" shape="4782.72,2224.24,85.20 4801.96,2239.14,83.50 4826.34,2258.05,82.00 4833.36,2263.44,80.91 4835.06,2263.42,80.89"/>
    </edge>
    <edge id="1484" from="932" to="5800" priority="3" type="highway.residential" shape="4998.48,2105.08,55.30 5012.62,2101.21,55.10 5058.73,2082.51,51.90 5081.50,2076.08,50.50">
        <lane id="1484_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.24" shape="5005.32,2101.55,55.20 5012.11,2099.69,55.10 5058.21,2080.99,51.90 5073.89,2076.57,50.50"/>
    </edge>
    <edge id="1588" from="11131" to="5400" priority="3" type="highway.residential" spreadType="center" shape="4716.04,1420.31,11.90 4716.77,1374.05,12.60 4719.16,1365.85,13.20 4724.98,1356.49,12.90">
        <lane id="1588_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.79" shape="4716.15,1413.25,12.01 4716.77,1374.05,12.60 4719.16,1365.85,13.20 4724.98,1356.49,12.90"/>
    </edge>
    <edge id="1590" from="1575" to="422" priority="11" type="highway.secondary" spreadType="center" shape="4602.44,1969.43,72.10 4583.23,1988.32,71.30">
        <lane id="1590_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.68" shape="4602.24,1969.62,72.09 4583.23,1988.32,71.30"/>
    </edge>
    <edge id="1593" from="5975" to="13180" priority="3" type="highway.residential" shape="5066.04,1923.67,2.90 5103.63,1927.67,4.20 5141.05,1933.48,6.90 5171.59,1941.10,7.20 5251.95,1970.75,8.90 5261.17,1975.68,6.90">
        <lane id="1593_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="196.98" shape="5073.40,1922.84,2.90 5103.84,1926.08,4.20 5141.37,1931.91,6.90 5172.06,1939.57,7.20 5252.61,1969.29,8.90 5261.92,1974.27,6.90"/>
    </edge>
    <edge id="1595" from="16760" to="12461" priority="3" type="highway.residential" spreadType="center" shape="4973.72,1417.18,1.70 4974.97,1424.51,1.90 4977.81,1443.54,2.40">
        <lane id="1595_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.88" shape="4973.72,1417.18,1.70 4974.97,1424.51,1.90 4976.81,1436.81,2.22"/>
    </edge>
    <edge id="1599#0" from="23636" to="16925" priority="3" type="highway.residential" shape="4506.70,1527.88,15.60 4550.59,1536.91,12.60 4555.46,1537.85,11.80 4594.51,1546.53,8.50">
        <lane id="1599#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="79.29" shape="4510.19,1526.96,15.60 4550.91,1535.34,12.60 4555.79,1536.28,11.80 4587.42,1543.31,8.50"/>
    </edge>
    <edge id="1600#0" from="7562" to="13054" priority="3" type="highway.residential" shape="4626.32,2101.59,75.30 4628.75,2091.27,74.85 4630.94,2085.93,73.70 4632.31,2082.58,73.20 4636.97,2075.22,72.90 4644.12,2067.67,71.70 4652.79,2060.29,70.50 4662.35,2055.57,69.60 4668.77,2052.88,69.10 4676.36,2051.21,68.80 4688.14,2050.62,67.80 4744.87,2054.47,63.60 4760.97,2055.28,62.80 4825.88,2060.02,62.20 4851.07,2061.63,60.40 4863.76,2065.09,62.10 4873.54,2069.87,62.20">
        <lane id="1600#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="263.69" shape="4626.68,2093.08,75.30 4627.22,2090.78,74.85 4629.46,2085.32,73.70 4630.88,2081.84,73.20 4635.70,2074.23,72.90 4643.02,2066.51,71.70 4651.90,2058.94,70.50 4661.69,2054.11,69.60 4668.29,2051.35,69.10 4676.15,2049.62,68.80 4688.15,2049.02,67.80 4744.96,2052.87,63.60 4761.07,2053.68,62.80 4825.99,2058.42,62.20 4851.33,2060.04,60.40 4864.33,2063.59,62.10 4868.30,2065.53,62.14"/>
    </edge>
    <edge id="1600#2" from="13054" to="21592" priority="3" type="highway.residential" shape="4873.54,2069.87,62.20 4882.25,2067.10,62.00 4899.40,2069.83,61.50 4916.38,2079.77,61.00">
        <lane id="1600#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.77" shape="4878.02,2066.77,62.09 4882.13,2065.46,62.00 4899.95,2068.30,61.50 4911.51,2075.06,61.16"/>
    </edge>
    <edge id="1600#3" from="21592" to="932" priority="3" type="highway.residential" shape="4916.38,2079.77,61.00 4938.43,2098.36,59.10 4955.44,2106.01,58.50 4969.47,2108.03,57.61 4972.78,2108.51,57.24 4998.48,2105.08,55.30">
        <lane id="1600#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="74.24" shape="4923.02,2083.28,61.00 4939.29,2096.99,59.10 4955.89,2104.46,58.50 4969.70,2106.45,57.61 4972.79,2106.89,57.24 4990.07,2104.59,55.30"/>
    </edge>
    <edge id="1601" from="11131" to="13018" priority="3" type="highway.residential" shape="4716.04,1420.31,11.90 4673.98,1423.58,12.30 4630.51,1424.04,16.90">
        <lane id="1601_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.96" shape="4708.68,1422.49,11.97 4674.05,1425.18,12.30 4636.11,1425.58,16.90"/>
    </edge>
    <edge id="1604" from="8342" to="3391" priority="3" type="highway.residential" spreadType="center" shape="5145.58,1993.68,39.10 5167.18,1994.95,39.90 5204.43,2004.49,39.90 5219.06,2011.10,39.90 5229.62,2018.33,40.30 5244.25,2031.57,40.30 5250.63,2040.41,40.90 5256.10,2051.83,41.20 5258.53,2062.77,41.40 5258.57,2079.40,41.60 5257.40,2089.01,41.60 5248.55,2118.05,41.60 5247.35,2126.16,41.60 5246.64,2133.52,41.60">
        <lane id="1604_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="196.64" shape="5159.52,1994.50,39.10 5167.18,1994.95,39.90 5204.43,2004.49,39.90 5219.06,2011.10,39.90 5229.62,2018.33,40.30 5244.25,2031.57,40.30 5250.63,2040.41,40.90 5256.10,2051.83,41.20 5258.53,2062.77,41.40 5258.57,2079.40,41.60 5257.40,2089.01,41.60 5248.55,2118.05,41.60 5247.35,2126.16,41.60 5247.14,2128.37,41.60"/>
    </edge>
    <edge id="1609#0" from="8342" to="cluster_23464_7796" priority="11" type="highway.secondary" shape="5145.58,1993.68,39.10 5168.34,2004.50,39.60 5179.10,2014.32,40.20 5181.92,2019.82,40.30 5183.50,2026.11,41.10 5183.96,2034.90,42.10 5182.33,2042.54,43.00 5172.77,2059.40,45.10 5148.97,2077.43,46.40">
        <lane id="1609#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.80" shape="5158.60,1998.10,39.10 5169.24,2003.16,39.60 5180.39,2013.33,40.20 5183.43,2019.25,40.30 5185.09,2025.87,41.10 5185.57,2035.03,42.10 5183.84,2043.11,43.00 5174.00,2060.48,45.10 5155.11,2074.78,46.90"/>
    </edge>
    <edge id="1609#2" from="cluster_23464_7796" to="24825" priority="11" type="highway.secondary" shape="5130.68,2091.53,47.40 5117.02,2099.47,47.40 5104.78,2109.71,49.70">
        <lane id="1609#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.59" shape="5125.56,2096.36,47.40 5117.94,2100.78,47.40 5111.44,2106.22,49.70"/>
    </edge>
    <edge id="1609#3" from="24825" to="cluster_15970_16747" priority="11" type="highway.secondary" shape="5104.78,2109.71,49.70 5092.85,2120.34,50.00 5090.57,2125.92,50.10 5090.18,2131.46,50.10 5092.85,2149.70,50.00 5093.01,2166.53,50.30 5090.41,2170.54,50.60 5087.97,2174.13,50.50 5083.02,2178.82,51.00 5075.65,2183.58,52.80 5061.59,2190.94,53.24 5059.54,2192.01,53.48 5043.78,2203.72,54.60">
        <lane id="1609#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.88" shape="5100.64,2115.54,49.83 5094.19,2121.29,50.00 5092.15,2126.29,50.10 5091.79,2131.40,50.10 5094.45,2149.58,50.00 5094.61,2167.00,50.30 5091.74,2171.42,50.60 5089.20,2175.17,50.50 5084.01,2180.08,51.00 5076.46,2184.96,52.80 5062.33,2192.36,53.24 5060.39,2193.37,53.48 5051.12,2200.26,54.70"/>
    </edge>
    <edge id="1610" from="16979" to="2634" priority="3" type="highway.residential" shape="5175.49,1343.67,51.13 5186.25,1356.10,49.80 5196.78,1374.75,49.50 5199.74,1386.25,49.60 5195.40,1396.50,47.90 5187.34,1399.92,47.30 5181.96,1400.32,48.00 5179.46,1400.41,47.30 5156.22,1392.73,46.60 5112.32,1383.40,45.80 5060.03,1371.89,41.40 4912.27,1341.10,34.60 4900.32,1339.50,33.20 4871.94,1335.42,31.80 4856.68,1333.76,31.80 4839.79,1331.72,31.20 4802.01,1330.45,28.90 4766.66,1332.31,27.50 4738.45,1335.74,25.80 4724.86,1339.06,25.20 4717.29,1341.03,25.00 4672.84,1352.40,23.50 4636.49,1363.54,22.70 4603.29,1371.53,21.70 4583.35,1376.31,21.70 4572.82,1379.71,20.00 4557.35,1385.67,20.70 4542.84,1393.94,20.50">
        <lane id="1610_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="729.48" shape="5176.70,1342.62,51.13 5187.56,1355.17,49.80 5198.28,1374.15,49.50 5201.42,1386.38,49.60 5196.62,1397.72,47.90 5187.72,1401.50,47.30 5182.06,1401.92,48.00 5179.23,1402.02,47.30 5155.80,1394.28,46.60 5111.98,1384.96,45.80 5059.69,1373.45,41.40 4912.00,1342.68,34.60 4900.10,1341.08,33.20 4871.74,1337.01,31.80 4856.50,1335.35,31.80 4839.67,1333.32,31.20 4802.03,1332.05,28.90 4766.80,1333.90,27.50 4738.74,1337.32,25.80 4725.25,1340.61,25.20 4717.69,1342.58,25.00 4673.27,1353.94,23.50 4636.91,1365.08,22.70 4603.66,1373.09,21.70 4583.78,1377.85,21.70 4573.35,1381.22,20.00 4558.04,1387.12,20.70 4548.31,1392.66,20.56"/>
    </edge>
    <edge id="1621" from="5851" to="24719" priority="11" type="highway.secondary" spreadType="center" shape="4544.67,1410.54,19.70 4553.03,1415.71,19.86 4563.47,1416.33,20.20 4570.63,1415.66,20.44 4578.39,1410.15,20.76 4583.55,1404.91,21.00 4587.89,1401.20,19.90 4593.10,1397.89,19.50 4599.02,1393.99,19.40 4612.52,1388.04,19.20 4626.37,1383.50,18.30 4641.55,1378.72,18.30">
        <lane id="1621_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="100.14" shape="4548.30,1412.78,19.77 4553.03,1415.71,19.86 4563.47,1416.33,20.20 4570.63,1415.66,20.44 4578.39,1410.15,20.76 4583.55,1404.91,21.00 4587.89,1401.20,19.90 4593.10,1397.89,19.50 4599.02,1393.99,19.40 4612.52,1388.04,19.20 4626.37,1383.50,18.30 4637.42,1380.02,18.30"/>
    </edge>
    <edge id="1625" from="19418" to="13054" priority="3" type="highway.residential" shape="4822.02,2171.27,77.30 4841.22,2152.09,73.56 4855.35,2135.99,69.20 4858.10,2129.87,68.70 4863.17,2114.65,67.00 4865.60,2096.33,66.10 4867.33,2087.27,64.20 4871.10,2076.17,62.00 4873.54,2069.87,62.20">
        <lane id="1625_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="102.76" shape="4827.11,2163.92,77.30 4840.05,2151.00,73.56 4853.99,2135.12,69.20 4856.61,2129.29,68.70 4861.60,2114.29,67.00 4864.02,2096.07,66.10 4865.78,2086.86,64.20 4869.60,2075.62,62.00 4869.66,2075.46,62.01"/>
    </edge>
    <edge id="1626" from="5800" to="cluster_17017_4504" priority="3" type="highway.residential" shape="5081.50,2076.08,50.50 5072.69,2052.18,50.60 5058.27,2020.39,51.80 5054.88,2016.63,51.70 5049.33,2016.15,51.60 5043.91,2017.36,51.60 5015.89,2029.99,51.40 4969.10,2053.06,54.40">
        <lane id="1626_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="141.43" shape="5077.42,2069.63,50.53 5071.21,2052.79,50.60 5056.92,2021.28,51.80 5054.11,2018.17,51.70 5049.44,2017.77,51.60 5044.42,2018.89,51.60 5016.57,2031.44,51.40 4976.94,2050.98,54.30"/>
    </edge>
    <edge id="1632#0" from="2934" to="1917" priority="3" type="highway.residential">
        <lane id="1632#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.51" shape="4599.14,1572.30,8.60 4624.44,1574.74,6.50"/>
    </edge>
    <edge id="1632#1" from="1917" to="5837" priority="3" type="highway.residential">
        <lane id="1632#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.19" shape="4638.79,1576.07,6.36 4665.87,1578.50,5.84"/>
    </edge>
    <edge id="1634#1" from="14330" to="20341" priority="3" type="highway.residential" shape="4633.41,1545.31,6.30 4649.13,1548.95,6.80 4677.46,1556.54,5.20">
        <lane id="1634#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.29" shape="4641.37,1545.51,6.30 4649.52,1547.40,6.80 4670.62,1553.05,5.20"/>
    </edge>
    <edge id="1638#0" from="24221" to="23774" priority="11" type="highway.secondary" spreadType="center" shape="4575.20,2011.04,70.60 4575.55,2020.90,69.80 4574.63,2026.08,69.80 4573.27,2031.99,69.80 4570.93,2036.78,69.50 4567.55,2041.24,69.77">
        <lane id="1638#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.50" shape="4575.20,2011.04,70.60 4575.55,2020.90,69.80 4574.63,2026.08,69.80 4573.27,2031.99,69.80 4570.93,2036.78,69.50 4569.16,2039.11,69.64"/>
    </edge>
    <edge id="1638#1" from="23774" to="11716" priority="11" type="highway.secondary" spreadType="center" shape="4567.55,2041.24,69.77 4563.21,2043.48,69.69 4559.94,2044.02,69.40 4555.76,2043.03,69.40 4552.81,2039.85,69.40 4550.11,2034.54,69.60">
        <lane id="1638#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.41" shape="4564.05,2043.05,69.71 4563.21,2043.48,69.69 4559.94,2044.02,69.40 4555.76,2043.03,69.40 4552.81,2039.85,69.40 4552.13,2038.51,69.45"/>
    </edge>
    <edge id="1638#2" from="11716" to="6224" priority="11" type="highway.secondary" spreadType="center" shape="4550.11,2034.54,69.60 4550.22,2031.41,69.38 4550.98,2028.86,68.90 4552.77,2021.90,68.40 4555.58,2015.38,68.00 4558.24,2012.08,67.50 4561.57,2008.41,67.00 4565.73,2004.99,66.30 4569.65,2002.59,65.90 4586.75,1995.29,65.10 4612.22,1980.55,65.00">
        <lane id="1638#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.45" shape="4550.18,2032.63,69.47 4550.22,2031.41,69.38 4550.98,2028.86,68.90 4552.77,2021.90,68.40 4555.58,2015.38,68.00 4558.24,2012.08,67.50 4561.57,2008.41,67.00 4565.73,2004.99,66.30 4569.65,2002.59,65.90 4586.75,1995.29,65.10 4603.46,1985.62,65.03"/>
    </edge>
    <edge id="1643" from="6746" to="21723" priority="3" type="highway.residential" shape="4446.26,1437.19,26.40 4448.76,1446.62,26.58 4449.95,1450.34,26.90 4452.41,1457.67,27.00 4454.98,1464.00,27.30 4456.89,1469.36,28.60">
        <lane id="1643_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.02" shape="4448.56,1439.61,26.45 4450.30,1446.17,26.58 4451.47,1449.84,26.90 4453.91,1457.11,27.00 4456.48,1463.43,27.30 4458.40,1468.82,28.60"/>
    </edge>
    <edge id="1645#0" from="9424" to="275" priority="3" type="highway.residential" shape="4748.19,1900.96,6.80 4757.67,1892.52,6.70 4762.31,1889.21,7.30 4771.44,1885.89,6.80 4790.02,1886.12,6.60 4871.75,1899.90,2.80">
        <lane id="1645#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="113.06" shape="4755.10,1892.67,6.72 4756.67,1891.27,6.70 4761.56,1887.78,7.30 4771.17,1884.29,6.80 4790.16,1884.52,6.60 4864.70,1897.09,2.80"/>
    </edge>
    <edge id="1645#1" from="275" to="25062" priority="3" type="highway.residential" shape="4871.75,1899.90,2.80 4886.07,1901.91,2.70 4947.92,1909.79,2.90 5043.42,1921.31,2.40">
        <lane id="1645#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="158.77" shape="4878.98,1899.30,2.75 4886.28,1900.32,2.70 4948.12,1908.20,2.90 5036.54,1918.87,2.44"/>
    </edge>
    <edge id="1645#2" from="25062" to="5975" priority="3" type="highway.residential" shape="5043.42,1921.31,2.40 5050.97,1922.00,2.40 5066.04,1923.67,2.90">
        <lane id="1645#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.23" shape="5050.91,1920.39,2.40 5051.13,1920.41,2.40 5059.07,1921.29,2.90"/>
    </edge>
    <edge id="1648#0" from="9401" to="15148" priority="3" type="highway.residential" shape="4850.32,1389.07,4.30 4860.58,1390.91,4.60 4869.96,1393.11,4.20 4883.44,1396.30,3.60 4887.90,1398.28,3.30 4891.31,1402.32,3.20 4891.61,1406.42,3.20 4889.74,1420.08,2.30">
        <lane id="1648#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.86" shape="4852.93,1387.91,4.37 4860.90,1389.34,4.60 4870.33,1391.55,4.20 4883.95,1394.78,3.60 4888.89,1396.97,3.30 4892.87,1401.69,3.20 4893.22,1406.47,3.20 4892.18,1414.02,2.30"/>
    </edge>
    <edge id="1648#1" from="15148" to="1353" priority="3" type="highway.residential" shape="4889.74,1420.08,2.30 4885.56,1428.52,1.88 4883.05,1430.83,1.49 4881.16,1432.56,1.40 4874.06,1439.61,1.30 4863.43,1447.53,0.90 4851.68,1456.53,0.60 4841.17,1468.75,0.30 4833.16,1479.57 4824.42,1497.97,0.80 4817.58,1521.54,0.80 4812.74,1535.94,0.80 4810.34,1544.04,0.80 4807.68,1552.56,0.80 4805.54,1561.54,0.60 4804.31,1575.77,0.60 4806.07,1584.56,0.80 4808.87,1591.06,1.20 4810.52,1603.67,1.60 4804.49,1639.50,2.00">
        <lane id="1648#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="235.41" shape="4888.45,1426.30,2.30 4886.86,1429.50,1.88 4884.13,1432.01,1.49 4882.26,1433.72,1.40 4875.11,1440.83,1.30 4864.39,1448.81,0.90 4852.78,1457.70,0.60 4842.42,1469.75,0.30 4834.54,1480.40 4825.92,1498.54,0.80 4819.11,1522.02,0.80 4814.27,1536.42,0.80 4811.87,1544.51,0.80 4809.22,1552.98,0.80 4807.12,1561.80,0.60 4805.92,1575.68,0.60 4807.61,1584.08,0.80 4810.43,1590.63,1.20 4812.14,1603.70,1.60 4807.26,1632.66,1.92"/>
    </edge>
    <edge id="1648#2" from="1353" to="6359" priority="3" type="highway.residential" shape="4804.49,1639.50,2.00 4797.36,1681.95,2.10 4794.02,1688.31,1.85">
        <lane id="1648#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.39" shape="4804.88,1646.86,2.02 4798.90,1682.47,2.10 4798.31,1683.58,1.85"/>
    </edge>
    <edge id="1648#3" from="6359" to="4403" priority="3" type="highway.residential" shape="4794.02,1688.31,1.85 4777.63,1700.97,2.10 4766.81,1711.61,2.10 4763.56,1720.37,2.10 4761.29,1740.99,2.10 4762.34,1785.52,1.90 4766.76,1808.25,1.90 4773.45,1830.60,1.90 4784.62,1855.22,2.70 4793.46,1870.09,2.80">
        <lane id="1648#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.10" shape="4785.54,1696.88,1.99 4778.68,1702.18,2.10 4768.19,1712.50,2.10 4765.13,1720.74,2.10 4762.89,1741.06,2.10 4763.94,1785.35,1.90 4768.32,1807.87,1.90 4774.95,1830.04,1.90 4786.04,1854.48,2.70 4789.23,1859.85,2.74"/>
    </edge>
    <edge id="1648#4" from="4403" to="24012" priority="3" type="highway.residential" shape="4793.46,1870.09,2.80 4800.63,1871.23,2.80 4822.28,1874.04,2.80 4873.79,1879.79,3.30">
        <lane id="1648#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.18" shape="4799.14,1869.37,2.80 4800.86,1869.65,2.80 4822.47,1872.45,2.80 4866.84,1877.40,3.23"/>
    </edge>
    <edge id="1653" from="9768" to="12943" priority="3" type="highway.residential" spreadType="center" shape="4581.58,1884.37,59.70 4590.33,1876.27,59.40 4594.80,1876.45,59.00 4637.04,1922.29,54.20 4640.74,1924.84,54.10 4644.12,1925.16,53.00 4647.36,1924.07,51.20 4650.54,1921.36,50.50 4651.75,1917.23,49.40 4650.83,1913.00,49.00 4642.93,1903.86,47.30 4619.36,1881.07,44.60 4592.64,1849.70,42.30 4566.32,1818.30,36.70 4529.72,1787.37,30.20 4495.15,1759.50,26.70 4485.79,1751.07,24.60 4479.47,1744.34,23.10 4476.48,1740.55,22.60 4473.74,1736.15,22.10 4471.16,1728.42,21.40 4470.44,1725.60,20.98 4469.78,1723.04,20.59 4468.23,1716.68,19.80">
        <lane id="1653_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="368.66" shape="4586.88,1879.46,59.52 4590.33,1876.27,59.40 4594.80,1876.45,59.00 4637.04,1922.29,54.20 4640.74,1924.84,54.10 4644.12,1925.16,53.00 4647.36,1924.07,51.20 4650.54,1921.36,50.50 4651.75,1917.23,49.40 4650.83,1913.00,49.00 4642.93,1903.86,47.30 4619.36,1881.07,44.60 4592.64,1849.70,42.30 4566.32,1818.30,36.70 4529.72,1787.37,30.20 4495.15,1759.50,26.70 4485.79,1751.07,24.60 4479.47,1744.34,23.10 4476.48,1740.55,22.60 4473.74,1736.15,22.10 4471.16,1728.42,21.40 4470.44,1725.60,20.98 4469.78,1723.04,20.59 4468.51,1717.83,19.94"/>
    </edge>
    <edge id="1656" from="13480" to="11716" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="1656_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.01" shape="4545.90,2041.88,69.66 4547.89,2038.41,69.63"/>
    </edge>
    <edge id="1663#0" from="24848" to="6746" priority="11" type="highway.secondary">
        <lane id="1663#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.46" shape="4451.84,1436.86,25.50 4449.56,1437.69,25.91"/>
    </edge>
    <edge id="1666#0" from="12943" to="347" priority="3" type="highway.residential" shape="4468.23,1716.68,19.80 4466.25,1711.27,19.70 4464.71,1707.09,19.70 4463.79,1703.80,20.10 4461.86,1696.17,21.60 4460.36,1679.26,23.20 4456.99,1661.85,22.60 4455.87,1655.48,22.93 4453.56,1642.25,24.81 4450.58,1630.30,26.54 4440.93,1623.74,27.00">
        <lane id="1666#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.50" shape="4466.32,1716.11,19.78 4464.75,1711.82,19.70 4463.19,1707.58,19.70 4462.24,1704.21,20.10 4460.28,1696.44,21.60 4458.77,1679.48,23.20 4455.42,1662.14,22.60 4454.29,1655.76,22.93 4451.99,1642.58,24.81 4449.18,1631.28,26.54 4442.41,1626.68,26.88"/>
    </edge>
    <edge id="1670#0" from="25252" to="20959" priority="3" type="highway.residential">
        <lane id="1670#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="62.19" shape="4869.08,1720.68,2.20 4879.38,1659.35,1.84"/>
    </edge>
    <edge id="1670#1" from="20959" to="15020" priority="3" type="highway.residential">
        <lane id="1670#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="61.40" shape="4881.85,1645.18,1.84 4892.75,1584.76,2.20"/>
    </edge>
    <edge id="1671" from="1917" to="14330" priority="3" type="highway.residential">
        <lane id="1671_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.65" shape="4630.40,1569.62,6.45 4631.36,1553.00,6.35"/>
    </edge>
    <edge id="1682" from="13018" to="24719" priority="3" type="highway.residential" spreadType="center" shape="4630.51,1424.04,16.90 4634.74,1406.89,17.70 4641.55,1378.72,18.30">
        <lane id="1682_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.53" shape="4632.14,1417.42,16.90 4634.74,1406.89,17.70 4640.53,1382.93,18.21"/>
    </edge>
    <edge id="1686" from="17787" to="3197" priority="3" type="highway.residential" shape="4828.72,1955.15,31.70 4834.05,1951.34,30.60 4838.00,1950.54,29.30 4848.92,1949.02,29.30 4859.26,1948.04,29.20 4906.02,1944.62,26.30 4918.26,1946.11,24.60 4940.59,1948.34,23.30 4949.17,1947.90,23.00 4955.14,1940.73,22.90">
        <lane id="1686_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="122.69" shape="4827.79,1953.85,31.70 4833.40,1949.84,30.60 4837.73,1948.96,29.30 4848.73,1947.43,29.30 4859.13,1946.45,29.20 4906.06,1943.01,26.30 4918.44,1944.52,24.60 4940.63,1946.74,23.30 4948.09,1946.35,23.01"/>
    </edge>
    <edge id="1687#0" from="22740" to="11226" priority="3" type="highway.residential" shape="4573.61,1716.51,8.40 4579.13,1679.31,7.40 4588.72,1605.51,7.20">
        <lane id="1687#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="97.93" shape="4573.03,1709.48,8.22 4577.55,1679.09,7.40 4586.20,1612.46,7.22"/>
    </edge>
    <edge id="1687#1" from="11226" to="2934" priority="3" type="highway.residential">
        <lane id="1687#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.01" shape="4587.82,1598.10,7.20 4589.52,1580.22,8.60"/>
    </edge>
    <edge id="1687#2" from="2934" to="16925" priority="3" type="highway.residential">
        <lane id="1687#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.75" shape="4590.94,1565.86,8.57 4592.23,1553.18,8.53"/>
    </edge>
    <edge id="1687#3" from="16925" to="14330" priority="3" type="highway.residential" shape="4594.51,1546.53,8.50 4595.46,1536.54,8.00 4633.41,1545.31,6.30">
        <lane id="1687#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="38.68" shape="4593.61,1539.08,8.50 4594.04,1534.57,8.00 4627.24,1542.24,6.30"/>
    </edge>
    <edge id="1692" from="23097" to="25733" priority="3" type="highway.residential" shape="4444.94,1948.54,88.90 4450.92,1939.25,88.37 4453.99,1934.51,87.49 4470.75,1908.67,84.69 4476.07,1900.46,83.45 4496.75,1874.06,80.45">
        <lane id="1692_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="78.44" shape="4445.16,1945.24,88.76 4449.58,1938.38,88.37 4452.65,1933.64,87.49 4469.41,1907.80,84.69 4474.77,1899.53,83.45 4489.26,1881.02,80.45"/>
    </edge>
    <edge id="1695" from="24848" to="3149" priority="11" type="highway.secondary" spreadType="center">
        <lane id="1695_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.70" shape="4462.30,1431.28,25.50 4517.01,1410.48,21.10"/>
    </edge>
    <edge id="1701#0" from="8342" to="3197" priority="11" type="highway.secondary" shape="5145.58,1993.68,39.10 5120.55,1987.54,37.60 5100.42,1982.33,36.20 5072.75,1971.58,33.80 5044.23,1957.69,31.40 5029.48,1952.08,30.60 5025.94,1951.19,30.56 5009.83,1947.16,28.64 4987.66,1943.96,26.03 4955.14,1940.73,22.90">
        <lane id="1701#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="192.08" shape="5143.43,1994.80,38.99 5120.16,1989.09,37.60 5099.93,1983.86,36.20 5072.11,1973.05,33.80 5043.59,1959.16,31.40 5029.00,1953.61,30.60 5025.55,1952.74,30.56 5009.52,1948.73,28.64 4987.47,1945.55,26.03 4960.65,1942.89,22.90"/>
    </edge>
    <edge id="1701#1" from="3197" to="9424" priority="11" type="highway.secondary" shape="4955.14,1940.73,22.90 4923.23,1932.73,22.30 4906.21,1927.17,20.20 4868.50,1917.57,15.80 4835.65,1912.72,8.60 4804.41,1910.42,7.60 4773.07,1905.01,7.10 4764.86,1903.76,7.30 4748.19,1900.96,6.80">
        <lane id="1701#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="186.26" shape="4945.93,1940.07,22.73 4922.79,1934.27,22.30 4905.76,1928.71,20.20 4868.18,1919.14,15.80 4835.47,1914.31,8.60 4804.21,1912.01,7.60 4772.81,1906.59,7.10 4764.65,1905.35,6.80"/>
    </edge>
    <edge id="1718#10" from="23097" to="9694" priority="11" type="highway.secondary" shape="4444.94,1948.54,88.90 4465.79,1965.09,87.30 4473.77,1972.61,86.20 4484.81,1976.59,85.50 4496.22,1975.14,85.50 4501.10,1971.96,84.90 4527.77,1948.21,82.10 4545.18,1930.35,80.20">
        <lane id="1718#10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="115.79" shape="4448.20,1949.09,88.73 4466.84,1963.88,87.30 4474.63,1971.22,86.20 4484.99,1974.95,85.50 4495.65,1973.60,85.50 4500.13,1970.69,84.90 4526.66,1947.05,82.10 4539.44,1933.95,80.20"/>
    </edge>
    <edge id="1718#11" from="9694" to="1575" priority="11" type="highway.secondary" shape="4545.18,1930.35,80.20 4553.06,1923.86,79.81 4564.82,1915.48,77.70 4577.27,1915.74,77.60 4583.48,1918.29,77.00 4593.71,1925.14,76.00 4604.54,1937.12,74.50 4610.40,1947.12,73.60 4612.91,1951.85,73.50 4613.29,1956.65,73.60 4610.81,1961.38,73.70 4606.39,1964.83,73.20 4601.25,1968.36,72.10">
        <lane id="1718#11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="109.68" shape="4549.99,1924.32,80.20 4552.09,1922.59,79.81 4564.32,1913.87,77.70 4577.60,1914.15,77.60 4584.24,1916.87,77.00 4594.76,1923.92,76.00 4605.84,1936.17,74.50 4611.80,1946.34,73.60 4614.48,1951.39,73.50 4614.92,1956.98,73.60 4612.07,1962.43,73.70 4607.34,1966.12,73.20 4601.93,1969.84,72.05"/>
    </edge>
    <edge id="1727#0" from="20347" to="11375" priority="11" type="highway.secondary" spreadType="center" shape="4803.69,1384.86,5.80 4806.73,1398.66,5.00 4806.79,1402.43,4.80 4806.40,1409.07,4.80 4804.86,1415.14,4.40 4799.31,1426.58,4.40">
        <lane id="1727#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.78" shape="4803.69,1384.86,5.80 4806.73,1398.66,5.00 4806.79,1402.43,4.80 4806.40,1409.07,4.80 4804.86,1415.14,4.40 4802.27,1420.47,4.40"/>
    </edge>
    <edge id="1727#1" from="11375" to="22836" priority="11" type="highway.secondary" spreadType="center" shape="4799.31,1426.58,4.40 4786.41,1443.09,4.00 4780.19,1452.28,4.00 4776.57,1457.47,4.00 4771.99,1465.92,3.90 4767.25,1477.51,3.90 4759.77,1502.03,4.00">
        <lane id="1727#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="76.05" shape="4798.20,1428.00,4.37 4786.41,1443.09,4.00 4780.19,1452.28,4.00 4776.57,1457.47,4.00 4771.99,1465.92,3.90 4767.25,1477.51,3.90 4762.19,1494.10,3.97"/>
    </edge>
    <edge id="1727#2" from="22836" to="4132" priority="11" type="highway.secondary" spreadType="center" shape="4759.77,1502.03,4.00 4751.00,1526.75,4.00 4748.28,1535.87,4.00 4743.46,1553.43,3.90 4726.29,1622.03,3.80">
        <lane id="1727#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="118.07" shape="4759.13,1503.83,4.00 4751.00,1526.75,4.00 4748.28,1535.87,4.00 4743.46,1553.43,3.90 4727.43,1617.48,3.81"/>
    </edge>
    <edge id="1727#4" from="4132" to="3859" priority="11" type="highway.secondary" spreadType="center">
        <lane id="1727#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="99.62" shape="4725.89,1626.51,3.82 4717.00,1725.73,4.18"/>
    </edge>
    <edge id="1727#5" from="3859" to="9424" priority="11" type="highway.secondary" spreadType="center" shape="4716.59,1730.32,4.20 4716.49,1752.76,3.80 4720.16,1795.20,3.80 4724.00,1818.27,3.80 4728.36,1834.89,4.30 4734.42,1851.57,5.40 4741.44,1865.22,6.10 4746.55,1883.51,6.60 4747.08,1887.25,6.94 4747.49,1890.20,6.83 4748.19,1900.96,6.80">
        <lane id="1727#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="161.35" shape="4716.57,1734.98,4.12 4716.49,1752.76,3.80 4720.16,1795.20,3.80 4724.00,1818.27,3.80 4728.36,1834.89,4.30 4734.42,1851.57,5.40 4741.44,1865.22,6.10 4746.55,1883.51,6.60 4747.08,1887.25,6.94 4747.49,1890.20,6.83 4747.59,1891.67,6.83"/>
    </edge>
    <edge id="1743" from="23774" to="8612" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="1743_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.20" shape="4568.49,2045.06,69.64 4569.96,2051.08,69.44"/>
    </edge>
    <edge id="1745" from="9424" to="22740" priority="11" type="highway.secondary" spreadType="center" shape="4748.19,1900.96,6.80 4738.65,1898.13,6.90 4723.93,1887.95,6.30 4714.84,1879.01,7.40 4699.49,1864.23,6.50 4660.46,1822.45,6.40 4640.12,1799.82,6.70 4600.09,1751.41,7.40 4583.84,1729.97,9.00 4573.61,1716.51,8.40">
        <lane id="1745_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="245.57" shape="4742.15,1899.17,6.86 4738.65,1898.13,6.90 4723.93,1887.95,6.30 4714.84,1879.01,7.40 4699.49,1864.23,6.50 4660.46,1822.45,6.40 4640.12,1799.82,6.70 4600.09,1751.41,7.40 4583.84,1729.97,9.00 4576.28,1720.02,8.56"/>
    </edge>
    <edge id="1757#0" from="24848" to="7301" priority="11" type="highway.secondary" spreadType="center" shape="4457.38,1433.15,25.50 4452.42,1425.90,25.53 4449.47,1420.75,25.71 4445.27,1413.41,25.00 4434.68,1392.65,25.90">
        <lane id="1757#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="38.82" shape="4453.02,1426.78,25.53 4452.42,1425.90,25.53 4449.47,1420.75,25.71 4445.27,1413.41,25.00 4434.68,1392.65,25.90"/>
    </edge>
    <edge id="1768#0" from="9768" to="17223" priority="3" type="highway.residential" spreadType="center" shape="4581.58,1884.37,59.70 4575.30,1890.63,60.14 4568.56,1894.75,62.10 4561.56,1890.64,63.10 4550.58,1881.92,66.80 4533.37,1867.78,68.50 4518.17,1855.11,68.10 4485.42,1831.40,71.10 4478.51,1828.91,72.70 4458.19,1826.63,73.40 4436.08,1831.50,74.20 4429.14,1833.53,74.50 4425.34,1832.31,74.60 4419.89,1827.81,75.90 4399.81,1784.70,79.60 4396.57,1781.64,79.70 4367.84,1776.67,81.00">
        <lane id="1768#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="265.71" shape="4576.56,1889.38,59.70 4575.30,1890.63,60.14 4568.56,1894.75,62.10 4561.56,1890.64,63.10 4550.58,1881.92,66.80 4533.37,1867.78,68.50 4518.17,1855.11,68.10 4485.42,1831.40,71.10 4478.51,1828.91,72.70 4458.19,1826.63,73.40 4436.08,1831.50,74.20 4429.14,1833.53,74.50 4425.34,1832.31,74.60 4419.89,1827.81,75.90 4399.81,1784.70,79.60 4396.57,1781.64,79.70 4367.84,1776.67,81.00"/>
    </edge>
    <edge id="1770" from="1353" to="20959" priority="3" type="highway.residential">
        <lane id="1770_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.34" shape="4811.86,1639.11,1.98 4875.31,1649.74,1.82"/>
    </edge>
    <edge id="1778#0" from="4132" to="14056" priority="3" type="highway.residential" shape="4726.29,1622.03,3.80 4719.65,1620.42,3.70 4696.65,1618.45,3.50 4669.08,1615.71,4.80">
        <lane id="1778#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.13" shape="4722.92,1622.86,3.75 4719.39,1622.00,3.70 4696.50,1620.04,3.50 4676.12,1618.02,4.80"/>
    </edge>
    <edge id="1778#1" from="14056" to="11226" priority="3" type="highway.residential">
        <lane id="1778#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.37" shape="4661.45,1616.35,4.80 4595.65,1608.00,7.20"/>
    </edge>
    <edge id="1778#2" from="11226" to="17002" priority="3" type="highway.residential" shape="4588.72,1605.51,7.20 4555.13,1601.32,9.90 4512.15,1597.64,14.80 4497.42,1600.35,15.00">
        <lane id="1778#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.41" shape="4581.28,1606.19,7.20 4554.96,1602.91,9.90 4512.23,1599.25,14.80 4501.83,1601.17,14.94"/>
    </edge>
    <edge id="2063" from="275" to="24012" priority="3" type="highway.residential" shape="4871.75,1899.90,2.80 4872.67,1890.81,3.30 4873.79,1879.79,3.30">
        <lane id="2063_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.58" shape="4870.91,1892.36,2.80 4871.08,1890.65,3.30 4871.46,1886.88,3.30"/>
    </edge>
    <edge id="2070#0" from="17065" to="cluster_17017_4504" priority="3" type="highway.residential" shape="4812.28,1972.43,33.30 4806.92,1977.14,34.00 4803.45,1980.31,33.60 4791.65,1985.04,34.70 4788.72,1987.76,34.70 4788.30,1991.46,35.40 4790.34,1993.75,35.80 4795.13,1995.06,37.20 4800.68,1994.35,37.20 4851.68,1987.11,41.60 4865.90,1987.04,43.50 4877.86,1988.74,44.50 4894.93,1993.07,45.70 4913.42,2001.81,47.70 4932.43,2014.52,49.50 4938.04,2019.63,50.51 4947.38,2028.13,52.79 4958.60,2040.02,54.20">
        <lane id="2070#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="211.92" shape="4813.34,1973.63,33.30 4807.99,1978.33,34.00 4804.31,1981.69,33.60 4792.52,1986.41,34.70 4790.24,1988.53,34.70 4789.97,1990.93,35.40 4791.22,1992.33,35.80 4795.24,1993.43,37.20 4800.47,1992.76,37.20 4851.56,1985.51,41.60 4866.01,1985.44,43.50 4878.17,1987.17,44.50 4895.47,1991.56,45.70 4914.21,2000.41,47.70 4933.42,2013.26,49.50 4939.12,2018.45,50.51 4948.50,2026.99,52.79 4954.29,2033.12,54.30"/>
    </edge>
    <edge id="2070#4" from="cluster_17017_4504" to="932" priority="3" type="highway.residential" shape="4969.10,2053.06,54.40 4977.97,2064.31,54.80 4989.06,2083.83,54.90 4998.48,2105.08,55.30">
        <lane id="2070#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.22" shape="4975.28,2058.31,54.30 4979.30,2063.41,54.80 4990.49,2083.11,54.90 4996.59,2096.87,55.16"/>
    </edge>
    <edge id="2070#5" from="932" to="cluster_15970_16747" priority="3" type="highway.residential" shape="4998.48,2105.08,55.30 5011.82,2139.86,55.40 5027.39,2169.67,55.20 5030.78,2176.12,55.10 5038.29,2192.00,54.80">
        <lane id="2070#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="78.39" shape="5002.67,2111.54,55.32 5013.28,2139.20,55.40 5028.81,2168.93,55.20 5032.21,2175.41,55.10 5035.59,2182.56,54.97"/>
    </edge>
    <edge id="2071" from="14365" to="15335" priority="3" type="highway.residential" shape="5040.35,2403.45,66.20 5035.65,2395.49,66.04 5032.87,2391.54,65.81 5019.27,2372.27,67.80 5009.85,2357.63,67.00 5006.50,2351.78,67.40 5003.88,2344.95,67.20 5004.19,2339.71,66.64 5021.49,2324.48,64.80">
        <lane id="2071_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="88.08" shape="5035.88,2399.03,66.09 5034.30,2396.36,66.04 5031.56,2392.46,65.81 5017.94,2373.16,67.80 5008.48,2358.46,67.00 5005.05,2352.47,67.40 5002.26,2345.20,67.20 5002.63,2338.95,66.64 5016.07,2327.12,64.80"/>
    </edge>
    <edge id="2078#0" from="7355" to="13480" priority="11" type="highway.secondary" spreadType="center" shape="4557.36,2076.29,70.70 4552.52,2067.35,70.20 4548.53,2058.77,70.10 4545.90,2052.34,70.00 4543.08,2046.79,69.70">
        <lane id="2078#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.82" shape="4556.90,2075.44,70.65 4552.52,2067.35,70.20 4548.53,2058.77,70.10 4545.90,2052.34,70.00 4544.45,2049.49,69.85"/>
    </edge>
    <edge id="2078#1" from="13480" to="1575" priority="11" type="highway.secondary" spreadType="center" shape="4543.08,2046.79,69.70 4538.13,2032.69,69.70 4538.30,2025.67,70.10 4539.70,2019.04,70.20 4542.88,2010.59,70.50 4546.94,2003.27,70.50 4553.19,1995.68,70.50 4565.06,1987.07,71.10 4600.52,1966.94,72.10">
        <lane id="2078#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="105.13" shape="4541.21,2041.45,69.70 4538.13,2032.69,69.70 4538.30,2025.67,70.10 4539.70,2019.04,70.20 4542.88,2010.59,70.50 4546.94,2003.27,70.50 4553.19,1995.68,70.50 4565.06,1987.07,71.10 4599.94,1967.27,72.08"/>
    </edge>
    <edge id="2079#0" from="6224" to="8612" priority="11" type="highway.secondary" spreadType="center" shape="4612.22,1980.55,65.00 4590.73,2007.16,65.30 4586.99,2030.78,66.60 4586.15,2034.36,66.90 4584.82,2037.97,67.30 4582.96,2041.12,67.71 4577.49,2048.44,68.74 4571.03,2055.42,69.30">
        <lane id="2079#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.82" shape="4602.90,1992.09,65.13 4590.73,2007.16,65.30 4586.99,2030.78,66.60 4586.15,2034.36,66.90 4584.82,2037.97,67.30 4582.96,2041.12,67.71 4577.49,2048.44,68.74 4574.07,2052.14,69.30"/>
    </edge>
    <edge id="2079#2" from="8612" to="25787" priority="11" type="highway.secondary" spreadType="center" shape="4571.03,2055.42,69.30 4565.62,2064.65,70.27 4566.18,2068.84,70.75 4566.71,2072.86,70.70 4571.23,2080.32,70.70">
        <lane id="2079#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.62" shape="4569.94,2057.27,69.49 4565.62,2064.65,70.27 4566.18,2068.84,70.75 4566.71,2072.86,70.70 4571.23,2080.32,70.70"/>
    </edge>
    <edge id="2081#0" from="9294" to="25733" priority="3" type="highway.residential" shape="4364.45,1785.60,81.20 4367.24,1792.97,80.80 4391.16,1832.28,80.80 4413.25,1863.49,80.30 4415.51,1864.22,81.80 4431.59,1870.14,80.20 4496.75,1874.06,80.45">
        <lane id="2081#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="165.56" shape="4365.95,1785.03,81.20 4368.68,1792.26,80.80 4392.50,1831.40,80.80 4414.25,1862.13,80.30 4416.03,1862.71,81.80 4431.92,1868.56,80.20 4486.77,1871.86,80.41"/>
    </edge>
    <edge id="2081#2" from="25733" to="9694" priority="3" type="highway.residential" shape="4496.75,1874.06,80.45 4505.36,1878.02,80.00 4512.71,1883.88,80.00 4531.40,1909.64,80.10 4545.18,1930.35,80.20">
        <lane id="2081#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="62.43" shape="4503.35,1875.33,80.45 4506.21,1876.65,80.00 4513.88,1882.76,80.00 4532.71,1908.73,80.10 4542.33,1923.18,80.17"/>
    </edge>
    <edge id="2087#0" from="23413" to="21620" priority="3" type="highway.residential" shape="5180.40,2155.55,43.90 5155.03,2174.10,45.60 5137.54,2188.15,47.00 5134.54,2190.87,47.50 5129.34,2197.68,48.50 5128.19,2201.29,48.67 5126.91,2205.28,48.34 5125.95,2220.59,48.00">
        <lane id="2087#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="69.87" shape="5175.11,2161.40,43.90 5156.00,2175.37,45.60 5138.58,2189.37,47.00 5135.72,2191.96,47.50 5130.78,2198.43,48.50 5129.71,2201.78,48.67 5128.49,2205.58,48.34 5128.24,2209.68,48.00"/>
    </edge>
    <edge id="2128#1" from="5851" to="11382" priority="11" type="highway.secondary" spreadType="center" shape="4544.67,1410.54,19.70 4540.39,1414.75,19.60 4537.43,1415.74,19.60 4534.68,1416.67,20.12 4528.71,1415.92,20.35">
        <lane id="2128#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.42" shape="4541.63,1413.53,19.63 4540.39,1414.75,19.60 4537.43,1415.74,19.60 4534.68,1416.67,20.12 4533.08,1416.47,20.18"/>
    </edge>
    <edge id="2128#2" from="11382" to="3149" priority="11" type="highway.secondary" spreadType="center" shape="4528.71,1415.92,20.35 4524.22,1413.17,19.50 4521.14,1408.91,21.10">
        <lane id="2128#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.15" shape="4525.09,1413.70,20.35 4524.22,1413.17,19.50 4523.71,1412.46,21.10"/>
    </edge>
    <edge id="2128#3" from="3149" to="21319" priority="11" type="highway.secondary" spreadType="center" shape="4521.14,1408.91,21.10 4520.14,1401.12,21.20 4524.54,1393.01,21.20">
        <lane id="2128#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.67" shape="4520.58,1404.53,21.16 4520.14,1401.12,21.20 4524.54,1393.01,21.20"/>
    </edge>
    <edge id="2128#5" from="2634" to="5851" priority="11" type="highway.secondary" spreadType="center" shape="4542.84,1393.94,20.50 4546.53,1400.90,20.65 4546.73,1403.16,20.23 4544.67,1410.54,19.70">
        <lane id="2128#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.65" shape="4546.13,1400.15,20.63 4546.53,1400.90,20.65 4546.73,1403.16,20.23 4545.80,1406.49,19.70"/>
    </edge>
    <edge id="2131#10" from="cluster_12076_9428" to="11382" priority="11" type="highway.secondary" spreadType="center" shape="4524.59,1431.61,20.40 4526.97,1422.07,21.00 4528.71,1415.92,20.35">
        <lane id="2131#10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.36" shape="4526.23,1425.02,19.80 4526.97,1422.07,21.00 4527.51,1420.16,20.35"/>
    </edge>
    <edge id="2131#2" from="22740" to="23580" priority="11" type="highway.secondary" spreadType="center">
        <lane id="2131#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.64" shape="4569.05,1710.51,8.44 4560.80,1699.65,8.51"/>
    </edge>
    <edge id="2131#3" from="23580" to="23975" priority="11" type="highway.secondary" spreadType="center" shape="4556.47,1693.94,8.55 4538.45,1667.53,9.80 4517.87,1636.40,13.70 4508.51,1621.26,14.15">
        <lane id="2131#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.37" shape="4552.46,1688.07,8.55 4538.45,1667.53,9.80 4517.87,1636.40,13.70 4512.64,1627.94,13.95"/>
    </edge>
    <edge id="2131#4" from="23975" to="17002" priority="11" type="highway.secondary" spreadType="center">
        <lane id="2131#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.53" shape="4505.32,1615.24,14.15 4499.93,1605.09,15.00"/>
    </edge>
    <edge id="2131#5" from="17002" to="23636" priority="11" type="highway.secondary" spreadType="center" shape="4497.42,1600.35,15.00 4496.32,1591.11,15.32 4497.00,1586.85,15.70 4506.70,1527.88,15.60">
        <lane id="2131#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.83" shape="4496.85,1595.58,15.17 4496.32,1591.11,15.32 4497.00,1586.85,15.70 4505.93,1532.58,15.61"/>
    </edge>
    <edge id="2131#7" from="23636" to="cluster_12076_9428" priority="11" type="highway.secondary" spreadType="center" shape="4506.70,1527.88,15.60 4514.36,1480.39,15.90 4515.08,1475.78,16.26 4515.78,1471.36,16.84 4516.47,1465.89,17.57 4522.43,1442.39,19.20">
        <lane id="2131#7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.38" shape="4507.44,1523.30,15.63 4514.36,1480.39,15.90 4515.08,1475.78,16.26 4515.78,1471.36,16.84 4516.47,1465.89,17.57 4520.65,1449.40,19.80"/>
    </edge>
    <edge id="2181" from="15175" to="22836" priority="10" type="highway.tertiary" spreadType="center" shape="4782.81,1375.49,3.80 4787.95,1387.32,3.70 4789.67,1395.42,3.70 4789.60,1402.54,3.70 4788.24,1409.76,3.80 4784.28,1419.78,4.05 4771.79,1439.06,3.70 4765.42,1450.27,3.80 4758.46,1464.32,4.00 4755.27,1475.28,4.00 4759.77,1502.03,4.00">
        <lane id="2181_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="128.22" shape="4782.81,1375.49,3.80 4787.95,1387.32,3.70 4789.67,1395.42,3.70 4789.60,1402.54,3.70 4788.24,1409.76,3.80 4784.28,1419.78,4.05 4771.79,1439.06,3.70 4765.42,1450.27,3.80 4758.46,1464.32,4.00 4755.27,1475.28,4.00 4758.39,1493.85,4.00"/>
    </edge>
    <edge id="2184#0" from="9768" to="24884" priority="11" type="highway.secondary" shape="4581.58,1884.37,59.70 4559.55,1861.52,58.00 4525.48,1825.68,55.60 4508.64,1812.41,54.80 4495.57,1806.37,54.70 4454.51,1793.73,52.20 4448.37,1789.38,52.00 4434.87,1773.76,51.20 4408.32,1736.56,49.20 4397.26,1718.85,48.30 4390.08,1707.35,46.80 4383.37,1683.40,45.90 4382.28,1672.86,45.60 4381.65,1654.98,42.70 4382.83,1618.58,42.60 4389.46,1599.52,42.50">
        <lane id="2184#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="375.18" shape="4576.63,1881.55,59.70 4558.39,1862.63,58.00 4524.40,1826.87,55.60 4507.80,1813.78,54.80 4495.00,1807.87,54.70 4453.79,1795.18,52.20 4447.29,1790.57,52.00 4433.61,1774.75,51.20 4406.99,1737.45,49.20 4395.90,1719.70,48.30 4388.60,1708.00,46.80 4381.79,1683.70,45.90 4380.68,1672.97,45.60 4380.05,1654.98,42.70 4381.24,1618.28,42.60 4387.95,1598.99,42.50"/>
    </edge>
    <edge id="2320#0" from="11912" to="18621" priority="3" type="highway.residential" shape="4779.77,2523.99,122.80 4791.68,2519.79,122.39 4795.19,2518.75,121.74 4803.06,2516.43,120.70 4813.44,2515.75,120.00 4824.37,2518.53,119.30 4831.85,2524.69,118.50 4842.73,2538.70,117.50 4853.91,2554.10,116.90 4858.38,2558.98,116.40 4860.45,2561.03,116.20 4867.31,2568.43,115.40 4895.23,2587.69,115.10 4939.14,2621.08,115.00 4941.64,2622.38,114.60 4945.62,2624.70,115.00 4965.14,2630.95,113.80 4968.91,2633.06,114.10 4984.41,2641.92,113.60 4989.86,2645.12,113.50 4998.95,2650.06,112.50 5002.93,2652.26,112.00 5011.31,2658.35,111.60 5025.38,2666.81,111.90 5040.33,2675.11,110.90 5042.03,2676.39,110.70 5043.21,2677.30,110.60 5050.62,2682.66,110.40 5069.34,2696.88,109.90 5070.62,2697.89,109.80 5072.94,2699.53,109.80 5095.15,2714.89,109.20 5107.95,2723.76,109.00 5135.65,2741.62,107.30 5150.49,2749.53,106.00 5168.95,2761.78,104.40 5190.01,2776.63,100.70 5194.51,2779.20,100.30 5197.72,2779.16,100.10 5211.07,2772.74,98.50 5219.23,2767.92,98.30">
        <lane id="2320#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="520.71" shape="4788.94,2519.06,122.80 4791.19,2518.27,122.39 4794.74,2517.22,121.74 4802.78,2514.85,120.70 4813.59,2514.14,120.00 4825.11,2517.07,119.30 4833.00,2523.57,118.50 4844.01,2537.74,117.50 4855.15,2553.09,116.90 4859.53,2557.87,116.40 4861.60,2559.92,116.20 4868.36,2567.21,115.40 4896.17,2586.39,115.10 4940.00,2619.72,115.00 4942.41,2620.98,114.60 4946.27,2623.23,115.00 4965.78,2629.48,113.80 4969.70,2631.67,114.10 4985.21,2640.53,113.60 4990.65,2643.73,113.50 4999.72,2648.66,112.50 5003.79,2650.91,112.00 5012.19,2657.01,111.60 5026.18,2665.42,111.90 5041.20,2673.77,110.90 5043.00,2675.12,110.70 5044.17,2676.02,110.60 5051.57,2681.37,110.40 5070.31,2695.61,109.90 5071.58,2696.61,109.80 5073.86,2698.22,109.80 5096.06,2713.57,109.20 5108.84,2722.43,109.00 5136.46,2740.24,107.30 5151.31,2748.15,106.00 5169.85,2760.46,104.40 5190.87,2775.28,100.70 5194.93,2777.59,100.30 5197.35,2777.56,100.10 5210.32,2771.33,98.50 5218.42,2766.54,98.30"/>
    </edge>
    <edge id="2326" from="3328" to="24569" priority="10" type="highway.tertiary" shape="4686.22,2245.48,98.20 4689.26,2230.06,98.10 4699.82,2227.17,97.70">
        <lane id="2326_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.83" shape="4686.59,2235.34,98.14 4687.88,2228.78,98.10 4690.89,2227.96,97.70"/>
    </edge>
    <edge id="2327" from="23923" to="4731" priority="10" type="highway.tertiary" spreadType="center" shape="4733.69,2257.71,93.20 4748.83,2275.11,93.00 4763.81,2295.74,92.60 4768.13,2298.52,92.40 4770.81,2298.12,91.45 4773.09,2297.84,92.20 4777.43,2296.79,91.80 4781.41,2295.22,91.70 4783.53,2293.82,91.26 4786.24,2292.04,90.57 4789.50,2286.22,90.20">
        <lane id="2327_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.27" shape="4738.40,2263.12,93.14 4748.83,2275.11,93.00 4763.81,2295.74,92.60 4768.13,2298.52,92.40 4770.81,2298.12,91.45 4773.09,2297.84,92.20 4777.43,2296.79,91.80 4781.41,2295.22,91.70 4783.53,2293.82,91.26 4786.24,2292.04,90.57 4787.10,2290.51,90.20"/>
    </edge>
    <edge id="2329" from="24569" to="23923" priority="10" type="highway.tertiary" shape="4699.82,2227.17,97.70 4708.91,2229.49,96.71 4718.68,2240.69,93.30 4733.69,2257.71,93.20">
        <lane id="2329_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.08" shape="4705.14,2226.88,97.70 4709.79,2228.06,96.71 4719.88,2239.63,93.30 4730.11,2251.23,93.23"/>
    </edge>
    <edge id="2816#1" from="9592" to="cluster_12076_9428" priority="3" type="highway.residential" shape="4619.41,1469.79,12.70 4604.03,1465.12,12.30 4587.22,1460.28,13.60 4570.17,1455.57,15.38 4522.43,1442.39,19.20">
        <lane id="2816#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="88.03" shape="4611.86,1469.17,12.52 4603.58,1466.65,12.30 4586.79,1461.82,13.60 4569.74,1457.11,15.38 4527.47,1445.44,19.80"/>
    </edge>
    <edge id="284" from="5138" to="5975" priority="3" type="highway.residential">
        <lane id="284_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.48" shape="5068.96,1912.33,1.90 5068.46,1916.67,2.90"/>
    </edge>
    <edge id="2961#0" from="25766" to="13692" priority="3" type="highway.residential" shape="4697.50,2548.33,150.20 4702.69,2552.04,149.30 4716.92,2559.89,149.50 4742.02,2580.56,150.40 4764.55,2600.12,149.00 4779.81,2611.20,148.80 4788.28,2618.04,148.70 4798.31,2624.38,146.80 4809.36,2632.69,143.80 4820.43,2641.82,143.40 4830.29,2653.36,142.40 4841.84,2663.07,140.40 4864.61,2673.84,138.90 4868.82,2673.65,138.65 4873.21,2673.45,137.99 4879.16,2668.68,137.90">
        <lane id="2961#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="221.15" shape="4698.43,2547.03,150.20 4703.54,2550.68,149.30 4717.82,2558.56,149.50 4743.05,2579.34,150.40 4765.55,2598.87,149.00 4780.78,2609.93,148.80 4789.21,2616.74,148.70 4799.22,2623.06,146.80 4810.35,2631.43,143.80 4821.56,2640.67,143.40 4831.42,2652.22,142.40 4842.71,2661.71,140.40 4864.93,2672.22,138.90 4868.75,2672.05,138.65 4872.62,2671.88,137.99 4875.00,2669.97,137.95"/>
    </edge>
    <edge id="2968#0" from="16117" to="cluster_1364_5551" priority="10" type="highway.tertiary" shape="4671.27,2300.80,114.70 4669.16,2307.47,114.90 4669.51,2309.44,114.80 4671.47,2311.50,114.80 4673.97,2312.72,114.50 4676.12,2314.58,114.20 4680.36,2317.48,114.30 4691.69,2326.95,114.00 4704.41,2335.04,114.00 4708.05,2340.90,115.50 4708.85,2346.09,115.90 4695.70,2364.51,118.30 4695.85,2371.82,118.60 4715.22,2410.66,120.60 4741.42,2469.94,122.70 4747.50,2481.41,124.00 4751.76,2484.80,123.95 4759.79,2492.82,123.80">
        <lane id="2968#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="215.18" shape="4670.94,2308.35,114.83 4671.00,2308.69,114.80 4672.43,2310.19,114.80 4674.86,2311.37,114.50 4677.10,2313.31,114.20 4681.33,2316.20,114.30 4692.64,2325.66,114.00 4705.58,2333.89,114.00 4709.58,2340.33,115.50 4710.53,2346.49,115.90 4697.31,2365.01,118.30 4697.44,2371.43,118.60 4716.67,2409.98,120.60 4742.86,2469.24,122.70 4748.76,2480.37,124.00 4752.83,2483.60,123.95 4754.79,2485.57,123.91"/>
    </edge>
    <edge id="2968#4" from="cluster_1364_5551" to="11912" priority="10" type="highway.tertiary" shape="4766.53,2503.94,123.60 4779.77,2523.99,122.80">
        <lane id="2968#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.91" shape="4772.09,2509.45,123.70 4777.52,2517.68,122.80"/>
    </edge>
    <edge id="2968#5" from="11912" to="13692" priority="10" type="highway.tertiary" shape="4779.77,2523.99,122.80 4795.95,2535.11,122.60 4798.12,2536.04,122.60 4807.36,2540.37,122.50 4816.93,2548.86,122.50 4843.02,2577.17,123.10 4880.81,2616.26,126.00 4884.34,2621.49,127.00 4884.11,2625.11,127.40 4879.20,2632.19,128.08 4874.79,2638.54,129.77 4873.07,2640.98,130.42 4868.75,2644.91,131.70 4864.86,2646.41,132.61 4862.31,2649.67,133.51 4861.66,2652.54,134.15 4866.47,2658.80,135.87 4879.16,2668.68,137.90">
        <lane id="2968#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="195.10" shape="4789.16,2528.50,122.69 4796.73,2533.70,122.60 4798.77,2534.58,122.60 4808.25,2539.02,122.50 4818.05,2547.72,122.50 4844.18,2576.07,123.10 4882.06,2615.25,126.00 4885.97,2621.05,127.00 4885.68,2625.66,127.40 4880.51,2633.10,128.08 4876.10,2639.46,129.77 4874.28,2642.05,130.42 4869.61,2646.30,131.70 4865.85,2647.74,132.61 4863.79,2650.37,133.51 4863.39,2652.16,134.15 4867.61,2657.66,135.87 4876.95,2664.93,137.38"/>
    </edge>
    <edge id="3522#0" from="24750" to="16632" priority="10" type="highway.tertiary" spreadType="center" shape="5076.69,2529.33,73.00 5091.06,2545.79,73.00 5123.29,2581.27,75.05 5123.94,2581.92,75.10 5140.34,2598.53,75.50 5146.63,2604.96,75.70 5158.26,2618.33,77.30 5182.52,2640.97,78.80 5211.76,2665.84,82.85 5218.91,2670.31,83.40 5225.42,2678.34,83.70 5227.52,2680.89,83.80 5229.18,2682.97,83.80 5234.09,2690.08,83.70">
        <lane id="3522#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.71" shape="5080.23,2533.39,73.00 5091.06,2545.79,73.00 5123.29,2581.27,75.05 5123.94,2581.92,75.10 5140.34,2598.53,75.50 5146.63,2604.96,75.70 5158.26,2618.33,77.30 5182.52,2640.97,78.80 5211.76,2665.84,82.85 5218.91,2670.31,83.40 5225.42,2678.34,83.70 5227.52,2680.89,83.80 5229.18,2682.97,83.80 5234.09,2690.08,83.70"/>
    </edge>
    <edge id="3535" from="17615" to="14809" priority="3" type="highway.residential" shape="5187.56,2569.41,67.40 5181.27,2575.00,67.50 5172.63,2577.55,67.50 5164.91,2573.42,68.10 5132.19,2540.90,68.70 5110.57,2520.07,69.20 5099.43,2507.88,69.50">
        <lane id="3535_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.64" shape="5182.53,2576.02,67.49 5182.07,2576.43,67.50 5172.45,2579.27,67.50 5163.95,2574.72,68.10 5131.07,2542.04,68.70 5109.42,2521.19,69.20 5102.06,2513.13,69.40"/>
    </edge>
    <edge id="3547" from="2308" to="21434" priority="3" type="highway.residential" shape="4454.66,2340.94,153.10 4463.77,2342.15,153.00 4469.72,2341.94,152.42 4493.96,2341.09,152.50 4513.76,2343.11,152.20 4522.75,2345.34,152.10 4548.40,2351.74,151.50 4549.44,2352.25,151.50 4567.41,2360.63,150.30 4600.06,2382.93,148.80 4606.03,2386.39,147.10 4607.81,2387.36,146.80 4614.52,2392.57,145.80 4617.57,2395.46,145.70 4619.87,2398.38,145.00 4627.58,2412.94,143.00 4630.65,2415.22,142.80 4639.51,2412.95,142.20 4642.10,2408.50,142.10 4641.19,2401.07,141.90 4635.02,2393.37,141.20 4627.83,2377.56,140.80 4626.12,2371.51,140.21 4625.22,2368.30,139.67 4629.94,2360.92,139.40">
        <lane id="3547_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="250.32" shape="4463.28,2340.47,153.01 4463.85,2340.55,153.00 4469.66,2340.34,152.42 4494.01,2339.49,152.50 4514.04,2341.53,152.20 4523.14,2343.79,152.10 4548.95,2350.23,151.50 4550.13,2350.81,151.50 4568.20,2359.24,150.30 4600.91,2381.58,148.80 4606.82,2385.00,147.10 4608.69,2386.02,146.80 4615.56,2391.35,145.80 4618.75,2394.38,145.70 4621.22,2397.50,145.00 4628.82,2411.87,143.00 4630.99,2413.48,142.80 4638.46,2411.57,142.20 4640.45,2408.16,142.10 4639.66,2401.72,141.90 4633.65,2394.21,141.20 4626.32,2378.11,140.80 4624.58,2371.94,140.21 4623.49,2368.04,139.67 4623.99,2367.25,139.40"/>
    </edge>
    <edge id="3552#1" from="13499" to="2803" priority="3" type="highway.residential" shape="4536.60,2186.81,95.30 4520.35,2190.75,95.50 4475.12,2201.07,93.90 4447.26,2206.56,94.10 4436.18,2205.80,94.20 4428.24,2200.28,94.80 4421.22,2189.47,95.50 4419.65,2188.69,95.50 4415.38,2187.81,95.60 4396.32,2182.33,96.20 4375.33,2180.49,96.70 4348.27,2180.42,99.00 4323.33,2184.81,99.60">
        <lane id="3552#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="218.20" shape="4530.49,2189.94,95.38 4520.72,2192.31,95.50 4475.45,2202.64,93.90 4447.36,2208.17,94.10 4435.63,2207.37,94.20 4427.07,2201.41,94.80 4420.12,2190.71,95.50 4419.12,2190.22,95.50 4415.00,2189.36,95.60 4396.03,2183.91,96.20 4375.26,2182.09,96.70 4348.41,2182.02,99.00 4323.61,2186.39,99.60"/>
    </edge>
    <edge id="3579#0" from="24750" to="13525" priority="10" type="highway.tertiary" spreadType="center" shape="5076.69,2529.33,73.00 5062.01,2512.70,72.50 5047.71,2498.63,72.80 5035.82,2485.79,77.10 5027.29,2476.21,78.20 5023.44,2474.39,78.20 5019.68,2474.97,78.20 5015.92,2478.47,77.70 4997.73,2496.38,78.70">
        <lane id="3579#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="100.90" shape="5073.05,2525.20,72.88 5062.01,2512.70,72.50 5047.71,2498.63,72.80 5035.82,2485.79,77.10 5027.29,2476.21,78.20 5023.44,2474.39,78.20 5019.68,2474.97,78.20 5015.92,2478.47,77.70 5001.66,2492.51,78.70"/>
    </edge>
    <edge id="3586#0" from="13525" to="14365" priority="10" type="highway.tertiary" spreadType="center" shape="4997.73,2496.38,78.70 4983.92,2483.39,78.30 4980.99,2479.09,78.30 4980.94,2475.69,78.20 4982.17,2470.89,78.00 4993.94,2448.64,74.40 4997.59,2443.96,73.70 5001.85,2439.23,72.78 5007.10,2434.43,71.76 5040.35,2403.45,66.20">
        <lane id="3586#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="111.08" shape="4993.80,2492.69,78.59 4983.92,2483.39,78.30 4980.99,2479.09,78.30 4980.94,2475.69,78.20 4982.17,2470.89,78.00 4993.94,2448.64,74.40 4997.59,2443.96,73.70 5001.85,2439.23,72.78 5007.10,2434.43,71.76 5035.28,2408.17,66.20"/>
    </edge>
    <edge id="3598" from="24760" to="16376" priority="3" type="highway.residential" shape="4545.22,2214.84,103.70 4509.13,2216.15,103.00 4483.68,2225.68,106.60">
        <lane id="3598_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.23" shape="4537.50,2216.72,103.55 4509.45,2217.74,103.00 4484.24,2227.18,106.60"/>
    </edge>
    <edge id="3605#3" from="18700" to="2308" priority="10" type="highway.tertiary" shape="4443.72,2402.20,158.40 4444.32,2386.12,157.19 4443.94,2377.78,155.87 4443.71,2372.63,155.30 4446.26,2361.22,154.40 4454.66,2340.94,153.10">
        <lane id="3605#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="53.96" shape="4442.26,2398.49,158.12 4442.72,2386.13,157.19 4442.34,2377.85,155.87 4442.10,2372.49,155.30 4444.73,2360.74,154.40 4450.71,2346.29,153.10"/>
    </edge>
    <edge id="3605#5" from="2308" to="21434" priority="10" type="highway.tertiary" shape="4454.66,2340.94,153.10 4460.76,2328.74,152.26 4467.16,2324.92,151.12 4472.08,2321.98,150.60 4480.67,2320.23,149.60 4559.04,2329.38,144.80 4564.40,2329.88,144.40 4585.87,2332.88,142.90 4599.54,2338.76,141.30 4607.86,2343.96,140.50 4616.72,2349.80,140.10 4620.59,2352.95,139.60 4629.94,2360.92,139.40">
        <lane id="3605#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="181.12" shape="4457.02,2332.63,153.10 4459.54,2327.61,152.26 4466.34,2323.55,151.12 4471.49,2320.47,150.60 4480.60,2318.61,149.60 4559.21,2327.79,144.80 4564.59,2328.29,144.40 4586.30,2331.33,142.90 4600.28,2337.34,141.30 4608.72,2342.61,140.50 4617.67,2348.51,140.10 4621.61,2351.72,139.60 4624.85,2354.48,139.53"/>
    </edge>
    <edge id="3605#7" from="21434" to="11683" priority="10" type="highway.tertiary" shape="4629.94,2360.92,139.40 4642.13,2377.26,138.80 4664.97,2427.06,134.70 4672.76,2443.33,133.50 4679.52,2453.37,133.00">
        <lane id="3605#7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.32" shape="4636.38,2366.88,139.40 4643.51,2376.44,138.80 4666.42,2426.38,134.70 4674.15,2442.53,133.50 4677.68,2447.77,133.00"/>
    </edge>
    <edge id="3605#9" from="11683" to="cluster_1364_5551" priority="10" type="highway.tertiary" shape="4679.52,2453.37,133.00 4688.72,2460.86,132.30 4693.65,2464.96,131.32 4704.75,2474.20,130.00 4716.73,2482.82,128.60 4726.19,2488.63,127.30 4739.98,2496.01,125.80 4746.97,2497.09,124.63 4749.51,2497.39,124.20 4759.79,2492.82,123.80">
        <lane id="3605#9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="76.88" shape="4687.04,2457.43,133.00 4689.73,2459.62,132.30 4694.67,2463.73,131.32 4705.73,2472.93,130.00 4717.62,2481.49,128.60 4726.99,2487.24,127.30 4740.49,2494.47,125.80 4747.20,2495.51,124.63 4749.26,2495.75,124.20 4751.22,2494.88,123.70"/>
    </edge>
    <edge id="3616#0" from="5884" to="14435" priority="10" type="highway.tertiary" shape="5197.67,2733.62,95.30 5185.63,2723.53,94.80 5172.04,2715.75,95.00 5162.75,2710.02,95.20 5119.50,2685.40,97.10 5100.14,2675.93,99.20 5081.68,2667.70,99.70 5068.92,2662.04,101.40 5063.22,2659.46,101.50 5057.85,2657.46,101.90 5041.22,2646.88,103.40 5040.38,2646.44,102.30 5027.90,2636.35,101.20 5009.10,2622.23,101.60 4992.42,2609.75,102.00 4974.98,2596.43,101.60 4950.82,2572.48,101.80 4945.38,2566.87,101.10 4941.36,2563.97,101.10 4910.03,2540.57,100.80 4906.00,2537.66,100.80 4893.99,2527.13,100.50 4892.71,2526.23,100.40 4868.31,2500.40,100.20">
        <lane id="3616#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="399.24" shape="5196.64,2734.85,95.30 5184.71,2724.85,94.80 5171.22,2717.13,95.00 5161.93,2711.40,95.20 5118.75,2686.82,97.10 5099.46,2677.38,99.20 5081.03,2669.16,99.70 5068.27,2663.50,101.40 5062.61,2660.94,101.50 5057.13,2658.90,101.90 5040.37,2648.23,103.40 5039.50,2647.78,102.30 5026.92,2637.61,101.20 5008.14,2623.51,101.60 4991.46,2611.03,102.00 4973.93,2597.64,101.60 4949.68,2573.61,101.80 4944.33,2568.09,101.10 4940.41,2565.26,101.10 4909.07,2541.85,100.80 4905.00,2538.91,100.80 4893.00,2528.39,100.50 4891.66,2527.45,100.40 4873.02,2507.72,100.25"/>
    </edge>
    <edge id="3616#14" from="14222" to="3328" priority="10" type="highway.tertiary" shape="4728.91,2298.16,101.30 4713.63,2285.58,100.90 4709.37,2280.88,100.30 4707.94,2279.29,100.60 4703.20,2272.23,100.00 4686.22,2245.48,98.20">
        <lane id="3616#14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.64" shape="4723.12,2295.46,101.18 4712.52,2286.74,100.90 4708.18,2281.95,100.30 4706.67,2280.28,100.60 4701.86,2273.10,100.00 4687.70,2250.79,98.20"/>
    </edge>
    <edge id="3616#9" from="14435" to="14222" priority="10" type="highway.tertiary" shape="4868.31,2500.40,100.20 4859.10,2484.45,100.80 4853.14,2459.93,100.30 4851.10,2451.47,100.10 4849.51,2446.37,99.90 4846.62,2438.47,99.90 4840.85,2432.39,99.90 4805.93,2394.61,99.90 4805.83,2394.53,99.90 4796.23,2384.22,100.00 4791.42,2378.87,101.50 4786.99,2374.69,101.30 4781.95,2368.96,101.50 4779.28,2364.86,102.40 4773.43,2355.66,103.30 4766.43,2338.55,103.20 4757.56,2325.88,102.30 4753.23,2320.29,101.80 4751.57,2318.31,101.90 4746.29,2313.40,102.40 4739.70,2306.98,101.20 4728.91,2298.16,101.30">
        <lane id="3616#9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="235.15" shape="4863.49,2495.26,100.20 4857.60,2485.05,100.80 4851.59,2460.31,100.30 4849.56,2451.90,100.10 4847.99,2446.88,99.90 4845.23,2439.33,99.90 4839.68,2433.48,99.90 4804.76,2395.70,99.90 4795.05,2385.30,100.00 4790.27,2379.99,101.50 4785.84,2375.80,101.30 4780.67,2369.93,101.50 4777.93,2365.73,102.40 4772.00,2356.40,103.30 4765.02,2339.32,103.20 4756.27,2326.83,102.30 4751.98,2321.28,101.80 4750.41,2319.41,101.90 4745.19,2314.56,102.40 4738.63,2308.17,101.20 4734.61,2304.89,101.24"/>
    </edge>
    <edge id="3621#0" from="18850" to="24688" priority="3" type="highway.residential" shape="4951.20,2524.23,90.80 4977.91,2543.48,86.90 4986.62,2551.34,87.60 5020.96,2582.74,90.10 5054.95,2612.06,88.40">
        <lane id="3621#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.76" shape="4952.14,2522.93,90.80 4978.92,2542.23,86.90 4987.70,2550.16,87.60 5022.02,2581.54,90.10 5050.84,2606.40,88.40"/>
    </edge>
    <edge id="3625#0" from="14222" to="5889" priority="10" type="highway.tertiary" shape="4728.91,2298.16,101.30 4726.06,2306.89,101.38 4726.09,2310.01,101.85 4728.37,2313.64,102.50 4736.15,2320.62,102.30 4743.27,2326.57,102.30 4750.80,2334.57,103.30 4760.42,2346.48,104.50 4764.83,2354.36,105.80 4766.53,2359.66,106.46 4767.42,2362.43,106.96 4765.85,2366.86,107.78 4758.77,2372.60,108.20">
        <lane id="3625#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="79.53" shape="4727.74,2306.90,101.38 4727.66,2307.14,101.38 4727.69,2309.54,101.85 4729.61,2312.60,102.50 4737.20,2319.41,102.30 4744.37,2325.40,102.30 4752.01,2333.52,103.30 4761.75,2345.58,104.50 4766.30,2353.72,105.80 4768.05,2359.17,106.46 4769.11,2362.46,106.96 4767.21,2367.82,107.78 4765.33,2369.34,108.20"/>
    </edge>
    <edge id="3625#1" from="5889" to="16117" priority="10" type="highway.tertiary" shape="4758.77,2372.60,108.20 4750.75,2372.60,108.52 4747.35,2370.05,109.08 4745.21,2367.50,109.52 4740.63,2362.04,110.00 4733.34,2351.75,110.80 4727.96,2345.45,111.60 4716.97,2333.94,111.90 4695.79,2316.39,114.00 4683.88,2307.27,114.90 4671.27,2300.80,114.70">
        <lane id="3625#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="103.98" shape="4753.26,2374.20,108.20 4750.22,2374.20,108.52 4746.24,2371.22,109.08 4743.98,2368.53,109.52 4739.36,2363.02,110.00 4732.08,2352.73,110.80 4726.77,2346.52,111.60 4715.88,2335.11,111.90 4694.79,2317.64,114.00 4683.02,2308.63,114.90 4677.47,2305.78,114.81"/>
    </edge>
    <edge id="3625#2" from="16117" to="18739" priority="10" type="highway.tertiary" shape="4671.27,2300.80,114.70 4630.68,2268.86,117.00 4597.65,2253.60,119.20 4592.44,2252.19,120.10 4583.23,2249.78,121.10 4569.87,2250.68,122.40 4532.95,2258.37,123.60 4509.63,2253.40,125.20 4487.57,2257.47,127.30 4475.02,2263.82,128.50 4470.96,2268.44,129.61 4470.32,2280.01,130.50">
        <lane id="3625#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="215.23" shape="4665.40,2298.21,114.70 4629.84,2270.23,117.00 4597.10,2255.11,119.20 4592.03,2253.74,120.10 4583.08,2251.39,121.10 4570.09,2252.27,122.40 4532.95,2260.01,123.60 4509.61,2255.03,125.20 4488.09,2259.00,127.30 4476.02,2265.11,128.50 4472.53,2269.08,129.61 4472.36,2272.19,130.50"/>
    </edge>
    <edge id="3625#4" from="18739" to="21434" priority="10" type="highway.tertiary" shape="4470.32,2280.01,130.50 4481.23,2278.39,130.80 4499.19,2274.64,131.10 4512.18,2274.07,132.10 4521.95,2275.93,132.90 4557.60,2291.50,135.70 4569.83,2298.20,137.00 4578.82,2303.04,137.40 4596.89,2315.40,138.70 4608.78,2326.94,138.70 4616.87,2334.74,139.20 4626.45,2344.29,139.40 4632.43,2349.50,139.80 4634.22,2352.55,139.80 4629.94,2360.92,139.40">
        <lane id="3625#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="187.56" shape="4477.92,2277.26,130.50 4480.95,2276.81,130.80 4498.99,2273.05,131.10 4512.30,2272.46,132.10 4522.43,2274.39,132.90 4558.31,2290.06,135.70 4570.59,2296.79,137.00 4579.65,2301.67,137.40 4597.91,2314.16,138.70 4609.89,2325.79,138.70 4617.99,2333.60,139.20 4627.54,2343.12,139.40 4633.68,2348.47,139.80 4636.04,2352.50,139.80 4635.01,2354.52,139.40"/>
    </edge>
    <edge id="3635" from="cluster_136_17440" to="20360" priority="3" type="highway.residential" shape="4907.28,2392.11,85.00 4920.58,2411.56,84.40 4951.10,2452.17,83.10">
        <lane id="3635_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="67.15" shape="4912.64,2397.12,84.82 4921.88,2410.63,84.40 4952.38,2451.21,83.10"/>
    </edge>
    <edge id="3720#0" from="22601" to="6142" priority="3" type="highway.residential" spreadType="center" shape="4426.91,2053.13,96.10 4434.49,2055.36,96.00 4440.46,2058.72,95.26 4443.47,2063.04,94.69 4446.30,2067.10,94.40 4449.28,2074.70,93.10 4449.05,2079.63,92.30 4437.58,2104.44,91.00 4436.97,2108.30,90.50 4438.42,2113.00,89.90 4441.61,2116.78,89.00 4449.91,2115.15,88.00 4462.02,2103.91,86.20 4471.71,2090.43,84.80 4480.74,2081.91,83.00 4488.89,2077.65,82.80 4493.29,2080.21,82.70 4494.50,2082.82,82.70 4493.47,2086.61,82.60 4487.11,2088.60,82.30 4478.13,2094.48,80.90 4474.56,2101.77,80.10 4473.20,2111.60,79.50 4474.54,2121.31,77.47 4479.74,2135.96,76.10">
        <lane id="3720#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="204.97" shape="4431.50,2054.48,96.04 4434.49,2055.36,96.00 4440.46,2058.72,95.26 4443.47,2063.04,94.69 4446.30,2067.10,94.40 4449.28,2074.70,93.10 4449.05,2079.63,92.30 4437.58,2104.44,91.00 4436.97,2108.30,90.50 4438.42,2113.00,89.90 4441.61,2116.78,89.00 4449.91,2115.15,88.00 4462.02,2103.91,86.20 4471.71,2090.43,84.80 4480.74,2081.91,83.00 4488.89,2077.65,82.80 4493.29,2080.21,82.70 4494.50,2082.82,82.70 4493.47,2086.61,82.60 4487.11,2088.60,82.30 4478.13,2094.48,80.90 4474.56,2101.77,80.10 4473.20,2111.60,79.50 4474.54,2121.31,77.47 4477.55,2129.80,76.10"/>
    </edge>
    <edge id="4115#0" from="24012" to="11793" priority="3" type="highway.residential" shape="4873.79,1879.79,3.30 5023.17,1899.12,3.30 5025.47,1899.42,3.07 5046.23,1902.10,1.70">
        <lane id="4115#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="159.41" shape="4881.22,1879.14,3.30 5023.38,1897.53,3.30 5025.68,1897.83,3.07 5039.24,1899.58,1.70"/>
    </edge>
    <edge id="4115#1" from="11793" to="5138" priority="3" type="highway.residential">
        <lane id="4115#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.85" shape="5053.52,1901.43,1.76 5061.31,1902.44,1.84"/>
    </edge>
    <edge id="4115#2" from="5138" to="4811" priority="3" type="highway.residential">
        <lane id="4115#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.56" shape="5075.59,1904.29,1.90 5164.41,1915.77,1.90"/>
    </edge>
    <edge id="4117#2" from="347" to="cluster_12076_9428" priority="3" type="highway.residential" shape="4440.93,1623.74,27.00 4447.28,1611.87,26.15 4449.85,1607.75,25.52 4451.26,1603.01,24.87 4453.61,1598.91,24.26 4456.98,1594.08,23.50 4462.02,1586.87,22.30 4463.47,1579.54,22.40 4466.92,1562.75,22.90 4476.04,1486.78,21.40 4477.92,1466.29,21.90 4480.11,1460.81,22.00 4485.29,1453.98,22.20 4491.00,1448.05,22.40 4510.95,1437.03,20.70 4524.59,1431.61,20.40">
        <lane id="4117#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="215.57" shape="4440.88,1620.45,26.82 4445.89,1611.07,26.15 4448.38,1607.09,25.52 4449.78,1602.38,24.87 4452.26,1598.05,24.26 4455.67,1593.16,23.50 4460.52,1586.23,22.30 4461.90,1579.22,22.40 4465.34,1562.49,22.90 4474.45,1486.61,21.40 4476.35,1465.91,21.90 4478.70,1460.02,22.00 4484.07,1452.94,22.20 4490.01,1446.77,22.40 4510.27,1435.58,20.70 4516.93,1432.93,20.55"/>
    </edge>
    <edge id="4121" from="4811" to="7488" priority="3" type="highway.residential" shape="5171.08,1918.25,1.90 5181.20,1858.08,1.90 5194.44,1779.46,1.90">
        <lane id="4121_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.81" shape="5170.65,1911.15,1.90 5179.62,1857.81,1.90 5192.86,1779.19,1.90"/>
    </edge>
    <edge id="4124" from="4811" to="7882" priority="3" type="highway.residential" shape="5171.08,1918.25,1.90 5210.04,1932.33,1.90 5291.44,1961.72,1.90">
        <lane id="4124_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="121.45" shape="5177.76,1918.96,1.90 5210.58,1930.83,1.90 5291.98,1960.22,1.90"/>
    </edge>
    <edge id="4129" from="2082" to="26127" priority="3" type="highway.residential">
        <lane id="4129_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="131.50" shape="5217.65,1651.87,0.50 5239.15,1522.14,0.50"/>
    </edge>
    <edge id="4131#0" from="13499" to="24760" priority="3" type="highway.residential" shape="4536.60,2186.81,95.30 4541.90,2198.75,97.90 4545.22,2214.84,103.70">
        <lane id="4131#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.52" shape="4541.25,2193.35,95.30 4543.43,2198.26,97.90 4545.21,2206.89,103.70"/>
    </edge>
    <edge id="4131#1" from="24760" to="7138" priority="3" type="highway.residential" shape="4545.22,2214.84,103.70 4554.65,2216.24,103.70 4562.26,2212.26,103.70 4576.35,2203.58,103.70 4598.19,2192.72,103.70 4614.52,2181.96,103.70 4619.74,2182.07,100.30 4631.53,2185.59,100.80 4638.93,2190.31,100.80 4644.06,2193.58,100.19 4652.29,2200.37,99.80">
        <lane id="4131#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="111.19" shape="4551.62,2214.17,103.70 4554.37,2214.58,103.70 4561.47,2210.87,103.70 4575.57,2202.18,103.70 4597.39,2191.33,103.70 4614.06,2180.35,103.70 4619.99,2180.47,100.30 4632.20,2184.12,100.80 4639.79,2188.96,100.80 4645.00,2192.28,100.19 4648.62,2195.27,99.80"/>
    </edge>
    <edge id="4131#3" from="7138" to="24569" priority="3" type="highway.residential" shape="4652.29,2200.37,99.80 4661.78,2203.45,99.36 4663.76,2204.18,99.13 4675.71,2208.57,98.70 4691.78,2216.95,97.50 4699.82,2227.17,97.70">
        <lane id="4131#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.44" shape="4659.18,2200.92,99.80 4662.28,2201.93,99.36 4664.31,2202.68,99.13 4676.36,2207.10,98.70 4692.82,2215.69,97.50 4695.62,2219.25,97.57"/>
    </edge>
    <edge id="4135" from="3328" to="7138" priority="3" type="highway.residential" shape="4686.22,2245.48,98.20 4670.21,2229.40,98.20 4657.93,2218.00,98.20 4651.31,2211.27,99.17 4649.25,2207.92,99.57 4652.29,2200.37,99.80">
        <lane id="4135_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="46.30" shape="4678.02,2239.51,98.20 4669.10,2230.55,98.20 4656.81,2219.15,98.20 4650.04,2212.26,99.17 4647.46,2208.07,99.57 4648.30,2205.99,99.63"/>
    </edge>
    <edge id="423" from="20676" to="6447" priority="3" type="highway.residential" shape="5337.37,1556.84,0.90 5358.80,1581.89,0.90 5546.71,1798.61,1.80">
        <lane id="423_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="313.98" shape="5342.37,1560.22,0.90 5360.01,1580.85,0.90 5547.92,1797.56,1.80"/>
    </edge>
    <edge id="425" from="5800" to="cluster_23464_7796" priority="3" type="highway.residential" shape="5081.50,2076.08,50.50 5117.96,2062.41,49.00 5124.35,2060.73,48.40 5130.53,2062.87,47.90 5139.47,2069.82,46.80 5148.97,2077.43,46.40">
        <lane id="425_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="62.89" shape="5088.45,2071.77,50.50 5117.47,2060.88,49.00 5124.41,2059.06,48.40 5131.30,2061.44,47.90 5140.46,2068.56,46.80 5144.90,2072.12,46.90"/>
    </edge>
    <edge id="429#0" from="26127" to="20676" priority="3" type="highway.residential" shape="5241.85,1515.61,0.50 5275.73,1519.68,1.10 5305.34,1556.02,1.00 5311.44,1559.99,1.00 5317.65,1562.54,0.90 5325.33,1563.36,0.90 5337.37,1556.84,0.90">
        <lane id="429#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="102.75" shape="5248.88,1514.84,0.62 5276.56,1518.17,1.10 5306.42,1554.82,1.00 5312.19,1558.57,1.00 5318.05,1560.97,0.90 5325.01,1561.72,0.90 5331.49,1558.20,0.90"/>
    </edge>
    <edge id="429#1" from="20676" to="25170" priority="3" type="highway.residential">
        <lane id="429#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.76" shape="5339.14,1551.25,0.90 5344.94,1542.46,3.10"/>
    </edge>
    <edge id="4334#0" from="14435" to="146" priority="3" type="highway.residential" shape="4868.31,2500.40,100.20 4880.84,2494.94,98.64 4891.88,2489.90,95.32 4896.47,2488.15,93.97 4907.20,2482.20,90.61 4909.65,2480.84,90.20 4933.37,2464.43,90.20 4945.75,2477.12,83.90 4967.42,2498.56,83.90">
        <lane id="4334#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="119.01" shape="4875.51,2495.52,100.20 4880.19,2493.48,98.64 4891.26,2488.42,95.32 4895.79,2486.70,93.97 4906.42,2480.80,90.61 4908.80,2479.48,90.20 4933.57,2462.35,90.20 4946.89,2475.99,83.90 4968.55,2497.42,83.90"/>
    </edge>
    <edge id="4335" from="146" to="14435" priority="3" type="highway.residential" shape="4967.42,2498.56,83.90 4945.75,2477.12,83.90 4933.37,2464.43,90.20 4909.65,2480.84,90.20 4907.20,2482.20,90.61 4896.47,2488.15,93.97 4891.88,2489.90,95.32 4880.84,2494.94,98.64 4868.31,2500.40,100.20">
        <lane id="4335_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="114.43" shape="4966.29,2499.70,83.90 4944.61,2478.25,83.90 4933.17,2466.51,90.20 4910.50,2482.20,90.20 4907.98,2483.60,90.61 4897.15,2489.60,93.97 4892.50,2491.38,95.32 4881.49,2496.40,98.64 4876.79,2498.45,100.20"/>
    </edge>
    <edge id="434#1" from="14056" to="5837" priority="3" type="highway.residential">
        <lane id="434#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.67" shape="4668.29,1608.33,4.99 4670.58,1587.79,5.51"/>
    </edge>
    <edge id="434#2" from="5837" to="20341" priority="3" type="highway.residential">
        <lane id="434#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.74" shape="4672.66,1573.65,5.56 4674.62,1563.09,5.34"/>
    </edge>
    <edge id="434#3" from="20341" to="21223" priority="3" type="highway.residential" shape="4677.46,1556.54,5.20 4681.30,1534.19,4.10 4685.06,1520.28,5.00 4687.18,1511.10,5.60">
        <lane id="434#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.18" shape="4677.15,1548.87,5.20 4679.74,1533.85,4.10 4683.51,1519.89,5.00 4685.62,1510.74,5.60"/>
    </edge>
    <edge id="438" from="9401" to="11375" priority="3" type="highway.residential" spreadType="center" shape="4851.15,1390.44,4.30 4842.46,1393.87,3.83 4837.78,1396.93,3.40 4832.73,1400.51,3.80 4826.93,1405.96,3.30 4819.96,1412.00,3.00 4812.58,1418.31,3.40 4810.83,1419.81,3.66 4799.31,1426.58,4.40">
        <lane id="438_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="54.31" shape="4848.63,1391.44,4.16 4842.46,1393.87,3.83 4837.78,1396.93,3.40 4832.73,1400.51,3.80 4826.93,1405.96,3.30 4819.96,1412.00,3.00 4812.58,1418.31,3.40 4810.83,1419.81,3.66 4805.16,1423.14,4.40"/>
    </edge>
    <edge id="545" from="25062" to="11793" priority="3" type="highway.residential">
        <lane id="545_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.83" shape="5042.90,1913.78,2.40 5043.60,1909.05,1.70"/>
    </edge>
    <edge id="547#0" from="15148" to="12461" priority="3" type="highway.residential" shape="4889.74,1420.08,2.30 4918.97,1427.99,3.10 4977.81,1443.54,2.40">
        <lane id="547#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="79.06" shape="4896.27,1420.19,2.47 4919.38,1426.44,3.10 4972.66,1440.52,2.47"/>
    </edge>
    <edge id="547#1" from="12461" to="26127" priority="3" type="highway.residential" shape="4977.81,1443.54,2.40 5031.61,1457.84,2.80 5040.64,1452.65,1.80 5055.89,1443.38,1.90 5107.82,1456.91,1.40 5191.17,1478.92,1.40 5189.64,1501.09,1.80 5241.85,1515.61,0.50">
        <lane id="547#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="290.64" shape="4981.11,1442.76,2.42 5031.38,1456.12,2.80 5039.83,1451.27,1.80 5055.64,1441.66,1.90 5108.23,1455.36,1.40 5192.86,1477.71,1.40 5191.33,1499.90,1.80 5235.82,1512.27,0.66"/>
    </edge>
    <edge id="726" from="23580" to="-107208" priority="3" type="highway.residential" shape="4556.47,1693.94,8.55 4551.03,1698.02,8.55 4546.19,1701.68,8.60 4542.07,1704.79,8.60 4535.17,1710.16,8.60">
        <lane id="726_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.89" shape="4552.98,1698.55,8.55 4551.99,1699.30,8.55 4547.15,1702.96,8.60 4543.04,1706.06,8.60 4541.91,1706.94,8.60"/>
    </edge>
    <edge id="731#0" from="848" to="-107208" priority="3" type="highway.residential" shape="4573.29,1760.24,8.60 4540.05,1716.83,8.70 4535.17,1710.16,8.60">
        <lane id="731#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.87" shape="4572.02,1761.21,8.60 4538.77,1717.79,8.70 4538.07,1716.84,8.69"/>
    </edge>
    <edge id="731#1" from="-107208" to="23975" priority="3" type="highway.residential" shape="4535.17,1710.16,8.60 4530.67,1704.00,8.65 4527.33,1699.47,9.35 4490.81,1649.86,11.00 4490.10,1648.41,11.00 4490.06,1646.51,11.00 4490.92,1644.29,11.29 4492.41,1640.42,11.82 4499.01,1632.21,13.16 4508.51,1621.26,14.15">
        <lane id="731#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="98.39" shape="4529.57,1705.21,8.65 4529.38,1704.95,8.65 4526.04,1700.42,9.35 4489.44,1650.69,11.00 4488.51,1648.80,11.00 4488.45,1646.23,11.00 4489.43,1643.71,11.29 4491.01,1639.61,11.82 4497.78,1631.18,13.16 4502.93,1625.25,14.15"/>
    </edge>
    <edge id="732" from="4403" to="6359" priority="3" type="highway.residential" shape="4793.46,1870.09,2.80 4782.01,1868.09,2.73 4778.55,1865.48,2.30 4776.56,1863.99,2.30 4771.42,1857.01,2.30 4765.62,1846.52,2.30 4750.91,1808.13,2.30 4745.64,1774.04,2.30 4744.70,1721.59,2.00 4745.65,1696.86,1.90 4751.76,1687.47,1.80 4768.86,1685.59,1.70 4794.02,1688.31,1.85">
        <lane id="732_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="227.80" shape="4782.39,1869.78,2.74 4781.35,1869.60,2.73 4777.59,1866.76,2.30 4775.41,1865.13,2.30 4770.07,1857.88,2.30 4764.17,1847.20,2.30 4749.35,1808.54,2.30 4744.04,1774.18,2.30 4743.10,1721.57,2.00 4744.07,1696.36,1.90 4750.83,1685.96,1.80 4768.86,1683.98,1.70 4782.31,1685.43,1.78"/>
    </edge>
    <edge id="735#0" from="17518" to="6142" priority="3" type="highway.residential" spreadType="center" shape="4585.30,2103.97,73.00 4561.52,2125.00,73.40 4552.76,2131.08,73.60 4544.36,2136.71,73.80 4515.70,2144.88,74.00 4492.07,2149.27,74.50 4486.92,2147.45,74.80 4482.54,2143.77,75.58 4479.74,2135.96,76.10">
        <lane id="735#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="115.88" shape="4581.51,2107.32,73.06 4561.52,2125.00,73.40 4552.76,2131.08,73.60 4544.36,2136.71,73.80 4515.70,2144.88,74.00 4492.07,2149.27,74.50 4486.92,2147.45,74.80 4482.54,2143.77,75.58 4481.43,2140.68,76.10"/>
    </edge>
    <edge id="735#1" from="6142" to="7355" priority="3" type="highway.residential" spreadType="center" shape="4479.74,2135.96,76.10 4492.43,2123.26,75.04 4498.32,2122.06,74.40 4509.50,2119.79,74.20 4526.42,2115.51,73.40 4532.97,2111.91,73.00 4539.02,2104.44,72.40 4551.40,2085.16,70.90 4557.36,2076.29,70.70">
        <lane id="735#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.19" shape="4484.36,2131.34,76.10 4492.43,2123.26,75.04 4498.32,2122.06,74.40 4509.50,2119.79,74.20 4526.42,2115.51,73.40 4532.97,2111.91,73.00 4539.02,2104.44,72.40 4551.40,2085.16,70.90 4556.82,2077.09,70.72"/>
    </edge>
    <edge id="756#0" from="4484" to="5817" priority="3" type="highway.residential" shape="5377.71,2171.89,34.10 5354.94,2145.14,36.20 5346.74,2132.12,36.40">
        <lane id="756#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.42" shape="5370.39,2165.76,34.10 5353.65,2146.09,36.20 5345.39,2132.97,36.40"/>
    </edge>
    <edge id="785#0" from="26241" to="5963" priority="3" type="highway.residential" shape="4941.33,2223.55,70.80 4931.99,2231.47,70.90 4927.08,2236.75,70.20 4925.89,2238.14,71.30 4922.22,2244.13,71.70 4921.87,2244.76,71.60 4921.04,2252.06,71.81 4920.66,2255.38,72.18 4922.16,2264.69,72.70">
        <lane id="785#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.01" shape="4935.65,2230.47,70.87 4933.10,2232.63,70.90 4928.26,2237.83,70.20 4927.19,2239.08,71.30 4923.59,2244.96,71.70 4923.42,2245.26,71.60 4922.63,2252.24,71.81 4922.27,2255.34,72.18 4922.92,2259.37,72.70"/>
    </edge>
    <edge id="785#1" from="5963" to="15875" priority="3" type="highway.residential" shape="4922.16,2264.69,72.70 4911.89,2282.70,74.70 4902.35,2290.44,75.40">
        <lane id="785#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.82" shape="4919.13,2273.23,72.70 4913.13,2283.75,74.70 4908.86,2287.22,75.40"/>
    </edge>
    <edge id="785#2" from="15875" to="cluster_12458_18735" priority="3" type="highway.residential" shape="4902.35,2290.44,75.40 4886.51,2302.45,78.07 4881.49,2306.28,79.39 4860.45,2322.36,81.80">
        <lane id="785#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.00" shape="4897.66,2296.00,75.40 4887.48,2303.72,78.07 4882.46,2307.55,79.39 4867.29,2319.15,83.30"/>
    </edge>
    <edge id="785#5" from="cluster_12458_18735" to="9337" priority="3" type="highway.residential" shape="4853.04,2327.92,84.80 4840.81,2337.16,87.10">
        <lane id="785#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.99" shape="4848.78,2333.14,83.30 4847.83,2333.86,87.10"/>
    </edge>
    <edge id="910#6" from="cluster_16672_19169_20280_7622" to="24207" priority="3" type="highway.residential" spreadType="center" shape="5479.23,2526.33,5.80 5472.97,2479.98,5.80 5469.78,2452.57,7.00 5467.57,2437.90,7.00 5464.27,2429.67,7.00 5463.50,2427.77,7.22 5458.42,2423.16,7.96 5449.95,2418.42,8.40">
        <lane id="910#6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="104.36" shape="5478.32,2519.58,5.80 5472.97,2479.98,5.80 5469.78,2452.57,7.00 5467.57,2437.90,7.00 5464.27,2429.67,7.00 5463.50,2427.77,7.22 5458.42,2423.16,7.96 5454.85,2421.16,8.40"/>
    </edge>
    <edge id="933" from="20835" to="7021" priority="10" type="highway.tertiary" spreadType="center">
        <lane id="933_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.70" shape="5074.49,2416.32,63.80 5100.22,2436.34,66.30"/>
    </edge>
    <edge id="995" from="cluster_17017_4504" to="21592" priority="3" type="highway.residential" shape="4958.60,2040.02,54.20 4945.84,2047.69,55.57 4938.34,2055.86,57.60 4935.93,2058.48,58.08 4916.38,2079.77,61.00">
        <lane id="995_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.20" shape="4952.59,2045.50,54.30 4946.86,2048.94,55.57 4939.52,2056.94,57.60 4937.11,2059.56,58.08 4922.52,2075.45,61.00"/>
    </edge>

    <tlLogic id="11141" type="static" programID="0" offset="0">
        <phase duration="42" state="Grr"/>
        <phase duration="3"  state="yrr"/>
        <phase duration="42" state="rGG"/>
        <phase duration="3"  state="ryy"/>
    </tlLogic>
    <tlLogic id="15335" type="static" programID="0" offset="0">
        <phase duration="42" state="GGr"/>
        <phase duration="3"  state="Gyr"/>
        <phase duration="42" state="GrG"/>
        <phase duration="3"  state="Gry"/>
    </tlLogic>
    <tlLogic id="19418" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="9424" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGGg"/>
        <phase duration="3"  state="yyrrGyy"/>
        <phase duration="42" state="rrGGGrr"/>
        <phase duration="3"  state="rryyGrr"/>
    </tlLogic>
    <tlLogic id="cluster_5604_5747" type="static" programID="0" offset="0">
        <phase duration="41" state="GgrrGGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="41" state="rrGgrrGGg"/>
        <phase duration="3"  state="rryyrryyy"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>

    <junction id="-107208" type="priority" x="4535.17" y="1710.16" z="8.60" incLanes="731#0_0 726_0 -731#1_0" intLanes=":-107208_0_0 :-107208_6_0 :-107208_2_0 :-107208_3_0 :-107208_4_0 :-107208_5_0" shape="4536.78,1717.78,8.60 4541.95,1714.01,8.60 4541.00,1711.93,8.60 4541.00,1710.94,8.60 4541.32,1709.99,8.60 4541.95,1709.08,8.60 4542.90,1708.20,8.60 4538.96,1703.15,8.60 4536.95,1704.16,8.60 4536.01,1704.19,8.60 4535.11,1703.90,8.60 4534.26,1703.30,8.60 4533.45,1702.38,8.60 4528.28,1706.15,8.60">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1046" type="priority" x="4967.19" y="2239.19" z="67.60" incLanes="-427919#1_0 1453#5_0" intLanes=":1046_0_0 :1046_1_0" shape="4965.35,2241.95,67.60 4968.77,2236.41,67.60 4968.32,2236.15,67.60 4965.13,2241.70,67.60 4965.23,2241.77,67.60 4965.25,2241.81,67.60 4965.30,2241.90,67.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="10544" type="dead_end" x="5474.22" y="2398.93" z="7.20" incLanes="" intLanes="" shape="5473.08,2397.80,7.20 5475.36,2400.06,7.20"/>
    <junction id="10562" type="priority" x="4977.53" y="2339.82" z="71.50" incLanes="1451_0" intLanes=":10562_0_0" shape="4977.53,2339.82,71.50 4980.11,2337.92,71.50 4977.53,2339.82,71.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="10712" type="dead_end" x="5421.97" y="2286.05" z="10.70" incLanes="1363#4_0" intLanes="" shape="5420.38,2285.89,10.70 5423.56,2286.21,10.70"/>
    <junction id="10806" type="priority" x="5278.13" y="2276.82" z="34.80" incLanes="1392#3_0 -1388#2_0 -1392#4_0" intLanes=":10806_0_0 :10806_6_0 :10806_2_0 :10806_3_0 :10806_4_0 :10806_5_0" shape="5280.20,2284.91,34.80 5285.32,2281.07,34.80 5284.38,2279.08,34.80 5284.40,2278.19,34.80 5284.75,2277.38,34.80 5285.43,2276.63,34.80 5286.44,2275.96,34.80 5283.39,2270.33,34.80 5280.66,2271.31,34.80 5279.46,2271.34,34.80 5278.36,2271.06,34.80 5277.38,2270.48,34.80 5276.50,2269.58,34.80 5271.47,2273.55,34.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="10889" type="priority" x="5388.82" y="2589.07" z="20.00" incLanes="1328#0_0" intLanes=":10889_0_0" shape="5388.82,2589.07,20.00 5391.97,2588.52,20.00 5388.82,2589.07,20.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="11071" type="priority" x="5217.96" y="2193.83" z="42.80" incLanes="1392#5_0 1313#2_0 -1313#0_0 1325#0_0" intLanes=":11071_0_0 :11071_1_0 :11071_2_0 :11071_3_0 :11071_4_0 :11071_12_0 :11071_6_0 :11071_7_0 :11071_8_0 :11071_9_0 :11071_10_0 :11071_13_0" shape="5217.43,2203.13,42.80 5223.55,2201.28,42.80 5222.98,2197.70,42.80 5223.16,2196.21,42.80 5223.66,2194.93,42.80 5224.48,2193.86,42.80 5225.60,2192.98,42.80 5222.32,2187.49,42.80 5220.16,2188.27,42.80 5219.17,2188.21,42.80 5218.25,2187.86,42.80 5217.40,2187.21,42.80 5216.61,2186.26,42.80 5211.35,2189.90,42.80 5212.12,2192.14,42.80 5211.94,2193.28,42.80 5211.38,2194.45,42.80 5210.45,2195.63,42.80 5209.14,2196.82,42.80 5213.15,2201.81,42.80 5215.01,2200.84,42.80 5215.78,2200.88,42.80 5216.44,2201.28,42.80 5216.99,2202.03,42.80">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="11131" type="priority" x="4716.04" y="1420.31" z="11.90" incLanes="-1601_0 -2816#0_0" intLanes=":11131_0_0 :11131_1_0 :11131_2_0 :11131_3_0" shape="4717.75,1413.27,11.90 4714.55,1413.22,11.90 4713.83,1415.50,11.90 4712.96,1416.34,11.90 4711.75,1416.99,11.90 4710.20,1417.44,11.90 4708.31,1417.70,11.90 4708.81,1424.08,11.90 4711.01,1424.35,11.90 4711.78,1424.85,11.90 4712.33,1425.58,11.90 4712.64,1426.56,11.90 4712.74,1427.77,11.90 4719.14,1427.86,11.90 4719.06,1424.74,11.90 4718.80,1422.45,11.90 4718.08,1418.68,11.90 4717.82,1416.39,11.90">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="11141" type="traffic_light" x="5052.20" y="2367.58" z="62.60" incLanes="1481_0 1459#0_0" intLanes=":11141_0_0 :11141_1_0 :11141_2_0" shape="5054.49,2373.86,62.60 5057.14,2372.07,62.60 5055.80,2369.08,62.60 5055.63,2367.59,62.60 5055.79,2366.10,62.60 5056.28,2364.62,62.60 5057.11,2363.13,62.60 5054.46,2361.35,62.60 5052.98,2362.82,62.60 5052.24,2363.00,62.60 5051.51,2362.81,62.60 5050.78,2362.25,62.60 5050.05,2361.31,62.60 5047.37,2363.05,62.60 5048.68,2366.10,62.60 5048.85,2367.63,62.60 5048.70,2369.17,62.60 5048.23,2370.71,62.60 5047.44,2372.26,62.60 5050.16,2373.94,62.60 5051.57,2372.42,62.60 5052.29,2372.22,62.60 5053.02,2372.39,62.60 5053.75,2372.94,62.60">
        <request index="0" response="000" foes="110" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="11178" type="priority" x="4753.41" y="2239.99" z="88.80" incLanes="1470#2_0 -1463#1_0 1463#0_0" intLanes=":11178_0_0 :11178_1_0 :11178_2_0 :11178_3_0" shape="4756.93,2246.51,88.80 4759.35,2244.41,88.80 4758.23,2242.44,88.80 4758.14,2241.48,88.80 4758.37,2240.56,88.80 4758.91,2239.66,88.80 4759.76,2238.78,88.80 4755.61,2233.91,88.80 4747.06,2241.39,88.80 4751.34,2246.15,88.80 4753.28,2245.01,88.80 4754.22,2244.91,88.80 4755.14,2245.12,88.80 4756.05,2245.66,88.80">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="11226" type="priority" x="4588.72" y="1605.51" z="7.20" incLanes="1778#1_0 -1687#1_0 -1778#2_0 1687#0_0" intLanes=":11226_0_0 :11226_1_0 :11226_12_0 :11226_3_0 :11226_4_0 :11226_5_0 :11226_6_0 :11226_7_0 :11226_13_0 :11226_9_0 :11226_10_0 :11226_11_0" shape="4595.45,1609.59,7.20 4596.26,1603.24,7.20 4594.05,1602.49,7.20 4593.31,1601.81,7.20 4592.83,1600.93,7.20 4592.59,1599.84,7.20 4592.60,1598.55,7.20 4586.23,1597.94,7.20 4585.57,1600.10,7.20 4584.95,1600.81,7.20 4584.13,1601.26,7.20 4583.10,1601.47,7.20 4581.88,1601.43,7.20 4581.09,1607.78,7.20 4583.28,1608.50,7.20 4583.99,1609.15,7.20 4584.45,1609.99,7.20 4584.66,1611.03,7.20 4584.62,1612.25,7.20 4590.96,1613.08,7.20 4591.69,1610.92,7.20 4592.34,1610.21,7.20 4593.19,1609.75,7.20 4594.22,1609.55,7.20">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="11281" type="priority" x="5071.34" y="2262.29" z="54.00" incLanes="1456#0_0 1427#1_0 -1456#1_0" intLanes=":11281_0_0 :11281_6_0 :11281_2_0 :11281_3_0 :11281_4_0 :11281_5_0" shape="5071.19,2269.58,54.00 5077.00,2266.90,54.00 5076.55,2264.50,54.00 5076.84,2263.33,54.00 5077.46,2262.16,54.00 5078.42,2261.01,54.00 5079.72,2259.87,54.00 5075.81,2254.80,54.00 5073.88,2255.75,54.00 5073.04,2255.72,54.00 5072.29,2255.34,54.00 5071.63,2254.63,54.00 5071.06,2253.57,54.00 5065.18,2256.11,54.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="11375" type="priority" x="4799.31" y="1426.58" z="4.40" incLanes="438_0 1727#0_0" intLanes=":11375_0_0 :11375_1_0" shape="4805.97,1424.52,4.40 4804.35,1421.76,4.40 4803.71,1421.17,4.40 4800.83,1419.78,4.40 4799.59,1422.58,4.40 4799.16,1423.57,4.40 4798.67,1424.52,4.40 4797.98,1425.61,4.40 4796.94,1427.02,4.40 4799.46,1428.99,4.40 4801.47,1426.89,4.40 4802.35,1426.34,4.40 4803.31,1425.88,4.40 4804.48,1425.33,4.40">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="11382" type="priority" x="4528.71" y="1415.92" z="20.35" incLanes="2128#1_0 2131#10_0" intLanes=":11382_0_0 :11382_1_0" shape="4532.88,1418.06,20.35 4533.28,1414.88,20.35 4530.40,1414.46,20.35 4529.40,1414.19,20.35 4528.45,1413.79,20.35 4527.36,1413.20,20.35 4525.93,1412.34,20.35 4524.26,1415.07,20.35 4525.59,1416.29,20.35 4525.98,1417.02,20.35 4526.17,1417.84,20.35 4526.16,1418.74,20.35 4525.97,1419.72,20.35 4529.05,1420.60,20.35 4529.84,1419.02,20.35 4530.42,1418.50,20.35 4531.12,1418.17,20.35 4531.94,1418.02,20.35">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="11399" type="priority" x="5042.13" y="2449.64" z="69.10" incLanes="-1425_0" intLanes=":11399_0_0" shape="5042.13,2449.64,69.10 5044.57,2451.71,69.10 5042.13,2449.64,69.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="11683" type="priority" x="4679.52" y="2453.37" z="133.00" incLanes="-3605#9_0 3605#7_0 -1441_0" intLanes=":11683_0_0 :11683_1_0 :11683_2_0 :11683_6_0 :11683_4_0 :11683_5_0" shape="4684.01,2461.15,133.00 4688.05,2456.19,133.00 4685.88,2454.45,133.00 4684.27,2453.15,133.00 4683.00,2452.01,133.00 4681.84,2450.77,133.00 4680.58,2449.15,133.00 4679.01,2446.88,133.00 4673.70,2450.45,133.00 4674.67,2452.99,133.00 4674.76,2454.51,133.00 4674.60,2456.18,133.00 4674.18,2458.03,133.00 4673.49,2460.03,133.00 4679.46,2462.35,133.00 4680.61,2460.56,133.00 4681.32,2460.19,133.00 4682.13,2460.16,133.00 4683.02,2460.48,133.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="11716" type="priority" x="4550.11" y="2034.54" z="69.60" incLanes="1638#1_0 1656_0" intLanes=":11716_0_0 :11716_1_0" shape="4550.70,2039.24,69.60 4553.56,2037.79,69.60 4552.53,2036.00,69.60 4552.17,2035.35,69.60 4551.92,2034.67,69.60 4551.79,2033.83,69.60 4551.78,2032.68,69.60 4548.58,2032.57,69.60 4548.30,2034.56,69.60 4548.01,2035.23,69.60 4547.62,2035.86,69.60 4547.12,2036.61,69.60 4546.50,2037.61,69.60 4549.28,2039.20,69.60 4549.77,2038.63,69.60 4550.01,2038.56,69.60 4550.24,2038.64,69.60 4550.48,2038.87,69.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="11793" type="priority" x="5046.23" y="1902.10" z="1.70" incLanes="-4115#1_0 4115#0_0 545_0" intLanes=":11793_0_0 :11793_1_0 :11793_2_0 :11793_6_0 :11793_4_0 :11793_5_0" shape="5052.91,1906.19,1.70 5053.73,1899.85,1.70 5039.44,1898.00,1.70 5038.63,1904.34,1.70 5040.77,1905.07,1.70 5041.46,1905.72,1.70 5041.89,1906.56,1.70 5042.08,1907.59,1.70 5042.01,1908.81,1.70 5048.35,1909.74,1.70 5049.12,1907.54,1.70 5049.78,1906.82,1.70 5050.64,1906.36,1.70 5051.68,1906.15,1.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="11807" type="priority" x="5073.10" y="2501.63" z="70.70" incLanes="1419_0" intLanes=":11807_0_0" shape="5073.10,2501.63,70.70 5076.27,2501.19,70.70 5073.10,2501.63,70.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="11912" type="priority" x="4779.77" y="2523.99" z="122.80" incLanes="-2968#8_0 -2320#8_0 2968#4_0" intLanes=":11912_0_0 :11912_6_0 :11912_2_0 :11912_3_0 :11912_4_0 :11912_5_0" shape="4786.44,2532.46,122.80 4790.06,2527.18,122.80 4788.65,2525.77,122.80 4788.53,2525.15,122.80 4788.81,2524.58,122.80 4789.48,2524.05,122.80 4790.54,2523.59,122.80 4788.41,2517.55,122.80 4786.10,2518.25,122.80 4784.08,2518.62,122.80 4782.35,2518.66,122.80 4780.90,2518.37,122.80 4779.74,2517.75,122.80 4778.86,2516.80,122.80 4773.52,2520.33,122.80 4775.66,2523.45,122.80 4777.42,2525.64,122.80 4779.07,2527.28,122.80 4780.93,2528.72,122.80 4783.29,2530.33,122.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="12461" type="priority" x="4977.81" y="1443.54" z="2.40" incLanes="-547#1_0 1595_0 547#0_0" intLanes=":12461_0_0 :12461_1_0 :12461_2_0 :12461_3_0" shape="4979.88,1447.40,2.40 4981.52,1441.22,2.40 4980.04,1440.40,2.40 4979.47,1439.72,2.40 4979.00,1438.85,2.40 4978.64,1437.81,2.40 4978.39,1436.58,2.40 4975.22,1437.05,2.40 4975.16,1438.42,2.40 4974.88,1438.83,2.40 4974.44,1439.06,2.40 4973.84,1439.11,2.40 4973.07,1438.98,2.40 4971.43,1445.17,2.40">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="12943" type="priority" x="4468.23" y="1716.68" z="19.80" incLanes="1653_0 -1666#1_0" intLanes=":12943_0_0 :12943_2_0" shape="4466.96,1718.21,19.80 4470.07,1717.46,19.80 4470.83,1714.46,19.80 4464.82,1716.66,19.80">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="12952" type="priority" x="5340.83" y="2349.38" z="28.10" incLanes="1334_0 1392#0_0 -1392#3_0" intLanes=":12952_0_0 :12952_6_0 :12952_2_0 :12952_3_0 :12952_4_0 :12952_5_0" shape="5339.12,2355.95,28.10 5345.35,2354.45,28.10 5345.25,2352.50,28.10 5345.52,2351.68,28.10 5346.00,2350.97,28.10 5346.70,2350.36,28.10 5347.60,2349.86,28.10 5344.99,2344.02,28.10 5342.41,2344.85,28.10 5341.21,2344.99,28.10 5340.07,2344.95,28.10 5338.99,2344.72,28.10 5337.98,2344.30,28.10 5335.04,2349.99,28.10 5336.84,2351.34,28.10 5337.57,2352.26,28.10 5338.20,2353.33,28.10 5338.72,2354.56,28.10">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="13018" type="priority" x="4630.51" y="1424.04" z="16.90" incLanes="1601_0 --427880#1_0" intLanes=":13018_0_0 :13018_4_0 :13018_2_0 :13018_3_0" shape="4636.13,1427.18,16.90 4636.06,1420.78,16.90 4634.42,1420.46,16.90 4633.92,1420.05,16.90 4633.63,1419.47,16.90 4633.56,1418.72,16.90 4633.70,1417.80,16.90 4630.59,1417.04,16.90 4629.84,1419.59,16.90 4629.08,1421.41,16.90 4627.57,1424.32,16.90 4626.82,1426.15,16.90 4626.07,1428.70,16.90 4632.28,1430.23,16.90 4633.04,1428.55,16.90 4633.61,1427.96,16.90 4634.32,1427.53,16.90 4635.16,1427.27,16.90">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="13054" type="priority" x="4873.54" y="2069.87" z="62.20" incLanes="-1600#2_0 1600#0_0 1625_0" intLanes=":13054_0_0 :13054_1_0 :13054_2_0 :13054_6_0 :13054_4_0 :13054_5_0" shape="4879.47,2071.34,62.20 4877.53,2065.24,62.20 4874.36,2065.94,62.20 4873.18,2065.86,62.20 4872.02,2065.52,62.20 4870.69,2064.92,62.20 4869.00,2064.09,62.20 4866.19,2069.84,62.20 4867.88,2071.12,62.20 4868.34,2071.91,62.20 4868.54,2072.80,62.20 4868.48,2073.79,62.20 4868.17,2074.88,62.20 4874.14,2077.19,62.20 4875.42,2074.50,62.20 4876.25,2073.42,62.20 4877.21,2072.53,62.20 4878.28,2071.84,62.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="13180" type="priority" x="5261.17" y="1975.68" z="6.90" incLanes="1593_0" intLanes=":13180_0_0" shape="5261.17,1975.68,6.90 5262.68,1972.86,6.90 5261.17,1975.68,6.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="13396" type="priority" x="5183.63" y="2405.32" z="54.80" incLanes="-1345#8_0 1346#2_0 1345#1_0 -1318_0" intLanes=":13396_0_0 :13396_1_0 :13396_2_0 :13396_16_0 :13396_4_0 :13396_5_0 :13396_6_0 :13396_7_0 :13396_8_0 :13396_9_0 :13396_17_0 :13396_18_0 :13396_12_0 :13396_13_0 :13396_14_0 :13396_15_0" shape="5187.79,2413.49,54.80 5192.12,2408.78,54.80 5190.88,2407.07,54.80 5190.80,2406.29,54.80 5191.08,2405.56,54.80 5191.73,2404.87,54.80 5192.73,2404.24,54.80 5189.81,2398.55,54.80 5187.89,2399.36,54.80 5186.01,2399.78,54.80 5184.18,2399.82,54.80 5182.39,2399.48,54.80 5180.64,2398.76,54.80 5178.94,2397.65,54.80 5175.03,2402.72,54.80 5176.28,2404.22,54.80 5176.26,2404.87,54.80 5175.82,2405.45,54.80 5174.94,2405.97,54.80 5173.63,2406.42,54.80 5174.48,2409.51,54.80 5176.42,2409.31,54.80 5176.91,2409.59,54.80 5177.08,2410.13,54.80 5176.93,2410.92,54.80 5176.46,2411.97,54.80 5182.11,2414.98,54.80 5183.81,2412.81,54.80 5184.73,2412.35,54.80 5185.70,2412.31,54.80 5186.72,2412.69,54.80">
        <request index="0"  response="0000000000000000" foes="0000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111110001100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1110110011100000" cont="0"/>
        <request index="3"  response="0000001100000000" foes="1100001111100000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="1000001000000000" cont="0"/>
        <request index="5"  response="0000011000001111" foes="1000011000001111" cont="0"/>
        <request index="6"  response="0100111000001110" foes="0111111000001110" cont="0"/>
        <request index="7"  response="0110111000001100" foes="1110111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0100000000001000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1100000011111000" cont="0"/>
        <request index="10" response="0000000000000111" foes="1100000011100111" cont="1"/>
        <request index="11" response="0000000000000110" foes="0011000011000110" cont="1"/>
        <request index="12" response="0000100001000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000100001000110" foes="0000100011000110" cont="0"/>
        <request index="14" response="0000011100001110" foes="0000011111001110" cont="0"/>
        <request index="15" response="0000011010111110" foes="0000011010111110" cont="0"/>
    </junction>
    <junction id="13441" type="priority" x="4858.42" y="2187.48" z="75.40" incLanes="-1453#4_0 1453#3_0 1474#3_0" intLanes=":13441_0_0 :13441_1_0 :13441_2_0 :13441_3_0" shape="4862.21,2192.56,75.40 4864.70,2186.66,75.40 4856.29,2182.98,75.40 4853.61,2188.79,75.40 4855.08,2189.92,75.40 4855.53,2190.69,75.40 4855.79,2191.61,75.40 4855.87,2192.66,75.40 4855.76,2193.86,75.40 4858.91,2194.37,75.40 4859.50,2192.84,75.40 4859.98,2192.42,75.40 4860.60,2192.23,75.40 4861.34,2192.28,75.40">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0001" foes="0001" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="13445" type="priority" x="5439.90" y="2345.90" z="8.60" incLanes="1383_0 1319#0_0" intLanes=":13445_0_0 :13445_1_0" shape="5445.15,2347.71,8.60 5445.27,2344.51,8.60 5443.16,2344.00,8.60 5442.42,2343.45,8.60 5441.88,2342.69,8.60 5441.55,2341.73,8.60 5441.43,2340.57,8.60 5438.23,2340.61,8.60 5437.87,2343.08,8.60 5437.38,2344.08,8.60 5436.70,2344.92,8.60 5435.81,2345.60,8.60 5434.73,2346.12,8.60 5435.85,2349.12,8.60 5437.74,2348.43,8.60 5439.17,2347.98,8.60 5440.39,2347.73,8.60 5441.63,2347.63,8.60 5443.13,2347.63,8.60">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="13459" type="priority" x="5033.75" y="2314.67" z="60.60" incLanes="1457_0" intLanes=":13459_0_0 :13459_1_0" shape="5034.69,2320.00,60.60 5037.54,2318.54,60.60 5036.92,2316.40,60.60 5037.03,2315.41,60.60 5037.41,2314.48,60.60 5038.07,2313.60,60.60 5039.00,2312.79,60.60 5037.10,2310.21,60.60 5035.12,2311.14,60.60 5034.19,2311.17,60.60 5033.30,2310.91,60.60 5032.44,2310.36,60.60 5031.62,2309.52,60.60 5029.14,2311.54,60.60 5030.50,2313.22,60.60 5031.48,2314.48,60.60 5032.25,2315.56,60.60 5032.93,2316.68,60.60 5033.70,2318.09,60.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="13480" type="priority" x="4543.08" y="2046.79" z="69.70" incLanes="2078#0_0" intLanes=":13480_0_0 :13480_1_0" shape="4543.02,2050.21,69.70 4545.88,2048.76,69.70 4545.60,2047.23,69.70 4545.74,2046.28,69.70 4546.07,2045.20,69.70 4546.58,2044.00,69.70 4547.28,2042.68,69.70 4544.51,2041.09,69.70 4543.83,2041.90,69.70 4543.52,2041.98,69.70 4543.23,2041.85,69.70 4542.96,2041.49,69.70 4542.72,2040.92,69.70 4539.70,2041.98,69.70 4540.77,2045.10,69.70 4541.16,2046.18,69.70 4541.59,2047.25,69.70 4542.18,2048.52,69.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="13499" type="priority" x="4536.60" y="2186.81" z="95.30" incLanes="-4131#0_0 1467#0_0 -3552#3_0" intLanes=":13499_0_0 :13499_1_0 :13499_2_0 :13499_3_0 :13499_4_0 :13499_6_0" shape="4536.86,2195.29,95.30 4542.71,2192.70,95.30 4542.25,2190.56,95.30 4542.47,2189.73,95.30 4543.00,2189.04,95.30 4543.84,2188.51,95.30 4544.98,2188.12,95.30 4543.52,2181.89,95.30 4529.36,2185.27,95.30 4530.87,2191.49,95.30 4533.26,2191.50,95.30 4534.31,2191.97,95.30 4535.26,2192.76,95.30 4536.11,2193.87,95.30">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="13525" type="priority" x="4997.73" y="2496.38" z="78.70" incLanes="1307#3_0 3579#0_0" intLanes=":13525_0_0 :13525_2_0" shape="5000.68,2501.31,78.70 5002.86,2498.97,78.70 5001.60,2497.21,78.70 5001.43,2496.33,78.70 5001.58,2495.44,78.70 5002.03,2494.54,78.70 5002.79,2493.65,78.70 5000.54,2491.37,78.70 4998.65,2492.63,78.70 4997.71,2492.80,78.70 4996.77,2492.68,78.70 4995.84,2492.25,78.70 4994.90,2491.52,78.70 4992.71,2493.85,78.70">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="1353" type="priority" x="4804.49" y="1639.50" z="2.00" incLanes="-1770_0 1648#1_0 -1648#2_0" intLanes=":1353_0_0 :1353_1_0 :1353_2_0 :1353_3_0 :1353_4_0 :1353_6_0" shape="4811.06,1643.85,2.00 4812.12,1637.53,2.00 4810.00,1636.73,2.00 4809.33,1636.05,2.00 4808.91,1635.19,2.00 4808.75,1634.15,2.00 4808.84,1632.93,2.00 4802.53,1631.87,2.00 4800.14,1646.07,2.00 4806.45,1647.13,2.00 4807.26,1645.01,2.00 4807.94,1644.34,2.00 4808.80,1643.92,2.00 4809.84,1643.75,2.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="13692" type="priority" x="4879.16" y="2668.68" z="137.90" incLanes="2968#5_0 2961#0_0" intLanes=":13692_0_0 :13692_1_0" shape="4877.93,2663.67,137.90 4874.00,2668.72,137.90 4878.00,2673.71,137.90 4879.76,2672.02,137.90 4880.80,2670.34,137.90 4881.14,2668.67,137.90 4880.78,2666.99,137.90 4879.71,2665.33,137.90">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="14" type="priority" x="5422.33" y="2608.00" z="17.90" incLanes="-1362#0_0 1321_0" intLanes=":14_2_0 :14_1_0" shape="5418.08,2603.23,17.90 5424.35,2601.94,17.90 5424.13,2600.85,17.90 5424.08,2600.47,17.90 5424.06,2600.08,17.90 5424.06,2599.61,17.90 5424.06,2598.97,17.90 5420.87,2598.92,17.90">
        <request index="0" response="10" foes="10" cont="1"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="14035" type="priority" x="4554.89" y="2400.77" z="162.50" incLanes="1438_0" intLanes=":14035_0_0" shape="4554.89,2400.77,162.50 4555.70,2397.67,162.50 4554.89,2400.77,162.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="14056" type="priority" x="4669.08" y="1615.71" z="4.80" incLanes="1778#0_0 -434#1_0 -1778#1_0 -1705_0" intLanes=":14056_0_0 :14056_1_0 :14056_12_0 :14056_3_0 :14056_4_0 :14056_5_0 :14056_6_0 :14056_7_0 :14056_13_0 :14056_9_0 :14056_10_0 :14056_11_0" shape="4675.97,1619.61,4.80 4676.60,1613.24,4.80 4674.44,1612.58,4.80 4673.72,1611.95,4.80 4673.26,1611.12,4.80 4673.04,1610.09,4.80 4673.06,1608.86,4.80 4666.70,1608.15,4.80 4665.99,1610.30,4.80 4665.32,1611.00,4.80 4664.44,1611.45,4.80 4663.35,1611.65,4.80 4662.06,1611.59,4.80 4661.25,1617.94,4.80 4663.36,1618.66,4.80 4664.01,1619.30,4.80 4664.40,1620.13,4.80 4664.52,1621.15,4.80 4664.38,1622.36,4.80 4670.63,1623.70,4.80 4671.66,1621.24,4.80 4672.45,1620.42,4.80 4673.44,1619.87,4.80 4674.61,1619.60,4.80">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="14222" type="priority" x="4728.91" y="2298.16" z="101.30" incLanes="3616#9_0 -3616#16_0 -3625#0_0" intLanes=":14222_0_0 :14222_1_0 :14222_2_0 :14222_6_0 :14222_4_0 :14222_5_0" shape="4733.60,2306.13,101.30 4737.65,2301.17,101.30 4726.17,2291.76,101.30 4722.10,2296.70,101.30 4723.59,2298.80,101.30 4723.91,2300.15,101.30 4723.95,2301.70,101.30 4723.71,2303.46,101.30 4723.18,2305.41,101.30 4729.27,2307.40,101.30 4729.73,2305.09,101.30 4730.33,2304.65,101.30 4731.17,2304.67,101.30 4732.26,2305.17,101.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="14330" type="priority" x="4633.41" y="1545.31" z="6.30" incLanes="-1634#1_0 1687#3_0 1671_0" intLanes=":14330_0_0 :14330_1_0 :14330_2_0 :14330_6_0 :14330_4_0 :14330_5_0" shape="4640.28,1550.19,6.30 4641.73,1543.95,6.30 4627.60,1540.68,6.30 4626.16,1546.92,6.30 4628.30,1547.99,6.30 4629.01,1548.87,6.30 4629.50,1549.98,6.30 4629.75,1551.33,6.30 4629.77,1552.91,6.30 4636.16,1553.28,6.30 4636.72,1551.16,6.30 4637.30,1550.51,6.30 4638.09,1550.13,6.30 4639.09,1550.02,6.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="14365" type="priority" x="5040.35" y="2403.45" z="66.20" incLanes="-1420_0 3586#0_0" intLanes=":14365_0_0 :14365_1_0 :14365_2_0" shape="5047.17,2400.03,66.20 5045.17,2397.54,66.20 5043.21,2398.54,66.20 5042.32,2398.55,66.20 5041.49,2398.23,66.20 5040.73,2397.58,66.20 5040.02,2396.59,66.20 5034.51,2399.85,66.20 5035.63,2402.61,66.20 5035.73,2403.85,66.20 5035.53,2404.99,66.20 5035.01,2406.04,66.20 5034.19,2407.00,66.20 5036.37,2409.34,66.20">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="14435" type="priority" x="4868.31" y="2500.40" z="100.20" incLanes="3616#0_0 4335_0 -3616#13_0" intLanes=":14435_0_0 :14435_6_0 :14435_2_0 :14435_3_0 :14435_4_0 :14435_5_0" shape="4871.86,2508.82,100.20 4876.51,2504.42,100.20 4875.39,2502.63,100.20 4875.37,2501.84,100.20 4875.70,2501.13,100.20 4876.39,2500.49,100.20 4877.43,2499.92,100.20 4874.87,2494.05,100.20 4871.75,2494.93,100.20 4870.46,2494.89,100.20 4869.34,2494.53,100.20 4868.41,2493.86,100.20 4867.65,2492.86,100.20 4862.11,2496.06,100.20 4863.84,2499.01,100.20 4865.20,2501.16,100.20 4866.42,2502.86,100.20 4867.77,2504.46,100.20 4869.50,2506.33,100.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="146" type="priority" x="4967.42" y="2498.56" z="83.90" incLanes="4334#0_0" intLanes=":146_0_0" shape="4967.42,2498.56,83.90 4969.67,2496.29,83.90 4967.42,2498.56,83.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="14665" type="dead_end" x="5177.36" y="2696.66" z="94.20" incLanes="" intLanes="" shape="5178.52,2695.56,94.20 5176.20,2697.76,94.20"/>
    <junction id="14809" type="priority" x="5099.43" y="2507.88" z="69.50" incLanes="3535_0 1303#1_0" intLanes=":14809_0_0 :14809_1_0 :14809_2_0" shape="5100.88,2514.21,69.50 5105.60,2509.89,69.50 5104.38,2507.89,69.50 5104.24,2506.92,69.50 5104.42,2505.96,69.50 5104.91,2505.01,69.50 5105.71,2504.08,69.50 5103.50,2501.77,69.50 5093.08,2511.67,69.50 5095.27,2514.00,69.50 5097.19,2512.81,69.50 5098.13,2512.68,69.50 5099.06,2512.87,69.50 5099.97,2513.38,69.50">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="15020" type="priority" x="4894.32" y="1585.04" z="2.20" incLanes="1670#1_0" intLanes=":15020_0_0" shape="4894.32,1585.04,2.20 4891.17,1584.47,2.20 4894.32,1585.04,2.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="15148" type="priority" x="4889.74" y="1420.08" z="2.30" incLanes="-547#0_0 1648#0_0 -1648#1_0" intLanes=":15148_0_0 :15148_1_0 :15148_2_0 :15148_3_0 :15148_4_0 :15148_6_0" shape="4895.02,1424.82,2.30 4896.69,1418.64,2.30 4894.85,1417.75,2.30 4894.26,1417.08,2.30 4893.88,1416.28,2.30 4893.72,1415.33,2.30 4893.77,1414.24,2.30 4887.43,1413.37,2.30 4887.09,1415.76,2.30 4886.79,1417.53,2.30 4886.44,1418.97,2.30 4885.94,1420.36,2.30 4885.20,1422.00,2.30 4884.14,1424.17,2.30 4889.88,1427.01,2.30 4891.14,1425.36,2.30 4891.94,1424.89,2.30 4892.86,1424.64,2.30 4893.88,1424.61,2.30">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="15175" type="dead_end" x="4782.81" y="1375.49" z="3.80" incLanes="" intLanes="" shape="4781.34,1376.13,3.80 4784.28,1374.85,3.80"/>
    <junction id="15257" type="priority" x="5313.43" y="2459.61" z="42.30" incLanes="1338#0_0 -1338#6_0 1382#0_0" intLanes=":15257_0_0 :15257_1_0 :15257_2_0 :15257_6_0 :15257_4_0 :15257_5_0" shape="5312.52,2469.95,42.30 5318.76,2468.52,42.30 5315.26,2453.29,42.30 5309.02,2454.73,42.30 5308.89,2457.55,42.30 5308.28,2459.11,42.30 5307.30,2460.79,42.30 5305.96,2462.57,42.30 5304.25,2464.46,42.30 5308.84,2468.92,42.30 5310.49,2467.76,42.30 5311.15,2467.75,42.30 5311.72,2468.11,42.30 5312.17,2468.84,42.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="15335" type="traffic_light" x="5021.49" y="2324.48" z="64.80" incLanes="-427919#0_0 2071_0" intLanes=":15335_0_0 :15335_1_0 :15335_2_0" shape="5024.70,2331.24,64.80 5027.23,2329.28,64.80 5025.40,2326.91,64.80 5024.06,2325.14,64.80 5022.99,2323.66,64.80 5021.99,2322.14,64.80 5020.82,2320.25,64.80 5019.27,2317.69,64.80 5016.53,2319.34,64.80 5017.28,2321.60,64.80 5017.18,2322.70,64.80 5016.77,2323.79,64.80 5016.05,2324.86,64.80 5015.02,2325.91,64.80 5019.25,2330.72,64.80 5021.19,2329.60,64.80 5022.11,2329.53,64.80 5023.00,2329.77,64.80 5023.87,2330.35,64.80">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="1575" type="priority" x="4601.25" y="1968.36" z="72.10" incLanes="1718#11_0 2078#1_0" intLanes=":1575_0_0 :1575_1_0" shape="4602.83,1971.16,72.10 4599.21,1965.88,72.10 4599.06,1965.97,72.10 4598.94,1966.01,72.10 4598.87,1966.04,72.10 4598.78,1966.09,72.10 4603.36,1970.77,72.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="15780" type="priority" x="4919.57" y="2383.47" z="82.60" incLanes="-1449_0 1448_0 1424#2_0" intLanes=":15780_0_0 :15780_6_0 :15780_2_0 :15780_3_0 :15780_4_0 :15780_5_0" shape="4926.70,2380.48,82.60 4922.00,2376.13,82.60 4920.06,2377.39,82.60 4918.98,2377.51,82.60 4917.84,2377.28,82.60 4916.63,2376.70,82.60 4915.35,2375.78,82.60 4911.25,2380.69,82.60 4912.59,2382.37,82.60 4912.73,2383.19,82.60 4912.52,2383.99,82.60 4911.96,2384.78,82.60 4911.04,2385.55,82.60 4914.72,2390.79,82.60 4917.48,2388.85,82.60 4919.51,2387.38,82.60 4921.12,2386.10,82.60 4922.65,2384.72,82.60 4924.40,2382.94,82.60">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="15875" type="priority" x="4902.35" y="2290.44" z="75.40" incLanes="1424#3_0 785#1_0 -785#3_0" intLanes=":15875_0_0 :15875_1_0 :15875_2_0 :15875_3_0 :15875_4_0 :15875_6_0" shape="4904.20,2298.00,75.40 4909.24,2294.06,75.40 4908.23,2292.06,75.40 4908.18,2291.10,75.40 4908.44,2290.19,75.40 4909.00,2289.31,75.40 4909.87,2288.46,75.40 4905.84,2283.49,75.40 4894.76,2292.18,75.40 4898.63,2297.28,75.40 4900.64,2296.30,75.40 4901.59,2296.27,75.40 4902.50,2296.54,75.40 4903.37,2297.12,75.40">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="16117" type="priority" x="4671.27" y="2300.80" z="114.70" incLanes="3625#1_0 -3625#3_0 -2968#2_0" intLanes=":16117_0_0 :16117_1_0 :16117_2_0 :16117_6_0 :16117_4_0 :16117_5_0" shape="4676.74,2307.20,114.70 4679.66,2301.51,114.70 4677.13,2300.21,114.70 4675.26,2299.24,114.70 4673.75,2298.38,114.70 4672.30,2297.43,114.70 4670.61,2296.18,114.70 4668.37,2294.44,114.70 4664.41,2299.47,114.70 4666.02,2301.71,114.70 4666.05,2302.82,114.70 4665.88,2304.05,114.70 4665.74,2305.49,114.70 4665.87,2307.26,114.70 4673.41,2308.89,114.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="16315" type="priority" x="4944.32" y="2206.08" z="66.40" incLanes="1478_0" intLanes=":16315_0_0" shape="4944.32,2206.08,66.40 4945.73,2208.95,66.40 4944.32,2206.08,66.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="16376" type="priority" x="4483.68" y="2225.68" z="106.60" incLanes="3598_0" intLanes=":16376_0_0" shape="4483.68,2225.68,106.60 4484.80,2228.68,106.60 4483.68,2225.68,106.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="16504" type="priority" x="5267.42" y="2327.54" z="38.60" incLanes="1342_0" intLanes=":16504_0_0" shape="5267.42,2327.54,38.60 5270.07,2325.74,38.60 5267.42,2327.54,38.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="16632" type="dead_end" x="5234.09" y="2690.08" z="83.70" incLanes="3522#0_0" intLanes="" shape="5235.41,2689.17,83.70 5232.77,2690.99,83.70"/>
    <junction id="16760" type="dead_end" x="4973.72" y="1417.18" z="1.70" incLanes="" intLanes="" shape="4972.14,1417.45,1.70 4975.30,1416.91,1.70"/>
    <junction id="16925" type="priority" x="4594.51" y="1546.53" z="8.50" incLanes="-1634#0_0 1599#0_0 1687#2_0" intLanes=":16925_0_0 :16925_6_0 :16925_2_0 :16925_3_0 :16925_4_0 :16925_5_0" shape="4599.51,1540.76,8.50 4592.05,1538.64,8.50 4591.40,1540.75,8.50 4590.79,1541.41,8.50 4589.97,1541.79,8.50 4588.97,1541.91,8.50 4587.76,1541.75,8.50 4586.37,1548.00,8.50 4588.92,1549.02,8.50 4589.77,1549.77,8.50 4590.34,1550.69,8.50 4590.63,1551.77,8.50 4590.63,1553.02,8.50 4597.00,1553.66,8.50 4597.44,1549.65,8.50 4597.88,1546.37,8.50 4598.30,1543.85,8.50 4598.71,1542.07,8.50 4599.12,1541.04,8.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="16979" type="dead_end" x="5175.49" y="1343.67" z="51.13" incLanes="-1728#3_0" intLanes="" shape="5175.49,1343.67,51.13 5173.07,1345.76,51.13 5175.49,1343.67,51.13"/>
    <junction id="17002" type="priority" x="4497.42" y="1600.35" z="15.00" incLanes="2131#4_0 1778#2_0" intLanes=":17002_0_0 :17002_1_0 :17002_2_0" shape="4498.52,1605.84,15.00 4501.35,1604.34,15.00 4501.12,1603.57,15.00 4501.19,1603.27,15.00 4501.38,1603.04,15.00 4501.69,1602.86,15.00 4502.12,1602.74,15.00 4500.96,1596.45,15.00 4499.64,1596.52,15.00 4499.16,1596.40,15.00 4498.80,1596.17,15.00 4498.56,1595.83,15.00 4498.44,1595.39,15.00 4495.26,1595.76,15.00 4495.55,1598.01,15.00 4495.83,1599.67,15.00 4496.20,1601.02,15.00 4496.71,1602.31,15.00 4497.46,1603.83,15.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="17065" type="priority" x="4812.28" y="1972.43" z="33.30" incLanes="-2070#2_0" intLanes=":17065_0_0" shape="4812.28,1972.43,33.30 4810.17,1970.03,33.30 4812.28,1972.43,33.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="17191" type="dead_end" x="5298.94" y="2745.35" z="72.20" incLanes="1305#1_0" intLanes="" shape="5298.94,2745.35,72.20 5302.13,2745.07,72.20 5298.94,2745.35,72.20"/>
    <junction id="17223" type="dead_end" x="4367.84" y="1776.67" z="81.00" incLanes="1768#0_0" intLanes="" shape="4367.57,1778.25,81.00 4368.11,1775.09,81.00"/>
    <junction id="17518" type="priority" x="4585.30" y="2103.97" z="73.00" incLanes="-1453#0_0" intLanes=":17518_0_0" shape="4586.46,2107.71,73.00 4588.44,2101.63,73.00 4586.61,2101.82,73.00 4585.38,2102.41,73.00 4583.95,2103.32,73.00 4582.30,2104.56,73.00 4580.45,2106.12,73.00 4582.57,2108.52,73.00 4583.76,2107.76,73.00 4584.40,2107.56,73.00 4585.06,2107.49,73.00 4585.75,2107.54,73.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="17615" type="priority" x="5187.56" y="2569.41" z="67.40" incLanes="-1305#5_0 1305#0_0 -3542_0" intLanes=":17615_0_0 :17615_1_0 :17615_2_0 :17615_6_0 :17615_4_0 :17615_5_0" shape="5188.37,2578.14,67.40 5194.09,2575.26,67.40 5187.53,2562.21,67.40 5181.81,2565.07,67.40 5182.77,2568.36,67.40 5182.57,2569.67,67.40 5181.91,2570.76,67.40 5180.80,2571.62,67.40 5179.23,2572.26,67.40 5183.58,2577.22,67.40 5185.44,2576.15,67.40 5186.28,2576.13,67.40 5187.04,2576.45,67.40 5187.74,2577.12,67.40">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="17787" type="priority" x="4828.72" y="1955.15" z="31.70" incLanes="-1686_0" intLanes=":17787_0_0" shape="4828.72,1955.15,31.70 4830.58,1957.75,31.70 4828.72,1955.15,31.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="18516" type="priority" x="5232.02" y="2275.47" z="40.80" incLanes="-1342_0 1346#0_0 -1346#1_0" intLanes=":18516_0_0 :18516_1_0 :18516_2_0 :18516_3_0 :18516_4_0 :18516_6_0" shape="5233.31,2283.06,40.80 5238.61,2279.46,40.80 5237.62,2277.25,40.80 5237.56,2276.22,40.80 5237.80,2275.23,40.80 5238.33,2274.30,40.80 5239.16,2273.41,40.80 5234.91,2268.63,40.80 5232.81,2270.48,40.80 5231.23,2271.84,40.80 5229.88,2272.90,40.80 5228.49,2273.89,40.80 5226.76,2275.04,40.80 5224.39,2276.55,40.80 5227.85,2281.94,40.80 5229.91,2281.13,40.80 5230.85,2281.17,40.80 5231.73,2281.51,40.80 5232.55,2282.14,40.80">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="18621" type="dead_end" x="5219.23" y="2767.92" z="98.30" incLanes="2320#0_0" intLanes="" shape="5219.23,2767.92,98.30 5217.60,2765.16,98.30 5219.23,2767.92,98.30"/>
    <junction id="18700" type="priority" x="4443.72" y="2402.20" z="158.40" incLanes="-1438_0 -3605#4_0" intLanes=":18700_0_0 :18700_1_0" shape="4447.66,2405.04,158.40 4447.05,2398.67,158.40 4440.66,2398.43,158.40 4440.78,2400.64,158.40 4441.32,2402.41,158.40 4442.27,2403.73,158.40 4443.65,2404.61,158.40 4445.44,2405.05,158.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="18739" type="priority" x="4470.32" y="2280.01" z="130.50" incLanes="-3625#5_0 3625#2_0 -1439_0" intLanes=":18739_0_0 :18739_1_0 :18739_2_0 :18739_6_0 :18739_4_0 :18739_5_0" shape="4478.63,2282.01,130.50 4477.69,2275.68,130.50 4475.51,2275.56,130.50 4474.78,2275.12,130.50 4474.27,2274.43,130.50 4474.00,2273.48,130.50 4473.95,2272.27,130.50 4467.56,2271.92,130.50 4467.37,2274.00,130.50 4467.03,2275.86,130.50 4466.54,2277.50,130.50 4465.90,2278.92,130.50 4465.11,2280.12,130.50 4464.18,2281.10,130.50 4468.37,2285.94,130.50 4470.20,2284.45,130.50 4471.67,2283.50,130.50 4473.02,2282.93,130.50 4474.48,2282.59,130.50 4476.27,2282.33,130.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="18850" type="priority" x="4951.20" y="2524.23" z="90.80" incLanes="-3621#2_0" intLanes=":18850_0_0" shape="4951.20,2524.23,90.80 4949.33,2526.83,90.80 4951.20,2524.23,90.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1917" type="priority" x="4631.58" y="1577.03" z="6.50" incLanes="-1632#1_0 -1671_0 1632#0_0" intLanes=":1917_0_0 :1917_6_0 :1917_2_0 :1917_3_0 :1917_4_0 :1917_5_0" shape="4638.37,1580.85,6.50 4638.94,1574.48,6.50 4636.75,1573.81,6.50 4636.01,1573.15,6.50 4635.50,1572.28,6.50 4635.23,1571.20,6.50 4635.20,1569.90,6.50 4628.81,1569.53,6.50 4628.24,1571.71,6.50 4627.64,1572.43,6.50 4626.83,1572.91,6.50 4625.82,1573.15,6.50 4624.60,1573.14,6.50 4623.98,1579.51,6.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="19265" type="priority" x="4776.95" y="2219.77" z="85.20" incLanes="-1463#2_0 -3552#0_0 1463#1_0" intLanes=":19265_0_0 :19265_1_0 :19265_9_0 :19265_3_0 :19265_4_0 :19265_5_0 :19265_6_0 :19265_7_0 :19265_10_0" shape="4781.74,2225.50,85.20 4783.70,2222.97,85.20 4782.28,2221.22,85.20 4782.09,2220.26,85.20 4782.25,2219.24,85.20 4782.75,2218.15,85.20 4783.59,2217.01,85.20 4778.77,2212.81,85.20 4776.66,2214.18,85.20 4775.35,2214.38,85.20 4773.86,2214.25,85.20 4772.19,2213.80,85.20 4770.34,2213.03,85.20 4767.56,2218.80,85.20 4769.23,2220.05,85.20 4769.51,2220.76,85.20 4769.42,2221.51,85.20 4768.97,2222.30,85.20 4768.14,2223.15,85.20 4772.32,2227.99,85.20 4774.24,2226.49,85.20 4776.02,2225.42,85.20 4777.66,2224.79,85.20 4779.16,2224.59,85.20 4780.52,2224.83,85.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="100110000" cont="0"/>
        <request index="2" response="111000000" foes="111110000" cont="1"/>
        <request index="3" response="010000000" foes="010000000" cont="0"/>
        <request index="4" response="110000111" foes="110000111" cont="0"/>
        <request index="5" response="110000110" foes="110000110" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000011" foes="000110111" cont="1"/>
    </junction>
    <junction id="19418" type="traffic_light" x="4822.02" y="2171.27" z="77.30" incLanes="-1453#3_0 -1625_0 1453#1_0 1463#3_0" intLanes=":19418_0_0 :19418_1_0 :19418_12_0 :19418_3_0 :19418_4_0 :19418_13_0 :19418_6_0 :19418_7_0 :19418_14_0 :19418_9_0 :19418_10_0 :19418_15_0" shape="4828.93,2177.59,77.30 4831.37,2171.67,77.30 4829.63,2170.51,77.30 4829.31,2169.82,77.30 4829.34,2169.06,77.30 4829.74,2168.22,77.30 4830.51,2167.32,77.30 4825.98,2162.79,77.30 4824.34,2164.18,77.30 4822.61,2165.18,77.30 4820.79,2165.79,77.30 4818.89,2166.00,77.30 4816.89,2165.81,77.30 4814.80,2165.24,77.30 4812.61,2171.25,77.30 4814.39,2172.33,77.30 4814.74,2173.00,77.30 4814.73,2173.76,77.30 4814.36,2174.60,77.30 4813.63,2175.53,77.30 4818.29,2179.91,77.30 4819.85,2178.50,77.30 4821.50,2177.50,77.30 4823.23,2176.91,77.30 4825.04,2176.73,77.30 4826.94,2176.95,77.30">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="19637" type="priority" x="4789.46" y="2499.51" z="121.10" incLanes="1436_0" intLanes=":19637_0_0" shape="4789.46,2499.51,121.10 4792.08,2497.67,121.10 4789.46,2499.51,121.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="19808" type="priority" x="5258.39" y="2011.66" z="32.80" incLanes="1388#3_0" intLanes=":19808_0_0" shape="5258.39,2011.66,32.80 5256.71,2014.38,32.80 5258.39,2011.66,32.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="19837" type="priority" x="5417.27" y="2367.50" z="9.40" incLanes="-1392#2_0 1363#3_0" intLanes=":19837_0_0 :19837_1_0 :19837_2_0 :19837_3_0 :19837_4_0" shape="5423.98,2360.96,9.40 5421.39,2359.08,9.40 5420.10,2360.44,9.40 5419.66,2360.51,9.40 5419.36,2360.19,9.40 5419.20,2359.46,9.40 5419.17,2358.32,9.40 5415.98,2358.22,9.40 5415.48,2360.87,9.40 5414.94,2361.63,9.40 5414.21,2362.02,9.40 5413.28,2362.03,9.40 5412.16,2361.67,9.40 5409.52,2367.50,9.40 5411.37,2368.45,9.40 5412.87,2369.47,9.40 5414.03,2370.56,9.40 5414.85,2371.72,9.40 5415.32,2372.95,9.40 5415.45,2374.24,9.40 5418.64,2374.35,9.40 5418.83,2371.26,9.40 5419.19,2368.97,9.40 5419.82,2367.14,9.40 5420.77,2365.42,9.40 5422.13,2363.48,9.40">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="20341" type="priority" x="4677.46" y="1556.54" z="5.20" incLanes="-434#3_0 1634#1_0 434#2_0" intLanes=":20341_0_0 :20341_6_0 :20341_2_0 :20341_3_0 :20341_4_0 :20341_5_0" shape="4681.89,1549.68,5.20 4675.58,1548.60,5.20 4674.77,1550.67,5.20 4674.10,1551.30,5.20 4673.26,1551.64,5.20 4672.24,1551.71,5.20 4671.04,1551.51,5.20 4669.38,1557.69,5.20 4671.74,1558.78,5.20 4672.49,1559.55,5.20 4672.96,1560.48,5.20 4673.15,1561.56,5.20 4673.04,1562.80,5.20 4679.34,1563.97,5.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="20347" type="dead_end" x="4803.69" y="1384.86" z="5.80" incLanes="" intLanes="" shape="4802.13,1385.20,5.80 4805.25,1384.52,5.80"/>
    <junction id="20360" type="priority" x="4951.10" y="2452.17" z="83.10" incLanes="3635_0" intLanes=":20360_0_0" shape="4951.10,2452.17,83.10 4953.66,2450.25,83.10 4951.10,2452.17,83.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="20676" type="priority" x="5337.37" y="1556.84" z="0.90" incLanes="-423_0 -429#1_0 429#0_0" intLanes=":20676_0_0 :20676_1_0 :20676_2_0 :20676_3_0 :20676_4_0 :20676_6_0" shape="5338.72,1563.34,0.90 5343.58,1559.18,0.90 5342.55,1557.44,0.90 5342.37,1556.56,0.90 5342.41,1555.68,0.90 5342.67,1554.79,0.90 5343.15,1553.89,0.90 5337.81,1550.37,0.90 5336.66,1552.07,0.90 5335.74,1553.30,0.90 5334.86,1554.22,0.90 5333.85,1555.01,0.90 5332.53,1555.81,0.90 5330.73,1556.80,0.90 5333.78,1562.42,0.90 5335.59,1561.84,0.90 5336.43,1561.88,0.90 5337.24,1562.15,0.90 5338.00,1562.63,0.90">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="2082" type="priority" x="5219.23" y="1652.13" z="0.50" incLanes="-4129_0" intLanes=":2082_0_0" shape="5219.23,1652.13,0.50 5222.39,1652.65,0.50 5219.23,1652.13,0.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="20827" type="priority" x="4847.38" y="2508.58" z="108.30" incLanes="1416#0_0" intLanes=":20827_0_0" shape="4847.38,2508.58,108.30 4849.99,2506.73,108.30 4847.38,2508.58,108.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="20835" type="priority" x="5070.65" y="2413.34" z="63.80" incLanes="1401_0 1425_0" intLanes=":20835_0_0 :20835_1_0 :20835_2_0" shape="5073.50,2417.59,63.80 5075.47,2415.06,63.80 5073.01,2413.10,63.80 5072.21,2412.34,63.80 5071.50,2411.49,63.80 5070.75,2410.38,63.80 5069.81,2408.85,63.80 5067.07,2410.51,63.80 5067.31,2411.52,63.80 5067.22,2412.14,63.80 5066.99,2412.84,63.80 5066.63,2413.62,63.80 5066.12,2414.48,63.80 5071.51,2417.93,63.80 5072.09,2417.33,63.80 5072.41,2417.21,63.80 5072.76,2417.22,63.80 5073.12,2417.34,63.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="20957" type="priority" x="4896.93" y="2283.72" z="74.80" incLanes="-1473_0" intLanes=":20957_0_0" shape="4896.93,2283.72,74.80 4899.64,2282.02,74.80 4896.93,2283.72,74.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="20959" type="priority" x="4882.15" y="1652.51" z="1.80" incLanes="-1670#1_0 1770_0 1670#0_0" intLanes=":20959_0_0 :20959_6_0 :20959_2_0 :20959_3_0 :20959_4_0 :20959_5_0" shape="4886.57,1646.03,1.80 4880.27,1644.90,1.80 4879.43,1647.01,1.80 4878.74,1647.68,1.80 4877.87,1648.10,1.80 4876.81,1648.26,1.80 4875.58,1648.16,1.80 4874.52,1654.48,1.80 4876.64,1655.28,1.80 4877.31,1655.96,1.80 4877.73,1656.82,1.80 4877.89,1657.86,1.80 4877.80,1659.08,1.80 4884.11,1660.14,1.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="21139" type="priority" x="5416.32" y="2396.14" z="9.90" incLanes="1319#4_0 1363#0_0" intLanes=":21139_0_0 :21139_1_0" shape="5417.86,2403.84,9.90 5420.81,2402.58,9.90 5419.28,2399.63,9.90 5418.70,2398.59,9.90 5418.27,2397.52,9.90 5418.02,2396.18,9.90 5417.98,2394.34,9.90 5414.78,2394.23,9.90 5413.94,2403.62,9.90 5417.12,2403.95,9.90">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="21223" type="priority" x="4687.18" y="1511.10" z="5.60" incLanes="434#3_0" intLanes=":21223_0_0" shape="4687.18,1511.10,5.60 4684.06,1510.38,5.60 4687.18,1511.10,5.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="21293" type="priority" x="5336.46" y="2584.59" z="44.30" incLanes="-1382#1_0" intLanes=":21293_0_0" shape="5336.46,2584.59,44.30 5339.50,2583.60,44.30 5336.46,2584.59,44.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="21319" type="dead_end" x="4524.54" y="1393.01" z="21.20" incLanes="2128#3_0" intLanes="" shape="4523.13,1392.25,21.20 4525.95,1393.77,21.20"/>
    <junction id="21434" type="priority" x="4629.94" y="2360.92" z="139.40" incLanes="-3605#8_0 3625#4_0 3605#5_0 3547_0" intLanes=":21434_0_0 :21434_1_0 :21434_12_0 :21434_3_0 :21434_4_0 :21434_5_0 :21434_6_0 :21434_7_0 :21434_13_0 :21434_9_0 :21434_10_0 :21434_11_0" shape="4632.53,2369.75,139.40 4637.66,2365.92,139.40 4636.53,2364.15,139.40 4635.77,2362.37,139.40 4635.38,2360.58,139.40 4635.36,2358.80,139.40 4635.72,2357.01,139.40 4636.45,2355.21,139.40 4630.37,2352.31,139.40 4625.89,2353.26,139.40 4621.74,2358.13,139.40 4623.61,2360.58,139.40 4623.95,2361.92,139.40 4623.90,2363.35,139.40 4623.45,2364.87,139.40 4622.60,2366.46,139.40 4629.04,2370.07,139.40">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="21586" type="priority" x="5433.79" y="2572.55" z="7.40" incLanes="1326#0_0 -1373_0 -1326#1_0" intLanes=":21586_0_0 :21586_6_0 :21586_2_0 :21586_3_0 :21586_4_0 :21586_5_0" shape="5433.11,2601.62,7.40 5439.49,2601.06,7.40 5440.49,2600.84,7.40 5446.51,2598.69,7.40 5443.83,2592.36,7.40 5441.26,2587.67,7.40 5439.09,2583.77,7.40 5437.61,2579.81,7.40 5437.10,2574.96,7.40 5437.84,2568.36,7.40 5431.55,2567.17,7.40 5430.45,2574.42,7.40 5430.20,2579.82,7.40 5430.57,2584.31,7.40 5431.33,2588.82,7.40 5432.26,2594.28,7.40">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="21592" type="priority" x="4916.38" y="2079.77" z="61.00" incLanes="-1600#3_0 995_0 1600#2_0" intLanes=":21592_0_0 :21592_6_0 :21592_2_0 :21592_3_0 :21592_4_0 :21592_5_0" shape="4919.93,2086.95,61.00 4924.05,2082.05,61.00 4922.65,2080.29,61.00 4922.44,2079.38,61.00 4922.54,2078.45,61.00 4922.96,2077.50,61.00 4923.70,2076.53,61.00 4918.99,2072.20,61.00 4916.82,2073.92,61.00 4915.71,2074.32,61.00 4914.59,2074.42,61.00 4913.46,2074.20,61.00 4912.32,2073.68,61.00 4909.08,2079.21,61.00 4911.53,2080.65,61.00 4913.32,2081.75,61.00 4914.75,2082.73,61.00 4916.13,2083.78,61.00 4917.76,2085.12,61.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="21620" type="priority" x="5125.95" y="2220.59" z="48.00" incLanes="1427#0_0 2087#0_0 -1427#2_0" intLanes=":21620_0_0 :21620_6_0 :21620_2_0 :21620_3_0 :21620_4_0 :21620_5_0" shape="5136.65,2216.43,48.00 5132.76,2211.35,48.00 5131.02,2212.25,48.00 5130.44,2212.17,48.00 5130.05,2211.73,48.00 5129.85,2210.94,48.00 5129.83,2209.79,48.00 5123.45,2209.38,48.00 5123.18,2212.37,48.00 5122.76,2214.96,48.00 5122.20,2217.15,48.00 5121.50,2218.94,48.00 5120.65,2220.34,48.00 5119.66,2221.35,48.00 5123.53,2226.44,48.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="21723" type="priority" x="4456.89" y="1469.36" z="28.60" incLanes="1643_0" intLanes=":21723_0_0" shape="4456.89,1469.36,28.60 4459.90,1468.29,28.60 4456.89,1469.36,28.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="21911" type="priority" x="4852.31" y="2224.83" z="77.80" incLanes="1473_0 1474#1_0" intLanes=":21911_0_0 :21911_1_0 :21911_2_0" shape="4854.60,2229.55,77.80 4857.46,2223.83,77.80 4855.76,2222.80,77.80 4855.19,2222.29,77.80 4854.80,2221.79,77.80 4854.60,2221.29,77.80 4854.59,2220.79,77.80 4851.43,2220.27,77.80 4849.86,2229.84,77.80 4853.02,2230.36,77.80 4853.30,2229.61,77.80 4853.54,2229.42,77.80 4853.83,2229.34,77.80 4854.19,2229.39,77.80">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="22304" type="dead_end" x="5462.27" y="2350.76" z="8.00" incLanes="1319#1_0" intLanes="" shape="5462.90,2349.29,8.00 5461.64,2352.23,8.00"/>
    <junction id="22465" type="priority" x="5080.41" y="2636.21" z="90.25" incLanes="1450_0" intLanes=":22465_0_0" shape="5080.41,2636.21,90.25 5082.61,2633.89,90.25 5080.41,2636.21,90.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="22601" type="priority" x="4426.91" y="2053.13" z="96.10" incLanes="-1468#1_0" intLanes=":22601_0_0" shape="4431.05,2056.02,96.10 4431.95,2052.95,96.10 4429.55,2052.39,96.10 4427.52,2052.22,96.10 4425.85,2052.46,96.10 4424.55,2053.09,96.10 4423.61,2054.12,96.10 4423.04,2055.55,96.10 4429.26,2057.05,96.10 4429.61,2056.29,96.10 4429.88,2056.06,96.10 4430.21,2055.94,96.10 4430.60,2055.93,96.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="22734" type="priority" x="4841.77" y="2263.32" z="80.80" incLanes="1482_0 -1476_0" intLanes=":22734_0_0 :22734_1_0 :22734_2_0" shape="4844.30,2263.54,80.80 4842.51,2260.89,80.80 4840.02,2262.05,80.80 4839.02,2262.12,80.80 4837.96,2262.02,80.80 4836.68,2261.87,80.80 4835.04,2261.82,80.80 4835.08,2265.02,80.80 4835.82,2265.14,80.80 4835.99,2265.30,80.80 4836.02,2265.53,80.80 4835.93,2265.84,80.80 4835.70,2266.21,80.80 4840.86,2269.98,80.80 4842.04,2267.46,80.80 4842.26,2266.42,80.80 4842.55,2265.46,80.80 4843.15,2264.52,80.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="22740" type="priority" x="4573.61" y="1716.51" z="8.40" incLanes="1745_0 -1687#0_0" intLanes=":22740_0_0 :22740_1_0 :22740_2_0" shape="4575.00,1720.99,8.40 4577.55,1719.05,8.40 4577.17,1717.54,8.40 4577.16,1716.24,8.40 4577.25,1714.58,8.40 4577.46,1712.57,8.40 4577.78,1710.19,8.40 4571.45,1709.25,8.40 4571.23,1709.94,8.40 4571.06,1710.06,8.40 4570.85,1710.04,8.40 4570.61,1709.86,8.40 4570.32,1709.54,8.40 4567.78,1711.47,8.40">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="22836" type="priority" x="4759.77" y="1502.03" z="4.00" incLanes="1727#1_0 2181_0" intLanes=":22836_0_0 :22836_1_0" shape="4763.72,1494.57,4.00 4760.66,1493.63,4.00 4759.97,1493.59,4.00 4756.82,1494.12,4.00 4757.25,1496.08,4.00 4757.71,1497.55,4.00 4758.08,1498.78,4.00 4758.27,1500.00,4.00 4758.15,1501.43,4.00 4757.62,1503.30,4.00 4760.64,1504.37,4.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="2308" type="priority" x="4454.66" y="2340.94" z="153.10" incLanes="-3600_0 -3605#6_0 3605#3_0" intLanes=":2308_0_0 :2308_1_0 :2308_2_0 :2308_3_0 :2308_4_0 :2308_6_0" shape="4462.65,2345.23,153.10 4463.49,2338.89,153.10 4461.49,2338.20,153.10 4460.97,2337.60,153.10 4460.76,2336.83,153.10 4460.88,2335.89,153.10 4461.32,2334.78,153.10 4455.59,2331.92,153.10 4449.23,2345.68,153.10 4455.14,2348.13,153.10 4456.66,2346.17,153.10 4457.79,2345.56,153.10 4459.16,2345.20,153.10 4460.78,2345.09,153.10">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="23097" type="priority" x="4444.94" y="1948.54" z="88.90" incLanes="-1718#10_0 -1692_0" intLanes=":23097_0_0 :23097_1_0" shape="4445.22,1952.85,88.90 4449.20,1947.84,88.90 4443.82,1944.37,88.90 4442.58,1947.48,88.90 4442.60,1948.93,88.90 4443.05,1950.30,88.90 4443.92,1951.61,88.90">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="23413" type="priority" x="5180.40" y="2155.55" z="43.90" incLanes="1376#1_0 -1376#2_0 -2087#2_0" intLanes=":23413_0_0 :23413_1_0 :23413_2_0 :23413_6_0 :23413_4_0 :23413_5_0" shape="5182.84,2162.63,43.90 5187.42,2158.16,43.90 5177.23,2147.82,43.90 5172.69,2152.32,43.90 5173.90,2154.16,43.90 5174.00,2155.04,43.90 5173.76,2155.90,43.90 5173.19,2156.72,43.90 5172.28,2157.52,43.90 5176.06,2162.69,43.90 5178.58,2161.39,43.90 5179.75,2161.22,43.90 5180.85,2161.37,43.90 5181.88,2161.84,43.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="2353" type="priority" x="5081.20" y="2589.34" z="84.70" incLanes="1307#1_0 1414_0" intLanes=":2353_0_0 :2353_1_0 :2353_2_0" shape="5084.65,2595.79,84.70 5087.07,2593.70,84.70 5077.65,2582.79,84.70 5075.23,2584.89,84.70 5076.33,2586.84,84.70 5076.41,2587.78,84.70 5076.16,2588.68,84.70 5075.59,2589.55,84.70 5074.71,2590.39,84.70 5078.67,2595.41,84.70 5080.83,2594.27,84.70 5081.85,2594.18,84.70 5082.82,2594.40,84.70 5083.76,2594.93,84.70">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="23580" type="priority" x="4556.47" y="1693.94" z="8.55" incLanes="2131#2_0 -726_0" intLanes=":23580_0_0 :23580_1_0 :23580_2_0" shape="4559.53,1700.61,8.55 4562.08,1698.68,8.55 4553.79,1687.17,8.55 4551.14,1688.97,8.55 4552.02,1691.07,8.55 4552.00,1692.05,8.55 4551.68,1692.98,8.55 4551.04,1693.87,8.55 4550.10,1694.71,8.55 4553.94,1699.83,8.55 4555.98,1698.86,8.55 4556.93,1698.84,8.55 4557.84,1699.12,8.55 4558.71,1699.71,8.55">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="23587" type="priority" x="4783.90" y="2330.81" z="96.50" incLanes="-1424#0_0" intLanes=":23587_0_0" shape="4783.90,2330.81,96.50 4781.31,2332.69,96.50 4783.90,2330.81,96.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="23636" type="priority" x="4506.70" y="1527.88" z="15.60" incLanes="-1599#1_0 2131#5_0" intLanes=":23636_0_0 :23636_1_0 :23636_2_0" shape="4509.22,1531.67,15.60 4510.51,1525.40,15.60 4509.57,1525.03,15.60 4509.27,1524.76,15.60 4509.08,1524.42,15.60 4508.99,1524.02,15.60 4509.02,1523.56,15.60 4505.86,1523.05,15.60 4504.35,1532.32,15.60 4507.51,1532.84,15.60 4507.80,1532.05,15.60 4508.06,1531.81,15.60 4508.37,1531.66,15.60 4508.76,1531.61,15.60">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="23774" type="priority" x="4567.55" y="2041.24" z="69.77" incLanes="1638#0_0" intLanes=":23774_0_0 :23774_1_0" shape="4566.93,2045.44,69.77 4570.04,2044.68,69.77 4569.75,2042.80,69.77 4569.76,2041.99,69.77 4569.88,2041.27,69.77 4570.11,2040.63,69.77 4570.44,2040.08,69.77 4567.89,2038.15,69.77 4566.50,2039.77,69.77 4565.91,2040.25,69.77 4565.25,2040.65,69.77 4564.42,2041.07,69.77 4563.32,2041.62,69.77 4564.79,2044.47,69.77 4565.78,2044.19,69.77 4566.17,2044.27,69.77 4566.49,2044.51,69.77 4566.75,2044.90,69.77">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="23923" type="priority" x="4733.69" y="2257.71" z="93.20" incLanes="-1463#0_0 2329_0" intLanes=":23923_0_0 :23923_1_0 :23923_2_0 :23923_3_0" shape="4737.19,2264.17,93.20 4739.61,2262.07,93.20 4738.62,2259.97,93.20 4738.69,2258.86,93.20 4739.15,2257.70,93.20 4739.99,2256.50,93.20 4741.21,2255.26,93.20 4736.93,2250.50,93.20 4734.98,2251.65,93.20 4734.04,2251.75,93.20 4733.11,2251.54,93.20 4732.20,2251.01,93.20 4731.31,2250.17,93.20 4726.51,2254.40,93.20 4728.63,2256.63,93.20 4730.35,2258.14,93.20 4731.86,2259.28,93.20 4733.37,2260.42,93.20 4735.08,2261.93,93.20">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="23975" type="priority" x="4508.51" y="1621.26" z="14.15" incLanes="2131#3_0 731#1_0" intLanes=":23975_0_0 :23975_1_0 :23975_2_0" shape="4511.28,1628.78,14.15 4514.00,1627.10,14.15 4506.73,1614.49,14.15 4503.90,1615.99,14.15 4504.49,1618.47,14.15 4504.30,1619.81,14.15 4503.77,1621.21,14.15 4502.91,1622.68,14.15 4501.72,1624.20,14.15 4506.55,1628.40,14.15 4508.24,1627.10,14.15 4509.04,1626.98,14.15 4509.82,1627.23,14.15 4510.56,1627.82,14.15">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="24012" type="priority" x="4873.79" y="1879.79" z="3.30" incLanes="-4115#0_0 1648#4_0 2063_0" intLanes=":24012_0_0 :24012_1_0 :24012_2_0 :24012_6_0 :24012_4_0 :24012_5_0" shape="4880.61,1883.90,3.30 4881.43,1877.55,3.30 4867.02,1875.81,3.30 4866.31,1882.17,3.30 4868.47,1882.88,3.30 4869.19,1883.53,3.30 4869.66,1884.39,3.30 4869.89,1885.45,3.30 4869.87,1886.72,3.30 4876.24,1887.37,3.30 4876.90,1885.21,3.30 4877.53,1884.51,3.30 4878.36,1884.06,3.30 4879.38,1883.85,3.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="24207" type="priority" x="5449.95" y="2418.42" z="8.40" incLanes="910#6_0 1319#3_0" intLanes=":24207_0_0 :24207_1_0 :24207_2_0 :24207_3_0" shape="5454.07,2422.56,8.40 5455.63,2419.77,8.40 5454.49,2418.80,8.40 5454.34,2418.31,8.40 5454.47,2417.81,8.40 5454.87,2417.30,8.40 5455.56,2416.78,8.40 5453.85,2414.07,8.40 5451.89,2415.26,8.40 5450.33,2416.01,8.40 5448.95,2416.43,8.40 5447.51,2416.58,8.40 5445.75,2416.54,8.40 5443.45,2416.40,8.40 5443.24,2419.59,8.40 5444.62,2419.92,8.40 5444.89,2420.23,8.40 5444.88,2420.64,8.40 5444.59,2421.16,8.40 5444.02,2421.77,8.40 5446.21,2424.11,8.40 5448.85,2422.28,8.40 5450.16,2421.86,8.40 5451.47,2421.77,8.40 5452.77,2422.00,8.40">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="24221" type="dead_end" x="4575.20" y="2011.04" z="70.60" incLanes="" intLanes="" shape="4573.60,2011.10,70.60 4576.80,2010.98,70.60"/>
    <junction id="2449" type="dead_end" x="5382.12" y="2773.31" z="54.10" incLanes="1345#9_0" intLanes="" shape="5382.12,2773.31,54.10 5385.13,2772.23,54.10 5382.12,2773.31,54.10"/>
    <junction id="24569" type="priority" x="4699.82" y="2227.17" z="97.70" incLanes="-2329_0 4131#3_0 2326_0" intLanes=":24569_0_0 :24569_6_0 :24569_2_0 :24569_3_0 :24569_4_0 :24569_5_0" shape="4703.96,2231.53,97.70 4705.54,2225.33,97.70 4703.26,2224.63,97.70 4701.65,2223.86,97.70 4700.47,2222.92,97.70 4699.46,2221.73,97.70 4698.34,2220.21,97.70 4696.88,2218.26,97.70 4691.85,2222.21,97.70 4692.79,2224.08,97.70 4692.74,2224.83,97.70 4692.33,2225.48,97.70 4691.57,2226.00,97.70 4690.46,2226.41,97.70 4692.15,2232.59,97.70 4694.61,2231.86,97.70 4696.48,2231.29,97.70 4698.05,2230.92,97.70 4699.61,2230.80,97.70 4701.49,2230.99,97.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="24688" type="priority" x="5054.95" y="2612.06" z="88.40" incLanes="-1450_0 -1414_0 3621#0_0" intLanes=":24688_0_0 :24688_6_0 :24688_2_0 :24688_3_0 :24688_4_0 :24688_5_0" shape="5058.17,2619.52,88.40 5062.57,2614.88,88.40 5061.29,2613.05,88.40 5061.14,2612.15,88.40 5061.32,2611.25,88.40 5061.82,2610.35,88.40 5062.65,2609.46,88.40 5058.38,2604.69,88.40 5056.11,2606.13,88.40 5055.02,2606.37,88.40 5053.95,2606.29,88.40 5052.90,2605.90,88.40 5051.88,2605.19,88.40 5047.70,2610.03,88.40">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="24719" type="dead_end" x="4641.55" y="1378.72" z="18.30" incLanes="1621_0 1682_0" intLanes="" shape="4636.94,1378.49,18.30 4637.90,1381.55,18.30 4638.65,1381.46,18.30 4638.88,1381.57,18.30 4639.01,1381.79,18.30 4639.04,1382.12,18.30 4638.98,1382.55,18.30 4642.09,1383.31,18.30 4642.41,1381.24,18.30 4642.26,1379.68,18.30 4641.64,1378.62,18.30 4640.55,1378.07,18.30 4638.98,1378.03,18.30"/>
    <junction id="24750" type="priority" x="5076.69" y="2529.33" z="73.00" incLanes="1303#2_0" intLanes=":24750_0_0 :24750_1_0" shape="5079.03,2534.44,73.00 5081.44,2532.34,73.00 5080.35,2530.42,73.00 5080.26,2529.48,73.00 5080.47,2528.55,73.00 5080.98,2527.63,73.00 5081.79,2526.72,73.00 5079.59,2524.39,73.00 5077.76,2525.54,73.00 5076.86,2525.65,73.00 5075.97,2525.46,73.00 5075.10,2524.95,73.00 5074.25,2524.15,73.00 5071.85,2526.26,73.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="24760" type="priority" x="4545.22" y="2214.84" z="103.70" incLanes="-4131#2_0 4131#0_0 -3598_0" intLanes=":24760_0_0 :24760_6_0 :24760_2_0 :24760_3_0 :24760_4_0 :24760_5_0" shape="4550.92,2218.92,103.70 4551.86,2212.59,103.70 4549.54,2211.66,103.70 4548.61,2210.79,103.70 4547.84,2209.65,103.70 4547.23,2208.25,103.70 4546.78,2206.57,103.70 4540.51,2207.86,103.70 4540.52,2210.05,103.70 4540.12,2210.84,103.70 4539.45,2211.41,103.70 4538.52,2211.77,103.70 4537.32,2211.92,103.70 4537.56,2218.32,103.70 4540.41,2218.21,103.70 4542.52,2218.15,103.70 4544.26,2218.16,103.70 4546.00,2218.27,103.70 4548.10,2218.52,103.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="24825" type="priority" x="5104.78" y="2109.71" z="49.70" incLanes="1609#2_0 1341_0 -1609#5_0" intLanes=":24825_0_0 :24825_6_0 :24825_2_0 :24825_3_0 :24825_4_0 :24825_5_0" shape="5112.47,2107.45,49.70 5108.36,2102.54,49.70 5106.39,2103.62,49.70 5105.45,2103.67,49.70 5104.55,2103.41,49.70 5103.69,2102.83,49.70 5102.86,2101.93,49.70 5097.78,2105.82,49.70 5098.92,2108.04,49.70 5099.02,2109.09,49.70 5098.81,2110.09,49.70 5098.29,2111.05,49.70 5097.45,2111.96,49.70 5101.71,2116.73,49.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="24848" type="priority" x="4457.38" y="1433.15" z="25.50" incLanes="-1663#0_0" intLanes=":24848_0_0 :24848_1_0" shape="4462.87,1432.78,25.50 4461.73,1429.79,25.50 4459.25,1429.98,25.50 4458.01,1429.52,25.50 4456.78,1428.68,25.50 4455.56,1427.47,25.50 4454.34,1425.88,25.50 4451.70,1427.69,25.50 4452.54,1429.67,25.50 4452.46,1430.50,25.50 4452.04,1431.23,25.50 4451.29,1431.84,25.50 4450.20,1432.35,25.50 4452.39,1438.37,25.50 4454.72,1437.40,25.50 4456.35,1436.49,25.50 4457.64,1435.60,25.50 4458.92,1434.71,25.50 4460.55,1433.78,25.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="24884" type="dead_end" x="4389.46" y="1599.52" z="42.50" incLanes="2184#0_0" intLanes="" shape="4389.46,1599.52,42.50 4386.44,1598.47,42.50 4389.46,1599.52,42.50"/>
    <junction id="25062" type="priority" x="5043.42" y="1921.31" z="2.40" incLanes="-1645#2_0 -545_0 1645#1_0" intLanes=":25062_0_0 :25062_6_0 :25062_2_0 :25062_3_0 :25062_4_0 :25062_5_0" shape="5050.48,1925.17,2.40 5051.06,1918.79,2.40 5048.91,1918.15,2.40 5048.22,1917.53,2.40 5047.78,1916.71,2.40 5047.59,1915.69,2.40 5047.65,1914.47,2.40 5041.32,1913.55,2.40 5040.54,1915.83,2.40 5039.87,1916.59,2.40 5039.01,1917.08,2.40 5037.96,1917.31,2.40 5036.73,1917.28,2.40 5035.97,1923.63,2.40">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="25170" type="priority" x="5346.28" y="1543.34" z="3.10" incLanes="429#1_0" intLanes=":25170_0_0" shape="5346.28,1543.34,3.10 5343.61,1541.58,3.10 5346.28,1543.34,3.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="25252" type="priority" x="4870.66" y="1720.94" z="2.20" incLanes="-1670#0_0" intLanes=":25252_0_0" shape="4870.66,1720.94,2.20 4873.82,1721.47,2.20 4870.66,1720.94,2.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2553" type="priority" x="5454.04" y="2705.86" z="19.10" incLanes="1362#0_0" intLanes=":2553_0_0" shape="5456.99,2704.61,19.10 5451.09,2707.11,19.10 5455.36,2704.96,19.10 5452.72,2706.76,19.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="25733" type="priority" x="4496.75" y="1874.06" z="80.45" incLanes="-2081#2_0 2081#0_0 1692_0" intLanes=":25733_0_0 :25733_1_0 :25733_2_0 :25733_6_0 :25733_4_0 :25733_5_0" shape="4501.34,1879.70,80.45 4504.02,1873.88,80.45 4500.59,1872.38,80.45 4497.97,1871.43,80.45 4495.73,1870.89,80.45 4493.43,1870.62,80.45 4490.62,1870.46,80.45 4486.86,1870.26,80.45 4486.48,1876.65,80.45 4488.42,1877.13,80.45 4488.86,1877.62,80.45 4488.93,1878.26,80.45 4488.65,1879.07,80.45 4488.00,1880.04,80.45 4493.04,1883.98,80.45 4494.57,1882.21,80.45 4496.04,1880.86,80.45 4497.45,1879.93,80.45 4498.81,1879.43,80.45 4500.10,1879.35,80.45">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="25766" type="priority" x="4697.50" y="2548.33" z="150.20" incLanes="-2961#1_0" intLanes=":25766_0_0" shape="4697.50,2548.33,150.20 4695.64,2550.93,150.20 4697.50,2548.33,150.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="25787" type="dead_end" x="4571.23" y="2080.32" z="70.70" incLanes="2079#2_0" intLanes="" shape="4572.60,2079.49,70.70 4569.86,2081.15,70.70"/>
    <junction id="26023" type="priority" x="5461.86" y="2651.24" z="11.00" incLanes="1373_0" intLanes=":26023_0_0" shape="5461.86,2651.24,11.00 5464.87,2650.16,11.00 5461.86,2651.24,11.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26127" type="priority" x="5241.85" y="1515.61" z="0.50" incLanes="-429#0_0 547#1_0 4129_0" intLanes=":26127_0_0 :26127_1_0 :26127_2_0 :26127_6_0 :26127_4_0 :26127_5_0" shape="5248.30,1519.61,0.50 5249.07,1513.25,0.50 5246.30,1512.92,0.50 5244.26,1512.64,0.50 5242.59,1512.36,0.50 5240.93,1511.99,0.50 5238.94,1511.47,0.50 5236.25,1510.73,0.50 5234.54,1516.90,0.50 5236.51,1517.91,0.50 5237.14,1518.66,0.50 5237.52,1519.57,0.50 5237.67,1520.64,0.50 5237.57,1521.88,0.50 5243.88,1522.93,0.50 5244.65,1520.88,0.50 5245.30,1520.21,0.50 5246.13,1519.77,0.50 5247.13,1519.57,0.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="26131" type="dead_end" x="5492.80" y="2825.92" z="20.30" incLanes="-1338#4_0" intLanes="" shape="5492.80,2825.92,20.30 5495.12,2823.71,20.30 5492.80,2825.92,20.30"/>
    <junction id="26241" type="priority" x="4941.33" y="2223.55" z="70.80" incLanes="-1453#5_0 1453#4_0 -785#0_0" intLanes=":26241_0_0 :26241_1_0 :26241_2_0 :26241_6_0 :26241_4_0 :26241_5_0" shape="4945.24,2229.33,70.80 4948.30,2223.71,70.80 4934.94,2216.70,70.80 4932.03,2222.40,70.80 4933.67,2223.70,70.80 4933.94,2224.41,70.80 4933.84,2225.17,70.80 4933.38,2225.96,70.80 4932.54,2226.80,70.80 4936.68,2231.69,70.80 4938.32,2230.43,70.80 4939.87,2229.52,70.80 4941.34,2228.96,70.80 4942.73,2228.74,70.80 4944.02,2228.86,70.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="2634" type="priority" x="4542.84" y="1393.94" z="20.50" incLanes="1610_0" intLanes=":2634_0_0" shape="4544.72,1400.90,20.50 4547.55,1399.40,20.50 4546.91,1397.29,20.50 4547.03,1396.35,20.50 4547.43,1395.50,20.50 4548.12,1394.74,20.50 4549.10,1394.05,20.50 4545.93,1388.49,20.50 4544.24,1389.79,20.50 4543.14,1391.39,20.50 4542.64,1393.30,20.50 4542.73,1395.52,20.50 4543.43,1398.06,20.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="275" type="priority" x="4871.75" y="1899.90" z="2.80" incLanes="-1645#1_0 -2063_0 1645#0_0" intLanes=":275_0_0 :275_6_0 :275_2_0 :275_3_0 :275_4_0 :275_5_0" shape="4878.32,1904.05,2.80 4879.20,1897.72,2.80 4877.05,1896.93,2.80 4876.34,1896.22,2.80 4875.88,1895.30,2.80 4875.66,1894.18,2.80 4875.68,1892.84,2.80 4869.31,1892.20,2.80 4868.65,1894.33,2.80 4868.03,1895.01,2.80 4867.20,1895.44,2.80 4866.18,1895.60,2.80 4864.97,1895.51,2.80 4863.90,1901.82,2.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2803" type="dead_end" x="4323.33" y="2184.81" z="99.60" incLanes="3552#1_0" intLanes="" shape="4323.33,2184.81,99.60 4323.88,2187.96,99.60 4323.33,2184.81,99.60"/>
    <junction id="2934" type="priority" x="4591.80" y="1573.20" z="8.60" incLanes="-1632#0_0 -1687#2_0 1687#1_0" intLanes=":2934_0_0 :2934_1_0 :2934_2_0 :2934_3_0 :2934_4_0 :2934_6_0" shape="4598.68,1577.08,8.60 4599.29,1570.71,8.60 4597.12,1570.05,8.60 4596.41,1569.42,8.60 4595.93,1568.60,8.60 4595.70,1567.57,8.60 4595.71,1566.34,8.60 4589.35,1565.70,8.60 4587.93,1580.07,8.60 4594.30,1580.67,8.60 4594.96,1578.50,8.60 4595.59,1577.78,8.60 4596.42,1577.31,8.60 4597.45,1577.07,8.60">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="3088" type="priority" x="5461.18" y="2684.87" z="17.10" incLanes="-1326#0_0" intLanes=":3088_0_0" shape="5461.18,2684.87,17.10 5463.96,2683.28,17.10 5461.18,2684.87,17.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3149" type="priority" x="4521.14" y="1408.91" z="21.10" incLanes="2128#2_0 1695_0" intLanes=":3149_0_0 :3149_1_0" shape="4522.41,1413.40,21.10 4525.00,1411.52,21.10 4523.37,1409.12,21.10 4522.92,1408.19,21.10 4522.62,1407.20,21.10 4522.39,1405.97,21.10 4522.16,1404.33,21.10 4518.99,1404.74,21.10 4518.89,1406.60,21.10 4518.56,1407.36,21.10 4518.04,1408.01,21.10 4517.33,1408.55,21.10 4516.44,1408.98,21.10 4517.58,1411.97,21.10 4519.44,1411.63,21.10 4520.28,1411.76,21.10 4521.05,1412.10,21.10 4521.76,1412.65,21.10">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="3197" type="priority" x="4955.14" y="1940.73" z="22.90" incLanes="1701#0_0 -1701#2_0 1686_0" intLanes=":3197_0_0 :3197_1_0 :3197_2_0 :3197_6_0 :3197_4_0 :3197_5_0" shape="4960.49,1944.48,22.90 4961.13,1938.11,22.90 4958.10,1937.78,22.90 4955.87,1937.48,22.90 4954.05,1937.15,22.90 4952.24,1936.73,22.90 4947.10,1935.42,22.90 4945.54,1941.62,22.90 4946.45,1944.84,22.90 4951.78,1949.76,22.90 4953.34,1948.04,22.90 4954.85,1946.65,22.90 4956.33,1945.60,22.90 4957.76,1944.89,22.90 4959.15,1944.51,22.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="3328" type="priority" x="4686.22" y="2245.48" z="98.20" incLanes="3616#14_0 -2326_0 -4135_0" intLanes=":3328_0_0 :3328_1_0 :3328_2_0 :3328_6_0 :3328_4_0 :3328_5_0" shape="4686.35,2251.65,98.20 4691.75,2248.22,98.20 4690.52,2245.99,98.20 4689.95,2244.18,98.20 4689.89,2242.55,98.20 4690.19,2240.86,98.20 4690.71,2238.84,98.20 4691.30,2236.27,98.20 4685.02,2235.04,98.20 4684.27,2236.90,98.20 4683.73,2237.27,98.20 4683.08,2237.26,98.20 4682.31,2236.88,98.20 4681.42,2236.13,98.20 4676.89,2240.64,98.20 4679.10,2242.82,98.20 4680.75,2244.42,98.20 4682.08,2245.78,98.20 4683.30,2247.22,98.20 4684.65,2249.07,98.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="3391" type="priority" x="5246.64" y="2133.52" z="41.60" incLanes="-1313#2_0 1604_0 1313#1_0" intLanes=":3391_0_0 :3391_1_0 :3391_2_0 :3391_3_0" shape="5247.48,2138.18,41.60 5251.35,2133.09,41.60 5249.79,2131.61,41.60 5249.27,2130.86,41.60 5248.92,2130.09,41.60 5248.74,2129.31,41.60 5248.73,2128.52,41.60 5245.54,2128.22,41.60 5245.15,2129.48,41.60 5244.76,2129.94,41.60 5244.25,2130.30,41.60 5243.61,2130.55,41.60 5242.85,2130.68,41.60 5243.49,2137.05,41.60 5245.07,2136.97,41.60 5245.64,2137.07,41.60 5246.17,2137.28,41.60 5246.75,2137.65,41.60">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="347" type="priority" x="4440.93" y="1623.74" z="27.00" incLanes="1666#0_0 -1760#1_0" intLanes=":347_0_0 :347_1_0" shape="4441.51,1628.00,27.00 4445.11,1622.71,27.00 4439.47,1619.69,27.00 4438.49,1622.87,27.00 4438.62,1624.31,27.00 4439.17,1625.64,27.00 4440.13,1626.87,27.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3487" type="priority" x="5200.16" y="2294.41" z="43.90" incLanes="1338#5_0 1346#1_0 -1346#2_0" intLanes=":3487_0_0 :3487_1_0 :3487_2_0 :3487_3_0 :3487_4_0 :3487_6_0" shape="5202.20,2302.45,43.90 5207.32,2298.61,43.90 5206.37,2296.61,43.90 5206.39,2295.72,43.90 5206.73,2294.89,43.90 5207.40,2294.14,43.90 5208.40,2293.45,43.90 5205.27,2287.87,43.90 5202.37,2289.51,43.90 5200.24,2290.75,43.90 5198.54,2291.86,43.90 5196.90,2293.06,43.90 5194.99,2294.61,43.90 5192.45,2296.76,43.90 5196.59,2301.64,43.90 5198.57,2300.58,43.90 5199.52,2300.55,43.90 5200.44,2300.85,43.90 5201.33,2301.48,43.90">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="3859" type="priority" x="4716.59" y="1730.32" z="4.20" incLanes="1727#4_0 -434#0_0" intLanes=":3859_0_0 :3859_1_0 :3859_2_0" shape="4718.59,1725.87,4.20 4715.41,1725.59,4.20 4715.15,1726.41,4.20 4714.91,1726.69,4.20 4714.57,1726.89,4.20 4714.16,1727.00,4.20 4713.67,1727.03,4.20 4713.48,1733.43,4.20 4714.31,1733.62,4.20 4714.60,1733.84,4.20 4714.81,1734.14,4.20 4714.93,1734.51,4.20 4714.97,1734.97,4.20 4718.17,1734.99,4.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="4132" type="priority" x="4726.29" y="1622.03" z="3.80" incLanes="1727#2_0 -1778#0_0" intLanes=":4132_0_0 :4132_1_0 :4132_2_0" shape="4728.98,1617.87,3.80 4725.88,1617.09,3.80 4725.51,1617.86,3.80 4725.24,1618.10,3.80 4724.90,1618.23,3.80 4724.51,1618.26,3.80 4724.05,1618.20,3.80 4722.55,1624.41,3.80 4723.58,1624.83,3.80 4723.92,1625.13,3.80 4724.16,1625.48,3.80 4724.28,1625.90,3.80 4724.30,1626.37,3.80 4727.48,1626.65,3.80 4727.81,1623.36,3.80 4727.97,1622.22,3.80 4728.20,1621.08,3.80 4728.52,1619.71,3.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="422" type="dead_end" x="4583.23" y="1988.32" z="71.30" incLanes="1590_0" intLanes="" shape="4584.35,1989.46,71.30 4582.11,1987.18,71.30"/>
    <junction id="4403" type="priority" x="4793.46" y="1870.09" z="2.80" incLanes="-1648#4_0 1648#3_0 -732_0" intLanes=":4403_0_0 :4403_6_0 :4403_2_0 :4403_3_0 :4403_4_0 :4403_5_0" shape="4798.39,1874.11,2.80 4799.39,1867.79,2.80 4796.66,1866.54,2.80 4795.22,1865.29,2.80 4793.73,1863.62,2.80 4792.20,1861.53,2.80 4790.61,1859.03,2.80 4785.11,1862.30,2.80 4783.23,1865.00,2.80 4782.11,1871.36,2.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="4484" type="priority" x="5377.71" y="2171.89" z="34.10" incLanes="1388#0_0 -1388#4_0 -756#1_0" intLanes=":4484_0_0 :4484_1_0 :4484_2_0 :4484_6_0 :4484_4_0 :4484_5_0" shape="5375.13,2177.20,34.10 5381.48,2176.44,34.10 5381.26,2173.79,34.10 5381.32,2171.82,34.10 5381.65,2170.20,34.10 5382.23,2168.61,34.10 5383.03,2166.73,34.10 5384.04,2164.23,34.10 5378.06,2161.96,34.10 5376.98,2163.70,34.10 5376.35,2164.00,34.10 5375.65,2163.93,34.10 5374.88,2163.48,34.10 5374.05,2162.65,34.10 5369.17,2166.80,34.10 5370.91,2168.74,34.10 5372.28,2170.20,34.10 5373.34,2171.48,34.10 5374.13,2172.87,34.10 5374.71,2174.68,34.10">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="4731" type="priority" x="4789.50" y="2286.22" z="90.20" incLanes="-1443#1_0 2327_0" intLanes=":4731_0_0 :4731_1_0 :4731_2_0" shape="4790.44,2290.86,90.20 4794.21,2285.69,90.20 4792.36,2284.19,90.20 4791.71,2283.51,90.20 4791.23,2282.89,90.20 4790.93,2282.32,90.20 4790.81,2281.79,90.20 4787.62,2282.00,90.20 4787.67,2285.00,90.20 4787.49,2286.05,90.20 4787.12,2287.06,90.20 4786.54,2288.22,90.20 4785.70,2289.72,90.20 4788.50,2291.29,90.20 4789.04,2290.66,90.20 4789.35,2290.53,90.20 4789.69,2290.52,90.20 4790.05,2290.63,90.20">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="4811" type="priority" x="5171.08" y="1918.25" z="1.90" incLanes="-4124_0 -4121_0 4115#2_0" intLanes=":4811_0_0 :4811_6_0 :4811_2_0 :4811_3_0 :4811_4_0 :4811_5_0" shape="5176.12,1923.48,1.90 5178.30,1917.46,1.90 5176.37,1916.26,1.90 5175.76,1915.42,1.90 5175.39,1914.43,1.90 5175.27,1913.27,1.90 5175.39,1911.95,1.90 5169.07,1910.88,1.90 5168.29,1912.94,1.90 5167.64,1913.61,1.90 5166.81,1914.04,1.90 5165.80,1914.23,1.90 5164.62,1914.19,1.90 5163.80,1920.53,1.90 5166.48,1920.89,1.90 5168.46,1921.18,1.90 5170.08,1921.50,1.90 5171.68,1921.94,1.90 5173.58,1922.57,1.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5074" type="priority" x="5248.43" y="2241.66" z="38.50" incLanes="1392#4_0 -1392#5_0 -1346#0_0" intLanes=":5074_0_0 :5074_1_0 :5074_2_0 :5074_6_0 :5074_4_0 :5074_5_0" shape="5253.67,2252.23,38.50 5258.42,2247.94,38.50 5256.09,2245.39,38.50 5254.35,2243.51,38.50 5252.94,2241.95,38.50 5251.58,2240.35,38.50 5250.00,2238.34,38.50 5247.94,2235.57,38.50 5242.78,2239.35,38.50 5244.30,2241.76,38.50 5245.05,2243.73,38.50 5245.23,2245.55,38.50 5245.02,2247.47,38.50 5244.63,2249.76,38.50 5244.27,2252.70,38.50 5250.64,2253.25,38.50 5251.13,2251.36,38.50 5251.57,2251.00,38.50 5252.14,2251.02,38.50 5252.84,2251.43,38.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="5138" type="priority" x="5068.20" y="1904.95" z="1.90" incLanes="-4115#2_0 4115#1_0 -284_0" intLanes=":5138_0_0 :5138_1_0 :5138_2_0 :5138_6_0 :5138_4_0 :5138_5_0" shape="5074.97,1909.05,1.90 5075.79,1902.71,1.90 5061.52,1900.86,1.90 5060.69,1907.20,1.90 5062.84,1907.94,1.90 5063.55,1908.60,1.90 5064.01,1909.47,1.90 5064.22,1910.52,1.90 5064.19,1911.78,1.90 5070.55,1912.51,1.90 5071.24,1910.36,1.90 5071.88,1909.66,1.90 5072.72,1909.21,1.90 5073.75,1909.01,1.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="5400" type="dead_end" x="4724.98" y="1356.49" z="12.90" incLanes="1588_0" intLanes="" shape="4723.62,1355.65,12.90 4726.34,1357.33,12.90"/>
    <junction id="5800" type="priority" x="5081.50" y="2076.08" z="50.50" incLanes="-1341_0 -425_0 -1626_0 1484_0" intLanes=":5800_0_0 :5800_1_0 :5800_2_0 :5800_3_0 :5800_4_0 :5800_12_0 :5800_6_0 :5800_7_0 :5800_8_0 :5800_9_0 :5800_10_0 :5800_13_0" shape="5083.26,2084.53,50.50 5088.59,2081.00,50.50 5087.78,2078.99,50.50 5087.87,2078.15,50.50 5088.30,2077.41,50.50 5089.05,2076.78,50.50 5090.13,2076.26,50.50 5087.88,2070.27,50.50 5085.22,2070.76,50.50 5084.15,2070.54,50.50 5083.24,2070.00,50.50 5082.50,2069.14,50.50 5081.92,2067.97,50.50 5075.92,2070.19,50.50 5076.26,2072.39,50.50 5075.99,2073.27,50.50 5075.44,2074.01,50.50 5074.59,2074.59,50.50 5073.45,2075.03,50.50 5075.19,2081.19,50.50 5078.28,2080.94,50.50 5079.67,2081.33,50.50 5080.97,2082.06,50.50 5082.16,2083.12,50.50">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="5817" type="priority" x="5346.74" y="2132.12" z="36.40" incLanes="756#0_0" intLanes=":5817_0_0" shape="5346.74,2132.12,36.40 5344.03,2133.83,36.40 5346.74,2132.12,36.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5837" type="priority" x="4672.97" y="1580.74" z="5.70" incLanes="-434#2_0 1632#1_0 434#1_0" intLanes=":5837_0_0 :5837_6_0 :5837_2_0 :5837_3_0 :5837_4_0 :5837_5_0" shape="4677.38,1574.53,5.70 4671.08,1573.36,5.70 4670.20,1575.50,5.70 4669.45,1576.21,5.70 4668.51,1576.68,5.70 4667.36,1576.91,5.70 4666.02,1576.90,5.70 4665.44,1583.28,5.70 4667.61,1583.92,5.70 4668.32,1584.54,5.70 4668.79,1585.36,5.70 4669.01,1586.39,5.70 4668.99,1587.61,5.70 4675.35,1588.32,5.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5851" type="priority" x="4544.67" y="1410.54" z="19.70" incLanes="2128#5_0" intLanes=":5851_0_0 :5851_1_0" shape="4547.45,1414.14,19.70 4549.14,1411.42,19.70 4547.78,1410.21,19.70 4547.39,1409.49,19.70 4547.18,1408.70,19.70 4547.17,1407.85,19.70 4547.34,1406.92,19.70 4544.26,1406.06,19.70 4543.43,1408.70,19.70 4543.00,1409.58,19.70 4542.43,1410.39,19.70 4541.63,1411.27,19.70 4540.51,1412.39,19.70 4542.75,1414.67,19.70 4544.23,1413.67,19.70 4545.00,1413.48,19.70 4545.80,1413.50,19.70 4546.61,1413.72,19.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5884" type="dead_end" x="5197.67" y="2733.62" z="95.30" incLanes="-3616#8_0" intLanes="" shape="5197.67,2733.62,95.30 5199.73,2731.17,95.30 5197.67,2733.62,95.30"/>
    <junction id="5889" type="priority" x="4758.77" y="2372.60" z="108.20" incLanes="-1416#2_0 3625#0_0 -3625#1_0" intLanes=":5889_0_0 :5889_1_0 :5889_2_0 :5889_3_0 :5889_4_0 :5889_6_0" shape="4760.72,2380.18,108.20 4765.73,2376.19,108.20 4764.69,2374.19,108.20 4764.64,2373.24,108.20 4764.90,2372.32,108.20 4765.46,2371.44,108.20 4766.33,2370.59,108.20 4762.30,2365.62,108.20 4760.65,2366.97,108.20 4759.36,2367.97,108.20 4758.19,2368.67,108.20 4756.94,2369.10,108.20 4755.37,2369.33,108.20 4753.26,2369.40,108.20 4753.26,2375.80,108.20 4755.85,2376.29,108.20 4757.11,2376.89,108.20 4758.34,2377.75,108.20 4759.55,2378.84,108.20">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="5963" type="priority" x="4922.16" y="2264.69" z="72.70" incLanes="-1451_0 785#0_0 -785#1_0" intLanes=":5963_0_0 :5963_1_0 :5963_2_0 :5963_6_0 :5963_4_0 :5963_5_0" shape="4924.88,2273.77,72.70 4930.03,2269.97,72.70 4928.43,2267.88,72.70 4927.21,2266.32,72.70 4926.27,2264.96,72.70 4925.56,2263.51,72.70 4925.00,2261.67,72.70 4924.50,2259.12,72.70 4918.18,2260.14,72.70 4918.45,2262.51,72.70 4918.36,2264.29,72.70 4917.95,2265.74,72.70 4917.23,2267.14,72.70 4916.22,2268.76,72.70 4914.96,2270.85,72.70 4920.52,2274.02,72.70 4921.89,2272.45,72.70 4922.60,2272.22,72.70 4923.34,2272.37,72.70 4924.10,2272.88,72.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="5975" type="priority" x="5066.04" y="1923.67" z="2.90" incLanes="-1593_0 284_0 1645#2_0" intLanes=":5975_0_0 :5975_6_0 :5975_2_0 :5975_3_0 :5975_4_0 :5975_5_0" shape="5072.89,1927.62,2.90 5073.57,1921.25,2.90 5071.41,1920.58,2.90 5070.70,1919.94,2.90 5070.23,1919.11,2.90 5070.02,1918.08,2.90 5070.05,1916.86,2.90 5063.69,1916.12,2.90 5062.99,1918.30,2.90 5062.35,1919.02,2.90 5061.51,1919.50,2.90 5060.48,1919.72,2.90 5059.25,1919.70,2.90 5058.55,1926.06,2.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="6059" type="dead_end" x="5436.20" y="2291.39" z="17.60" incLanes="" intLanes="" shape="5434.61,2291.55,17.60 5437.79,2291.23,17.60"/>
    <junction id="6142" type="priority" x="4479.74" y="2135.96" z="76.10" incLanes="735#0_0 3720#0_0" intLanes=":6142_2_0 :6142_1_0" shape="4479.93,2141.22,76.10 4482.94,2140.14,76.10 4482.62,2137.61,76.10 4482.90,2136.34,76.10 4483.47,2135.06,76.10 4484.34,2133.77,76.10 4485.49,2132.47,76.10 4483.23,2130.21,76.10 4481.51,2131.36,76.10 4480.77,2131.39,76.10 4480.12,2131.05,76.10 4479.55,2130.34,76.10 4479.06,2129.27,76.10 4476.05,2130.34,76.10">
        <request index="0" response="10" foes="10" cont="1"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="6224" type="priority" x="4612.22" y="1980.55" z="65.00" incLanes="--427912_0 1638#2_0" intLanes=":6224_0_0 :6224_1_0" shape="4611.09,1986.11,65.00 4606.63,1981.52,65.00 4605.29,1982.70,65.00 4604.78,1983.05,65.00 4604.23,1983.37,65.00 4603.55,1983.73,65.00 4602.65,1984.24,65.00 4604.26,1987.01,65.00 4604.55,1987.13,65.00 4604.26,1987.65,65.00 4603.68,1988.49,65.00 4602.81,1989.63,65.00 4601.66,1991.08,65.00 4604.15,1993.09,65.00 4605.49,1991.49,65.00 4606.53,1990.34,65.00 4607.45,1989.45,65.00 4609.56,1987.55,65.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6359" type="priority" x="4794.02" y="1688.31" z="1.85" incLanes="1648#2_0 732_0 -1648#3_0" intLanes=":6359_0_0 :6359_6_0 :6359_2_0 :6359_3_0 :6359_4_0 :6359_5_0" shape="4799.73,1684.33,1.85 4794.06,1681.35,1.85 4791.95,1683.20,1.85 4790.24,1683.75,1.85 4788.09,1684.03,1.85 4785.50,1684.07,1.85 4782.48,1683.84,1.85 4781.80,1690.21,1.85 4783.65,1690.72,1.85 4783.99,1691.14,1.85 4783.92,1691.68,1.85 4783.46,1692.32,1.85 4782.61,1693.08,1.85 4786.52,1698.15,1.85 4789.82,1695.68,1.85 4792.32,1693.85,1.85 4794.29,1692.22,1.85 4796.01,1690.37,1.85 4797.73,1687.88,1.85">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="6447" type="priority" x="5546.71" y="1798.61" z="1.80" incLanes="423_0" intLanes=":6447_0_0" shape="5546.71,1798.61,1.80 5549.13,1796.51,1.80 5546.71,1798.61,1.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6746" type="priority" x="4446.26" y="1437.19" z="26.40" incLanes="-1643_0 1663#0_0" intLanes=":6746_0_0 :6746_1_0" shape="4443.92,1440.84,26.40 4450.10,1439.20,26.40 4447.92,1433.18,26.40 4445.03,1434.92,26.40 4444.17,1436.10,26.40 4443.69,1437.47,26.40 4443.61,1439.05,26.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="7021" type="priority" x="5103.84" y="2439.15" z="66.30" incLanes="933_0 -1419_0" intLanes=":7021_0_0 :7021_1_0 :7021_2_0" shape="5106.30,2443.90,66.30 5108.57,2441.65,66.30 5107.09,2440.15,66.30 5105.98,2439.06,66.30 5105.05,2438.18,66.30 5104.07,2437.35,66.30 5102.86,2436.37,66.30 5101.20,2435.07,66.30 5099.24,2437.60,66.30 5099.75,2438.34,66.30 5099.79,2438.80,66.30 5099.69,2439.33,66.30 5099.45,2439.92,66.30 5099.07,2440.57,66.30 5104.42,2444.09,66.30 5105.00,2443.51,66.30 5105.30,2443.42,66.30 5105.62,2443.45,66.30 5105.96,2443.61,66.30">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="7138" type="priority" x="4652.29" y="2200.37" z="99.80" incLanes="-4131#3_0 4131#1_0 4135_0" intLanes=":7138_0_0 :7138_1_0 :7138_2_0 :7138_6_0 :7138_4_0 :7138_5_0" shape="4657.69,2205.49,99.80 4659.67,2199.40,99.80 4657.35,2198.65,99.80 4655.64,2198.03,99.80 4654.27,2197.42,99.80 4652.99,2196.64,99.80 4651.53,2195.57,99.80 4649.64,2194.04,99.80 4645.57,2198.97,99.80 4646.99,2200.74,99.80 4647.32,2201.77,99.80 4647.40,2202.89,99.80 4647.23,2204.10,99.80 4646.81,2205.41,99.80 4652.92,2207.78,99.80 4652.14,2205.39,99.80 4652.64,2204.81,99.80 4653.73,2204.63,99.80 4655.42,2204.86,99.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="7301" type="dead_end" x="4434.68" y="1392.65" z="25.90" incLanes="1757#0_0" intLanes="" shape="4433.25,1393.38,25.90 4436.11,1391.92,25.90"/>
    <junction id="7351" type="priority" x="4424.00" y="2354.57" z="132.70" incLanes="1439_0" intLanes=":7351_0_0" shape="4424.00,2354.57,132.70 4427.16,2355.05,132.70 4424.00,2354.57,132.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7355" type="priority" x="4557.36" y="2076.29" z="70.70" incLanes="735#1_0" intLanes=":7355_0_0" shape="4558.31,2074.68,70.70 4555.49,2076.20,70.70 4558.15,2077.99,70.70 4558.65,2076.90,70.70 4558.73,2076.36,70.70 4558.70,2075.80,70.70 4558.56,2075.24,70.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7416" type="priority" x="4696.06" y="2499.91" z="137.90" incLanes="1441_0" intLanes=":7416_0_0" shape="4696.06,2499.91,137.90 4695.09,2502.96,137.90 4696.06,2499.91,137.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7488" type="priority" x="5194.44" y="1779.46" z="1.90" incLanes="4121_0" intLanes=":7488_0_0" shape="5194.44,1779.46,1.90 5191.28,1778.93,1.90 5194.44,1779.46,1.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7562" type="priority" x="4626.32" y="2101.59" z="75.30" incLanes="-1453#2_0 -1600#1_0 1453#0_0" intLanes=":7562_0_0 :7562_6_0 :7562_2_0 :7562_3_0 :7562_4_0 :7562_5_0" shape="4634.91,2104.15,75.30 4634.42,2097.77,75.30 4632.31,2097.50,75.30 4631.66,2097.02,75.30 4631.29,2096.31,75.30 4631.18,2095.36,75.30 4631.35,2094.18,75.30 4625.12,2092.71,75.30 4624.55,2094.75,75.30 4623.86,2096.51,75.30 4623.04,2097.99,75.30 4622.11,2099.20,75.30 4621.05,2100.12,75.30 4619.88,2100.76,75.30 4622.30,2106.69,75.30 4624.86,2105.69,75.30 4626.79,2105.06,75.30 4628.43,2104.69,75.30 4630.11,2104.48,75.30 4632.16,2104.34,75.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="7791" type="priority" x="5126.46" y="2478.08" z="67.10" incLanes="-1305#0_0 1303#0_0" intLanes=":7791_0_0 :7791_1_0 :7791_2_0" shape="5128.98,2484.83,67.10 5133.36,2480.16,67.10 5131.17,2478.21,67.10 5129.48,2476.78,67.10 5128.12,2475.55,67.10 5126.96,2474.20,67.10 5125.82,2472.37,67.10 5124.57,2469.76,67.10 5121.64,2471.04,67.10 5122.70,2473.85,67.10 5123.31,2476.41,67.10 5123.48,2478.72,67.10 5123.19,2480.77,67.10 5122.46,2482.57,67.10 5121.33,2484.04,67.10 5124.13,2485.59,67.10 5125.53,2483.95,67.10 5126.31,2483.65,67.10 5127.15,2483.70,67.10 5128.04,2484.09,67.10">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="7882" type="priority" x="5291.44" y="1961.72" z="1.90" incLanes="4124_0" intLanes=":7882_0_0" shape="5291.44,1961.72,1.90 5292.53,1958.71,1.90 5291.44,1961.72,1.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="8342" type="priority" x="5145.58" y="1993.68" z="39.10" incLanes="-1609#0_0 -1701#0_0" intLanes=":8342_0_0 :8342_4_0 :8342_2_0 :8342_3_0" shape="5156.54,2002.43,39.10 5159.29,1996.65,39.10 5159.43,1996.10,39.10 5159.62,1992.90,39.10 5156.37,1992.67,39.10 5153.97,1992.39,39.10 5152.02,1992.03,39.10 5150.08,1991.56,39.10 5147.73,1990.94,39.10 5144.57,1990.14,39.10 5143.04,1996.35,39.10 5146.08,1997.19,39.10 5148.25,1998.01,39.10 5149.98,1998.86,39.10 5151.67,1999.84,39.10 5153.72,2001.00,39.10">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="8382" type="priority" x="5318.66" y="2614.49" z="52.30" incLanes="-1345#10_0 1345#4_0 1329_0" intLanes=":8382_0_0 :8382_1_0 :8382_2_0 :8382_6_0 :8382_4_0 :8382_5_0" shape="5318.46,2621.35,52.30 5324.20,2618.53,52.30 5317.74,2605.09,52.30 5311.96,2607.84,52.30 5312.47,2609.86,52.30 5312.25,2610.58,52.30 5311.71,2611.11,52.30 5310.85,2611.44,52.30 5309.68,2611.58,52.30 5309.88,2617.98,52.30 5312.01,2618.01,52.30 5313.86,2618.25,52.30 5315.43,2618.71,52.30 5316.72,2619.38,52.30 5317.73,2620.26,52.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="848" type="priority" x="4573.29" y="1760.24" z="8.60" incLanes="-731#0_0" intLanes=":848_0_0" shape="4573.29,1760.24,8.60 4575.83,1758.29,8.60 4573.29,1760.24,8.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="8612" type="priority" x="4571.03" y="2055.42" z="69.30" incLanes="2079#0_0 1743_0" intLanes=":8612_0_0 :8612_1_0" shape="4575.24,2053.22,69.30 4572.89,2051.05,69.30 4572.29,2051.50,69.30 4572.04,2051.51,69.30 4571.83,2051.38,69.30 4571.66,2051.11,69.30 4571.52,2050.69,69.30 4568.41,2051.46,69.30 4569.00,2053.36,69.30 4569.19,2054.06,69.30 4569.22,2054.75,69.30 4569.03,2055.51,69.30 4568.56,2056.47,69.30 4571.32,2058.08,69.30 4572.57,2056.14,69.30 4573.08,2055.50,69.30 4573.64,2054.90,69.30 4574.33,2054.19,69.30">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="9257" type="priority" x="5051.65" y="2394.40" z="62.70" incLanes="-427920_0 1402_0" intLanes=":9257_0_0 :9257_2_0" shape="5053.37,2396.81,62.70 5054.55,2393.84,62.70 5053.25,2393.21,62.70 5052.86,2392.87,62.70 5052.53,2392.45,62.70 5052.22,2391.90,62.70 5051.86,2391.16,62.70 5048.98,2392.55,62.70 5049.22,2393.43,62.70 5049.18,2393.84,62.70 5049.04,2394.22,62.70 5048.79,2394.58,62.70 5048.44,2394.92,62.70 5050.44,2397.42,62.70 5051.43,2396.82,62.70 5051.91,2396.67,62.70 5052.40,2396.62,62.70 5052.88,2396.66,62.70">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="9294" type="dead_end" x="4364.45" y="1785.60" z="81.20" incLanes="-2081#1_0" intLanes="" shape="4364.45,1785.60,81.20 4361.46,1786.73,81.20 4364.45,1785.60,81.20"/>
    <junction id="932" type="priority" x="4998.48" y="2105.08" z="55.30" incLanes="-2070#5_0 -1484_0 2070#4_0 1600#3_0" intLanes=":932_0_0 :932_1_0 :932_12_0 :932_3_0 :932_4_0 :932_5_0 :932_6_0 :932_7_0 :932_13_0 :932_9_0 :932_10_0 :932_11_0" shape="4998.19,2113.26,55.30 5004.17,2110.97,55.30 5003.80,2108.78,55.30 5004.06,2107.90,55.30 5004.61,2107.18,55.30 5005.45,2106.60,55.30 5006.59,2106.18,55.30 5004.90,2100.00,55.30 5002.09,2100.15,55.30 5000.88,2099.69,55.30 4999.81,2098.88,55.30 4998.87,2097.73,55.30 4998.05,2096.22,55.30 4992.20,2098.82,55.30 4992.66,2100.91,55.30 4992.43,2101.69,55.30 4991.88,2102.30,55.30 4991.03,2102.74,55.30 4989.86,2103.00,55.30 4990.71,2109.35,55.30 4994.07,2109.44,55.30 4995.42,2109.94,55.30 4996.56,2110.75,55.30 4997.48,2111.85,55.30">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="9337" type="priority" x="4840.81" y="2337.16" z="87.10" incLanes="-1443#2_0 785#5_0 1443#0_0" intLanes=":9337_0_0 :9337_6_0 :9337_2_0 :9337_3_0 :9337_4_0 :9337_5_0" shape="4843.72,2344.86,87.10 4848.36,2340.45,87.10 4847.18,2338.57,87.10 4847.09,2337.67,87.10 4847.32,2336.80,87.10 4847.89,2335.96,87.10 4848.79,2335.14,87.10 4844.93,2330.03,87.10 4842.54,2331.29,87.10 4841.42,2331.44,87.10 4840.37,2331.27,87.10 4839.37,2330.78,87.10 4838.42,2329.97,87.10 4833.77,2334.36,87.10">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="9401" type="priority" x="4850.32" y="1389.07" z="4.30" incLanes="-1648#0_0" intLanes=":9401_0_0" shape="4852.09,1392.64,4.30 4853.22,1386.34,4.30 4851.15,1386.77,4.30 4850.56,1387.50,4.30 4850.00,1388.37,4.30 4849.23,1389.24,4.30 4848.04,1389.95,4.30 4849.22,1392.92,4.30 4850.24,1392.56,4.30 4850.62,1392.49,4.30 4851.01,1392.48,4.30 4851.47,1392.53,4.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="9424" type="traffic_light" x="4748.19" y="1900.96" z="6.80" incLanes="1701#1_0 -1645#0_0 1727#5_0" intLanes=":9424_0_0 :9424_7_0 :9424_2_0 :9424_3_0 :9424_4_0 :9424_5_0 :9424_8_0" shape="4764.38,1906.92,6.80 4765.44,1900.61,6.80 4762.33,1900.05,6.80 4760.04,1899.43,6.80 4758.49,1898.74,6.80 4757.68,1897.98,6.80 4757.62,1897.15,6.80 4758.29,1896.25,6.80 4754.04,1891.47,6.80 4751.46,1893.30,6.80 4750.53,1893.54,6.80 4749.84,1893.33,6.80 4749.39,1892.68,6.80 4749.18,1891.57,6.80 4745.99,1891.78,6.80 4746.02,1893.88,6.80 4745.82,1895.54,6.80 4745.37,1896.74,6.80 4744.69,1897.49,6.80 4743.77,1897.79,6.80 4742.61,1897.64,6.80 4741.70,1900.70,6.80 4746.48,1902.20,6.80 4752.90,1904.40,6.80 4755.82,1905.26,6.80 4759.43,1906.08,6.80">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0110000" foes="0111000" cont="1"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000001" foes="0001001" cont="1"/>
    </junction>
    <junction id="9441" type="priority" x="4798.81" y="2194.67" z="81.80" incLanes="-1463#3_0 -2192#4_0 1463#2_0" intLanes=":9441_0_0 :9441_6_0 :9441_2_0 :9441_3_0 :9441_4_0 :9441_5_0" shape="4805.44,2193.04,81.80 4801.17,2188.27,81.80 4798.87,2189.47,81.80 4797.47,2189.64,81.80 4795.91,2189.53,81.80 4794.20,2189.13,81.80 4792.32,2188.44,81.80 4789.82,2194.33,81.80 4791.57,2195.53,81.80 4791.92,2196.26,81.80 4791.93,2197.06,81.80 4791.58,2197.94,81.80 4790.87,2198.91,81.80 4795.70,2203.11,81.80 4797.66,2200.86,81.80 4799.11,2199.19,81.80 4800.34,2197.84,81.80 4801.62,2196.55,81.80 4803.22,2195.04,81.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="9592" type="priority" x="4619.41" y="1469.79" z="12.70" incLanes="--427879_0 -427880#0_0 -2816#2_0" intLanes=":9592_0_0 :9592_6_0 :9592_2_0 :9592_3_0 :9592_4_0 :9592_5_0" shape="4626.64,1473.80,12.70 4627.34,1467.44,12.70 4625.23,1466.76,12.70 4624.58,1466.14,12.70 4624.21,1465.32,12.70 4624.11,1464.31,12.70 4624.28,1463.11,12.70 4618.05,1461.63,12.70 4617.09,1463.79,12.70 4616.37,1464.42,12.70 4615.49,1464.77,12.70 4614.45,1464.82,12.70 4613.25,1464.58,12.70 4611.39,1470.70,12.70 4614.57,1471.66,12.70 4616.94,1472.32,12.70 4618.91,1472.78,12.70 4620.91,1473.12,12.70 4623.34,1473.43,12.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="9694" type="priority" x="4545.18" y="1930.35" z="80.20" incLanes="-1718#11_0 2081#2_0 1718#10_0" intLanes=":9694_0_0 :9694_6_0 :9694_2_0 :9694_3_0 :9694_4_0 :9694_5_0" shape="4553.04,1928.02,80.20 4548.97,1923.08,80.20 4547.01,1924.13,80.20 4546.10,1924.16,80.20 4545.24,1923.86,80.20 4544.43,1923.24,80.20 4543.67,1922.30,80.20 4538.34,1925.84,80.20 4539.55,1928.45,80.20 4539.70,1929.65,80.20 4539.54,1930.78,80.20 4539.07,1931.84,80.20 4538.29,1932.83,80.20 4542.87,1937.30,80.20 4544.93,1935.21,80.20 4546.46,1933.68,80.20 4547.76,1932.46,80.20 4549.11,1931.28,80.20 4550.77,1929.89,80.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="9768" type="priority" x="4581.58" y="1884.37" z="59.70" incLanes="-427912_0 -2184#3_0" intLanes=":9768_0_0 :9768_1_0 :9768_2_0 :9768_3_0" shape="4583.51,1890.63,59.70 4587.93,1886.01,59.70 4586.67,1884.21,59.70 4586.52,1883.31,59.70 4586.69,1882.42,59.70 4587.17,1881.52,59.70 4587.97,1880.64,59.70 4585.79,1878.29,59.70 4583.84,1879.50,59.70 4582.88,1879.65,59.70 4581.94,1879.48,59.70 4581.01,1879.00,59.70 4580.09,1878.21,59.70 4575.48,1882.66,59.70 4576.69,1884.53,59.70 4576.83,1885.46,59.70 4576.67,1886.39,59.70 4576.20,1887.32,59.70 4575.43,1888.24,59.70 4577.69,1890.51,59.70 4579.57,1889.29,59.70 4580.53,1889.15,59.70 4581.51,1889.33,59.70 4582.50,1889.83,59.70">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cluster_10266_13918" type="priority" x="5198.90" y="2171.56" z="42.58" incLanes="1313#0_0 -1313#1_0 -1376#1_0 -1427#0_0" intLanes=":cluster_10266_13918_0_0 :cluster_10266_13918_1_0 :cluster_10266_13918_12_0 :cluster_10266_13918_3_0 :cluster_10266_13918_4_0 :cluster_10266_13918_5_0 :cluster_10266_13918_6_0 :cluster_10266_13918_7_0 :cluster_10266_13918_13_0 :cluster_10266_13918_9_0 :cluster_10266_13918_10_0 :cluster_10266_13918_11_0" shape="5205.01,2180.76,42.58 5210.27,2177.11,42.58 5209.18,2174.88,42.58 5208.95,2173.73,42.58 5208.94,2172.56,42.58 5209.14,2171.36,42.58 5209.56,2170.14,42.58 5203.66,2167.65,42.58 5201.25,2169.15,42.58 5199.29,2168.54,42.58 5196.84,2167.01,42.58 5193.88,2164.58,42.58 5190.42,2161.23,42.58 5185.84,2165.70,42.58 5187.04,2167.56,42.58 5187.14,2168.46,42.58 5186.91,2169.33,42.58 5186.35,2170.17,42.58 5185.45,2170.99,42.58 5189.34,2176.08,42.58 5192.03,2174.48,42.58 5194.69,2173.83,42.58 5197.32,2174.14,42.58 5199.92,2175.40,42.58 5202.48,2177.60,42.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="cluster_12076_9428" type="priority" x="4523.51" y="1437.00" z="19.80" incLanes="2816#1_0 4117#2_0 2131#7_0" intLanes=":cluster_12076_9428_0_0 :cluster_12076_9428_1_0 :cluster_12076_9428_2_0 :cluster_12076_9428_3_0 :cluster_12076_9428_4_0 :cluster_12076_9428_5_0" shape="4527.04,1446.98,19.80 4528.74,1440.81,19.80 4526.64,1438.55,19.80 4526.26,1436.34,19.80 4526.32,1433.42,19.80 4526.83,1429.77,19.80 4527.79,1425.41,19.80 4524.68,1424.63,19.80 4523.32,1427.12,19.80 4522.11,1428.28,19.80 4520.54,1429.39,19.80 4518.62,1430.44,19.80 4516.34,1431.44,19.80 4518.70,1437.39,19.80 4520.40,1438.03,19.80 4520.66,1439.56,19.80 4520.53,1441.90,19.80 4520.01,1445.05,19.80 4519.10,1449.01,19.80 4522.20,1449.80,19.80 4523.18,1447.76,19.80 4523.90,1447.15,19.80 4524.79,1446.82,19.80 4525.84,1446.77,19.80">
        <request index="0" response="111000" foes="111000" cont="0"/>
        <request index="1" response="110100" foes="110100" cont="0"/>
        <request index="2" response="010000" foes="010010" cont="0"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000111" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="cluster_12458_18735" type="priority" x="4856.74" y="2325.14" z="83.30" incLanes="-1448_0 785#2_0 1476_0 -785#5_0" intLanes=":cluster_12458_18735_0_0 :cluster_12458_18735_1_0 :cluster_12458_18735_2_0 :cluster_12458_18735_3_0 :cluster_12458_18735_4_0 :cluster_12458_18735_12_0 :cluster_12458_18735_6_0 :cluster_12458_18735_7_0 :cluster_12458_18735_8_0 :cluster_12458_18735_9_0 :cluster_12458_18735_10_0 :cluster_12458_18735_13_0" shape="4857.20,2335.56,83.30 4861.30,2330.65,83.30 4860.71,2328.37,83.30 4861.50,2326.81,83.30 4863.03,2324.96,83.30 4865.28,2322.83,83.30 4868.26,2320.42,83.30 4864.37,2315.33,83.30 4862.36,2316.32,83.30 4861.43,2316.33,83.30 4860.55,2316.02,83.30 4859.72,2315.40,83.30 4858.95,2314.45,83.30 4853.65,2318.05,83.30 4853.87,2320.89,83.30 4852.92,2322.65,83.30 4851.28,2324.64,83.30 4848.94,2326.86,83.30 4845.89,2329.31,83.30 4849.75,2334.42,83.30 4852.00,2333.47,83.30 4853.21,2333.50,83.30 4854.48,2333.85,83.30 4855.81,2334.54,83.30">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="cluster_1364_5551" type="priority" x="4763.16" y="2498.38" z="123.70" incLanes="-2968#4_0 -1436_0 2968#0_0 3605#9_0" intLanes=":cluster_1364_5551_0_0 :cluster_1364_5551_1_0 :cluster_1364_5551_12_0 :cluster_1364_5551_3_0 :cluster_1364_5551_4_0 :cluster_1364_5551_5_0 :cluster_1364_5551_6_0 :cluster_1364_5551_7_0 :cluster_1364_5551_13_0 :cluster_1364_5551_9_0 :cluster_1364_5551_10_0 :cluster_1364_5551_11_0" shape="4768.08,2512.10,123.70 4773.42,2508.57,123.70 4772.79,2506.43,123.70 4773.10,2505.42,123.70 4773.82,2504.46,123.70 4774.97,2503.54,123.70 4776.53,2502.67,123.70 4773.75,2496.90,123.70 4770.17,2496.29,123.70 4767.49,2494.65,123.70 4764.23,2492.13,123.70 4760.37,2488.73,123.70 4755.92,2484.43,123.70 4751.40,2488.96,123.70 4752.57,2490.71,123.70 4752.61,2491.49,123.70 4752.29,2492.20,123.70 4751.61,2492.84,123.70 4750.58,2493.41,123.70 4753.17,2499.26,123.70 4757.04,2499.71,123.70 4759.39,2501.37,123.70 4762.01,2503.98,123.70 4764.91,2507.56,123.70">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="cluster_136_17440" type="priority" x="4904.66" y="2391.10" z="85.05" incLanes="-3635_0 -1424#2_0 1443#2_0 -1446#1_0" intLanes=":cluster_136_17440_0_0 :cluster_136_17440_1_0 :cluster_136_17440_2_0 :cluster_136_17440_3_0 :cluster_136_17440_4_0 :cluster_136_17440_12_0 :cluster_136_17440_6_0 :cluster_136_17440_7_0 :cluster_136_17440_8_0 :cluster_136_17440_9_0 :cluster_136_17440_10_0 :cluster_136_17440_13_0" shape="4908.68,2399.83,85.05 4913.96,2396.21,85.05 4913.07,2394.12,85.05 4913.09,2393.16,85.05 4913.41,2392.26,85.05 4914.04,2391.41,85.05 4914.98,2390.61,85.05 4911.30,2385.38,85.05 4909.45,2386.34,85.05 4907.45,2386.75,85.05 4905.29,2386.60,85.05 4902.99,2385.90,85.05 4900.54,2384.63,85.05 4897.93,2382.81,85.05 4893.98,2387.84,85.05 4895.40,2389.52,85.05 4895.61,2390.38,85.05 4895.48,2391.25,85.05 4895.02,2392.15,85.05 4894.21,2393.05,85.05 4898.60,2397.71,85.05 4900.34,2396.40,85.05 4902.05,2395.75,85.05 4903.75,2395.77,85.05 4905.41,2396.45,85.05 4907.06,2397.81,85.05">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="cluster_15970_16747" type="priority" x="5041.04" y="2197.86" z="54.70" incLanes="1456#1_0 1609#3_0 2070#5_0 -1478_0" intLanes=":cluster_15970_16747_0_0 :cluster_15970_16747_1_0 :cluster_15970_16747_2_0 :cluster_15970_16747_3_0 :cluster_15970_16747_4_0 :cluster_15970_16747_12_0 :cluster_15970_16747_6_0 :cluster_15970_16747_7_0 :cluster_15970_16747_8_0 :cluster_15970_16747_9_0 :cluster_15970_16747_10_0 :cluster_15970_16747_11_0" shape="5044.05,2211.17,54.70 5049.73,2208.21,54.70 5049.16,2205.89,54.70 5049.39,2204.77,54.70 5049.95,2203.67,54.70 5050.84,2202.60,54.70 5052.07,2201.55,54.70 5048.25,2196.41,54.70 5045.58,2195.85,54.70 5043.84,2193.97,54.70 5041.84,2191.01,54.70 5039.57,2186.98,54.70 5037.04,2181.87,54.70 5031.25,2184.61,54.70 5031.76,2186.57,54.70 5031.54,2187.21,54.70 5031.01,2187.64,54.70 5030.15,2187.83,54.70 5028.99,2187.81,54.70 5028.32,2194.17,54.70 5030.78,2194.86,54.70 5033.30,2196.40,54.70 5035.89,2198.80,54.70 5038.55,2202.06,54.70 5041.26,2206.18,54.70">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="cluster_16672_19169_20280_7622" type="priority" x="5484.99" y="2531.19" z="5.72" incLanes="1326#1_0" intLanes=":cluster_16672_19169_20280_7622_0_0" shape="5479.90,2519.37,5.72 5476.73,2519.79,5.72 5476.60,2521.93,5.72 5476.20,2522.75,5.72 5475.56,2523.41,5.72 5474.69,2523.91,5.72 5473.59,2524.24,5.72 5474.90,2530.51,5.72 5476.80,2529.83,5.72 5478.27,2528.68,5.72 5479.32,2527.06,5.72 5479.94,2524.97,5.72 5480.13,2522.40,5.72">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_17017_4504" type="priority" x="4963.85" y="2046.54" z="54.30" incLanes="-2070#4_0 1626_0 2070#0_0 -995_0" intLanes=":cluster_17017_4504_0_0 :cluster_17017_4504_1_0 :cluster_17017_4504_2_0 :cluster_17017_4504_3_0 :cluster_17017_4504_4_0 :cluster_17017_4504_12_0 :cluster_17017_4504_6_0 :cluster_17017_4504_7_0 :cluster_17017_4504_8_0 :cluster_17017_4504_9_0 :cluster_17017_4504_10_0 :cluster_17017_4504_13_0" shape="4971.51,2061.29,54.30 4976.54,2057.32,54.30 4975.56,2055.38,54.30 4975.58,2054.53,54.30 4975.93,2053.75,54.30 4976.62,2053.04,54.30 4977.65,2052.41,54.30 4974.82,2046.67,54.30 4970.99,2045.87,54.30 4968.09,2043.94,54.30 4964.53,2040.99,54.30 4960.32,2037.02,54.30 4955.45,2032.02,54.30 4950.80,2036.42,54.30 4951.94,2038.26,54.30 4952.00,2039.11,54.30 4951.72,2039.92,54.30 4951.09,2040.68,54.30 4950.12,2041.39,54.30 4953.41,2046.87,54.30 4957.45,2047.25,54.30 4960.22,2049.10,54.30 4963.49,2052.06,54.30 4967.25,2056.12,54.30">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="cluster_23464_7796" type="priority" x="5139.82" y="2084.48" z="46.90" incLanes="1376#2_0 1609#0_0 425_0 -1609#2_0" intLanes=":cluster_23464_7796_0_0 :cluster_23464_7796_1_0 :cluster_23464_7796_2_0 :cluster_23464_7796_3_0 :cluster_23464_7796_4_0 :cluster_23464_7796_12_0 :cluster_23464_7796_6_0 :cluster_23464_7796_7_0 :cluster_23464_7796_8_0 :cluster_23464_7796_9_0 :cluster_23464_7796_10_0 :cluster_23464_7796_13_0" shape="5132.28,2099.04,46.90 5137.41,2095.22,46.90 5138.43,2091.66,46.90 5140.89,2088.82,46.90 5144.65,2085.28,46.90 5149.71,2081.02,46.90 5156.08,2076.06,46.90 5152.21,2070.96,46.90 5150.10,2072.02,46.90 5149.04,2072.14,46.90 5147.99,2071.99,46.90 5146.95,2071.57,46.90 5145.90,2070.87,46.90 5141.90,2075.87,46.90 5141.15,2079.73,46.90 5138.23,2082.42,46.90 5134.05,2085.47,46.90 5128.91,2088.77,46.90 5123.14,2092.21,46.90 5126.36,2097.74,46.90 5128.56,2096.99,46.90 5129.57,2097.06,46.90 5130.53,2097.42,46.90 5131.43,2098.08,46.90">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="cluster_5604_5747" type="traffic_light" x="5083.85" y="2288.61" z="55.15" incLanes="-1345#3_0 -1325#2_0 -1456#0_0 1458_0" intLanes=":cluster_5604_5747_0_0 :cluster_5604_5747_9_0 :cluster_5604_5747_2_0 :cluster_5604_5747_10_0 :cluster_5604_5747_4_0 :cluster_5604_5747_5_0 :cluster_5604_5747_6_0 :cluster_5604_5747_7_0 :cluster_5604_5747_11_0" shape="5087.62,2303.13,55.15 5093.34,2300.26,55.15 5092.75,2297.95,55.15 5092.93,2296.85,55.15 5093.41,2295.80,55.15 5094.19,2294.78,55.15 5095.29,2293.80,55.15 5091.39,2288.72,55.15 5088.82,2288.34,55.15 5087.20,2286.64,55.15 5085.35,2283.94,55.15 5083.28,2280.23,55.15 5080.98,2275.51,55.15 5075.17,2278.20,55.15 5075.70,2280.49,55.15 5075.52,2281.54,55.15 5075.05,2282.53,55.15 5074.29,2283.46,55.15 5073.22,2284.32,55.15 5075.03,2286.96,55.15 5078.38,2288.05,55.15 5080.44,2290.52,55.15 5082.69,2294.00,55.15 5085.10,2298.27,55.15">
        <request index="0" response="100001000" foes="111001000" cont="0"/>
        <request index="1" response="100111000" foes="110111000" cont="1"/>
        <request index="2" response="000100000" foes="100100000" cont="0"/>
        <request index="3" response="111100011" foes="111100011" cont="1"/>
        <request index="4" response="000000000" foes="010000010" cont="0"/>
        <request index="5" response="100001000" foes="110001110" cont="0"/>
        <request index="6" response="000000001" foes="000001001" cont="0"/>
        <request index="7" response="000110011" foes="000111011" cont="0"/>
        <request index="8" response="000100111" foes="000101111" cont="1"/>
    </junction>

    <junction id=":-107208_6_0" type="internal" x="4536.26" y="1713.27" z="8.66" incLanes=":-107208_1_0 -731#1_0" intLanes=":-107208_3_0 :-107208_4_0 :-107208_5_0"/>
    <junction id=":10806_6_0" type="internal" x="5279.49" y="2280.32" z="34.80" incLanes=":10806_1_0 -1392#4_0" intLanes=":10806_3_0 :10806_4_0 :10806_5_0"/>
    <junction id=":11071_12_0" type="internal" x="5221.29" y="2193.08" z="42.67" incLanes=":11071_5_0 1325#0_0" intLanes=":11071_1_0 :11071_2_0 :11071_7_0 :11071_8_0 :11071_9_0 :11071_10_0"/>
    <junction id=":11071_13_0" type="internal" x="5214.13" y="2195.68" z="42.77" incLanes=":11071_11_0 1313#2_0" intLanes=":11071_1_0 :11071_2_0 :11071_3_0 :11071_4_0 :11071_7_0 :11071_8_0"/>
    <junction id=":11226_12_0" type="internal" x="4591.78" y="1606.87" z="7.20" incLanes=":11226_2_0 -1778#2_0" intLanes=":11226_4_0 :11226_5_0 :11226_6_0 :11226_7_0 :11226_10_0 :11226_11_0"/>
    <junction id=":11226_13_0" type="internal" x="4585.62" y="1604.16" z="7.21" incLanes=":11226_8_0 1778#1_0" intLanes=":11226_0_0 :11226_1_0 :11226_4_0 :11226_5_0 :11226_10_0 :11226_11_0"/>
    <junction id=":11281_6_0" type="internal" x="5071.69" y="2265.20" z="54.00" incLanes=":11281_1_0 -1456#1_0" intLanes=":11281_3_0 :11281_4_0 :11281_5_0"/>
    <junction id=":11683_6_0" type="internal" x="4679.06" y="2450.67" z="133.00" incLanes=":11683_3_0 -3605#9_0" intLanes=":11683_0_0 :11683_1_0 :11683_5_0"/>
    <junction id=":11793_6_0" type="internal" x="5043.14" y="1900.73" z="1.70" incLanes=":11793_3_0 -4115#1_0" intLanes=":11793_0_0 :11793_1_0 :11793_5_0"/>
    <junction id=":11912_6_0" type="internal" x="4783.22" y="2527.31" z="122.73" incLanes=":11912_1_0 2968#4_0" intLanes=":11912_3_0 :11912_4_0 :11912_5_0"/>
    <junction id=":12943_2_0" type="internal" x="4469.13" y="1715.81" z="19.78" incLanes=":12943_1_0 1653_0" intLanes=":12943_0_0"/>
    <junction id=":12952_6_0" type="internal" x="5340.36" y="2352.44" z="28.10" incLanes=":12952_1_0 -1392#3_0" intLanes=":12952_3_0 :12952_4_0 :12952_5_0"/>
    <junction id=":13018_4_0" type="internal" x="4633.96" y="1425.16" z="16.90" incLanes=":13018_1_0 --427880#1_0" intLanes=":13018_2_0 :13018_3_0"/>
    <junction id=":13054_6_0" type="internal" x="4871.30" y="2067.55" z="62.10" incLanes=":13054_3_0 -1600#2_0" intLanes=":13054_0_0 :13054_1_0 :13054_5_0"/>
    <junction id=":13396_16_0" type="internal" x="5186.38" y="2409.27" z="54.68" incLanes=":13396_3_0 1345#1_0" intLanes=":13396_5_0 :13396_6_0 :13396_7_0 :13396_8_0 :13396_9_0 :13396_14_0 :13396_15_0"/>
    <junction id=":13396_17_0" type="internal" x="5181.17" y="2402.46" z="54.80" incLanes=":13396_10_0 -1345#8_0" intLanes=":13396_0_0 :13396_1_0 :13396_2_0 :13396_5_0 :13396_6_0 :13396_7_0 :13396_14_0 :13396_15_0"/>
    <junction id=":13396_18_0" type="internal" x="5180.58" y="2401.80" z="54.82" incLanes=":13396_11_0 -1345#8_0" intLanes=":13396_1_0 :13396_2_0 :13396_6_0 :13396_7_0 :13396_12_0 :13396_13_0"/>
    <junction id=":13499_6_0" type="internal" x="4533.55" y="2186.58" z="95.36" incLanes=":13499_5_0 1467#0_0" intLanes=":13499_1_0 :13499_2_0 :13499_3_0"/>
    <junction id=":13525_2_0" type="internal" x="4998.21" y="2494.36" z="78.65" incLanes=":13525_1_0 1307#3_0" intLanes=":13525_0_0"/>
    <junction id=":1353_6_0" type="internal" x="4803.02" y="1642.49" z="2.01" incLanes=":1353_5_0 1648#1_0" intLanes=":1353_1_0 :1353_2_0 :1353_3_0"/>
    <junction id=":14_2_0" type="internal" x="5420.19" y="2601.57" z="17.73" incLanes=":14_0_0 1321_0" intLanes=":14_1_0"/>
    <junction id=":14056_12_0" type="internal" x="4672.11" y="1616.92" z="4.85" incLanes=":14056_2_0 -1778#1_0" intLanes=":14056_4_0 :14056_5_0 :14056_6_0 :14056_7_0 :14056_10_0 :14056_11_0"/>
    <junction id=":14056_13_0" type="internal" x="4665.74" y="1614.25" z="4.78" incLanes=":14056_8_0 1778#0_0" intLanes=":14056_0_0 :14056_1_0 :14056_4_0 :14056_5_0 :14056_10_0 :14056_11_0"/>
    <junction id=":14222_6_0" type="internal" x="4727.48" y="2295.75" z="101.22" incLanes=":14222_3_0 3616#9_0" intLanes=":14222_0_0 :14222_1_0 :14222_5_0"/>
    <junction id=":14330_6_0" type="internal" x="4630.76" y="1543.72" z="6.31" incLanes=":14330_3_0 -1634#1_0" intLanes=":14330_0_0 :14330_1_0 :14330_5_0"/>
    <junction id=":14435_6_0" type="internal" x="4870.36" y="2503.83" z="100.23" incLanes=":14435_1_0 -3616#13_0" intLanes=":14435_3_0 :14435_4_0 :14435_5_0"/>
    <junction id=":15148_6_0" type="internal" x="4887.62" y="1421.98" z="2.35" incLanes=":15148_5_0 1648#0_0" intLanes=":15148_1_0 :15148_2_0 :15148_3_0"/>
    <junction id=":15257_6_0" type="internal" x="5313.82" y="2457.17" z="42.38" incLanes=":15257_3_0 1338#0_0" intLanes=":15257_0_0 :15257_1_0 :15257_5_0"/>
    <junction id=":15780_6_0" type="internal" x="4921.60" y="2381.98" z="82.60" incLanes=":15780_1_0 1424#2_0" intLanes=":15780_3_0 :15780_4_0 :15780_5_0"/>
    <junction id=":15875_6_0" type="internal" x="4899.09" y="2291.59" z="75.43" incLanes=":15875_5_0 785#1_0" intLanes=":15875_1_0 :15875_2_0 :15875_3_0"/>
    <junction id=":16117_6_0" type="internal" x="4669.20" y="2297.96" z="114.73" incLanes=":16117_3_0 3625#1_0" intLanes=":16117_0_0 :16117_1_0 :16117_5_0"/>
    <junction id=":16925_6_0" type="internal" x="4595.81" y="1543.57" z="8.50" incLanes=":16925_1_0 1687#2_0" intLanes=":16925_3_0 :16925_4_0 :16925_5_0"/>
    <junction id=":17615_6_0" type="internal" x="5187.16" y="2566.47" z="67.42" incLanes=":17615_3_0 -1305#5_0" intLanes=":17615_0_0 :17615_1_0 :17615_5_0"/>
    <junction id=":18516_6_0" type="internal" x="5228.71" y="2276.32" z="40.80" incLanes=":18516_5_0 1346#0_0" intLanes=":18516_1_0 :18516_2_0 :18516_3_0"/>
    <junction id=":18739_6_0" type="internal" x="4471.95" y="2275.45" z="130.47" incLanes=":18739_3_0 -3625#5_0" intLanes=":18739_0_0 :18739_1_0 :18739_5_0"/>
    <junction id=":1917_6_0" type="internal" x="4634.62" y="1578.25" z="6.39" incLanes=":1917_1_0 1632#0_0" intLanes=":1917_3_0 :1917_4_0 :1917_5_0"/>
    <junction id=":19265_9_0" type="internal" x="4779.39" y="2218.29" z="85.20" incLanes=":19265_2_0 1463#1_0" intLanes=":19265_4_0 :19265_5_0 :19265_6_0 :19265_7_0"/>
    <junction id=":19265_10_0" type="internal" x="4772.58" y="2222.23" z="85.20" incLanes=":19265_8_0 -1463#2_0" intLanes=":19265_0_0 :19265_1_0 :19265_4_0 :19265_5_0"/>
    <junction id=":19418_12_0" type="internal" x="4825.70" y="2173.85" z="77.30" incLanes=":19418_2_0 1453#1_0" intLanes=":19418_4_0 :19418_5_0 :19418_6_0 :19418_7_0 :19418_10_0 :19418_11_0"/>
    <junction id=":19418_13_0" type="internal" x="4825.41" y="2168.65" z="77.31" incLanes=":19418_5_0 1463#3_0" intLanes=":19418_1_0 :19418_2_0 :19418_7_0 :19418_8_0 :19418_9_0 :19418_10_0"/>
    <junction id=":19418_14_0" type="internal" x="4818.40" y="2168.94" z="77.32" incLanes=":19418_8_0 -1453#3_0" intLanes=":19418_0_0 :19418_1_0 :19418_4_0 :19418_5_0 :19418_10_0 :19418_11_0"/>
    <junction id=":19418_15_0" type="internal" x="4818.71" y="2173.54" z="77.30" incLanes=":19418_11_0 -1625_0" intLanes=":19418_1_0 :19418_2_0 :19418_3_0 :19418_4_0 :19418_7_0 :19418_8_0"/>
    <junction id=":20341_6_0" type="internal" x="4678.96" y="1553.37" z="5.20" incLanes=":20341_1_0 434#2_0" intLanes=":20341_3_0 :20341_4_0 :20341_5_0"/>
    <junction id=":20676_6_0" type="internal" x="5334.72" y="1557.06" z="0.90" incLanes=":20676_5_0 -429#1_0" intLanes=":20676_1_0 :20676_2_0 :20676_3_0"/>
    <junction id=":20959_6_0" type="internal" x="4883.69" y="1649.52" z="1.84" incLanes=":20959_1_0 1670#0_0" intLanes=":20959_3_0 :20959_4_0 :20959_5_0"/>
    <junction id=":21434_12_0" type="internal" x="4631.55" y="2364.92" z="139.40" incLanes=":21434_2_0 3605#5_0" intLanes=":21434_4_0 :21434_5_0 :21434_6_0 :21434_7_0 :21434_10_0 :21434_11_0"/>
    <junction id=":21434_13_0" type="internal" x="4626.16" y="2356.67" z="139.51" incLanes=":21434_8_0 -3605#8_0" intLanes=":21434_0_0 :21434_1_0 :21434_4_0 :21434_5_0 :21434_10_0 :21434_11_0"/>
    <junction id=":21586_6_0" type="internal" x="5435.31" y="2599.54" z="7.40" incLanes=":21586_1_0 -1326#1_0" intLanes=":21586_3_0 :21586_4_0 :21586_5_0"/>
    <junction id=":21592_6_0" type="internal" x="4918.33" y="2082.77" z="61.00" incLanes=":21592_1_0 1600#2_0" intLanes=":21592_3_0 :21592_4_0 :21592_5_0"/>
    <junction id=":21620_6_0" type="internal" x="5130.81" y="2218.04" z="48.00" incLanes=":21620_1_0 -1427#2_0" intLanes=":21620_3_0 :21620_4_0 :21620_5_0"/>
    <junction id=":2308_6_0" type="internal" x="4452.93" y="2343.03" z="153.08" incLanes=":2308_5_0 -3605#6_0" intLanes=":2308_1_0 :2308_2_0 :2308_3_0"/>
    <junction id=":23413_6_0" type="internal" x="5178.57" y="2152.27" z="43.90" incLanes=":23413_3_0 1376#1_0" intLanes=":23413_0_0 :23413_1_0 :23413_5_0"/>
    <junction id=":24012_6_0" type="internal" x="4870.78" y="1878.52" z="3.25" incLanes=":24012_3_0 -4115#0_0" intLanes=":24012_0_0 :24012_1_0 :24012_5_0"/>
    <junction id=":24569_6_0" type="internal" x="4701.46" y="2228.83" z="97.67" incLanes=":24569_1_0 2326_0" intLanes=":24569_3_0 :24569_4_0 :24569_5_0"/>
    <junction id=":24688_6_0" type="internal" x="5056.78" y="2615.21" z="88.40" incLanes=":24688_1_0 3621#0_0" intLanes=":24688_3_0 :24688_4_0 :24688_5_0"/>
    <junction id=":24760_6_0" type="internal" x="4547.86" y="2216.32" z="103.70" incLanes=":24760_1_0 -3598_0" intLanes=":24760_3_0 :24760_4_0 :24760_5_0"/>
    <junction id=":24825_6_0" type="internal" x="5108.07" y="2108.31" z="49.68" incLanes=":24825_1_0 -1609#5_0" intLanes=":24825_3_0 :24825_4_0 :24825_5_0"/>
    <junction id=":25062_6_0" type="internal" x="5046.56" y="1922.51" z="2.40" incLanes=":25062_1_0 1645#1_0" intLanes=":25062_3_0 :25062_4_0 :25062_5_0"/>
    <junction id=":25733_6_0" type="internal" x="4492.17" y="1872.99" z="80.42" incLanes=":25733_3_0 -2081#2_0" intLanes=":25733_0_0 :25733_1_0 :25733_5_0"/>
    <junction id=":26127_6_0" type="internal" x="5239.26" y="1513.84" z="0.62" incLanes=":26127_3_0 -429#0_0" intLanes=":26127_0_0 :26127_1_0 :26127_5_0"/>
    <junction id=":26241_6_0" type="internal" x="4938.05" y="2220.81" z="70.88" incLanes=":26241_3_0 -1453#5_0" intLanes=":26241_0_0 :26241_1_0 :26241_5_0"/>
    <junction id=":275_6_0" type="internal" x="4874.66" y="1901.22" z="2.77" incLanes=":275_1_0 1645#0_0" intLanes=":275_3_0 :275_4_0 :275_5_0"/>
    <junction id=":2934_6_0" type="internal" x="4590.56" y="1576.28" z="8.60" incLanes=":2934_5_0 -1687#2_0" intLanes=":2934_1_0 :2934_2_0 :2934_3_0"/>
    <junction id=":3197_6_0" type="internal" x="4951.03" y="1938.70" z="22.81" incLanes=":3197_3_0 1701#0_0" intLanes=":3197_0_0 :3197_1_0 :3197_5_0"/>
    <junction id=":3328_6_0" type="internal" x="4688.41" y="2239.89" z="98.15" incLanes=":3328_3_0 3616#14_0" intLanes=":3328_0_0 :3328_1_0 :3328_5_0"/>
    <junction id=":3487_6_0" type="internal" x="5197.17" y="2295.83" z="43.88" incLanes=":3487_5_0 1346#1_0" intLanes=":3487_1_0 :3487_2_0 :3487_3_0"/>
    <junction id=":4403_6_0" type="internal" x="4795.30" y="1871.28" z="2.79" incLanes=":4403_1_0 -732_0" intLanes=":4403_3_0 :4403_4_0 :4403_5_0"/>
    <junction id=":4484_6_0" type="internal" x="5380.42" y="2167.59" z="34.21" incLanes=":4484_3_0 1388#0_0" intLanes=":4484_0_0 :4484_1_0 :4484_5_0"/>
    <junction id=":4811_6_0" type="internal" x="5173.45" y="1920.21" z="1.90" incLanes=":4811_1_0 4115#2_0" intLanes=":4811_3_0 :4811_4_0 :4811_5_0"/>
    <junction id=":5074_6_0" type="internal" x="5248.04" y="2239.48" z="38.50" incLanes=":5074_3_0 1392#4_0" intLanes=":5074_0_0 :5074_1_0 :5074_5_0"/>
    <junction id=":5138_6_0" type="internal" x="5065.17" y="1903.59" z="1.85" incLanes=":5138_3_0 -4115#2_0" intLanes=":5138_0_0 :5138_1_0 :5138_5_0"/>
    <junction id=":5800_12_0" type="internal" x="5084.91" y="2075.63" z="50.51" incLanes=":5800_5_0 1484_0" intLanes=":5800_1_0 :5800_2_0 :5800_7_0 :5800_8_0 :5800_9_0 :5800_10_0"/>
    <junction id=":5800_13_0" type="internal" x="5077.73" y="2076.04" z="50.50" incLanes=":5800_11_0 -425_0" intLanes=":5800_1_0 :5800_2_0 :5800_3_0 :5800_4_0 :5800_7_0 :5800_8_0"/>
    <junction id=":5837_6_0" type="internal" x="4674.59" y="1577.79" z="5.63" incLanes=":5837_1_0 434#1_0" intLanes=":5837_3_0 :5837_4_0 :5837_5_0"/>
    <junction id=":5889_6_0" type="internal" x="4756.32" y="2371.39" z="108.15" incLanes=":5889_5_0 3625#0_0" intLanes=":5889_1_0 :5889_2_0 :5889_3_0"/>
    <junction id=":5963_6_0" type="internal" x="4923.00" y="2262.50" z="72.70" incLanes=":5963_3_0 -1451_0" intLanes=":5963_0_0 :5963_1_0 :5963_5_0"/>
    <junction id=":5975_6_0" type="internal" x="5069.13" y="1924.95" z="2.90" incLanes=":5975_1_0 1645#2_0" intLanes=":5975_3_0 :5975_4_0 :5975_5_0"/>
    <junction id=":6142_2_0" type="internal" x="4481.95" y="2134.67" z="76.10" incLanes=":6142_0_0 3720#0_0" intLanes=":6142_1_0"/>
    <junction id=":6359_6_0" type="internal" x="4795.55" y="1686.55" z="1.83" incLanes=":6359_1_0 -1648#3_0" intLanes=":6359_3_0 :6359_4_0 :6359_5_0"/>
    <junction id=":7138_6_0" type="internal" x="4650.93" y="2197.85" z="99.80" incLanes=":7138_3_0 -4131#3_0" intLanes=":7138_0_0 :7138_1_0 :7138_5_0"/>
    <junction id=":7562_6_0" type="internal" x="4630.53" y="2102.27" z="75.30" incLanes=":7562_1_0 1453#0_0" intLanes=":7562_3_0 :7562_4_0 :7562_5_0"/>
    <junction id=":8342_4_0" type="internal" x="5150.98" y="1997.16" z="39.10" incLanes=":8342_1_0 -1701#0_0" intLanes=":8342_2_0 :8342_3_0"/>
    <junction id=":8382_6_0" type="internal" x="5317.68" y="2610.17" z="52.30" incLanes=":8382_3_0 -1345#10_0" intLanes=":8382_0_0 :8382_1_0 :8382_5_0"/>
    <junction id=":9257_2_0" type="internal" x="5050.66" y="2395.42" z="62.72" incLanes=":9257_1_0 -427920_0" intLanes=":9257_0_0"/>
    <junction id=":932_12_0" type="internal" x="4998.79" y="2108.73" z="55.29" incLanes=":932_2_0 2070#4_0" intLanes=":932_4_0 :932_5_0 :932_6_0 :932_7_0 :932_10_0 :932_11_0"/>
    <junction id=":932_13_0" type="internal" x="4997.76" y="2101.29" z="55.20" incLanes=":932_8_0 -2070#5_0" intLanes=":932_0_0 :932_1_0 :932_4_0 :932_5_0 :932_10_0 :932_11_0"/>
    <junction id=":9337_6_0" type="internal" x="4842.50" y="2340.33" z="87.10" incLanes=":9337_1_0 1443#0_0" intLanes=":9337_3_0 :9337_4_0 :9337_5_0"/>
    <junction id=":9424_7_0" type="internal" x="4757.92" y="1903.21" z="6.77" incLanes=":9424_1_0 1727#5_0" intLanes=":9424_3_0 :9424_4_0 :9424_5_0"/>
    <junction id=":9424_8_0" type="internal" x="4746.00" y="1898.55" z="6.85" incLanes=":9424_6_0 1701#1_0" intLanes=":9424_0_0 :9424_3_0"/>
    <junction id=":9441_6_0" type="internal" x="4801.41" y="2193.70" z="81.83" incLanes=":9441_1_0 1463#2_0" intLanes=":9441_3_0 :9441_4_0 :9441_5_0"/>
    <junction id=":9592_6_0" type="internal" x="4622.63" y="1471.01" z="12.70" incLanes=":9592_1_0 -2816#2_0" intLanes=":9592_3_0 :9592_4_0 :9592_5_0"/>
    <junction id=":9694_6_0" type="internal" x="4548.55" y="1928.90" z="80.19" incLanes=":9694_1_0 1718#10_0" intLanes=":9694_3_0 :9694_4_0 :9694_5_0"/>
    <junction id=":cluster_10266_13918_12_0" type="internal" x="5205.25" y="2177.85" z="42.58" incLanes=":cluster_10266_13918_2_0 -1376#1_0" intLanes=":cluster_10266_13918_4_0 :cluster_10266_13918_5_0 :cluster_10266_13918_6_0 :cluster_10266_13918_7_0 :cluster_10266_13918_10_0 :cluster_10266_13918_11_0"/>
    <junction id=":cluster_10266_13918_13_0" type="internal" x="5190.89" y="2164.57" z="42.58" incLanes=":cluster_10266_13918_8_0 1313#0_0" intLanes=":cluster_10266_13918_0_0 :cluster_10266_13918_1_0 :cluster_10266_13918_4_0 :cluster_10266_13918_5_0 :cluster_10266_13918_10_0 :cluster_10266_13918_11_0"/>
    <junction id=":cluster_12458_18735_12_0" type="internal" x="4863.66" y="2321.10" z="82.90" incLanes=":cluster_12458_18735_5_0 -785#5_0" intLanes=":cluster_12458_18735_1_0 :cluster_12458_18735_2_0 :cluster_12458_18735_7_0 :cluster_12458_18735_8_0 :cluster_12458_18735_9_0 :cluster_12458_18735_10_0"/>
    <junction id=":cluster_12458_18735_13_0" type="internal" x="4850.18" y="2328.89" z="83.30" incLanes=":cluster_12458_18735_11_0 785#2_0" intLanes=":cluster_12458_18735_1_0 :cluster_12458_18735_2_0 :cluster_12458_18735_3_0 :cluster_12458_18735_4_0 :cluster_12458_18735_7_0 :cluster_12458_18735_8_0"/>
    <junction id=":cluster_1364_5551_12_0" type="internal" x="4767.85" y="2507.63" z="123.70" incLanes=":cluster_1364_5551_2_0 2968#0_0" intLanes=":cluster_1364_5551_4_0 :cluster_1364_5551_5_0 :cluster_1364_5551_6_0 :cluster_1364_5551_7_0 :cluster_1364_5551_10_0 :cluster_1364_5551_11_0"/>
    <junction id=":cluster_1364_5551_13_0" type="internal" x="4757.70" y="2490.03" z="123.84" incLanes=":cluster_1364_5551_8_0 -2968#4_0" intLanes=":cluster_1364_5551_0_0 :cluster_1364_5551_1_0 :cluster_1364_5551_4_0 :cluster_1364_5551_5_0 :cluster_1364_5551_10_0 :cluster_1364_5551_11_0"/>
    <junction id=":cluster_136_17440_12_0" type="internal" x="4912.48" y="2389.18" z="83.93" incLanes=":cluster_136_17440_5_0 -1446#1_0" intLanes=":cluster_136_17440_1_0 :cluster_136_17440_2_0 :cluster_136_17440_7_0 :cluster_136_17440_8_0 :cluster_136_17440_9_0 :cluster_136_17440_10_0"/>
    <junction id=":cluster_136_17440_13_0" type="internal" x="4904.14" y="2390.57" z="84.94" incLanes=":cluster_136_17440_11_0 -1424#2_0" intLanes=":cluster_136_17440_1_0 :cluster_136_17440_2_0 :cluster_136_17440_3_0 :cluster_136_17440_4_0 :cluster_136_17440_7_0 :cluster_136_17440_8_0"/>
    <junction id=":cluster_15970_16747_12_0" type="internal" x="5049.49" y="2200.15" z="54.72" incLanes=":cluster_15970_16747_5_0 1456#1_0" intLanes=":cluster_15970_16747_1_0 :cluster_15970_16747_2_0 :cluster_15970_16747_7_0 :cluster_15970_16747_8_0 :cluster_15970_16747_9_0 :cluster_15970_16747_10_0"/>
    <junction id=":cluster_17017_4504_12_0" type="internal" x="4971.51" y="2049.50" z="54.30" incLanes=":cluster_17017_4504_5_0 -995_0" intLanes=":cluster_17017_4504_1_0 :cluster_17017_4504_2_0 :cluster_17017_4504_7_0 :cluster_17017_4504_8_0 :cluster_17017_4504_9_0 :cluster_17017_4504_10_0"/>
    <junction id=":cluster_17017_4504_13_0" type="internal" x="4956.87" y="2043.97" z="54.30" incLanes=":cluster_17017_4504_11_0 1626_0" intLanes=":cluster_17017_4504_1_0 :cluster_17017_4504_2_0 :cluster_17017_4504_3_0 :cluster_17017_4504_4_0 :cluster_17017_4504_7_0 :cluster_17017_4504_8_0"/>
    <junction id=":cluster_23464_7796_12_0" type="internal" x="5151.61" y="2076.60" z="46.90" incLanes=":cluster_23464_7796_5_0 -1609#2_0" intLanes=":cluster_23464_7796_1_0 :cluster_23464_7796_2_0 :cluster_23464_7796_7_0 :cluster_23464_7796_8_0 :cluster_23464_7796_9_0 :cluster_23464_7796_10_0"/>
    <junction id=":cluster_23464_7796_13_0" type="internal" x="5127.08" y="2092.32" z="47.28" incLanes=":cluster_23464_7796_11_0 1609#0_0" intLanes=":cluster_23464_7796_1_0 :cluster_23464_7796_2_0 :cluster_23464_7796_3_0 :cluster_23464_7796_4_0 :cluster_23464_7796_7_0 :cluster_23464_7796_8_0"/>
    <junction id=":cluster_5604_5747_9_0" type="internal" x="5087.93" y="2298.71" z="54.36" incLanes=":cluster_5604_5747_1_0 -1456#0_0" intLanes=":cluster_5604_5747_3_0 :cluster_5604_5747_4_0 :cluster_5604_5747_5_0 :cluster_5604_5747_7_0 :cluster_5604_5747_8_0"/>
    <junction id=":cluster_5604_5747_10_0" type="internal" x="5089.35" y="2291.76" z="54.49" incLanes=":cluster_5604_5747_3_0 1458_0" intLanes=":cluster_5604_5747_0_0 :cluster_5604_5747_1_0 :cluster_5604_5747_5_0 :cluster_5604_5747_6_0 :cluster_5604_5747_7_0"/>
    <junction id=":cluster_5604_5747_11_0" type="internal" x="5089.63" y="2297.50" z="54.51" incLanes=":cluster_5604_5747_8_0 -1325#2_0" intLanes=":cluster_5604_5747_0_0 :cluster_5604_5747_1_0 :cluster_5604_5747_2_0 :cluster_5604_5747_5_0"/>

    <connection from="--427879" to="2816#1" fromLane="0" toLane="0" via=":9592_0_0" dir="s" state="M"/>
    <connection from="--427879" to="--427880#1" fromLane="0" toLane="0" via=":9592_1_0" dir="l" state="m"/>
    <connection from="--427880#1" to="1682" fromLane="0" toLane="0" via=":13018_2_0" dir="s" state="M"/>
    <connection from="--427880#1" to="-1601" fromLane="0" toLane="0" via=":13018_3_0" dir="l" state="M"/>
    <connection from="--427912" to="2079#0" fromLane="0" toLane="0" via=":6224_0_0" dir="s" state="M"/>
    <connection from="-1305#0" to="1303#1" fromLane="0" toLane="0" via=":7791_0_0" dir="r" state="m"/>
    <connection from="-1305#5" to="3535" fromLane="0" toLane="0" via=":17615_0_0" dir="r" state="M"/>
    <connection from="-1305#5" to="-1305#0" fromLane="0" toLane="0" via=":17615_1_0" dir="s" state="M"/>
    <connection from="-1313#0" to="-1313#2" fromLane="0" toLane="0" via=":11071_6_0" dir="r" state="m"/>
    <connection from="-1313#0" to="-1392#5" fromLane="0" toLane="0" via=":11071_7_0" dir="s" state="m"/>
    <connection from="-1313#0" to="-1325#2" fromLane="0" toLane="0" via=":11071_8_0" dir="l" state="m"/>
    <connection from="-1313#1" to="-1313#0" fromLane="0" toLane="0" via=":cluster_10266_13918_3_0" dir="r" state="m"/>
    <connection from="-1313#1" to="1427#0" fromLane="0" toLane="0" via=":cluster_10266_13918_4_0" dir="s" state="m"/>
    <connection from="-1313#1" to="1376#1" fromLane="0" toLane="0" via=":cluster_10266_13918_5_0" dir="l" state="m"/>
    <connection from="-1313#2" to="-1313#1" fromLane="0" toLane="0" via=":3391_0_0" dir="s" state="M"/>
    <connection from="-1318" to="1481" fromLane="0" toLane="0" via=":13396_12_0" dir="r" state="m"/>
    <connection from="-1318" to="-1345#3" fromLane="0" toLane="0" via=":13396_13_0" dir="R" state="m"/>
    <connection from="-1318" to="-1346#2" fromLane="0" toLane="0" via=":13396_14_0" dir="s" state="m"/>
    <connection from="-1318" to="1345#4" fromLane="0" toLane="0" via=":13396_15_0" dir="l" state="m"/>
    <connection from="-1325#2" to="1345#1" fromLane="0" toLane="0" via=":cluster_5604_5747_2_0" tl="cluster_5604_5747" linkIndex="2" dir="r" state="o"/>
    <connection from="-1325#2" to="1456#0" fromLane="0" toLane="0" via=":cluster_5604_5747_3_0" tl="cluster_5604_5747" linkIndex="3" dir="l" state="o"/>
    <connection from="-1326#0" to="1326#0" fromLane="0" toLane="0" via=":3088_0_0" dir="t" state="M"/>
    <connection from="-1326#1" to="1373" fromLane="0" toLane="0" via=":21586_4_0" dir="R" state="M"/>
    <connection from="-1326#1" to="-1326#0" fromLane="0" toLane="0" via=":21586_5_0" dir="s" state="M"/>
    <connection from="-1338#6" to="-1338#4" fromLane="0" toLane="0" via=":15257_2_0" dir="s" state="M"/>
    <connection from="-1338#6" to="-1382#1" fromLane="0" toLane="0" via=":15257_3_0" dir="l" state="m"/>
    <connection from="-1341" to="-1484" fromLane="0" toLane="0" via=":5800_0_0" dir="r" state="m"/>
    <connection from="-1341" to="1626" fromLane="0" toLane="0" via=":5800_1_0" dir="s" state="m"/>
    <connection from="-1341" to="425" fromLane="0" toLane="0" via=":5800_2_0" dir="l" state="m"/>
    <connection from="-1342" to="1346#1" fromLane="0" toLane="0" via=":18516_0_0" dir="r" state="m"/>
    <connection from="-1342" to="-1346#0" fromLane="0" toLane="0" via=":18516_1_0" dir="l" state="m"/>
    <connection from="-1345#10" to="-1318" fromLane="0" toLane="0" via=":8382_0_0" dir="r" state="M"/>
    <connection from="-1345#10" to="-1345#8" fromLane="0" toLane="0" via=":8382_1_0" dir="s" state="M"/>
    <connection from="-1345#3" to="1456#0" fromLane="0" toLane="0" via=":cluster_5604_5747_0_0" tl="cluster_5604_5747" linkIndex="0" dir="s" state="O"/>
    <connection from="-1345#3" to="1325#0" fromLane="0" toLane="0" via=":cluster_5604_5747_1_0" tl="cluster_5604_5747" linkIndex="1" dir="l" state="o"/>
    <connection from="-1345#8" to="1329" fromLane="0" toLane="0" via=":13396_0_0" dir="r" state="M"/>
    <connection from="-1345#8" to="1481" fromLane="0" toLane="0" via=":13396_1_0" dir="R" state="M"/>
    <connection from="-1345#8" to="-1345#3" fromLane="0" toLane="0" via=":13396_2_0" dir="s" state="M"/>
    <connection from="-1345#8" to="-1346#2" fromLane="0" toLane="0" via=":13396_3_0" dir="l" state="m"/>
    <connection from="-1346#0" to="1392#5" fromLane="0" toLane="0" via=":5074_4_0" dir="s" state="m"/>
    <connection from="-1346#0" to="-1392#4" fromLane="0" toLane="0" via=":5074_5_0" dir="l" state="m"/>
    <connection from="-1346#1" to="-1346#0" fromLane="0" toLane="0" via=":18516_4_0" dir="s" state="M"/>
    <connection from="-1346#1" to="1342" fromLane="0" toLane="0" via=":18516_5_0" dir="l" state="m"/>
    <connection from="-1346#2" to="-1346#1" fromLane="0" toLane="0" via=":3487_4_0" dir="s" state="M"/>
    <connection from="-1346#2" to="-1338#6" fromLane="0" toLane="0" via=":3487_5_0" dir="l" state="m"/>
    <connection from="-1362#0" to="1362#0" fromLane="0" toLane="0" via=":14_0_0" dir="t" state="m"/>
    <connection from="-1373" to="-1326#0" fromLane="0" toLane="0" via=":21586_2_0" dir="r" state="m"/>
    <connection from="-1373" to="1326#1" fromLane="0" toLane="0" via=":21586_3_0" dir="s" state="m"/>
    <connection from="-1376#1" to="1313#1" fromLane="0" toLane="0" via=":cluster_10266_13918_6_0" dir="r" state="M"/>
    <connection from="-1376#1" to="-1313#0" fromLane="0" toLane="0" via=":cluster_10266_13918_7_0" dir="s" state="M"/>
    <connection from="-1376#1" to="1427#0" fromLane="0" toLane="0" via=":cluster_10266_13918_8_0" dir="l" state="m"/>
    <connection from="-1376#2" to="-1376#1" fromLane="0" toLane="0" via=":23413_2_0" dir="s" state="M"/>
    <connection from="-1376#2" to="2087#0" fromLane="0" toLane="0" via=":23413_3_0" dir="l" state="m"/>
    <connection from="-1382#1" to="1382#0" fromLane="0" toLane="0" via=":21293_0_0" dir="t" state="M"/>
    <connection from="-1388#2" to="-1392#3" fromLane="0" toLane="0" via=":10806_2_0" dir="r" state="m"/>
    <connection from="-1388#2" to="1392#4" fromLane="0" toLane="0" via=":10806_3_0" dir="l" state="m"/>
    <connection from="-1388#4" to="-1388#2" fromLane="0" toLane="0" via=":4484_2_0" dir="s" state="M"/>
    <connection from="-1388#4" to="756#0" fromLane="0" toLane="0" via=":4484_3_0" dir="l" state="m"/>
    <connection from="-1392#2" to="1363#4" fromLane="0" toLane="0" via=":19837_0_0" dir="r" state="m"/>
    <connection from="-1392#2" to="1319#0" fromLane="0" toLane="0" via=":19837_1_0" dir="R" state="m" visibility="9.00"/>
    <connection from="-1392#3" to="-1392#2" fromLane="0" toLane="0" via=":12952_4_0" dir="r" state="M"/>
    <connection from="-1392#3" to="1328#0" fromLane="0" toLane="0" via=":12952_5_0" dir="l" state="M"/>
    <connection from="-1392#4" to="1388#0" fromLane="0" toLane="0" via=":10806_4_0" dir="r" state="M"/>
    <connection from="-1392#4" to="-1392#3" fromLane="0" toLane="0" via=":10806_5_0" dir="s" state="M"/>
    <connection from="-1392#5" to="-1392#4" fromLane="0" toLane="0" via=":5074_2_0" dir="s" state="M"/>
    <connection from="-1392#5" to="1346#0" fromLane="0" toLane="0" via=":5074_3_0" dir="L" state="m"/>
    <connection from="-1414" to="1450" fromLane="0" toLane="0" via=":24688_2_0" dir="r" state="m"/>
    <connection from="-1414" to="-3621#2" fromLane="0" toLane="0" via=":24688_3_0" dir="l" state="m"/>
    <connection from="-1416#2" to="3625#1" fromLane="0" toLane="0" via=":5889_0_0" dir="r" state="m"/>
    <connection from="-1416#2" to="-3625#0" fromLane="0" toLane="0" via=":5889_1_0" dir="l" state="m"/>
    <connection from="-1419" to="1303#0" fromLane="0" toLane="0" via=":7021_2_0" dir="l" state="m"/>
    <connection from="-1420" to="1402" fromLane="0" toLane="0" via=":14365_0_0" dir="r" state="m"/>
    <connection from="-1424#0" to="-1446#1" fromLane="0" toLane="0" via=":23587_0_0" dir="t" state="M"/>
    <connection from="-1424#2" to="3635" fromLane="0" toLane="0" via=":cluster_136_17440_3_0" dir="r" state="M"/>
    <connection from="-1424#2" to="-1424#0" fromLane="0" toLane="0" via=":cluster_136_17440_4_0" dir="s" state="M"/>
    <connection from="-1424#2" to="-1443#2" fromLane="0" toLane="0" via=":cluster_136_17440_5_0" dir="l" state="m"/>
    <connection from="-1425" to="1425" fromLane="0" toLane="0" via=":11399_0_0" dir="t" state="M"/>
    <connection from="-1427#0" to="1376#1" fromLane="0" toLane="0" via=":cluster_10266_13918_9_0" dir="r" state="m"/>
    <connection from="-1427#0" to="1313#1" fromLane="0" toLane="0" via=":cluster_10266_13918_10_0" dir="s" state="m"/>
    <connection from="-1427#0" to="-1313#0" fromLane="0" toLane="0" via=":cluster_10266_13918_11_0" dir="l" state="m"/>
    <connection from="-1427#2" to="-2087#2" fromLane="0" toLane="0" via=":21620_4_0" dir="r" state="M"/>
    <connection from="-1427#2" to="-1427#0" fromLane="0" toLane="0" via=":21620_5_0" dir="s" state="M"/>
    <connection from="-1436" to="2968#4" fromLane="0" toLane="0" via=":cluster_1364_5551_3_0" dir="r" state="m"/>
    <connection from="-1436" to="-3605#9" fromLane="0" toLane="0" via=":cluster_1364_5551_4_0" dir="s" state="m"/>
    <connection from="-1436" to="-2968#2" fromLane="0" toLane="0" via=":cluster_1364_5551_5_0" dir="l" state="m"/>
    <connection from="-1438" to="3605#3" fromLane="0" toLane="0" via=":18700_0_0" dir="l" state="M"/>
    <connection from="-1439" to="-3625#3" fromLane="0" toLane="0" via=":18739_4_0" dir="r" state="m"/>
    <connection from="-1439" to="3625#4" fromLane="0" toLane="0" via=":18739_5_0" dir="s" state="m"/>
    <connection from="-1441" to="-3605#8" fromLane="0" toLane="0" via=":11683_4_0" dir="r" state="m"/>
    <connection from="-1441" to="3605#9" fromLane="0" toLane="0" via=":11683_5_0" dir="l" state="m"/>
    <connection from="-1443#1" to="1470#2" fromLane="0" toLane="0" via=":4731_0_0" dir="l" state="m"/>
    <connection from="-1443#2" to="-1443#1" fromLane="0" toLane="0" via=":9337_0_0" dir="s" state="M"/>
    <connection from="-1443#2" to="-785#5" fromLane="0" toLane="0" via=":9337_1_0" dir="l" state="m"/>
    <connection from="-1446#1" to="-1443#2" fromLane="0" toLane="0" via=":cluster_136_17440_9_0" dir="r" state="M"/>
    <connection from="-1446#1" to="1424#2" fromLane="0" toLane="0" via=":cluster_136_17440_10_0" dir="s" state="M"/>
    <connection from="-1446#1" to="3635" fromLane="0" toLane="0" via=":cluster_136_17440_11_0" dir="l" state="m"/>
    <connection from="-1448" to="785#5" fromLane="0" toLane="0" via=":cluster_12458_18735_0_0" dir="r" state="m"/>
    <connection from="-1448" to="-1476" fromLane="0" toLane="0" via=":cluster_12458_18735_1_0" dir="s" state="m"/>
    <connection from="-1448" to="-785#3" fromLane="0" toLane="0" via=":cluster_12458_18735_2_0" dir="l" state="m"/>
    <connection from="-1449" to="-1424#2" fromLane="0" toLane="0" via=":15780_0_0" dir="s" state="M"/>
    <connection from="-1449" to="-1448" fromLane="0" toLane="0" via=":15780_1_0" dir="l" state="m"/>
    <connection from="-1450" to="-3621#2" fromLane="0" toLane="0" via=":24688_0_0" dir="s" state="M"/>
    <connection from="-1450" to="1414" fromLane="0" toLane="0" via=":24688_1_0" dir="l" state="m"/>
    <connection from="-1451" to="785#1" fromLane="0" toLane="0" via=":5963_0_0" dir="r" state="M"/>
    <connection from="-1451" to="-785#0" fromLane="0" toLane="0" via=":5963_1_0" dir="s" state="M"/>
    <connection from="-1453#0" to="735#0" fromLane="0" toLane="0" via=":17518_0_0" dir="r" state="M"/>
    <connection from="-1453#2" to="-1453#0" fromLane="0" toLane="0" via=":7562_0_0" dir="s" state="M"/>
    <connection from="-1453#2" to="1600#0" fromLane="0" toLane="0" via=":7562_1_0" dir="l" state="m"/>
    <connection from="-1453#3" to="-1463#3" fromLane="0" toLane="0" via=":19418_0_0" tl="19418" linkIndex="0" dir="r" state="O"/>
    <connection from="-1453#3" to="-1453#2" fromLane="0" toLane="0" via=":19418_1_0" tl="19418" linkIndex="1" dir="s" state="O"/>
    <connection from="-1453#3" to="1625" fromLane="0" toLane="0" via=":19418_2_0" tl="19418" linkIndex="2" dir="l" state="o"/>
    <connection from="-1453#4" to="-1453#3" fromLane="0" toLane="0" via=":13441_0_0" dir="s" state="M"/>
    <connection from="-1453#5" to="785#0" fromLane="0" toLane="0" via=":26241_0_0" dir="r" state="M"/>
    <connection from="-1453#5" to="-1453#4" fromLane="0" toLane="0" via=":26241_1_0" dir="s" state="M"/>
    <connection from="-1456#0" to="1325#0" fromLane="0" toLane="0" via=":cluster_5604_5747_4_0" tl="cluster_5604_5747" linkIndex="4" dir="r" state="O"/>
    <connection from="-1456#0" to="1345#1" fromLane="0" toLane="0" via=":cluster_5604_5747_5_0" tl="cluster_5604_5747" linkIndex="5" dir="s" state="O"/>
    <connection from="-1456#1" to="-1427#2" fromLane="0" toLane="0" via=":11281_4_0" dir="r" state="M"/>
    <connection from="-1456#1" to="-1456#0" fromLane="0" toLane="0" via=":11281_5_0" dir="s" state="M"/>
    <connection from="-1463#0" to="2327" fromLane="0" toLane="0" via=":23923_0_0" dir="r" state="M"/>
    <connection from="-1463#0" to="-2329" fromLane="0" toLane="0" via=":23923_1_0" dir="l" state="M"/>
    <connection from="-1463#1" to="-1463#0" fromLane="0" toLane="0" via=":11178_2_0" dir="s" state="M"/>
    <connection from="-1463#2" to="1482" fromLane="0" toLane="0" via=":19265_0_0" dir="r" state="M"/>
    <connection from="-1463#2" to="-1463#1" fromLane="0" toLane="0" via=":19265_1_0" dir="s" state="M"/>
    <connection from="-1463#2" to="1467#0" fromLane="0" toLane="0" via=":19265_2_0" dir="l" state="m"/>
    <connection from="-1463#3" to="-1463#2" fromLane="0" toLane="0" via=":9441_0_0" dir="s" state="M"/>
    <connection from="-1463#3" to="-1468#1" fromLane="0" toLane="0" via=":9441_1_0" dir="l" state="m"/>
    <connection from="-1468#1" to="3720#0" fromLane="0" toLane="0" via=":22601_0_0" dir="l" state="M"/>
    <connection from="-1473" to="1473" fromLane="0" toLane="0" via=":20957_0_0" dir="t" state="M"/>
    <connection from="-1476" to="1474#1" fromLane="0" toLane="0" via=":22734_2_0" dir="s" state="m"/>
    <connection from="-1478" to="-2070#5" fromLane="0" toLane="0" via=":cluster_15970_16747_9_0" dir="r" state="m"/>
    <connection from="-1478" to="-1609#5" fromLane="0" toLane="0" via=":cluster_15970_16747_10_0" dir="s" state="m"/>
    <connection from="-1478" to="-1456#1" fromLane="0" toLane="0" via=":cluster_15970_16747_11_0" dir="l" state="m"/>
    <connection from="-1484" to="2070#5" fromLane="0" toLane="0" via=":932_3_0" dir="r" state="m"/>
    <connection from="-1484" to="-1600#3" fromLane="0" toLane="0" via=":932_4_0" dir="s" state="m"/>
    <connection from="-1484" to="-2070#4" fromLane="0" toLane="0" via=":932_5_0" dir="l" state="m"/>
    <connection from="-1593" to="-1645#2" fromLane="0" toLane="0" via=":5975_0_0" dir="s" state="M"/>
    <connection from="-1593" to="-284" fromLane="0" toLane="0" via=":5975_1_0" dir="l" state="m"/>
    <connection from="-1599#1" to="2131#7" fromLane="0" toLane="0" via=":23636_0_0" dir="l" state="m"/>
    <connection from="-1600#1" to="1453#1" fromLane="0" toLane="0" via=":7562_2_0" dir="r" state="m"/>
    <connection from="-1600#1" to="-1453#0" fromLane="0" toLane="0" via=":7562_3_0" dir="l" state="m"/>
    <connection from="-1600#2" to="-1625" fromLane="0" toLane="0" via=":13054_0_0" dir="r" state="M"/>
    <connection from="-1600#2" to="-1600#1" fromLane="0" toLane="0" via=":13054_1_0" dir="s" state="M"/>
    <connection from="-1600#3" to="-1600#2" fromLane="0" toLane="0" via=":21592_0_0" dir="s" state="M"/>
    <connection from="-1600#3" to="-995" fromLane="0" toLane="0" via=":21592_1_0" dir="l" state="m"/>
    <connection from="-1601" to="1588" fromLane="0" toLane="0" via=":11131_0_0" dir="r" state="M"/>
    <connection from="-1601" to="--427879" fromLane="0" toLane="0" via=":11131_1_0" dir="l" state="M"/>
    <connection from="-1609#0" to="1701#0" fromLane="0" toLane="0" via=":8342_0_0" dir="s" state="M"/>
    <connection from="-1609#0" to="1604" fromLane="0" toLane="0" via=":8342_1_0" dir="l" state="m"/>
    <connection from="-1609#2" to="-425" fromLane="0" toLane="0" via=":cluster_23464_7796_9_0" dir="r" state="M"/>
    <connection from="-1609#2" to="-1609#0" fromLane="0" toLane="0" via=":cluster_23464_7796_10_0" dir="s" state="M"/>
    <connection from="-1609#2" to="-1376#2" fromLane="0" toLane="0" via=":cluster_23464_7796_11_0" dir="l" state="m"/>
    <connection from="-1609#5" to="-1341" fromLane="0" toLane="0" via=":24825_4_0" dir="r" state="M"/>
    <connection from="-1609#5" to="-1609#2" fromLane="0" toLane="0" via=":24825_5_0" dir="s" state="M"/>
    <connection from="-1625" to="1453#3" fromLane="0" toLane="0" via=":19418_3_0" tl="19418" linkIndex="3" dir="r" state="o"/>
    <connection from="-1625" to="-1463#3" fromLane="0" toLane="0" via=":19418_4_0" tl="19418" linkIndex="4" dir="s" state="o"/>
    <connection from="-1625" to="-1453#2" fromLane="0" toLane="0" via=":19418_5_0" tl="19418" linkIndex="5" dir="l" state="o"/>
    <connection from="-1626" to="425" fromLane="0" toLane="0" via=":5800_6_0" dir="r" state="m"/>
    <connection from="-1626" to="1341" fromLane="0" toLane="0" via=":5800_7_0" dir="s" state="m"/>
    <connection from="-1626" to="-1484" fromLane="0" toLane="0" via=":5800_8_0" dir="l" state="m"/>
    <connection from="-1632#0" to="-1687#1" fromLane="0" toLane="0" via=":2934_0_0" dir="r" state="m"/>
    <connection from="-1632#0" to="1687#2" fromLane="0" toLane="0" via=":2934_1_0" dir="l" state="m"/>
    <connection from="-1632#1" to="-1632#0" fromLane="0" toLane="0" via=":1917_0_0" dir="s" state="M"/>
    <connection from="-1632#1" to="1671" fromLane="0" toLane="0" via=":1917_1_0" dir="l" state="m"/>
    <connection from="-1634#0" to="-1687#2" fromLane="0" toLane="0" via=":16925_0_0" dir="s" state="M"/>
    <connection from="-1634#0" to="-1599#1" fromLane="0" toLane="0" via=":16925_1_0" dir="l" state="m"/>
    <connection from="-1634#1" to="-1671" fromLane="0" toLane="0" via=":14330_0_0" dir="r" state="M"/>
    <connection from="-1634#1" to="-1634#0" fromLane="0" toLane="0" via=":14330_1_0" dir="s" state="M"/>
    <connection from="-1643" to="-1663#0" fromLane="0" toLane="0" via=":6746_0_0" dir="l" state="M"/>
    <connection from="-1645#0" to="-1701#2" fromLane="0" toLane="0" via=":9424_2_0" tl="9424" linkIndex="2" dir="r" state="o"/>
    <connection from="-1645#0" to="1745" fromLane="0" toLane="0" via=":9424_3_0" tl="9424" linkIndex="3" dir="l" state="o"/>
    <connection from="-1645#1" to="-1645#0" fromLane="0" toLane="0" via=":275_0_0" dir="s" state="M"/>
    <connection from="-1645#1" to="2063" fromLane="0" toLane="0" via=":275_1_0" dir="l" state="m"/>
    <connection from="-1645#2" to="-1645#1" fromLane="0" toLane="0" via=":25062_0_0" dir="s" state="M"/>
    <connection from="-1645#2" to="545" fromLane="0" toLane="0" via=":25062_1_0" dir="l" state="m"/>
    <connection from="-1648#0" to="438" fromLane="0" toLane="0" via=":9401_0_0" dir="s" state="M"/>
    <connection from="-1648#1" to="-1648#0" fromLane="0" toLane="0" via=":15148_4_0" dir="s" state="M"/>
    <connection from="-1648#1" to="547#0" fromLane="0" toLane="0" via=":15148_5_0" dir="l" state="m"/>
    <connection from="-1648#2" to="-1648#1" fromLane="0" toLane="0" via=":1353_4_0" dir="s" state="M"/>
    <connection from="-1648#2" to="1770" fromLane="0" toLane="0" via=":1353_5_0" dir="l" state="m"/>
    <connection from="-1648#3" to="-732" fromLane="0" toLane="0" via=":6359_4_0" dir="r" state="M"/>
    <connection from="-1648#3" to="-1648#2" fromLane="0" toLane="0" via=":6359_5_0" dir="s" state="M"/>
    <connection from="-1648#4" to="732" fromLane="0" toLane="0" via=":4403_0_0" dir="s" state="M"/>
    <connection from="-1648#4" to="-1648#3" fromLane="0" toLane="0" via=":4403_1_0" dir="l" state="m"/>
    <connection from="-1663#0" to="1757#0" fromLane="0" toLane="0" via=":24848_0_0" dir="r" state="M"/>
    <connection from="-1663#0" to="1695" fromLane="0" toLane="0" via=":24848_1_0" dir="s" state="M"/>
    <connection from="-1666#1" to="1666#0" fromLane="0" toLane="0" via=":12943_1_0" dir="t" state="m"/>
    <connection from="-1670#0" to="1670#0" fromLane="0" toLane="0" via=":25252_0_0" dir="t" state="M"/>
    <connection from="-1670#1" to="-1670#0" fromLane="0" toLane="0" via=":20959_0_0" dir="s" state="M"/>
    <connection from="-1670#1" to="-1770" fromLane="0" toLane="0" via=":20959_1_0" dir="l" state="m"/>
    <connection from="-1671" to="1632#1" fromLane="0" toLane="0" via=":1917_2_0" dir="r" state="m"/>
    <connection from="-1671" to="-1632#0" fromLane="0" toLane="0" via=":1917_3_0" dir="l" state="m"/>
    <connection from="-1686" to="1686" fromLane="0" toLane="0" via=":17787_0_0" dir="t" state="M"/>
    <connection from="-1687#0" to="2131#2" fromLane="0" toLane="0" via=":22740_2_0" dir="l" state="m"/>
    <connection from="-1687#1" to="-1778#1" fromLane="0" toLane="0" via=":11226_3_0" dir="r" state="m"/>
    <connection from="-1687#1" to="-1687#0" fromLane="0" toLane="0" via=":11226_4_0" dir="s" state="m"/>
    <connection from="-1687#1" to="1778#2" fromLane="0" toLane="0" via=":11226_5_0" dir="l" state="m"/>
    <connection from="-1687#2" to="1632#0" fromLane="0" toLane="0" via=":2934_2_0" dir="r" state="M"/>
    <connection from="-1687#2" to="-1687#1" fromLane="0" toLane="0" via=":2934_3_0" dir="s" state="M"/>
    <connection from="-1692" to="1718#10" fromLane="0" toLane="0" via=":23097_1_0" dir="r" state="M"/>
    <connection from="-1701#0" to="1604" fromLane="0" toLane="0" via=":8342_2_0" dir="R" state="M"/>
    <connection from="-1701#0" to="1609#0" fromLane="0" toLane="0" via=":8342_3_0" dir="s" state="M"/>
    <connection from="-1701#2" to="-1701#0" fromLane="0" toLane="0" via=":3197_2_0" dir="s" state="M"/>
    <connection from="-1701#2" to="-1686" fromLane="0" toLane="0" via=":3197_3_0" dir="l" state="m"/>
    <connection from="-1705" to="1778#1" fromLane="0" toLane="0" via=":14056_9_0" dir="r" state="m"/>
    <connection from="-1705" to="434#1" fromLane="0" toLane="0" via=":14056_10_0" dir="s" state="m"/>
    <connection from="-1705" to="-1778#0" fromLane="0" toLane="0" via=":14056_11_0" dir="l" state="m"/>
    <connection from="-1718#10" to="1692" fromLane="0" toLane="0" via=":23097_0_0" dir="l" state="M"/>
    <connection from="-1718#11" to="-1718#10" fromLane="0" toLane="0" via=":9694_0_0" dir="s" state="M"/>
    <connection from="-1718#11" to="-2081#2" fromLane="0" toLane="0" via=":9694_1_0" dir="l" state="m"/>
    <connection from="-1760#1" to="-1666#1" fromLane="0" toLane="0" via=":347_1_0" dir="r" state="M"/>
    <connection from="-1770" to="1648#2" fromLane="0" toLane="0" via=":1353_0_0" dir="r" state="m"/>
    <connection from="-1770" to="-1648#1" fromLane="0" toLane="0" via=":1353_1_0" dir="l" state="m"/>
    <connection from="-1778#0" to="1727#4" fromLane="0" toLane="0" via=":4132_2_0" dir="l" state="m"/>
    <connection from="-1778#1" to="434#1" fromLane="0" toLane="0" via=":14056_6_0" dir="r" state="M"/>
    <connection from="-1778#1" to="-1778#0" fromLane="0" toLane="0" via=":14056_7_0" dir="s" state="M"/>
    <connection from="-1778#1" to="-434#0" fromLane="0" toLane="0" via=":14056_8_0" dir="l" state="m"/>
    <connection from="-1778#2" to="1687#1" fromLane="0" toLane="0" via=":11226_6_0" dir="r" state="M"/>
    <connection from="-1778#2" to="-1778#1" fromLane="0" toLane="0" via=":11226_7_0" dir="s" state="M"/>
    <connection from="-1778#2" to="-1687#0" fromLane="0" toLane="0" via=":11226_8_0" dir="l" state="m"/>
    <connection from="-2063" to="1645#1" fromLane="0" toLane="0" via=":275_2_0" dir="r" state="m"/>
    <connection from="-2063" to="-1645#0" fromLane="0" toLane="0" via=":275_3_0" dir="l" state="m"/>
    <connection from="-2070#2" to="2070#0" fromLane="0" toLane="0" via=":17065_0_0" dir="t" state="M"/>
    <connection from="-2070#4" to="995" fromLane="0" toLane="0" via=":cluster_17017_4504_0_0" dir="r" state="m"/>
    <connection from="-2070#4" to="-2070#2" fromLane="0" toLane="0" via=":cluster_17017_4504_1_0" dir="s" state="m"/>
    <connection from="-2070#4" to="-1626" fromLane="0" toLane="0" via=":cluster_17017_4504_2_0" dir="l" state="m"/>
    <connection from="-2070#5" to="-1600#3" fromLane="0" toLane="0" via=":932_0_0" dir="r" state="M"/>
    <connection from="-2070#5" to="-2070#4" fromLane="0" toLane="0" via=":932_1_0" dir="s" state="M"/>
    <connection from="-2070#5" to="1484" fromLane="0" toLane="0" via=":932_2_0" dir="l" state="m"/>
    <connection from="-2081#2" to="-1692" fromLane="0" toLane="0" via=":25733_0_0" dir="r" state="M"/>
    <connection from="-2081#2" to="-2081#1" fromLane="0" toLane="0" via=":25733_1_0" dir="s" state="M"/>
    <connection from="-2087#2" to="1376#2" fromLane="0" toLane="0" via=":23413_4_0" dir="r" state="m"/>
    <connection from="-2087#2" to="-1376#1" fromLane="0" toLane="0" via=":23413_5_0" dir="l" state="m"/>
    <connection from="-2184#3" to="1653" fromLane="0" toLane="0" via=":9768_2_0" dir="r" state="M"/>
    <connection from="-2184#3" to="--427912" fromLane="0" toLane="0" via=":9768_3_0" dir="s" state="M"/>
    <connection from="-2192#4" to="1463#3" fromLane="0" toLane="0" via=":9441_2_0" dir="r" state="m"/>
    <connection from="-2192#4" to="-1463#2" fromLane="0" toLane="0" via=":9441_3_0" dir="l" state="m"/>
    <connection from="-2320#8" to="2968#5" fromLane="0" toLane="0" via=":11912_2_0" dir="r" state="m"/>
    <connection from="-2320#8" to="-2968#4" fromLane="0" toLane="0" via=":11912_3_0" dir="l" state="m"/>
    <connection from="-2326" to="-3616#16" fromLane="0" toLane="0" via=":3328_2_0" dir="s" state="M"/>
    <connection from="-2326" to="4135" fromLane="0" toLane="0" via=":3328_3_0" dir="l" state="m"/>
    <connection from="-2329" to="-2326" fromLane="0" toLane="0" via=":24569_0_0" dir="s" state="M"/>
    <connection from="-2329" to="-4131#3" fromLane="0" toLane="0" via=":24569_1_0" dir="L" state="m"/>
    <connection from="-2816#0" to="1601" fromLane="0" toLane="0" via=":11131_2_0" dir="r" state="M"/>
    <connection from="-2816#0" to="1588" fromLane="0" toLane="0" via=":11131_3_0" dir="s" state="m"/>
    <connection from="-2816#2" to="--427880#1" fromLane="0" toLane="0" via=":9592_4_0" dir="r" state="M"/>
    <connection from="-2816#2" to="-2816#0" fromLane="0" toLane="0" via=":9592_5_0" dir="s" state="M"/>
    <connection from="-284" to="-4115#1" fromLane="0" toLane="0" via=":5138_4_0" dir="r" state="m"/>
    <connection from="-284" to="4115#2" fromLane="0" toLane="0" via=":5138_5_0" dir="l" state="m"/>
    <connection from="-2961#1" to="2961#0" fromLane="0" toLane="0" via=":25766_0_0" dir="t" state="M"/>
    <connection from="-2968#2" to="3625#2" fromLane="0" toLane="0" via=":16117_4_0" dir="r" state="m"/>
    <connection from="-2968#2" to="-3625#1" fromLane="0" toLane="0" via=":16117_5_0" dir="l" state="m"/>
    <connection from="-2968#4" to="-3605#9" fromLane="0" toLane="0" via=":cluster_1364_5551_0_0" dir="r" state="M"/>
    <connection from="-2968#4" to="-2968#2" fromLane="0" toLane="0" via=":cluster_1364_5551_1_0" dir="s" state="M"/>
    <connection from="-2968#4" to="1436" fromLane="0" toLane="0" via=":cluster_1364_5551_2_0" dir="l" state="m"/>
    <connection from="-2968#8" to="-2968#4" fromLane="0" toLane="0" via=":11912_0_0" dir="s" state="M"/>
    <connection from="-2968#8" to="2320#0" fromLane="0" toLane="0" via=":11912_1_0" dir="l" state="m"/>
    <connection from="-3542" to="-1305#0" fromLane="0" toLane="0" via=":17615_4_0" dir="r" state="m"/>
    <connection from="-3542" to="1305#1" fromLane="0" toLane="0" via=":17615_5_0" dir="l" state="m"/>
    <connection from="-3552#0" to="1463#2" fromLane="0" toLane="0" via=":19265_3_0" dir="r" state="m"/>
    <connection from="-3552#0" to="1482" fromLane="0" toLane="0" via=":19265_4_0" dir="s" state="m"/>
    <connection from="-3552#0" to="-1463#1" fromLane="0" toLane="0" via=":19265_5_0" dir="l" state="m"/>
    <connection from="-3552#3" to="-3552#0" fromLane="0" toLane="0" via=":13499_4_0" dir="s" state="M"/>
    <connection from="-3552#3" to="4131#0" fromLane="0" toLane="0" via=":13499_5_0" dir="l" state="m"/>
    <connection from="-3598" to="-4131#0" fromLane="0" toLane="0" via=":24760_4_0" dir="r" state="M"/>
    <connection from="-3598" to="4131#1" fromLane="0" toLane="0" via=":24760_5_0" dir="s" state="M"/>
    <connection from="-3600" to="-3605#4" fromLane="0" toLane="0" via=":2308_0_0" dir="r" state="m"/>
    <connection from="-3600" to="3605#5" fromLane="0" toLane="0" via=":2308_1_0" dir="l" state="m"/>
    <connection from="-3605#4" to="1438" fromLane="0" toLane="0" via=":18700_1_0" dir="r" state="M"/>
    <connection from="-3605#6" to="3547" fromLane="0" toLane="0" via=":2308_2_0" dir="r" state="M"/>
    <connection from="-3605#6" to="-3605#4" fromLane="0" toLane="0" via=":2308_3_0" dir="s" state="M"/>
    <connection from="-3605#8" to="-3600" fromLane="0" toLane="0" via=":21434_0_0" dir="r" state="M"/>
    <connection from="-3605#8" to="-3605#6" fromLane="0" toLane="0" via=":21434_1_0" dir="s" state="M"/>
    <connection from="-3605#8" to="-3625#5" fromLane="0" toLane="0" via=":21434_2_0" dir="l" state="m"/>
    <connection from="-3605#9" to="1441" fromLane="0" toLane="0" via=":11683_0_0" dir="r" state="M"/>
    <connection from="-3605#9" to="-3605#8" fromLane="0" toLane="0" via=":11683_1_0" dir="s" state="M"/>
    <connection from="-3616#13" to="4334#0" fromLane="0" toLane="0" via=":14435_4_0" dir="r" state="M"/>
    <connection from="-3616#13" to="-3616#8" fromLane="0" toLane="0" via=":14435_5_0" dir="s" state="M"/>
    <connection from="-3616#16" to="-3616#13" fromLane="0" toLane="0" via=":14222_2_0" dir="s" state="M"/>
    <connection from="-3616#16" to="3625#0" fromLane="0" toLane="0" via=":14222_3_0" dir="l" state="m"/>
    <connection from="-3621#2" to="3621#0" fromLane="0" toLane="0" via=":18850_0_0" dir="t" state="M"/>
    <connection from="-3625#0" to="3616#14" fromLane="0" toLane="0" via=":14222_4_0" dir="r" state="m"/>
    <connection from="-3625#0" to="-3616#13" fromLane="0" toLane="0" via=":14222_5_0" dir="l" state="m"/>
    <connection from="-3625#1" to="-3625#0" fromLane="0" toLane="0" via=":5889_4_0" dir="s" state="M"/>
    <connection from="-3625#1" to="1416#0" fromLane="0" toLane="0" via=":5889_5_0" dir="l" state="m"/>
    <connection from="-3625#3" to="-3625#1" fromLane="0" toLane="0" via=":16117_2_0" dir="s" state="M"/>
    <connection from="-3625#3" to="2968#0" fromLane="0" toLane="0" via=":16117_3_0" dir="l" state="m"/>
    <connection from="-3625#5" to="1439" fromLane="0" toLane="0" via=":18739_0_0" dir="s" state="M"/>
    <connection from="-3625#5" to="-3625#3" fromLane="0" toLane="0" via=":18739_1_0" dir="l" state="M"/>
    <connection from="-3635" to="-1424#0" fromLane="0" toLane="0" via=":cluster_136_17440_0_0" dir="r" state="m"/>
    <connection from="-3635" to="-1443#2" fromLane="0" toLane="0" via=":cluster_136_17440_1_0" dir="s" state="m"/>
    <connection from="-3635" to="1424#2" fromLane="0" toLane="0" via=":cluster_136_17440_2_0" dir="l" state="m"/>
    <connection from="-4115#0" to="-2063" fromLane="0" toLane="0" via=":24012_0_0" dir="r" state="M"/>
    <connection from="-4115#0" to="-1648#4" fromLane="0" toLane="0" via=":24012_1_0" dir="s" state="M"/>
    <connection from="-4115#1" to="-545" fromLane="0" toLane="0" via=":11793_0_0" dir="r" state="M"/>
    <connection from="-4115#1" to="-4115#0" fromLane="0" toLane="0" via=":11793_1_0" dir="s" state="M"/>
    <connection from="-4115#2" to="284" fromLane="0" toLane="0" via=":5138_0_0" dir="r" state="M"/>
    <connection from="-4115#2" to="-4115#1" fromLane="0" toLane="0" via=":5138_1_0" dir="s" state="M"/>
    <connection from="-4121" to="4124" fromLane="0" toLane="0" via=":4811_2_0" dir="r" state="m"/>
    <connection from="-4121" to="-4115#2" fromLane="0" toLane="0" via=":4811_3_0" dir="l" state="m"/>
    <connection from="-4124" to="-4115#2" fromLane="0" toLane="0" via=":4811_0_0" dir="s" state="M"/>
    <connection from="-4124" to="4121" fromLane="0" toLane="0" via=":4811_1_0" dir="l" state="m"/>
    <connection from="-4129" to="4129" fromLane="0" toLane="0" via=":2082_0_0" dir="t" state="M"/>
    <connection from="-4131#0" to="3552#1" fromLane="0" toLane="0" via=":13499_0_0" dir="r" state="m"/>
    <connection from="-4131#0" to="-3552#0" fromLane="0" toLane="0" via=":13499_1_0" dir="l" state="m"/>
    <connection from="-4131#2" to="3598" fromLane="0" toLane="0" via=":24760_0_0" dir="s" state="M"/>
    <connection from="-4131#2" to="-4131#0" fromLane="0" toLane="0" via=":24760_1_0" dir="l" state="m"/>
    <connection from="-4131#3" to="-4135" fromLane="0" toLane="0" via=":7138_0_0" dir="r" state="M"/>
    <connection from="-4131#3" to="-4131#2" fromLane="0" toLane="0" via=":7138_1_0" dir="s" state="M"/>
    <connection from="-4135" to="2326" fromLane="0" toLane="0" via=":3328_4_0" dir="r" state="m"/>
    <connection from="-4135" to="-3616#16" fromLane="0" toLane="0" via=":3328_5_0" dir="s" state="m"/>
    <connection from="-423" to="-429#0" fromLane="0" toLane="0" via=":20676_0_0" dir="r" state="m"/>
    <connection from="-423" to="429#1" fromLane="0" toLane="0" via=":20676_1_0" dir="l" state="m"/>
    <connection from="-425" to="1341" fromLane="0" toLane="0" via=":5800_3_0" dir="r" state="M"/>
    <connection from="-425" to="-1484" fromLane="0" toLane="0" via=":5800_4_0" dir="s" state="M"/>
    <connection from="-425" to="1626" fromLane="0" toLane="0" via=":5800_5_0" dir="l" state="m"/>
    <connection from="-427880#0" to="-2816#0" fromLane="0" toLane="0" via=":9592_2_0" dir="r" state="m"/>
    <connection from="-427880#0" to="2816#1" fromLane="0" toLane="0" via=":9592_3_0" dir="l" state="m"/>
    <connection from="-427912" to="1768#0" fromLane="0" toLane="0" via=":9768_0_0" dir="r" state="M"/>
    <connection from="-427912" to="2184#0" fromLane="0" toLane="0" via=":9768_1_0" dir="s" state="M"/>
    <connection from="-427919#0" to="-1420" fromLane="0" toLane="0" via=":15335_0_0" tl="15335" linkIndex="0" dir="r" state="O"/>
    <connection from="-427919#0" to="-427919#1" fromLane="0" toLane="0" via=":15335_1_0" tl="15335" linkIndex="1" dir="s" state="O"/>
    <connection from="-427919#1" to="-1453#5" fromLane="0" toLane="0" via=":1046_0_0" dir="s" state="M"/>
    <connection from="-427920" to="1401" fromLane="0" toLane="0" via=":9257_0_0" dir="s" state="M"/>
    <connection from="-429#0" to="-4129" fromLane="0" toLane="0" via=":26127_0_0" dir="r" state="M"/>
    <connection from="-429#0" to="-547#1" fromLane="0" toLane="0" via=":26127_1_0" dir="s" state="M"/>
    <connection from="-429#1" to="423" fromLane="0" toLane="0" via=":20676_2_0" dir="r" state="M"/>
    <connection from="-429#1" to="-429#0" fromLane="0" toLane="0" via=":20676_3_0" dir="s" state="M"/>
    <connection from="-434#0" to="1727#5" fromLane="0" toLane="0" via=":3859_2_0" dir="l" state="m"/>
    <connection from="-434#1" to="-1778#0" fromLane="0" toLane="0" via=":14056_3_0" dir="r" state="m"/>
    <connection from="-434#1" to="-434#0" fromLane="0" toLane="0" via=":14056_4_0" dir="s" state="m"/>
    <connection from="-434#1" to="1778#1" fromLane="0" toLane="0" via=":14056_5_0" dir="l" state="m"/>
    <connection from="-434#2" to="-434#1" fromLane="0" toLane="0" via=":5837_0_0" dir="s" state="M"/>
    <connection from="-434#2" to="-1632#1" fromLane="0" toLane="0" via=":5837_1_0" dir="l" state="m"/>
    <connection from="-434#3" to="-434#2" fromLane="0" toLane="0" via=":20341_0_0" dir="s" state="M"/>
    <connection from="-434#3" to="-1634#1" fromLane="0" toLane="0" via=":20341_1_0" dir="l" state="m"/>
    <connection from="-545" to="1645#2" fromLane="0" toLane="0" via=":25062_2_0" dir="r" state="m"/>
    <connection from="-545" to="-1645#1" fromLane="0" toLane="0" via=":25062_3_0" dir="l" state="m"/>
    <connection from="-547#0" to="1648#1" fromLane="0" toLane="0" via=":15148_0_0" dir="r" state="m"/>
    <connection from="-547#0" to="-1648#0" fromLane="0" toLane="0" via=":15148_1_0" dir="l" state="m"/>
    <connection from="-547#1" to="-547#0" fromLane="0" toLane="0" via=":12461_0_0" dir="s" state="M"/>
    <connection from="-726" to="2131#3" fromLane="0" toLane="0" via=":23580_2_0" dir="r" state="m"/>
    <connection from="-731#0" to="731#0" fromLane="0" toLane="0" via=":848_0_0" dir="t" state="M"/>
    <connection from="-731#1" to="-726" fromLane="0" toLane="0" via=":-107208_4_0" dir="r" state="M"/>
    <connection from="-731#1" to="-731#0" fromLane="0" toLane="0" via=":-107208_5_0" dir="s" state="M"/>
    <connection from="-732" to="-1648#3" fromLane="0" toLane="0" via=":4403_4_0" dir="r" state="M"/>
    <connection from="-732" to="1648#4" fromLane="0" toLane="0" via=":4403_5_0" dir="s" state="M"/>
    <connection from="-756#1" to="1388#3" fromLane="0" toLane="0" via=":4484_4_0" dir="r" state="m"/>
    <connection from="-756#1" to="-1388#2" fromLane="0" toLane="0" via=":4484_5_0" dir="s" state="m"/>
    <connection from="-785#0" to="-1453#4" fromLane="0" toLane="0" via=":26241_4_0" dir="r" state="m"/>
    <connection from="-785#0" to="1453#5" fromLane="0" toLane="0" via=":26241_5_0" dir="l" state="m"/>
    <connection from="-785#1" to="-785#0" fromLane="0" toLane="0" via=":5963_4_0" dir="s" state="m"/>
    <connection from="-785#1" to="1451" fromLane="0" toLane="0" via=":5963_5_0" dir="l" state="m"/>
    <connection from="-785#3" to="-785#1" fromLane="0" toLane="0" via=":15875_4_0" dir="s" state="M"/>
    <connection from="-785#3" to="-1449" fromLane="0" toLane="0" via=":15875_5_0" dir="l" state="m"/>
    <connection from="-785#5" to="-1476" fromLane="0" toLane="0" via=":cluster_12458_18735_9_0" dir="r" state="M"/>
    <connection from="-785#5" to="-785#3" fromLane="0" toLane="0" via=":cluster_12458_18735_10_0" dir="s" state="M"/>
    <connection from="-785#5" to="1448" fromLane="0" toLane="0" via=":cluster_12458_18735_11_0" dir="l" state="m"/>
    <connection from="-995" to="-2070#2" fromLane="0" toLane="0" via=":cluster_17017_4504_9_0" dir="r" state="M"/>
    <connection from="-995" to="-1626" fromLane="0" toLane="0" via=":cluster_17017_4504_10_0" dir="s" state="M"/>
    <connection from="-995" to="2070#4" fromLane="0" toLane="0" via=":cluster_17017_4504_11_0" dir="l" state="m"/>
    <connection from="1303#0" to="1305#0" fromLane="0" toLane="0" via=":7791_1_0" dir="s" state="M"/>
    <connection from="1303#0" to="1303#1" fromLane="0" toLane="0" via=":7791_2_0" dir="l" state="M"/>
    <connection from="1303#1" to="-3542" fromLane="0" toLane="0" via=":14809_1_0" dir="r" state="M"/>
    <connection from="1303#1" to="1303#2" fromLane="0" toLane="0" via=":14809_2_0" dir="s" state="M"/>
    <connection from="1303#2" to="3522#0" fromLane="0" toLane="0" via=":24750_0_0" dir="r" state="M"/>
    <connection from="1303#2" to="3579#0" fromLane="0" toLane="0" via=":24750_1_0" dir="l" state="M"/>
    <connection from="1305#0" to="1305#1" fromLane="0" toLane="0" via=":17615_2_0" dir="s" state="M"/>
    <connection from="1305#0" to="3535" fromLane="0" toLane="0" via=":17615_3_0" dir="l" state="m"/>
    <connection from="1307#1" to="-1414" fromLane="0" toLane="0" via=":2353_0_0" dir="r" state="M"/>
    <connection from="1307#1" to="1307#3" fromLane="0" toLane="0" via=":2353_1_0" dir="s" state="M"/>
    <connection from="1307#3" to="3586#0" fromLane="0" toLane="0" via=":13525_0_0" dir="s" state="M"/>
    <connection from="1313#0" to="1427#0" fromLane="0" toLane="0" via=":cluster_10266_13918_0_0" dir="r" state="M"/>
    <connection from="1313#0" to="1376#1" fromLane="0" toLane="0" via=":cluster_10266_13918_1_0" dir="s" state="M"/>
    <connection from="1313#0" to="1313#1" fromLane="0" toLane="0" via=":cluster_10266_13918_2_0" dir="l" state="m"/>
    <connection from="1313#1" to="1313#2" fromLane="0" toLane="0" via=":3391_3_0" dir="s" state="M"/>
    <connection from="1313#2" to="-1392#5" fromLane="0" toLane="0" via=":11071_3_0" dir="r" state="M"/>
    <connection from="1313#2" to="-1325#2" fromLane="0" toLane="0" via=":11071_4_0" dir="s" state="M"/>
    <connection from="1313#2" to="1313#0" fromLane="0" toLane="0" via=":11071_5_0" dir="l" state="m"/>
    <connection from="1319#0" to="1319#1" fromLane="0" toLane="0" via=":13445_1_0" dir="s" state="M"/>
    <connection from="1319#3" to="1321" fromLane="0" toLane="0" via=":24207_2_0" dir="R" state="M"/>
    <connection from="1319#3" to="1319#4" fromLane="0" toLane="0" via=":24207_3_0" dir="s" state="M"/>
    <connection from="1319#4" to="1363#3" fromLane="0" toLane="0" via=":21139_0_0" dir="s" state="M"/>
    <connection from="1321" to="1362#0" fromLane="0" toLane="0" via=":14_1_0" dir="s" state="M"/>
    <connection from="1325#0" to="1313#0" fromLane="0" toLane="0" via=":11071_9_0" dir="r" state="M"/>
    <connection from="1325#0" to="-1313#2" fromLane="0" toLane="0" via=":11071_10_0" dir="s" state="M"/>
    <connection from="1325#0" to="-1392#5" fromLane="0" toLane="0" via=":11071_11_0" dir="l" state="m"/>
    <connection from="1326#0" to="1326#1" fromLane="0" toLane="0" via=":21586_0_0" dir="s" state="M"/>
    <connection from="1326#0" to="1373" fromLane="0" toLane="0" via=":21586_1_0" dir="l" state="m"/>
    <connection from="1326#1" to="910#6" fromLane="0" toLane="0" via=":cluster_16672_19169_20280_7622_0_0" dir="r" state="M"/>
    <connection from="1328#0" to="1334" fromLane="0" toLane="0" via=":10889_0_0" dir="t" state="M"/>
    <connection from="1329" to="-1345#8" fromLane="0" toLane="0" via=":8382_4_0" dir="r" state="m"/>
    <connection from="1329" to="1345#9" fromLane="0" toLane="0" via=":8382_5_0" dir="l" state="m"/>
    <connection from="1334" to="1392#3" fromLane="0" toLane="0" via=":12952_0_0" dir="r" state="M"/>
    <connection from="1334" to="-1392#2" fromLane="0" toLane="0" via=":12952_1_0" dir="l" state="m"/>
    <connection from="1338#0" to="-1382#1" fromLane="0" toLane="0" via=":15257_0_0" dir="r" state="M"/>
    <connection from="1338#0" to="1338#5" fromLane="0" toLane="0" via=":15257_1_0" dir="s" state="M"/>
    <connection from="1338#5" to="1346#2" fromLane="0" toLane="0" via=":3487_0_0" dir="r" state="m"/>
    <connection from="1338#5" to="-1346#1" fromLane="0" toLane="0" via=":3487_1_0" dir="l" state="m"/>
    <connection from="1341" to="-1609#2" fromLane="0" toLane="0" via=":24825_2_0" dir="r" state="m"/>
    <connection from="1341" to="1609#3" fromLane="0" toLane="0" via=":24825_3_0" dir="l" state="m"/>
    <connection from="1342" to="-1342" fromLane="0" toLane="0" via=":16504_0_0" dir="t" state="M"/>
    <connection from="1345#1" to="-1346#2" fromLane="0" toLane="0" via=":13396_8_0" dir="r" state="M"/>
    <connection from="1345#1" to="1345#4" fromLane="0" toLane="0" via=":13396_9_0" dir="s" state="M"/>
    <connection from="1345#1" to="1329" fromLane="0" toLane="0" via=":13396_10_0" dir="L" state="m"/>
    <connection from="1345#1" to="1481" fromLane="0" toLane="0" via=":13396_11_0" dir="l" state="m"/>
    <connection from="1345#4" to="1345#9" fromLane="0" toLane="0" via=":8382_2_0" dir="s" state="M"/>
    <connection from="1345#4" to="-1318" fromLane="0" toLane="0" via=":8382_3_0" dir="l" state="m"/>
    <connection from="1346#0" to="1342" fromLane="0" toLane="0" via=":18516_2_0" dir="r" state="M"/>
    <connection from="1346#0" to="1346#1" fromLane="0" toLane="0" via=":18516_3_0" dir="s" state="M"/>
    <connection from="1346#1" to="-1338#6" fromLane="0" toLane="0" via=":3487_2_0" dir="r" state="M"/>
    <connection from="1346#1" to="1346#2" fromLane="0" toLane="0" via=":3487_3_0" dir="s" state="M"/>
    <connection from="1346#2" to="1345#4" fromLane="0" toLane="0" via=":13396_4_0" dir="r" state="m"/>
    <connection from="1346#2" to="1329" fromLane="0" toLane="0" via=":13396_5_0" dir="R" state="m"/>
    <connection from="1346#2" to="1481" fromLane="0" toLane="0" via=":13396_6_0" dir="s" state="m"/>
    <connection from="1346#2" to="-1345#3" fromLane="0" toLane="0" via=":13396_7_0" dir="l" state="m"/>
    <connection from="1362#0" to="1363#0" fromLane="0" toLane="0" via=":2553_0_0" dir="l" state="M"/>
    <connection from="1363#0" to="1363#3" fromLane="0" toLane="0" via=":21139_1_0" dir="s" state="m" visibility="9.00"/>
    <connection from="1363#3" to="1392#0" fromLane="0" toLane="0" via=":19837_2_0" dir="r" state="M"/>
    <connection from="1363#3" to="1363#4" fromLane="0" toLane="0" via=":19837_3_0" dir="R" state="M"/>
    <connection from="1363#3" to="1319#0" fromLane="0" toLane="0" via=":19837_4_0" dir="s" state="M"/>
    <connection from="1373" to="-1373" fromLane="0" toLane="0" via=":26023_0_0" dir="t" state="M"/>
    <connection from="1376#1" to="2087#0" fromLane="0" toLane="0" via=":23413_0_0" dir="r" state="M"/>
    <connection from="1376#1" to="1376#2" fromLane="0" toLane="0" via=":23413_1_0" dir="s" state="M"/>
    <connection from="1376#2" to="1609#2" fromLane="0" toLane="0" via=":cluster_23464_7796_0_0" dir="r" state="m"/>
    <connection from="1376#2" to="-425" fromLane="0" toLane="0" via=":cluster_23464_7796_1_0" dir="s" state="m"/>
    <connection from="1376#2" to="-1609#0" fromLane="0" toLane="0" via=":cluster_23464_7796_2_0" dir="l" state="m"/>
    <connection from="1382#0" to="1338#5" fromLane="0" toLane="0" via=":15257_4_0" dir="r" state="m"/>
    <connection from="1382#0" to="-1338#4" fromLane="0" toLane="0" via=":15257_5_0" dir="l" state="m"/>
    <connection from="1383" to="1319#1" fromLane="0" toLane="0" via=":13445_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="1388#0" to="756#0" fromLane="0" toLane="0" via=":4484_0_0" dir="R" state="M"/>
    <connection from="1388#0" to="1388#3" fromLane="0" toLane="0" via=":4484_1_0" dir="s" state="M"/>
    <connection from="1388#3" to="-1388#4" fromLane="0" toLane="0" via=":19808_0_0" dir="t" state="M"/>
    <connection from="1392#0" to="1328#0" fromLane="0" toLane="0" via=":12952_2_0" dir="r" state="m"/>
    <connection from="1392#0" to="1392#3" fromLane="0" toLane="0" via=":12952_3_0" dir="l" state="m"/>
    <connection from="1392#3" to="1392#4" fromLane="0" toLane="0" via=":10806_0_0" dir="s" state="M"/>
    <connection from="1392#3" to="1388#0" fromLane="0" toLane="0" via=":10806_1_0" dir="l" state="m"/>
    <connection from="1392#4" to="1346#0" fromLane="0" toLane="0" via=":5074_0_0" dir="r" state="M"/>
    <connection from="1392#4" to="1392#5" fromLane="0" toLane="0" via=":5074_1_0" dir="s" state="M"/>
    <connection from="1392#5" to="-1325#2" fromLane="0" toLane="0" via=":11071_0_0" dir="r" state="m"/>
    <connection from="1392#5" to="1313#0" fromLane="0" toLane="0" via=":11071_1_0" dir="s" state="m"/>
    <connection from="1392#5" to="-1313#2" fromLane="0" toLane="0" via=":11071_2_0" dir="l" state="m"/>
    <connection from="1401" to="933" fromLane="0" toLane="0" via=":20835_0_0" dir="s" state="M"/>
    <connection from="1401" to="-1425" fromLane="0" toLane="0" via=":20835_1_0" dir="l" state="M"/>
    <connection from="1402" to="1401" fromLane="0" toLane="0" via=":9257_1_0" dir="l" state="m"/>
    <connection from="1414" to="1307#3" fromLane="0" toLane="0" via=":2353_2_0" dir="r" state="m"/>
    <connection from="1416#0" to="-1416#2" fromLane="0" toLane="0" via=":20827_0_0" dir="t" state="M"/>
    <connection from="1419" to="-1419" fromLane="0" toLane="0" via=":11807_0_0" dir="t" state="M"/>
    <connection from="1424#2" to="-1448" fromLane="0" toLane="0" via=":15780_4_0" dir="r" state="M"/>
    <connection from="1424#2" to="1424#3" fromLane="0" toLane="0" via=":15780_5_0" dir="s" state="M"/>
    <connection from="1424#3" to="785#2" fromLane="0" toLane="0" via=":15875_0_0" dir="r" state="m"/>
    <connection from="1424#3" to="-785#1" fromLane="0" toLane="0" via=":15875_1_0" dir="l" state="m"/>
    <connection from="1425" to="933" fromLane="0" toLane="0" via=":20835_2_0" dir="l" state="m"/>
    <connection from="1427#0" to="1427#1" fromLane="0" toLane="0" via=":21620_0_0" dir="s" state="M"/>
    <connection from="1427#0" to="-2087#2" fromLane="0" toLane="0" via=":21620_1_0" dir="l" state="m"/>
    <connection from="1427#1" to="-1456#0" fromLane="0" toLane="0" via=":11281_2_0" dir="r" state="m"/>
    <connection from="1427#1" to="1456#1" fromLane="0" toLane="0" via=":11281_3_0" dir="l" state="m"/>
    <connection from="1436" to="-1436" fromLane="0" toLane="0" via=":19637_0_0" dir="t" state="M"/>
    <connection from="1438" to="-1438" fromLane="0" toLane="0" via=":14035_0_0" dir="t" state="M"/>
    <connection from="1439" to="-1439" fromLane="0" toLane="0" via=":7351_0_0" dir="t" state="M"/>
    <connection from="1441" to="-1441" fromLane="0" toLane="0" via=":7416_0_0" dir="t" state="M"/>
    <connection from="1443#0" to="-785#5" fromLane="0" toLane="0" via=":9337_4_0" dir="r" state="M"/>
    <connection from="1443#0" to="1443#2" fromLane="0" toLane="0" via=":9337_5_0" dir="s" state="M"/>
    <connection from="1443#2" to="1424#2" fromLane="0" toLane="0" via=":cluster_136_17440_6_0" dir="r" state="m"/>
    <connection from="1443#2" to="3635" fromLane="0" toLane="0" via=":cluster_136_17440_7_0" dir="s" state="m"/>
    <connection from="1443#2" to="-1424#0" fromLane="0" toLane="0" via=":cluster_136_17440_8_0" dir="l" state="m"/>
    <connection from="1448" to="1424#3" fromLane="0" toLane="0" via=":15780_2_0" dir="r" state="m"/>
    <connection from="1448" to="-1424#2" fromLane="0" toLane="0" via=":15780_3_0" dir="l" state="m"/>
    <connection from="1450" to="-1450" fromLane="0" toLane="0" via=":22465_0_0" dir="t" state="M"/>
    <connection from="1451" to="-1451" fromLane="0" toLane="0" via=":10562_0_0" dir="t" state="M"/>
    <connection from="1453#0" to="1600#0" fromLane="0" toLane="0" via=":7562_4_0" dir="r" state="M"/>
    <connection from="1453#0" to="1453#1" fromLane="0" toLane="0" via=":7562_5_0" dir="s" state="M"/>
    <connection from="1453#1" to="1625" fromLane="0" toLane="0" via=":19418_6_0" tl="19418" linkIndex="6" dir="r" state="O"/>
    <connection from="1453#1" to="1453#3" fromLane="0" toLane="0" via=":19418_7_0" tl="19418" linkIndex="7" dir="s" state="O"/>
    <connection from="1453#1" to="-1463#3" fromLane="0" toLane="0" via=":19418_8_0" tl="19418" linkIndex="8" dir="l" state="o"/>
    <connection from="1453#3" to="1453#4" fromLane="0" toLane="0" via=":13441_1_0" dir="s" state="M"/>
    <connection from="1453#4" to="1453#5" fromLane="0" toLane="0" via=":26241_2_0" dir="s" state="M"/>
    <connection from="1453#4" to="785#0" fromLane="0" toLane="0" via=":26241_3_0" dir="l" state="m"/>
    <connection from="1453#5" to="1457" fromLane="0" toLane="0" via=":1046_1_0" dir="s" state="M"/>
    <connection from="1456#0" to="1456#1" fromLane="0" toLane="0" via=":11281_0_0" dir="s" state="M"/>
    <connection from="1456#0" to="-1427#2" fromLane="0" toLane="0" via=":11281_1_0" dir="l" state="m"/>
    <connection from="1456#1" to="1478" fromLane="0" toLane="0" via=":cluster_15970_16747_0_0" dir="r" state="M"/>
    <connection from="1456#1" to="-2070#5" fromLane="0" toLane="0" via=":cluster_15970_16747_1_0" dir="s" state="M"/>
    <connection from="1456#1" to="-1609#5" fromLane="0" toLane="0" via=":cluster_15970_16747_2_0" dir="l" state="M"/>
    <connection from="1457" to="1458" fromLane="0" toLane="0" via=":13459_0_0" dir="r" state="M"/>
    <connection from="1457" to="1459#0" fromLane="0" toLane="0" via=":13459_1_0" dir="s" state="M"/>
    <connection from="1458" to="1456#0" fromLane="0" toLane="0" via=":cluster_5604_5747_6_0" tl="cluster_5604_5747" linkIndex="6" dir="r" state="o"/>
    <connection from="1458" to="1325#0" fromLane="0" toLane="0" via=":cluster_5604_5747_7_0" tl="cluster_5604_5747" linkIndex="7" dir="s" state="o"/>
    <connection from="1458" to="1345#1" fromLane="0" toLane="0" via=":cluster_5604_5747_8_0" tl="cluster_5604_5747" linkIndex="8" dir="l" state="o"/>
    <connection from="1459#0" to="-427920" fromLane="0" toLane="0" via=":11141_1_0" tl="11141" linkIndex="1" dir="s" state="o"/>
    <connection from="1459#0" to="-427919#0" fromLane="0" toLane="0" via=":11141_2_0" tl="11141" linkIndex="2" dir="l" state="o"/>
    <connection from="1463#0" to="1463#1" fromLane="0" toLane="0" via=":11178_3_0" dir="s" state="M"/>
    <connection from="1463#1" to="1467#0" fromLane="0" toLane="0" via=":19265_6_0" dir="r" state="M"/>
    <connection from="1463#1" to="1463#2" fromLane="0" toLane="0" via=":19265_7_0" dir="s" state="M"/>
    <connection from="1463#1" to="1482" fromLane="0" toLane="0" via=":19265_8_0" dir="l" state="m"/>
    <connection from="1463#2" to="-1468#1" fromLane="0" toLane="0" via=":9441_4_0" dir="r" state="M"/>
    <connection from="1463#2" to="1463#3" fromLane="0" toLane="0" via=":9441_5_0" dir="s" state="M"/>
    <connection from="1463#3" to="-1453#2" fromLane="0" toLane="0" via=":19418_9_0" tl="19418" linkIndex="9" dir="r" state="o"/>
    <connection from="1463#3" to="1625" fromLane="0" toLane="0" via=":19418_10_0" tl="19418" linkIndex="10" dir="s" state="o"/>
    <connection from="1463#3" to="1453#3" fromLane="0" toLane="0" via=":19418_11_0" tl="19418" linkIndex="11" dir="l" state="o"/>
    <connection from="1467#0" to="4131#0" fromLane="0" toLane="0" via=":13499_2_0" dir="r" state="M"/>
    <connection from="1467#0" to="3552#1" fromLane="0" toLane="0" via=":13499_3_0" dir="s" state="M"/>
    <connection from="1470#2" to="-1463#0" fromLane="0" toLane="0" via=":11178_0_0" dir="r" state="m"/>
    <connection from="1470#2" to="1463#1" fromLane="0" toLane="0" via=":11178_1_0" dir="l" state="m"/>
    <connection from="1473" to="1474#3" fromLane="0" toLane="0" via=":21911_0_0" dir="l" state="m"/>
    <connection from="1474#1" to="1474#3" fromLane="0" toLane="0" via=":21911_1_0" dir="s" state="M"/>
    <connection from="1474#1" to="-1473" fromLane="0" toLane="0" via=":21911_2_0" dir="l" state="M"/>
    <connection from="1474#3" to="-1453#3" fromLane="0" toLane="0" via=":13441_2_0" dir="r" state="m"/>
    <connection from="1474#3" to="1453#4" fromLane="0" toLane="0" via=":13441_3_0" dir="l" state="m"/>
    <connection from="1476" to="-785#3" fromLane="0" toLane="0" via=":cluster_12458_18735_6_0" dir="r" state="m"/>
    <connection from="1476" to="1448" fromLane="0" toLane="0" via=":cluster_12458_18735_7_0" dir="s" state="m"/>
    <connection from="1476" to="785#5" fromLane="0" toLane="0" via=":cluster_12458_18735_8_0" dir="l" state="m"/>
    <connection from="1478" to="-1478" fromLane="0" toLane="0" via=":16315_0_0" dir="t" state="M"/>
    <connection from="1481" to="-427919#0" fromLane="0" toLane="0" via=":11141_0_0" tl="11141" linkIndex="0" dir="s" state="O"/>
    <connection from="1482" to="1474#1" fromLane="0" toLane="0" via=":22734_0_0" dir="s" state="M"/>
    <connection from="1482" to="1476" fromLane="0" toLane="0" via=":22734_1_0" dir="l" state="M"/>
    <connection from="1484" to="1626" fromLane="0" toLane="0" via=":5800_9_0" dir="r" state="M"/>
    <connection from="1484" to="425" fromLane="0" toLane="0" via=":5800_10_0" dir="s" state="M"/>
    <connection from="1484" to="1341" fromLane="0" toLane="0" via=":5800_11_0" dir="l" state="m"/>
    <connection from="1593" to="-1593" fromLane="0" toLane="0" via=":13180_0_0" dir="t" state="M"/>
    <connection from="1595" to="547#1" fromLane="0" toLane="0" via=":12461_1_0" dir="r" state="m"/>
    <connection from="1595" to="-547#0" fromLane="0" toLane="0" via=":12461_2_0" dir="l" state="m"/>
    <connection from="1599#0" to="1687#3" fromLane="0" toLane="0" via=":16925_2_0" dir="r" state="m"/>
    <connection from="1599#0" to="-1687#2" fromLane="0" toLane="0" via=":16925_3_0" dir="l" state="m"/>
    <connection from="1600#0" to="1600#2" fromLane="0" toLane="0" via=":13054_2_0" dir="s" state="M"/>
    <connection from="1600#0" to="-1625" fromLane="0" toLane="0" via=":13054_3_0" dir="l" state="m"/>
    <connection from="1600#2" to="-995" fromLane="0" toLane="0" via=":21592_4_0" dir="r" state="M"/>
    <connection from="1600#2" to="1600#3" fromLane="0" toLane="0" via=":21592_5_0" dir="s" state="M"/>
    <connection from="1600#3" to="-2070#4" fromLane="0" toLane="0" via=":932_9_0" dir="r" state="m"/>
    <connection from="1600#3" to="1484" fromLane="0" toLane="0" via=":932_10_0" dir="s" state="m"/>
    <connection from="1600#3" to="2070#5" fromLane="0" toLane="0" via=":932_11_0" dir="l" state="m"/>
    <connection from="1601" to="-427880#0" fromLane="0" toLane="0" via=":13018_0_0" dir="r" state="M"/>
    <connection from="1601" to="1682" fromLane="0" toLane="0" via=":13018_1_0" dir="l" state="m"/>
    <connection from="1604" to="1313#2" fromLane="0" toLane="0" via=":3391_1_0" dir="r" state="m"/>
    <connection from="1604" to="-1313#1" fromLane="0" toLane="0" via=":3391_2_0" dir="l" state="m"/>
    <connection from="1609#0" to="-1376#2" fromLane="0" toLane="0" via=":cluster_23464_7796_3_0" dir="r" state="M"/>
    <connection from="1609#0" to="1609#2" fromLane="0" toLane="0" via=":cluster_23464_7796_4_0" dir="s" state="M"/>
    <connection from="1609#0" to="-425" fromLane="0" toLane="0" via=":cluster_23464_7796_5_0" dir="l" state="m"/>
    <connection from="1609#2" to="1609#3" fromLane="0" toLane="0" via=":24825_0_0" dir="s" state="M"/>
    <connection from="1609#2" to="-1341" fromLane="0" toLane="0" via=":24825_1_0" dir="l" state="m"/>
    <connection from="1609#3" to="-1456#1" fromLane="0" toLane="0" via=":cluster_15970_16747_3_0" dir="r" state="M"/>
    <connection from="1609#3" to="1478" fromLane="0" toLane="0" via=":cluster_15970_16747_4_0" dir="s" state="m"/>
    <connection from="1609#3" to="-2070#5" fromLane="0" toLane="0" via=":cluster_15970_16747_5_0" dir="l" state="m"/>
    <connection from="1610" to="2128#5" fromLane="0" toLane="0" via=":2634_0_0" dir="r" state="M" visibility="9.00"/>
    <connection from="1625" to="-1600#1" fromLane="0" toLane="0" via=":13054_4_0" dir="r" state="m"/>
    <connection from="1625" to="1600#2" fromLane="0" toLane="0" via=":13054_5_0" dir="l" state="m"/>
    <connection from="1626" to="2070#4" fromLane="0" toLane="0" via=":cluster_17017_4504_3_0" dir="r" state="M"/>
    <connection from="1626" to="995" fromLane="0" toLane="0" via=":cluster_17017_4504_4_0" dir="s" state="M"/>
    <connection from="1626" to="-2070#2" fromLane="0" toLane="0" via=":cluster_17017_4504_5_0" dir="l" state="m"/>
    <connection from="1632#0" to="1671" fromLane="0" toLane="0" via=":1917_4_0" dir="r" state="M"/>
    <connection from="1632#0" to="1632#1" fromLane="0" toLane="0" via=":1917_5_0" dir="s" state="M"/>
    <connection from="1632#1" to="434#2" fromLane="0" toLane="0" via=":5837_2_0" dir="r" state="m"/>
    <connection from="1632#1" to="-434#1" fromLane="0" toLane="0" via=":5837_3_0" dir="l" state="m"/>
    <connection from="1634#1" to="434#3" fromLane="0" toLane="0" via=":20341_2_0" dir="r" state="m"/>
    <connection from="1634#1" to="-434#2" fromLane="0" toLane="0" via=":20341_3_0" dir="l" state="m"/>
    <connection from="1638#0" to="1743" fromLane="0" toLane="0" via=":23774_0_0" dir="r" state="M"/>
    <connection from="1638#0" to="1638#1" fromLane="0" toLane="0" via=":23774_1_0" dir="s" state="M"/>
    <connection from="1638#1" to="1638#2" fromLane="0" toLane="0" via=":11716_0_0" dir="s" state="M"/>
    <connection from="1638#2" to="-427912" fromLane="0" toLane="0" via=":6224_1_0" dir="s" state="M"/>
    <connection from="1643" to="-1643" fromLane="0" toLane="0" via=":21723_0_0" dir="t" state="M"/>
    <connection from="1645#0" to="2063" fromLane="0" toLane="0" via=":275_4_0" dir="r" state="M"/>
    <connection from="1645#0" to="1645#1" fromLane="0" toLane="0" via=":275_5_0" dir="s" state="M"/>
    <connection from="1645#1" to="545" fromLane="0" toLane="0" via=":25062_4_0" dir="r" state="M"/>
    <connection from="1645#1" to="1645#2" fromLane="0" toLane="0" via=":25062_5_0" dir="s" state="M"/>
    <connection from="1645#2" to="-284" fromLane="0" toLane="0" via=":5975_4_0" dir="r" state="M"/>
    <connection from="1645#2" to="1593" fromLane="0" toLane="0" via=":5975_5_0" dir="s" state="M"/>
    <connection from="1648#0" to="547#0" fromLane="0" toLane="0" via=":15148_2_0" dir="r" state="M"/>
    <connection from="1648#0" to="1648#1" fromLane="0" toLane="0" via=":15148_3_0" dir="s" state="M"/>
    <connection from="1648#1" to="1770" fromLane="0" toLane="0" via=":1353_2_0" dir="r" state="M"/>
    <connection from="1648#1" to="1648#2" fromLane="0" toLane="0" via=":1353_3_0" dir="s" state="M"/>
    <connection from="1648#2" to="1648#3" fromLane="0" toLane="0" via=":6359_0_0" dir="s" state="M"/>
    <connection from="1648#2" to="-732" fromLane="0" toLane="0" via=":6359_1_0" dir="l" state="m"/>
    <connection from="1648#3" to="1648#4" fromLane="0" toLane="0" via=":4403_2_0" dir="r" state="m"/>
    <connection from="1648#3" to="732" fromLane="0" toLane="0" via=":4403_3_0" dir="l" state="m"/>
    <connection from="1648#4" to="4115#0" fromLane="0" toLane="0" via=":24012_2_0" dir="s" state="M"/>
    <connection from="1648#4" to="-2063" fromLane="0" toLane="0" via=":24012_3_0" dir="l" state="m"/>
    <connection from="1653" to="1666#0" fromLane="0" toLane="0" via=":12943_0_0" dir="s" state="M"/>
    <connection from="1656" to="1638#2" fromLane="0" toLane="0" via=":11716_1_0" dir="s" state="m"/>
    <connection from="1663#0" to="1643" fromLane="0" toLane="0" via=":6746_1_0" dir="r" state="M"/>
    <connection from="1666#0" to="4117#2" fromLane="0" toLane="0" via=":347_0_0" dir="l" state="M"/>
    <connection from="1670#0" to="-1770" fromLane="0" toLane="0" via=":20959_4_0" dir="r" state="M"/>
    <connection from="1670#0" to="1670#1" fromLane="0" toLane="0" via=":20959_5_0" dir="s" state="M"/>
    <connection from="1670#1" to="-1670#1" fromLane="0" toLane="0" via=":15020_0_0" dir="t" state="M"/>
    <connection from="1671" to="-1634#0" fromLane="0" toLane="0" via=":14330_4_0" dir="r" state="m"/>
    <connection from="1671" to="1634#1" fromLane="0" toLane="0" via=":14330_5_0" dir="l" state="m"/>
    <connection from="1686" to="1701#1" fromLane="0" toLane="0" via=":3197_4_0" dir="r" state="m"/>
    <connection from="1686" to="-1701#0" fromLane="0" toLane="0" via=":3197_5_0" dir="l" state="m"/>
    <connection from="1687#0" to="1778#2" fromLane="0" toLane="0" via=":11226_9_0" dir="r" state="m"/>
    <connection from="1687#0" to="1687#1" fromLane="0" toLane="0" via=":11226_10_0" dir="s" state="m"/>
    <connection from="1687#0" to="-1778#1" fromLane="0" toLane="0" via=":11226_11_0" dir="l" state="m"/>
    <connection from="1687#1" to="1687#2" fromLane="0" toLane="0" via=":2934_4_0" dir="s" state="M"/>
    <connection from="1687#1" to="1632#0" fromLane="0" toLane="0" via=":2934_5_0" dir="l" state="m"/>
    <connection from="1687#2" to="-1599#1" fromLane="0" toLane="0" via=":16925_4_0" dir="r" state="M"/>
    <connection from="1687#2" to="1687#3" fromLane="0" toLane="0" via=":16925_5_0" dir="s" state="M"/>
    <connection from="1687#3" to="1634#1" fromLane="0" toLane="0" via=":14330_2_0" dir="s" state="M"/>
    <connection from="1687#3" to="-1671" fromLane="0" toLane="0" via=":14330_3_0" dir="l" state="m"/>
    <connection from="1692" to="-2081#1" fromLane="0" toLane="0" via=":25733_4_0" dir="r" state="m"/>
    <connection from="1692" to="2081#2" fromLane="0" toLane="0" via=":25733_5_0" dir="l" state="m"/>
    <connection from="1695" to="2128#3" fromLane="0" toLane="0" via=":3149_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="1701#0" to="-1686" fromLane="0" toLane="0" via=":3197_0_0" dir="r" state="M"/>
    <connection from="1701#0" to="1701#1" fromLane="0" toLane="0" via=":3197_1_0" dir="s" state="M"/>
    <connection from="1701#1" to="1745" fromLane="0" toLane="0" via=":9424_0_0" tl="9424" linkIndex="0" dir="s" state="O"/>
    <connection from="1701#1" to="1645#0" fromLane="0" toLane="0" via=":9424_1_0" tl="9424" linkIndex="1" dir="l" state="o"/>
    <connection from="1718#10" to="-2081#2" fromLane="0" toLane="0" via=":9694_4_0" dir="r" state="M"/>
    <connection from="1718#10" to="1718#11" fromLane="0" toLane="0" via=":9694_5_0" dir="s" state="M"/>
    <connection from="1718#11" to="1590" fromLane="0" toLane="0" via=":1575_0_0" dir="s" state="M"/>
    <connection from="1727#0" to="1727#1" fromLane="0" toLane="0" via=":11375_1_0" dir="s" state="M"/>
    <connection from="1727#1" to="1727#2" fromLane="0" toLane="0" via=":22836_0_0" dir="s" state="M"/>
    <connection from="1727#2" to="1727#4" fromLane="0" toLane="0" via=":4132_0_0" dir="s" state="M"/>
    <connection from="1727#2" to="1778#0" fromLane="0" toLane="0" via=":4132_1_0" dir="l" state="M"/>
    <connection from="1727#4" to="1727#5" fromLane="0" toLane="0" via=":3859_0_0" dir="s" state="M"/>
    <connection from="1727#4" to="-1705" fromLane="0" toLane="0" via=":3859_1_0" dir="l" state="M"/>
    <connection from="1727#5" to="1645#0" fromLane="0" toLane="0" via=":9424_4_0" tl="9424" linkIndex="4" dir="r" state="O"/>
    <connection from="1727#5" to="-1701#2" fromLane="0" toLane="0" via=":9424_5_0" tl="9424" linkIndex="5" dir="R" state="O"/>
    <connection from="1727#5" to="1745" fromLane="0" toLane="0" via=":9424_6_0" tl="9424" linkIndex="6" dir="l" state="o"/>
    <connection from="1743" to="2079#2" fromLane="0" toLane="0" via=":8612_1_0" dir="l" state="m"/>
    <connection from="1745" to="2131#2" fromLane="0" toLane="0" via=":22740_0_0" dir="s" state="M"/>
    <connection from="1745" to="1687#0" fromLane="0" toLane="0" via=":22740_1_0" dir="l" state="M"/>
    <connection from="1770" to="1670#1" fromLane="0" toLane="0" via=":20959_2_0" dir="r" state="m"/>
    <connection from="1770" to="-1670#0" fromLane="0" toLane="0" via=":20959_3_0" dir="l" state="m"/>
    <connection from="1778#0" to="-434#0" fromLane="0" toLane="0" via=":14056_0_0" dir="r" state="M"/>
    <connection from="1778#0" to="1778#1" fromLane="0" toLane="0" via=":14056_1_0" dir="s" state="M"/>
    <connection from="1778#0" to="434#1" fromLane="0" toLane="0" via=":14056_2_0" dir="l" state="m"/>
    <connection from="1778#1" to="-1687#0" fromLane="0" toLane="0" via=":11226_0_0" dir="r" state="M"/>
    <connection from="1778#1" to="1778#2" fromLane="0" toLane="0" via=":11226_1_0" dir="s" state="M"/>
    <connection from="1778#1" to="1687#1" fromLane="0" toLane="0" via=":11226_2_0" dir="l" state="m"/>
    <connection from="1778#2" to="2131#5" fromLane="0" toLane="0" via=":17002_2_0" dir="l" state="m"/>
    <connection from="2063" to="-1648#4" fromLane="0" toLane="0" via=":24012_4_0" dir="r" state="m"/>
    <connection from="2063" to="4115#0" fromLane="0" toLane="0" via=":24012_5_0" dir="l" state="m"/>
    <connection from="2070#0" to="-1626" fromLane="0" toLane="0" via=":cluster_17017_4504_6_0" dir="r" state="m"/>
    <connection from="2070#0" to="2070#4" fromLane="0" toLane="0" via=":cluster_17017_4504_7_0" dir="s" state="m"/>
    <connection from="2070#0" to="995" fromLane="0" toLane="0" via=":cluster_17017_4504_8_0" dir="l" state="m"/>
    <connection from="2070#4" to="1484" fromLane="0" toLane="0" via=":932_6_0" dir="r" state="M"/>
    <connection from="2070#4" to="2070#5" fromLane="0" toLane="0" via=":932_7_0" dir="s" state="M"/>
    <connection from="2070#4" to="-1600#3" fromLane="0" toLane="0" via=":932_8_0" dir="l" state="m"/>
    <connection from="2070#5" to="-1609#5" fromLane="0" toLane="0" via=":cluster_15970_16747_6_0" dir="r" state="m"/>
    <connection from="2070#5" to="-1456#1" fromLane="0" toLane="0" via=":cluster_15970_16747_7_0" dir="s" state="m"/>
    <connection from="2070#5" to="1478" fromLane="0" toLane="0" via=":cluster_15970_16747_8_0" dir="l" state="m"/>
    <connection from="2071" to="-427919#1" fromLane="0" toLane="0" via=":15335_2_0" tl="15335" linkIndex="2" dir="r" state="o"/>
    <connection from="2078#0" to="2078#1" fromLane="0" toLane="0" via=":13480_0_0" dir="s" state="M"/>
    <connection from="2078#0" to="1656" fromLane="0" toLane="0" via=":13480_1_0" dir="l" state="M"/>
    <connection from="2078#1" to="-1718#11" fromLane="0" toLane="0" via=":1575_1_0" dir="s" state="M"/>
    <connection from="2079#0" to="2079#2" fromLane="0" toLane="0" via=":8612_0_0" dir="s" state="M"/>
    <connection from="2081#0" to="2081#2" fromLane="0" toLane="0" via=":25733_2_0" dir="s" state="M"/>
    <connection from="2081#0" to="-1692" fromLane="0" toLane="0" via=":25733_3_0" dir="l" state="m"/>
    <connection from="2081#2" to="1718#11" fromLane="0" toLane="0" via=":9694_2_0" dir="r" state="m"/>
    <connection from="2081#2" to="-1718#10" fromLane="0" toLane="0" via=":9694_3_0" dir="l" state="m"/>
    <connection from="2087#0" to="-1427#0" fromLane="0" toLane="0" via=":21620_2_0" dir="r" state="m"/>
    <connection from="2087#0" to="1427#1" fromLane="0" toLane="0" via=":21620_3_0" dir="l" state="m"/>
    <connection from="2128#1" to="2128#2" fromLane="0" toLane="0" via=":11382_0_0" dir="s" state="M"/>
    <connection from="2128#2" to="2128#3" fromLane="0" toLane="0" via=":3149_0_0" dir="s" state="M"/>
    <connection from="2128#5" to="1621" fromLane="0" toLane="0" via=":5851_0_0" dir="r" state="M"/>
    <connection from="2128#5" to="2128#1" fromLane="0" toLane="0" via=":5851_1_0" dir="s" state="M"/>
    <connection from="2131#10" to="2128#2" fromLane="0" toLane="0" via=":11382_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="2131#2" to="726" fromLane="0" toLane="0" via=":23580_0_0" dir="r" state="M"/>
    <connection from="2131#2" to="2131#3" fromLane="0" toLane="0" via=":23580_1_0" dir="s" state="M"/>
    <connection from="2131#3" to="-731#1" fromLane="0" toLane="0" via=":23975_0_0" dir="r" state="M"/>
    <connection from="2131#3" to="2131#4" fromLane="0" toLane="0" via=":23975_1_0" dir="s" state="M"/>
    <connection from="2131#4" to="2131#5" fromLane="0" toLane="0" via=":17002_0_0" dir="s" state="M"/>
    <connection from="2131#4" to="-1778#2" fromLane="0" toLane="0" via=":17002_1_0" dir="l" state="M"/>
    <connection from="2131#5" to="2131#7" fromLane="0" toLane="0" via=":23636_1_0" dir="s" state="M"/>
    <connection from="2131#5" to="1599#0" fromLane="0" toLane="0" via=":23636_2_0" dir="l" state="M"/>
    <connection from="2131#7" to="-1760#1" fromLane="0" toLane="0" via=":cluster_12076_9428_3_0" dir="r" state="M"/>
    <connection from="2131#7" to="2131#10" fromLane="0" toLane="0" via=":cluster_12076_9428_4_0" dir="s" state="M"/>
    <connection from="2131#7" to="-2816#2" fromLane="0" toLane="0" via=":cluster_12076_9428_5_0" dir="l" state="M"/>
    <connection from="2181" to="1727#2" fromLane="0" toLane="0" via=":22836_1_0" dir="s" state="m"/>
    <connection from="2326" to="-4131#3" fromLane="0" toLane="0" via=":24569_4_0" dir="r" state="M"/>
    <connection from="2326" to="2329" fromLane="0" toLane="0" via=":24569_5_0" dir="s" state="M"/>
    <connection from="2327" to="1470#2" fromLane="0" toLane="0" via=":4731_1_0" dir="s" state="M"/>
    <connection from="2327" to="1443#0" fromLane="0" toLane="0" via=":4731_2_0" dir="l" state="M"/>
    <connection from="2329" to="1463#0" fromLane="0" toLane="0" via=":23923_2_0" dir="r" state="M"/>
    <connection from="2329" to="2327" fromLane="0" toLane="0" via=":23923_3_0" dir="s" state="m"/>
    <connection from="2816#1" to="-1760#1" fromLane="0" toLane="0" via=":cluster_12076_9428_0_0" dir="s" state="m"/>
    <connection from="2816#1" to="2131#10" fromLane="0" toLane="0" via=":cluster_12076_9428_1_0" dir="l" state="m"/>
    <connection from="284" to="1593" fromLane="0" toLane="0" via=":5975_2_0" dir="r" state="m"/>
    <connection from="284" to="-1645#2" fromLane="0" toLane="0" via=":5975_3_0" dir="l" state="m"/>
    <connection from="2961#0" to="-2968#8" fromLane="0" toLane="0" via=":13692_1_0" dir="r" state="M"/>
    <connection from="2968#0" to="1436" fromLane="0" toLane="0" via=":cluster_1364_5551_6_0" dir="r" state="M"/>
    <connection from="2968#0" to="2968#4" fromLane="0" toLane="0" via=":cluster_1364_5551_7_0" dir="s" state="M"/>
    <connection from="2968#0" to="-3605#9" fromLane="0" toLane="0" via=":cluster_1364_5551_8_0" dir="l" state="m"/>
    <connection from="2968#4" to="2320#0" fromLane="0" toLane="0" via=":11912_4_0" dir="r" state="M"/>
    <connection from="2968#4" to="2968#5" fromLane="0" toLane="0" via=":11912_5_0" dir="s" state="M"/>
    <connection from="2968#5" to="-2961#1" fromLane="0" toLane="0" via=":13692_0_0" dir="l" state="M"/>
    <connection from="3535" to="1303#2" fromLane="0" toLane="0" via=":14809_0_0" dir="r" state="m"/>
    <connection from="3547" to="-3605#6" fromLane="0" toLane="0" via=":21434_9_0" dir="r" state="m"/>
    <connection from="3547" to="-3625#5" fromLane="0" toLane="0" via=":21434_10_0" dir="s" state="m"/>
    <connection from="3547" to="3605#7" fromLane="0" toLane="0" via=":21434_11_0" dir="l" state="m"/>
    <connection from="3579#0" to="3586#0" fromLane="0" toLane="0" via=":13525_1_0" dir="l" state="m"/>
    <connection from="3586#0" to="2071" fromLane="0" toLane="0" via=":14365_1_0" dir="r" state="M"/>
    <connection from="3586#0" to="1402" fromLane="0" toLane="0" via=":14365_2_0" dir="s" state="M"/>
    <connection from="3598" to="-3598" fromLane="0" toLane="0" via=":16376_0_0" dir="t" state="M"/>
    <connection from="3605#3" to="3605#5" fromLane="0" toLane="0" via=":2308_4_0" dir="s" state="M"/>
    <connection from="3605#3" to="3547" fromLane="0" toLane="0" via=":2308_5_0" dir="l" state="m"/>
    <connection from="3605#5" to="-3625#5" fromLane="0" toLane="0" via=":21434_6_0" dir="r" state="M"/>
    <connection from="3605#5" to="3605#7" fromLane="0" toLane="0" via=":21434_7_0" dir="s" state="M"/>
    <connection from="3605#5" to="-3600" fromLane="0" toLane="0" via=":21434_8_0" dir="l" state="m"/>
    <connection from="3605#7" to="3605#9" fromLane="0" toLane="0" via=":11683_2_0" dir="s" state="M"/>
    <connection from="3605#7" to="1441" fromLane="0" toLane="0" via=":11683_3_0" dir="l" state="m"/>
    <connection from="3605#9" to="-2968#2" fromLane="0" toLane="0" via=":cluster_1364_5551_9_0" dir="r" state="m"/>
    <connection from="3605#9" to="1436" fromLane="0" toLane="0" via=":cluster_1364_5551_10_0" dir="s" state="m"/>
    <connection from="3605#9" to="2968#4" fromLane="0" toLane="0" via=":cluster_1364_5551_11_0" dir="l" state="m"/>
    <connection from="3616#0" to="3616#9" fromLane="0" toLane="0" via=":14435_0_0" dir="s" state="M"/>
    <connection from="3616#0" to="4334#0" fromLane="0" toLane="0" via=":14435_1_0" dir="l" state="m"/>
    <connection from="3616#14" to="4135" fromLane="0" toLane="0" via=":3328_0_0" dir="s" state="M"/>
    <connection from="3616#14" to="2326" fromLane="0" toLane="0" via=":3328_1_0" dir="L" state="M"/>
    <connection from="3616#9" to="3625#0" fromLane="0" toLane="0" via=":14222_0_0" dir="r" state="M"/>
    <connection from="3616#9" to="3616#14" fromLane="0" toLane="0" via=":14222_1_0" dir="s" state="M"/>
    <connection from="3621#0" to="1414" fromLane="0" toLane="0" via=":24688_4_0" dir="r" state="M"/>
    <connection from="3621#0" to="1450" fromLane="0" toLane="0" via=":24688_5_0" dir="s" state="M"/>
    <connection from="3625#0" to="1416#0" fromLane="0" toLane="0" via=":5889_2_0" dir="r" state="M"/>
    <connection from="3625#0" to="3625#1" fromLane="0" toLane="0" via=":5889_3_0" dir="s" state="M"/>
    <connection from="3625#1" to="2968#0" fromLane="0" toLane="0" via=":16117_0_0" dir="r" state="M"/>
    <connection from="3625#1" to="3625#2" fromLane="0" toLane="0" via=":16117_1_0" dir="s" state="M"/>
    <connection from="3625#2" to="3625#4" fromLane="0" toLane="0" via=":18739_2_0" dir="r" state="M"/>
    <connection from="3625#2" to="1439" fromLane="0" toLane="0" via=":18739_3_0" dir="l" state="m"/>
    <connection from="3625#4" to="3605#7" fromLane="0" toLane="0" via=":21434_3_0" dir="r" state="m"/>
    <connection from="3625#4" to="-3600" fromLane="0" toLane="0" via=":21434_4_0" dir="s" state="m"/>
    <connection from="3625#4" to="-3605#6" fromLane="0" toLane="0" via=":21434_5_0" dir="l" state="m"/>
    <connection from="3635" to="-3635" fromLane="0" toLane="0" via=":20360_0_0" dir="t" state="M"/>
    <connection from="3720#0" to="735#1" fromLane="0" toLane="0" via=":6142_1_0" dir="r" state="M"/>
    <connection from="4115#0" to="4115#1" fromLane="0" toLane="0" via=":11793_2_0" dir="s" state="M"/>
    <connection from="4115#0" to="-545" fromLane="0" toLane="0" via=":11793_3_0" dir="l" state="m"/>
    <connection from="4115#1" to="4115#2" fromLane="0" toLane="0" via=":5138_2_0" dir="s" state="M"/>
    <connection from="4115#1" to="284" fromLane="0" toLane="0" via=":5138_3_0" dir="l" state="m"/>
    <connection from="4115#2" to="4121" fromLane="0" toLane="0" via=":4811_4_0" dir="r" state="M"/>
    <connection from="4115#2" to="4124" fromLane="0" toLane="0" via=":4811_5_0" dir="s" state="M"/>
    <connection from="4117#2" to="2131#10" fromLane="0" toLane="0" via=":cluster_12076_9428_2_0" dir="r" state="m"/>
    <connection from="4121" to="-4121" fromLane="0" toLane="0" via=":7488_0_0" dir="t" state="M"/>
    <connection from="4124" to="-4124" fromLane="0" toLane="0" via=":7882_0_0" dir="t" state="M"/>
    <connection from="4129" to="-547#1" fromLane="0" toLane="0" via=":26127_4_0" dir="r" state="m"/>
    <connection from="4129" to="429#0" fromLane="0" toLane="0" via=":26127_5_0" dir="l" state="m"/>
    <connection from="4131#0" to="4131#1" fromLane="0" toLane="0" via=":24760_2_0" dir="r" state="m"/>
    <connection from="4131#0" to="3598" fromLane="0" toLane="0" via=":24760_3_0" dir="l" state="m"/>
    <connection from="4131#1" to="4131#3" fromLane="0" toLane="0" via=":7138_2_0" dir="s" state="M"/>
    <connection from="4131#1" to="-4135" fromLane="0" toLane="0" via=":7138_3_0" dir="l" state="m"/>
    <connection from="4131#3" to="2329" fromLane="0" toLane="0" via=":24569_2_0" dir="s" state="m"/>
    <connection from="4131#3" to="-2326" fromLane="0" toLane="0" via=":24569_3_0" dir="l" state="m"/>
    <connection from="4135" to="-4131#2" fromLane="0" toLane="0" via=":7138_4_0" dir="r" state="m"/>
    <connection from="4135" to="4131#3" fromLane="0" toLane="0" via=":7138_5_0" dir="l" state="m"/>
    <connection from="423" to="-423" fromLane="0" toLane="0" via=":6447_0_0" dir="t" state="M"/>
    <connection from="425" to="-1609#0" fromLane="0" toLane="0" via=":cluster_23464_7796_6_0" dir="r" state="m"/>
    <connection from="425" to="-1376#2" fromLane="0" toLane="0" via=":cluster_23464_7796_7_0" dir="s" state="m"/>
    <connection from="425" to="1609#2" fromLane="0" toLane="0" via=":cluster_23464_7796_8_0" dir="l" state="m"/>
    <connection from="429#0" to="429#1" fromLane="0" toLane="0" via=":20676_4_0" dir="s" state="M"/>
    <connection from="429#0" to="423" fromLane="0" toLane="0" via=":20676_5_0" dir="l" state="m"/>
    <connection from="429#1" to="-429#1" fromLane="0" toLane="0" via=":25170_0_0" dir="t" state="M"/>
    <connection from="4334#0" to="4335" fromLane="0" toLane="0" via=":146_0_0" dir="t" state="M"/>
    <connection from="4335" to="-3616#8" fromLane="0" toLane="0" via=":14435_2_0" dir="r" state="m"/>
    <connection from="4335" to="3616#9" fromLane="0" toLane="0" via=":14435_3_0" dir="l" state="m"/>
    <connection from="434#1" to="-1632#1" fromLane="0" toLane="0" via=":5837_4_0" dir="r" state="M"/>
    <connection from="434#1" to="434#2" fromLane="0" toLane="0" via=":5837_5_0" dir="s" state="M"/>
    <connection from="434#2" to="-1634#1" fromLane="0" toLane="0" via=":20341_4_0" dir="r" state="M"/>
    <connection from="434#2" to="434#3" fromLane="0" toLane="0" via=":20341_5_0" dir="s" state="M"/>
    <connection from="434#3" to="-434#3" fromLane="0" toLane="0" via=":21223_0_0" dir="t" state="M"/>
    <connection from="438" to="1727#1" fromLane="0" toLane="0" via=":11375_0_0" dir="s" state="m"/>
    <connection from="545" to="-4115#0" fromLane="0" toLane="0" via=":11793_4_0" dir="r" state="m"/>
    <connection from="545" to="4115#1" fromLane="0" toLane="0" via=":11793_5_0" dir="l" state="m"/>
    <connection from="547#0" to="547#1" fromLane="0" toLane="0" via=":12461_3_0" dir="s" state="M"/>
    <connection from="547#1" to="429#0" fromLane="0" toLane="0" via=":26127_2_0" dir="s" state="M"/>
    <connection from="547#1" to="-4129" fromLane="0" toLane="0" via=":26127_3_0" dir="l" state="m"/>
    <connection from="726" to="-731#0" fromLane="0" toLane="0" via=":-107208_2_0" dir="r" state="m"/>
    <connection from="726" to="731#1" fromLane="0" toLane="0" via=":-107208_3_0" dir="l" state="m"/>
    <connection from="731#0" to="731#1" fromLane="0" toLane="0" via=":-107208_0_0" dir="s" state="M"/>
    <connection from="731#0" to="-726" fromLane="0" toLane="0" via=":-107208_1_0" dir="l" state="m"/>
    <connection from="731#1" to="2131#4" fromLane="0" toLane="0" via=":23975_2_0" dir="r" state="m"/>
    <connection from="732" to="-1648#2" fromLane="0" toLane="0" via=":6359_2_0" dir="r" state="m"/>
    <connection from="732" to="1648#3" fromLane="0" toLane="0" via=":6359_3_0" dir="l" state="m"/>
    <connection from="735#0" to="735#1" fromLane="0" toLane="0" via=":6142_0_0" dir="l" state="m"/>
    <connection from="735#1" to="2078#0" fromLane="0" toLane="0" via=":7355_0_0" dir="r" state="M"/>
    <connection from="756#0" to="-756#1" fromLane="0" toLane="0" via=":5817_0_0" dir="t" state="M"/>
    <connection from="785#0" to="1451" fromLane="0" toLane="0" via=":5963_2_0" dir="s" state="M"/>
    <connection from="785#0" to="785#1" fromLane="0" toLane="0" via=":5963_3_0" dir="L" state="m"/>
    <connection from="785#1" to="-1449" fromLane="0" toLane="0" via=":15875_2_0" dir="r" state="M"/>
    <connection from="785#1" to="785#2" fromLane="0" toLane="0" via=":15875_3_0" dir="s" state="M"/>
    <connection from="785#2" to="1448" fromLane="0" toLane="0" via=":cluster_12458_18735_3_0" dir="r" state="M"/>
    <connection from="785#2" to="785#5" fromLane="0" toLane="0" via=":cluster_12458_18735_4_0" dir="s" state="M"/>
    <connection from="785#2" to="-1476" fromLane="0" toLane="0" via=":cluster_12458_18735_5_0" dir="l" state="m"/>
    <connection from="785#5" to="1443#2" fromLane="0" toLane="0" via=":9337_2_0" dir="r" state="m"/>
    <connection from="785#5" to="-1443#1" fromLane="0" toLane="0" via=":9337_3_0" dir="l" state="m"/>
    <connection from="910#6" to="1321" fromLane="0" toLane="0" via=":24207_0_0" dir="r" state="m"/>
    <connection from="910#6" to="1319#4" fromLane="0" toLane="0" via=":24207_1_0" dir="s" state="m" visibility="9.00"/>
    <connection from="933" to="1303#0" fromLane="0" toLane="0" via=":7021_0_0" dir="s" state="M"/>
    <connection from="933" to="1419" fromLane="0" toLane="0" via=":7021_1_0" dir="l" state="M"/>
    <connection from="995" to="1600#3" fromLane="0" toLane="0" via=":21592_2_0" dir="r" state="m"/>
    <connection from="995" to="-1600#2" fromLane="0" toLane="0" via=":21592_3_0" dir="l" state="m"/>

    <connection from=":-107208_0" to="731#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":-107208_1" to="-726" fromLane="0" toLane="0" via=":-107208_6_0" dir="l" state="m"/>
    <connection from=":-107208_6" to="-726" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":-107208_2" to="-731#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":-107208_3" to="731#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":-107208_4" to="-726" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":-107208_5" to="-731#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1046_0" to="-1453#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1046_1" to="1457" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10562_0" to="-1451" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":10806_0" to="1392#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10806_1" to="1388#0" fromLane="0" toLane="0" via=":10806_6_0" dir="l" state="m"/>
    <connection from=":10806_6" to="1388#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10806_2" to="-1392#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10806_3" to="1392#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10806_4" to="1388#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10806_5" to="-1392#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10889_0" to="1334" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":11071_0" to="-1325#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11071_1" to="1313#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11071_2" to="-1313#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11071_3" to="-1392#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11071_4" to="-1325#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11071_5" to="1313#0" fromLane="0" toLane="0" via=":11071_12_0" dir="l" state="m"/>
    <connection from=":11071_12" to="1313#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11071_6" to="-1313#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11071_7" to="-1392#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11071_8" to="-1325#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11071_9" to="1313#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11071_10" to="-1313#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11071_11" to="-1392#5" fromLane="0" toLane="0" via=":11071_13_0" dir="l" state="m"/>
    <connection from=":11071_13" to="-1392#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11131_0" to="1588" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11131_1" to="--427879" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11131_2" to="1601" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11131_3" to="1588" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11141_0" to="-427919#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11141_1" to="-427920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11141_2" to="-427919#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11178_0" to="-1463#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11178_1" to="1463#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11178_2" to="-1463#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11178_3" to="1463#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11226_0" to="-1687#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11226_1" to="1778#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11226_2" to="1687#1" fromLane="0" toLane="0" via=":11226_12_0" dir="l" state="m"/>
    <connection from=":11226_12" to="1687#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11226_3" to="-1778#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11226_4" to="-1687#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11226_5" to="1778#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11226_6" to="1687#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11226_7" to="-1778#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11226_8" to="-1687#0" fromLane="0" toLane="0" via=":11226_13_0" dir="l" state="m"/>
    <connection from=":11226_13" to="-1687#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11226_9" to="1778#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11226_10" to="1687#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11226_11" to="-1778#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11281_0" to="1456#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11281_1" to="-1427#2" fromLane="0" toLane="0" via=":11281_6_0" dir="l" state="m"/>
    <connection from=":11281_6" to="-1427#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11281_2" to="-1456#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11281_3" to="1456#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11281_4" to="-1427#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11281_5" to="-1456#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11375_0" to="1727#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11375_1" to="1727#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11382_0" to="2128#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11382_1" to="2128#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11399_0" to="1425" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":11683_0" to="1441" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11683_1" to="-3605#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11683_2" to="3605#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11683_3" to="1441" fromLane="0" toLane="0" via=":11683_6_0" dir="l" state="m"/>
    <connection from=":11683_6" to="1441" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11683_4" to="-3605#8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11683_5" to="3605#9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11716_0" to="1638#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11716_1" to="1638#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11793_0" to="-545" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11793_1" to="-4115#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11793_2" to="4115#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11793_3" to="-545" fromLane="0" toLane="0" via=":11793_6_0" dir="l" state="m"/>
    <connection from=":11793_6" to="-545" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11793_4" to="-4115#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11793_5" to="4115#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11807_0" to="-1419" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":11912_0" to="-2968#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11912_1" to="2320#0" fromLane="0" toLane="0" via=":11912_6_0" dir="l" state="m"/>
    <connection from=":11912_6" to="2320#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11912_2" to="2968#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11912_3" to="-2968#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11912_4" to="2320#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11912_5" to="2968#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12461_0" to="-547#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12461_1" to="547#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12461_2" to="-547#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12461_3" to="547#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12943_0" to="1666#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12943_1" to="1666#0" fromLane="0" toLane="0" via=":12943_2_0" dir="t" state="m"/>
    <connection from=":12943_2" to="1666#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":12952_0" to="1392#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12952_1" to="-1392#2" fromLane="0" toLane="0" via=":12952_6_0" dir="l" state="m"/>
    <connection from=":12952_6" to="-1392#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12952_2" to="1328#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12952_3" to="1392#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12952_4" to="-1392#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12952_5" to="1328#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13018_0" to="-427880#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13018_1" to="1682" fromLane="0" toLane="0" via=":13018_4_0" dir="l" state="m"/>
    <connection from=":13018_4" to="1682" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13018_2" to="1682" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13018_3" to="-1601" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13054_0" to="-1625" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13054_1" to="-1600#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13054_2" to="1600#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13054_3" to="-1625" fromLane="0" toLane="0" via=":13054_6_0" dir="l" state="m"/>
    <connection from=":13054_6" to="-1625" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13054_4" to="-1600#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13054_5" to="1600#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13180_0" to="-1593" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":13396_0" to="1329" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13396_1" to="1481" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":13396_2" to="-1345#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13396_3" to="-1346#2" fromLane="0" toLane="0" via=":13396_16_0" dir="l" state="m"/>
    <connection from=":13396_16" to="-1346#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13396_4" to="1345#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13396_5" to="1329" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":13396_6" to="1481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13396_7" to="-1345#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13396_8" to="-1346#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13396_9" to="1345#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13396_10" to="1329" fromLane="0" toLane="0" via=":13396_17_0" dir="L" state="m"/>
    <connection from=":13396_17" to="1329" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":13396_11" to="1481" fromLane="0" toLane="0" via=":13396_18_0" dir="l" state="m"/>
    <connection from=":13396_18" to="1481" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13396_12" to="1481" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13396_13" to="-1345#3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":13396_14" to="-1346#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13396_15" to="1345#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13441_0" to="-1453#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13441_1" to="1453#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13441_2" to="-1453#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13441_3" to="1453#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13445_0" to="1319#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13445_1" to="1319#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13459_0" to="1458" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13459_1" to="1459#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13480_0" to="2078#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13480_1" to="1656" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13499_0" to="3552#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13499_1" to="-3552#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13499_2" to="4131#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13499_3" to="3552#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13499_4" to="-3552#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13499_5" to="4131#0" fromLane="0" toLane="0" via=":13499_6_0" dir="l" state="m"/>
    <connection from=":13499_6" to="4131#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13525_0" to="3586#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13525_1" to="3586#0" fromLane="0" toLane="0" via=":13525_2_0" dir="l" state="m"/>
    <connection from=":13525_2" to="3586#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1353_0" to="1648#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1353_1" to="-1648#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1353_2" to="1770" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1353_3" to="1648#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1353_4" to="-1648#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1353_5" to="1770" fromLane="0" toLane="0" via=":1353_6_0" dir="l" state="m"/>
    <connection from=":1353_6" to="1770" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13692_0" to="-2961#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13692_1" to="-2968#8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_0" to="1362#0" fromLane="0" toLane="0" via=":14_2_0" dir="t" state="m"/>
    <connection from=":14_2" to="1362#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":14_1" to="1362#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14035_0" to="-1438" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":14056_0" to="-434#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14056_1" to="1778#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14056_2" to="434#1" fromLane="0" toLane="0" via=":14056_12_0" dir="l" state="m"/>
    <connection from=":14056_12" to="434#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14056_3" to="-1778#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14056_4" to="-434#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14056_5" to="1778#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14056_6" to="434#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14056_7" to="-1778#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14056_8" to="-434#0" fromLane="0" toLane="0" via=":14056_13_0" dir="l" state="m"/>
    <connection from=":14056_13" to="-434#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14056_9" to="1778#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14056_10" to="434#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14056_11" to="-1778#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14222_0" to="3625#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14222_1" to="3616#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14222_2" to="-3616#13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14222_3" to="3625#0" fromLane="0" toLane="0" via=":14222_6_0" dir="l" state="m"/>
    <connection from=":14222_6" to="3625#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14222_4" to="3616#14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14222_5" to="-3616#13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14330_0" to="-1671" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14330_1" to="-1634#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14330_2" to="1634#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14330_3" to="-1671" fromLane="0" toLane="0" via=":14330_6_0" dir="l" state="m"/>
    <connection from=":14330_6" to="-1671" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14330_4" to="-1634#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14330_5" to="1634#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14365_0" to="1402" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14365_1" to="2071" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14365_2" to="1402" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14435_0" to="3616#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14435_1" to="4334#0" fromLane="0" toLane="0" via=":14435_6_0" dir="l" state="m"/>
    <connection from=":14435_6" to="4334#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14435_2" to="-3616#8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14435_3" to="3616#9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14435_4" to="4334#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14435_5" to="-3616#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":146_0" to="4335" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":14809_0" to="1303#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14809_1" to="-3542" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14809_2" to="1303#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15020_0" to="-1670#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":15148_0" to="1648#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15148_1" to="-1648#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15148_2" to="547#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15148_3" to="1648#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15148_4" to="-1648#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15148_5" to="547#0" fromLane="0" toLane="0" via=":15148_6_0" dir="l" state="m"/>
    <connection from=":15148_6" to="547#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15257_0" to="-1382#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15257_1" to="1338#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15257_2" to="-1338#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15257_3" to="-1382#1" fromLane="0" toLane="0" via=":15257_6_0" dir="l" state="m"/>
    <connection from=":15257_6" to="-1382#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15257_4" to="1338#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15257_5" to="-1338#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15335_0" to="-1420" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15335_1" to="-427919#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15335_2" to="-427919#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1575_0" to="1590" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1575_1" to="-1718#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15780_0" to="-1424#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15780_1" to="-1448" fromLane="0" toLane="0" via=":15780_6_0" dir="l" state="m"/>
    <connection from=":15780_6" to="-1448" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15780_2" to="1424#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15780_3" to="-1424#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15780_4" to="-1448" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15780_5" to="1424#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15875_0" to="785#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15875_1" to="-785#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15875_2" to="-1449" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15875_3" to="785#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15875_4" to="-785#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15875_5" to="-1449" fromLane="0" toLane="0" via=":15875_6_0" dir="l" state="m"/>
    <connection from=":15875_6" to="-1449" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16117_0" to="2968#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16117_1" to="3625#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16117_2" to="-3625#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16117_3" to="2968#0" fromLane="0" toLane="0" via=":16117_6_0" dir="l" state="m"/>
    <connection from=":16117_6" to="2968#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16117_4" to="3625#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16117_5" to="-3625#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16315_0" to="-1478" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16376_0" to="-3598" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16504_0" to="-1342" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16925_0" to="-1687#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16925_1" to="-1599#1" fromLane="0" toLane="0" via=":16925_6_0" dir="l" state="m"/>
    <connection from=":16925_6" to="-1599#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16925_2" to="1687#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16925_3" to="-1687#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16925_4" to="-1599#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16925_5" to="1687#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17002_0" to="2131#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17002_1" to="-1778#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17002_2" to="2131#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17065_0" to="2070#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":17518_0" to="735#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17615_0" to="3535" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17615_1" to="-1305#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17615_2" to="1305#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17615_3" to="3535" fromLane="0" toLane="0" via=":17615_6_0" dir="l" state="m"/>
    <connection from=":17615_6" to="3535" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17615_4" to="-1305#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17615_5" to="1305#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17787_0" to="1686" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":18516_0" to="1346#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18516_1" to="-1346#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18516_2" to="1342" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18516_3" to="1346#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18516_4" to="-1346#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18516_5" to="1342" fromLane="0" toLane="0" via=":18516_6_0" dir="l" state="m"/>
    <connection from=":18516_6" to="1342" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18700_0" to="3605#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18700_1" to="1438" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18739_0" to="1439" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18739_1" to="-3625#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18739_2" to="3625#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18739_3" to="1439" fromLane="0" toLane="0" via=":18739_6_0" dir="l" state="m"/>
    <connection from=":18739_6" to="1439" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18739_4" to="-3625#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18739_5" to="3625#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18850_0" to="3621#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1917_0" to="-1632#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1917_1" to="1671" fromLane="0" toLane="0" via=":1917_6_0" dir="l" state="m"/>
    <connection from=":1917_6" to="1671" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1917_2" to="1632#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1917_3" to="-1632#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1917_4" to="1671" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1917_5" to="1632#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19265_0" to="1482" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19265_1" to="-1463#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19265_2" to="1467#0" fromLane="0" toLane="0" via=":19265_9_0" dir="l" state="m"/>
    <connection from=":19265_9" to="1467#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19265_3" to="1463#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19265_4" to="1482" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19265_5" to="-1463#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19265_6" to="1467#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19265_7" to="1463#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19265_8" to="1482" fromLane="0" toLane="0" via=":19265_10_0" dir="l" state="m"/>
    <connection from=":19265_10" to="1482" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19418_0" to="-1463#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19418_1" to="-1453#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19418_2" to="1625" fromLane="0" toLane="0" via=":19418_12_0" dir="l" state="m"/>
    <connection from=":19418_12" to="1625" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19418_3" to="1453#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19418_4" to="-1463#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19418_5" to="-1453#2" fromLane="0" toLane="0" via=":19418_13_0" dir="l" state="m"/>
    <connection from=":19418_13" to="-1453#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19418_6" to="1625" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19418_7" to="1453#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19418_8" to="-1463#3" fromLane="0" toLane="0" via=":19418_14_0" dir="l" state="m"/>
    <connection from=":19418_14" to="-1463#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19418_9" to="-1453#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19418_10" to="1625" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19418_11" to="1453#3" fromLane="0" toLane="0" via=":19418_15_0" dir="l" state="m"/>
    <connection from=":19418_15" to="1453#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19637_0" to="-1436" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":19808_0" to="-1388#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":19837_0" to="1363#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19837_1" to="1319#0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":19837_2" to="1392#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19837_3" to="1363#4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":19837_4" to="1319#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20341_0" to="-434#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20341_1" to="-1634#1" fromLane="0" toLane="0" via=":20341_6_0" dir="l" state="m"/>
    <connection from=":20341_6" to="-1634#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20341_2" to="434#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20341_3" to="-434#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20341_4" to="-1634#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20341_5" to="434#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20360_0" to="-3635" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":20676_0" to="-429#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20676_1" to="429#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20676_2" to="423" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20676_3" to="-429#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20676_4" to="429#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20676_5" to="423" fromLane="0" toLane="0" via=":20676_6_0" dir="l" state="m"/>
    <connection from=":20676_6" to="423" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2082_0" to="4129" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":20827_0" to="-1416#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":20835_0" to="933" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20835_1" to="-1425" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20835_2" to="933" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20957_0" to="1473" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":20959_0" to="-1670#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20959_1" to="-1770" fromLane="0" toLane="0" via=":20959_6_0" dir="l" state="m"/>
    <connection from=":20959_6" to="-1770" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20959_2" to="1670#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20959_3" to="-1670#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20959_4" to="-1770" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20959_5" to="1670#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21139_0" to="1363#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21139_1" to="1363#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21223_0" to="-434#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":21293_0" to="1382#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":21434_0" to="-3600" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21434_1" to="-3605#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21434_2" to="-3625#5" fromLane="0" toLane="0" via=":21434_12_0" dir="l" state="m"/>
    <connection from=":21434_12" to="-3625#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21434_3" to="3605#7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21434_4" to="-3600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21434_5" to="-3605#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21434_6" to="-3625#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21434_7" to="3605#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21434_8" to="-3600" fromLane="0" toLane="0" via=":21434_13_0" dir="l" state="m"/>
    <connection from=":21434_13" to="-3600" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21434_9" to="-3605#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21434_10" to="-3625#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21434_11" to="3605#7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21586_0" to="1326#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21586_1" to="1373" fromLane="0" toLane="0" via=":21586_6_0" dir="l" state="m"/>
    <connection from=":21586_6" to="1373" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21586_2" to="-1326#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21586_3" to="1326#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21586_4" to="1373" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":21586_5" to="-1326#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21592_0" to="-1600#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21592_1" to="-995" fromLane="0" toLane="0" via=":21592_6_0" dir="l" state="m"/>
    <connection from=":21592_6" to="-995" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21592_2" to="1600#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21592_3" to="-1600#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21592_4" to="-995" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21592_5" to="1600#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21620_0" to="1427#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21620_1" to="-2087#2" fromLane="0" toLane="0" via=":21620_6_0" dir="l" state="m"/>
    <connection from=":21620_6" to="-2087#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21620_2" to="-1427#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21620_3" to="1427#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21620_4" to="-2087#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21620_5" to="-1427#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21723_0" to="-1643" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":21911_0" to="1474#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21911_1" to="1474#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21911_2" to="-1473" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22465_0" to="-1450" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":22601_0" to="3720#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22734_0" to="1474#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22734_1" to="1476" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22734_2" to="1474#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22740_0" to="2131#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22740_1" to="1687#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22740_2" to="2131#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22836_0" to="1727#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22836_1" to="1727#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2308_0" to="-3605#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2308_1" to="3605#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2308_2" to="3547" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2308_3" to="-3605#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2308_4" to="3605#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2308_5" to="3547" fromLane="0" toLane="0" via=":2308_6_0" dir="l" state="m"/>
    <connection from=":2308_6" to="3547" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23097_0" to="1692" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23097_1" to="1718#10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23413_0" to="2087#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23413_1" to="1376#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23413_2" to="-1376#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23413_3" to="2087#0" fromLane="0" toLane="0" via=":23413_6_0" dir="l" state="m"/>
    <connection from=":23413_6" to="2087#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23413_4" to="1376#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23413_5" to="-1376#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2353_0" to="-1414" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2353_1" to="1307#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2353_2" to="1307#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23580_0" to="726" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23580_1" to="2131#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23580_2" to="2131#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23587_0" to="-1446#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":23636_0" to="2131#7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23636_1" to="2131#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23636_2" to="1599#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23774_0" to="1743" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23774_1" to="1638#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23923_0" to="2327" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23923_1" to="-2329" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23923_2" to="1463#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23923_3" to="2327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23975_0" to="-731#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23975_1" to="2131#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23975_2" to="2131#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24012_0" to="-2063" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24012_1" to="-1648#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24012_2" to="4115#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24012_3" to="-2063" fromLane="0" toLane="0" via=":24012_6_0" dir="l" state="m"/>
    <connection from=":24012_6" to="-2063" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24012_4" to="-1648#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24012_5" to="4115#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24207_0" to="1321" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24207_1" to="1319#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24207_2" to="1321" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":24207_3" to="1319#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24569_0" to="-2326" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24569_1" to="-4131#3" fromLane="0" toLane="0" via=":24569_6_0" dir="L" state="m"/>
    <connection from=":24569_6" to="-4131#3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":24569_2" to="2329" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24569_3" to="-2326" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24569_4" to="-4131#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24569_5" to="2329" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24688_0" to="-3621#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24688_1" to="1414" fromLane="0" toLane="0" via=":24688_6_0" dir="l" state="m"/>
    <connection from=":24688_6" to="1414" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24688_2" to="1450" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24688_3" to="-3621#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24688_4" to="1414" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24688_5" to="1450" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24750_0" to="3522#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24750_1" to="3579#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24760_0" to="3598" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24760_1" to="-4131#0" fromLane="0" toLane="0" via=":24760_6_0" dir="l" state="m"/>
    <connection from=":24760_6" to="-4131#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24760_2" to="4131#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24760_3" to="3598" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24760_4" to="-4131#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24760_5" to="4131#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24825_0" to="1609#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24825_1" to="-1341" fromLane="0" toLane="0" via=":24825_6_0" dir="l" state="m"/>
    <connection from=":24825_6" to="-1341" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24825_2" to="-1609#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24825_3" to="1609#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24825_4" to="-1341" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24825_5" to="-1609#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24848_0" to="1757#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24848_1" to="1695" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25062_0" to="-1645#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25062_1" to="545" fromLane="0" toLane="0" via=":25062_6_0" dir="l" state="m"/>
    <connection from=":25062_6" to="545" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25062_2" to="1645#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25062_3" to="-1645#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25062_4" to="545" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25062_5" to="1645#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25170_0" to="-429#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":25252_0" to="1670#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2553_0" to="1363#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25733_0" to="-1692" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25733_1" to="-2081#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25733_2" to="2081#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25733_3" to="-1692" fromLane="0" toLane="0" via=":25733_6_0" dir="l" state="m"/>
    <connection from=":25733_6" to="-1692" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25733_4" to="-2081#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25733_5" to="2081#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25766_0" to="2961#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26023_0" to="-1373" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26127_0" to="-4129" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26127_1" to="-547#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26127_2" to="429#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26127_3" to="-4129" fromLane="0" toLane="0" via=":26127_6_0" dir="l" state="m"/>
    <connection from=":26127_6" to="-4129" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26127_4" to="-547#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26127_5" to="429#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26241_0" to="785#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26241_1" to="-1453#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26241_2" to="1453#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26241_3" to="785#0" fromLane="0" toLane="0" via=":26241_6_0" dir="l" state="m"/>
    <connection from=":26241_6" to="785#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26241_4" to="-1453#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26241_5" to="1453#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2634_0" to="2128#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_0" to="-1645#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_1" to="2063" fromLane="0" toLane="0" via=":275_6_0" dir="l" state="m"/>
    <connection from=":275_6" to="2063" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":275_2" to="1645#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_3" to="-1645#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":275_4" to="2063" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_5" to="1645#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2934_0" to="-1687#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2934_1" to="1687#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2934_2" to="1632#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2934_3" to="-1687#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2934_4" to="1687#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2934_5" to="1632#0" fromLane="0" toLane="0" via=":2934_6_0" dir="l" state="m"/>
    <connection from=":2934_6" to="1632#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3088_0" to="1326#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3149_0" to="2128#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3149_1" to="2128#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3197_0" to="-1686" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3197_1" to="1701#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3197_2" to="-1701#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3197_3" to="-1686" fromLane="0" toLane="0" via=":3197_6_0" dir="l" state="m"/>
    <connection from=":3197_6" to="-1686" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3197_4" to="1701#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3197_5" to="-1701#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3328_0" to="4135" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3328_1" to="2326" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":3328_2" to="-3616#16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3328_3" to="4135" fromLane="0" toLane="0" via=":3328_6_0" dir="l" state="m"/>
    <connection from=":3328_6" to="4135" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3328_4" to="2326" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3328_5" to="-3616#16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3391_0" to="-1313#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3391_1" to="1313#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3391_2" to="-1313#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3391_3" to="1313#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":347_0" to="4117#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":347_1" to="-1666#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3487_0" to="1346#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3487_1" to="-1346#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3487_2" to="-1338#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3487_3" to="1346#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3487_4" to="-1346#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3487_5" to="-1338#6" fromLane="0" toLane="0" via=":3487_6_0" dir="l" state="m"/>
    <connection from=":3487_6" to="-1338#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3859_0" to="1727#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3859_1" to="-1705" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3859_2" to="1727#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4132_0" to="1727#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4132_1" to="1778#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4132_2" to="1727#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4403_0" to="732" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4403_1" to="-1648#3" fromLane="0" toLane="0" via=":4403_6_0" dir="l" state="m"/>
    <connection from=":4403_6" to="-1648#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4403_2" to="1648#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4403_3" to="732" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4403_4" to="-1648#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4403_5" to="1648#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4484_0" to="756#0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4484_1" to="1388#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4484_2" to="-1388#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4484_3" to="756#0" fromLane="0" toLane="0" via=":4484_6_0" dir="l" state="m"/>
    <connection from=":4484_6" to="756#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4484_4" to="1388#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4484_5" to="-1388#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4731_0" to="1470#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4731_1" to="1470#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4731_2" to="1443#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4811_0" to="-4115#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4811_1" to="4121" fromLane="0" toLane="0" via=":4811_6_0" dir="l" state="m"/>
    <connection from=":4811_6" to="4121" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4811_2" to="4124" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4811_3" to="-4115#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4811_4" to="4121" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4811_5" to="4124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5074_0" to="1346#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5074_1" to="1392#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5074_2" to="-1392#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5074_3" to="1346#0" fromLane="0" toLane="0" via=":5074_6_0" dir="L" state="m"/>
    <connection from=":5074_6" to="1346#0" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":5074_4" to="1392#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5074_5" to="-1392#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5138_0" to="284" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5138_1" to="-4115#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5138_2" to="4115#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5138_3" to="284" fromLane="0" toLane="0" via=":5138_6_0" dir="l" state="m"/>
    <connection from=":5138_6" to="284" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5138_4" to="-4115#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5138_5" to="4115#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5800_0" to="-1484" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5800_1" to="1626" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5800_2" to="425" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5800_3" to="1341" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5800_4" to="-1484" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5800_5" to="1626" fromLane="0" toLane="0" via=":5800_12_0" dir="l" state="m"/>
    <connection from=":5800_12" to="1626" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5800_6" to="425" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5800_7" to="1341" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5800_8" to="-1484" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5800_9" to="1626" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5800_10" to="425" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5800_11" to="1341" fromLane="0" toLane="0" via=":5800_13_0" dir="l" state="m"/>
    <connection from=":5800_13" to="1341" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5817_0" to="-756#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5837_0" to="-434#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5837_1" to="-1632#1" fromLane="0" toLane="0" via=":5837_6_0" dir="l" state="m"/>
    <connection from=":5837_6" to="-1632#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5837_2" to="434#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5837_3" to="-434#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5837_4" to="-1632#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5837_5" to="434#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5851_0" to="1621" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5851_1" to="2128#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5889_0" to="3625#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5889_1" to="-3625#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5889_2" to="1416#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5889_3" to="3625#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5889_4" to="-3625#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5889_5" to="1416#0" fromLane="0" toLane="0" via=":5889_6_0" dir="l" state="m"/>
    <connection from=":5889_6" to="1416#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5963_0" to="785#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5963_1" to="-785#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5963_2" to="1451" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5963_3" to="785#1" fromLane="0" toLane="0" via=":5963_6_0" dir="L" state="m"/>
    <connection from=":5963_6" to="785#1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":5963_4" to="-785#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5963_5" to="1451" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5975_0" to="-1645#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5975_1" to="-284" fromLane="0" toLane="0" via=":5975_6_0" dir="l" state="m"/>
    <connection from=":5975_6" to="-284" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5975_2" to="1593" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5975_3" to="-1645#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5975_4" to="-284" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5975_5" to="1593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6142_0" to="735#1" fromLane="0" toLane="0" via=":6142_2_0" dir="l" state="m"/>
    <connection from=":6142_2" to="735#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6142_1" to="735#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6224_0" to="2079#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6224_1" to="-427912" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6359_0" to="1648#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6359_1" to="-732" fromLane="0" toLane="0" via=":6359_6_0" dir="l" state="m"/>
    <connection from=":6359_6" to="-732" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6359_2" to="-1648#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6359_3" to="1648#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6359_4" to="-732" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6359_5" to="-1648#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6447_0" to="-423" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6746_0" to="-1663#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6746_1" to="1643" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7021_0" to="1303#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7021_1" to="1419" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7021_2" to="1303#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7138_0" to="-4135" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7138_1" to="-4131#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7138_2" to="4131#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7138_3" to="-4135" fromLane="0" toLane="0" via=":7138_6_0" dir="l" state="m"/>
    <connection from=":7138_6" to="-4135" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7138_4" to="-4131#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7138_5" to="4131#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7351_0" to="-1439" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":7355_0" to="2078#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7416_0" to="-1441" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":7488_0" to="-4121" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":7562_0" to="-1453#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7562_1" to="1600#0" fromLane="0" toLane="0" via=":7562_6_0" dir="l" state="m"/>
    <connection from=":7562_6" to="1600#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7562_2" to="1453#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7562_3" to="-1453#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7562_4" to="1600#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7562_5" to="1453#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7791_0" to="1303#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7791_1" to="1305#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7791_2" to="1303#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7882_0" to="-4124" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":8342_0" to="1701#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8342_1" to="1604" fromLane="0" toLane="0" via=":8342_4_0" dir="l" state="m"/>
    <connection from=":8342_4" to="1604" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8342_2" to="1604" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":8342_3" to="1609#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8382_0" to="-1318" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8382_1" to="-1345#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8382_2" to="1345#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8382_3" to="-1318" fromLane="0" toLane="0" via=":8382_6_0" dir="l" state="m"/>
    <connection from=":8382_6" to="-1318" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8382_4" to="-1345#8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8382_5" to="1345#9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":848_0" to="731#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":8612_0" to="2079#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8612_1" to="2079#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9257_0" to="1401" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9257_1" to="1401" fromLane="0" toLane="0" via=":9257_2_0" dir="l" state="m"/>
    <connection from=":9257_2" to="1401" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":932_0" to="-1600#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":932_1" to="-2070#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":932_2" to="1484" fromLane="0" toLane="0" via=":932_12_0" dir="l" state="m"/>
    <connection from=":932_12" to="1484" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":932_3" to="2070#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":932_4" to="-1600#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":932_5" to="-2070#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":932_6" to="1484" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":932_7" to="2070#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":932_8" to="-1600#3" fromLane="0" toLane="0" via=":932_13_0" dir="l" state="m"/>
    <connection from=":932_13" to="-1600#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":932_9" to="-2070#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":932_10" to="1484" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":932_11" to="2070#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9337_0" to="-1443#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9337_1" to="-785#5" fromLane="0" toLane="0" via=":9337_6_0" dir="l" state="m"/>
    <connection from=":9337_6" to="-785#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9337_2" to="1443#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9337_3" to="-1443#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9337_4" to="-785#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9337_5" to="1443#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9401_0" to="438" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9424_0" to="1745" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9424_1" to="1645#0" fromLane="0" toLane="0" via=":9424_7_0" dir="l" state="m"/>
    <connection from=":9424_7" to="1645#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9424_2" to="-1701#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9424_3" to="1745" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9424_4" to="1645#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9424_5" to="-1701#2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":9424_6" to="1745" fromLane="0" toLane="0" via=":9424_8_0" dir="l" state="m"/>
    <connection from=":9424_8" to="1745" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9441_0" to="-1463#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9441_1" to="-1468#1" fromLane="0" toLane="0" via=":9441_6_0" dir="l" state="m"/>
    <connection from=":9441_6" to="-1468#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9441_2" to="1463#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9441_3" to="-1463#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9441_4" to="-1468#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9441_5" to="1463#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9592_0" to="2816#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9592_1" to="--427880#1" fromLane="0" toLane="0" via=":9592_6_0" dir="l" state="m"/>
    <connection from=":9592_6" to="--427880#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9592_2" to="-2816#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9592_3" to="2816#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9592_4" to="--427880#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9592_5" to="-2816#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9694_0" to="-1718#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9694_1" to="-2081#2" fromLane="0" toLane="0" via=":9694_6_0" dir="l" state="m"/>
    <connection from=":9694_6" to="-2081#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9694_2" to="1718#11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9694_3" to="-1718#10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9694_4" to="-2081#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9694_5" to="1718#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9768_0" to="1768#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9768_1" to="2184#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9768_2" to="1653" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9768_3" to="--427912" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_10266_13918_0" to="1427#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_10266_13918_1" to="1376#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_10266_13918_2" to="1313#1" fromLane="0" toLane="0" via=":cluster_10266_13918_12_0" dir="l" state="m"/>
    <connection from=":cluster_10266_13918_12" to="1313#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_10266_13918_3" to="-1313#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_10266_13918_4" to="1427#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_10266_13918_5" to="1376#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_10266_13918_6" to="1313#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_10266_13918_7" to="-1313#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_10266_13918_8" to="1427#0" fromLane="0" toLane="0" via=":cluster_10266_13918_13_0" dir="l" state="m"/>
    <connection from=":cluster_10266_13918_13" to="1427#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_10266_13918_9" to="1376#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_10266_13918_10" to="1313#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_10266_13918_11" to="-1313#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_12076_9428_0" to="-1760#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_12076_9428_1" to="2131#10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_12076_9428_2" to="2131#10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_12076_9428_3" to="-1760#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_12076_9428_4" to="2131#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_12076_9428_5" to="-2816#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_12458_18735_0" to="785#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_12458_18735_1" to="-1476" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_12458_18735_2" to="-785#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_12458_18735_3" to="1448" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_12458_18735_4" to="785#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_12458_18735_5" to="-1476" fromLane="0" toLane="0" via=":cluster_12458_18735_12_0" dir="l" state="m"/>
    <connection from=":cluster_12458_18735_12" to="-1476" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_12458_18735_6" to="-785#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_12458_18735_7" to="1448" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_12458_18735_8" to="785#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_12458_18735_9" to="-1476" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_12458_18735_10" to="-785#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_12458_18735_11" to="1448" fromLane="0" toLane="0" via=":cluster_12458_18735_13_0" dir="l" state="m"/>
    <connection from=":cluster_12458_18735_13" to="1448" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1364_5551_0" to="-3605#9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1364_5551_1" to="-2968#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1364_5551_2" to="1436" fromLane="0" toLane="0" via=":cluster_1364_5551_12_0" dir="l" state="m"/>
    <connection from=":cluster_1364_5551_12" to="1436" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1364_5551_3" to="2968#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1364_5551_4" to="-3605#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1364_5551_5" to="-2968#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1364_5551_6" to="1436" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1364_5551_7" to="2968#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1364_5551_8" to="-3605#9" fromLane="0" toLane="0" via=":cluster_1364_5551_13_0" dir="l" state="m"/>
    <connection from=":cluster_1364_5551_13" to="-3605#9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1364_5551_9" to="-2968#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1364_5551_10" to="1436" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1364_5551_11" to="2968#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_136_17440_0" to="-1424#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_136_17440_1" to="-1443#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_136_17440_2" to="1424#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_136_17440_3" to="3635" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_136_17440_4" to="-1424#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_136_17440_5" to="-1443#2" fromLane="0" toLane="0" via=":cluster_136_17440_12_0" dir="l" state="m"/>
    <connection from=":cluster_136_17440_12" to="-1443#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_136_17440_6" to="1424#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_136_17440_7" to="3635" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_136_17440_8" to="-1424#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_136_17440_9" to="-1443#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_136_17440_10" to="1424#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_136_17440_11" to="3635" fromLane="0" toLane="0" via=":cluster_136_17440_13_0" dir="l" state="m"/>
    <connection from=":cluster_136_17440_13" to="3635" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_15970_16747_0" to="1478" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_15970_16747_1" to="-2070#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_15970_16747_2" to="-1609#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_15970_16747_3" to="-1456#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_15970_16747_4" to="1478" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_15970_16747_5" to="-2070#5" fromLane="0" toLane="0" via=":cluster_15970_16747_12_0" dir="l" state="m"/>
    <connection from=":cluster_15970_16747_12" to="-2070#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_15970_16747_6" to="-1609#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_15970_16747_7" to="-1456#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_15970_16747_8" to="1478" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_15970_16747_9" to="-2070#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_15970_16747_10" to="-1609#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_15970_16747_11" to="-1456#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_16672_19169_20280_7622_0" to="910#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_17017_4504_0" to="995" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_17017_4504_1" to="-2070#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_17017_4504_2" to="-1626" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_17017_4504_3" to="2070#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_17017_4504_4" to="995" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_17017_4504_5" to="-2070#2" fromLane="0" toLane="0" via=":cluster_17017_4504_12_0" dir="l" state="m"/>
    <connection from=":cluster_17017_4504_12" to="-2070#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_17017_4504_6" to="-1626" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_17017_4504_7" to="2070#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_17017_4504_8" to="995" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_17017_4504_9" to="-2070#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_17017_4504_10" to="-1626" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_17017_4504_11" to="2070#4" fromLane="0" toLane="0" via=":cluster_17017_4504_13_0" dir="l" state="m"/>
    <connection from=":cluster_17017_4504_13" to="2070#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_23464_7796_0" to="1609#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_23464_7796_1" to="-425" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_23464_7796_2" to="-1609#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_23464_7796_3" to="-1376#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_23464_7796_4" to="1609#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_23464_7796_5" to="-425" fromLane="0" toLane="0" via=":cluster_23464_7796_12_0" dir="l" state="m"/>
    <connection from=":cluster_23464_7796_12" to="-425" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_23464_7796_6" to="-1609#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_23464_7796_7" to="-1376#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_23464_7796_8" to="1609#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_23464_7796_9" to="-425" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_23464_7796_10" to="-1609#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_23464_7796_11" to="-1376#2" fromLane="0" toLane="0" via=":cluster_23464_7796_13_0" dir="l" state="m"/>
    <connection from=":cluster_23464_7796_13" to="-1376#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_5604_5747_0" to="1456#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_5604_5747_1" to="1325#0" fromLane="0" toLane="0" via=":cluster_5604_5747_9_0" dir="l" state="m"/>
    <connection from=":cluster_5604_5747_9" to="1325#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_5604_5747_2" to="1345#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_5604_5747_3" to="1456#0" fromLane="0" toLane="0" via=":cluster_5604_5747_10_0" dir="l" state="m"/>
    <connection from=":cluster_5604_5747_10" to="1456#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_5604_5747_4" to="1325#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_5604_5747_5" to="1345#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_5604_5747_6" to="1456#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_5604_5747_7" to="1325#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_5604_5747_8" to="1345#1" fromLane="0" toLane="0" via=":cluster_5604_5747_11_0" dir="l" state="m"/>
    <connection from=":cluster_5604_5747_11" to="1345#1" fromLane="0" toLane="0" dir="l" state="M"/>

    <roundabout nodes="13445 19837 21139 22304 24207" edges="1319#0 1319#1 1319#3 1319#4 1363#3"/>
    <roundabout nodes="11382 21319 3149 5851" edges="2128#1 2128#2 2128#3 2128#5"/>

</net>
