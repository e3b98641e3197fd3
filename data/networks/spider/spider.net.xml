<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T03:20:27.511247+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="3"/>
        <spider.space-radius value="200"/>
    </spider_network>

    <output>
        <output-file value="data/networks/spider/spider.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <random_number>
        <seed value="42"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="485.41,570.63" convBoundary="0.00,0.00,1085.41,1141.27" origBoundary="-485.41,-570.63,600.00,570.63" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" shape="484.80,584.30 483.65,581.94 482.11,580.78 480.18,580.82 477.87,582.04"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="21.96" shape="484.80,584.30 482.67,578.41 480.39,574.28 477.17,570.83 472.23,566.98"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="13.89" length="26.83" shape="484.80,584.30 483.06,577.35 482.49,570.63 483.06,563.91 484.80,556.96"/>
        <lane id=":A1_2_1" index="1" speed="13.89" length="26.83" shape="487.85,583.31 486.11,576.67 485.53,570.63 486.11,564.59 487.85,557.95"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="8.89" length="6.34" shape="487.85,583.31 486.76,577.06"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="8.89" length="15.67" shape="486.76,577.06 488.12,572.60 491.94,569.92 498.22,569.03"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="5.93" length="9.10" shape="498.22,575.43 495.63,575.80 494.05,576.90 493.48,578.75 493.93,581.33"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="21.96" shape="498.22,575.43 491.96,575.64 487.33,576.53 483.06,578.53 477.87,582.04"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="26.83" shape="498.22,575.43 491.08,574.94 484.51,573.41 478.29,570.78 472.23,566.98"/>
        <lane id=":A1_7_1" index="1" speed="13.89" length="26.83" shape="498.22,572.23 491.37,571.83 485.45,570.52 479.88,568.10 474.11,564.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="8.89" length="6.34" shape="498.22,572.23 491.94,571.34"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="8.89" length="15.67" shape="491.94,571.34 488.12,568.66 486.76,564.20 487.85,557.95"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="5.93" length="9.09" shape="493.93,559.93 493.48,562.51 494.05,564.36 495.63,565.46 498.22,565.83"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="13.89" length="21.96" shape="493.93,559.93 492.19,565.95 491.62,570.63 492.19,575.31 493.93,581.33"/>
        <lane id=":A1_11_1" index="1" speed="13.89" length="23.91" shape="490.89,558.94 489.15,565.27 488.57,570.63 489.15,575.99 490.89,582.32"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="26.44" shape="490.89,558.94 488.69,565.74 486.25,571.85 482.88,577.29 477.87,582.04"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="26.44" shape="490.89,558.94 488.40,565.33 485.31,570.56 481.29,575.11 475.99,579.45"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.89" length="3.60" shape="490.89,558.94 489.31,562.18"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="8.89" length="18.41" shape="489.31,562.18 488.10,564.64 484.37,567.44 479.71,567.36 474.11,564.40"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="5.93" length="9.09" shape="477.87,559.22 480.18,560.44 482.11,560.48 483.65,559.32 484.80,556.96"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="13.89" length="21.96" shape="477.87,559.22 483.06,562.73 487.33,564.73 491.96,565.62 498.22,565.83"/>
        <lane id=":A1_17_1" index="1" speed="13.89" length="23.91" shape="475.99,561.81 481.47,565.42 486.39,567.62 491.66,568.73 498.22,569.03"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="13.89" length="26.44" shape="475.99,561.81 481.77,566.00 486.84,570.21 490.96,575.09 493.93,581.33"/>
        <lane id=":A1_19_1" index="1" speed="13.89" length="26.44" shape="475.99,561.81 481.29,566.15 485.31,570.70 488.40,575.93 490.89,582.32"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="8.89" length="3.60" shape="475.99,561.81 478.57,564.31"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" speed="8.89" length="18.41" shape="478.57,564.31 480.54,566.22 482.06,570.63 480.54,575.04 475.99,579.45"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="5.93" length="9.10" shape="472.23,574.28 474.11,572.45 474.73,570.63 474.11,568.81 472.23,566.98"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="13.89" length="21.96" shape="472.23,574.28 477.17,570.43 480.39,566.98 482.67,562.86 484.80,556.96"/>
        <lane id=":A1_23_1" index="1" speed="13.89" length="23.91" shape="474.11,576.86 479.23,572.77 482.85,568.77 485.53,564.09 487.85,557.95"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="13.89" length="26.44" shape="474.11,576.86 479.88,572.66 485.45,569.14 491.37,566.73 498.22,565.83"/>
        <lane id=":A1_25_1" index="1" speed="13.89" length="26.44" shape="474.11,576.86 479.88,573.16 485.45,570.74 491.37,569.43 498.22,569.03"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="8.89" length="22.01" shape="474.11,576.86 479.71,573.90 484.37,573.82 488.10,576.62 490.89,582.32"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="12.18" length="17.81" shape="692.67,575.43 690.05,576.14 686.99,578.28 683.49,581.85 679.56,586.85"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="23.82" shape="692.67,575.43 668.85,575.43"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="23.82" shape="692.67,572.23 668.85,572.23"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="13.89" length="3.49" shape="692.67,572.23 689.26,571.51"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="13.89" length="20.28" shape="689.26,571.51 688.50,571.35 684.06,568.72 679.35,564.32 674.38,558.17"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="12.18" length="17.81" shape="679.56,554.41 683.49,559.41 686.99,562.98 690.05,565.12 692.67,565.83"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.24" length="30.90" shape="676.97,556.29 680.88,563.46 682.18,570.63 680.88,577.80 676.97,584.97"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.82" length="13.25" shape="676.97,556.29 680.80,563.26 680.73,568.25 680.48,568.43"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="8.82" length="12.63" shape="680.48,568.43 676.74,571.23 668.85,572.23"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="5.57" length="9.38" shape="668.85,565.83 671.71,565.47 673.15,564.39 673.18,562.58 671.79,560.05"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="13.89" length="23.82" shape="668.85,565.83 692.67,565.83"/>
        <lane id=":B1_8_1" index="1" speed="13.89" length="23.82" shape="668.85,569.03 692.67,569.03"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="8.82" length="5.65" shape="668.85,569.03 674.45,569.74"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="8.82" length="20.23" shape="674.45,569.74 676.74,570.03 680.73,573.01 680.81,578.00 676.97,584.97"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="5.57" length="9.38" shape="671.79,581.21 673.18,578.68 673.16,576.87 671.71,575.79 668.85,575.43"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="11.92" length="24.89" shape="671.79,581.21 675.58,574.78 677.27,568.80 676.87,563.26 674.38,558.17"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="3.82" shape="674.38,583.09 676.78,580.12"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="13.89" length="19.95" shape="676.78,580.12 679.35,576.94 684.06,572.54 688.50,569.91 692.67,569.03"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="12.18" length="17.81" shape="544.89,769.24 543.40,766.96 540.42,764.71 535.94,762.49 529.98,760.30"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="23.82" shape="544.89,769.24 537.53,746.58"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="23.82" shape="547.93,768.25 540.57,745.59"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="13.89" length="3.49" shape="547.93,768.25 547.56,764.78"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="13.89" length="20.28" shape="547.56,764.78 547.48,764.01 548.61,758.97 551.34,753.14 555.65,746.51"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="12.18" length="17.81" shape="560.83,750.27 557.29,755.56 554.98,759.98 553.89,763.55 554.02,766.27"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.24" length="30.90" shape="558.24,748.39 552.63,754.32 546.21,757.78 538.99,758.75 530.97,757.25"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.82" length="13.25" shape="558.24,748.39 552.79,754.19 548.03,755.66 547.78,755.48"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="8.82" length="12.63" shape="547.78,755.48 543.96,752.79 540.57,745.59"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="5.57" length="9.38" shape="546.66,743.62 547.89,746.23 549.36,747.26 551.09,746.73 553.06,744.63"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="13.89" length="23.82" shape="546.66,743.62 554.02,766.27"/>
        <lane id=":B2_8_1" index="1" speed="13.89" length="23.82" shape="543.61,744.60 550.98,767.26"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="8.82" length="5.65" shape="543.61,744.60 544.67,750.15"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="8.82" length="20.23" shape="544.67,750.15 545.11,752.42 543.50,757.14 538.78,758.75 530.97,757.25"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="5.57" length="9.38" shape="532.94,751.17 535.78,751.71 537.48,751.12 538.07,749.42 537.53,746.58"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="11.92" length="24.89" shape="532.94,751.17 540.22,752.78 546.44,752.54 551.58,750.45 555.65,746.51"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="3.82" shape="531.95,754.21 535.52,755.58"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="13.89" length="19.95" shape="535.52,755.58 539.34,757.04 544.97,760.16 548.85,763.57 550.98,767.26"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="12.18" length="17.81" shape="337.88,697.87 331.76,696.14 326.83,695.31 323.10,695.38 320.56,696.34"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.24" length="30.90" shape="338.86,694.83 331.49,691.33 326.22,686.29 323.06,679.73 322.01,671.63"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.82" length="13.25" shape="338.86,694.83 331.66,691.44 328.80,687.37 328.89,687.07"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="8.82" length="12.63" shape="328.89,687.07 330.27,682.61 336.07,677.16"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.57" length="9.38" shape="339.83,682.34 337.73,684.31 337.19,686.04 338.23,687.52 340.84,688.74"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="23.82" shape="339.83,682.34 320.56,696.34"/>
        <lane id=":B3_4_1" index="1" speed="13.89" length="23.82" shape="337.95,679.75 318.68,693.75"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.82" length="5.65" shape="337.95,679.75 333.00,682.47"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.82" length="20.23" shape="333.00,682.47 330.98,683.58 325.99,683.51 323.01,679.52 322.01,671.63"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="5.57" length="9.38" shape="328.41,671.63 328.77,674.49 329.85,675.93 331.66,675.96 334.19,674.57"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="11.92" length="24.89" shape="328.41,671.63 329.13,679.05 331.27,684.89 334.85,689.13 339.85,691.79"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="3.82" shape="325.21,671.63 325.01,675.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="13.89" length="19.95" shape="325.01,675.44 324.80,679.53 323.58,685.85 321.53,690.59 318.68,693.75"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="12.18" length="17.81" shape="314.91,688.57 316.62,686.45 317.84,682.92 318.57,677.98 318.81,671.63"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="13.89" length="23.82" shape="314.91,688.57 334.19,674.57"/>
        <lane id=":B3_11_1" index="1" speed="13.89" length="23.82" shape="316.80,691.16 336.07,677.16"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="3.49" shape="316.80,691.16 319.98,689.74"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="13.89" length="20.28" shape="319.98,689.74 320.69,689.42 325.83,688.95 332.22,689.73 339.85,691.79"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="12.18" length="17.81" shape="318.81,469.64 318.57,463.29 317.84,458.35 316.62,454.82 314.91,452.70"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.24" length="30.90" shape="322.01,469.64 323.06,461.54 326.22,454.98 331.49,449.94 338.87,446.44"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.82" length="13.25" shape="322.01,469.64 323.01,461.75 325.99,457.76 326.30,457.76"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="8.82" length="12.63" shape="326.30,457.76 330.98,457.68 337.95,461.52"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.57" length="9.38" shape="334.19,466.70 331.66,465.31 329.85,465.33 328.77,466.78 328.41,469.64"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="23.82" shape="334.19,466.70 314.91,452.70"/>
        <lane id=":B4_4_1" index="1" speed="13.89" length="23.82" shape="336.07,464.11 316.80,450.11"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="8.82" length="5.65" shape="336.07,464.11 331.95,460.24"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="8.82" length="20.23" shape="331.95,460.24 330.27,458.66 328.80,453.90 331.66,449.83 338.87,446.44"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="5.57" length="9.38" shape="340.84,452.53 338.23,453.75 337.19,455.23 337.73,456.96 339.83,458.93"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="11.92" length="24.89" shape="340.84,452.53 334.00,455.50 329.12,459.35 326.19,464.06 325.21,469.64"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="3.82" shape="339.85,449.48 336.16,450.48"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="13.89" length="19.95" shape="336.16,450.48 332.22,451.54 325.83,452.32 320.69,451.85 316.80,450.11"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="12.18" length="17.81" shape="320.56,444.93 323.10,445.89 326.83,445.96 331.76,445.13 337.88,443.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="13.89" length="23.82" shape="320.56,444.93 339.83,458.93"/>
        <lane id=":B4_11_1" index="1" speed="13.89" length="23.82" shape="318.68,447.52 337.95,461.52"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="3.49" shape="318.68,447.52 321.02,450.11"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="13.89" length="20.28" shape="321.02,450.11 321.53,450.68 323.58,455.42 324.80,461.74 325.21,469.64"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="553.06,396.64 551.09,394.54 549.36,394.00 547.89,395.04 546.66,397.65"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="11.92" length="24.89" shape="553.06,396.64 548.12,391.05 542.95,387.60 537.57,386.26 531.95,387.06"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="13.89" length="3.82" shape="555.65,394.76 553.57,391.56"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="13.89" length="19.95" shape="553.57,391.56 551.34,388.13 548.61,382.29 547.48,377.26 547.93,373.02"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="12.18" length="17.81" shape="554.02,375.00 553.89,377.71 554.98,381.29 557.29,385.71 560.83,391.00"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.89" length="23.82" shape="554.02,375.00 546.66,397.65"/>
        <lane id=":B5_4_1" index="1" speed="13.89" length="23.82" shape="550.98,374.01 543.61,396.66"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="13.89" length="3.49" shape="550.98,374.01 549.24,377.03"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="13.89" length="20.28" shape="549.24,377.03 548.85,377.70 544.97,381.11 539.34,384.23 531.95,387.06"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="12.18" length="17.81" shape="529.98,380.97 535.94,378.78 540.42,376.56 543.40,374.31 544.89,372.03"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="13.24" length="30.90" shape="530.97,384.02 538.99,382.52 546.21,383.49 552.63,386.95 558.24,392.88"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="8.82" length="13.25" shape="530.97,384.02 538.78,382.52 543.50,384.13 543.60,384.43"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="8.82" length="12.63" shape="543.60,384.43 545.11,388.85 543.61,396.66"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="5.57" length="9.38" shape="537.53,394.69 538.07,391.85 537.48,390.15 535.78,389.56 532.94,390.10"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="13.89" length="23.82" shape="537.53,394.69 544.89,372.03"/>
        <lane id=":B5_11_1" index="1" speed="13.89" length="23.82" shape="540.57,395.68 547.93,373.02"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="8.82" length="5.65" shape="540.57,395.68 542.98,390.56"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" speed="8.82" length="20.23" shape="542.98,390.56 543.96,388.47 548.03,385.61 552.79,387.08 558.24,392.88"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="12.18" length="17.81" shape="892.67,575.43 890.05,576.14 886.99,578.28 883.49,581.85 879.56,586.85"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="23.82" shape="892.67,575.43 868.85,575.43"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="23.82" shape="892.67,572.23 868.85,572.23"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="3.49" shape="892.67,572.23 889.26,571.51"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="13.89" length="20.28" shape="889.26,571.51 888.50,571.35 884.06,568.72 879.35,564.32 874.38,558.17"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="12.18" length="17.81" shape="879.56,554.41 883.49,559.41 886.99,562.98 890.05,565.12 892.67,565.83"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.24" length="30.90" shape="876.97,556.29 880.88,563.46 882.18,570.63 880.88,577.80 876.97,584.97"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.82" length="13.25" shape="876.97,556.29 880.81,563.26 880.73,568.25 880.48,568.43"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.82" length="12.63" shape="880.48,568.43 876.74,571.23 868.85,572.23"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="5.57" length="9.38" shape="868.85,565.83 871.71,565.47 873.16,564.39 873.18,562.58 871.79,560.05"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="13.89" length="23.82" shape="868.85,565.83 892.67,565.83"/>
        <lane id=":C1_8_1" index="1" speed="13.89" length="23.82" shape="868.85,569.03 892.67,569.03"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="8.82" length="5.65" shape="868.85,569.03 874.45,569.74"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="8.82" length="20.23" shape="874.45,569.74 876.74,570.03 880.73,573.01 880.81,578.00 876.97,584.97"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="5.57" length="9.38" shape="871.79,581.21 873.18,578.68 873.16,576.87 871.71,575.79 868.85,575.43"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="11.92" length="24.89" shape="871.79,581.21 875.58,574.78 877.27,568.80 876.87,563.26 874.38,558.17"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="3.82" shape="874.38,583.09 876.78,580.12"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="13.89" length="19.95" shape="876.78,580.12 879.35,576.94 884.06,572.54 888.50,569.91 892.67,569.03"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="12.18" length="17.81" shape="606.70,959.45 605.21,957.17 602.23,954.92 597.75,952.70 591.79,950.51"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="23.82" shape="606.70,959.45 599.34,936.79"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="23.82" shape="609.74,958.46 602.38,935.80"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="13.89" length="3.49" shape="609.74,958.46 609.37,954.99"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="13.89" length="20.28" shape="609.37,954.99 609.29,954.22 610.42,949.19 613.15,943.35 617.46,936.72"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="12.18" length="17.81" shape="622.64,940.48 619.10,945.77 616.79,950.19 615.70,953.77 615.83,956.48"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.24" length="30.90" shape="620.05,938.60 614.44,944.53 608.02,947.99 600.80,948.96 592.77,947.46"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.82" length="13.25" shape="620.05,938.60 614.60,944.40 609.84,945.87 609.59,945.69"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.82" length="12.63" shape="609.59,945.69 605.77,943.01 602.38,935.80"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="5.57" length="9.38" shape="608.47,933.83 609.69,936.44 611.17,937.48 612.90,936.94 614.87,934.84"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="13.89" length="23.82" shape="608.47,933.83 615.83,956.48"/>
        <lane id=":C2_8_1" index="1" speed="13.89" length="23.82" shape="605.42,934.82 612.79,957.47"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="8.82" length="5.65" shape="605.42,934.82 606.48,940.36"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="8.82" length="20.23" shape="606.48,940.36 606.92,942.63 605.31,947.35 600.59,948.96 592.77,947.46"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="5.57" length="9.38" shape="594.75,941.38 597.59,941.92 599.29,941.33 599.88,939.63 599.34,936.79"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="11.92" length="24.89" shape="594.75,941.38 602.03,942.99 608.25,942.75 613.39,940.66 617.46,936.72"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="3.82" shape="593.76,944.42 597.33,945.79"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="13.89" length="19.95" shape="597.33,945.79 601.15,947.25 606.78,950.37 610.66,953.78 612.79,957.47"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="12.18" length="17.81" shape="176.07,815.43 169.95,813.70 165.02,812.87 161.29,812.94 158.75,813.90"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.24" length="30.90" shape="177.06,812.39 169.68,808.89 164.41,803.85 161.25,797.29 160.20,789.19"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.82" length="13.25" shape="177.06,812.39 169.85,809.00 166.99,804.93 167.08,804.63"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="8.82" length="12.63" shape="167.08,804.63 168.46,800.17 174.26,794.72"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="5.57" length="9.38" shape="178.02,799.90 175.92,801.87 175.38,803.60 176.42,805.07 179.03,806.30"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="23.82" shape="178.02,799.90 158.75,813.90"/>
        <lane id=":C3_4_1" index="1" speed="13.89" length="23.82" shape="176.14,797.31 156.87,811.31"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="8.82" length="5.65" shape="176.14,797.31 171.19,800.03"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.82" length="20.23" shape="171.19,800.03 169.17,801.15 164.18,801.07 161.20,797.08 160.20,789.19"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="5.57" length="9.38" shape="166.60,789.19 166.96,792.05 168.04,793.50 169.85,793.52 172.38,792.13"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="11.92" length="24.89" shape="166.60,789.19 167.32,796.61 169.46,802.45 173.04,806.69 178.04,809.35"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="3.82" shape="163.40,789.19 163.20,793.00"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="13.89" length="19.95" shape="163.20,793.00 162.99,797.09 161.77,803.41 159.72,808.15 156.87,811.31"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="12.18" length="17.81" shape="153.10,806.13 154.81,804.01 156.03,800.48 156.76,795.54 157.00,789.19"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="13.89" length="23.82" shape="153.10,806.13 172.38,792.13"/>
        <lane id=":C3_11_1" index="1" speed="13.89" length="23.82" shape="154.99,808.72 174.26,794.72"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="3.49" shape="154.99,808.72 158.17,807.30"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="13.89" length="20.28" shape="158.17,807.30 158.88,806.98 164.02,806.51 170.41,807.29 178.04,809.35"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="12.18" length="17.81" shape="157.00,352.08 156.76,345.73 156.03,340.79 154.81,337.26 153.10,335.14"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.24" length="30.90" shape="160.20,352.08 161.25,343.98 164.41,337.42 169.68,332.38 177.06,328.88"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.82" length="13.25" shape="160.20,352.08 161.20,344.19 164.18,340.20 164.49,340.20"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="8.82" length="12.63" shape="164.49,340.20 169.17,340.12 176.14,343.96"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.57" length="9.38" shape="172.38,349.14 169.85,347.75 168.04,347.77 166.96,349.22 166.60,352.08"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="23.82" shape="172.38,349.14 153.10,335.14"/>
        <lane id=":C4_4_1" index="1" speed="13.89" length="23.82" shape="174.26,346.55 154.99,332.55"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="8.82" length="5.65" shape="174.26,346.55 170.14,342.68"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.82" length="20.23" shape="170.14,342.68 168.46,341.10 166.99,336.34 169.85,332.27 177.06,328.88"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="5.57" length="9.38" shape="179.03,334.97 176.42,336.20 175.38,337.67 175.92,339.40 178.02,341.37"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="11.92" length="24.89" shape="179.03,334.97 172.19,337.94 167.31,341.79 164.38,346.50 163.40,352.08"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="3.82" shape="178.04,331.92 174.35,332.92"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="13.89" length="19.95" shape="174.35,332.92 170.41,333.98 164.02,334.76 158.88,334.29 154.99,332.55"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="12.18" length="17.81" shape="158.75,327.37 161.29,328.33 165.02,328.40 169.95,327.57 176.07,325.84"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="13.89" length="23.82" shape="158.75,327.37 178.02,341.37"/>
        <lane id=":C4_11_1" index="1" speed="13.89" length="23.82" shape="156.87,329.96 176.14,343.96"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="3.49" shape="156.87,329.96 159.21,332.55"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="13.89" length="20.28" shape="159.21,332.55 159.72,333.12 161.77,337.86 162.99,344.18 163.40,352.08"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.57" length="9.38" shape="614.87,206.43 612.90,204.33 611.17,203.79 609.69,204.83 608.47,207.44"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="11.92" length="24.89" shape="614.87,206.43 609.93,200.84 604.76,197.38 599.37,196.05 593.76,196.85"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="13.89" length="3.82" shape="617.46,204.55 615.38,201.35"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="13.89" length="19.95" shape="615.38,201.35 613.15,197.92 610.42,192.08 609.29,187.05 609.74,182.81"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="12.18" length="17.81" shape="615.83,184.79 615.70,187.50 616.79,191.08 619.10,195.50 622.64,200.79"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.89" length="23.82" shape="615.83,184.79 608.47,207.44"/>
        <lane id=":C5_4_1" index="1" speed="13.89" length="23.82" shape="612.79,183.80 605.42,206.45"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="13.89" length="3.49" shape="612.79,183.80 611.05,186.83"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="13.89" length="20.28" shape="611.05,186.83 610.66,187.49 606.78,190.90 601.15,194.02 593.76,196.85"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="12.18" length="17.81" shape="591.79,190.76 597.75,188.57 602.23,186.35 605.21,184.10 606.70,181.82"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="13.24" length="30.90" shape="592.77,193.81 600.80,192.31 608.02,193.28 614.44,196.74 620.05,202.67"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="8.82" length="13.25" shape="592.77,193.81 600.59,192.31 605.31,193.92 605.41,194.22"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="8.82" length="12.63" shape="605.41,194.22 606.92,198.64 605.42,206.45"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="5.57" length="9.38" shape="599.34,204.48 599.88,201.64 599.29,199.94 597.59,199.35 594.75,199.89"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="13.89" length="23.82" shape="599.34,204.48 606.70,181.82"/>
        <lane id=":C5_11_1" index="1" speed="13.89" length="23.82" shape="602.38,205.47 609.74,182.81"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="8.82" length="5.65" shape="602.38,205.47 604.78,200.35"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="8.82" length="20.23" shape="604.78,200.35 605.77,198.26 609.84,195.40 614.60,196.87 620.05,202.67"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="13.89" length="34.96" shape="1079.56,554.41 1083.98,562.52 1085.45,570.63 1083.98,578.74 1079.56,586.85"/>
        <lane id=":D1_0_1" index="1" speed="13.24" length="30.90" shape="1076.97,556.29 1080.88,563.46 1082.18,570.63 1080.88,577.80 1076.97,584.97"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.82" length="11.10" shape="1076.97,556.29 1080.81,563.26 1080.76,566.41"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="8.82" length="14.78" shape="1080.76,566.41 1080.73,568.25 1076.74,571.23 1068.85,572.23"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="5.57" length="9.38" shape="1068.85,565.83 1071.71,565.47 1073.16,564.39 1073.18,562.58 1071.79,560.05"/>
        <lane id=":D1_3_1" index="1" speed="7.38" length="17.63" shape="1068.85,569.03 1074.23,568.35 1076.94,566.32 1076.99,562.92 1074.38,558.17"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.82" length="25.88" shape="1068.85,569.03 1076.74,570.03 1080.73,573.01 1080.81,578.00 1076.97,584.97"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="5.57" length="9.38" shape="1071.79,581.21 1073.18,578.68 1073.16,576.87 1071.71,575.79 1068.85,575.43"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="11.42" length="22.79" shape="1071.79,581.21 1074.67,575.92 1075.63,570.63 1074.67,565.34 1071.79,560.05"/>
        <lane id=":D1_7_1" index="1" speed="12.36" length="26.85" shape="1074.38,583.09 1077.78,576.86 1078.91,570.63 1077.78,564.40 1074.38,558.17"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="13.89" length="34.96" shape="684.44,1130.69 678.09,1137.40 670.83,1141.31 662.66,1142.41 653.59,1140.72"/>
        <lane id=":D2_0_1" index="1" speed="13.24" length="30.90" shape="681.85,1128.81 676.24,1134.74 669.82,1138.20 662.60,1139.17 654.58,1137.67"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.82" length="11.10" shape="681.85,1128.81 676.40,1134.61 673.40,1135.54"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.82" length="14.78" shape="673.40,1135.54 671.64,1136.08 667.57,1133.22 664.18,1126.01"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="5.57" length="9.38" shape="670.27,1124.04 671.50,1126.65 672.97,1127.69 674.70,1127.15 676.67,1125.05"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="8.82" length="25.88" shape="667.22,1125.03 668.72,1132.84 667.11,1137.56 662.39,1139.17 654.58,1137.67"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="5.57" length="9.38" shape="656.55,1131.59 659.39,1132.13 661.09,1131.54 661.68,1129.84 661.14,1127.00"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="11.42" length="22.79" shape="656.55,1131.59 662.47,1132.69 667.80,1131.97 672.53,1129.43 676.67,1125.05"/>
        <lane id=":D2_6_1" index="1" speed="12.36" length="26.85" shape="655.56,1134.63 662.54,1135.93 668.81,1135.09 674.38,1132.08 679.26,1126.93"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="13.89" length="34.96" shape="14.27,932.99 5.92,929.03 -0.03,923.33 -3.61,915.91 -4.80,906.75"/>
        <lane id=":D3_0_1" index="1" speed="13.24" length="30.90" shape="15.26,929.95 7.88,926.45 2.61,921.41 -0.55,914.85 -1.60,906.75"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.82" length="11.10" shape="15.26,929.95 8.05,926.56 6.24,923.99"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="8.82" length="14.78" shape="6.24,923.99 5.19,922.49 6.66,917.73 12.46,912.28"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="5.57" length="9.38" shape="16.22,917.46 14.12,919.43 13.58,921.16 14.62,922.63 17.23,923.86"/>
        <lane id=":D3_3_1" index="1" speed="7.38" length="17.63" shape="14.34,914.87 10.39,918.58 9.39,921.82 11.34,924.60 16.24,926.91"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.82" length="25.88" shape="14.34,914.87 7.37,918.70 2.38,918.63 -0.60,914.64 -1.60,906.75"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="5.57" length="9.38" shape="4.80,906.75 5.16,909.61 6.24,911.05 8.05,911.08 10.58,909.69"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="11.42" length="22.79" shape="4.80,906.75 5.58,912.72 7.91,917.56 11.79,921.28 17.23,923.86"/>
        <lane id=":D3_7_1" index="1" speed="12.36" length="26.85" shape="1.60,906.75 2.52,913.78 5.26,919.49 9.84,923.86 16.24,926.91"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="13.89" length="34.96" shape="-4.80,234.52 -3.61,225.36 -0.03,217.94 5.92,212.24 14.27,208.28"/>
        <lane id=":D4_0_1" index="1" speed="13.24" length="30.90" shape="-1.60,234.52 -0.55,226.42 2.61,219.86 7.88,214.82 15.26,211.32"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.82" length="11.10" shape="-1.60,234.52 -0.60,226.63 1.28,224.11"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.82" length="14.78" shape="1.28,224.11 2.38,222.64 7.37,222.57 14.34,226.40"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="5.57" length="9.38" shape="10.58,231.58 8.05,230.19 6.24,230.22 5.16,231.66 4.80,234.52"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="8.82" length="25.88" shape="12.46,228.99 6.66,223.54 5.19,218.78 8.05,214.71 15.26,211.32"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="5.57" length="9.38" shape="17.23,217.41 14.62,218.64 13.58,220.11 14.12,221.84 16.22,223.81"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="11.42" length="22.79" shape="17.23,217.41 11.79,219.99 7.91,223.71 5.58,228.55 4.80,234.52"/>
        <lane id=":D4_6_1" index="1" speed="12.36" length="26.85" shape="16.24,214.36 9.84,217.41 5.26,221.78 2.52,227.49 1.60,234.52"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.57" length="9.38" shape="676.67,16.22 674.70,14.12 672.97,13.58 671.50,14.62 670.27,17.23"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="11.42" length="22.79" shape="676.67,16.22 672.53,11.84 667.80,9.30 662.47,8.58 656.55,9.68"/>
        <lane id=":D5_1_1" index="1" speed="12.36" length="26.85" shape="679.26,14.34 674.38,9.19 668.81,6.18 662.54,5.34 655.56,6.64"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="13.89" length="34.96" shape="653.59,0.55 662.66,-1.14 670.83,-0.04 678.09,3.87 684.44,10.58"/>
        <lane id=":D5_3_1" index="1" speed="13.24" length="30.90" shape="654.58,3.60 662.60,2.10 669.82,3.07 676.24,6.53 681.85,12.46"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="8.82" length="11.10" shape="654.58,3.60 662.39,2.10 665.37,3.12"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="8.82" length="14.78" shape="665.37,3.12 667.11,3.71 668.72,8.43 667.22,16.24"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="5.57" length="9.38" shape="661.14,14.27 661.68,11.43 661.09,9.73 659.39,9.14 656.55,9.68"/>
        <lane id=":D5_6_1" index="1" speed="7.38" length="17.63" shape="664.18,15.26 665.20,9.93 664.10,6.72 660.89,5.62 655.56,6.64"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="8.82" length="25.88" shape="664.18,15.26 667.57,8.05 671.64,5.19 676.40,6.66 681.85,12.46"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="170.63" shape="498.22,565.83 668.85,565.83"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="170.63" shape="498.22,569.03 668.85,569.03"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="170.64" shape="493.93,581.33 546.66,743.62"/>
        <lane id="A1B2_1" index="1" speed="13.89" length="170.64" shape="490.89,582.32 543.61,744.60"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="170.63" shape="477.87,582.04 339.83,682.34"/>
        <lane id="A1B3_1" index="1" speed="13.89" length="170.63" shape="475.99,579.45 337.95,679.75"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.89" length="170.62" shape="472.23,566.98 334.19,466.70"/>
        <lane id="A1B4_1" index="1" speed="13.89" length="170.62" shape="474.11,564.40 336.07,464.11"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="13.89" length="170.63" shape="484.80,556.96 537.53,394.69"/>
        <lane id="A1B5_1" index="1" speed="13.89" length="170.63" shape="487.85,557.95 540.57,395.68"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="170.63" shape="668.85,575.43 498.22,575.43"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="170.63" shape="668.85,572.23 498.22,572.23"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="202.00" shape="679.56,586.85 560.83,750.27"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="202.00" shape="676.97,584.97 558.24,748.39"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="13.89" length="201.99" shape="671.79,560.05 553.06,396.64"/>
        <lane id="B1B5_1" index="1" speed="13.89" length="201.99" shape="674.38,558.17 555.65,394.76"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="176.18" shape="692.67,565.83 868.85,565.83"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="176.18" shape="692.67,569.03 868.85,569.03"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="170.64" shape="537.53,746.58 484.80,584.30"/>
        <lane id="B2A1_1" index="1" speed="13.89" length="170.64" shape="540.57,745.59 487.85,583.31"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="202.00" shape="553.06,744.63 671.79,581.21"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="202.00" shape="555.65,746.51 674.38,583.09"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="201.99" shape="529.98,760.30 337.88,697.87"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="201.99" shape="530.97,757.25 338.86,694.83"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="176.18" shape="554.02,766.27 608.47,933.83"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="176.18" shape="550.98,767.26 605.42,934.82"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="170.63" shape="334.19,674.57 472.23,574.28"/>
        <lane id="B3A1_1" index="1" speed="13.89" length="170.63" shape="336.07,677.16 474.11,576.86"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="201.99" shape="340.84,688.74 532.94,751.17"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="201.99" shape="339.85,691.79 531.95,754.21"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="201.99" shape="318.81,671.63 318.81,469.64"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="201.99" shape="322.01,671.63 322.01,469.64"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="176.19" shape="320.56,696.34 178.02,799.90"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="176.19" shape="318.68,693.75 176.14,797.31"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.89" length="170.62" shape="339.83,458.93 477.87,559.22"/>
        <lane id="B4A1_1" index="1" speed="13.89" length="170.62" shape="337.95,461.52 475.99,561.81"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="201.99" shape="328.41,469.64 328.41,671.63"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="201.99" shape="325.21,469.64 325.21,671.63"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="201.99" shape="337.88,443.40 529.98,380.97"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="201.99" shape="338.87,446.44 530.97,384.02"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="176.19" shape="314.91,452.70 172.38,349.14"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="176.19" shape="316.80,450.11 174.26,346.55"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="13.89" length="170.63" shape="546.66,397.65 493.93,559.93"/>
        <lane id="B5A1_1" index="1" speed="13.89" length="170.63" shape="543.61,396.66 490.89,558.94"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="13.89" length="201.99" shape="560.83,391.00 679.56,554.41"/>
        <lane id="B5B1_1" index="1" speed="13.89" length="201.99" shape="558.24,392.88 676.97,556.29"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="201.99" shape="532.94,390.10 340.84,452.53"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="201.99" shape="531.95,387.06 339.85,449.48"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="176.18" shape="544.89,372.03 599.34,204.48"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="176.18" shape="547.93,373.02 602.38,205.47"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="176.18" shape="868.85,575.43 692.67,575.43"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="176.18" shape="868.85,572.23 692.67,572.23"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="437.11" shape="879.56,586.85 622.64,940.48"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="437.11" shape="876.97,584.97 620.05,938.60"/>
    </edge>
    <edge id="C1C5" from="C1" to="C5" priority="-1">
        <lane id="C1C5_0" index="0" speed="13.89" length="437.10" shape="871.79,560.05 614.87,206.43"/>
        <lane id="C1C5_1" index="1" speed="13.89" length="437.10" shape="874.38,558.17 617.46,204.55"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="176.18" shape="892.67,565.83 1068.85,565.83"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="176.18" shape="892.67,569.03 1068.85,569.03"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="176.18" shape="599.34,936.79 544.89,769.24"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="176.18" shape="602.38,935.80 547.93,768.25"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="437.11" shape="614.87,934.84 871.79,581.21"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="437.11" shape="617.46,936.72 874.38,583.09"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="437.11" shape="591.79,950.51 176.07,815.43"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="437.11" shape="592.77,947.46 177.06,812.39"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="176.18" shape="615.83,956.48 670.27,1124.04"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="176.18" shape="612.79,957.47 667.22,1125.03"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="176.19" shape="172.38,792.13 314.91,688.57"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="176.19" shape="174.26,794.72 316.80,691.16"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="437.11" shape="179.03,806.30 594.75,941.38"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="437.11" shape="178.04,809.35 593.76,944.42"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="437.11" shape="157.00,789.19 157.00,352.08"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="437.11" shape="160.20,789.19 160.20,352.08"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="176.18" shape="158.75,813.90 16.22,917.46"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="176.18" shape="156.87,811.31 14.34,914.87"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="176.19" shape="178.02,341.37 320.56,444.93"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="176.19" shape="176.14,343.96 318.68,447.52"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="437.11" shape="166.60,352.08 166.60,789.19"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="437.11" shape="163.40,352.08 163.40,789.19"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="437.11" shape="176.07,325.84 591.79,190.76"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="437.11" shape="177.06,328.88 592.77,193.81"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="176.18" shape="153.10,335.14 10.58,231.58"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="176.18" shape="154.99,332.55 12.46,228.99"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="176.18" shape="608.47,207.44 554.02,375.00"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="176.18" shape="605.42,206.45 550.98,374.01"/>
    </edge>
    <edge id="C5C1" from="C5" to="C1" priority="-1">
        <lane id="C5C1_0" index="0" speed="13.89" length="437.10" shape="622.64,200.79 879.56,554.41"/>
        <lane id="C5C1_1" index="1" speed="13.89" length="437.10" shape="620.05,202.67 876.97,556.29"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="437.11" shape="594.75,199.89 179.03,334.97"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="437.11" shape="593.76,196.85 178.04,331.92"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="176.18" shape="606.70,181.82 661.14,14.27"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="176.18" shape="609.74,182.81 664.18,15.26"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="176.18" shape="1068.85,575.43 892.67,575.43"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="176.18" shape="1068.85,572.23 892.67,572.23"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="672.23" shape="1079.56,586.85 684.44,1130.69"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="672.23" shape="1076.97,584.97 681.85,1128.81"/>
    </edge>
    <edge id="D1D5" from="D1" to="D5" priority="-1">
        <lane id="D1D5_0" index="0" speed="13.89" length="672.22" shape="1071.79,560.05 676.67,16.22"/>
        <lane id="D1D5_1" index="1" speed="13.89" length="672.22" shape="1074.38,558.17 679.26,14.34"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="176.18" shape="661.14,1127.00 606.70,959.45"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="176.18" shape="664.18,1126.01 609.74,958.46"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="672.23" shape="676.67,1125.05 1071.79,581.21"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="672.23" shape="679.26,1126.93 1074.38,583.09"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="672.22" shape="653.59,1140.72 14.27,932.99"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="672.22" shape="654.58,1137.67 15.26,929.95"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="176.18" shape="10.58,909.69 153.10,806.13"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="176.18" shape="12.46,912.28 154.99,808.72"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="672.22" shape="17.23,923.86 656.55,1131.59"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="672.22" shape="16.24,926.91 655.56,1134.63"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="672.23" shape="-4.80,906.75 -4.80,234.52"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="672.23" shape="-1.60,906.75 -1.60,234.52"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="176.18" shape="16.22,223.81 158.75,327.37"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="176.18" shape="14.34,226.40 156.87,329.96"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="672.23" shape="4.80,234.52 4.80,906.75"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="672.23" shape="1.60,234.52 1.60,906.75"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="672.22" shape="14.27,208.28 653.59,0.55"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="672.22" shape="15.26,211.32 654.58,3.60"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="176.18" shape="670.27,17.23 615.83,184.79"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="176.18" shape="667.22,16.24 612.79,183.80"/>
    </edge>
    <edge id="D5D1" from="D5" to="D1" priority="-1">
        <lane id="D5D1_0" index="0" speed="13.89" length="672.22" shape="684.44,10.58 1079.56,554.41"/>
        <lane id="D5D1_1" index="1" speed="13.89" length="672.22" shape="681.85,12.46 1076.97,556.29"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="672.22" shape="656.55,9.68 17.23,217.41"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="672.22" shape="655.56,6.64 16.24,214.36"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="21" state="ggGGgrrrrrGGGgggrrrrrrrrrrrr"/>
        <phase duration="3"  state="ggyygrrrrryyygggrrrrrrrrrrrr"/>
        <phase duration="6"  state="ggrrGrrrrrrrrGGgrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyrryrrrrrrrryyyrrrrrrrrrrrr"/>
        <phase duration="21" state="rrrrrggGGgrrrrrrGGGgggrrrrrr"/>
        <phase duration="3"  state="rrrrrggyygrrrrrryyygggrrrrrr"/>
        <phase duration="6"  state="rrrrrggrrGrrrrrrrrrGGgrrrrrr"/>
        <phase duration="3"  state="rrrrryyrryrrrrrrrrryyyrrrrrr"/>
        <phase duration="21" state="GrrrrrrrrrrrrrrrrrrrrrGGGGGG"/>
        <phase duration="3"  state="yrrrrrrrrrrrrrrrrrrrrryyyyyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="485.41" y="570.63" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B5A1_0 B5A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_28_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_29_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_13_0 :A1_13_1 :A1_30_0 :A1_16_0 :A1_17_0 :A1_17_1 :A1_19_0 :A1_19_1 :A1_31_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_25_1 :A1_27_0" shape="483.28,584.79 495.45,580.83 495.21,578.72 495.53,577.98 496.13,577.45 497.03,577.14 498.22,577.03 498.22,564.23 496.13,563.81 495.53,563.28 495.21,562.54 495.19,561.59 495.45,560.43 483.28,556.47 482.23,558.32 481.55,558.74 480.74,558.81 479.83,558.54 478.81,557.92 471.29,568.28 472.72,569.85 472.90,570.63 472.72,571.41 472.18,572.20 471.29,572.98 478.81,583.34 480.74,582.45 481.55,582.52 482.23,582.94 482.81,583.69">
        <request index="0"  response="0000000000000110000000000000" foes="0000000000000110000001000000" cont="0"/>
        <request index="1"  response="0000001000000110000000000000" foes="1111111000000110000111000000" cont="0"/>
        <request index="2"  response="0000000000000000000000000000" foes="1111100111111110001111000000" cont="0"/>
        <request index="3"  response="0000000000000000001000000000" foes="1111100111111110001111000000" cont="0"/>
        <request index="4"  response="0000000000000001101000000000" foes="1110000111100001101111000000" cont="1"/>
        <request index="5"  response="0000000110000001100000000000" foes="0000000110000001100000000000" cont="0"/>
        <request index="6"  response="0000000110000111100000011111" foes="1000000110000111100000011111" cont="0"/>
        <request index="7"  response="0110000000001111100000011110" foes="0111111110001111100000011110" cont="0"/>
        <request index="8"  response="0110000000001111100000011110" foes="0111111110001111100000011110" cont="0"/>
        <request index="9"  response="0111100001101111100000011100" foes="0111100001101111100000011100" cont="1"/>
        <request index="10" response="0000000000000000000000000000" foes="0110000001100000000000000000" cont="0"/>
        <request index="11" response="0000000000000000001000000000" foes="1110000111100000001111110000" cont="0"/>
        <request index="12" response="0000000000000000001000000000" foes="1110000111100000001111110000" cont="0"/>
        <request index="13" response="0000000000000000001000001100" foes="1110001111100000001111001111" cont="0"/>
        <request index="14" response="0000001000000000001000001100" foes="1110001111100000001111001111" cont="0"/>
        <request index="15" response="0000001000000000001000001100" foes="0001101111100000001110001100" cont="1"/>
        <request index="16" response="0000000000000000000000001100" foes="0001100000000000000000001100" cont="0"/>
        <request index="17" response="0110000000001111110000011100" foes="0111100000001111111000011100" cont="0"/>
        <request index="18" response="0110000000001111110000011100" foes="0111100000001111111000011100" cont="0"/>
        <request index="19" response="0000000000001111100110011100" foes="1111100000001111100111111100" cont="0"/>
        <request index="20" response="0000000000001111100110011100" foes="1111100000001111100111111100" cont="0"/>
        <request index="21" response="0110000000001110000110000010" foes="1111100000001110000110000010" cont="1"/>
        <request index="22" response="0000000000000000000110000010" foes="0000000000000000000110000010" cont="0"/>
        <request index="23" response="0000001111111000000110001110" foes="0000001111111000001110001110" cont="0"/>
        <request index="24" response="0000001111111000001110001110" foes="0000001111111000001110001110" cont="0"/>
        <request index="25" response="0000001110000111111000011110" foes="0000001111100111111110011110" cont="0"/>
        <request index="26" response="0000001110000111111000011110" foes="0000001111100111111110011110" cont="0"/>
        <request index="27" response="0000001110000111100001011110" foes="0000001110000111100001011110" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="685.41" y="570.63" incLanes="C1B1_0 C1B1_1 B5B1_0 B5B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_14_0 :B1_4_0 :B1_5_0 :B1_15_0 :B1_7_0 :B1_8_0 :B1_8_1 :B1_16_0 :B1_11_0 :B1_12_0 :B1_17_0" shape="692.67,577.03 692.67,564.23 689.58,563.03 687.72,561.54 685.64,559.45 683.35,556.76 680.85,553.47 670.50,560.99 671.36,562.79 671.26,563.42 670.81,563.87 670.01,564.14 668.85,564.23 668.85,577.03 670.81,577.39 671.26,577.84 671.36,578.47 671.11,579.28 670.50,580.27 680.85,587.79 683.35,584.50 685.64,581.81 687.72,579.72 689.58,578.23 691.23,577.33">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="547.21" y="760.85" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_14_0 :B2_4_0 :B2_5_0 :B2_15_0 :B2_7_0 :B2_8_0 :B2_8_1 :B2_16_0 :B2_11_0 :B2_12_0 :B2_17_0" shape="543.37,769.73 555.54,765.78 555.72,762.47 556.57,760.23 557.92,757.61 559.77,754.61 562.12,751.21 551.77,743.69 550.32,745.06 549.69,745.17 549.13,744.88 548.62,744.19 548.18,743.12 536.01,747.08 536.27,749.05 535.98,749.62 535.41,749.91 534.57,749.92 533.44,749.65 529.48,761.82 533.38,763.18 536.65,764.52 539.28,765.85 541.28,767.16 542.64,768.46">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="323.61" y="688.19" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_14_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_15_0 :B3_7_0 :B3_8_0 :B3_16_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_17_0" shape="337.38,699.39 341.34,687.22 339.58,686.27 339.29,685.71 339.39,685.08 339.89,684.39 340.77,683.63 333.25,673.28 331.45,674.14 330.82,674.04 330.37,673.59 330.10,672.79 330.01,671.63 317.21,671.63 317.12,675.76 316.85,679.28 316.40,682.19 315.77,684.50 314.96,686.19 313.97,687.28 321.50,697.64 324.70,696.79 327.09,696.90 330.00,697.37 333.43,698.20">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="323.61" y="453.08" incLanes="B3B4_0 B3B4_1 A1B4_0 A1B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_14_0 :B4_3_0 :B4_4_0 :B4_4_1 :B4_15_0 :B4_7_0 :B4_8_0 :B4_16_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_17_0" shape="317.21,469.64 330.01,469.64 330.37,467.68 330.82,467.23 331.45,467.13 332.26,467.38 333.25,467.99 340.77,457.64 339.39,456.19 339.29,455.56 339.58,455.00 340.27,454.49 341.34,454.05 337.38,441.88 333.43,443.07 330.00,443.90 327.09,444.37 324.70,444.48 322.84,444.24 321.50,443.63 313.97,453.99 315.77,456.77 316.40,459.08 316.85,461.99 317.12,465.51">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="547.21" y="380.42" incLanes="B1B5_0 B1B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1 A1B5_0 A1B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_14_0 :B5_3_0 :B5_4_0 :B5_4_1 :B5_15_0 :B5_7_0 :B5_8_0 :B5_16_0 :B5_10_0 :B5_11_0 :B5_11_1 :B5_17_0" shape="551.77,397.58 562.12,390.06 559.77,386.66 557.92,383.66 556.57,381.04 555.72,378.80 555.38,376.95 555.54,375.49 543.37,371.54 541.28,374.11 539.28,375.42 536.65,376.75 533.38,378.09 529.48,379.45 533.44,391.62 535.41,391.36 535.98,391.65 536.27,392.22 536.28,393.06 536.01,394.19 548.18,398.15 549.13,396.39 549.69,396.10 550.32,396.20 551.01,396.70">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="885.41" y="570.63" incLanes="D1C1_0 D1C1_1 C5C1_0 C5C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_14_0 :C1_4_0 :C1_5_0 :C1_15_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_16_0 :C1_11_0 :C1_12_0 :C1_17_0" shape="892.67,577.03 892.67,564.23 889.58,563.03 887.72,561.54 885.64,559.45 883.35,556.76 880.85,553.47 870.50,560.99 871.36,562.79 871.26,563.42 870.81,563.87 870.01,564.14 868.85,564.23 868.85,577.03 870.81,577.39 871.26,577.84 871.36,578.47 871.11,579.28 870.50,580.27 880.85,587.79 883.35,584.50 885.64,581.81 887.72,579.72 889.58,578.23 891.23,577.33">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="609.02" y="951.06" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_14_0 :C2_4_0 :C2_5_0 :C2_15_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_16_0 :C2_11_0 :C2_12_0 :C2_17_0" shape="605.18,959.94 617.35,955.99 617.53,952.68 618.38,950.44 619.73,947.82 621.58,944.82 623.93,941.42 613.58,933.90 612.13,935.28 611.50,935.38 610.94,935.09 610.43,934.40 609.99,933.33 597.82,937.29 598.08,939.26 597.79,939.83 597.22,940.12 596.38,940.13 595.25,939.86 591.29,952.03 595.19,953.39 598.46,954.74 601.09,956.06 603.08,957.37 604.45,958.67">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="161.80" y="805.75" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_14_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_15_0 :C3_7_0 :C3_8_0 :C3_16_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_17_0" shape="175.57,816.95 179.53,804.78 177.77,803.83 177.48,803.27 177.58,802.64 178.08,801.95 178.96,801.19 171.44,790.84 169.64,791.70 169.01,791.60 168.56,791.15 168.29,790.35 168.20,789.19 155.40,789.19 155.31,793.32 155.04,796.84 154.59,799.75 153.96,802.06 153.15,803.75 152.16,804.84 159.69,815.20 162.89,814.35 165.28,814.46 168.19,814.93 171.62,815.76">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="161.80" y="335.52" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_14_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_15_0 :C4_7_0 :C4_8_0 :C4_16_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_17_0" shape="155.40,352.08 168.20,352.08 168.56,350.12 169.01,349.67 169.64,349.57 170.45,349.82 171.44,350.43 178.96,340.08 177.58,338.63 177.48,338.00 177.77,337.44 178.46,336.93 179.53,336.49 175.57,324.32 171.62,325.51 168.19,326.34 165.28,326.81 162.89,326.92 161.03,326.68 159.69,326.07 152.16,336.43 153.96,339.21 154.59,341.52 155.04,344.43 155.31,347.95">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="609.02" y="190.21" incLanes="C1C5_0 C1C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_14_0 :C5_3_0 :C5_4_0 :C5_4_1 :C5_15_0 :C5_7_0 :C5_8_0 :C5_16_0 :C5_10_0 :C5_11_0 :C5_11_1 :C5_17_0" shape="613.58,207.37 623.93,199.85 621.58,196.45 619.73,193.45 618.38,190.83 617.53,188.59 617.19,186.74 617.35,185.28 605.18,181.33 603.08,183.90 601.09,185.21 598.46,186.53 595.19,187.88 591.29,189.24 595.25,201.41 597.22,201.15 597.79,201.44 598.08,202.01 598.09,202.85 597.82,203.98 609.99,207.94 610.94,206.18 611.50,205.89 612.13,205.99 612.82,206.49">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="1085.41" y="570.63" incLanes="D5D1_0 D5D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_0_1 :D1_9_0 :D1_3_0 :D1_3_1 :D1_5_0 :D1_6_0 :D1_7_0 :D1_7_1" shape="1080.85,553.47 1070.50,560.99 1071.36,562.79 1071.26,563.42 1070.81,563.87 1070.01,564.14 1068.85,564.23 1068.85,577.03 1070.81,577.39 1071.26,577.84 1071.36,578.47 1071.11,579.28 1070.50,580.27 1080.85,587.79 1084.32,582.07 1086.39,576.35 1087.09,570.63 1086.39,564.91 1084.32,559.19">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="670.82" y="1141.27" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_0_1 :D2_8_0 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_6_1" shape="685.73,1131.63 675.38,1124.11 673.93,1125.49 673.30,1125.59 672.74,1125.30 672.23,1124.61 671.79,1123.54 659.62,1127.50 659.88,1129.47 659.59,1130.04 659.02,1130.33 658.18,1130.34 657.05,1130.07 653.09,1142.24 659.60,1143.77 665.68,1143.97 671.34,1142.87 676.56,1140.44 681.36,1136.69">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="0.00" y="923.31" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_9_0 :D3_3_0 :D3_3_1 :D3_5_0 :D3_6_0 :D3_7_0 :D3_7_1" shape="13.77,934.51 17.73,922.34 15.97,921.39 15.68,920.83 15.78,920.20 16.28,919.51 17.16,918.75 9.64,908.40 7.84,909.26 7.21,909.16 6.76,908.71 6.49,907.91 6.40,906.75 -6.40,906.75 -5.84,913.41 -4.16,919.26 -1.36,924.30 2.57,928.52 7.61,931.92">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="0.00" y="217.96" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_0_1 :D4_8_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_6_1" shape="-6.40,234.52 6.40,234.52 6.76,232.56 7.21,232.11 7.84,232.01 8.65,232.26 9.64,232.87 17.16,222.52 15.78,221.07 15.68,220.44 15.97,219.88 16.66,219.37 17.73,218.93 13.77,206.76 7.61,209.35 2.57,212.75 -1.36,216.97 -4.16,222.01 -5.84,227.86">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="D5" type="traffic_light" x="670.82" y="0.00" incLanes="D1D5_0 D1D5_1 D4D5_0 D4D5_1 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_3_0 :D5_3_1 :D5_9_0 :D5_6_0 :D5_6_1 :D5_8_0" shape="675.38,17.16 685.73,9.64 681.36,4.57 676.56,0.83 671.34,-1.60 665.68,-2.70 659.60,-2.50 653.09,-0.97 657.05,11.20 659.02,10.94 659.59,11.23 659.88,11.80 659.89,12.64 659.62,13.77 671.79,17.73 672.74,15.97 673.30,15.68 673.93,15.78 674.62,16.28">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>

    <junction id=":A1_28_0" type="internal" x="486.76" y="577.06" incLanes=":A1_4_0 B5A1_0 B5A1_1" intLanes=":A1_6_0 :A1_7_0 :A1_7_1 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_17_0 :A1_17_1 :A1_19_0 :A1_19_1 :A1_25_0 :A1_25_1 :A1_27_0"/>
    <junction id=":A1_29_0" type="internal" x="491.94" y="571.34" incLanes=":A1_9_0 B4A1_0 B4A1_1" intLanes=":A1_2_0 :A1_2_1 :A1_4_0 :A1_11_0 :A1_11_1 :A1_13_0 :A1_13_1 :A1_15_0 :A1_16_0 :A1_17_0 :A1_17_1 :A1_23_0 :A1_23_1 :A1_25_0 :A1_25_1"/>
    <junction id=":A1_30_0" type="internal" x="489.31" y="562.18" incLanes=":A1_15_0 B2A1_0 B2A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_7_0 :A1_7_1 :A1_9_0 :A1_17_0 :A1_17_1 :A1_19_0 :A1_19_1 :A1_21_0 :A1_22_0 :A1_23_0 :A1_23_1"/>
    <junction id=":A1_31_0" type="internal" x="478.57" y="564.31" incLanes=":A1_21_0 B1A1_0 B1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_13_0 :A1_13_1 :A1_15_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_25_1 :A1_27_0"/>
    <junction id=":B1_14_0" type="internal" x="689.26" y="571.51" incLanes=":B1_3_0 A1B1_0 A1B1_1" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_8_1 :B1_12_0 :B1_13_0"/>
    <junction id=":B1_15_0" type="internal" x="680.48" y="568.43" incLanes=":B1_6_0 B2B1_0" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_8_0 :B1_8_1 :B1_10_0 :B1_11_0 :B1_12_0"/>
    <junction id=":B1_16_0" type="internal" x="674.45" y="569.74" incLanes=":B1_10_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_6_0 :B1_12_0 :B1_13_0"/>
    <junction id=":B1_17_0" type="internal" x="676.78" y="580.12" incLanes=":B1_13_0 B5B1_0 B5B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_8_0 :B1_8_1 :B1_10_0"/>
    <junction id=":B2_14_0" type="internal" x="547.56" y="764.78" incLanes=":B2_3_0 A1B2_0 A1B2_1" intLanes=":B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_8_1 :B2_12_0 :B2_13_0"/>
    <junction id=":B2_15_0" type="internal" x="547.78" y="755.48" incLanes=":B2_6_0 B3B2_0" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_8_0 :B2_8_1 :B2_10_0 :B2_11_0 :B2_12_0"/>
    <junction id=":B2_16_0" type="internal" x="544.67" y="750.15" incLanes=":B2_10_0 C2B2_0 C2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_6_0 :B2_12_0 :B2_13_0"/>
    <junction id=":B2_17_0" type="internal" x="535.52" y="755.58" incLanes=":B2_13_0 B1B2_0 B1B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_8_0 :B2_8_1 :B2_10_0"/>
    <junction id=":B3_14_0" type="internal" x="328.89" y="687.07" incLanes=":B3_2_0 B4B3_0" intLanes=":B3_4_0 :B3_4_1 :B3_6_0 :B3_7_0 :B3_8_0 :B3_11_0 :B3_11_1 :B3_13_0"/>
    <junction id=":B3_15_0" type="internal" x="333.00" y="682.47" incLanes=":B3_6_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_11_1"/>
    <junction id=":B3_16_0" type="internal" x="325.01" y="675.44" incLanes=":B3_9_0 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_4_1 :B3_6_0 :B3_11_0 :B3_11_1 :B3_13_0"/>
    <junction id=":B3_17_0" type="internal" x="319.98" y="689.74" incLanes=":B3_13_0 A1B3_0 A1B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_8_0 :B3_9_0"/>
    <junction id=":B4_14_0" type="internal" x="326.30" y="457.76" incLanes=":B4_2_0 B5B4_0" intLanes=":B4_4_0 :B4_4_1 :B4_6_0 :B4_7_0 :B4_8_0 :B4_11_0 :B4_11_1 :B4_13_0"/>
    <junction id=":B4_15_0" type="internal" x="331.95" y="460.24" incLanes=":B4_6_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_2_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_11_1"/>
    <junction id=":B4_16_0" type="internal" x="336.16" y="450.48" incLanes=":B4_9_0 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_4_1 :B4_6_0 :B4_11_0 :B4_11_1 :B4_13_0"/>
    <junction id=":B4_17_0" type="internal" x="321.02" y="450.11" incLanes=":B4_13_0 A1B4_0 A1B4_1" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_4_1 :B4_8_0 :B4_9_0"/>
    <junction id=":B5_14_0" type="internal" x="553.57" y="391.56" incLanes=":B5_2_0 B4B5_0 B4B5_1" intLanes=":B5_4_0 :B5_4_1 :B5_6_0 :B5_7_0 :B5_8_0 :B5_11_0 :B5_11_1 :B5_13_0"/>
    <junction id=":B5_15_0" type="internal" x="549.24" y="377.03" incLanes=":B5_6_0 A1B5_0 A1B5_1" intLanes=":B5_1_0 :B5_2_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0 :B5_11_1"/>
    <junction id=":B5_16_0" type="internal" x="543.60" y="384.43" incLanes=":B5_9_0 B1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_4_0 :B5_4_1 :B5_6_0 :B5_11_0 :B5_11_1 :B5_13_0"/>
    <junction id=":B5_17_0" type="internal" x="542.98" y="390.56" incLanes=":B5_13_0 C5B5_0 C5B5_1" intLanes=":B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_4_1 :B5_8_0 :B5_9_0"/>
    <junction id=":C1_14_0" type="internal" x="889.26" y="571.51" incLanes=":C1_3_0 B1C1_0 B1C1_1" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_15_0" type="internal" x="880.48" y="568.43" incLanes=":C1_6_0 C2C1_0" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_8_0 :C1_8_1 :C1_10_0 :C1_11_0 :C1_12_0"/>
    <junction id=":C1_16_0" type="internal" x="874.45" y="569.74" incLanes=":C1_10_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_6_0 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_17_0" type="internal" x="876.78" y="580.12" incLanes=":C1_13_0 C5C1_0 C5C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_8_0 :C1_8_1 :C1_10_0"/>
    <junction id=":C2_14_0" type="internal" x="609.37" y="954.99" incLanes=":C2_3_0 B2C2_0 B2C2_1" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_15_0" type="internal" x="609.59" y="945.69" incLanes=":C2_6_0 C3C2_0" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_8_0 :C2_8_1 :C2_10_0 :C2_11_0 :C2_12_0"/>
    <junction id=":C2_16_0" type="internal" x="606.48" y="940.36" incLanes=":C2_10_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_6_0 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_17_0" type="internal" x="597.33" y="945.79" incLanes=":C2_13_0 C1C2_0 C1C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_8_0 :C2_8_1 :C2_10_0"/>
    <junction id=":C3_14_0" type="internal" x="167.08" y="804.63" incLanes=":C3_2_0 C4C3_0" intLanes=":C3_4_0 :C3_4_1 :C3_6_0 :C3_7_0 :C3_8_0 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_15_0" type="internal" x="171.19" y="800.03" incLanes=":C3_6_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_11_1"/>
    <junction id=":C3_16_0" type="internal" x="163.20" y="793.00" incLanes=":C3_9_0 C2C3_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_17_0" type="internal" x="158.17" y="807.30" incLanes=":C3_13_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_8_0 :C3_9_0"/>
    <junction id=":C4_14_0" type="internal" x="164.49" y="340.20" incLanes=":C4_2_0 C5C4_0" intLanes=":C4_4_0 :C4_4_1 :C4_6_0 :C4_7_0 :C4_8_0 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_15_0" type="internal" x="170.14" y="342.68" incLanes=":C4_6_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_11_1"/>
    <junction id=":C4_16_0" type="internal" x="174.35" y="332.92" incLanes=":C4_9_0 C3C4_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_4_1 :C4_6_0 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_17_0" type="internal" x="159.21" y="332.55" incLanes=":C4_13_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_8_0 :C4_9_0"/>
    <junction id=":C5_14_0" type="internal" x="615.38" y="201.35" incLanes=":C5_2_0 C4C5_0 C4C5_1" intLanes=":C5_4_0 :C5_4_1 :C5_6_0 :C5_7_0 :C5_8_0 :C5_11_0 :C5_11_1 :C5_13_0"/>
    <junction id=":C5_15_0" type="internal" x="611.05" y="186.83" incLanes=":C5_6_0 B5C5_0 B5C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0 :C5_11_1"/>
    <junction id=":C5_16_0" type="internal" x="605.41" y="194.22" incLanes=":C5_9_0 C1C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_4_0 :C5_4_1 :C5_6_0 :C5_11_0 :C5_11_1 :C5_13_0"/>
    <junction id=":C5_17_0" type="internal" x="604.78" y="200.35" incLanes=":C5_13_0 D5C5_0 D5C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_4_1 :C5_8_0 :C5_9_0"/>
    <junction id=":D1_9_0" type="internal" x="1080.76" y="566.41" incLanes=":D1_2_0 D2D1_0 D2D1_1" intLanes=":D1_5_0 :D1_7_0 :D1_7_1"/>
    <junction id=":D2_8_0" type="internal" x="673.40" y="1135.54" incLanes=":D2_2_0 D3D2_0 D3D2_1" intLanes=":D2_4_0 :D2_6_0 :D2_6_1"/>
    <junction id=":D3_9_0" type="internal" x="6.24" y="923.99" incLanes=":D3_2_0 D4D3_0 D4D3_1" intLanes=":D3_5_0 :D3_7_0 :D3_7_1"/>
    <junction id=":D4_8_0" type="internal" x="1.28" y="224.11" incLanes=":D4_2_0 D5D4_0 D5D4_1" intLanes=":D4_4_0 :D4_6_0 :D4_6_1"/>
    <junction id=":D5_9_0" type="internal" x="665.37" y="3.12" incLanes=":D5_5_0 D1D5_0 D1D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_8_0"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="r" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_1" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="l" state="o"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="r" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_1" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="l" state="o"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_1" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="l" state="o"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="s" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_4_1" tl="B4" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B4" to="B4B5" fromLane="1" toLane="1" via=":B4_6_0" tl="B4" linkIndex="6" dir="l" state="o"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_10_0" tl="B5" linkIndex="10" dir="r" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_11_0" tl="B5" linkIndex="11" dir="s" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_11_1" tl="B5" linkIndex="12" dir="s" state="O"/>
    <connection from="A1B5" to="B5B1" fromLane="1" toLane="1" via=":B5_13_0" tl="B5" linkIndex="13" dir="l" state="o"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="L" state="o"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="l" state="o"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="1" via=":B5_1_0" tl="B5" linkIndex="1" dir="R" state="o"/>
    <connection from="B1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_2_0" tl="B5" linkIndex="2" dir="l" state="o"/>
    <connection from="B1C1" to="C1C5" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="r" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="s" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_1" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="l" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_2_1" tl="A1" linkIndex="3" dir="s" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="r" state="o"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="R" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="L" state="o"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="s" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_1" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="l" state="o"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_22_0" tl="A1" linkIndex="22" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_23_0" tl="A1" linkIndex="23" dir="R" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="1" toLane="1" via=":A1_23_1" tl="A1" linkIndex="24" dir="R" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="0" via=":A1_25_0" tl="A1" linkIndex="25" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_25_1" tl="A1" linkIndex="26" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_27_0" tl="A1" linkIndex="27" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="R" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="L" state="o"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_1" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="l" state="o"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="R" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_17_1" tl="A1" linkIndex="18" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="s" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_19_1" tl="A1" linkIndex="20" dir="s" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_21_0" tl="A1" linkIndex="21" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="R" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_7_0" tl="B5" linkIndex="7" dir="r" state="o"/>
    <connection from="B4B5" to="B5B1" fromLane="1" toLane="1" via=":B5_8_0" tl="B5" linkIndex="8" dir="L" state="o"/>
    <connection from="B4B5" to="B5A1" fromLane="1" toLane="1" via=":B5_9_0" tl="B5" linkIndex="9" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_1" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="l" state="o"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="r" state="O"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="R" state="O"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="1" via=":A1_11_1" tl="A1" linkIndex="12" dir="R" state="O"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B5B1" to="B1C1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="L" state="o"/>
    <connection from="B5B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="r" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="R" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_10_0" tl="C5" linkIndex="10" dir="r" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_11_0" tl="C5" linkIndex="11" dir="s" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_11_1" tl="C5" linkIndex="12" dir="s" state="O"/>
    <connection from="B5C5" to="C5C1" fromLane="1" toLane="1" via=":C5_13_0" tl="C5" linkIndex="13" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="C1B1" to="B1B5" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C5" to="C5C4" fromLane="0" toLane="1" via=":C5_1_0" tl="C5" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C5" to="C5D5" fromLane="1" toLane="1" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="C1D1" to="D1D5" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1D1" to="D1D5" fromLane="1" toLane="1" via=":D1_3_1" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="r" state="o"/>
    <connection from="C2C1" to="C1C5" fromLane="0" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="r" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="s" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_11_1" tl="B3" linkIndex="12" dir="s" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_3_1" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="r" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="s" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_11_1" tl="B4" linkIndex="12" dir="s" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_7_0" tl="C5" linkIndex="7" dir="r" state="o"/>
    <connection from="C4C5" to="C5C1" fromLane="1" toLane="1" via=":C5_8_0" tl="C5" linkIndex="8" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_9_0" tl="C5" linkIndex="9" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="l" state="o"/>
    <connection from="C5B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" tl="B5" linkIndex="3" dir="r" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="s" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="1" toLane="1" via=":B5_4_1" tl="B5" linkIndex="5" dir="s" state="O"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_6_0" tl="B5" linkIndex="6" dir="l" state="o"/>
    <connection from="C5C1" to="C1D1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="C5C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="L" state="o"/>
    <connection from="C5C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_6_0" tl="D5" linkIndex="6" dir="r" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_6_1" tl="D5" linkIndex="7" dir="r" state="o"/>
    <connection from="C5D5" to="D5D1" fromLane="1" toLane="1" via=":D5_8_0" tl="D5" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="D1C1" to="C1C5" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="L" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_0_1" tl="D2" linkIndex="1" dir="L" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="R" state="O"/>
    <connection from="D1D5" to="D5D4" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="R" state="O"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="O"/>
    <connection from="D2D1" to="D1D5" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="R" state="O"/>
    <connection from="D2D1" to="D1D5" fromLane="1" toLane="1" via=":D1_7_1" tl="D1" linkIndex="8" dir="R" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="L" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_0_1" tl="D3" linkIndex="1" dir="L" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="r" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="s" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_1" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="R" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_6_1" tl="D2" linkIndex="7" dir="R" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="L" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_0_1" tl="D4" linkIndex="1" dir="L" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="r" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="s" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_1" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="R" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_1" tl="D3" linkIndex="8" dir="R" state="O"/>
    <connection from="D4D5" to="D5D1" fromLane="0" toLane="0" via=":D5_3_0" tl="D5" linkIndex="3" dir="L" state="O"/>
    <connection from="D4D5" to="D5D1" fromLane="1" toLane="1" via=":D5_3_1" tl="D5" linkIndex="4" dir="L" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_5_0" tl="D5" linkIndex="5" dir="l" state="o"/>
    <connection from="D5C5" to="C5C1" fromLane="0" toLane="0" via=":C5_3_0" tl="C5" linkIndex="3" dir="r" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="s" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_4_1" tl="C5" linkIndex="5" dir="s" state="O"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_6_0" tl="C5" linkIndex="6" dir="l" state="o"/>
    <connection from="D5D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="L" state="O"/>
    <connection from="D5D1" to="D1D2" fromLane="1" toLane="1" via=":D1_0_1" tl="D1" linkIndex="1" dir="L" state="O"/>
    <connection from="D5D1" to="D1C1" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="R" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_6_1" tl="D4" linkIndex="7" dir="R" state="O"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_28_0" dir="l" state="m"/>
    <connection from=":A1_28" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B5" fromLane="0" toLane="1" via=":A1_29_0" dir="l" state="m"/>
    <connection from=":A1_29" to="A1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_13" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B4" fromLane="0" toLane="1" via=":A1_30_0" dir="l" state="m"/>
    <connection from=":A1_30" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_16" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_17" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_17" to="A1B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_21" to="A1B3" fromLane="0" toLane="1" via=":A1_31_0" dir="l" state="m"/>
    <connection from=":A1_31" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_22" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_23" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_23" to="A1B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_25" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_25" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_27" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B5" fromLane="0" toLane="1" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_7" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_10" to="B1B2" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_12" to="B1B5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_14_0" dir="l" state="m"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_10" to="B2B3" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_11" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_6" to="B3B4" fromLane="0" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_7" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_10" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_11" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="1" via=":B4_14_0" dir="l" state="m"/>
    <connection from=":B4_14" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_6" to="B4B5" fromLane="0" toLane="1" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_7" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B4_9" to="B4C4" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_10" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_11" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4B3" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="1" via=":B5_14_0" dir="l" state="m"/>
    <connection from=":B5_14" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_6" to="B5B4" fromLane="0" toLane="1" via=":B5_15_0" dir="l" state="m"/>
    <connection from=":B5_15" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_7" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_8" to="B5B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B5_9" to="B5A1" fromLane="0" toLane="1" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_10" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_11" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_13" to="B5B1" fromLane="0" toLane="1" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C5" fromLane="0" toLane="1" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_7" to="C1C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_12" to="C1C5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="0" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_10" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_6" to="C4C5" fromLane="0" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C4_9" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_10" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4C3" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="1" via=":C5_14_0" dir="l" state="m"/>
    <connection from=":C5_14" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_3" to="C5C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_6" to="C5C4" fromLane="0" toLane="1" via=":C5_15_0" dir="l" state="m"/>
    <connection from=":C5_15" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_8" to="C5C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_10" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_11" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_13" to="C5C1" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D1_2" to="D1C1" fromLane="0" toLane="1" via=":D1_9_0" dir="l" state="m"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_7" to="D1D5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D2_2" to="D2C2" fromLane="0" toLane="1" via=":D2_8_0" dir="l" state="m"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_6" to="D2D1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="1" via=":D3_9_0" dir="l" state="m"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_5" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="1" via=":D4_8_0" dir="l" state="m"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_6" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_6" to="D4D3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_3" to="D5D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_3" to="D5D1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="1" via=":D5_9_0" dir="l" state="m"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D5_8" to="D5D1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
