<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_05, osm/parma.osm cropped to bbox 10.3154060,44.8068710,10.3192110,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604029.52,-4962349.52" convBoundary="0.00,0.00,280.82,143.27" origBoundary="10.315533,44.806961,10.319085,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1120000_0" function="internal">
        <lane id=":1120000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.69" shape="145.82,142.68 129.13,142.41"/>
    </edge>
    <edge id=":1120000_1" function="internal">
        <lane id=":1120000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.54" length="3.23" shape="145.82,142.68 142.68,141.93"/>
    </edge>
    <edge id=":1120000_6" function="internal">
        <lane id=":1120000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.54" length="13.68" shape="142.68,141.93 139.72,139.80 136.94,136.28 134.34,131.38"/>
    </edge>
    <edge id=":1120000_2" function="internal">
        <lane id=":1120000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.41" length="13.32" shape="137.26,130.07 139.37,134.16 141.51,137.09 143.67,138.86 145.87,139.48"/>
    </edge>
    <edge id=":1120000_3" function="internal">
        <lane id=":1120000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.09" length="19.36" shape="137.26,130.07 138.86,135.55 138.04,139.43 134.80,141.72 129.13,142.41"/>
    </edge>
    <edge id=":1120000_4" function="internal">
        <lane id=":1120000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.56" length="8.15" shape="129.18,139.21 132.78,138.77 134.84,137.32 135.25,135.35"/>
    </edge>
    <edge id=":1120000_5" function="internal">
        <lane id=":1120000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.69" shape="129.18,139.21 145.87,139.48"/>
    </edge>
    <edge id=":1120000_7" function="internal">
        <lane id=":1120000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.56" length="4.13" shape="135.25,135.35 135.36,134.86 134.34,131.38"/>
    </edge>
    <edge id=":1120000_c0" function="crossing" crossingEdges="1120000#1 -1120000#1">
        <lane id=":1120000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.90,137.85 143.80,144.25" outlineShape="145.90,137.88 145.80,144.28 141.80,144.21 141.94,135.11 142.40,135.73 143.59,136.91 144.75,137.63"/>
    </edge>
    <edge id=":1120000_c1" function="crossing" crossingEdges="1120001#0 -1120001#0">
        <lane id=":1120000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.70,133.86 139.54,131.24" outlineShape="132.88,132.03 138.72,129.41 139.97,131.98 140.54,132.98 133.24,136.26 133.60,135.17 133.48,133.76"/>
    </edge>
    <edge id=":1120000_c2" function="crossing" crossingEdges="-1120000#0 1120000#0">
        <lane id=":1120000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="131.11,144.04 131.21,137.64" outlineShape="129.11,144.01 129.21,137.61 129.21,137.51 131.04,137.48 132.38,137.03 133.23,136.27 133.11,144.07"/>
    </edge>
    <edge id=":1120000_w0" function="walkingarea">
        <lane id=":1120000_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.65" width="4.00" shape="133.11,144.07 129.11,144.01 129.06,147.01 145.75,147.28 145.80,144.28 141.80,144.21"/>
    </edge>
    <edge id=":1120000_w1" function="walkingarea">
        <lane id=":1120000_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.75" width="4.00" shape="145.90,137.88 145.95,134.88 141.45,128.18 138.72,129.41 139.97,131.98 141.19,134.09 142.40,135.73 143.59,136.91 144.75,137.63"/>
    </edge>
    <edge id=":1120000_w2" function="walkingarea">
        <lane id=":1120000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="132.88,132.04 130.14,133.26 129.26,134.61 129.21,137.61 131.04,137.48 132.38,137.03 133.23,136.26 133.60,135.17 133.48,133.76"/>
    </edge>
    <edge id=":1120001_0" function="internal">
        <lane id=":1120001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="247.77,144.33 243.77,144.27"/>
    </edge>
    <edge id=":1120001_1" function="internal">
        <lane id=":1120001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="243.83,141.07 247.83,141.13"/>
    </edge>
    <edge id=":1120001_c0" function="crossing" crossingEdges="1120000#2 -1120000#2">
        <lane id=":1120001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="245.85,139.50 245.75,145.90" outlineShape="247.85,139.53 247.75,145.93 243.75,145.87 247.75,145.93 243.75,145.87 243.85,139.47 247.85,139.53 247.90,136.53 243.90,136.47 243.85,139.47"/>
    </edge>
    <edge id=":1120001_c1" function="crossing" crossingEdges="-1120000#1 1120000#1">
        <lane id=":1120001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="245.75,145.90 245.85,139.50" outlineShape="243.75,145.87 243.85,139.47 247.85,139.53 247.90,136.53 243.90,136.47 243.85,139.37 247.85,139.53 247.75,145.93 243.75,145.87 243.70,148.87 247.70,148.93 247.75,145.93"/>
    </edge>
    <edge id=":1120001_w0" function="walkingarea">
        <lane id=":1120001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="247.75,145.93 243.75,145.87 243.70,148.87 247.70,148.93 247.75,145.93 243.75,145.87"/>
    </edge>
    <edge id=":1120001_w1" function="walkingarea">
        <lane id=":1120001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="243.85,139.47 247.85,139.53 247.90,136.53 243.90,136.47 243.85,139.47 247.85,139.53"/>
    </edge>
    <edge id=":1120002_w0" function="walkingarea">
        <lane id=":1120002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,135.52 0.10,132.52 -0.10,144.92 -0.05,141.92"/>
    </edge>
    <edge id=":1120003_w0" function="walkingarea">
        <lane id=":1120003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,146.47 280.72,149.47 280.92,137.07 280.87,140.07"/>
    </edge>
    <edge id=":1120005_0" function="internal">
        <lane id=":1120005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="112.78,83.27 111.14,79.62"/>
    </edge>
    <edge id=":1120005_1" function="internal">
        <lane id=":1120005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="114.06,78.31 115.70,81.96"/>
    </edge>
    <edge id=":1120005_c0" function="crossing" crossingEdges="-1120001#0 1120001#0">
        <lane id=":1120005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="116.34,79.48 110.50,82.10" outlineShape="117.16,81.31 111.32,83.92 109.59,80.31 106.94,81.50 108.58,85.15 111.32,83.92 109.68,80.27 111.32,83.92 109.68,80.27 115.52,77.66"/>
    </edge>
    <edge id=":1120005_c1" function="crossing" crossingEdges="1120001#1 -1120001#1">
        <lane id=":1120005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="110.50,82.10 116.34,79.48" outlineShape="109.68,80.27 115.52,77.66 117.16,81.31 119.90,80.08 118.26,76.43 115.61,77.62 117.16,81.31 111.32,83.92 109.68,80.27 106.94,81.50 108.58,85.15 111.32,83.92"/>
    </edge>
    <edge id=":1120005_w0" function="walkingarea">
        <lane id=":1120005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="111.32,83.92 109.68,80.27 106.94,81.50 108.58,85.15 111.32,83.92 109.68,80.27"/>
    </edge>
    <edge id=":1120005_w1" function="walkingarea">
        <lane id=":1120005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="115.52,77.66 117.16,81.31 119.90,80.08 118.26,76.43 115.52,77.66 117.16,81.31"/>
    </edge>
    <edge id=":1120006_w0" function="walkingarea">
        <lane id=":1120006_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="80.12,-1.31 82.86,-2.54 71.54,2.54 74.28,1.31"/>
    </edge>

    <edge id="-1120000#0" from="1120000" to="1120002" name="Via tjunction 05 1" priority="10" type="highway.tertiary">
        <lane id="-1120000#0_0" index="0" allow="pedestrian" speed="13.89" length="129.18" width="3.00" shape="129.08,145.51 -0.08,143.42"/>
        <lane id="-1120000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.18" shape="129.13,142.41 -0.03,140.32"/>
    </edge>
    <edge id="-1120000#1" from="1120001" to="1120000" name="Via tjunction 05 1" priority="10" type="highway.tertiary">
        <lane id="-1120000#1_0" index="0" allow="pedestrian" speed="13.89" length="97.97" width="3.00" shape="243.72,147.37 145.77,145.78"/>
        <lane id="-1120000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="97.97" shape="243.77,144.27 145.82,142.68"/>
    </edge>
    <edge id="-1120000#2" from="1120003" to="1120001" name="Via tjunction 05 1" priority="10" type="highway.tertiary">
        <lane id="-1120000#2_0" index="0" allow="pedestrian" speed="13.89" length="33.02" width="3.00" shape="280.74,147.97 247.72,147.43"/>
        <lane id="-1120000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.02" shape="280.79,144.87 247.77,144.33"/>
    </edge>
    <edge id="-1120001#0" from="1120005" to="1120000" name="Via tjunction 05 2" priority="10" type="highway.tertiary" shape="113.42,80.79 137.95,135.52 140.41,140.99">
        <lane id="-1120001#0_0" index="0" allow="pedestrian" speed="13.89" length="52.71" width="3.00" shape="118.53,80.69 140.09,128.79"/>
        <lane id="-1120001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.71" shape="115.70,81.96 137.26,130.07"/>
    </edge>
    <edge id="-1120001#1" from="1120006" to="1120005" name="Via tjunction 05 2" priority="10" type="highway.tertiary">
        <lane id="-1120001#1_0" index="0" allow="pedestrian" speed="13.89" length="86.54" width="3.00" shape="81.49,-1.92 116.89,77.04"/>
        <lane id="-1120001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="86.54" shape="78.66,-0.65 114.06,78.31"/>
    </edge>
    <edge id="1120000#0" from="1120002" to="1120000" name="Via tjunction 05 1" priority="10" type="highway.tertiary">
        <lane id="1120000#0_0" index="0" allow="pedestrian" speed="13.89" length="129.18" width="3.00" shape="0.08,134.02 129.23,136.11"/>
        <lane id="1120000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.18" shape="0.03,137.12 129.18,139.21"/>
    </edge>
    <edge id="1120000#1" from="1120000" to="1120001" name="Via tjunction 05 1" priority="10" type="highway.tertiary">
        <lane id="1120000#1_0" index="0" allow="pedestrian" speed="13.89" length="97.97" width="3.00" shape="145.92,136.38 243.88,137.97"/>
        <lane id="1120000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="97.97" shape="145.87,139.48 243.83,141.07"/>
    </edge>
    <edge id="1120000#2" from="1120001" to="1120003" name="Via tjunction 05 1" priority="10" type="highway.tertiary">
        <lane id="1120000#2_0" index="0" allow="pedestrian" speed="13.89" length="33.02" width="3.00" shape="247.88,138.03 280.90,138.57"/>
        <lane id="1120000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.02" shape="247.83,141.13 280.85,141.67"/>
    </edge>
    <edge id="1120001#0" from="1120000" to="1120005" name="Via tjunction 05 2" priority="10" type="highway.tertiary" shape="140.41,140.99 137.95,135.52 113.42,80.79">
        <lane id="1120001#0_0" index="0" allow="pedestrian" speed="13.89" length="52.72" width="3.00" shape="131.51,132.65 109.95,84.54"/>
        <lane id="1120001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.72" shape="134.34,131.38 112.78,83.27"/>
    </edge>
    <edge id="1120001#1" from="1120005" to="1120006" name="Via tjunction 05 2" priority="10" type="highway.tertiary">
        <lane id="1120001#1_0" index="0" allow="pedestrian" speed="13.89" length="86.54" width="3.00" shape="108.31,80.89 72.91,1.92"/>
        <lane id="1120001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="86.54" shape="111.14,79.62 75.74,0.65"/>
    </edge>

    <junction id="1120000" type="priority_stop" x="140.41" y="140.99" incLanes="-1120000#1_0 -1120000#1_1 -1120001#0_0 -1120001#0_1 1120000#0_0 1120000#0_1 :1120000_w1_0 :1120000_w2_0 :1120000_w0_0" intLanes=":1120000_0_0 :1120000_6_0 :1120000_2_0 :1120000_3_0 :1120000_7_0 :1120000_5_0 :1120000_c0_0 :1120000_c1_0 :1120000_c2_0" shape="145.75,147.28 145.95,134.88 144.78,134.12 144.07,133.19 143.28,131.89 142.41,130.22 141.45,128.18 130.14,133.26 130.32,134.02 130.23,134.28 130.02,134.47 129.70,134.58 129.26,134.61 129.06,147.01">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="1120001" type="priority" x="245.80" y="142.70" incLanes="-1120000#2_0 -1120000#2_1 1120000#1_0 1120000#1_1 :1120001_w1_0 :1120001_w0_0" intLanes=":1120001_0_0 :1120001_1_0 :1120001_c0_0 :1120001_c1_0" shape="247.70,148.93 247.90,136.53 243.90,136.47 243.70,148.87">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1120002" type="dead_end" x="0.00" y="138.72" incLanes="-1120000#0_0 -1120000#0_1" intLanes="" shape="0.00,138.72 -0.10,144.92 0.00,138.72"/>
    <junction id="1120003" type="dead_end" x="280.82" y="143.27" incLanes="1120000#2_0 1120000#2_1" intLanes="" shape="280.82,143.27 280.92,137.07 280.82,143.27"/>
    <junction id="1120005" type="priority" x="113.42" y="80.79" incLanes="1120001#0_0 1120001#0_1 -1120001#1_0 -1120001#1_1 :1120005_w1_0 :1120005_w0_0" intLanes=":1120005_0_0 :1120005_1_0 :1120005_c0_0 :1120005_c1_0" shape="108.58,85.15 119.90,80.08 118.26,76.43 106.94,81.50">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1120006" type="dead_end" x="77.20" y="0.00" incLanes="1120001#1_0 1120001#1_1" intLanes="" shape="77.20,0.00 71.54,2.54 77.20,0.00"/>

    <junction id=":1120000_6_0" type="internal" x="142.68" y="141.93" incLanes=":1120000_1_0 1120000#0_1" intLanes=":1120000_3_0 :1120000_4_0 :1120000_5_0 :1120000_c0_0 :1120000_c1_0"/>
    <junction id=":1120000_7_0" type="internal" x="135.25" y="135.35" incLanes=":1120000_4_0" intLanes=":1120000_1_0 :1120000_c1_0 :1120000_c2_0"/>

    <connection from="-1120000#1" to="-1120000#0" fromLane="1" toLane="1" via=":1120000_0_0" dir="s" state="M"/>
    <connection from="-1120000#1" to="1120001#0" fromLane="1" toLane="1" via=":1120000_1_0" dir="l" state="m"/>
    <connection from="-1120000#2" to="-1120000#1" fromLane="1" toLane="1" via=":1120001_0_0" dir="s" state="M"/>
    <connection from="-1120001#0" to="1120000#1" fromLane="1" toLane="1" via=":1120000_2_0" dir="r" state="s"/>
    <connection from="-1120001#0" to="-1120000#0" fromLane="1" toLane="1" via=":1120000_3_0" dir="l" state="s"/>
    <connection from="-1120001#1" to="-1120001#0" fromLane="1" toLane="1" via=":1120005_1_0" dir="s" state="M"/>
    <connection from="1120000#0" to="1120001#0" fromLane="1" toLane="1" via=":1120000_4_0" dir="r" state="m"/>
    <connection from="1120000#0" to="1120000#1" fromLane="1" toLane="1" via=":1120000_5_0" dir="s" state="M"/>
    <connection from="1120000#1" to="1120000#2" fromLane="1" toLane="1" via=":1120001_1_0" dir="s" state="M"/>
    <connection from="1120001#0" to="1120001#1" fromLane="1" toLane="1" via=":1120005_0_0" dir="s" state="M"/>

    <connection from=":1120000_0" to="-1120000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1120000_1" to="1120001#0" fromLane="0" toLane="1" via=":1120000_6_0" dir="l" state="m"/>
    <connection from=":1120000_6" to="1120001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1120000_2" to="1120000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1120000_3" to="-1120000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1120000_4" to="1120001#0" fromLane="0" toLane="1" via=":1120000_7_0" dir="r" state="m"/>
    <connection from=":1120000_7" to="1120001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1120000_5" to="1120000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1120001_0" to="-1120000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1120001_1" to="1120000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1120005_0" to="1120001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1120005_1" to="-1120001#0" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1120000_c0" to=":1120000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120000_c1" to=":1120000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120000_c2" to=":1120000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120000_w0" to=":1120000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120000_w0" to="-1120000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1120000#1" to=":1120000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120000_w1" to=":1120000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120000_w1" to="1120000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1120001#0" to=":1120000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120000_w2" to=":1120000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120000_w2" to="1120001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1120000#0" to=":1120000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120001_c0" to=":1120001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120001_c1" to=":1120001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120001_w0" to=":1120001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120001_w0" to="-1120000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1120000#2" to=":1120001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120001_w1" to=":1120001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120001_w1" to="1120000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1120000#1" to=":1120001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120002_w0" to="1120000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1120000#0" to=":1120002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120003_w0" to="-1120000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1120000#2" to=":1120003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120005_c0" to=":1120005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120005_c1" to=":1120005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120005_w0" to=":1120005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120005_w0" to="1120001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1120001#0" to=":1120005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120005_w1" to=":1120005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1120005_w1" to="-1120001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1120001#1" to=":1120005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1120006_w0" to="-1120001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1120001#1" to=":1120006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
