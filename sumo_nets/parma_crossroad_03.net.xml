<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_03, osm/parma.osm cropped to bbox 10.3047520,44.8030920,10.3085570,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603193.73,-4961917.77" convBoundary="0.00,0.00,280.83,278.67" origBoundary="10.304879,44.803182,10.308430,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1180000_0" function="internal">
        <lane id=":1180000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.62" length="9.23" shape="148.94,141.07 145.60,141.51 142.89,142.93 141.07,145.06"/>
    </edge>
    <edge id=":1180000_1" function="internal">
        <lane id=":1180000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.10" shape="148.94,141.07 131.84,140.80"/>
    </edge>
    <edge id=":1180000_2" function="internal">
        <lane id=":1180000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="4.40" shape="148.94,141.07 144.60,140.34"/>
    </edge>
    <edge id=":1180000_12" function="internal">
        <lane id=":1180000_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.62" length="4.06" shape="141.07,145.06 140.82,145.34 139.39,148.74"/>
    </edge>
    <edge id=":1180000_13" function="internal">
        <lane id=":1180000_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="12.04" shape="144.60,140.34 144.47,140.32 141.74,138.21 140.72,134.76 141.43,129.95"/>
    </edge>
    <edge id=":1180000_3" function="internal">
        <lane id=":1180000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.34" length="10.22" shape="144.51,130.83 144.04,133.87 144.63,136.06 146.28,137.40 148.99,137.87"/>
    </edge>
    <edge id=":1180000_4" function="internal">
        <lane id=":1180000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.63" shape="144.51,130.83 139.39,148.74"/>
    </edge>
    <edge id=":1180000_5" function="internal">
        <lane id=":1180000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.82" length="17.50" shape="144.51,130.83 142.63,135.25 139.89,138.39 136.29,140.24 131.84,140.80"/>
    </edge>
    <edge id=":1180000_6" function="internal">
        <lane id=":1180000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.61" length="9.21" shape="131.89,137.60 135.23,137.17 137.93,135.75 139.75,133.63"/>
    </edge>
    <edge id=":1180000_7" function="internal">
        <lane id=":1180000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.09" shape="131.89,137.60 148.99,137.87"/>
    </edge>
    <edge id=":1180000_8" function="internal">
        <lane id=":1180000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="4.39" shape="131.89,137.60 136.22,138.34"/>
    </edge>
    <edge id=":1180000_14" function="internal">
        <lane id=":1180000_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.61" length="4.06" shape="139.75,133.63 140.00,133.34 141.43,129.95"/>
    </edge>
    <edge id=":1180000_15" function="internal">
        <lane id=":1180000_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="12.05" shape="136.22,138.34 136.35,138.36 139.09,140.47 140.10,143.93 139.39,148.74"/>
    </edge>
    <edge id=":1180000_9" function="internal">
        <lane id=":1180000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.34" length="10.22" shape="136.32,147.86 136.78,144.81 136.19,142.62 134.55,141.28 131.84,140.80"/>
    </edge>
    <edge id=":1180000_10" function="internal">
        <lane id=":1180000_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.62" shape="136.32,147.86 141.43,129.95"/>
    </edge>
    <edge id=":1180000_11" function="internal">
        <lane id=":1180000_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.82" length="17.51" shape="136.32,147.86 138.20,143.43 140.93,140.29 144.53,138.44 148.99,137.87"/>
    </edge>
    <edge id=":1180000_c0" function="crossing" crossingEdges="1180000#0 -1180000#0">
        <lane id=":1180000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="147.01,136.24 146.91,142.64" outlineShape="149.01,136.27 148.91,142.67 147.00,142.83 145.32,143.35 144.89,143.62 144.91,142.61 145.01,136.21 145.75,134.02 146.08,134.99 146.73,135.69 147.71,136.12"/>
    </edge>
    <edge id=":1180000_c1" function="crossing" crossingEdges="1180003#0 -1180003#0">
        <lane id=":1180000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.34,131.44 145.49,133.19" outlineShape="139.89,129.51 146.04,131.27 145.73,132.78 145.75,134.02 146.08,134.99 146.65,135.60 138.15,133.18 139.15,131.52"/>
    </edge>
    <edge id=":1180000_c2" function="crossing" crossingEdges="1180001#0 -1180001#0">
        <lane id=":1180000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.82,142.43 133.92,136.04" outlineShape="131.82,142.40 131.92,136.00 133.83,135.85 135.51,135.33 135.93,135.06 135.92,136.07 135.82,142.47 135.08,144.66 134.75,143.69 134.09,142.99 133.11,142.56"/>
    </edge>
    <edge id=":1180000_c3" function="crossing" crossingEdges="1180002#0 -1180002#0">
        <lane id=":1180000_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.48,147.26 135.33,145.50" outlineShape="140.93,149.18 134.78,147.42 134.68,147.39 134.78,147.42 135.09,145.91 135.08,144.66 134.75,143.69 134.18,143.09 142.66,145.52 141.68,147.17"/>
    </edge>
    <edge id=":1180000_w0" function="walkingarea">
        <lane id=":1180000_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.19" width="4.00" shape="140.93,149.18 142.85,149.73 148.86,145.67 148.91,142.67 147.00,142.83 145.32,143.35 143.87,144.25 142.66,145.52 141.68,147.17"/>
    </edge>
    <edge id=":1180000_w1" function="walkingarea">
        <lane id=":1180000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="149.01,136.27 149.06,133.27 147.97,131.81 146.05,131.26 145.73,132.78 145.75,134.02 146.08,134.99 146.73,135.69 147.71,136.12"/>
    </edge>
    <edge id=":1180000_w2" function="walkingarea">
        <lane id=":1180000_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.17" width="4.00" shape="139.89,129.52 137.97,128.97 131.97,133.00 131.92,136.00 133.83,135.85 135.51,135.33 136.95,134.43 138.17,133.16 139.15,131.52"/>
    </edge>
    <edge id=":1180000_w3" function="walkingarea">
        <lane id=":1180000_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="131.82,142.40 131.77,145.40 132.85,146.87 134.78,147.42 135.09,145.91 135.08,144.66 134.75,143.69 134.09,142.99 133.11,142.56"/>
    </edge>
    <edge id=":1180001_0" function="internal">
        <lane id=":1180001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.43,141.19 152.44,141.13"/>
    </edge>
    <edge id=":1180001_1" function="internal">
        <lane id=":1180001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="152.49,137.93 156.49,137.99"/>
    </edge>
    <edge id=":1180001_c0" function="crossing" crossingEdges="1180000#1 -1180000#1">
        <lane id=":1180001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.51,136.36 154.41,142.76" outlineShape="156.51,136.39 156.41,142.79 152.38,144.73 152.36,145.73 156.36,145.79 156.41,142.79 152.41,142.73 156.41,142.79 152.41,142.73 152.51,136.33"/>
    </edge>
    <edge id=":1180001_c1" function="crossing" crossingEdges="-1180000#0 1180000#0">
        <lane id=":1180001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.41,142.76 154.51,136.36" outlineShape="152.41,142.73 152.51,136.33 156.51,136.39 156.56,133.39 152.56,133.33 152.51,136.33 156.51,136.39 156.41,142.79 152.41,142.73 152.36,145.73 156.36,145.79 156.41,142.79"/>
    </edge>
    <edge id=":1180001_w0" function="walkingarea">
        <lane id=":1180001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.41,142.79 152.41,142.73 152.36,145.73 156.36,145.79 156.41,142.79 152.41,142.73"/>
    </edge>
    <edge id=":1180001_w1" function="walkingarea">
        <lane id=":1180001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="152.51,136.33 156.51,136.39 156.56,133.39 152.56,133.33 152.51,136.33 156.51,136.39"/>
    </edge>
    <edge id=":1180002_0" function="internal">
        <lane id=":1180002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="240.87,142.55 236.87,142.49"/>
    </edge>
    <edge id=":1180002_1" function="internal">
        <lane id=":1180002_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="236.93,139.29 240.93,139.35"/>
    </edge>
    <edge id=":1180002_c0" function="crossing" crossingEdges="1180000#2 -1180000#2">
        <lane id=":1180002_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="238.95,137.72 238.85,144.12" outlineShape="240.95,137.75 240.85,144.15 236.82,146.09 236.80,147.09 240.80,147.15 240.85,144.15 236.85,144.09 240.85,144.15 236.85,144.09 236.95,137.69 240.95,137.65 241.00,134.75 237.00,134.69 236.95,137.69"/>
    </edge>
    <edge id=":1180002_c1" function="crossing" crossingEdges="-1180000#1 1180000#1">
        <lane id=":1180002_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="238.85,144.12 238.95,137.72" outlineShape="236.85,144.09 236.95,137.59 240.95,137.75 241.00,134.75 237.00,134.69 236.95,137.69 240.95,137.75 240.85,144.15 240.82,146.15 240.85,144.15"/>
    </edge>
    <edge id=":1180002_w0" function="walkingarea">
        <lane id=":1180002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="240.85,144.15 236.85,144.09 236.80,147.09 240.80,147.15 240.85,144.15 236.85,144.09"/>
    </edge>
    <edge id=":1180002_w1" function="walkingarea">
        <lane id=":1180002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="236.95,137.69 240.95,137.75 241.00,134.75 237.00,134.69 236.95,137.69 240.95,137.75"/>
    </edge>
    <edge id=":1180003_w0" function="walkingarea">
        <lane id=":1180003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.78,144.80 280.73,147.80 280.93,135.40 280.88,138.40"/>
    </edge>
    <edge id=":1180004_0" function="internal">
        <lane id=":1180004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="98.06,140.26 94.06,140.20"/>
    </edge>
    <edge id=":1180004_1" function="internal">
        <lane id=":1180004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="94.12,137.00 98.12,137.06"/>
    </edge>
    <edge id=":1180004_c0" function="crossing" crossingEdges="-1180001#0 1180001#0">
        <lane id=":1180004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.14,135.43 96.04,141.83" outlineShape="98.14,135.46 98.04,141.96 94.04,141.80 93.99,144.80 97.99,144.86 98.04,141.86 94.04,141.80 94.14,135.40 98.14,135.46 98.19,132.46 94.19,132.40 94.14,135.40"/>
    </edge>
    <edge id=":1180004_c1" function="crossing" crossingEdges="1180001#1 -1180001#1">
        <lane id=":1180004_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.04,141.83 96.14,135.43" outlineShape="94.04,141.90 94.14,135.40 98.17,133.46 98.19,132.46 94.19,132.40 94.14,135.40 98.14,135.46 94.14,135.40 98.14,135.46 98.04,141.86 94.04,141.80 93.99,144.80 97.99,144.86 98.04,141.86"/>
    </edge>
    <edge id=":1180004_w0" function="walkingarea">
        <lane id=":1180004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="98.04,141.86 94.04,141.80 93.99,144.80 97.99,144.86 98.04,141.86 94.04,141.80"/>
    </edge>
    <edge id=":1180004_w1" function="walkingarea">
        <lane id=":1180004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="94.14,135.40 98.14,135.46 98.19,132.46 94.19,132.40 94.14,135.40 98.14,135.46"/>
    </edge>
    <edge id=":1180005_w0" function="walkingarea">
        <lane id=":1180005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,133.88 0.10,130.88 -0.10,143.28 -0.05,140.28"/>
    </edge>
    <edge id=":1180007_0" function="internal">
        <lane id=":1180007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="126.46,193.91 125.36,197.75"/>
    </edge>
    <edge id=":1180007_1" function="internal">
        <lane id=":1180007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="122.28,196.87 123.38,193.03"/>
    </edge>
    <edge id=":1180007_c0" function="crossing" crossingEdges="-1180002#0 1180002#0">
        <lane id=":1180007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="121.29,194.51 127.45,196.27" outlineShape="121.84,192.59 128.00,194.35 126.90,198.19 128.00,194.35 126.90,198.19 120.74,196.43 121.84,192.59 119.92,192.04 118.82,195.88 120.74,196.43"/>
    </edge>
    <edge id=":1180007_c1" function="crossing" crossingEdges="1180002#1 -1180002#1">
        <lane id=":1180007_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="127.45,196.27 121.29,194.51" outlineShape="126.90,198.19 120.65,196.40 119.92,192.04 118.82,195.88 120.74,196.43 121.84,192.59 128.00,194.35 129.92,194.90 128.00,194.35"/>
    </edge>
    <edge id=":1180007_w0" function="walkingarea">
        <lane id=":1180007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="128.00,194.35 126.90,198.19 128.82,198.74 129.92,194.90 128.00,194.35 126.90,198.19"/>
    </edge>
    <edge id=":1180007_w1" function="walkingarea">
        <lane id=":1180007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="120.74,196.43 121.84,192.59 119.92,192.04 118.82,195.88 120.74,196.43 121.84,192.59"/>
    </edge>
    <edge id=":1180008_w0" function="walkingarea">
        <lane id=":1180008_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="97.46,277.79 95.54,277.24 105.54,280.10 103.62,279.55"/>
    </edge>
    <edge id=":1180010_0" function="internal">
        <lane id=":1180010_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="161.07,73.01 159.97,76.85"/>
    </edge>
    <edge id=":1180010_1" function="internal">
        <lane id=":1180010_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="156.89,75.97 157.99,72.13"/>
    </edge>
    <edge id=":1180010_c0" function="crossing" crossingEdges="1180003#1 -1180003#1">
        <lane id=":1180010_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.90,73.61 162.06,75.37" outlineShape="156.45,71.69 162.61,73.45 161.51,77.29 163.43,77.84 164.53,74.00 162.70,73.47 161.51,77.29 155.35,75.53 156.45,71.69 154.53,71.14 153.43,74.98 155.35,75.53"/>
    </edge>
    <edge id=":1180010_c1" function="crossing" crossingEdges="-1180003#0 1180003#0">
        <lane id=":1180010_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="162.06,75.37 155.90,73.61" outlineShape="161.51,77.29 155.35,75.53 154.53,71.14 153.43,74.98 155.35,75.53 156.45,71.69 155.35,75.53 156.45,71.69 162.61,73.45 161.51,77.29 163.43,77.84 164.53,74.00"/>
    </edge>
    <edge id=":1180010_w0" function="walkingarea">
        <lane id=":1180010_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="162.61,73.45 161.51,77.29 163.43,77.84 164.53,74.00 162.61,73.45 161.51,77.29"/>
    </edge>
    <edge id=":1180010_w1" function="walkingarea">
        <lane id=":1180010_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="155.35,75.53 156.45,71.69 154.53,71.14 153.43,74.98 155.35,75.53 156.45,71.69"/>
    </edge>
    <edge id=":1180011_w0" function="walkingarea">
        <lane id=":1180011_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="183.37,0.88 185.29,1.43 175.29,-1.43 177.21,-0.88"/>
    </edge>

    <edge id="-1180000#0" from="1180001" to="1180000" name="Via crossroad 03 1" priority="10" type="highway.tertiary">
        <lane id="-1180000#0_0" index="0" allow="pedestrian" speed="13.89" length="3.50" width="3.00" shape="152.39,144.23 148.89,144.17"/>
        <lane id="-1180000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.50" shape="152.44,141.13 148.94,141.07"/>
    </edge>
    <edge id="-1180000#1" from="1180002" to="1180001" name="Via crossroad 03 1" priority="10" type="highway.tertiary">
        <lane id="-1180000#1_0" index="0" allow="pedestrian" speed="13.89" length="80.45" width="3.00" shape="236.82,145.59 156.38,144.29"/>
        <lane id="-1180000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.45" shape="236.87,142.49 156.43,141.19"/>
    </edge>
    <edge id="-1180000#2" from="1180003" to="1180002" name="Via crossroad 03 1" priority="10" type="highway.tertiary">
        <lane id="-1180000#2_0" index="0" allow="pedestrian" speed="13.89" length="39.94" width="3.00" shape="280.75,146.30 240.82,145.65"/>
        <lane id="-1180000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.94" shape="280.80,143.20 240.87,142.55"/>
    </edge>
    <edge id="-1180001#0" from="1180004" to="1180000" name="Via crossroad 03 2" priority="10" type="highway.tertiary">
        <lane id="-1180001#0_0" index="0" allow="pedestrian" speed="13.89" length="33.78" width="3.00" shape="98.17,133.96 131.94,134.50"/>
        <lane id="-1180001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.78" shape="98.12,137.06 131.89,137.60"/>
    </edge>
    <edge id="-1180001#1" from="1180005" to="1180004" name="Via crossroad 03 2" priority="10" type="highway.tertiary">
        <lane id="-1180001#1_0" index="0" allow="pedestrian" speed="13.89" length="94.10" width="3.00" shape="0.08,132.38 94.17,133.90"/>
        <lane id="-1180001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.10" shape="0.03,135.48 94.12,137.00"/>
    </edge>
    <edge id="-1180002#0" from="1180007" to="1180000" name="Via crossroad 03 3" priority="3" type="highway.residential" shape="124.37,195.39 138.77,145.10 140.42,139.34">
        <lane id="-1180002#0_0" index="0" allow="pedestrian" speed="8.33" length="46.98" width="2.00" shape="120.88,192.31 133.82,147.14"/>
        <lane id="-1180002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="46.98" shape="123.38,193.03 136.32,147.86"/>
    </edge>
    <edge id="-1180002#1" from="1180008" to="1180007" name="Via crossroad 03 3" priority="3" type="highway.residential">
        <lane id="-1180002#1_0" index="0" allow="pedestrian" speed="8.33" length="84.62" width="2.00" shape="96.50,277.51 119.78,196.16"/>
        <lane id="-1180002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.62" shape="99.00,278.23 122.28,196.87"/>
    </edge>
    <edge id="-1180003#0" from="1180010" to="1180000" name="Via crossroad 03 4" priority="3" type="highway.residential" shape="158.98,74.49 142.06,133.56 140.42,139.34">
        <lane id="-1180003#0_0" index="0" allow="pedestrian" speed="8.33" length="56.14" width="2.00" shape="162.47,77.57 147.01,131.54"/>
        <lane id="-1180003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="56.14" shape="159.97,76.85 144.51,130.83"/>
    </edge>
    <edge id="-1180003#1" from="1180011" to="1180010" name="Via crossroad 03 4" priority="3" type="highway.residential">
        <lane id="-1180003#1_0" index="0" allow="pedestrian" speed="8.33" length="75.48" width="2.00" shape="184.33,1.16 163.57,73.72"/>
        <lane id="-1180003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.48" shape="181.83,0.44 161.07,73.01"/>
    </edge>
    <edge id="1180000#0" from="1180000" to="1180001" name="Via crossroad 03 1" priority="10" type="highway.tertiary">
        <lane id="1180000#0_0" index="0" allow="pedestrian" speed="13.89" length="3.50" width="3.00" shape="149.03,134.77 152.53,134.83"/>
        <lane id="1180000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.50" shape="148.99,137.87 152.49,137.93"/>
    </edge>
    <edge id="1180000#1" from="1180001" to="1180002" name="Via crossroad 03 1" priority="10" type="highway.tertiary">
        <lane id="1180000#1_0" index="0" allow="pedestrian" speed="13.89" length="80.45" width="3.00" shape="156.54,134.89 236.98,136.19"/>
        <lane id="1180000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.45" shape="156.49,137.99 236.93,139.29"/>
    </edge>
    <edge id="1180000#2" from="1180002" to="1180003" name="Via crossroad 03 1" priority="10" type="highway.tertiary">
        <lane id="1180000#2_0" index="0" allow="pedestrian" speed="13.89" length="39.94" width="3.00" shape="240.98,136.25 280.91,136.90"/>
        <lane id="1180000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.94" shape="240.93,139.35 280.86,140.00"/>
    </edge>
    <edge id="1180001#0" from="1180000" to="1180004" name="Via crossroad 03 2" priority="10" type="highway.tertiary">
        <lane id="1180001#0_0" index="0" allow="pedestrian" speed="13.89" length="33.78" width="3.00" shape="131.79,143.90 98.01,143.36"/>
        <lane id="1180001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.78" shape="131.84,140.80 98.06,140.26"/>
    </edge>
    <edge id="1180001#1" from="1180004" to="1180005" name="Via crossroad 03 2" priority="10" type="highway.tertiary">
        <lane id="1180001#1_0" index="0" allow="pedestrian" speed="13.89" length="94.10" width="3.00" shape="94.01,143.30 -0.08,141.78"/>
        <lane id="1180001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.10" shape="94.06,140.20 -0.03,138.68"/>
    </edge>
    <edge id="1180002#0" from="1180000" to="1180007" name="Via crossroad 03 3" priority="3" type="highway.residential" shape="140.42,139.34 138.77,145.10 124.37,195.39">
        <lane id="1180002#0_0" index="0" allow="pedestrian" speed="8.33" length="46.98" width="2.00" shape="141.89,149.46 128.96,194.62"/>
        <lane id="1180002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="46.98" shape="139.39,148.74 126.46,193.91"/>
    </edge>
    <edge id="1180002#1" from="1180007" to="1180008" name="Via crossroad 03 3" priority="3" type="highway.residential">
        <lane id="1180002#1_0" index="0" allow="pedestrian" speed="8.33" length="84.62" width="2.00" shape="127.86,198.47 104.58,279.83"/>
        <lane id="1180002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.62" shape="125.36,197.75 102.08,279.11"/>
    </edge>
    <edge id="1180003#0" from="1180000" to="1180010" name="Via crossroad 03 4" priority="3" type="highway.residential" shape="140.42,139.34 142.06,133.56 158.98,74.49">
        <lane id="1180003#0_0" index="0" allow="pedestrian" speed="8.33" length="56.15" width="2.00" shape="138.93,129.24 154.39,75.26"/>
        <lane id="1180003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="56.15" shape="141.43,129.95 156.89,75.97"/>
    </edge>
    <edge id="1180003#1" from="1180010" to="1180011" name="Via crossroad 03 4" priority="3" type="highway.residential">
        <lane id="1180003#1_0" index="0" allow="pedestrian" speed="8.33" length="75.48" width="2.00" shape="155.49,71.41 176.25,-1.16"/>
        <lane id="1180003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.48" shape="157.99,72.13 178.75,-0.44"/>
    </edge>

    <junction id="1180000" type="priority" x="140.42" y="139.34" incLanes="-1180000#0_0 -1180000#0_1 -1180003#0_0 -1180003#0_1 -1180001#0_0 -1180001#0_1 -1180002#0_0 -1180002#0_1 :1180000_w1_0 :1180000_w2_0 :1180000_w3_0 :1180000_w0_0" intLanes=":1180000_12_0 :1180000_1_0 :1180000_13_0 :1180000_3_0 :1180000_4_0 :1180000_5_0 :1180000_14_0 :1180000_7_0 :1180000_15_0 :1180000_9_0 :1180000_10_0 :1180000_11_0 :1180000_c0_0 :1180000_c1_0 :1180000_c2_0 :1180000_c3_0" shape="148.86,145.67 149.06,133.27 148.27,133.10 148.04,132.90 147.91,132.61 147.89,132.25 147.97,131.81 137.97,128.97 136.78,131.25 135.88,132.03 134.78,132.59 133.47,132.91 131.97,133.00 131.77,145.40 132.56,145.58 132.79,145.78 132.92,146.06 132.94,146.43 132.85,146.87 142.85,149.73 144.05,147.44 144.95,146.65 146.05,146.09 147.36,145.76">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="1180001" type="priority" x="154.46" y="139.56" incLanes="-1180000#1_0 -1180000#1_1 1180000#0_0 1180000#0_1 :1180001_w1_0 :1180001_w0_0" intLanes=":1180001_0_0 :1180001_1_0 :1180001_c0_0 :1180001_c1_0" shape="156.36,145.79 156.56,133.39 152.56,133.33 152.36,145.73">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1180002" type="priority" x="238.90" y="140.92" incLanes="-1180000#2_0 -1180000#2_1 1180000#1_0 1180000#1_1 :1180002_w1_0 :1180002_w0_0" intLanes=":1180002_0_0 :1180002_1_0 :1180002_c0_0 :1180002_c1_0" shape="240.80,147.15 241.00,134.75 237.00,134.69 236.80,147.09">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1180003" type="dead_end" x="280.83" y="141.60" incLanes="1180000#2_0 1180000#2_1" intLanes="" shape="280.83,141.60 280.93,135.40 280.83,141.60"/>
    <junction id="1180004" type="priority" x="96.09" y="138.63" incLanes="1180001#0_0 1180001#0_1 -1180001#1_0 -1180001#1_1 :1180004_w1_0 :1180004_w0_0" intLanes=":1180004_0_0 :1180004_1_0 :1180004_c0_0 :1180004_c1_0" shape="97.99,144.86 98.19,132.46 94.19,132.40 93.99,144.80">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1180005" type="dead_end" x="0.00" y="137.08" incLanes="1180001#1_0 1180001#1_1" intLanes="" shape="-0.00,137.08 -0.10,143.28 -0.00,137.08"/>
    <junction id="1180007" type="priority" x="124.37" y="195.39" incLanes="1180002#0_0 1180002#0_1 -1180002#1_0 -1180002#1_1 :1180007_w1_0 :1180007_w0_0" intLanes=":1180007_0_0 :1180007_1_0 :1180007_c0_0 :1180007_c1_0" shape="129.92,194.90 119.92,192.04 118.82,195.88 128.82,198.74">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1180008" type="dead_end" x="100.54" y="278.67" incLanes="1180002#1_0 1180002#1_1" intLanes="" shape="100.54,278.67 105.54,280.10 100.54,278.67"/>
    <junction id="1180010" type="priority" x="158.98" y="74.49" incLanes="-1180003#1_0 -1180003#1_1 1180003#0_0 1180003#0_1 :1180010_w1_0 :1180010_w0_0" intLanes=":1180010_0_0 :1180010_1_0 :1180010_c0_0 :1180010_c1_0" shape="164.53,74.00 154.53,71.14 153.43,74.98 163.43,77.84">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1180011" type="dead_end" x="180.29" y="0.00" incLanes="1180003#1_0 1180003#1_1" intLanes="" shape="180.29,-0.00 175.29,-1.43 180.29,-0.00"/>

    <junction id=":1180000_12_0" type="internal" x="141.07" y="145.06" incLanes=":1180000_0_0" intLanes=":1180000_4_0 :1180000_8_0 :1180000_c0_0 :1180000_c3_0"/>
    <junction id=":1180000_13_0" type="internal" x="144.60" y="140.34" incLanes=":1180000_2_0 -1180001#0_1" intLanes=":1180000_4_0 :1180000_5_0 :1180000_6_0 :1180000_7_0 :1180000_10_0 :1180000_11_0 :1180000_c0_0 :1180000_c1_0"/>
    <junction id=":1180000_14_0" type="internal" x="139.75" y="133.63" incLanes=":1180000_6_0" intLanes=":1180000_2_0 :1180000_10_0 :1180000_c1_0 :1180000_c2_0"/>
    <junction id=":1180000_15_0" type="internal" x="136.22" y="138.34" incLanes=":1180000_8_0 -1180000#0_1" intLanes=":1180000_0_0 :1180000_1_0 :1180000_4_0 :1180000_5_0 :1180000_10_0 :1180000_11_0 :1180000_c2_0 :1180000_c3_0"/>

    <connection from="-1180000#0" to="1180002#0" fromLane="1" toLane="1" via=":1180000_0_0" dir="r" state="m"/>
    <connection from="-1180000#0" to="1180001#0" fromLane="1" toLane="1" via=":1180000_1_0" dir="s" state="M"/>
    <connection from="-1180000#0" to="1180003#0" fromLane="1" toLane="1" via=":1180000_2_0" dir="l" state="m"/>
    <connection from="-1180000#1" to="-1180000#0" fromLane="1" toLane="1" via=":1180001_0_0" dir="s" state="M"/>
    <connection from="-1180000#2" to="-1180000#1" fromLane="1" toLane="1" via=":1180002_0_0" dir="s" state="M"/>
    <connection from="-1180001#0" to="1180003#0" fromLane="1" toLane="1" via=":1180000_6_0" dir="r" state="m"/>
    <connection from="-1180001#0" to="1180000#0" fromLane="1" toLane="1" via=":1180000_7_0" dir="s" state="M"/>
    <connection from="-1180001#0" to="1180002#0" fromLane="1" toLane="1" via=":1180000_8_0" dir="l" state="m"/>
    <connection from="-1180001#1" to="-1180001#0" fromLane="1" toLane="1" via=":1180004_1_0" dir="s" state="M"/>
    <connection from="-1180002#0" to="1180001#0" fromLane="1" toLane="1" via=":1180000_9_0" dir="r" state="m"/>
    <connection from="-1180002#0" to="1180003#0" fromLane="1" toLane="1" via=":1180000_10_0" dir="s" state="m"/>
    <connection from="-1180002#0" to="1180000#0" fromLane="1" toLane="1" via=":1180000_11_0" dir="l" state="m"/>
    <connection from="-1180002#1" to="-1180002#0" fromLane="1" toLane="1" via=":1180007_1_0" dir="s" state="M"/>
    <connection from="-1180003#0" to="1180000#0" fromLane="1" toLane="1" via=":1180000_3_0" dir="r" state="m"/>
    <connection from="-1180003#0" to="1180002#0" fromLane="1" toLane="1" via=":1180000_4_0" dir="s" state="m"/>
    <connection from="-1180003#0" to="1180001#0" fromLane="1" toLane="1" via=":1180000_5_0" dir="l" state="m"/>
    <connection from="-1180003#1" to="-1180003#0" fromLane="1" toLane="1" via=":1180010_0_0" dir="s" state="M"/>
    <connection from="1180000#0" to="1180000#1" fromLane="1" toLane="1" via=":1180001_1_0" dir="s" state="M"/>
    <connection from="1180000#1" to="1180000#2" fromLane="1" toLane="1" via=":1180002_1_0" dir="s" state="M"/>
    <connection from="1180001#0" to="1180001#1" fromLane="1" toLane="1" via=":1180004_0_0" dir="s" state="M"/>
    <connection from="1180002#0" to="1180002#1" fromLane="1" toLane="1" via=":1180007_0_0" dir="s" state="M"/>
    <connection from="1180003#0" to="1180003#1" fromLane="1" toLane="1" via=":1180010_1_0" dir="s" state="M"/>

    <connection from=":1180000_0" to="1180002#0" fromLane="0" toLane="1" via=":1180000_12_0" dir="r" state="m"/>
    <connection from=":1180000_12" to="1180002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1180000_1" to="1180001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180000_2" to="1180003#0" fromLane="0" toLane="1" via=":1180000_13_0" dir="l" state="m"/>
    <connection from=":1180000_13" to="1180003#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1180000_3" to="1180000#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1180000_4" to="1180002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180000_5" to="1180001#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1180000_6" to="1180003#0" fromLane="0" toLane="1" via=":1180000_14_0" dir="r" state="m"/>
    <connection from=":1180000_14" to="1180003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1180000_7" to="1180000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180000_8" to="1180002#0" fromLane="0" toLane="1" via=":1180000_15_0" dir="l" state="m"/>
    <connection from=":1180000_15" to="1180002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1180000_9" to="1180001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1180000_10" to="1180003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180000_11" to="1180000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1180001_0" to="-1180000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180001_1" to="1180000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180002_0" to="-1180000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180002_1" to="1180000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180004_0" to="1180001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180004_1" to="-1180001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180007_0" to="1180002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180007_1" to="-1180002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180010_0" to="-1180003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1180010_1" to="1180003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1180000_c0" to=":1180000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_c1" to=":1180000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_c2" to=":1180000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_c3" to=":1180000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_w0" to=":1180000_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180000_w0" to="1180002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180000#0" to=":1180000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_w1" to=":1180000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180000_w1" to="1180000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180003#0" to=":1180000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_w2" to=":1180000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180000_w2" to="1180003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180001#0" to=":1180000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180000_w3" to=":1180000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180000_w3" to="1180001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180002#0" to=":1180000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180001_c0" to=":1180001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180001_c1" to=":1180001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180001_w0" to=":1180001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180001_w0" to="-1180000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180000#1" to=":1180001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180001_w1" to=":1180001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180001_w1" to="1180000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180000#0" to=":1180001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180002_c0" to=":1180002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180002_c1" to=":1180002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180002_w0" to=":1180002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180002_w0" to="-1180000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180000#2" to=":1180002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180002_w1" to=":1180002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180002_w1" to="1180000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180000#1" to=":1180002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180003_w0" to="-1180000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180000#2" to=":1180003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180004_c0" to=":1180004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180004_c1" to=":1180004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180004_w0" to=":1180004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180004_w0" to="1180001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180001#0" to=":1180004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180004_w1" to=":1180004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180004_w1" to="-1180001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180001#1" to=":1180004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180005_w0" to="-1180001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180001#1" to=":1180005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180007_c0" to=":1180007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180007_c1" to=":1180007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180007_w0" to=":1180007_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180007_w0" to="1180002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180002#0" to=":1180007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180007_w1" to=":1180007_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180007_w1" to="-1180002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180002#1" to=":1180007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180008_w0" to="-1180002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180002#1" to=":1180008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180010_c0" to=":1180010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180010_c1" to=":1180010_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180010_w0" to=":1180010_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180010_w0" to="-1180003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1180003#1" to=":1180010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180010_w1" to=":1180010_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1180010_w1" to="1180003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180003#0" to=":1180010_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1180011_w0" to="-1180003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1180003#1" to=":1180011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
