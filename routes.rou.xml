<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20 03:21:14.192000 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="data/networks/hilly/hilly.net.xml"/>
    <output-trip-file value="data/networks/hilly/hilly.rou.xml"/>
    <fringe-factor value="10"/>
    <seed value="1"/>
    <min-distance value="300.0"/>
    <period value="2.5"/>
</configuration>
-->

<!-- generated on 2026-12-20T03:21:13.015239+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="data/networks/hilly/hilly.net.xml"/>
        <route-files value="data/networks/hilly/hilly.rou.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="0" depart="0.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1" depart="2.50">
        <route edges="1198 -1180 -434 -395 555 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="2" depart="5.00">
        <route edges="-517 -504 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="3" depart="7.50">
        <route edges="-803 -225 -96 114 504"/>
    </vehicle>
    <vehicle id="4" depart="10.00">
        <route edges="434 1180 -1198 -1107 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="5" depart="12.50">
        <route edges="1198 -1180 -434 -399 959 -1071"/>
    </vehicle>
    <vehicle id="6" depart="15.00">
        <route edges="-3 5 215"/>
    </vehicle>
    <vehicle id="7" depart="17.50">
        <route edges="-1214 -3 5 207 399 412 800"/>
    </vehicle>
    <vehicle id="8" depart="20.00">
        <route edges="559 -803 -225 -96 94 555 -545 -114"/>
    </vehicle>
    <vehicle id="9" depart="22.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="10" depart="25.00">
        <route edges="798 1188 -1167 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="11" depart="27.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="12" depart="30.00">
        <route edges="-1093 -966 -800 798 -690"/>
    </vehicle>
    <vehicle id="13" depart="32.50">
        <route edges="-225 -96 94 555 690 -798 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="14" depart="35.00">
        <route edges="-1214 -3 17 217 -96 -88 -71"/>
    </vehicle>
    <vehicle id="15" depart="37.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="16" depart="40.00">
        <route edges="-1262 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="17" depart="42.50">
        <route edges="434 1180 -1198 -1107 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="18" depart="45.00">
        <route edges="-800 -412 454 1071 1079 -528"/>
    </vehicle>
    <vehicle id="19" depart="47.50">
        <route edges="966 1107 1198 -1180 -434 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="20" depart="50.00">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="21" depart="52.50">
        <route edges="1107 1198 -1180 -434 -395 -94 204"/>
    </vehicle>
    <vehicle id="22" depart="55.00">
        <route edges="798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="23" depart="57.50">
        <route edges="412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="24" depart="60.00">
        <route edges="528 -1079 -959 -204 114 504 519 579"/>
    </vehicle>
    <vehicle id="25" depart="62.50">
        <route edges="-519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="26" depart="65.00">
        <route edges="-1093 -966 -800"/>
    </vehicle>
    <vehicle id="27" depart="67.50">
        <route edges="217 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="28" depart="70.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="29" depart="72.50">
        <route edges="1071 -959 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="30" depart="75.00">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="31" depart="77.50">
        <route edges="-523 517 -686 -555 395 454"/>
    </vehicle>
    <vehicle id="32" depart="80.00">
        <route edges="-545 -114 94 555 690 -798 800 966 1107"/>
    </vehicle>
    <vehicle id="33" depart="82.50">
        <route edges="-504 -114"/>
    </vehicle>
    <vehicle id="34" depart="85.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="35" depart="87.50">
        <route edges="96 -217 -17 3 1262"/>
    </vehicle>
    <vehicle id="36" depart="90.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 523 -807 -579 -519"/>
    </vehicle>
    <vehicle id="37" depart="92.50">
        <route edges="-519 -504 -114 96"/>
    </vehicle>
    <vehicle id="38" depart="95.00">
        <route edges="17 217 -96 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="39" depart="97.50">
        <route edges="517 -686 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="40" depart="100.00">
        <route edges="-528 -215 -5 17 217 225 803"/>
    </vehicle>
    <vehicle id="41" depart="102.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="42" depart="105.00">
        <route edges="807 -523 -504 -114 204 959 -1071"/>
    </vehicle>
    <vehicle id="43" depart="107.50">
        <route edges="207 -204 114 545"/>
    </vehicle>
    <vehicle id="44" depart="110.00">
        <route edges="528 -1079 -959 -207 -5 3"/>
    </vehicle>
    <vehicle id="45" depart="112.50">
        <route edges="3 1214"/>
    </vehicle>
    <vehicle id="46" depart="115.00">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="47" depart="117.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="48" depart="120.00">
        <route edges="-583 -519 517 -686 -555"/>
    </vehicle>
    <vehicle id="49" depart="122.50">
        <route edges="-519 517 -686 -555 395 434 1180"/>
    </vehicle>
    <vehicle id="50" depart="125.00">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="51" depart="127.50">
        <route edges="-559 -519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="52" depart="130.00">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="53" depart="132.50">
        <route edges="-1093 -966 -800 798 -690 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="54" depart="135.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="55" depart="137.50">
        <route edges="217 -96 204 -207 215 528"/>
    </vehicle>
    <vehicle id="56" depart="140.00">
        <route edges="-1214 -3 17 217 225 803 -559 579"/>
    </vehicle>
    <vehicle id="57" depart="142.50">
        <route edges="-94 204 -207"/>
    </vehicle>
    <vehicle id="58" depart="145.00">
        <route edges="1188 -1167 -1145 -968 -800 798 -690 686 -517 519 559 -803"/>
    </vehicle>
    <vehicle id="59" depart="147.50">
        <route edges="-1167 -1145 -968 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="60" depart="150.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="61" depart="152.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="62" depart="155.00">
        <route edges="-1173 1167 -1188 -690 -555 -94"/>
    </vehicle>
    <vehicle id="63" depart="157.50">
        <route edges="1079 -528 -215 207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="64" depart="160.00">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="65" depart="162.50">
        <route edges="-215 207 -204 94 555 -545"/>
    </vehicle>
    <vehicle id="66" depart="165.00">
        <route edges="-1167 -1145 -968 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="67" depart="167.50">
        <route edges="-523 517 -686 -545 504 523 -807 -579"/>
    </vehicle>
    <vehicle id="68" depart="170.00">
        <route edges="-583 -519 -504 -114 204 -207 215 528"/>
    </vehicle>
    <vehicle id="69" depart="172.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="70" depart="175.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 17"/>
    </vehicle>
    <vehicle id="71" depart="177.50">
        <route edges="-959 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="72" depart="180.00">
        <route edges="-1214 -3 5 207 959"/>
    </vehicle>
    <vehicle id="73" depart="182.50">
        <route edges="217 -96 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="74" depart="185.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="75" depart="187.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="76" depart="190.00">
        <route edges="-1093 -966 -800 798 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="77" depart="192.50">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="78" depart="195.00">
        <route edges="-1262 -3 5 207 399 412 798"/>
    </vehicle>
    <vehicle id="79" depart="197.50">
        <route edges="-1214 -3 5 215 528 -1079"/>
    </vehicle>
    <vehicle id="80" depart="200.00">
        <route edges="523 -807 -579 -519 517 -686 690 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="81" depart="202.50">
        <route edges="-583 -519"/>
    </vehicle>
    <vehicle id="82" depart="205.00">
        <route edges="519 559 -803 -225 -96 204 959"/>
    </vehicle>
    <vehicle id="83" depart="207.50">
        <route edges="1071 1079 -528 -215 -5 3 1214"/>
    </vehicle>
    <vehicle id="84" depart="210.00">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="85" depart="212.50">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="86" depart="215.00">
        <route edges="-217 -17 71 88 114 545 -555"/>
    </vehicle>
    <vehicle id="87" depart="217.50">
        <route edges="-1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="88" depart="220.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="89" depart="222.50">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="90" depart="225.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="91" depart="227.50">
        <route edges="966 1107 1198 -1180 -434 -395 -94 -88 -71 5"/>
    </vehicle>
    <vehicle id="92" depart="230.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 523 -807 -579"/>
    </vehicle>
    <vehicle id="93" depart="232.50">
        <route edges="-959 -204 114 504 519 559"/>
    </vehicle>
    <vehicle id="94" depart="235.00">
        <route edges="71 88 114 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="95" depart="237.50">
        <route edges="528 -1079 -1071 -454 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="96" depart="240.00">
        <route edges="-5 71 88 96"/>
    </vehicle>
    <vehicle id="97" depart="242.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 523 -807 -579 -519"/>
    </vehicle>
    <vehicle id="98" depart="245.00">
        <route edges="1188 -1167 -1145 -968 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="99" depart="247.50">
        <route edges="454 1071 -959 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="100" depart="250.00">
        <route edges="-1273 -1087 -966"/>
    </vehicle>
    <vehicle id="101" depart="252.50">
        <route edges="519 559 -803 -225 -217 -17 3 1262"/>
    </vehicle>
    <vehicle id="102" depart="255.00">
        <route edges="807 -523 519 583"/>
    </vehicle>
    <vehicle id="103" depart="257.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="104" depart="260.00">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="105" depart="262.50">
        <route edges="215 528 -1079 -1071 -454 -395 555"/>
    </vehicle>
    <vehicle id="106" depart="265.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="107" depart="267.50">
        <route edges="207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="108" depart="270.00">
        <route edges="-583 -519 517 -686 -555 395 412 798 -690"/>
    </vehicle>
    <vehicle id="109" depart="272.50">
        <route edges="-1093 -966 -800 -412 -395 -94"/>
    </vehicle>
    <vehicle id="110" depart="275.00">
        <route edges="545 -555 -94 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="111" depart="277.50">
        <route edges="690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="112" depart="280.00">
        <route edges="-1262 -3 71 88 114 504"/>
    </vehicle>
    <vehicle id="113" depart="282.50">
        <route edges="412 798 -690 -545 -114 204 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="114" depart="285.00">
        <route edges="-94 204 959 1079 -528 -215"/>
    </vehicle>
    <vehicle id="115" depart="287.50">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="116" depart="290.00">
        <route edges="-1093 -966 968 1145 1167 -1188 -798"/>
    </vehicle>
    <vehicle id="117" depart="292.50">
        <route edges="966 1107 1198 -1180 -434 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="118" depart="295.00">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807 -579 -519"/>
    </vehicle>
    <vehicle id="119" depart="297.50">
        <route edges="-1145 -968 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="120" depart="300.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 94"/>
    </vehicle>
    <vehicle id="121" depart="302.50">
        <route edges="579 807 -523 517 -686 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="122" depart="305.00">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="123" depart="307.50">
        <route edges="-1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="124" depart="310.00">
        <route edges="-1093 -966 -800 -412 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="125" depart="312.50">
        <route edges="96 225 803 -559 -519 517 -686 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="126" depart="315.00">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="127" depart="317.50">
        <route edges="-1262 -3 5 207 399 434 1180 -1198"/>
    </vehicle>
    <vehicle id="128" depart="320.00">
        <route edges="959 1079 -528 -215 -5 3 1214"/>
    </vehicle>
    <vehicle id="129" depart="322.50">
        <route edges="-966 -800 -412 434 1180 -1198 -1107 1087 1273"/>
    </vehicle>
    <vehicle id="130" depart="325.00">
        <route edges="-1262 -3 5 207 399 434 1180 -1198 -1107 -966 -800"/>
    </vehicle>
    <vehicle id="131" depart="327.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 17 217 -96"/>
    </vehicle>
    <vehicle id="132" depart="330.00">
        <route edges="96 225 803 -559 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="133" depart="332.50">
        <route edges="-803 -225 -96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="134" depart="335.00">
        <route edges="800 966 1107"/>
    </vehicle>
    <vehicle id="135" depart="337.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="136" depart="340.00">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="137" depart="342.50">
        <route edges="555 690 -798 -412 454 1071"/>
    </vehicle>
    <vehicle id="138" depart="345.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="139" depart="347.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="140" depart="350.00">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="141" depart="352.50">
        <route edges="-1214 -3 71 88 96 -217 -17"/>
    </vehicle>
    <vehicle id="142" depart="355.00">
        <route edges="-583 559 -803 -225 -217 -17"/>
    </vehicle>
    <vehicle id="143" depart="357.50">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="144" depart="360.00">
        <route edges="-1262 -3 71 88 114 504"/>
    </vehicle>
    <vehicle id="145" depart="362.50">
        <route edges="-504 545 686 -517 519 583"/>
    </vehicle>
    <vehicle id="146" depart="365.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="147" depart="367.50">
        <route edges="217 -96 94 395 -399 -204"/>
    </vehicle>
    <vehicle id="148" depart="370.00">
        <route edges="803 -559 -519"/>
    </vehicle>
    <vehicle id="149" depart="372.50">
        <route edges="204 399 -395 -94 96"/>
    </vehicle>
    <vehicle id="150" depart="375.00">
        <route edges="399 412 800 966 1087"/>
    </vehicle>
    <vehicle id="151" depart="377.50">
        <route edges="-1167 -1145 -968 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="152" depart="380.00">
        <route edges="686 -517 -504 545 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="153" depart="382.50">
        <route edges="555 -545 -114 204 959 -1071 -454"/>
    </vehicle>
    <vehicle id="154" depart="385.00">
        <route edges="579 807 -523 -504 -114"/>
    </vehicle>
    <vehicle id="155" depart="387.50">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="156" depart="390.00">
        <route edges="454 1071 1079 -528 -215 -5 3"/>
    </vehicle>
    <vehicle id="157" depart="392.50">
        <route edges="-966 -800 798 -690 686 -517 519 579 807 -523"/>
    </vehicle>
    <vehicle id="158" depart="395.00">
        <route edges="-217 -17 71 88 94 555 686 -517 -504"/>
    </vehicle>
    <vehicle id="159" depart="397.50">
        <route edges="1087 1273"/>
    </vehicle>
    <vehicle id="160" depart="400.00">
        <route edges="-1214 -3 5 207 399 434 1180 -1198"/>
    </vehicle>
    <vehicle id="161" depart="402.50">
        <route edges="88 114 504 523"/>
    </vehicle>
    <vehicle id="162" depart="405.00">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="163" depart="407.50">
        <route edges="5 207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="164" depart="410.00">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="165" depart="412.50">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="166" depart="415.00">
        <route edges="-800 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="167" depart="417.50">
        <route edges="-583 -519 517 -686 -555 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="168" depart="420.00">
        <route edges="-1273 -1087 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="169" depart="422.50">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="170" depart="425.00">
        <route edges="412 798 -690 -555 -94 114"/>
    </vehicle>
    <vehicle id="171" depart="427.50">
        <route edges="-17 3 1262"/>
    </vehicle>
    <vehicle id="172" depart="430.00">
        <route edges="-1214 -3 5 215 528 -1079"/>
    </vehicle>
    <vehicle id="173" depart="432.50">
        <route edges="-555 -94 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="174" depart="435.00">
        <route edges="-803 -225 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="175" depart="437.50">
        <route edges="-1214 -3 5 207 399 412 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="176" depart="440.00">
        <route edges="-454 412 798 -690"/>
    </vehicle>
    <vehicle id="177" depart="442.50">
        <route edges="-204 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="178" depart="445.00">
        <route edges="579 807 -523 -504 545 686"/>
    </vehicle>
    <vehicle id="179" depart="447.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="180" depart="450.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="181" depart="452.50">
        <route edges="-523 519 583"/>
    </vehicle>
    <vehicle id="182" depart="455.00">
        <route edges="-1173 1167 -1188 -690 -555 395 412"/>
    </vehicle>
    <vehicle id="183" depart="457.50">
        <route edges="-966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="184" depart="460.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="185" depart="462.50">
        <route edges="1145 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="186" depart="465.00">
        <route edges="88 204 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="187" depart="467.50">
        <route edges="-1173 1167 -1188 -690 686 -517 519 559 -803"/>
    </vehicle>
    <vehicle id="188" depart="470.00">
        <route edges="1188 -1167 -1145 -968 966 1107 1198 -1180"/>
    </vehicle>
    <vehicle id="189" depart="472.50">
        <route edges="-96 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="190" depart="475.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="191" depart="477.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 17 217"/>
    </vehicle>
    <vehicle id="192" depart="480.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 96"/>
    </vehicle>
    <vehicle id="193" depart="482.50">
        <route edges="3 1262"/>
    </vehicle>
    <vehicle id="194" depart="485.00">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="195" depart="487.50">
        <route edges="807 -523 517 -686 690 -798 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="196" depart="490.00">
        <route edges="204 399 -395 555 686 -517 519 579"/>
    </vehicle>
    <vehicle id="197" depart="492.50">
        <route edges="-807 -579 -519 -504 -114 -88 -71 17"/>
    </vehicle>
    <vehicle id="198" depart="495.00">
        <route edges="-3 71 88 114 545 690"/>
    </vehicle>
    <vehicle id="199" depart="497.50">
        <route edges="94 555 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="200" depart="500.00">
        <route edges="225 803 -559 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="201" depart="502.50">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="202" depart="505.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="203" depart="507.50">
        <route edges="807 -523 -504 -114 204 399 -395"/>
    </vehicle>
    <vehicle id="204" depart="510.00">
        <route edges="-583 -519 517 -686 690 -798 800 968 1145 1167"/>
    </vehicle>
    <vehicle id="205" depart="512.50">
        <route edges="-1173 -1145 -968"/>
    </vehicle>
    <vehicle id="206" depart="515.00">
        <route edges="-1214 -3 71 88 94 395"/>
    </vehicle>
    <vehicle id="207" depart="517.50">
        <route edges="-1071 -454 -395 555 -545"/>
    </vehicle>
    <vehicle id="208" depart="520.00">
        <route edges="-225 -96 94 395 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="209" depart="522.50">
        <route edges="-71 3 1262"/>
    </vehicle>
    <vehicle id="210" depart="525.00">
        <route edges="434 1180 -1198 -1107 -966 -800 798 -690 -545 -114 96 225 803 -559"/>
    </vehicle>
    <vehicle id="211" depart="527.50">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="212" depart="530.00">
        <route edges="215 528 -1079 -959 -204 114 504 523"/>
    </vehicle>
    <vehicle id="213" depart="532.50">
        <route edges="959 1079 -528 -215 -5 3 1214"/>
    </vehicle>
    <vehicle id="214" depart="535.00">
        <route edges="-504 545 686 -517 519 583"/>
    </vehicle>
    <vehicle id="215" depart="537.50">
        <route edges="17 217 -96 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="216" depart="540.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 17 217 -96"/>
    </vehicle>
    <vehicle id="217" depart="542.50">
        <route edges="-1167 -1145 -968 -800 798 -690 686 -517 523"/>
    </vehicle>
    <vehicle id="218" depart="545.00">
        <route edges="-1173 1167 -1188 -690 -555 395"/>
    </vehicle>
    <vehicle id="219" depart="547.50">
        <route edges="-579 559 -803 -225 -217 -17 71 88"/>
    </vehicle>
    <vehicle id="220" depart="550.00">
        <route edges="1198 -1180 -434 -399 959"/>
    </vehicle>
    <vehicle id="221" depart="552.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="222" depart="555.00">
        <route edges="-583 -519 -504 -114 204 959 1079"/>
    </vehicle>
    <vehicle id="223" depart="557.50">
        <route edges="-519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="224" depart="560.00">
        <route edges="-555 -94 204 959 -1071"/>
    </vehicle>
    <vehicle id="225" depart="562.50">
        <route edges="-3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="226" depart="565.00">
        <route edges="-1262 -3 71 88 114"/>
    </vehicle>
    <vehicle id="227" depart="567.50">
        <route edges="207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="228" depart="570.00">
        <route edges="-504 545 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="229" depart="572.50">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 96 225 803 -559"/>
    </vehicle>
    <vehicle id="230" depart="575.00">
        <route edges="-1071 -454 -399 -207 215 528 -1079 -959"/>
    </vehicle>
    <vehicle id="231" depart="577.50">
        <route edges="412 798 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="232" depart="580.00">
        <route edges="966 1107 1198 -1180 -434 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="233" depart="582.50">
        <route edges="434 1180 -1198 -1107 -966 968 1145 1167"/>
    </vehicle>
    <vehicle id="234" depart="585.00">
        <route edges="1167 -1188 -798 800 966"/>
    </vehicle>
    <vehicle id="235" depart="587.50">
        <route edges="-1262 -3 17 217 225 803 -559 -519"/>
    </vehicle>
    <vehicle id="236" depart="590.00">
        <route edges="-690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="237" depart="592.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 959 -1071"/>
    </vehicle>
    <vehicle id="238" depart="595.00">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="239" depart="597.50">
        <route edges="-17 71 88 114 504 519 583"/>
    </vehicle>
    <vehicle id="240" depart="600.00">
        <route edges="-583 -519 -504 -114 96 225"/>
    </vehicle>
    <vehicle id="241" depart="602.50">
        <route edges="555 -545 -114 94 395"/>
    </vehicle>
    <vehicle id="242" depart="605.00">
        <route edges="-504 -114 -88 -71 3"/>
    </vehicle>
    <vehicle id="243" depart="607.50">
        <route edges="-800 -412 434 1180 -1198 -1107 1087 1273"/>
    </vehicle>
    <vehicle id="244" depart="610.00">
        <route edges="-71 5 207 399 412 800 968 1145 1167"/>
    </vehicle>
    <vehicle id="245" depart="612.50">
        <route edges="-71 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="246" depart="615.00">
        <route edges="798 -690 -545 -114 -88 -71 5"/>
    </vehicle>
    <vehicle id="247" depart="617.50">
        <route edges="395 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="248" depart="620.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 -88"/>
    </vehicle>
    <vehicle id="249" depart="622.50">
        <route edges="1079 -528 -215 -5 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="250" depart="625.00">
        <route edges="-579 -519 -504 -114 204 -207 -5"/>
    </vehicle>
    <vehicle id="251" depart="627.50">
        <route edges="412 798 -690 -555 395 434 1180"/>
    </vehicle>
    <vehicle id="252" depart="630.00">
        <route edges="-434 412 798 1188 -1167"/>
    </vehicle>
    <vehicle id="253" depart="632.50">
        <route edges="-523 -504 -114 -88 -71 3"/>
    </vehicle>
    <vehicle id="254" depart="635.00">
        <route edges="-215 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="255" depart="637.50">
        <route edges="-523 517 -686 690 -798 800"/>
    </vehicle>
    <vehicle id="256" depart="640.00">
        <route edges="-966 968 1145"/>
    </vehicle>
    <vehicle id="257" depart="642.50">
        <route edges="-966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="258" depart="645.00">
        <route edges="-1214 -3 71 88 114 504 523 -807 -579"/>
    </vehicle>
    <vehicle id="259" depart="647.50">
        <route edges="528 -1079 -1071 -454 -395 -94"/>
    </vehicle>
    <vehicle id="260" depart="650.00">
        <route edges="-1093 -966 -800 -412 -395 555"/>
    </vehicle>
    <vehicle id="261" depart="652.50">
        <route edges="-545 -114 94 555 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="262" depart="655.00">
        <route edges="-523 -504 -114 96 225"/>
    </vehicle>
    <vehicle id="263" depart="657.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="264" depart="660.00">
        <route edges="-1173 1167 -1188 -690 -545 504"/>
    </vehicle>
    <vehicle id="265" depart="662.50">
        <route edges="519 579 807 -523 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="266" depart="665.00">
        <route edges="-1214 -3 71 88"/>
    </vehicle>
    <vehicle id="267" depart="667.50">
        <route edges="1079 -528 -215 207 -204 114 504 519 579"/>
    </vehicle>
    <vehicle id="268" depart="670.00">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="269" depart="672.50">
        <route edges="-690 -555 395 412 800 966 1087"/>
    </vehicle>
    <vehicle id="270" depart="675.00">
        <route edges="-217 -17 5 207 399 412"/>
    </vehicle>
    <vehicle id="271" depart="677.50">
        <route edges="207 -204 94 555 -545"/>
    </vehicle>
    <vehicle id="272" depart="680.00">
        <route edges="-690 686 -517"/>
    </vehicle>
    <vehicle id="273" depart="682.50">
        <route edges="94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="274" depart="685.00">
        <route edges="579 807 -523 -504 -114 -88 -71 17 217"/>
    </vehicle>
    <vehicle id="275" depart="687.50">
        <route edges="-583 -519 -504 -114 -88"/>
    </vehicle>
    <vehicle id="276" depart="690.00">
        <route edges="-545 -114 94 555 690 -798 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="277" depart="692.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="278" depart="695.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -555 395"/>
    </vehicle>
    <vehicle id="279" depart="697.50">
        <route edges="-1214 -3 5 207"/>
    </vehicle>
    <vehicle id="280" depart="700.00">
        <route edges="-1145 -968 -800 -412 -395 -94 114"/>
    </vehicle>
    <vehicle id="281" depart="702.50">
        <route edges="-504 -114 96 -217"/>
    </vehicle>
    <vehicle id="282" depart="705.00">
        <route edges="-1188"/>
    </vehicle>
    <vehicle id="283" depart="707.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="284" depart="710.00">
        <route edges="1071 -959 -207 215 528"/>
    </vehicle>
    <vehicle id="285" depart="712.50">
        <route edges="88 204 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="286" depart="715.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 559"/>
    </vehicle>
    <vehicle id="287" depart="717.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="288" depart="720.00">
        <route edges="-517 -504 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="289" depart="722.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="290" depart="725.00">
        <route edges="399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="291" depart="727.50">
        <route edges="-583 -519 523 -807 -579"/>
    </vehicle>
    <vehicle id="292" depart="730.00">
        <route edges="968 1145 1167 -1188 -798 -412 -395 555 690 1188 -1167"/>
    </vehicle>
    <vehicle id="293" depart="732.50">
        <route edges="217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="294" depart="735.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="295" depart="737.50">
        <route edges="-583 -519 -504 545 686"/>
    </vehicle>
    <vehicle id="296" depart="740.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="297" depart="742.50">
        <route edges="1188 -1167 -1145 -968 -800 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="298" depart="745.00">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="299" depart="747.50">
        <route edges="434 1180 -1198 -1107 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="300" depart="750.00">
        <route edges="454 1071 -959 399 412 798 1188 -1167"/>
    </vehicle>
    <vehicle id="301" depart="752.50">
        <route edges="-1262 -3 5 207 399 -395"/>
    </vehicle>
    <vehicle id="302" depart="755.00">
        <route edges="-1107 -966 -800 798 -690 -545 -114"/>
    </vehicle>
    <vehicle id="303" depart="757.50">
        <route edges="-798 -412 -399 -207 -5 3"/>
    </vehicle>
    <vehicle id="304" depart="760.00">
        <route edges="-966 -800 798 -690 686 -517 519 579"/>
    </vehicle>
    <vehicle id="305" depart="762.50">
        <route edges="-88 -71 5 207 399 412 800 966 1107"/>
    </vehicle>
    <vehicle id="306" depart="765.00">
        <route edges="-71 17 217 -96 94"/>
    </vehicle>
    <vehicle id="307" depart="767.50">
        <route edges="-800"/>
    </vehicle>
    <vehicle id="308" depart="770.00">
        <route edges="-1093 -966 -800 798"/>
    </vehicle>
    <vehicle id="309" depart="772.50">
        <route edges="-583 -519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="310" depart="775.00">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="311" depart="777.50">
        <route edges="-545 -114 94 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="312" depart="780.00">
        <route edges="-1273 -1087 -966 968 1145 1167"/>
    </vehicle>
    <vehicle id="313" depart="782.50">
        <route edges="-1198 -1107 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="314" depart="785.00">
        <route edges="-215 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="315" depart="787.50">
        <route edges="1107 1198 -1180 -434 -399 -204 94 395"/>
    </vehicle>
    <vehicle id="316" depart="790.00">
        <route edges="-1214 -3 5 207 959"/>
    </vehicle>
    <vehicle id="317" depart="792.50">
        <route edges="-1173 1167 -1188 -690 686"/>
    </vehicle>
    <vehicle id="318" depart="795.00">
        <route edges="-1093 -966 -800 -412 454 1071 1079 -528 -215"/>
    </vehicle>
    <vehicle id="319" depart="797.50">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 96"/>
    </vehicle>
    <vehicle id="320" depart="800.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="321" depart="802.50">
        <route edges="-3 71 88 114 545 690 -798 -412"/>
    </vehicle>
    <vehicle id="322" depart="805.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 204"/>
    </vehicle>
    <vehicle id="323" depart="807.50">
        <route edges="528 -1079 -1071 -454 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="324" depart="810.00">
        <route edges="-545 -114 204 959 1079 -528 -215"/>
    </vehicle>
    <vehicle id="325" depart="812.50">
        <route edges="225 803 -559 -519 -504 -114 204 -207"/>
    </vehicle>
    <vehicle id="326" depart="815.00">
        <route edges="114 545 -555 395 454 1071 1079"/>
    </vehicle>
    <vehicle id="327" depart="817.50">
        <route edges="-1173 1167 -1188 -690 -545 504 517"/>
    </vehicle>
    <vehicle id="328" depart="820.00">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="329" depart="822.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="330" depart="825.00">
        <route edges="207 -204 114 504 519 579 807"/>
    </vehicle>
    <vehicle id="331" depart="827.50">
        <route edges="-803 -225 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="332" depart="830.00">
        <route edges="966 1107 1198 -1180 -434 454 1071 1079 -528 -215 207"/>
    </vehicle>
    <vehicle id="333" depart="832.50">
        <route edges="434 1180 -1198 -1107 -966 -800 -412 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="334" depart="835.00">
        <route edges="-559 583"/>
    </vehicle>
    <vehicle id="335" depart="837.50">
        <route edges="412 798 -690 -555 395 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="336" depart="840.00">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="337" depart="842.50">
        <route edges="-545 -114 96 -217"/>
    </vehicle>
    <vehicle id="338" depart="845.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="339" depart="847.50">
        <route edges="-1093 -966 -800 -412 -399 -207 215 528"/>
    </vehicle>
    <vehicle id="340" depart="850.00">
        <route edges="-803 -225 -96 94 555 690 -798 800 966 1087"/>
    </vehicle>
    <vehicle id="341" depart="852.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="342" depart="855.00">
        <route edges="-1262 -3 71 88 94 395"/>
    </vehicle>
    <vehicle id="343" depart="857.50">
        <route edges="-519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="344" depart="860.00">
        <route edges="-1173 1167 -1188 -690 686"/>
    </vehicle>
    <vehicle id="345" depart="862.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="346" depart="865.00">
        <route edges="-1093 -966 -800 -412 -399 959"/>
    </vehicle>
    <vehicle id="347" depart="867.50">
        <route edges="-454 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="348" depart="870.00">
        <route edges="71 88 94"/>
    </vehicle>
    <vehicle id="349" depart="872.50">
        <route edges="395 -399 -204 114 545 690"/>
    </vehicle>
    <vehicle id="350" depart="875.00">
        <route edges="690 -798 -412 -395 555 686 -517 519"/>
    </vehicle>
    <vehicle id="351" depart="877.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="352" depart="880.00">
        <route edges="-583 -519 517 -686 690 -798 800 966"/>
    </vehicle>
    <vehicle id="353" depart="882.50">
        <route edges="207 -204 -88 -71 17"/>
    </vehicle>
    <vehicle id="354" depart="885.00">
        <route edges="1167 -1188 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="355" depart="887.50">
        <route edges="800 966 1087 1273"/>
    </vehicle>
    <vehicle id="356" depart="890.00">
        <route edges="-17 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="357" depart="892.50">
        <route edges="959 1079 -528 -215 -5 3 1214"/>
    </vehicle>
    <vehicle id="358" depart="895.00">
        <route edges="-1173 1167 -1188 -798 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="359" depart="897.50">
        <route edges="-966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="360" depart="900.00">
        <route edges="579 807 -523 -504 -114 204 959 1079 -528"/>
    </vehicle>
    <vehicle id="361" depart="902.50">
        <route edges="-204 -88 -71 17 217"/>
    </vehicle>
    <vehicle id="362" depart="905.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 96 -217"/>
    </vehicle>
    <vehicle id="363" depart="907.50">
        <route edges="-579 -519 -504 -114 -88"/>
    </vehicle>
    <vehicle id="364" depart="910.00">
        <route edges="-1167 -1145 -968 -800 798 -690 -545 -114 -88"/>
    </vehicle>
    <vehicle id="365" depart="912.50">
        <route edges="-71 3 1214"/>
    </vehicle>
    <vehicle id="366" depart="915.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="367" depart="917.50">
        <route edges="5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="368" depart="920.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="369" depart="922.50">
        <route edges="5 207 399 -395 -94 204"/>
    </vehicle>
    <vehicle id="370" depart="925.00">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="371" depart="927.50">
        <route edges="545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="372" depart="930.00">
        <route edges="-959 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="373" depart="932.50">
        <route edges="800 968 1145 1167 -1188 -690 -545 504 517"/>
    </vehicle>
    <vehicle id="374" depart="935.00">
        <route edges="1107 1198 -1180 -434 -399 -207 215 528"/>
    </vehicle>
    <vehicle id="375" depart="937.50">
        <route edges="968 1145 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="376" depart="940.00">
        <route edges="-1214 -3 71 88 94 395"/>
    </vehicle>
    <vehicle id="377" depart="942.50">
        <route edges="17 217 -96 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="378" depart="945.00">
        <route edges="-504 545 690 -798 800 968 1145"/>
    </vehicle>
    <vehicle id="379" depart="947.50">
        <route edges="528 -1079 -959 -204 114 504 517"/>
    </vehicle>
    <vehicle id="380" depart="950.00">
        <route edges="-583 -519 517 -686 690 1188 -1167"/>
    </vehicle>
    <vehicle id="381" depart="952.50">
        <route edges="5 207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="382" depart="955.00">
        <route edges="-1188 -798 -412 -395 555 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="383" depart="957.50">
        <route edges="-966 -800 -412 -399 959 -1071"/>
    </vehicle>
    <vehicle id="384" depart="960.00">
        <route edges="-1173 1167 -1188 -798 -412 454 1071"/>
    </vehicle>
    <vehicle id="385" depart="962.50">
        <route edges="545 -555 395"/>
    </vehicle>
    <vehicle id="386" depart="965.00">
        <route edges="94 555 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="387" depart="967.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="388" depart="970.00">
        <route edges="-545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="389" depart="972.50">
        <route edges="395 -399 -204 114 504 519 579 807"/>
    </vehicle>
    <vehicle id="390" depart="975.00">
        <route edges="-204 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="391" depart="977.50">
        <route edges="-1262 -3 5 207 399 454 1071"/>
    </vehicle>
    <vehicle id="392" depart="980.00">
        <route edges="-519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="393" depart="982.50">
        <route edges="-583 -519 -504 -114 204 959"/>
    </vehicle>
    <vehicle id="394" depart="985.00">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="395" depart="987.50">
        <route edges="968 1145 1167 -1188 -690 -545 -114 96 225"/>
    </vehicle>
    <vehicle id="396" depart="990.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="397" depart="992.50">
        <route edges="-17 5 207 399 412 798"/>
    </vehicle>
    <vehicle id="398" depart="995.00">
        <route edges="555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="399" depart="997.50">
        <route edges="555 690"/>
    </vehicle>
    <vehicle id="400" depart="1000.00">
        <route edges="454 1071 -959 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="401" depart="1002.50">
        <route edges="-412 -395 555 -545 504 517"/>
    </vehicle>
    <vehicle id="402" depart="1005.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -555 395"/>
    </vehicle>
    <vehicle id="403" depart="1007.50">
        <route edges="-5 71 88 114 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="404" depart="1010.00">
        <route edges="-399 959 -1071 -454 -395"/>
    </vehicle>
    <vehicle id="405" depart="1012.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="406" depart="1015.00">
        <route edges="-1087 -966 -800 798 -690 686 -517 523 -807 -579 -519"/>
    </vehicle>
    <vehicle id="407" depart="1017.50">
        <route edges="-1214 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="408" depart="1020.00">
        <route edges="-583 -519 517 -686 -555 395 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="409" depart="1022.50">
        <route edges="968 1145 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="410" depart="1025.00">
        <route edges="-528 -215 -5 17 217 225"/>
    </vehicle>
    <vehicle id="411" depart="1027.50">
        <route edges="-966 968 1145 1173"/>
    </vehicle>
    <vehicle id="412" depart="1030.00">
        <route edges="204 399 434 1180"/>
    </vehicle>
    <vehicle id="413" depart="1032.50">
        <route edges="94 555 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="414" depart="1035.00">
        <route edges="-1107 -966 -800 -412"/>
    </vehicle>
    <vehicle id="415" depart="1037.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 559 -803"/>
    </vehicle>
    <vehicle id="416" depart="1040.00">
        <route edges="-454 -395 -94 96 225 803"/>
    </vehicle>
    <vehicle id="417" depart="1042.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 215"/>
    </vehicle>
    <vehicle id="418" depart="1045.00">
        <route edges="434 1180 -1198 -1107 -966 -800 -412 454 1071 1079 -528 -215"/>
    </vehicle>
    <vehicle id="419" depart="1047.50">
        <route edges="-583 -519 517 -686 690 -798 800 968"/>
    </vehicle>
    <vehicle id="420" depart="1050.00">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="421" depart="1052.50">
        <route edges="-1273 -1087 1107 1198 -1180 -434 412 800"/>
    </vehicle>
    <vehicle id="422" depart="1055.00">
        <route edges="94 555 686 -517 519 559 -803 -225"/>
    </vehicle>
    <vehicle id="423" depart="1057.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="424" depart="1060.00">
        <route edges="-1214 -3 5 215 528 -1079 -959"/>
    </vehicle>
    <vehicle id="425" depart="1062.50">
        <route edges="-454 -395 555 -545 504"/>
    </vehicle>
    <vehicle id="426" depart="1065.00">
        <route edges="504 517 -686 -545 -114 -88 -71 5"/>
    </vehicle>
    <vehicle id="427" depart="1067.50">
        <route edges="-959 399 454 1071 1079 -528 -215"/>
    </vehicle>
    <vehicle id="428" depart="1070.00">
        <route edges="559 -803 -225 -96 204 399 -395"/>
    </vehicle>
    <vehicle id="429" depart="1072.50">
        <route edges="504 519 559 -803 -225"/>
    </vehicle>
    <vehicle id="430" depart="1075.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="431" depart="1077.50">
        <route edges="-207 -5 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="432" depart="1080.00">
        <route edges="-504 545 686 -517 519 583"/>
    </vehicle>
    <vehicle id="433" depart="1082.50">
        <route edges="-579 -519 517 -686"/>
    </vehicle>
    <vehicle id="434" depart="1085.00">
        <route edges="1188 -1167 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="435" depart="1087.50">
        <route edges="-5 71 88 204 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="436" depart="1090.00">
        <route edges="966 1087 1273"/>
    </vehicle>
    <vehicle id="437" depart="1092.50">
        <route edges="-3 5 207 399"/>
    </vehicle>
    <vehicle id="438" depart="1095.00">
        <route edges="454 1071 -959 -204 -88 -71"/>
    </vehicle>
    <vehicle id="439" depart="1097.50">
        <route edges="-1262 -3 17"/>
    </vehicle>
    <vehicle id="440" depart="1100.00">
        <route edges="-204 114 545 690 -798 -412"/>
    </vehicle>
    <vehicle id="441" depart="1102.50">
        <route edges="-1198 -1107 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="442" depart="1105.00">
        <route edges="-555 -94 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="443" depart="1107.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="444" depart="1110.00">
        <route edges="-1262 -3 71 88 114 504 517 -686"/>
    </vehicle>
    <vehicle id="445" depart="1112.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="446" depart="1115.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="447" depart="1117.50">
        <route edges="-1180 -434 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="448" depart="1120.00">
        <route edges="-968 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="449" depart="1122.50">
        <route edges="-966 -800 -412 434 1180 -1198 -1107 1087 1273"/>
    </vehicle>
    <vehicle id="450" depart="1125.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="451" depart="1127.50">
        <route edges="-1262 -3 71 88 114 545 690 -798 -412"/>
    </vehicle>
    <vehicle id="452" depart="1130.00">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="453" depart="1132.50">
        <route edges="-1107 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="454" depart="1135.00">
        <route edges="1071 1079 -528 -215 -5 3 1214"/>
    </vehicle>
    <vehicle id="455" depart="1137.50">
        <route edges="-96 94 395 412 798 -690"/>
    </vehicle>
    <vehicle id="456" depart="1140.00">
        <route edges="-1198 -1107 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="457" depart="1142.50">
        <route edges="528 -1079 -1071 -454 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="458" depart="1145.00">
        <route edges="-1071 -454 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="459" depart="1147.50">
        <route edges="-1093 -966 -800 798 -690"/>
    </vehicle>
    <vehicle id="460" depart="1150.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="461" depart="1152.50">
        <route edges="-528 -215 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="462" depart="1155.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="463" depart="1157.50">
        <route edges="-1214 -3 5 207 399 434"/>
    </vehicle>
    <vehicle id="464" depart="1160.00">
        <route edges="-96 94 555 690 1188 -1167"/>
    </vehicle>
    <vehicle id="465" depart="1162.50">
        <route edges="-1093 -966 -800 -412 -399 -207 215"/>
    </vehicle>
    <vehicle id="466" depart="1165.00">
        <route edges="-1145 -968 966 1087"/>
    </vehicle>
    <vehicle id="467" depart="1167.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1107 1198 -1180"/>
    </vehicle>
    <vehicle id="468" depart="1170.00">
        <route edges="-1093 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="469" depart="1172.50">
        <route edges="-1273 -1087 -966 -800 798"/>
    </vehicle>
    <vehicle id="470" depart="1175.00">
        <route edges="-959"/>
    </vehicle>
    <vehicle id="471" depart="1177.50">
        <route edges="-528 -215 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="472" depart="1180.00">
        <route edges="803 -559 -519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="473" depart="1182.50">
        <route edges="225 803 -559 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="474" depart="1185.00">
        <route edges="454 1071 1079 -528 -215 -5 3 1262"/>
    </vehicle>
    <vehicle id="475" depart="1187.50">
        <route edges="519 579 807 -523 517 -686 690 -798 800 968 1145"/>
    </vehicle>
    <vehicle id="476" depart="1190.00">
        <route edges="-959 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="477" depart="1192.50">
        <route edges="-555 -94 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="478" depart="1195.00">
        <route edges="-559 -519 517 -686 -555 -94 114"/>
    </vehicle>
    <vehicle id="479" depart="1197.50">
        <route edges="555 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="480" depart="1200.00">
        <route edges="-583 -519 517 -686 690 -798 800 968 1145 1167 -1188"/>
    </vehicle>
    <vehicle id="481" depart="1202.50">
        <route edges="-523"/>
    </vehicle>
    <vehicle id="482" depart="1205.00">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="483" depart="1207.50">
        <route edges="-579 559 -803"/>
    </vehicle>
    <vehicle id="484" depart="1210.00">
        <route edges="-434 412 800 968 1145"/>
    </vehicle>
    <vehicle id="485" depart="1212.50">
        <route edges="-1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="486" depart="1215.00">
        <route edges="-807 -579 559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="487" depart="1217.50">
        <route edges="1107 1198 -1180 -434 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="488" depart="1220.00">
        <route edges="-1093 -966 -800 -412 454 1071 1079"/>
    </vehicle>
    <vehicle id="489" depart="1222.50">
        <route edges="-96 94 555 686 -517 -504"/>
    </vehicle>
    <vehicle id="490" depart="1225.00">
        <route edges="686 -517 -504 -114 204 959 -1071 -454"/>
    </vehicle>
    <vehicle id="491" depart="1227.50">
        <route edges="523 -807 -579 -519 517 -686"/>
    </vehicle>
    <vehicle id="492" depart="1230.00">
        <route edges="454 1071 -959 -204 114 504 519 583"/>
    </vehicle>
    <vehicle id="493" depart="1232.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="494" depart="1235.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="495" depart="1237.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="496" depart="1240.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="497" depart="1242.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="498" depart="1245.00">
        <route edges="217 -96 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="499" depart="1247.50">
        <route edges="-1079 -959 -204 96 225 803"/>
    </vehicle>
    <vehicle id="500" depart="1250.00">
        <route edges="686 -517 -504 545 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="501" depart="1252.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="502" depart="1255.00">
        <route edges="528 -1079 -1071 -454 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="503" depart="1257.50">
        <route edges="204 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="504" depart="1260.00">
        <route edges="-215 207 399 412 798"/>
    </vehicle>
    <vehicle id="505" depart="1262.50">
        <route edges="-204 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="506" depart="1265.00">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="507" depart="1267.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="508" depart="1270.00">
        <route edges="-1071 -454 412 798 1188 -1167"/>
    </vehicle>
    <vehicle id="509" depart="1272.50">
        <route edges="-1167 -1145 -968 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="510" depart="1275.00">
        <route edges="-523 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="511" depart="1277.50">
        <route edges="-1262 -3 71 88 96"/>
    </vehicle>
    <vehicle id="512" depart="1280.00">
        <route edges="579 807 -523 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="513" depart="1282.50">
        <route edges="225 803 -559 -519 -504 -114 204 -207 215 528"/>
    </vehicle>
    <vehicle id="514" depart="1285.00">
        <route edges="-1214 -3 71 88 114 504 523"/>
    </vehicle>
    <vehicle id="515" depart="1287.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 -504"/>
    </vehicle>
    <vehicle id="516" depart="1290.00">
        <route edges="204 399 -395 555 686"/>
    </vehicle>
    <vehicle id="517" depart="1292.50">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="518" depart="1295.00">
        <route edges="968 1145 1167 -1188 -798 -412 434"/>
    </vehicle>
    <vehicle id="519" depart="1297.50">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="520" depart="1300.00">
        <route edges="-1273 -1087 -966 -800 798 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="521" depart="1302.50">
        <route edges="395 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="522" depart="1305.00">
        <route edges="-968 966 1087 1273"/>
    </vehicle>
    <vehicle id="523" depart="1307.50">
        <route edges="-528 -215 207 399 412 800 968 1145 1167 -1188"/>
    </vehicle>
    <vehicle id="524" depart="1310.00">
        <route edges="-94 114 504 519 583"/>
    </vehicle>
    <vehicle id="525" depart="1312.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="526" depart="1315.00">
        <route edges="-504 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="527" depart="1317.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="528" depart="1320.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 559"/>
    </vehicle>
    <vehicle id="529" depart="1322.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="530" depart="1325.00">
        <route edges="-114 94 555 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="531" depart="1327.50">
        <route edges="94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="532" depart="1330.00">
        <route edges="207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="533" depart="1332.50">
        <route edges="-434 412 798 1188"/>
    </vehicle>
    <vehicle id="534" depart="1335.00">
        <route edges="17 217 -96 204 -207 215"/>
    </vehicle>
    <vehicle id="535" depart="1337.50">
        <route edges="-1198 -1107 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="536" depart="1340.00">
        <route edges="-579 559 -803 -225 -217 -17 3 1262"/>
    </vehicle>
    <vehicle id="537" depart="1342.50">
        <route edges="71 88 114 504 519 559"/>
    </vehicle>
    <vehicle id="538" depart="1345.00">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="539" depart="1347.50">
        <route edges="-1167 -1145 -968 -800 -412 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="540" depart="1350.00">
        <route edges="-1093 -966 -800 -412 454 1071 1079 -528"/>
    </vehicle>
    <vehicle id="541" depart="1352.50">
        <route edges="1198 -1180 -434 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="542" depart="1355.00">
        <route edges="217 -96 94 395 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="543" depart="1357.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 94"/>
    </vehicle>
    <vehicle id="544" depart="1360.00">
        <route edges="399 -395 -94 96 225 803"/>
    </vehicle>
    <vehicle id="545" depart="1362.50">
        <route edges="-1087 -966 -800 -412 -395 -94 114"/>
    </vehicle>
    <vehicle id="546" depart="1365.00">
        <route edges="-798 -412 -395 -94 96 225"/>
    </vehicle>
    <vehicle id="547" depart="1367.50">
        <route edges="579 807 -523 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="548" depart="1370.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 959 -1071"/>
    </vehicle>
    <vehicle id="549" depart="1372.50">
        <route edges="579 807 -523 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="550" depart="1375.00">
        <route edges="-1273 -1087 -966 968 1145 1167 -1188 -798"/>
    </vehicle>
    <vehicle id="551" depart="1377.50">
        <route edges="204 399 412 798"/>
    </vehicle>
    <vehicle id="552" depart="1380.00">
        <route edges="88 114 504 519 579 807 -523"/>
    </vehicle>
    <vehicle id="553" depart="1382.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="554" depart="1385.00">
        <route edges="-217 -17 71 88 114 504 517"/>
    </vehicle>
    <vehicle id="555" depart="1387.50">
        <route edges="798 -690 -545 -114 204 -207 215"/>
    </vehicle>
    <vehicle id="556" depart="1390.00">
        <route edges="1071 -959 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="557" depart="1392.50">
        <route edges="-807 -579 559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="558" depart="1395.00">
        <route edges="-1214 -3 5 207 399 454"/>
    </vehicle>
    <vehicle id="559" depart="1397.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="560" depart="1400.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="561" depart="1402.50">
        <route edges="-800 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="562" depart="1405.00">
        <route edges="959 -1071 -454 -395 555 690 -798"/>
    </vehicle>
    <vehicle id="563" depart="1407.50">
        <route edges="-1079 -959 -204 114 504 519 579 807"/>
    </vehicle>
    <vehicle id="564" depart="1410.00">
        <route edges="-1262 -3 5 215 528 -1079 -959"/>
    </vehicle>
    <vehicle id="565" depart="1412.50">
        <route edges="-207 -5 3 1262"/>
    </vehicle>
    <vehicle id="566" depart="1415.00">
        <route edges="96 -217 -17 71 88 204"/>
    </vehicle>
    <vehicle id="567" depart="1417.50">
        <route edges="-395 -94 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="568" depart="1420.00">
        <route edges="-207 -5 17 217 225 803 -559 -519"/>
    </vehicle>
    <vehicle id="569" depart="1422.50">
        <route edges="-1273 -1087 1107"/>
    </vehicle>
    <vehicle id="570" depart="1425.00">
        <route edges="-1214 -3 5 215 528"/>
    </vehicle>
    <vehicle id="571" depart="1427.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="572" depart="1430.00">
        <route edges="-583 579"/>
    </vehicle>
    <vehicle id="573" depart="1432.50">
        <route edges="207 -204 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="574" depart="1435.00">
        <route edges="114 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="575" depart="1437.50">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="576" depart="1440.00">
        <route edges="-1273 -1087 -966 -800 -412 454 1071 -959"/>
    </vehicle>
    <vehicle id="577" depart="1442.50">
        <route edges="-434 -399 -207 -5"/>
    </vehicle>
    <vehicle id="578" depart="1445.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 559 -803"/>
    </vehicle>
    <vehicle id="579" depart="1447.50">
        <route edges="-1198 -1107 -966 -800 798 -690 686 -517 519"/>
    </vehicle>
    <vehicle id="580" depart="1450.00">
        <route edges="-559 -519 517 -686 -555"/>
    </vehicle>
    <vehicle id="581" depart="1452.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="582" depart="1455.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -555"/>
    </vehicle>
    <vehicle id="583" depart="1457.50">
        <route edges="-690 -555 395 -399 -204"/>
    </vehicle>
    <vehicle id="584" depart="1460.00">
        <route edges="207 399 412 800 968 1145 1167 -1188"/>
    </vehicle>
    <vehicle id="585" depart="1462.50">
        <route edges="1167 -1188 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="586" depart="1465.00">
        <route edges="-96 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="587" depart="1467.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="588" depart="1470.00">
        <route edges="-1093 -966 -800"/>
    </vehicle>
    <vehicle id="589" depart="1472.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 17 217 -96"/>
    </vehicle>
    <vehicle id="590" depart="1475.00">
        <route edges="-88 -71 5 207 399 412 800 966"/>
    </vehicle>
    <vehicle id="591" depart="1477.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 559"/>
    </vehicle>
    <vehicle id="592" depart="1480.00">
        <route edges="-1214 -3 71 88 204"/>
    </vehicle>
    <vehicle id="593" depart="1482.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="594" depart="1485.00">
        <route edges="-1107 -966 -800 -412 -395 555"/>
    </vehicle>
    <vehicle id="595" depart="1487.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="596" depart="1490.00">
        <route edges="-1262 -3 71 88 114 504 523"/>
    </vehicle>
    <vehicle id="597" depart="1492.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="598" depart="1495.00">
        <route edges="1188 -1167 -1145 -968 -800 798 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="599" depart="1497.50">
        <route edges="-1093 -966 -800 -412 -395 555"/>
    </vehicle>
    <vehicle id="600" depart="1500.00">
        <route edges="-1262 -3 71 88 114 504 523"/>
    </vehicle>
    <vehicle id="601" depart="1502.50">
        <route edges="807 -523 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="602" depart="1505.00">
        <route edges="-1145 -968 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="603" depart="1507.50">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="604" depart="1510.00">
        <route edges="-1273 -1087 -966 -800 -412 -395 555 690"/>
    </vehicle>
    <vehicle id="605" depart="1512.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="606" depart="1515.00">
        <route edges="-1214 -3 5 215 528 -1079 -1071"/>
    </vehicle>
    <vehicle id="607" depart="1517.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 96 225 803 -559"/>
    </vehicle>
    <vehicle id="608" depart="1520.00">
        <route edges="-5 3 1262"/>
    </vehicle>
    <vehicle id="609" depart="1522.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="610" depart="1525.00">
        <route edges="-94 114 545 690"/>
    </vehicle>
    <vehicle id="611" depart="1527.50">
        <route edges="-519 523 -807 -579 583"/>
    </vehicle>
    <vehicle id="612" depart="1530.00">
        <route edges="94 395 434"/>
    </vehicle>
    <vehicle id="613" depart="1532.50">
        <route edges="-215 207 399 -395 -94"/>
    </vehicle>
    <vehicle id="614" depart="1535.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="615" depart="1537.50">
        <route edges="-399 -204 114 545 690 1188 -1167"/>
    </vehicle>
    <vehicle id="616" depart="1540.00">
        <route edges="-1214 -3 71 88 114 545"/>
    </vehicle>
    <vehicle id="617" depart="1542.50">
        <route edges="-559 -519 517 -686 690"/>
    </vehicle>
    <vehicle id="618" depart="1545.00">
        <route edges="579 807 -523 -504 -114 96 -217"/>
    </vehicle>
    <vehicle id="619" depart="1547.50">
        <route edges="-959 399 412 798 1188 -1167"/>
    </vehicle>
    <vehicle id="620" depart="1550.00">
        <route edges="-215 207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="621" depart="1552.50">
        <route edges="807 -523 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="622" depart="1555.00">
        <route edges="-1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="623" depart="1557.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="624" depart="1560.00">
        <route edges="96 -217 -17 5 207 399 454"/>
    </vehicle>
    <vehicle id="625" depart="1562.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="626" depart="1565.00">
        <route edges="-399 -204 114 504 519 559"/>
    </vehicle>
    <vehicle id="627" depart="1567.50">
        <route edges="-1173 1167 -1188 -798 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="628" depart="1570.00">
        <route edges="559 -803 -225 -96"/>
    </vehicle>
    <vehicle id="629" depart="1572.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="630" depart="1575.00">
        <route edges="966 1107 1198 -1180 -434 -395 555 686 -517 519 559"/>
    </vehicle>
    <vehicle id="631" depart="1577.50">
        <route edges="-1273 -1087 1107 1198 -1180 -434 412 800 966"/>
    </vehicle>
    <vehicle id="632" depart="1580.00">
        <route edges="217 225 803 -559 579"/>
    </vehicle>
    <vehicle id="633" depart="1582.50">
        <route edges="-800 -412 -395 -94 114"/>
    </vehicle>
    <vehicle id="634" depart="1585.00">
        <route edges="559 -803 -225 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="635" depart="1587.50">
        <route edges="798 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="636" depart="1590.00">
        <route edges="579 807 -523 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="637" depart="1592.50">
        <route edges="-217 -17 3 1262"/>
    </vehicle>
    <vehicle id="638" depart="1595.00">
        <route edges="-1262 -3 71 88 204 -207 -5"/>
    </vehicle>
    <vehicle id="639" depart="1597.50">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="640" depart="1600.00">
        <route edges="215 528 -1079 -959 399 454"/>
    </vehicle>
    <vehicle id="641" depart="1602.50">
        <route edges="-207 215 528 -1079 -1071 -454 412 800 968"/>
    </vehicle>
    <vehicle id="642" depart="1605.00">
        <route edges="215 528 -1079 -959 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="643" depart="1607.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="644" depart="1610.00">
        <route edges="-1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="645" depart="1612.50">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="646" depart="1615.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="647" depart="1617.50">
        <route edges="-583 -519 517 -686 -555 395 434 1180"/>
    </vehicle>
    <vehicle id="648" depart="1620.00">
        <route edges="-798 -412 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="649" depart="1622.50">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="650" depart="1625.00">
        <route edges="-1214 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="651" depart="1627.50">
        <route edges="399 412 800 968"/>
    </vehicle>
    <vehicle id="652" depart="1630.00">
        <route edges="5 207 -204 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="653" depart="1632.50">
        <route edges="-71 5 215 528"/>
    </vehicle>
    <vehicle id="654" depart="1635.00">
        <route edges="-1214 -3 71 88 94"/>
    </vehicle>
    <vehicle id="655" depart="1637.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="656" depart="1640.00">
        <route edges="-686 -555 395 -399 -204"/>
    </vehicle>
    <vehicle id="657" depart="1642.50">
        <route edges="-1173 -1145 -968 -800 798"/>
    </vehicle>
    <vehicle id="658" depart="1645.00">
        <route edges="-1262 -3 71 88 204 -207"/>
    </vehicle>
    <vehicle id="659" depart="1647.50">
        <route edges="-1262 -3 5 215"/>
    </vehicle>
    <vehicle id="660" depart="1650.00">
        <route edges="-1214 -3 71 88 114 504 523 -807 -579"/>
    </vehicle>
    <vehicle id="661" depart="1652.50">
        <route edges="-1262 -3 5 207 399 434 1180"/>
    </vehicle>
    <vehicle id="662" depart="1655.00">
        <route edges="1145 1167 -1188 -798 -412 454 1071"/>
    </vehicle>
    <vehicle id="663" depart="1657.50">
        <route edges="523 -807 -579 -519 -504 -114 204 959"/>
    </vehicle>
    <vehicle id="664" depart="1660.00">
        <route edges="399 454 1071 -959 -204"/>
    </vehicle>
    <vehicle id="665" depart="1662.50">
        <route edges="-1262 -3 71 88 114 545 690"/>
    </vehicle>
    <vehicle id="666" depart="1665.00">
        <route edges="504 517 -686 690 -798 -412"/>
    </vehicle>
    <vehicle id="667" depart="1667.50">
        <route edges="-3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="668" depart="1670.00">
        <route edges="1180 -1198 -1107 -966 -800 798 -690 -545 -114"/>
    </vehicle>
    <vehicle id="669" depart="1672.50">
        <route edges="-1262 -3 71 88 94 395"/>
    </vehicle>
    <vehicle id="670" depart="1675.00">
        <route edges="545 690 1188 -1167"/>
    </vehicle>
    <vehicle id="671" depart="1677.50">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="672" depart="1680.00">
        <route edges="519 579 807 -523 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="673" depart="1682.50">
        <route edges="-1173 1167 -1188 -798 -412"/>
    </vehicle>
    <vehicle id="674" depart="1685.00">
        <route edges="-583 -519 517 -686 -555 395 -399"/>
    </vehicle>
    <vehicle id="675" depart="1687.50">
        <route edges="-1214 -3 71 88 114 545 -555"/>
    </vehicle>
    <vehicle id="676" depart="1690.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 71 88"/>
    </vehicle>
    <vehicle id="677" depart="1692.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 71 88"/>
    </vehicle>
    <vehicle id="678" depart="1695.00">
        <route edges="1107 1198 -1180 -434 -395 555 -545 504 517 -686"/>
    </vehicle>
    <vehicle id="679" depart="1697.50">
        <route edges="71 88 204 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="680" depart="1700.00">
        <route edges="-1079 -1071 -454 412"/>
    </vehicle>
    <vehicle id="681" depart="1702.50">
        <route edges="-1093 -966 -800 -412 -399 -207 215 528"/>
    </vehicle>
    <vehicle id="682" depart="1705.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="683" depart="1707.50">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="684" depart="1710.00">
        <route edges="-504 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="685" depart="1712.50">
        <route edges="-1198 -1107 -966 -800 -412 454 1071 1079 -528"/>
    </vehicle>
    <vehicle id="686" depart="1715.00">
        <route edges="-96 94 555 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="687" depart="1717.50">
        <route edges="71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="688" depart="1720.00">
        <route edges="-454 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="689" depart="1722.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 559 -803 -225"/>
    </vehicle>
    <vehicle id="690" depart="1725.00">
        <route edges="-690 -555 395 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="691" depart="1727.50">
        <route edges="803 -559 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="692" depart="1730.00">
        <route edges="1079 -528 -215 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="693" depart="1732.50">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="694" depart="1735.00">
        <route edges="1071 -959 -204 114 504 519"/>
    </vehicle>
    <vehicle id="695" depart="1737.50">
        <route edges="803 -559 -519 -504 -114 94 555"/>
    </vehicle>
    <vehicle id="696" depart="1740.00">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="697" depart="1742.50">
        <route edges="-519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="698" depart="1745.00">
        <route edges="-96 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="699" depart="1747.50">
        <route edges="504 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="700" depart="1750.00">
        <route edges="-434 -395 555"/>
    </vehicle>
    <vehicle id="701" depart="1752.50">
        <route edges="-959 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="702" depart="1755.00">
        <route edges="-583 579 807 -523 519"/>
    </vehicle>
    <vehicle id="703" depart="1757.50">
        <route edges="-583 -519 523 -807"/>
    </vehicle>
    <vehicle id="704" depart="1760.00">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="705" depart="1762.50">
        <route edges="545 -555 -94 -88 -71"/>
    </vehicle>
    <vehicle id="706" depart="1765.00">
        <route edges="-3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="707" depart="1767.50">
        <route edges="690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="708" depart="1770.00">
        <route edges="-690 -555 395 412 800 966 1093"/>
    </vehicle>
    <vehicle id="709" depart="1772.50">
        <route edges="-225 -96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="710" depart="1775.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 -88 -71 5"/>
    </vehicle>
    <vehicle id="711" depart="1777.50">
        <route edges="-1079 -959 -204 94 395"/>
    </vehicle>
    <vehicle id="712" depart="1780.00">
        <route edges="1167 -1188 -798 -412 454 1071"/>
    </vehicle>
    <vehicle id="713" depart="1782.50">
        <route edges="-1087 1093"/>
    </vehicle>
    <vehicle id="714" depart="1785.00">
        <route edges="-583 -519 517 -686 -545 504"/>
    </vehicle>
    <vehicle id="715" depart="1787.50">
        <route edges="-1093 -966 -800 -412 -395"/>
    </vehicle>
    <vehicle id="716" depart="1790.00">
        <route edges="966 1087 1273"/>
    </vehicle>
    <vehicle id="717" depart="1792.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="718" depart="1795.00">
        <route edges="807 -523 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="719" depart="1797.50">
        <route edges="-1214 -3 71 88"/>
    </vehicle>
    <vehicle id="720" depart="1800.00">
        <route edges="1071 1079 -528"/>
    </vehicle>
    <vehicle id="721" depart="1802.50">
        <route edges="1198 -1180 -434 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="722" depart="1805.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="723" depart="1807.50">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="724" depart="1810.00">
        <route edges="-545 -114 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="725" depart="1812.50">
        <route edges="517 -686 -555 395 -399 -204"/>
    </vehicle>
    <vehicle id="726" depart="1815.00">
        <route edges="-1198 -1107 -966 -800 798"/>
    </vehicle>
    <vehicle id="727" depart="1817.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="728" depart="1820.00">
        <route edges="-71 5 207 399 434 1180 -1198 -1107 -966 -800"/>
    </vehicle>
    <vehicle id="729" depart="1822.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 523 -807 -579"/>
    </vehicle>
    <vehicle id="730" depart="1825.00">
        <route edges="-1173 -1145 -968 966"/>
    </vehicle>
    <vehicle id="731" depart="1827.50">
        <route edges="1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="732" depart="1830.00">
        <route edges="-1071 -454 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="733" depart="1832.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="734" depart="1835.00">
        <route edges="-959 -204 94 555 -545 -114"/>
    </vehicle>
    <vehicle id="735" depart="1837.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="736" depart="1840.00">
        <route edges="523 -807 -579 559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="737" depart="1842.50">
        <route edges="-583 -519 517 -686 -555 395 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="738" depart="1845.00">
        <route edges="-583 -519 517 -686 -555 395 454 1071 -959"/>
    </vehicle>
    <vehicle id="739" depart="1847.50">
        <route edges="-1093 -966 -800 798 1188"/>
    </vehicle>
    <vehicle id="740" depart="1850.00">
        <route edges="-519 523 -807 -579 583"/>
    </vehicle>
    <vehicle id="741" depart="1852.50">
        <route edges="966 1107 1198 -1180 -434 -395 -94 -88"/>
    </vehicle>
    <vehicle id="742" depart="1855.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="743" depart="1857.50">
        <route edges="-1145 -968 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="744" depart="1860.00">
        <route edges="-523 517 -686 690 -798 -412"/>
    </vehicle>
    <vehicle id="745" depart="1862.50">
        <route edges="690 -798 -412 -399 959"/>
    </vehicle>
    <vehicle id="746" depart="1865.00">
        <route edges="-1093 -966 -800 -412 -399 959 -1071"/>
    </vehicle>
    <vehicle id="747" depart="1867.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 17 217"/>
    </vehicle>
    <vehicle id="748" depart="1870.00">
        <route edges="5 207 399 434 1180 -1198"/>
    </vehicle>
    <vehicle id="749" depart="1872.50">
        <route edges="-1079 -959 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="750" depart="1875.00">
        <route edges="-1079 -959 -204 114 504 523 -807 -579"/>
    </vehicle>
    <vehicle id="751" depart="1877.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="752" depart="1880.00">
        <route edges="-583 559 -803"/>
    </vehicle>
    <vehicle id="753" depart="1882.50">
        <route edges="-1214 -3 71 88 114 504 523 -807 -579"/>
    </vehicle>
    <vehicle id="754" depart="1885.00">
        <route edges="545 690 -798"/>
    </vehicle>
    <vehicle id="755" depart="1887.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="756" depart="1890.00">
        <route edges="-1262 -3 5 207 399 412 800 968 1145 1167"/>
    </vehicle>
    <vehicle id="757" depart="1892.50">
        <route edges="-1087 -966 -800 -412 454 1071 1079 -528"/>
    </vehicle>
    <vehicle id="758" depart="1895.00">
        <route edges="-800 798 -690 -555 395 412"/>
    </vehicle>
    <vehicle id="759" depart="1897.50">
        <route edges="-1214 -3 17 217 225 803 -559 579 807 -523"/>
    </vehicle>
    <vehicle id="760" depart="1900.00">
        <route edges="559 -803 -225 -217"/>
    </vehicle>
    <vehicle id="761" depart="1902.50">
        <route edges="217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="762" depart="1905.00">
        <route edges="-1173 1167 -1188 -798 -412 -395 555"/>
    </vehicle>
    <vehicle id="763" depart="1907.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="764" depart="1910.00">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="765" depart="1912.50">
        <route edges="217 -96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="766" depart="1915.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 96 225 803 -559"/>
    </vehicle>
    <vehicle id="767" depart="1917.50">
        <route edges="1167 -1188 -798 -412 -395"/>
    </vehicle>
    <vehicle id="768" depart="1920.00">
        <route edges="803 -559 -519 523"/>
    </vehicle>
    <vehicle id="769" depart="1922.50">
        <route edges="-1214 -3 17 217 -96"/>
    </vehicle>
    <vehicle id="770" depart="1925.00">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="771" depart="1927.50">
        <route edges="-1214 -3 71 88 94 555 -545 -114"/>
    </vehicle>
    <vehicle id="772" depart="1930.00">
        <route edges="-1214 -3 71 88 114 545 -555"/>
    </vehicle>
    <vehicle id="773" depart="1932.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="774" depart="1935.00">
        <route edges="523 -807 -579 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="775" depart="1937.50">
        <route edges="-686 -545 504 519 583"/>
    </vehicle>
    <vehicle id="776" depart="1940.00">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="777" depart="1942.50">
        <route edges="-1214 -3 71 88 94 555"/>
    </vehicle>
    <vehicle id="778" depart="1945.00">
        <route edges="523 -807 -579 583"/>
    </vehicle>
    <vehicle id="779" depart="1947.50">
        <route edges="-583 -519 -504 -114 204 399 -395"/>
    </vehicle>
    <vehicle id="780" depart="1950.00">
        <route edges="-1093 -966 -800 798 -690 -545 504 517"/>
    </vehicle>
    <vehicle id="781" depart="1952.50">
        <route edges="690 -798 -412 -399 -207 -5 71"/>
    </vehicle>
    <vehicle id="782" depart="1955.00">
        <route edges="1188 -1167 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="783" depart="1957.50">
        <route edges="-399 -204 114 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="784" depart="1960.00">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="785" depart="1962.50">
        <route edges="-1087 -966 -800 -412"/>
    </vehicle>
    <vehicle id="786" depart="1965.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="787" depart="1967.50">
        <route edges="519 559 -803 -225 -96 204"/>
    </vehicle>
    <vehicle id="788" depart="1970.00">
        <route edges="-71 5 207 399 412 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="789" depart="1972.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="790" depart="1975.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="791" depart="1977.50">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="792" depart="1980.00">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="793" depart="1982.50">
        <route edges="686 -517 519 579"/>
    </vehicle>
    <vehicle id="794" depart="1985.00">
        <route edges="-96 114 545 -555 -94 96 -217 -17"/>
    </vehicle>
    <vehicle id="795" depart="1987.50">
        <route edges="-1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="796" depart="1990.00">
        <route edges="96 -217 -17 5 215"/>
    </vehicle>
    <vehicle id="797" depart="1992.50">
        <route edges="-1188 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="798" depart="1995.00">
        <route edges="88 204 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="799" depart="1997.50">
        <route edges="519 583"/>
    </vehicle>
    <vehicle id="800" depart="2000.00">
        <route edges="207 -204 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="801" depart="2002.50">
        <route edges="-88 -71 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="802" depart="2005.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 96 225 803"/>
    </vehicle>
    <vehicle id="803" depart="2007.50">
        <route edges="-1093 -966 -800 -412 -395 -94"/>
    </vehicle>
    <vehicle id="804" depart="2010.00">
        <route edges="-686 -545 -114 204 -207 -5 71 88"/>
    </vehicle>
    <vehicle id="805" depart="2012.50">
        <route edges="-1214 -3 71 88 114 504 519 559 -803"/>
    </vehicle>
    <vehicle id="806" depart="2015.00">
        <route edges="5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="807" depart="2017.50">
        <route edges="-17 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="808" depart="2020.00">
        <route edges="-1093 1107 1198 -1180 -434 412 800"/>
    </vehicle>
    <vehicle id="809" depart="2022.50">
        <route edges="-968 -800 -412 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="810" depart="2025.00">
        <route edges="-114 94 555 690 -798 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="811" depart="2027.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="812" depart="2030.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="813" depart="2032.50">
        <route edges="559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="814" depart="2035.00">
        <route edges="559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="815" depart="2037.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="816" depart="2040.00">
        <route edges="-523 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="817" depart="2042.50">
        <route edges="-217 -17 5 207 -204"/>
    </vehicle>
    <vehicle id="818" depart="2045.00">
        <route edges="-1214 -3 5 207 399 412"/>
    </vehicle>
    <vehicle id="819" depart="2047.50">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807 -579"/>
    </vehicle>
    <vehicle id="820" depart="2050.00">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="821" depart="2052.50">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="822" depart="2055.00">
        <route edges="519 559 -803 -225 -96 204 959 1079 -528 -215"/>
    </vehicle>
    <vehicle id="823" depart="2057.50">
        <route edges="-800 798 -690 -555"/>
    </vehicle>
    <vehicle id="824" depart="2060.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="825" depart="2062.50">
        <route edges="434 1180 -1198 -1107 1087 1273"/>
    </vehicle>
    <vehicle id="826" depart="2065.00">
        <route edges="-1262 -3 5 207 399 434 1180"/>
    </vehicle>
    <vehicle id="827" depart="2067.50">
        <route edges="-1093 1107 1198 -1180"/>
    </vehicle>
    <vehicle id="828" depart="2070.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="829" depart="2072.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="830" depart="2075.00">
        <route edges="-583 -519 517 -686 690 -798 800 968"/>
    </vehicle>
    <vehicle id="831" depart="2077.50">
        <route edges="-583 -519 517 -686 -555 395 434 1180"/>
    </vehicle>
    <vehicle id="832" depart="2080.00">
        <route edges="-207 -5 71 88 96 -217 -17"/>
    </vehicle>
    <vehicle id="833" depart="2082.50">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="834" depart="2085.00">
        <route edges="-1180 -434 412 800 966 1093"/>
    </vehicle>
    <vehicle id="835" depart="2087.50">
        <route edges="-1262 -3 71 88 114 504 519 559"/>
    </vehicle>
    <vehicle id="836" depart="2090.00">
        <route edges="-1214 -3 5 207 399 454 1071"/>
    </vehicle>
    <vehicle id="837" depart="2092.50">
        <route edges="-504 -114 96 225 803"/>
    </vehicle>
    <vehicle id="838" depart="2095.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="839" depart="2097.50">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="840" depart="2100.00">
        <route edges="71 88 114 504 517 -686"/>
    </vehicle>
    <vehicle id="841" depart="2102.50">
        <route edges="-583 -519 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="842" depart="2105.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="843" depart="2107.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="844" depart="2110.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="845" depart="2112.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="846" depart="2115.00">
        <route edges="412 798 -690 -545 -114 94"/>
    </vehicle>
    <vehicle id="847" depart="2117.50">
        <route edges="-1214 -3 17 217"/>
    </vehicle>
    <vehicle id="848" depart="2120.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="849" depart="2122.50">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="850" depart="2125.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="851" depart="2127.50">
        <route edges="-1079 -959 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="852" depart="2130.00">
        <route edges="-583 -519 -504 -114 -88 -71 3"/>
    </vehicle>
    <vehicle id="853" depart="2132.50">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="854" depart="2135.00">
        <route edges="-1093 -966 -800 -412 -399 -207 215"/>
    </vehicle>
    <vehicle id="855" depart="2137.50">
        <route edges="399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="856" depart="2140.00">
        <route edges="-966 -800 -412 434 1180 -1198 -1107 1087 1273"/>
    </vehicle>
    <vehicle id="857" depart="2142.50">
        <route edges="-1262 -3 5 207 959 1079 -528 -215"/>
    </vehicle>
    <vehicle id="858" depart="2145.00">
        <route edges="1188 -1167 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="859" depart="2147.50">
        <route edges="412 798 -690 686 -517 519 579 807"/>
    </vehicle>
    <vehicle id="860" depart="2150.00">
        <route edges="-583 -519 -504 -114 94"/>
    </vehicle>
    <vehicle id="861" depart="2152.50">
        <route edges="-1173 -1145 -968 -800 798 1188"/>
    </vehicle>
    <vehicle id="862" depart="2155.00">
        <route edges="-1079 -1071 -454 -395 555 690 -798"/>
    </vehicle>
    <vehicle id="863" depart="2157.50">
        <route edges="523 -807 -579 -519 517 -686 690 -798 800 968 1145 1167 -1188"/>
    </vehicle>
    <vehicle id="864" depart="2160.00">
        <route edges="-807 -579 559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="865" depart="2162.50">
        <route edges="966 1107 1198 -1180 -434 412 800 968"/>
    </vehicle>
    <vehicle id="866" depart="2165.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88"/>
    </vehicle>
    <vehicle id="867" depart="2167.50">
        <route edges="966 1093"/>
    </vehicle>
    <vehicle id="868" depart="2170.00">
        <route edges="-1180 -434 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="869" depart="2172.50">
        <route edges="-686 -555 395 454 1071 1079"/>
    </vehicle>
    <vehicle id="870" depart="2175.00">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="871" depart="2177.50">
        <route edges="-399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="872" depart="2180.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="873" depart="2182.50">
        <route edges="807 -523 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="874" depart="2185.00">
        <route edges="215 528 -1079 -959 -207 -5 17 217 -96"/>
    </vehicle>
    <vehicle id="875" depart="2187.50">
        <route edges="-1173 1167 -1188 -798 -412 -399 959 -1071"/>
    </vehicle>
    <vehicle id="876" depart="2190.00">
        <route edges="1145 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="877" depart="2192.50">
        <route edges="-225 -217 -17 5 215 528"/>
    </vehicle>
    <vehicle id="878" depart="2195.00">
        <route edges="-3 71 88 114 504 519 559"/>
    </vehicle>
    <vehicle id="879" depart="2197.50">
        <route edges="-1093 -966 -800 -412 -399 -207 215"/>
    </vehicle>
    <vehicle id="880" depart="2200.00">
        <route edges="-114 94 555 690 -798 800 966 1107"/>
    </vehicle>
    <vehicle id="881" depart="2202.50">
        <route edges="-3 5 207 959 1079 -528"/>
    </vehicle>
    <vehicle id="882" depart="2205.00">
        <route edges="-395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="883" depart="2207.50">
        <route edges="-1093 -966 -800 798 -690 -555"/>
    </vehicle>
    <vehicle id="884" depart="2210.00">
        <route edges="959 -1071 -454 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="885" depart="2212.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="886" depart="2215.00">
        <route edges="204 399 -395 555 686 -517 519 579 807 -523"/>
    </vehicle>
    <vehicle id="887" depart="2217.50">
        <route edges="-583 -519 -504 -114 204 959 1079 -528"/>
    </vehicle>
    <vehicle id="888" depart="2220.00">
        <route edges="204 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="889" depart="2222.50">
        <route edges="217 -96 94 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="890" depart="2225.00">
        <route edges="5 207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="891" depart="2227.50">
        <route edges="545 686 -517 519 559 -803 -225"/>
    </vehicle>
    <vehicle id="892" depart="2230.00">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="893" depart="2232.50">
        <route edges="71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="894" depart="2235.00">
        <route edges="-523 -504 545 686 -517"/>
    </vehicle>
    <vehicle id="895" depart="2237.50">
        <route edges="-579 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="896" depart="2240.00">
        <route edges="545 -555 -94 -88 -71 3"/>
    </vehicle>
    <vehicle id="897" depart="2242.50">
        <route edges="-454 -399 -207 -5"/>
    </vehicle>
    <vehicle id="898" depart="2245.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 94"/>
    </vehicle>
    <vehicle id="899" depart="2247.50">
        <route edges="-583 -519 517 -686 -555 395 412 798 -690"/>
    </vehicle>
    <vehicle id="900" depart="2250.00">
        <route edges="-399 -204 114 504 519 583"/>
    </vehicle>
    <vehicle id="901" depart="2252.50">
        <route edges="-1145 -968 -800 798 -690 686 -517 519 559 -803 -225"/>
    </vehicle>
    <vehicle id="902" depart="2255.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="903" depart="2257.50">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="904" depart="2260.00">
        <route edges="-504 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="905" depart="2262.50">
        <route edges="1167 -1188 -798 -412 454 1071"/>
    </vehicle>
    <vehicle id="906" depart="2265.00">
        <route edges="-583 -519 -504 -114 204 959 1079"/>
    </vehicle>
    <vehicle id="907" depart="2267.50">
        <route edges="1180 -1198 -1107 -966 -800 798 -690 686 -517 519 579 807 -523"/>
    </vehicle>
    <vehicle id="908" depart="2270.00">
        <route edges="-504 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="909" depart="2272.50">
        <route edges="-399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="910" depart="2275.00">
        <route edges="-559 -519 517 -686 690 -798 800 966 1087"/>
    </vehicle>
    <vehicle id="911" depart="2277.50">
        <route edges="399 -395 -94 96 225 803"/>
    </vehicle>
    <vehicle id="912" depart="2280.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="913" depart="2282.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="914" depart="2285.00">
        <route edges="-5 71 88 114"/>
    </vehicle>
    <vehicle id="915" depart="2287.50">
        <route edges="-559 -519 517 -686"/>
    </vehicle>
    <vehicle id="916" depart="2290.00">
        <route edges="-1214 -3 17 217 225 803 -559"/>
    </vehicle>
    <vehicle id="917" depart="2292.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 -1145 -968 -800"/>
    </vehicle>
    <vehicle id="918" depart="2295.00">
        <route edges="207 -204 114 504 519 583"/>
    </vehicle>
    <vehicle id="919" depart="2297.50">
        <route edges="1188 -1167 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="920" depart="2300.00">
        <route edges="800 966 1093"/>
    </vehicle>
    <vehicle id="921" depart="2302.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="922" depart="2305.00">
        <route edges="-88 -71 5 207 399 412 800 968 1145 1167"/>
    </vehicle>
    <vehicle id="923" depart="2307.50">
        <route edges="207 -204 114 504 519 583"/>
    </vehicle>
    <vehicle id="924" depart="2310.00">
        <route edges="-1262 -3 5 207 399 412 798 -690"/>
    </vehicle>
    <vehicle id="925" depart="2312.50">
        <route edges="-94 114 504 519 579 807 -523"/>
    </vehicle>
    <vehicle id="926" depart="2315.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="927" depart="2317.50">
        <route edges="807 -523 -504 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="928" depart="2320.00">
        <route edges="207 -204 114 504 519 559"/>
    </vehicle>
    <vehicle id="929" depart="2322.50">
        <route edges="-1214 -3 5 207 399 434 1180 -1198"/>
    </vehicle>
    <vehicle id="930" depart="2325.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="931" depart="2327.50">
        <route edges="1079 -528 -215 207 399 412 798 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="932" depart="2330.00">
        <route edges="-225 -96 114 504 523"/>
    </vehicle>
    <vehicle id="933" depart="2332.50">
        <route edges="-1107 -966 968 1145 1167"/>
    </vehicle>
    <vehicle id="934" depart="2335.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="935" depart="2337.50">
        <route edges="114 545 690 -798 800 966"/>
    </vehicle>
    <vehicle id="936" depart="2340.00">
        <route edges="1188 -1167 -1145 -968 -800 -412 -399 959 -1071 -454"/>
    </vehicle>
    <vehicle id="937" depart="2342.50">
        <route edges="-225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="938" depart="2345.00">
        <route edges="-798 -412 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="939" depart="2347.50">
        <route edges="94 555 690 -798 800"/>
    </vehicle>
    <vehicle id="940" depart="2350.00">
        <route edges="-1214 -3 71 88 94 555 686 -517 -504"/>
    </vehicle>
    <vehicle id="941" depart="2352.50">
        <route edges="94 555 686 -517"/>
    </vehicle>
    <vehicle id="942" depart="2355.00">
        <route edges="-583 -519 517 -686 690 -798 -412"/>
    </vehicle>
    <vehicle id="943" depart="2357.50">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="944" depart="2360.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="945" depart="2362.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 579 807 -523"/>
    </vehicle>
    <vehicle id="946" depart="2365.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="947" depart="2367.50">
        <route edges="-504 545 690"/>
    </vehicle>
    <vehicle id="948" depart="2370.00">
        <route edges="-1107 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="949" depart="2372.50">
        <route edges="-583 -519 -504 -114 204 959 -1071 -454"/>
    </vehicle>
    <vehicle id="950" depart="2375.00">
        <route edges="-1273 -1087 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="951" depart="2377.50">
        <route edges="555 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="952" depart="2380.00">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="953" depart="2382.50">
        <route edges="-555 -94 114 504 519 583"/>
    </vehicle>
    <vehicle id="954" depart="2385.00">
        <route edges="579 807 -523 -504 -114 204 959 -1071"/>
    </vehicle>
    <vehicle id="955" depart="2387.50">
        <route edges="395 412 798 -690 -545"/>
    </vehicle>
    <vehicle id="956" depart="2390.00">
        <route edges="217 -96 204 -207 215 528"/>
    </vehicle>
    <vehicle id="957" depart="2392.50">
        <route edges="-545 -114 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="958" depart="2395.00">
        <route edges="-94 204 959 -1071 -454"/>
    </vehicle>
    <vehicle id="959" depart="2397.50">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="960" depart="2400.00">
        <route edges="1180 -1198 -1107 -966 968 1145 1167"/>
    </vehicle>
    <vehicle id="961" depart="2402.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="962" depart="2405.00">
        <route edges="-1214 -3 5 207 399 434 1180 -1198"/>
    </vehicle>
    <vehicle id="963" depart="2407.50">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="964" depart="2410.00">
        <route edges="-94 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="965" depart="2412.50">
        <route edges="-686 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="966" depart="2415.00">
        <route edges="-1093 -966 -800 -412 -399 -207 215 528"/>
    </vehicle>
    <vehicle id="967" depart="2417.50">
        <route edges="395 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="968" depart="2420.00">
        <route edges="-217 -17 5"/>
    </vehicle>
    <vehicle id="969" depart="2422.50">
        <route edges="-207 -5 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="970" depart="2425.00">
        <route edges="-968 966 1087 1273"/>
    </vehicle>
    <vehicle id="971" depart="2427.50">
        <route edges="559 -803 -225 -96 94 395 454"/>
    </vehicle>
    <vehicle id="972" depart="2430.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1107 1198 -1180"/>
    </vehicle>
    <vehicle id="973" depart="2432.50">
        <route edges="-399 -204 114 545 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="974" depart="2435.00">
        <route edges="-545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="975" depart="2437.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 579"/>
    </vehicle>
    <vehicle id="976" depart="2440.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="977" depart="2442.50">
        <route edges="-225 -96 204 -207 -5"/>
    </vehicle>
    <vehicle id="978" depart="2445.00">
        <route edges="-1087 -966 -800 -412"/>
    </vehicle>
    <vehicle id="979" depart="2447.50">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="980" depart="2450.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="981" depart="2452.50">
        <route edges="-217 -17 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="982" depart="2455.00">
        <route edges="-583 559 -803 -225 -217"/>
    </vehicle>
    <vehicle id="983" depart="2457.50">
        <route edges="-559 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="984" depart="2460.00">
        <route edges="800 966 1087 1273"/>
    </vehicle>
    <vehicle id="985" depart="2462.50">
        <route edges="-579 -519 517 -686 690 -798 800 968 1145 1167"/>
    </vehicle>
    <vehicle id="986" depart="2465.00">
        <route edges="579 807 -523 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="987" depart="2467.50">
        <route edges="-454 -395 -94 96 225"/>
    </vehicle>
    <vehicle id="988" depart="2470.00">
        <route edges="-225 -217 -17"/>
    </vehicle>
    <vehicle id="989" depart="2472.50">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 96 -217"/>
    </vehicle>
    <vehicle id="990" depart="2475.00">
        <route edges="-1145 -968 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="991" depart="2477.50">
        <route edges="-1167 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="992" depart="2480.00">
        <route edges="-1107 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="993" depart="2482.50">
        <route edges="579 807 -523 517 -686 690 -798"/>
    </vehicle>
    <vehicle id="994" depart="2485.00">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="995" depart="2487.50">
        <route edges="-1273 -1087 -966 -800 798 1188 -1167"/>
    </vehicle>
    <vehicle id="996" depart="2490.00">
        <route edges="-583 -519 517 -686 -555 395 454 1071 -959"/>
    </vehicle>
    <vehicle id="997" depart="2492.50">
        <route edges="-690 -555 395 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="998" depart="2495.00">
        <route edges="-1262 -3 5 207 399 412 800 968"/>
    </vehicle>
    <vehicle id="999" depart="2497.50">
        <route edges="-1262 -3 71 88 94"/>
    </vehicle>
    <vehicle id="1000" depart="2500.00">
        <route edges="-454 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1001" depart="2502.50">
        <route edges="-1262 -3 17 217 225 803 -559 579 807 -523"/>
    </vehicle>
    <vehicle id="1002" depart="2505.00">
        <route edges="1071 -959 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1003" depart="2507.50">
        <route edges="-583 -519 -504 -114 204 959 1079 -528"/>
    </vehicle>
    <vehicle id="1004" depart="2510.00">
        <route edges="-523 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1005" depart="2512.50">
        <route edges="1188 -1167 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1006" depart="2515.00">
        <route edges="-207 215 528 -1079 -1071 -454 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1007" depart="2517.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1008" depart="2520.00">
        <route edges="-71 5 207 399 454 1071"/>
    </vehicle>
    <vehicle id="1009" depart="2522.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="1010" depart="2525.00">
        <route edges="412 798 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="1011" depart="2527.50">
        <route edges="434 1180 -1198 -1107 -966 -800 798 -690 -545 504"/>
    </vehicle>
    <vehicle id="1012" depart="2530.00">
        <route edges="-579 -519 517 -686 -555 395 454 1071"/>
    </vehicle>
    <vehicle id="1013" depart="2532.50">
        <route edges="-1167 -1145 -968 966 1107 1198 -1180 -434 412 800 968"/>
    </vehicle>
    <vehicle id="1014" depart="2535.00">
        <route edges="968 1145 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1015" depart="2537.50">
        <route edges="-3 17 217"/>
    </vehicle>
    <vehicle id="1016" depart="2540.00">
        <route edges="579 807 -523 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="1017" depart="2542.50">
        <route edges="-1173 1167 -1188 -798 -412 -399 959"/>
    </vehicle>
    <vehicle id="1018" depart="2545.00">
        <route edges="-559 -519 517 -686 -555 395 434"/>
    </vehicle>
    <vehicle id="1019" depart="2547.50">
        <route edges="-690 -555 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="1020" depart="2550.00">
        <route edges="-412 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="1021" depart="2552.50">
        <route edges="-1214 -3 71 88"/>
    </vehicle>
    <vehicle id="1022" depart="2555.00">
        <route edges="-966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1023" depart="2557.50">
        <route edges="-1167 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1024" depart="2560.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1025" depart="2562.50">
        <route edges="-966 -800 -412 -399 -207 -5 71"/>
    </vehicle>
    <vehicle id="1026" depart="2565.00">
        <route edges="-395 -94 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1027" depart="2567.50">
        <route edges="-555 -94 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1028" depart="2570.00">
        <route edges="-959 -204 94 555 -545"/>
    </vehicle>
    <vehicle id="1029" depart="2572.50">
        <route edges="-1093 -966 -800 -412 -395"/>
    </vehicle>
    <vehicle id="1030" depart="2575.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1031" depart="2577.50">
        <route edges="-1262 -3 5"/>
    </vehicle>
    <vehicle id="1032" depart="2580.00">
        <route edges="-1173 1167 -1188 -798 -412 -399 -207 -5"/>
    </vehicle>
    <vehicle id="1033" depart="2582.50">
        <route edges="517 -686 -555 395 454 1071 1079 -528 -215"/>
    </vehicle>
    <vehicle id="1034" depart="2585.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1035" depart="2587.50">
        <route edges="-1214 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1036" depart="2590.00">
        <route edges="-1214 -3 71"/>
    </vehicle>
    <vehicle id="1037" depart="2592.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1038" depart="2595.00">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1039" depart="2597.50">
        <route edges="-225 -96 114 504 523"/>
    </vehicle>
    <vehicle id="1040" depart="2600.00">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="1041" depart="2602.50">
        <route edges="399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1042" depart="2605.00">
        <route edges="5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1043" depart="2607.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1044" depart="2610.00">
        <route edges="966 1107 1198 -1180 -434 -395 555 -545 504"/>
    </vehicle>
    <vehicle id="1045" depart="2612.50">
        <route edges="-1214 -3 5 207 399 412 800"/>
    </vehicle>
    <vehicle id="1046" depart="2615.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1047" depart="2617.50">
        <route edges="-1262 -3 71 88 114 504 517 -686"/>
    </vehicle>
    <vehicle id="1048" depart="2620.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1049" depart="2622.50">
        <route edges="959 1079 -528 -215 -5 3 1214"/>
    </vehicle>
    <vehicle id="1050" depart="2625.00">
        <route edges="-1167 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1051" depart="2627.50">
        <route edges="555 -545 -114 -88 -71 5"/>
    </vehicle>
    <vehicle id="1052" depart="2630.00">
        <route edges="204 -207 -5 17"/>
    </vehicle>
    <vehicle id="1053" depart="2632.50">
        <route edges="968 1145 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1054" depart="2635.00">
        <route edges="217 -96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1055" depart="2637.50">
        <route edges="-1273 -1087 -966 -800 798 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="1056" depart="2640.00">
        <route edges="17 217 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1057" depart="2642.50">
        <route edges="517 -686 690 -798 -412"/>
    </vehicle>
    <vehicle id="1058" depart="2645.00">
        <route edges="504 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1059" depart="2647.50">
        <route edges="528 -1079 -959 -207 -5 17"/>
    </vehicle>
    <vehicle id="1060" depart="2650.00">
        <route edges="-225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="1061" depart="2652.50">
        <route edges="-114 94 395 434 1180 -1198 -1107 -966 -800"/>
    </vehicle>
    <vehicle id="1062" depart="2655.00">
        <route edges="-583 579 807 -523"/>
    </vehicle>
    <vehicle id="1063" depart="2657.50">
        <route edges="-217 -17 3 1214"/>
    </vehicle>
    <vehicle id="1064" depart="2660.00">
        <route edges="-215 207 399"/>
    </vehicle>
    <vehicle id="1065" depart="2662.50">
        <route edges="-690 -555 395 412 800"/>
    </vehicle>
    <vehicle id="1066" depart="2665.00">
        <route edges="-1173 1167 -1188 -798 -412"/>
    </vehicle>
    <vehicle id="1067" depart="2667.50">
        <route edges="-798 -412 -395 -94 96 225 803 -559"/>
    </vehicle>
    <vehicle id="1068" depart="2670.00">
        <route edges="-1214 -3 71 88 94 555"/>
    </vehicle>
    <vehicle id="1069" depart="2672.50">
        <route edges="-1145 -968 -800 798 -690 -545 -114 -88 -71 5"/>
    </vehicle>
    <vehicle id="1070" depart="2675.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="1071" depart="2677.50">
        <route edges="207 399 412 800"/>
    </vehicle>
    <vehicle id="1072" depart="2680.00">
        <route edges="559 -803 -225 -96 94 395 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1073" depart="2682.50">
        <route edges="17 217 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1074" depart="2685.00">
        <route edges="1180 -1198 -1107 -966 -800 -412 -399 -207 -5 17 217 -96"/>
    </vehicle>
    <vehicle id="1075" depart="2687.50">
        <route edges="225 803 -559 -519 517 -686 690 -798 800 968 1145"/>
    </vehicle>
    <vehicle id="1076" depart="2690.00">
        <route edges="-583 -519 517 -686 690 -798 -412"/>
    </vehicle>
    <vehicle id="1077" depart="2692.50">
        <route edges="1198 -1180 -434 -399 -204 94"/>
    </vehicle>
    <vehicle id="1078" depart="2695.00">
        <route edges="-504 545 686 -517 519 579"/>
    </vehicle>
    <vehicle id="1079" depart="2697.50">
        <route edges="-1214 -3 71 88 94 555 -545 -114"/>
    </vehicle>
    <vehicle id="1080" depart="2700.00">
        <route edges="225 803 -559 -519 517 -686 690 -798 800 968 1145 1167"/>
    </vehicle>
    <vehicle id="1081" depart="2702.50">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="1082" depart="2705.00">
        <route edges="559 -803 -225 -96 204 -207"/>
    </vehicle>
    <vehicle id="1083" depart="2707.50">
        <route edges="-583 -519 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="1084" depart="2710.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="1085" depart="2712.50">
        <route edges="-1093 -966 -800 -412 454 1071 1079"/>
    </vehicle>
    <vehicle id="1086" depart="2715.00">
        <route edges="-690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1087" depart="2717.50">
        <route edges="504 523 -807 -579 -519"/>
    </vehicle>
    <vehicle id="1088" depart="2720.00">
        <route edges="-71 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1089" depart="2722.50">
        <route edges="966 1087 1273"/>
    </vehicle>
    <vehicle id="1090" depart="2725.00">
        <route edges="1071 1079"/>
    </vehicle>
    <vehicle id="1091" depart="2727.50">
        <route edges="966 1107 1198 -1180 -434 -395 555"/>
    </vehicle>
    <vehicle id="1092" depart="2730.00">
        <route edges="-1262 -3 5 207 399 454 1071"/>
    </vehicle>
    <vehicle id="1093" depart="2732.50">
        <route edges="-1071 -454 434 1180"/>
    </vehicle>
    <vehicle id="1094" depart="2735.00">
        <route edges="523 -807 -579 559 -803 -225 -217 -17 5"/>
    </vehicle>
    <vehicle id="1095" depart="2737.50">
        <route edges="-1173 -1145 -968 -800"/>
    </vehicle>
    <vehicle id="1096" depart="2740.00">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="1097" depart="2742.50">
        <route edges="-1214 -3 71 88 94 555 686 -517"/>
    </vehicle>
    <vehicle id="1098" depart="2745.00">
        <route edges="-583 -519 -504 545 686"/>
    </vehicle>
    <vehicle id="1099" depart="2747.50">
        <route edges="504 517 -686 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1100" depart="2750.00">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1101" depart="2752.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="1102" depart="2755.00">
        <route edges="-1214 -3 71 88 114 504"/>
    </vehicle>
    <vehicle id="1103" depart="2757.50">
        <route edges="1071 1079"/>
    </vehicle>
    <vehicle id="1104" depart="2760.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1105" depart="2762.50">
        <route edges="-523 517"/>
    </vehicle>
    <vehicle id="1106" depart="2765.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="1107" depart="2767.50">
        <route edges="-545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="1108" depart="2770.00">
        <route edges="-583 -519 -504 -114 204 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="1109" depart="2772.50">
        <route edges="803 -559 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1110" depart="2775.00">
        <route edges="-579 -519 517 -686 -545"/>
    </vehicle>
    <vehicle id="1111" depart="2777.50">
        <route edges="-1214 -3 71 88 114 504 517 -686"/>
    </vehicle>
    <vehicle id="1112" depart="2780.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1113" depart="2782.50">
        <route edges="-1262 -3 71 88 94 555 -545 -114"/>
    </vehicle>
    <vehicle id="1114" depart="2785.00">
        <route edges="-1079 -959 -204 -88 -71 5"/>
    </vehicle>
    <vehicle id="1115" depart="2787.50">
        <route edges="959 -1071 -454 412 798 1188 -1167"/>
    </vehicle>
    <vehicle id="1116" depart="2790.00">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1117" depart="2792.50">
        <route edges="-1262 -3 5 207 399 434 1180 -1198 -1107 -966 -800"/>
    </vehicle>
    <vehicle id="1118" depart="2795.00">
        <route edges="519 579 807 -523 517 -686 -545"/>
    </vehicle>
    <vehicle id="1119" depart="2797.50">
        <route edges="-1198 -1107 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1120" depart="2800.00">
        <route edges="-690 -555 395 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1121" depart="2802.50">
        <route edges="-94 204 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1122" depart="2805.00">
        <route edges="959 -1071 -454 -395 555 -545 -114"/>
    </vehicle>
    <vehicle id="1123" depart="2807.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1124" depart="2810.00">
        <route edges="434 1180 -1198 -1107 -966 -800 798 -690 -545 -114 96 225 803"/>
    </vehicle>
    <vehicle id="1125" depart="2812.50">
        <route edges="-1079 -1071 -454 412 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="1126" depart="2815.00">
        <route edges="-1087 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="1127" depart="2817.50">
        <route edges="686 -517 -504 -114 204 -207"/>
    </vehicle>
    <vehicle id="1128" depart="2820.00">
        <route edges="-559 -519 517 -686 -555"/>
    </vehicle>
    <vehicle id="1129" depart="2822.50">
        <route edges="-1079 -959"/>
    </vehicle>
    <vehicle id="1130" depart="2825.00">
        <route edges="523 -807 -579 559 -803 -225 -217 -17 3 1214"/>
    </vehicle>
    <vehicle id="1131" depart="2827.50">
        <route edges="-555 395 454 1071 -959"/>
    </vehicle>
    <vehicle id="1132" depart="2830.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1133" depart="2832.50">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1134" depart="2835.00">
        <route edges="-1093 1087"/>
    </vehicle>
    <vehicle id="1135" depart="2837.50">
        <route edges="-1214 -3 71 88 114"/>
    </vehicle>
    <vehicle id="1136" depart="2840.00">
        <route edges="528 -1079 -959 -207 -5 17 217"/>
    </vehicle>
    <vehicle id="1137" depart="2842.50">
        <route edges="-583 -519 -504 -114 94 555"/>
    </vehicle>
    <vehicle id="1138" depart="2845.00">
        <route edges="523 -807 -579 -519 517 -686 -555 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="1139" depart="2847.50">
        <route edges="-966 -800 -412"/>
    </vehicle>
    <vehicle id="1140" depart="2850.00">
        <route edges="-204 114 545 690 -798 800 966 1107"/>
    </vehicle>
    <vehicle id="1141" depart="2852.50">
        <route edges="-1262 -3 71 88 114 545 690 1188 -1167"/>
    </vehicle>
    <vehicle id="1142" depart="2855.00">
        <route edges="-1198 -1107 -966 -800 -412 -399 -207 -5 17"/>
    </vehicle>
    <vehicle id="1143" depart="2857.50">
        <route edges="807 -523 519 583"/>
    </vehicle>
    <vehicle id="1144" depart="2860.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1145" depart="2862.50">
        <route edges="-1188 -690 -545 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="1146" depart="2865.00">
        <route edges="-559 -519 -504 545 686 -517"/>
    </vehicle>
    <vehicle id="1147" depart="2867.50">
        <route edges="-1107 -966 -800 -412 434 1180"/>
    </vehicle>
    <vehicle id="1148" depart="2870.00">
        <route edges="-1093 -966 -800 798 -690 686 -517 519 579"/>
    </vehicle>
    <vehicle id="1149" depart="2872.50">
        <route edges="225 803 -559 579 807 -523 519 559"/>
    </vehicle>
    <vehicle id="1150" depart="2875.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1151" depart="2877.50">
        <route edges="-454 -395 555 686 -517 519 579 807 -523"/>
    </vehicle>
    <vehicle id="1152" depart="2880.00">
        <route edges="395 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1153" depart="2882.50">
        <route edges="94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1154" depart="2885.00">
        <route edges="519 559 -803 -225 -96 94 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="1155" depart="2887.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1156" depart="2890.00">
        <route edges="-523 517 -686 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="1157" depart="2892.50">
        <route edges="395 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1158" depart="2895.00">
        <route edges="454 1071 -959 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1159" depart="2897.50">
        <route edges="800 966 1093"/>
    </vehicle>
    <vehicle id="1160" depart="2900.00">
        <route edges="966 1107 1198 -1180 -434 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1161" depart="2902.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1162" depart="2905.00">
        <route edges="-1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1163" depart="2907.50">
        <route edges="-583 579 807 -523 519"/>
    </vehicle>
    <vehicle id="1164" depart="2910.00">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1165" depart="2912.50">
        <route edges="-583 -519 517 -686 -555 395 434 1180 -1198"/>
    </vehicle>
    <vehicle id="1166" depart="2915.00">
        <route edges="1198 -1180 -434 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1167" depart="2917.50">
        <route edges="800 968 1145 1173"/>
    </vehicle>
    <vehicle id="1168" depart="2920.00">
        <route edges="-523 519 583"/>
    </vehicle>
    <vehicle id="1169" depart="2922.50">
        <route edges="-959"/>
    </vehicle>
    <vehicle id="1170" depart="2925.00">
        <route edges="-583 -519 517 -686 -555 395 434"/>
    </vehicle>
    <vehicle id="1171" depart="2927.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1172" depart="2930.00">
        <route edges="-504 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="1173" depart="2932.50">
        <route edges="88 114 504 523 -807"/>
    </vehicle>
    <vehicle id="1174" depart="2935.00">
        <route edges="-1262 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1175" depart="2937.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1176" depart="2940.00">
        <route edges="-88 -71 17 217 -96 114 504 517 -686"/>
    </vehicle>
    <vehicle id="1177" depart="2942.50">
        <route edges="1167 -1188 -690 686 -517 523 -807 -579 -519"/>
    </vehicle>
    <vehicle id="1178" depart="2945.00">
        <route edges="204 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1179" depart="2947.50">
        <route edges="-88 -71 17 217 -96 114 504 519 559"/>
    </vehicle>
    <vehicle id="1180" depart="2950.00">
        <route edges="-583 -519 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="1181" depart="2952.50">
        <route edges="71 88 114 545 690 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="1182" depart="2955.00">
        <route edges="-1087 -966 -800 798 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="1183" depart="2957.50">
        <route edges="-686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1184" depart="2960.00">
        <route edges="-1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1185" depart="2962.50">
        <route edges="-1214 -3 71 88 94"/>
    </vehicle>
    <vehicle id="1186" depart="2965.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 579"/>
    </vehicle>
    <vehicle id="1187" depart="2967.50">
        <route edges="1079 -528 -215 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1188" depart="2970.00">
        <route edges="-523 517 -686 -555 -94 114"/>
    </vehicle>
    <vehicle id="1189" depart="2972.50">
        <route edges="968 1145 1167 -1188 -690 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="1190" depart="2975.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 579 807 -523"/>
    </vehicle>
    <vehicle id="1191" depart="2977.50">
        <route edges="-1071 -454 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1192" depart="2980.00">
        <route edges="-690 686 -517"/>
    </vehicle>
    <vehicle id="1193" depart="2982.50">
        <route edges="434 1180 -1198 -1107 -966 -800 798 -690"/>
    </vehicle>
    <vehicle id="1194" depart="2985.00">
        <route edges="798 1188 -1167 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1195" depart="2987.50">
        <route edges="94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1196" depart="2990.00">
        <route edges="434 1180 -1198 -1107 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1197" depart="2992.50">
        <route edges="-523 517 -686 -555 -94"/>
    </vehicle>
    <vehicle id="1198" depart="2995.00">
        <route edges="-1273 -1087 -966 -800 -412 -395 555 690"/>
    </vehicle>
    <vehicle id="1199" depart="2997.50">
        <route edges="-1093 -966 -800 -412 -395 555"/>
    </vehicle>
    <vehicle id="1200" depart="3000.00">
        <route edges="1180 -1198 -1107 -966 -800 798 -690 686 -517"/>
    </vehicle>
    <vehicle id="1201" depart="3002.50">
        <route edges="-217 -17 71 88 114 504 519 559"/>
    </vehicle>
    <vehicle id="1202" depart="3005.00">
        <route edges="-523 -504 -114 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="1203" depart="3007.50">
        <route edges="966 1107 1198 -1180 -434 -399 -204 94 395"/>
    </vehicle>
    <vehicle id="1204" depart="3010.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1205" depart="3012.50">
        <route edges="1079 -528 -215 -5 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1206" depart="3015.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1207" depart="3017.50">
        <route edges="528 -1079 -959 -207 -5 17"/>
    </vehicle>
    <vehicle id="1208" depart="3020.00">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1209" depart="3022.50">
        <route edges="-807 -579 -519 -504 -114 -88"/>
    </vehicle>
    <vehicle id="1210" depart="3025.00">
        <route edges="968 1145 1167 -1188 -690 686 -517 519"/>
    </vehicle>
    <vehicle id="1211" depart="3027.50">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="1212" depart="3030.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 96 -217"/>
    </vehicle>
    <vehicle id="1213" depart="3032.50">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1214" depart="3035.00">
        <route edges="207 399 412 800 968 1145 1167 -1188"/>
    </vehicle>
    <vehicle id="1215" depart="3037.50">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1216" depart="3040.00">
        <route edges="1167 -1188 -690 686 -517 523 -807 -579"/>
    </vehicle>
    <vehicle id="1217" depart="3042.50">
        <route edges="555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1218" depart="3045.00">
        <route edges="798 1188 -1167 -1145 -968 966 1107"/>
    </vehicle>
    <vehicle id="1219" depart="3047.50">
        <route edges="-1093 -966 -800 -412 -399 -207 215 528"/>
    </vehicle>
    <vehicle id="1220" depart="3050.00">
        <route edges="-3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1221" depart="3052.50">
        <route edges="-217 -17 71 88 204"/>
    </vehicle>
    <vehicle id="1222" depart="3055.00">
        <route edges="114 545 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1223" depart="3057.50">
        <route edges="-1214 -3 71 88 204 -207 -5"/>
    </vehicle>
    <vehicle id="1224" depart="3060.00">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 71 88"/>
    </vehicle>
    <vehicle id="1225" depart="3062.50">
        <route edges="94 555 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="1226" depart="3065.00">
        <route edges="-583 -519 -504 -114 94"/>
    </vehicle>
    <vehicle id="1227" depart="3067.50">
        <route edges="-583 -519 -504 -114 94"/>
    </vehicle>
    <vehicle id="1228" depart="3070.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 5 207"/>
    </vehicle>
    <vehicle id="1229" depart="3072.50">
        <route edges="454 1071 -959 399 -395"/>
    </vehicle>
    <vehicle id="1230" depart="3075.00">
        <route edges="-1214 -3 5 207 399 412 800"/>
    </vehicle>
    <vehicle id="1231" depart="3077.50">
        <route edges="579 807 -523 -504 -114 204"/>
    </vehicle>
    <vehicle id="1232" depart="3080.00">
        <route edges="17 217 -96 94 555 690 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="1233" depart="3082.50">
        <route edges="5 207 399 412 800 966 1107 1198 -1180 -434"/>
    </vehicle>
    <vehicle id="1234" depart="3085.00">
        <route edges="-1273 -1087 -966 -800 798 1188"/>
    </vehicle>
    <vehicle id="1235" depart="3087.50">
        <route edges="1071 -959 399 412 798 1188 -1167 -1145"/>
    </vehicle>
    <vehicle id="1236" depart="3090.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1237" depart="3092.50">
        <route edges="-215 -5 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1238" depart="3095.00">
        <route edges="690 -798 -412 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1239" depart="3097.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1240" depart="3100.00">
        <route edges="204 399 -395 555 686"/>
    </vehicle>
    <vehicle id="1241" depart="3102.50">
        <route edges="-583 -519 517 -686 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1242" depart="3105.00">
        <route edges="-1173 1167 -1188 -798 -412 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="1243" depart="3107.50">
        <route edges="-1093 -966 -800 -412 454 1071 -959"/>
    </vehicle>
    <vehicle id="1244" depart="3110.00">
        <route edges="1107 1198 -1180 -434 412 800 968 1145"/>
    </vehicle>
    <vehicle id="1245" depart="3112.50">
        <route edges="-579 -519 517 -686 -555 -94"/>
    </vehicle>
    <vehicle id="1246" depart="3115.00">
        <route edges="94 555 690"/>
    </vehicle>
    <vehicle id="1247" depart="3117.50">
        <route edges="-1214 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1248" depart="3120.00">
        <route edges="-1145 -968 -800 -412 -395 -94 114"/>
    </vehicle>
    <vehicle id="1249" depart="3122.50">
        <route edges="-1262 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1250" depart="3125.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 204"/>
    </vehicle>
    <vehicle id="1251" depart="3127.50">
        <route edges="-798 -412 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="1252" depart="3130.00">
        <route edges="17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1253" depart="3132.50">
        <route edges="559 -803 -225 -96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1254" depart="3135.00">
        <route edges="-225 -217 -17 3 1262"/>
    </vehicle>
    <vehicle id="1255" depart="3137.50">
        <route edges="1198 -1180 -434 412 800 966 1087"/>
    </vehicle>
    <vehicle id="1256" depart="3140.00">
        <route edges="528 -1079 -959 -204 114 504"/>
    </vehicle>
    <vehicle id="1257" depart="3142.50">
        <route edges="-968 -800 -412 454 1071 -959 399"/>
    </vehicle>
    <vehicle id="1258" depart="3145.00">
        <route edges="-1093 -966 -800 798 -690 686 -517 523"/>
    </vehicle>
    <vehicle id="1259" depart="3147.50">
        <route edges="-3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1260" depart="3150.00">
        <route edges="-803 -225 -96 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1261" depart="3152.50">
        <route edges="1145 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1262" depart="3155.00">
        <route edges="686 -517 -504 545 -555 395 454"/>
    </vehicle>
    <vehicle id="1263" depart="3157.50">
        <route edges="-583 -519 517 -686 -555 395 412"/>
    </vehicle>
    <vehicle id="1264" depart="3160.00">
        <route edges="-1273 -1087 -966 968 1145"/>
    </vehicle>
    <vehicle id="1265" depart="3162.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 71"/>
    </vehicle>
    <vehicle id="1266" depart="3165.00">
        <route edges="3 1214"/>
    </vehicle>
    <vehicle id="1267" depart="3167.50">
        <route edges="-583 -519 -504 545"/>
    </vehicle>
    <vehicle id="1268" depart="3170.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1269" depart="3172.50">
        <route edges="1107 1198 -1180 -434 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1270" depart="3175.00">
        <route edges="959 -1071 -454 -395 555 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="1271" depart="3177.50">
        <route edges="-959 399 454"/>
    </vehicle>
    <vehicle id="1272" depart="3180.00">
        <route edges="-1273 -1087 1107 1198 -1180 -434 412 800"/>
    </vehicle>
    <vehicle id="1273" depart="3182.50">
        <route edges="-204 94 395 -399 959 -1071 -454"/>
    </vehicle>
    <vehicle id="1274" depart="3185.00">
        <route edges="-1173 -1145 -968 966 1107"/>
    </vehicle>
    <vehicle id="1275" depart="3187.50">
        <route edges="966 1107 1198 -1180 -434 -395 555 686"/>
    </vehicle>
    <vehicle id="1276" depart="3190.00">
        <route edges="555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1277" depart="3192.50">
        <route edges="-519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1278" depart="3195.00">
        <route edges="-583 579 807"/>
    </vehicle>
    <vehicle id="1279" depart="3197.50">
        <route edges="-1273 -1087 1107"/>
    </vehicle>
    <vehicle id="1280" depart="3200.00">
        <route edges="114 504 519"/>
    </vehicle>
    <vehicle id="1281" depart="3202.50">
        <route edges="1145 1167 -1188 -690 686 -517 -504"/>
    </vehicle>
    <vehicle id="1282" depart="3205.00">
        <route edges="-798 -412 -395 -94"/>
    </vehicle>
    <vehicle id="1283" depart="3207.50">
        <route edges="-1262 -3 71 88 114 504 523 -807"/>
    </vehicle>
    <vehicle id="1284" depart="3210.00">
        <route edges="-1079 -1071 -454 -395"/>
    </vehicle>
    <vehicle id="1285" depart="3212.50">
        <route edges="-94 114 504 517"/>
    </vehicle>
    <vehicle id="1286" depart="3215.00">
        <route edges="-1167 -1145 -968 -800 798 -690 -545 -114 96 225 803"/>
    </vehicle>
    <vehicle id="1287" depart="3217.50">
        <route edges="-412 -395 -94 -88 -71 5"/>
    </vehicle>
    <vehicle id="1288" depart="3220.00">
        <route edges="-1093 -966 -800 -412 -399 -204"/>
    </vehicle>
    <vehicle id="1289" depart="3222.50">
        <route edges="395 -399 -204 96 -217"/>
    </vehicle>
    <vehicle id="1290" depart="3225.00">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="1291" depart="3227.50">
        <route edges="-1093 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1292" depart="3230.00">
        <route edges="454 1071 -959 -204 114 504 519 583"/>
    </vehicle>
    <vehicle id="1293" depart="3232.50">
        <route edges="959 1079 -528 -215 -5 3 1262"/>
    </vehicle>
    <vehicle id="1294" depart="3235.00">
        <route edges="399 -395 555 686 -517 -504"/>
    </vehicle>
    <vehicle id="1295" depart="3237.50">
        <route edges="412 798 -690 -555 -94 114"/>
    </vehicle>
    <vehicle id="1296" depart="3240.00">
        <route edges="-523 517"/>
    </vehicle>
    <vehicle id="1297" depart="3242.50">
        <route edges="-94 114 545 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="1298" depart="3245.00">
        <route edges="504 519 559 -803 -225 -217 -17 71"/>
    </vehicle>
    <vehicle id="1299" depart="3247.50">
        <route edges="-1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1300" depart="3250.00">
        <route edges="-114 204 959 1079 -528 -215"/>
    </vehicle>
    <vehicle id="1301" depart="3252.50">
        <route edges="519 579 807 -523 517 -686 690 -798 800 966 1107 1198 -1180"/>
    </vehicle>
    <vehicle id="1302" depart="3255.00">
        <route edges="-1262 -3 5 207 399 454 1071"/>
    </vehicle>
    <vehicle id="1303" depart="3257.50">
        <route edges="71 88 96 225 803"/>
    </vehicle>
    <vehicle id="1304" depart="3260.00">
        <route edges="207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1305" depart="3262.50">
        <route edges="-1173 1167 -1188 -798 -412 -399 -207 -5 71 88"/>
    </vehicle>
    <vehicle id="1306" depart="3265.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1307" depart="3267.50">
        <route edges="204 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1308" depart="3270.00">
        <route edges="528 -1079 -1071 -454 412 798"/>
    </vehicle>
    <vehicle id="1309" depart="3272.50">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 204"/>
    </vehicle>
    <vehicle id="1310" depart="3275.00">
        <route edges="-114 94 555 690 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1311" depart="3277.50">
        <route edges="-94 204 399 454 1071 -959"/>
    </vehicle>
    <vehicle id="1312" depart="3280.00">
        <route edges="-1273 -1087 -966 -800 -412 454 1071 -959 399"/>
    </vehicle>
    <vehicle id="1313" depart="3282.50">
        <route edges="-1214 -3 71 88 114 545 690"/>
    </vehicle>
    <vehicle id="1314" depart="3285.00">
        <route edges="-1173 1167 -1188 -690"/>
    </vehicle>
    <vehicle id="1315" depart="3287.50">
        <route edges="-686 -545 -114 -88 -71"/>
    </vehicle>
    <vehicle id="1316" depart="3290.00">
        <route edges="434 1180 -1198 -1107 1093"/>
    </vehicle>
    <vehicle id="1317" depart="3292.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1318" depart="3295.00">
        <route edges="-217 -17 3 1262"/>
    </vehicle>
    <vehicle id="1319" depart="3297.50">
        <route edges="-1167 -1145 -968 966 1107 1198 -1180"/>
    </vehicle>
    <vehicle id="1320" depart="3300.00">
        <route edges="-1198 -1107 -966 -800 798 -690 686 -517 523 -807 -579"/>
    </vehicle>
    <vehicle id="1321" depart="3302.50">
        <route edges="434 1180 -1198 -1107 -966 -800"/>
    </vehicle>
    <vehicle id="1322" depart="3305.00">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1323" depart="3307.50">
        <route edges="968 1145 1167 -1188 -798 -412 434"/>
    </vehicle>
    <vehicle id="1324" depart="3310.00">
        <route edges="-1173 1167 -1188 -690 -555 395 412"/>
    </vehicle>
    <vehicle id="1325" depart="3312.50">
        <route edges="-1107 -966 -800 798 -690 -545 504 517"/>
    </vehicle>
    <vehicle id="1326" depart="3315.00">
        <route edges="-1262 -3 71 88 114 504 517 -686"/>
    </vehicle>
    <vehicle id="1327" depart="3317.50">
        <route edges="-215 207 959 -1071 -454"/>
    </vehicle>
    <vehicle id="1328" depart="3320.00">
        <route edges="-88 -71 17 217 -96 114 504 517"/>
    </vehicle>
    <vehicle id="1329" depart="3322.50">
        <route edges="-1173 1167 -1188 -690 -555 -94"/>
    </vehicle>
    <vehicle id="1330" depart="3325.00">
        <route edges="434 1180 -1198 -1107 1093"/>
    </vehicle>
    <vehicle id="1331" depart="3327.50">
        <route edges="1180 -1198 -1107 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1332" depart="3330.00">
        <route edges="-1173 1167 -1188 -690"/>
    </vehicle>
    <vehicle id="1333" depart="3332.50">
        <route edges="690 -798 -412 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1334" depart="3335.00">
        <route edges="-1087 -966 -800 798"/>
    </vehicle>
    <vehicle id="1335" depart="3337.50">
        <route edges="217 -96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1336" depart="3340.00">
        <route edges="-1214 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1337" depart="3342.50">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="1338" depart="3345.00">
        <route edges="-1273 -1087 1093"/>
    </vehicle>
    <vehicle id="1339" depart="3347.50">
        <route edges="217 -96 94 555 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="1340" depart="3350.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1341" depart="3352.50">
        <route edges="800 966 1107 1198 -1180 -434 454 1071 -959 399"/>
    </vehicle>
    <vehicle id="1342" depart="3355.00">
        <route edges="-1262 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1343" depart="3357.50">
        <route edges="-1093 -966 -800 798 -690 686 -517 519"/>
    </vehicle>
    <vehicle id="1344" depart="3360.00">
        <route edges="454 1071 -959 399 412 798 -690"/>
    </vehicle>
    <vehicle id="1345" depart="3362.50">
        <route edges="-434 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1346" depart="3365.00">
        <route edges="-1262 -3 71 88 94 555 -545 -114"/>
    </vehicle>
    <vehicle id="1347" depart="3367.50">
        <route edges="-583 -519 -504 -114 96 225 803"/>
    </vehicle>
    <vehicle id="1348" depart="3370.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 204 399"/>
    </vehicle>
    <vehicle id="1349" depart="3372.50">
        <route edges="17 217 -96 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="1350" depart="3375.00">
        <route edges="5 207 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1351" depart="3377.50">
        <route edges="-690 -545 -114 96 -217 -17"/>
    </vehicle>
    <vehicle id="1352" depart="3380.00">
        <route edges="-1173 1167 -1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1353" depart="3382.50">
        <route edges="454 1071 -959 399 412 798 1188 -1167 1173"/>
    </vehicle>
    <vehicle id="1354" depart="3385.00">
        <route edges="798 1188 -1167 -1145 -968 966 1107 1198"/>
    </vehicle>
    <vehicle id="1355" depart="3387.50">
        <route edges="-204 -88 -71 5"/>
    </vehicle>
    <vehicle id="1356" depart="3390.00">
        <route edges="690 -798 -412 -395 555 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1357" depart="3392.50">
        <route edges="-807 -579 -519 517 -686"/>
    </vehicle>
    <vehicle id="1358" depart="3395.00">
        <route edges="-1093 -966 -800 798 1188 -1167 -1145 -968"/>
    </vehicle>
    <vehicle id="1359" depart="3397.50">
        <route edges="215 528 -1079 -959 -204 114 504 519 559 -803"/>
    </vehicle>
    <vehicle id="1360" depart="3400.00">
        <route edges="-803 -225 -96 94 395 454 1071"/>
    </vehicle>
    <vehicle id="1361" depart="3402.50">
        <route edges="-1173 -1145 -968 966 1093"/>
    </vehicle>
    <vehicle id="1362" depart="3405.00">
        <route edges="-1262 -3 5 215 528 -1079 -959"/>
    </vehicle>
    <vehicle id="1363" depart="3407.50">
        <route edges="-1262 -3 71 88 94 555 686"/>
    </vehicle>
    <vehicle id="1364" depart="3410.00">
        <route edges="-583 -519 517 -686 690 -798 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="1365" depart="3412.50">
        <route edges="-1214 -3 5 207 399 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="1366" depart="3415.00">
        <route edges="217 -96 94 555 690 -798 800 966 1093"/>
    </vehicle>
    <vehicle id="1367" depart="3417.50">
        <route edges="-1173 -1145 -968 966 1107"/>
    </vehicle>
    <vehicle id="1368" depart="3420.00">
        <route edges="-959 399 412 800"/>
    </vehicle>
    <vehicle id="1369" depart="3422.50">
        <route edges="412 800 966 1107 1198"/>
    </vehicle>
    <vehicle id="1370" depart="3425.00">
        <route edges="-1173 1167 -1188 -690 686 -517 519 583"/>
    </vehicle>
    <vehicle id="1371" depart="3427.50">
        <route edges="-1093 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1372" depart="3430.00">
        <route edges="94 555 690 -798 800 966 1087"/>
    </vehicle>
    <vehicle id="1373" depart="3432.50">
        <route edges="-545 -114 94 395 454 1071"/>
    </vehicle>
    <vehicle id="1374" depart="3435.00">
        <route edges="-686 -545 -114 -88 -71 17"/>
    </vehicle>
    <vehicle id="1375" depart="3437.50">
        <route edges="-1173 1167 -1188 -798 -412 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="1376" depart="3440.00">
        <route edges="-1214 -3 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1377" depart="3442.50">
        <route edges="-225 -96 204"/>
    </vehicle>
    <vehicle id="1378" depart="3445.00">
        <route edges="-545 -114"/>
    </vehicle>
    <vehicle id="1379" depart="3447.50">
        <route edges="-1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1380" depart="3450.00">
        <route edges="-1173 1167 -1188 -690 686 -517 523"/>
    </vehicle>
    <vehicle id="1381" depart="3452.50">
        <route edges="1167 -1188 -690 686 -517 519"/>
    </vehicle>
    <vehicle id="1382" depart="3455.00">
        <route edges="-686 -545 504 523 -807 -579"/>
    </vehicle>
    <vehicle id="1383" depart="3457.50">
        <route edges="215 528 -1079 -1071 -454 434 1180 -1198 -1107 -966"/>
    </vehicle>
    <vehicle id="1384" depart="3460.00">
        <route edges="-1173 -1145"/>
    </vehicle>
    <vehicle id="1385" depart="3462.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 519 579 807"/>
    </vehicle>
    <vehicle id="1386" depart="3465.00">
        <route edges="-96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1387" depart="3467.50">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1388" depart="3470.00">
        <route edges="579 807 -523 517 -686 690 -798 800 968"/>
    </vehicle>
    <vehicle id="1389" depart="3472.50">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1390" depart="3475.00">
        <route edges="-523 -504 -114 204 959 1079 -528 -215"/>
    </vehicle>
    <vehicle id="1391" depart="3477.50">
        <route edges="217 -96 94 555 690 -798 800 968 1145"/>
    </vehicle>
    <vehicle id="1392" depart="3480.00">
        <route edges="-807 -579 559 -803 -225 -217 -17 5"/>
    </vehicle>
    <vehicle id="1393" depart="3482.50">
        <route edges="-1214 -3 17 217 225 803"/>
    </vehicle>
    <vehicle id="1394" depart="3485.00">
        <route edges="966 1107 1198 -1180 -434 -399 -204 94 395 434 1180"/>
    </vehicle>
    <vehicle id="1395" depart="3487.50">
        <route edges="-1093 1087 1273"/>
    </vehicle>
    <vehicle id="1396" depart="3490.00">
        <route edges="-959 -204 114 504 517 -686"/>
    </vehicle>
    <vehicle id="1397" depart="3492.50">
        <route edges="-686 -545 -114 204 399"/>
    </vehicle>
    <vehicle id="1398" depart="3495.00">
        <route edges="-968 -800 -412 454 1071"/>
    </vehicle>
    <vehicle id="1399" depart="3497.50">
        <route edges="-1262 -3 5 207 399 412 800 968 1145 1167 -1188"/>
    </vehicle>
    <vehicle id="1400" depart="3500.00">
        <route edges="-1173 1167 -1188 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="1401" depart="3502.50">
        <route edges="-1214 -3 71 88 114 545 690 1188 -1167"/>
    </vehicle>
    <vehicle id="1402" depart="3505.00">
        <route edges="-1273 -1087 -966 -800 -412 -399 -207 215 528 -1079"/>
    </vehicle>
    <vehicle id="1403" depart="3507.50">
        <route edges="-519 -504 -114 204 959 -1071"/>
    </vehicle>
    <vehicle id="1404" depart="3510.00">
        <route edges="-1273 -1087 -966 -800 798 -690 -545 -114 96 -217"/>
    </vehicle>
    <vehicle id="1405" depart="3512.50">
        <route edges="-1173 -1145 -968 966 1087 1273"/>
    </vehicle>
    <vehicle id="1406" depart="3515.00">
        <route edges="-1093 -966 -800 798 -690 -545 -114 -88 -71 5"/>
    </vehicle>
    <vehicle id="1407" depart="3517.50">
        <route edges="-96 94 555 690 -798 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1408" depart="3520.00">
        <route edges="-555 -94 204 -207 215"/>
    </vehicle>
    <vehicle id="1409" depart="3522.50">
        <route edges="-1214 -3 5 207 399 412 800 968 1145"/>
    </vehicle>
    <vehicle id="1410" depart="3525.00">
        <route edges="-1087 -966 -800 -412 -399 959 -1071"/>
    </vehicle>
    <vehicle id="1411" depart="3527.50">
        <route edges="-207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1412" depart="3530.00">
        <route edges="88 114 504 519 559"/>
    </vehicle>
    <vehicle id="1413" depart="3532.50">
        <route edges="-1093 -966 -800 798 -690 686"/>
    </vehicle>
    <vehicle id="1414" depart="3535.00">
        <route edges="-1273 -1087 -966 968 1145 1173"/>
    </vehicle>
    <vehicle id="1415" depart="3537.50">
        <route edges="-1173 1167 -1188 -798 -412 454 1071 1079 -528 -215"/>
    </vehicle>
    <vehicle id="1416" depart="3540.00">
        <route edges="-395 -94 -88 -71 3 1214"/>
    </vehicle>
    <vehicle id="1417" depart="3542.50">
        <route edges="5 207 399 412 800 966 1087 1273"/>
    </vehicle>
    <vehicle id="1418" depart="3545.00">
        <route edges="-1188 -690 -545 -114 -88 -71 3 1262"/>
    </vehicle>
    <vehicle id="1419" depart="3547.50">
        <route edges="399 -395 555 686 -517 519 559 -803"/>
    </vehicle>
    <vehicle id="1420" depart="3550.00">
        <route edges="-1262 -3 71 88 114 504 523 -807"/>
    </vehicle>
    <vehicle id="1421" depart="3552.50">
        <route edges="94 395 -399 -207 -5"/>
    </vehicle>
    <vehicle id="1422" depart="3555.00">
        <route edges="-71 5 207 399 412 800 966 1093"/>
    </vehicle>
    <vehicle id="1423" depart="3557.50">
        <route edges="1107 1198 -1180 -434 -399 -207 -5 3 1214"/>
    </vehicle>
    <vehicle id="1424" depart="3560.00">
        <route edges="-1214 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1425" depart="3562.50">
        <route edges="-559 -519 517 -686 -555 395 434 1180 -1198 -1107"/>
    </vehicle>
    <vehicle id="1426" depart="3565.00">
        <route edges="-1214 -3 17 217 225 803 -559 -519"/>
    </vehicle>
    <vehicle id="1427" depart="3567.50">
        <route edges="-1262 -3 71 88 94 555 686 -517"/>
    </vehicle>
    <vehicle id="1428" depart="3570.00">
        <route edges="-800 -412 -399 -207 -5 3 1262"/>
    </vehicle>
    <vehicle id="1429" depart="3572.50">
        <route edges="-1273 -1087 -966 -800 798 -690 686 -517 523 -807"/>
    </vehicle>
    <vehicle id="1430" depart="3575.00">
        <route edges="-798 800 966 1093"/>
    </vehicle>
    <vehicle id="1431" depart="3577.50">
        <route edges="17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1432" depart="3580.00">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1433" depart="3582.50">
        <route edges="-17 71 88 114 504 519 583"/>
    </vehicle>
    <vehicle id="1434" depart="3585.00">
        <route edges="-686 -545 -114 -88 -71 17 217 -96"/>
    </vehicle>
    <vehicle id="1435" depart="3587.50">
        <route edges="-1262 -3 17 217 225 803 -559 583"/>
    </vehicle>
    <vehicle id="1436" depart="3590.00">
        <route edges="-583 -519 -504 -114 204 959 -1071 -454"/>
    </vehicle>
    <vehicle id="1437" depart="3592.50">
        <route edges="-1093 -966 -800 798 -690 -545 -114 -88"/>
    </vehicle>
    <vehicle id="1438" depart="3595.00">
        <route edges="204 399 -395 555 686 -517 523 -807 -579"/>
    </vehicle>
    <vehicle id="1439" depart="3597.50">
        <route edges="517 -686 690 1188 -1167"/>
    </vehicle>
</routes>
