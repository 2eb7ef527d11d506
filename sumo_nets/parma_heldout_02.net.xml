<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_heldout_02, osm/parma.osm cropped to bbox 10.3807460,44.7648710,10.3845480,44.7675700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609275.63,-4957771.31" convBoundary="0.00,0.00,280.82,279.02" origBoundary="10.380872,44.764961,10.384421,44.767480" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1470000_0" function="internal">
        <lane id=":1470000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="122.01,140.79 119.78,141.14 118.16,142.25 117.86,142.82"/>
    </edge>
    <edge id=":1470000_1" function="internal">
        <lane id=":1470000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="122.01,140.79 108.62,140.57"/>
    </edge>
    <edge id=":1470000_6" function="internal">
        <lane id=":1470000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="117.86,142.82 117.17,144.14 116.81,146.81"/>
    </edge>
    <edge id=":1470000_2" function="internal">
        <lane id=":1470000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="108.67,137.37 122.07,137.59"/>
    </edge>
    <edge id=":1470000_3" function="internal">
        <lane id=":1470000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="3.68" shape="108.67,137.37 112.29,138.01"/>
    </edge>
    <edge id=":1470000_7" function="internal">
        <lane id=":1470000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="10.52" shape="112.29,138.01 114.85,139.80 116.36,142.73 116.81,146.81"/>
    </edge>
    <edge id=":1470000_4" function="internal">
        <lane id=":1470000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="113.61,146.75 113.34,144.08 112.41,142.16 110.84,140.99 108.62,140.57"/>
    </edge>
    <edge id=":1470000_5" function="internal">
        <lane id=":1470000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="113.61,146.75 114.20,142.69 115.80,139.81 118.43,138.11 122.07,137.59"/>
    </edge>
    <edge id=":1470000_c0" function="crossing" crossingEdges="1470000#2 -1470000#2">
        <lane id=":1470000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="120.10,135.96 119.99,142.36" outlineShape="122.09,135.99 121.99,142.39 120.92,142.50 120.03,142.86 119.34,143.47 118.84,144.34 118.78,144.56 117.99,142.33 118.10,135.93 122.09,135.99 122.15,132.99 108.75,132.77 108.70,135.77 112.70,135.83 118.10,135.93"/>
    </edge>
    <edge id=":1470000_c1" function="crossing" crossingEdges="-1470000#1 1470000#1">
        <lane id=":1470000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="110.59,142.20 110.70,135.80" outlineShape="108.59,142.17 108.70,135.77 112.70,135.83 112.59,142.23 111.72,144.44 111.67,144.22 111.19,143.34 110.52,142.70 109.66,142.31"/>
    </edge>
    <edge id=":1470000_c2" function="crossing" crossingEdges="1470001#0 -1470001#0">
        <lane id=":1470000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="118.44,144.83 112.05,144.73" outlineShape="118.41,146.83 112.01,146.73 111.94,145.35 111.67,144.22 111.19,143.34 110.53,142.70 120.03,142.86 119.34,143.47 118.84,144.34 118.53,145.46"/>
    </edge>
    <edge id=":1470000_w0" function="walkingarea">
        <lane id=":1470000_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="118.41,146.83 120.41,146.87 121.94,145.39 121.99,142.39 120.92,142.50 120.03,142.86 119.34,143.47 118.84,144.34 118.53,145.46"/>
    </edge>
    <edge id=":1470000_w1" function="walkingarea">
        <lane id=":1470000_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="118.10,135.93 122.09,135.99 122.15,132.99 108.75,132.77 108.70,135.77 112.70,135.83"/>
    </edge>
    <edge id=":1470000_w2" function="walkingarea">
        <lane id=":1470000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="108.59,142.17 108.54,145.17 110.01,146.69 112.01,146.73 111.94,145.35 111.67,144.22 111.19,143.34 110.52,142.70 109.66,142.31"/>
    </edge>
    <edge id=":1470001_0" function="internal">
        <lane id=":1470001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="172.15,141.64 158.75,141.42"/>
    </edge>
    <edge id=":1470001_1" function="internal">
        <lane id=":1470001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="3.68" shape="172.15,141.64 168.53,141.00"/>
    </edge>
    <edge id=":1470001_6" function="internal">
        <lane id=":1470001_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="10.52" shape="168.53,141.00 165.97,139.21 164.46,136.28 164.01,132.20"/>
    </edge>
    <edge id=":1470001_2" function="internal">
        <lane id=":1470001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="167.21,132.26 167.48,134.93 168.41,136.85 169.98,138.02 172.20,138.44"/>
    </edge>
    <edge id=":1470001_3" function="internal">
        <lane id=":1470001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="167.21,132.26 166.62,136.32 165.02,139.20 162.39,140.90 158.75,141.42"/>
    </edge>
    <edge id=":1470001_4" function="internal">
        <lane id=":1470001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="158.81,138.22 161.04,137.87 162.66,136.76 162.96,136.19"/>
    </edge>
    <edge id=":1470001_5" function="internal">
        <lane id=":1470001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="158.81,138.22 172.20,138.44"/>
    </edge>
    <edge id=":1470001_7" function="internal">
        <lane id=":1470001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="162.96,136.19 163.65,134.87 164.01,132.20"/>
    </edge>
    <edge id=":1470001_c0" function="crossing" crossingEdges="1470000#3 -1470000#3">
        <lane id=":1470001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="170.23,136.81 170.12,143.21" outlineShape="172.23,136.84 172.12,143.24 168.12,143.18 168.23,136.78 169.10,134.57 169.15,134.79 169.63,135.67 170.30,136.31 171.16,136.70"/>
    </edge>
    <edge id=":1470001_c1" function="crossing" crossingEdges="1470002#0 -1470002#0">
        <lane id=":1470001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="162.38,134.18 168.77,134.28" outlineShape="162.41,132.18 168.81,132.28 168.88,133.66 169.15,134.79 169.63,135.67 170.29,136.31 160.79,136.15 161.48,135.54 161.98,134.67 162.29,133.55"/>
    </edge>
    <edge id=":1470001_c2" function="crossing" crossingEdges="-1470000#2 1470000#2">
        <lane id=":1470001_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="160.72,143.05 160.83,136.65" outlineShape="158.73,143.02 158.83,136.62 159.91,136.51 160.79,136.15 161.48,135.54 161.98,134.67 162.04,134.45 162.83,136.68 162.72,143.08 158.72,143.12 158.67,146.02 172.07,146.24 172.12,143.24 168.12,143.18 162.72,143.08"/>
    </edge>
    <edge id=":1470001_w0" function="walkingarea">
        <lane id=":1470001_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="162.72,143.08 158.73,143.02 158.67,146.02 172.07,146.24 172.12,143.24 168.12,143.18"/>
    </edge>
    <edge id=":1470001_w1" function="walkingarea">
        <lane id=":1470001_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="172.23,136.84 172.28,133.84 170.81,132.32 168.81,132.28 168.88,133.66 169.15,134.79 169.63,135.67 170.30,136.31 171.16,136.70"/>
    </edge>
    <edge id=":1470001_w2" function="walkingarea">
        <lane id=":1470001_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="162.41,132.18 160.41,132.14 158.88,133.62 158.83,136.62 159.91,136.51 160.79,136.15 161.48,135.54 161.98,134.67 162.29,133.55"/>
    </edge>
    <edge id=":1470002_0" function="internal">
        <lane id=":1470002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="41.84,139.43 37.84,139.37"/>
    </edge>
    <edge id=":1470002_1" function="internal">
        <lane id=":1470002_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="37.90,136.17 41.90,136.23"/>
    </edge>
    <edge id=":1470002_c0" function="crossing" crossingEdges="1470000#1 -1470000#1">
        <lane id=":1470002_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="39.92,134.60 39.82,141.00" outlineShape="41.92,134.63 41.81,141.13 37.82,140.97 37.76,143.96 41.76,144.03 41.82,141.03 37.82,140.97 37.92,134.57 37.96,132.57 37.92,134.57"/>
    </edge>
    <edge id=":1470002_c1" function="crossing" crossingEdges="-1470000#0 1470000#0">
        <lane id=":1470002_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="39.82,141.00 39.92,134.60" outlineShape="37.82,140.97 37.92,134.57 41.93,134.53 41.97,131.63 37.98,131.57 37.92,134.57 41.92,134.63 37.92,134.57 41.92,134.63 41.82,141.03"/>
    </edge>
    <edge id=":1470002_w0" function="walkingarea">
        <lane id=":1470002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="41.82,141.03 37.82,140.97 37.76,143.96 41.76,144.03 41.82,141.03 37.82,140.97"/>
    </edge>
    <edge id=":1470002_w1" function="walkingarea">
        <lane id=":1470002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="37.92,134.57 41.92,134.63 41.97,131.63 37.98,131.57 37.92,134.57 41.92,134.63"/>
    </edge>
    <edge id=":1470003_w0" function="walkingarea">
        <lane id=":1470003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,133.92 0.11,130.92 -0.11,143.32 -0.05,140.32"/>
    </edge>
    <edge id=":1470004_w0" function="walkingarea">
        <lane id=":1470004_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,145.09 280.71,148.09 280.93,135.69 280.87,138.69"/>
    </edge>
    <edge id=":1470006_0" function="internal">
        <lane id=":1470006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="116.30,176.61 116.24,180.61"/>
    </edge>
    <edge id=":1470006_1" function="internal">
        <lane id=":1470006_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="113.04,180.55 113.10,176.55"/>
    </edge>
    <edge id=":1470006_c0" function="crossing" crossingEdges="-1470001#0 1470001#0">
        <lane id=":1470006_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="111.47,178.53 117.87,178.63" outlineShape="111.50,176.53 117.90,176.63 117.84,180.63 119.84,180.67 119.90,176.67 118.00,176.64 117.84,180.63 111.44,180.53 109.44,180.49 111.44,180.53"/>
    </edge>
    <edge id=":1470006_c1" function="crossing" crossingEdges="1470001#1 -1470001#1">
        <lane id=":1470006_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="117.87,178.63 111.47,178.53" outlineShape="117.84,180.63 111.44,180.53 111.50,176.53 111.44,180.53 111.50,176.53 117.90,176.63"/>
    </edge>
    <edge id=":1470006_w0" function="walkingarea">
        <lane id=":1470006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="117.90,176.63 117.84,180.63 119.84,180.67 119.90,176.67 117.90,176.63 117.84,180.63"/>
    </edge>
    <edge id=":1470006_w1" function="walkingarea">
        <lane id=":1470006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="111.44,180.53 111.50,176.53 109.50,176.49 109.44,180.49 111.44,180.53 111.50,176.53"/>
    </edge>
    <edge id=":1470007_w0" function="walkingarea">
        <lane id=":1470007_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="109.76,278.97 107.76,278.93 118.16,279.11 116.16,279.07"/>
    </edge>
    <edge id=":1470009_0" function="internal">
        <lane id=":1470009_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="168.02,84.25 167.96,88.25"/>
    </edge>
    <edge id=":1470009_1" function="internal">
        <lane id=":1470009_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="164.76,88.19 164.82,84.19"/>
    </edge>
    <edge id=":1470009_c0" function="crossing" crossingEdges="1470002#1 -1470002#1">
        <lane id=":1470009_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="163.19,86.17 169.59,86.27" outlineShape="163.22,84.17 169.62,84.27 169.66,88.28 171.56,88.31 171.62,84.31 169.62,84.27 169.56,88.27 169.62,84.27 169.56,88.27 163.16,88.17 163.12,84.16 161.22,84.13 161.16,88.13 163.16,88.17"/>
    </edge>
    <edge id=":1470009_c1" function="crossing" crossingEdges="-1470002#0 1470002#0">
        <lane id=":1470009_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="169.59,86.27 163.19,86.17" outlineShape="169.56,88.27 163.16,88.17 163.22,84.17 161.22,84.13 161.16,88.13 163.06,88.16 163.22,84.17 169.62,84.27 169.56,88.27 171.56,88.31 171.62,84.31 169.62,84.27"/>
    </edge>
    <edge id=":1470009_w0" function="walkingarea">
        <lane id=":1470009_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="169.62,84.27 169.56,88.27 171.56,88.31 171.62,84.31 169.62,84.27 169.56,88.27"/>
    </edge>
    <edge id=":1470009_w1" function="walkingarea">
        <lane id=":1470009_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="163.16,88.17 163.22,84.17 161.22,84.13 161.16,88.13 163.16,88.17 163.22,84.17"/>
    </edge>
    <edge id=":1470010_w0" function="walkingarea">
        <lane id=":1470010_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="171.06,0.05 173.06,0.09 162.66,-0.09 164.66,-0.05"/>
    </edge>

    <edge id="-1470000#0" from="1470002" to="1470003" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="-1470000#0_0" index="0" allow="pedestrian" speed="13.89" length="37.88" width="3.00" shape="37.79,142.47 -0.08,141.82"/>
        <lane id="-1470000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.88" shape="37.84,139.37 -0.03,138.72"/>
    </edge>
    <edge id="-1470000#1" from="1470000" to="1470002" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="-1470000#1_0" index="0" allow="pedestrian" speed="13.89" length="66.78" width="3.00" shape="108.56,143.67 41.79,142.53"/>
        <lane id="-1470000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.78" shape="108.62,140.57 41.84,139.43"/>
    </edge>
    <edge id="-1470000#2" from="1470001" to="1470000" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="-1470000#2_0" index="0" allow="pedestrian" speed="13.89" length="36.74" width="3.00" shape="158.70,144.52 121.96,143.89"/>
        <lane id="-1470000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.74" shape="158.75,141.42 122.01,140.79"/>
    </edge>
    <edge id="-1470000#3" from="1470004" to="1470001" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="-1470000#3_0" index="0" allow="pedestrian" speed="13.89" length="108.66" width="3.00" shape="280.74,146.59 172.10,144.74"/>
        <lane id="-1470000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.66" shape="280.79,143.49 172.15,141.64"/>
    </edge>
    <edge id="-1470001#0" from="1470006" to="1470000" name="Via heldout 02 2" priority="3" type="highway.residential" shape="114.67,178.58 115.24,145.08 115.34,139.08">
        <lane id="-1470001#0_0" index="0" allow="pedestrian" speed="8.33" length="29.80" width="2.00" shape="110.50,176.51 111.01,146.71"/>
        <lane id="-1470001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.80" shape="113.10,176.55 113.61,146.75"/>
    </edge>
    <edge id="-1470001#1" from="1470007" to="1470006" name="Via heldout 02 2" priority="3" type="highway.residential">
        <lane id="-1470001#1_0" index="0" allow="pedestrian" speed="8.33" length="98.45" width="2.00" shape="108.76,278.95 110.44,180.51"/>
        <lane id="-1470001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="98.45" shape="111.36,278.99 113.04,180.55"/>
    </edge>
    <edge id="-1470002#0" from="1470009" to="1470001" name="Via heldout 02 3" priority="3" type="highway.residential" shape="166.39,86.22 165.58,133.94 165.48,139.93">
        <lane id="-1470002#0_0" index="0" allow="pedestrian" speed="8.33" length="44.02" width="2.00" shape="170.56,88.29 169.81,132.30"/>
        <lane id="-1470002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="44.02" shape="167.96,88.25 167.21,132.26"/>
    </edge>
    <edge id="-1470002#1" from="1470010" to="1470009" name="Via heldout 02 3" priority="3" type="highway.residential">
        <lane id="-1470002#1_0" index="0" allow="pedestrian" speed="8.33" length="84.23" width="2.00" shape="172.06,0.07 170.62,84.29"/>
        <lane id="-1470002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.23" shape="169.46,0.03 168.02,84.25"/>
    </edge>
    <edge id="1470000#0" from="1470003" to="1470002" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="1470000#0_0" index="0" allow="pedestrian" speed="13.89" length="37.88" width="3.00" shape="0.08,132.42 37.95,133.07"/>
        <lane id="1470000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.88" shape="0.03,135.52 37.90,136.17"/>
    </edge>
    <edge id="1470000#1" from="1470002" to="1470000" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="1470000#1_0" index="0" allow="pedestrian" speed="13.89" length="66.78" width="3.00" shape="41.95,133.13 108.72,134.27"/>
        <lane id="1470000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.78" shape="41.90,136.23 108.67,137.37"/>
    </edge>
    <edge id="1470000#2" from="1470000" to="1470001" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="1470000#2_0" index="0" allow="pedestrian" speed="13.89" length="36.74" width="3.00" shape="122.12,134.49 158.86,135.12"/>
        <lane id="1470000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.74" shape="122.07,137.59 158.81,138.22"/>
    </edge>
    <edge id="1470000#3" from="1470001" to="1470004" name="Via heldout 02 1" priority="10" type="highway.tertiary">
        <lane id="1470000#3_0" index="0" allow="pedestrian" speed="13.89" length="108.66" width="3.00" shape="172.26,135.34 280.90,137.19"/>
        <lane id="1470000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.66" shape="172.20,138.44 280.85,140.29"/>
    </edge>
    <edge id="1470001#0" from="1470000" to="1470006" name="Via heldout 02 2" priority="3" type="highway.residential" shape="115.34,139.08 115.24,145.08 114.67,178.58">
        <lane id="1470001#0_0" index="0" allow="pedestrian" speed="8.33" length="29.81" width="2.00" shape="119.41,146.85 118.90,176.65"/>
        <lane id="1470001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.81" shape="116.81,146.81 116.30,176.61"/>
    </edge>
    <edge id="1470001#1" from="1470006" to="1470007" name="Via heldout 02 2" priority="3" type="highway.residential">
        <lane id="1470001#1_0" index="0" allow="pedestrian" speed="8.33" length="98.45" width="2.00" shape="118.84,180.65 117.16,279.09"/>
        <lane id="1470001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="98.45" shape="116.24,180.61 114.56,279.05"/>
    </edge>
    <edge id="1470002#0" from="1470001" to="1470009" name="Via heldout 02 3" priority="3" type="highway.residential" shape="165.48,139.93 165.58,133.94 166.39,86.22">
        <lane id="1470002#0_0" index="0" allow="pedestrian" speed="8.33" length="44.02" width="2.00" shape="161.41,132.16 162.16,88.15"/>
        <lane id="1470002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="44.02" shape="164.01,132.20 164.76,88.19"/>
    </edge>
    <edge id="1470002#1" from="1470009" to="1470010" name="Via heldout 02 3" priority="3" type="highway.residential">
        <lane id="1470002#1_0" index="0" allow="pedestrian" speed="8.33" length="84.23" width="2.00" shape="162.22,84.15 163.66,-0.07"/>
        <lane id="1470002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.23" shape="164.82,84.19 166.26,-0.03"/>
    </edge>

    <junction id="1470000" type="priority" x="115.34" y="139.08" incLanes="-1470000#2_0 -1470000#2_1 1470000#1_0 1470000#1_1 -1470001#0_0 -1470001#0_1 :1470000_w1_0 :1470000_w2_0 :1470000_w0_0" intLanes=":1470000_6_0 :1470000_1_0 :1470000_2_0 :1470000_7_0 :1470000_4_0 :1470000_5_0 :1470000_c0_0 :1470000_c1_0 :1470000_c2_0" shape="121.94,145.39 122.15,132.99 108.75,132.77 108.54,145.17 109.37,145.35 109.66,145.56 109.86,145.86 109.98,146.23 110.01,146.69 120.41,146.87 120.59,146.04 120.80,145.75 121.10,145.55 121.48,145.43">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="1470001" type="priority_stop" x="165.48" y="139.93" incLanes="-1470000#3_0 -1470000#3_1 -1470002#0_0 -1470002#0_1 1470000#2_0 1470000#2_1 :1470001_w1_0 :1470001_w2_0 :1470001_w0_0" intLanes=":1470001_0_0 :1470001_6_0 :1470001_2_0 :1470001_3_0 :1470001_7_0 :1470001_5_0 :1470001_c0_0 :1470001_c1_0 :1470001_c2_0" shape="172.07,146.24 172.28,133.84 171.45,133.66 171.16,133.45 170.96,133.15 170.84,132.78 170.81,132.32 160.41,132.14 160.23,132.97 160.02,133.26 159.72,133.46 159.34,133.58 158.88,133.62 158.67,146.02">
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
    <junction id="1470002" type="priority" x="39.87" y="137.80" incLanes="-1470000#1_0 -1470000#1_1 1470000#0_0 1470000#0_1 :1470002_w1_0 :1470002_w0_0" intLanes=":1470002_0_0 :1470002_1_0 :1470002_c0_0 :1470002_c1_0" shape="41.76,144.03 41.97,131.63 37.98,131.57 37.76,143.96">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1470003" type="dead_end" x="0.00" y="137.12" incLanes="-1470000#0_0 -1470000#0_1" intLanes="" shape="0.00,137.12 -0.11,143.32 0.00,137.12"/>
    <junction id="1470004" type="dead_end" x="280.82" y="141.89" incLanes="1470000#3_0 1470000#3_1" intLanes="" shape="280.82,141.89 280.93,135.69 280.82,141.89"/>
    <junction id="1470006" type="priority" x="114.67" y="178.58" incLanes="1470001#0_0 1470001#0_1 -1470001#1_0 -1470001#1_1 :1470006_w1_0 :1470006_w0_0" intLanes=":1470006_0_0 :1470006_1_0 :1470006_c0_0 :1470006_c1_0" shape="119.90,176.67 109.50,176.49 109.44,180.49 119.84,180.67">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1470007" type="dead_end" x="112.96" y="279.02" incLanes="1470001#1_0 1470001#1_1" intLanes="" shape="112.96,279.02 118.16,279.11 112.96,279.02"/>
    <junction id="1470009" type="priority" x="166.39" y="86.22" incLanes="-1470002#1_0 -1470002#1_1 1470002#0_0 1470002#0_1 :1470009_w1_0 :1470009_w0_0" intLanes=":1470009_0_0 :1470009_1_0 :1470009_c0_0 :1470009_c1_0" shape="171.62,84.31 161.22,84.13 161.16,88.13 171.56,88.31">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1470010" type="dead_end" x="167.86" y="0.00" incLanes="1470002#1_0 1470002#1_1" intLanes="" shape="167.86,0.00 162.66,-0.09 167.86,0.00"/>

    <junction id=":1470000_6_0" type="internal" x="117.86" y="142.82" incLanes=":1470000_0_0" intLanes=":1470000_3_0 :1470000_c0_0 :1470000_c2_0"/>
    <junction id=":1470000_7_0" type="internal" x="112.29" y="138.01" incLanes=":1470000_3_0 -1470000#2_1" intLanes=":1470000_0_0 :1470000_1_0 :1470000_5_0 :1470000_c1_0 :1470000_c2_0"/>
    <junction id=":1470001_6_0" type="internal" x="168.53" y="141.00" incLanes=":1470001_1_0 1470000#2_1" intLanes=":1470001_3_0 :1470001_4_0 :1470001_5_0 :1470001_c0_0 :1470001_c1_0"/>
    <junction id=":1470001_7_0" type="internal" x="162.96" y="136.19" incLanes=":1470001_4_0" intLanes=":1470001_1_0 :1470001_c1_0 :1470001_c2_0"/>

    <connection from="-1470000#1" to="-1470000#0" fromLane="1" toLane="1" via=":1470002_0_0" dir="s" state="M"/>
    <connection from="-1470000#2" to="1470001#0" fromLane="1" toLane="1" via=":1470000_0_0" dir="r" state="m"/>
    <connection from="-1470000#2" to="-1470000#1" fromLane="1" toLane="1" via=":1470000_1_0" dir="s" state="M"/>
    <connection from="-1470000#3" to="-1470000#2" fromLane="1" toLane="1" via=":1470001_0_0" dir="s" state="M"/>
    <connection from="-1470000#3" to="1470002#0" fromLane="1" toLane="1" via=":1470001_1_0" dir="l" state="m"/>
    <connection from="-1470001#0" to="-1470000#1" fromLane="1" toLane="1" via=":1470000_4_0" dir="r" state="m"/>
    <connection from="-1470001#0" to="1470000#2" fromLane="1" toLane="1" via=":1470000_5_0" dir="l" state="m"/>
    <connection from="-1470001#1" to="-1470001#0" fromLane="1" toLane="1" via=":1470006_1_0" dir="s" state="M"/>
    <connection from="-1470002#0" to="1470000#3" fromLane="1" toLane="1" via=":1470001_2_0" dir="r" state="s"/>
    <connection from="-1470002#0" to="-1470000#2" fromLane="1" toLane="1" via=":1470001_3_0" dir="l" state="s"/>
    <connection from="-1470002#1" to="-1470002#0" fromLane="1" toLane="1" via=":1470009_0_0" dir="s" state="M"/>
    <connection from="1470000#0" to="1470000#1" fromLane="1" toLane="1" via=":1470002_1_0" dir="s" state="M"/>
    <connection from="1470000#1" to="1470000#2" fromLane="1" toLane="1" via=":1470000_2_0" dir="s" state="M"/>
    <connection from="1470000#1" to="1470001#0" fromLane="1" toLane="1" via=":1470000_3_0" dir="l" state="m"/>
    <connection from="1470000#2" to="1470002#0" fromLane="1" toLane="1" via=":1470001_4_0" dir="r" state="m"/>
    <connection from="1470000#2" to="1470000#3" fromLane="1" toLane="1" via=":1470001_5_0" dir="s" state="M"/>
    <connection from="1470001#0" to="1470001#1" fromLane="1" toLane="1" via=":1470006_0_0" dir="s" state="M"/>
    <connection from="1470002#0" to="1470002#1" fromLane="1" toLane="1" via=":1470009_1_0" dir="s" state="M"/>

    <connection from=":1470000_0" to="1470001#0" fromLane="0" toLane="1" via=":1470000_6_0" dir="r" state="m"/>
    <connection from=":1470000_6" to="1470001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1470000_1" to="-1470000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470000_2" to="1470000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470000_3" to="1470001#0" fromLane="0" toLane="1" via=":1470000_7_0" dir="l" state="m"/>
    <connection from=":1470000_7" to="1470001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1470000_4" to="-1470000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1470000_5" to="1470000#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1470001_0" to="-1470000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470001_1" to="1470002#0" fromLane="0" toLane="1" via=":1470001_6_0" dir="l" state="m"/>
    <connection from=":1470001_6" to="1470002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1470001_2" to="1470000#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1470001_3" to="-1470000#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1470001_4" to="1470002#0" fromLane="0" toLane="1" via=":1470001_7_0" dir="r" state="m"/>
    <connection from=":1470001_7" to="1470002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1470001_5" to="1470000#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470002_0" to="-1470000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470002_1" to="1470000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470006_0" to="1470001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470006_1" to="-1470001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470009_0" to="-1470002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1470009_1" to="1470002#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1470000_c0" to=":1470000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470000_c1" to=":1470000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470000_c2" to=":1470000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470000_w0" to=":1470000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470000_w0" to="1470001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470000#2" to=":1470000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470000_w1" to=":1470000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470000_w1" to="1470000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470000#1" to=":1470000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470000_w2" to=":1470000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470000_w2" to="-1470000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470001#0" to=":1470000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470001_c0" to=":1470001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470001_c1" to=":1470001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470001_c2" to=":1470001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470001_w0" to=":1470001_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470001_w0" to="-1470000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470000#3" to=":1470001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470001_w1" to=":1470001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470001_w1" to="1470000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470002#0" to=":1470001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470001_w2" to=":1470001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470001_w2" to="1470002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470000#2" to=":1470001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470002_c0" to=":1470002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470002_c1" to=":1470002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470002_w0" to=":1470002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470002_w0" to="-1470000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470000#1" to=":1470002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470002_w1" to=":1470002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470002_w1" to="1470000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470000#0" to=":1470002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470003_w0" to="1470000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470000#0" to=":1470003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470004_w0" to="-1470000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470000#3" to=":1470004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470006_c0" to=":1470006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470006_c1" to=":1470006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470006_w0" to=":1470006_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470006_w0" to="1470001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470001#0" to=":1470006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470006_w1" to=":1470006_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470006_w1" to="-1470001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470001#1" to=":1470006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470007_w0" to="-1470001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470001#1" to=":1470007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470009_c0" to=":1470009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470009_c1" to=":1470009_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470009_w0" to=":1470009_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470009_w0" to="-1470002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1470002#1" to=":1470009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470009_w1" to=":1470009_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1470009_w1" to="1470002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470002#0" to=":1470009_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1470010_w0" to="-1470002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1470002#1" to=":1470010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
