<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_11, osm/parma.osm cropped to bbox 10.3100800,44.7955330,10.3138840,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603628.77,-4961084.42" convBoundary="0.00,0.00,280.64,279.88" origBoundary="10.310206,44.795623,10.313757,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1350000_0" function="internal">
        <lane id=":1350000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.47" length="7.19" shape="178.64,145.27 177.68,145.62 176.76,146.71 175.88,148.55 175.04,151.12"/>
        <lane id=":1350000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="11.85" shape="178.69,142.07 176.60,142.58 174.76,144.21 173.16,146.94 171.81,150.79"/>
    </edge>
    <edge id=":1350000_2" function="internal">
        <lane id=":1350000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.48" length="7.19" shape="175.39,129.70 176.14,132.30 176.97,134.16 177.85,135.28 178.80,135.67"/>
        <lane id=":1350000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.49" length="9.88" shape="175.39,129.70 176.44,133.70 177.35,136.57 178.11,138.29 178.74,138.87"/>
    </edge>
    <edge id=":1350000_4" function="internal">
        <lane id=":1350000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="175.39,129.70 176.71,135.79 177.11,140.44 176.56,145.07 175.04,151.12"/>
        <lane id=":1350000_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="172.15,129.93 173.48,135.93 173.88,140.39 173.33,144.83 171.81,150.79"/>
    </edge>
    <edge id=":1350000_c0" function="crossing" crossingEdges="1350001#0 -1350001#0">
        <lane id=":1350000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="176.82,134.03 176.61,146.83" outlineShape="178.82,134.07 178.61,146.87 178.61,146.97 178.61,146.87 178.13,147.14 177.70,147.86 177.32,148.84 177.11,149.55 174.61,146.80 174.82,134.00 177.40,131.33 177.60,132.05 177.94,133.04 178.35,133.78"/>
    </edge>
    <edge id=":1350000_w0" function="walkingarea">
        <lane id=":1350000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="178.56,149.87 178.61,146.87 178.13,147.14 177.70,147.86 177.32,148.84 177.01,149.90 176.76,150.87"/>
    </edge>
    <edge id=":1350000_w1" function="walkingarea">
        <lane id=":1350000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="178.82,134.07 178.87,131.07 177.09,130.01 177.31,130.98 177.60,132.05 177.94,133.04 178.35,133.78"/>
    </edge>
    <edge id=":1350009_0" function="internal">
        <lane id=":1350009_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.47" length="7.19" shape="136.44,178.36 136.04,177.41 134.91,176.54 133.04,175.74 130.43,175.01"/>
        <lane id=":1350009_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="11.86" shape="139.64,178.28 139.03,176.21 137.33,174.43 134.53,172.96 130.62,171.77"/>
    </edge>
    <edge id=":1350009_2" function="internal">
        <lane id=":1350009_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.48" length="7.20" shape="151.85,174.45 149.29,175.31 147.46,176.21 146.38,177.15 146.03,178.12"/>
        <lane id=":1350009_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="9.89" shape="151.85,174.45 147.90,175.66 145.08,176.69 143.39,177.53 142.83,178.20"/>
    </edge>
    <edge id=":1350009_4" function="internal">
        <lane id=":1350009_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="151.85,174.45 145.82,176.02 141.19,176.62 136.54,176.27 130.43,175.01"/>
        <lane id=":1350009_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="151.49,171.23 145.55,172.79 141.11,173.38 136.64,173.03 130.62,171.77"/>
    </edge>
    <edge id=":1350009_c0" function="crossing" crossingEdges="1350002#0 -1350002#0">
        <lane id=":1350009_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="147.58,176.08 134.79,176.40" outlineShape="147.63,178.08 134.84,178.40 134.74,178.40 134.84,178.40 134.54,177.93 133.81,177.53 132.81,177.20 132.09,177.01 134.74,174.40 147.53,174.08 150.32,176.54 149.59,176.76 148.62,177.15 147.90,177.60"/>
    </edge>
    <edge id=":1350009_w0" function="walkingarea">
        <lane id=":1350009_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="131.84,178.47 134.84,178.40 134.54,177.93 133.81,177.53 132.81,177.20 131.73,176.92 130.76,176.72"/>
    </edge>
    <edge id=":1350009_w1" function="walkingarea">
        <lane id=":1350009_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="147.63,178.08 150.63,178.00 151.61,176.17 150.65,176.43 149.59,176.76 148.62,177.15 147.90,177.60"/>
    </edge>
    <edge id=":1350019_0" function="internal">
        <lane id=":1350019_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.48" length="7.19" shape="102.40,131.20 103.38,130.93 104.39,129.92 105.42,128.16 106.48,125.67"/>
        <lane id=":1350019_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="11.85" shape="102.08,134.38 104.20,134.04 106.17,132.58 108.00,129.99 109.67,126.27"/>
    </edge>
    <edge id=":1350019_2" function="internal">
        <lane id=":1350019_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.48" length="7.19" shape="104.32,146.99 103.78,144.33 103.13,142.41 102.34,141.22 101.43,140.75"/>
        <lane id=":1350019_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="9.88" shape="104.32,146.99 103.61,142.91 102.95,139.98 102.33,138.20 101.75,137.57"/>
    </edge>
    <edge id=":1350019_4" function="internal">
        <lane id=":1350019_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="104.32,146.99 103.51,140.81 103.51,136.14 104.45,131.56 106.48,125.67"/>
        <lane id=":1350019_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="107.56,147.04 106.75,140.94 106.73,136.46 107.65,132.08 109.67,126.27"/>
    </edge>
    <edge id=":1350019_c0" function="crossing" crossingEdges="1350003#0 -1350003#0">
        <lane id=":1350019_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="103.26,142.55 104.55,129.81" outlineShape="101.27,142.34 102.56,129.61 102.57,129.51 102.56,129.61 103.06,129.38 103.55,128.70 104.01,127.75 104.28,127.06 106.54,130.01 105.25,142.75 102.45,145.19 102.32,144.46 102.06,143.44 101.71,142.67"/>
    </edge>
    <edge id=":1350019_w0" function="walkingarea">
        <lane id=":1350019_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="102.87,126.62 102.56,129.61 103.06,129.38 103.55,128.70 104.01,127.75 104.42,126.72 104.75,125.78"/>
    </edge>
    <edge id=":1350019_w1" function="walkingarea">
        <lane id=":1350019_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="101.27,142.34 100.96,145.33 102.64,146.53 102.51,145.55 102.32,144.46 102.06,143.44 101.71,142.67"/>
    </edge>
    <edge id=":1350028_0" function="internal">
        <lane id=":1350028_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.47" length="7.19" shape="147.26,101.79 147.57,102.76 148.63,103.73 150.42,104.68 152.96,105.62"/>
        <lane id=":1350028_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="11.85" shape="144.07,101.60 144.50,103.72 146.04,105.63 148.71,107.33 152.49,108.84"/>
    </edge>
    <edge id=":1350028_2" function="internal">
        <lane id=":1350028_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.47" length="7.19" shape="131.57,104.37 134.20,103.74 136.09,103.00 137.25,102.16 137.68,101.23"/>
        <lane id=":1350028_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="9.88" shape="131.57,104.37 135.61,103.51 138.51,102.73 140.27,102.03 140.87,101.42"/>
    </edge>
    <edge id=":1350028_4" function="internal">
        <lane id=":1350028_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="131.57,104.37 137.71,103.32 142.38,103.12 146.98,103.86 152.96,105.62"/>
        <lane id=":1350028_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="131.66,107.62 137.72,106.56 142.19,106.35 146.60,107.08 152.49,108.84"/>
    </edge>
    <edge id=":1350028_c0" function="crossing" crossingEdges="1350004#0 -1350004#0">
        <lane id=":1350028_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.96,103.13 148.74,103.88" outlineShape="136.08,101.14 148.86,101.89 148.96,101.89 148.86,101.89 149.11,102.37 149.81,102.84 150.78,103.25 151.48,103.49 148.62,105.88 135.85,105.13 133.29,102.43 134.02,102.27 135.02,101.97 135.77,101.59"/>
    </edge>
    <edge id=":1350028_w0" function="walkingarea">
        <lane id=":1350028_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="151.85,102.06 148.86,101.89 149.11,102.37 149.81,102.84 150.78,103.25 151.82,103.61 152.78,103.90"/>
    </edge>
    <edge id=":1350028_w1" function="walkingarea">
        <lane id=":1350028_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="136.08,101.14 133.08,100.96 131.96,102.68 132.93,102.51 134.02,102.27 135.02,101.97 135.77,101.59"/>
    </edge>
    <edge id=":1350038_0" function="internal">
        <lane id=":1350038_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="191.28,145.47 187.28,145.41"/>
        <lane id=":1350038_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="191.33,142.27 187.33,142.21"/>
    </edge>
    <edge id=":1350038_2" function="internal">
        <lane id=":1350038_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="187.44,135.81 191.44,135.87"/>
        <lane id=":1350038_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="187.39,139.01 191.39,139.07"/>
    </edge>
    <edge id=":1350038_c0" function="crossing" crossingEdges="1350001#1 -1350001#1">
        <lane id=":1350038_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="189.46,134.24 189.26,147.04" outlineShape="191.46,134.27 191.26,147.07 187.26,147.01 187.21,150.01 191.21,150.07 191.25,147.17 187.26,147.01 187.46,134.21 191.46,134.27 191.51,131.27 187.51,131.21 187.46,134.21"/>
    </edge>
    <edge id=":1350038_c1" function="crossing" crossingEdges="-1350001#0 1350001#0">
        <lane id=":1350038_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="189.26,147.04 189.46,134.24" outlineShape="187.26,147.01 187.46,134.21 191.46,134.27 187.46,134.21 191.46,134.27 191.26,147.07"/>
    </edge>
    <edge id=":1350038_w0" function="walkingarea">
        <lane id=":1350038_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="191.26,147.07 187.26,147.01 187.21,150.01 191.21,150.07 191.26,147.07 187.26,147.01"/>
    </edge>
    <edge id=":1350038_w1" function="walkingarea">
        <lane id=":1350038_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="187.46,134.21 191.46,134.27 191.51,131.27 187.51,131.21 187.46,134.21 191.46,134.27"/>
    </edge>
    <edge id=":1350039_0" function="internal">
        <lane id=":1350039_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="243.11,146.31 239.11,146.25"/>
        <lane id=":1350039_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="243.16,143.11 239.16,143.05"/>
    </edge>
    <edge id=":1350039_2" function="internal">
        <lane id=":1350039_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="239.27,136.65 243.27,136.71"/>
        <lane id=":1350039_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="239.22,139.85 243.22,139.91"/>
    </edge>
    <edge id=":1350039_c0" function="crossing" crossingEdges="1350001#2 -1350001#2">
        <lane id=":1350039_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="241.29,135.08 241.09,147.88" outlineShape="243.29,135.11 243.09,147.91 239.09,147.85 239.04,150.85 243.04,150.91 243.09,148.01 239.09,147.85 239.29,135.05 239.30,134.95"/>
    </edge>
    <edge id=":1350039_c1" function="crossing" crossingEdges="-1350001#1 1350001#1">
        <lane id=":1350039_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="241.09,147.88 241.29,135.08" outlineShape="239.08,147.95 239.29,135.05 243.29,135.11 239.29,135.05 243.29,135.11 243.09,147.91 239.09,147.85 239.04,150.85 243.04,150.91 243.09,147.91"/>
    </edge>
    <edge id=":1350039_w0" function="walkingarea">
        <lane id=":1350039_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="243.09,147.91 239.09,147.85 239.04,150.85 243.04,150.91 243.09,147.91 239.09,147.85"/>
    </edge>
    <edge id=":1350039_w1" function="walkingarea">
        <lane id=":1350039_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="239.29,135.05 243.29,135.11 243.34,132.11 239.34,132.05 239.29,135.05 243.29,135.11"/>
    </edge>
    <edge id=":1350040_w0" function="walkingarea">
        <lane id=":1350040_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.54,148.51 280.49,151.51 280.79,132.71 280.74,135.71"/>
    </edge>
    <edge id=":1350042_0" function="internal">
        <lane id=":1350042_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.76,190.94 136.66,186.94"/>
        <lane id=":1350042_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.96,190.85 139.86,186.85"/>
    </edge>
    <edge id=":1350042_2" function="internal">
        <lane id=":1350042_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="146.26,186.68 146.36,190.68"/>
        <lane id=":1350042_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.06,186.77 143.16,190.77"/>
    </edge>
    <edge id=":1350042_c0" function="crossing" crossingEdges="1350002#1 -1350002#1">
        <lane id=":1350042_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="147.91,188.64 135.11,188.98" outlineShape="147.96,190.64 135.17,190.98 135.06,186.98 132.06,187.06 132.17,191.06 135.07,190.98 135.06,186.98 147.85,186.64 147.96,190.64 150.96,190.56 150.85,186.56 147.86,186.64"/>
    </edge>
    <edge id=":1350042_c1" function="crossing" crossingEdges="-1350002#0 1350002#0">
        <lane id=":1350042_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.11,188.98 147.91,188.64" outlineShape="135.06,186.98 147.85,186.64 147.96,190.64 147.85,186.64 147.96,190.64 135.17,190.98 135.06,186.98 132.06,187.06 132.17,191.06 135.17,190.98"/>
    </edge>
    <edge id=":1350042_w0" function="walkingarea">
        <lane id=":1350042_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.16,190.98 135.06,186.98 132.06,187.06 132.17,191.06 135.17,190.98 135.06,186.98"/>
    </edge>
    <edge id=":1350042_w1" function="walkingarea">
        <lane id=":1350042_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="147.85,186.64 147.96,190.64 150.96,190.56 150.85,186.56 147.86,186.64 147.96,190.64"/>
    </edge>
    <edge id=":1350043_0" function="internal">
        <lane id=":1350043_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.20,245.02 138.10,241.02"/>
        <lane id=":1350043_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.40,244.93 141.30,240.93"/>
    </edge>
    <edge id=":1350043_2" function="internal">
        <lane id=":1350043_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="147.70,240.76 147.80,244.76"/>
        <lane id=":1350043_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="144.50,240.85 144.60,244.85"/>
    </edge>
    <edge id=":1350043_c0" function="crossing" crossingEdges="1350002#2 -1350002#2">
        <lane id=":1350043_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="149.35,242.72 136.55,243.06" outlineShape="149.40,244.72 136.61,245.06 136.50,241.06 136.61,245.06 136.50,241.06 149.29,240.72"/>
    </edge>
    <edge id=":1350043_c1" function="crossing" crossingEdges="-1350002#1 1350002#1">
        <lane id=":1350043_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="136.55,243.06 149.35,242.72" outlineShape="136.50,241.06 149.29,240.72 149.40,244.72 152.40,244.64 152.29,240.64 149.39,240.72 149.40,244.72 136.61,245.06 136.50,241.06 133.50,241.14 133.61,245.14 136.61,245.06"/>
    </edge>
    <edge id=":1350043_w0" function="walkingarea">
        <lane id=":1350043_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="136.61,245.06 136.50,241.06 133.50,241.14 133.61,245.14 136.61,245.06 136.50,241.06"/>
    </edge>
    <edge id=":1350043_w1" function="walkingarea">
        <lane id=":1350043_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="149.29,240.72 149.40,244.72 152.40,244.64 152.29,240.64 149.29,240.72 149.40,244.72"/>
    </edge>
    <edge id=":1350044_w0" function="walkingarea">
        <lane id=":1350044_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="137.53,280.05 134.53,280.13 153.33,279.63 150.33,279.71"/>
    </edge>
    <edge id=":1350046_0" function="internal">
        <lane id=":1350046_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="92.83,139.88 88.85,139.47"/>
        <lane id=":1350046_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="93.15,136.69 89.17,136.29"/>
    </edge>
    <edge id=":1350046_2" function="internal">
        <lane id=":1350046_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="89.81,129.92 93.79,130.33"/>
        <lane id=":1350046_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="89.49,133.11 93.47,133.51"/>
    </edge>
    <edge id=":1350046_c0" function="crossing" crossingEdges="-1350003#0 1350003#0">
        <lane id=":1350046_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="91.97,128.53 90.67,141.27" outlineShape="93.96,128.73 92.66,141.47 88.68,141.07 92.67,141.47 88.68,141.07 89.98,128.33"/>
    </edge>
    <edge id=":1350046_c1" function="crossing" crossingEdges="1350003#1 -1350003#1">
        <lane id=":1350046_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="90.68,141.27 91.96,128.53" outlineShape="88.69,141.07 89.98,128.23 93.95,128.73 94.26,125.75 90.28,125.35 89.97,128.33 93.95,128.73 92.67,141.47 88.69,141.07 88.39,144.05 92.36,144.45 92.66,141.47"/>
    </edge>
    <edge id=":1350046_w0" function="walkingarea">
        <lane id=":1350046_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="92.67,141.47 88.69,141.07 88.39,144.05 92.36,144.45 92.66,141.47 88.68,141.07"/>
    </edge>
    <edge id=":1350046_w1" function="walkingarea">
        <lane id=":1350046_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="89.98,128.33 93.96,128.73 94.26,125.75 90.28,125.35 89.97,128.33 93.95,128.73"/>
    </edge>
    <edge id=":1350047_0" function="internal">
        <lane id=":1350047_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="61.16,136.68 57.18,136.27"/>
        <lane id=":1350047_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="61.48,133.49 57.50,133.09"/>
    </edge>
    <edge id=":1350047_2" function="internal">
        <lane id=":1350047_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="58.14,126.72 62.12,127.13"/>
        <lane id=":1350047_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="57.82,129.91 61.80,130.31"/>
    </edge>
    <edge id=":1350047_c0" function="crossing" crossingEdges="-1350003#1 1350003#1">
        <lane id=":1350047_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="60.29,125.33 59.01,138.07" outlineShape="62.28,125.53 61.00,138.27 57.02,137.87 56.71,140.85 60.69,141.25 60.99,138.37 57.02,137.87 58.30,125.13 58.31,125.03"/>
    </edge>
    <edge id=":1350047_c1" function="crossing" crossingEdges="1350003#2 -1350003#2">
        <lane id=":1350047_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="59.01,138.07 60.29,125.33" outlineShape="57.02,137.87 58.30,125.13 62.48,123.54 62.58,122.55 58.61,122.15 58.30,125.13 62.28,125.53 58.30,125.13 62.28,125.53 61.00,138.27 57.01,137.97 56.71,140.85 60.69,141.25 61.00,138.27"/>
    </edge>
    <edge id=":1350047_w0" function="walkingarea">
        <lane id=":1350047_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="61.00,138.27 57.02,137.87 56.71,140.85 60.69,141.25 61.00,138.27 57.02,137.87"/>
    </edge>
    <edge id=":1350047_w1" function="walkingarea">
        <lane id=":1350047_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="58.30,125.13 62.28,125.53 62.58,122.55 58.61,122.15 58.30,125.13 62.28,125.53"/>
    </edge>
    <edge id=":1350048_w0" function="walkingarea">
        <lane id=":1350048_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.64,119.30 0.95,116.32 -0.95,135.02 -0.64,132.04"/>
    </edge>
    <edge id=":1350050_0" function="internal">
        <lane id=":1350050_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="148.00,89.24 147.76,93.23"/>
        <lane id=":1350050_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="144.80,89.05 144.57,93.04"/>
    </edge>
    <edge id=":1350050_2" function="internal">
        <lane id=":1350050_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.18,92.66 138.42,88.67"/>
        <lane id=":1350050_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.38,92.85 141.61,88.86"/>
    </edge>
    <edge id=":1350050_c0" function="crossing" crossingEdges="1350004#1 -1350004#1">
        <lane id=":1350050_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="136.70,90.57 149.48,91.33" outlineShape="136.82,88.58 149.70,89.34 149.36,93.32 152.36,93.50 152.59,89.51 149.60,89.33 149.36,93.32 136.58,92.57 136.82,88.58 133.82,88.40 133.59,92.39 136.58,92.57"/>
    </edge>
    <edge id=":1350050_c1" function="crossing" crossingEdges="-1350004#0 1350004#0">
        <lane id=":1350050_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="149.48,91.33 136.70,90.57" outlineShape="149.36,93.32 136.58,92.57 136.82,88.58 136.58,92.57 136.82,88.58 149.60,89.33"/>
    </edge>
    <edge id=":1350050_w0" function="walkingarea">
        <lane id=":1350050_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="149.60,89.33 149.36,93.32 152.36,93.50 152.59,89.51 149.60,89.33 149.36,93.32"/>
    </edge>
    <edge id=":1350050_w1" function="walkingarea">
        <lane id=":1350050_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="136.58,92.57 136.82,88.58 133.82,88.40 133.59,92.39 136.58,92.57 136.82,88.58"/>
    </edge>
    <edge id=":1350051_w0" function="walkingarea">
        <lane id=":1350051_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="154.83,0.38 157.82,0.55 139.06,-0.55 142.05,-0.38"/>
    </edge>

    <edge id="-1350001#0" from="1350038" to="1350000" name="Via roundabout 11 2" priority="11" type="highway.secondary" shape="189.36,140.64 181.34,140.51 175.32,140.41">
        <lane id="-1350001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.65" width="3.00" shape="187.23,148.51 181.21,148.41 178.58,148.37"/>
        <lane id="-1350001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="187.28,145.41 181.26,145.31 178.64,145.27"/>
        <lane id="-1350001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="187.33,142.21 181.31,142.11 178.69,142.07"/>
    </edge>
    <edge id="-1350001#1" from="1350039" to="1350038" name="Via roundabout 11 2" priority="11" type="highway.secondary">
        <lane id="-1350001#1_0" index="0" allow="pedestrian" speed="13.89" length="47.84" width="3.00" shape="239.06,149.35 191.23,148.57"/>
        <lane id="-1350001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.84" shape="239.11,146.25 191.28,145.47"/>
        <lane id="-1350001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.84" shape="239.16,143.05 191.33,142.27"/>
    </edge>
    <edge id="-1350001#2" from="1350040" to="1350039" name="Via roundabout 11 2" priority="11" type="highway.secondary">
        <lane id="-1350001#2_0" index="0" allow="pedestrian" speed="13.89" length="37.46" width="3.00" shape="280.51,150.01 243.06,149.41"/>
        <lane id="-1350001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.46" shape="280.56,146.91 243.11,146.31"/>
        <lane id="-1350001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.46" shape="280.61,143.71 243.16,143.11"/>
    </edge>
    <edge id="-1350002#0" from="1350042" to="1350009" name="Via roundabout 11 3" priority="11" type="highway.secondary" shape="141.51,188.81 141.30,180.82 141.15,174.82">
        <lane id="-1350002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.58" width="3.00" shape="133.56,187.02 133.40,181.02 133.34,178.44"/>
        <lane id="-1350002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" shape="136.66,186.94 136.50,180.94 136.44,178.36"/>
        <lane id="-1350002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" shape="139.86,186.85 139.70,180.86 139.64,178.28"/>
    </edge>
    <edge id="-1350002#1" from="1350043" to="1350042" name="Via roundabout 11 3" priority="11" type="highway.secondary">
        <lane id="-1350002#1_0" index="0" allow="pedestrian" speed="13.89" length="50.10" width="3.00" shape="135.00,241.10 133.67,191.02"/>
        <lane id="-1350002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.10" shape="138.10,241.02 136.76,190.94"/>
        <lane id="-1350002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.10" shape="141.30,240.93 139.96,190.85"/>
    </edge>
    <edge id="-1350002#2" from="1350044" to="1350043" name="Via roundabout 11 3" priority="11" type="highway.secondary">
        <lane id="-1350002#2_0" index="0" allow="pedestrian" speed="13.89" length="35.00" width="3.00" shape="136.03,280.09 135.11,245.10"/>
        <lane id="-1350002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.00" shape="139.13,280.01 138.20,245.02"/>
        <lane id="-1350002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.00" shape="142.33,279.92 141.40,244.93"/>
    </edge>
    <edge id="-1350003#0" from="1350046" to="1350019" name="Via roundabout 11 4" priority="11" type="highway.secondary" shape="91.32,134.90 99.30,135.71 105.30,136.32">
        <lane id="-1350003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.65" width="3.00" shape="94.11,127.24 100.10,127.85 102.71,128.12"/>
        <lane id="-1350003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="93.79,130.33 99.79,130.93 102.40,131.20"/>
        <lane id="-1350003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="93.47,133.51 99.46,134.12 102.08,134.38"/>
    </edge>
    <edge id="-1350003#1" from="1350047" to="1350046" name="Via roundabout 11 4" priority="11" type="highway.secondary">
        <lane id="-1350003#1_0" index="0" allow="pedestrian" speed="13.89" length="27.83" width="3.00" shape="62.43,124.04 90.12,126.84"/>
        <lane id="-1350003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.83" shape="62.12,127.13 89.81,129.92"/>
        <lane id="-1350003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.83" shape="61.80,130.31 89.49,133.11"/>
    </edge>
    <edge id="-1350003#2" from="1350048" to="1350047" name="Via roundabout 11 4" priority="11" type="highway.secondary">
        <lane id="-1350003#2_0" index="0" allow="pedestrian" speed="13.89" length="57.95" width="3.00" shape="0.79,117.81 58.45,123.64"/>
        <lane id="-1350003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.95" shape="0.48,120.89 58.14,126.72"/>
        <lane id="-1350003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.95" shape="0.16,124.08 57.82,129.91"/>
    </edge>
    <edge id="-1350004#0" from="1350050" to="1350028" name="Via roundabout 11 5" priority="11" type="highway.secondary" shape="143.09,90.95 142.62,98.93 142.27,104.91">
        <lane id="-1350004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.58" width="3.00" shape="150.86,93.41 150.51,99.39 150.36,101.97"/>
        <lane id="-1350004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" shape="147.76,93.23 147.41,99.21 147.26,101.79"/>
        <lane id="-1350004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" shape="144.57,93.04 144.22,99.02 144.07,101.60"/>
    </edge>
    <edge id="-1350004#1" from="1350051" to="1350050" name="Via roundabout 11 5" priority="11" type="highway.secondary">
        <lane id="-1350004#1_0" index="0" allow="pedestrian" speed="13.89" length="89.11" width="3.00" shape="156.33,0.46 151.09,89.42"/>
        <lane id="-1350004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.11" shape="153.23,0.28 148.00,89.24"/>
        <lane id="-1350004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.11" shape="150.04,0.09 144.80,89.05"/>
    </edge>
    <edge id="1350000#0" from="1350000" to="1350009" name="Rotatoria Via roundabout 11 1" priority="11" type="highway.secondary" spreadType="center" shape="175.32,140.41 174.72,146.31 173.13,152.03 170.59,157.40 167.18,162.26 162.99,166.48 158.15,169.94 152.79,172.52 147.07,174.16 141.15,174.82">
        <lane id="1350000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.00" shape="175.04,151.12 174.63,152.59 171.98,158.21 168.41,163.29 164.03,167.70 158.97,171.32 153.36,174.02 151.85,174.45"/>
        <lane id="1350000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.00" shape="171.81,150.79 171.63,151.47 169.20,156.59 165.95,161.23 161.95,165.26 157.33,168.56 152.22,171.02 151.49,171.23"/>
    </edge>
    <edge id="1350000#1" from="1350009" to="1350019" name="Rotatoria Via roundabout 11 1" priority="11" type="highway.secondary" spreadType="center" shape="141.15,174.82 135.20,174.48 129.40,173.13 123.92,170.83 118.90,167.64 114.49,163.64 110.82,158.96 108.00,153.74 106.11,148.11 105.20,142.25 105.30,136.32">
        <lane id="1350000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="37.93" shape="130.43,175.01 128.91,174.66 123.18,172.25 117.93,168.92 113.31,164.73 109.48,159.84 106.53,154.38 104.55,148.49 104.32,146.99"/>
        <lane id="1350000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="37.93" shape="130.62,171.77 129.89,171.60 124.66,169.41 119.87,166.36 115.67,162.55 112.16,158.08 109.47,153.10 107.67,147.73 107.56,147.04"/>
    </edge>
    <edge id="1350000#2" from="1350019" to="1350028" name="Rotatoria Via roundabout 11 1" priority="11" type="highway.secondary" spreadType="center" shape="105.30,136.32 106.39,130.48 108.47,124.91 111.46,119.78 115.27,115.23 119.80,111.38 124.92,108.36 130.48,106.22 136.32,105.07 142.27,104.91">
        <lane id="1350000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.01" shape="106.48,125.67 107.02,124.22 110.15,118.86 114.13,114.10 118.87,110.07 124.22,106.91 130.03,104.68 131.57,104.37"/>
        <lane id="1350000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.01" shape="109.67,126.27 109.92,125.60 112.77,120.70 116.41,116.36 120.73,112.69 125.62,109.81 130.93,107.76 131.66,107.62"/>
    </edge>
    <edge id="1350000#3" from="1350028" to="1350000" name="Rotatoria Via roundabout 11 1" priority="11" type="highway.secondary" spreadType="center" shape="142.27,104.91 148.17,105.76 153.84,107.59 159.11,110.35 163.84,113.96 167.89,118.30 171.14,123.28 173.50,128.73 174.91,134.48 175.32,140.41">
        <lane id="1350000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.01" shape="152.96,105.62 154.46,106.11 159.97,109.00 164.92,112.77 169.15,117.31 172.55,122.52 175.02,128.22 175.39,129.70"/>
        <lane id="1350000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.01" shape="152.49,108.84 153.22,109.07 158.25,111.70 162.76,115.15 166.63,119.29 169.73,124.04 171.98,129.24 172.15,129.93"/>
    </edge>
    <edge id="1350001#0" from="1350000" to="1350038" name="Via roundabout 11 2" priority="11" type="highway.secondary" shape="175.32,140.41 181.34,140.51 189.36,140.64">
        <lane id="1350001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.64" width="3.00" shape="178.85,132.57 181.47,132.61 187.49,132.71"/>
        <lane id="1350001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.64" shape="178.80,135.67 181.42,135.71 187.44,135.81"/>
        <lane id="1350001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.64" shape="178.74,138.87 181.37,138.91 187.39,139.01"/>
    </edge>
    <edge id="1350001#1" from="1350038" to="1350039" name="Via roundabout 11 2" priority="11" type="highway.secondary">
        <lane id="1350001#1_0" index="0" allow="pedestrian" speed="13.89" length="47.84" width="3.00" shape="191.49,132.77 239.32,133.55"/>
        <lane id="1350001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.84" shape="191.44,135.87 239.27,136.65"/>
        <lane id="1350001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.84" shape="191.39,139.07 239.22,139.85"/>
    </edge>
    <edge id="1350001#2" from="1350039" to="1350040" name="Via roundabout 11 2" priority="11" type="highway.secondary">
        <lane id="1350001#2_0" index="0" allow="pedestrian" speed="13.89" length="37.46" width="3.00" shape="243.32,133.61 280.77,134.21"/>
        <lane id="1350001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.46" shape="243.27,136.71 280.72,137.31"/>
        <lane id="1350001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.46" shape="243.22,139.91 280.67,140.51"/>
    </edge>
    <edge id="1350002#0" from="1350009" to="1350042" name="Via roundabout 11 3" priority="11" type="highway.secondary" shape="141.15,174.82 141.30,180.82 141.51,188.81">
        <lane id="1350002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.57" width="3.00" shape="149.13,178.04 149.20,180.62 149.35,186.60"/>
        <lane id="1350002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.57" shape="146.03,178.12 146.10,180.70 146.26,186.68"/>
        <lane id="1350002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.57" shape="142.83,178.20 142.90,180.78 143.06,186.77"/>
    </edge>
    <edge id="1350002#1" from="1350042" to="1350043" name="Via roundabout 11 3" priority="11" type="highway.secondary">
        <lane id="1350002#1_0" index="0" allow="pedestrian" speed="13.89" length="50.10" width="3.00" shape="149.46,190.60 150.79,240.68"/>
        <lane id="1350002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.10" shape="146.36,190.68 147.70,240.76"/>
        <lane id="1350002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.10" shape="143.16,190.77 144.50,240.85"/>
    </edge>
    <edge id="1350002#2" from="1350043" to="1350044" name="Via roundabout 11 3" priority="11" type="highway.secondary">
        <lane id="1350002#2_0" index="0" allow="pedestrian" speed="13.89" length="35.00" width="3.00" shape="150.90,244.68 151.83,279.67"/>
        <lane id="1350002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.00" shape="147.80,244.76 148.73,279.75"/>
        <lane id="1350002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.00" shape="144.60,244.85 145.53,279.84"/>
    </edge>
    <edge id="1350003#0" from="1350019" to="1350046" name="Via roundabout 11 4" priority="11" type="highway.secondary" shape="105.30,136.32 99.30,135.71 91.32,134.90">
        <lane id="1350003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.65" width="3.00" shape="101.12,143.84 98.50,143.57 92.51,142.96"/>
        <lane id="1350003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="101.43,140.75 98.81,140.49 92.83,139.88"/>
        <lane id="1350003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="101.75,137.57 99.14,137.30 93.15,136.69"/>
    </edge>
    <edge id="1350003#1" from="1350046" to="1350047" name="Via roundabout 11 4" priority="11" type="highway.secondary">
        <lane id="1350003#1_0" index="0" allow="pedestrian" speed="13.89" length="27.83" width="3.00" shape="88.54,142.56 60.85,139.76"/>
        <lane id="1350003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.83" shape="88.85,139.47 61.16,136.68"/>
        <lane id="1350003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.83" shape="89.17,136.29 61.48,133.49"/>
    </edge>
    <edge id="1350003#2" from="1350047" to="1350048" name="Via roundabout 11 4" priority="11" type="highway.secondary">
        <lane id="1350003#2_0" index="0" allow="pedestrian" speed="13.89" length="57.95" width="3.00" shape="56.87,139.36 -0.79,133.53"/>
        <lane id="1350003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.95" shape="57.18,136.27 -0.48,130.45"/>
        <lane id="1350003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.95" shape="57.50,133.09 -0.16,127.26"/>
    </edge>
    <edge id="1350004#0" from="1350028" to="1350050" name="Via roundabout 11 5" priority="11" type="highway.secondary" shape="142.27,104.91 142.62,98.93 143.09,90.95">
        <lane id="1350004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.58" width="3.00" shape="134.58,101.05 134.73,98.47 135.09,92.48"/>
        <lane id="1350004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" shape="137.68,101.23 137.83,98.65 138.18,92.66"/>
        <lane id="1350004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" shape="140.87,101.42 141.02,98.84 141.38,92.85"/>
    </edge>
    <edge id="1350004#1" from="1350050" to="1350051" name="Via roundabout 11 5" priority="11" type="highway.secondary">
        <lane id="1350004#1_0" index="0" allow="pedestrian" speed="13.89" length="89.11" width="3.00" shape="135.32,88.49 140.55,-0.46"/>
        <lane id="1350004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.11" shape="138.42,88.67 143.65,-0.28"/>
        <lane id="1350004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.11" shape="141.61,88.86 146.84,-0.09"/>
    </edge>

    <junction id="1350000" type="priority" x="175.32" y="140.41" incLanes="-1350001#0_0 -1350001#0_1 -1350001#0_2 1350000#3_0 1350000#3_1 :1350000_w1_0" intLanes=":1350000_0_0 :1350000_0_1 :1350000_2_0 :1350000_2_1 :1350000_4_0 :1350000_4_1 :1350000_c0_0" shape="178.56,149.87 178.87,131.07 177.99,130.89 177.65,130.68 177.37,130.40 177.16,130.03 177.00,129.59 170.53,130.04 171.55,134.35 172.14,137.62 172.32,140.36 172.05,143.10 171.35,146.35 170.20,150.62 176.66,151.29 177.05,150.49 177.33,150.21 177.68,150.01 178.09,149.90">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1350009" type="priority" x="141.15" y="174.82" incLanes="-1350002#0_0 -1350002#0_1 -1350002#0_2 1350000#0_0 1350000#0_1 :1350009_w1_0" intLanes=":1350009_0_0 :1350009_0_1 :1350009_2_0 :1350009_2_1 :1350009_4_0 :1350009_4_1 :1350009_c0_0" shape="131.84,178.47 150.63,178.00 150.77,177.11 150.96,176.76 151.24,176.46 151.60,176.23 152.04,176.07 151.31,169.62 147.04,170.80 143.80,171.53 141.06,171.82 138.32,171.68 135.04,171.12 130.72,170.15 130.34,176.63 131.16,176.99 131.45,177.26 131.66,177.60 131.79,178.01">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1350019" type="priority" x="105.30" y="136.32" incLanes="-1350003#0_0 -1350003#0_1 -1350003#0_2 1350000#1_0 1350000#1_1 :1350019_w1_0" intLanes=":1350019_0_0 :1350019_0_1 :1350019_2_0 :1350019_2_1 :1350019_4_0 :1350019_4_1 :1350019_c0_0" shape="111.27,126.57 104.88,125.37 104.42,126.13 104.12,126.39 103.75,126.55 103.34,126.63 102.87,126.62 100.96,145.33 101.82,145.58 102.15,145.81 102.40,146.12 102.58,146.51 102.69,146.96 109.19,147.06 108.54,142.68 108.22,139.37 108.28,136.62 108.77,133.91 109.75,130.73">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1350028" type="priority" x="142.27" y="104.91" incLanes="-1350004#0_0 -1350004#0_1 -1350004#0_2 1350000#2_0 1350000#2_1 :1350028_w1_0" intLanes=":1350028_0_0 :1350028_0_1 :1350028_2_0 :1350028_2_1 :1350028_4_0 :1350028_4_1 :1350028_c0_0" shape="152.26,110.44 153.19,104.02 152.41,103.60 152.14,103.30 151.96,102.94 151.87,102.53 151.85,102.06 133.08,100.96 132.87,101.83 132.65,102.16 132.35,102.42 131.98,102.62 131.53,102.75 131.71,109.24 136.06,108.42 139.35,107.97 142.10,107.91 144.82,108.28 148.04,109.12">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1350038" type="priority" x="189.36" y="140.64" incLanes="-1350001#1_0 -1350001#1_1 -1350001#1_2 1350001#0_0 1350001#0_1 1350001#0_2 :1350038_w1_0 :1350038_w0_0" intLanes=":1350038_0_0 :1350038_0_1 :1350038_2_0 :1350038_2_1 :1350038_c0_0 :1350038_c1_0" shape="191.21,150.07 191.51,131.27 187.51,131.21 187.21,150.01">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350039" type="priority" x="241.19" y="141.48" incLanes="-1350001#2_0 -1350001#2_1 -1350001#2_2 1350001#1_0 1350001#1_1 1350001#1_2 :1350039_w1_0 :1350039_w0_0" intLanes=":1350039_0_0 :1350039_0_1 :1350039_2_0 :1350039_2_1 :1350039_c0_0 :1350039_c1_0" shape="243.04,150.91 243.34,132.11 239.34,132.05 239.04,150.85">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350040" type="dead_end" x="280.64" y="142.11" incLanes="1350001#2_0 1350001#2_1 1350001#2_2" intLanes="" shape="280.64,142.11 280.79,132.71 280.64,142.11"/>
    <junction id="1350042" type="priority" x="141.51" y="188.81" incLanes="-1350002#1_0 -1350002#1_1 -1350002#1_2 1350002#0_0 1350002#0_1 1350002#0_2 :1350042_w1_0 :1350042_w0_0" intLanes=":1350042_0_0 :1350042_0_1 :1350042_2_0 :1350042_2_1 :1350042_c0_0 :1350042_c1_0" shape="132.17,191.06 150.96,190.56 150.85,186.56 132.06,187.06">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350043" type="priority" x="142.95" y="242.89" incLanes="-1350002#2_0 -1350002#2_1 -1350002#2_2 1350002#1_0 1350002#1_1 1350002#1_2 :1350043_w1_0 :1350043_w0_0" intLanes=":1350043_0_0 :1350043_0_1 :1350043_2_0 :1350043_2_1 :1350043_c0_0 :1350043_c1_0" shape="133.61,245.14 152.40,244.64 152.29,240.64 133.50,241.14">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350044" type="dead_end" x="143.93" y="279.88" incLanes="1350002#2_0 1350002#2_1 1350002#2_2" intLanes="" shape="143.93,279.88 153.33,279.63 143.93,279.88"/>
    <junction id="1350046" type="priority" x="91.32" y="134.90" incLanes="1350003#0_0 1350003#0_1 1350003#0_2 -1350003#1_0 -1350003#1_1 -1350003#1_2 :1350046_w1_0 :1350046_w0_0" intLanes=":1350046_0_0 :1350046_0_1 :1350046_2_0 :1350046_2_1 :1350046_c0_0 :1350046_c1_0" shape="92.36,144.45 94.26,125.75 90.28,125.35 88.39,144.05">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350047" type="priority" x="59.65" y="131.70" incLanes="1350003#1_0 1350003#1_1 1350003#1_2 -1350003#2_0 -1350003#2_1 -1350003#2_2 :1350047_w1_0 :1350047_w0_0" intLanes=":1350047_0_0 :1350047_0_1 :1350047_2_0 :1350047_2_1 :1350047_c0_0 :1350047_c1_0" shape="60.69,141.25 62.58,122.55 58.61,122.15 56.71,140.85">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350048" type="dead_end" x="0.00" y="125.67" incLanes="1350003#2_0 1350003#2_1 1350003#2_2" intLanes="" shape="0.00,125.67 -0.95,135.02 0.00,125.67"/>
    <junction id="1350050" type="priority" x="143.09" y="90.95" incLanes="-1350004#1_0 -1350004#1_1 -1350004#1_2 1350004#0_0 1350004#0_1 1350004#0_2 :1350050_w1_0 :1350050_w0_0" intLanes=":1350050_0_0 :1350050_0_1 :1350050_2_0 :1350050_2_1 :1350050_c0_0 :1350050_c1_0" shape="152.59,89.51 133.82,88.40 133.59,92.39 152.36,93.50">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1350051" type="dead_end" x="148.44" y="0.00" incLanes="1350004#1_0 1350004#1_1 1350004#1_2" intLanes="" shape="148.44,0.00 139.06,-0.55 148.44,0.00"/>

    <connection from="-1350001#0" to="1350000#0" fromLane="1" toLane="0" via=":1350000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350001#0" to="1350000#0" fromLane="2" toLane="1" via=":1350000_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350001#1" to="-1350001#0" fromLane="1" toLane="1" via=":1350038_0_0" dir="s" state="M"/>
    <connection from="-1350001#1" to="-1350001#0" fromLane="2" toLane="2" via=":1350038_0_1" dir="s" state="M"/>
    <connection from="-1350001#2" to="-1350001#1" fromLane="1" toLane="1" via=":1350039_0_0" dir="s" state="M"/>
    <connection from="-1350001#2" to="-1350001#1" fromLane="2" toLane="2" via=":1350039_0_1" dir="s" state="M"/>
    <connection from="-1350002#0" to="1350000#1" fromLane="1" toLane="0" via=":1350009_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350002#0" to="1350000#1" fromLane="2" toLane="1" via=":1350009_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350002#1" to="-1350002#0" fromLane="1" toLane="1" via=":1350042_0_0" dir="s" state="M"/>
    <connection from="-1350002#1" to="-1350002#0" fromLane="2" toLane="2" via=":1350042_0_1" dir="s" state="M"/>
    <connection from="-1350002#2" to="-1350002#1" fromLane="1" toLane="1" via=":1350043_0_0" dir="s" state="M"/>
    <connection from="-1350002#2" to="-1350002#1" fromLane="2" toLane="2" via=":1350043_0_1" dir="s" state="M"/>
    <connection from="-1350003#0" to="1350000#2" fromLane="1" toLane="0" via=":1350019_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350003#0" to="1350000#2" fromLane="2" toLane="1" via=":1350019_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350003#1" to="-1350003#0" fromLane="1" toLane="1" via=":1350046_2_0" dir="s" state="M"/>
    <connection from="-1350003#1" to="-1350003#0" fromLane="2" toLane="2" via=":1350046_2_1" dir="s" state="M"/>
    <connection from="-1350003#2" to="-1350003#1" fromLane="1" toLane="1" via=":1350047_2_0" dir="s" state="M"/>
    <connection from="-1350003#2" to="-1350003#1" fromLane="2" toLane="2" via=":1350047_2_1" dir="s" state="M"/>
    <connection from="-1350004#0" to="1350000#3" fromLane="1" toLane="0" via=":1350028_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350004#0" to="1350000#3" fromLane="2" toLane="1" via=":1350028_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1350004#1" to="-1350004#0" fromLane="1" toLane="1" via=":1350050_0_0" dir="s" state="M"/>
    <connection from="-1350004#1" to="-1350004#0" fromLane="2" toLane="2" via=":1350050_0_1" dir="s" state="M"/>
    <connection from="1350000#0" to="1350002#0" fromLane="0" toLane="1" via=":1350009_2_0" dir="r" state="m"/>
    <connection from="1350000#0" to="1350002#0" fromLane="0" toLane="2" via=":1350009_2_1" dir="r" state="m"/>
    <connection from="1350000#0" to="1350000#1" fromLane="0" toLane="0" via=":1350009_4_0" dir="s" state="M"/>
    <connection from="1350000#0" to="1350000#1" fromLane="1" toLane="1" via=":1350009_4_1" dir="s" state="M"/>
    <connection from="1350000#1" to="1350003#0" fromLane="0" toLane="1" via=":1350019_2_0" dir="r" state="m"/>
    <connection from="1350000#1" to="1350003#0" fromLane="0" toLane="2" via=":1350019_2_1" dir="r" state="m"/>
    <connection from="1350000#1" to="1350000#2" fromLane="0" toLane="0" via=":1350019_4_0" dir="s" state="M"/>
    <connection from="1350000#1" to="1350000#2" fromLane="1" toLane="1" via=":1350019_4_1" dir="s" state="M"/>
    <connection from="1350000#2" to="1350004#0" fromLane="0" toLane="1" via=":1350028_2_0" dir="r" state="m"/>
    <connection from="1350000#2" to="1350004#0" fromLane="0" toLane="2" via=":1350028_2_1" dir="r" state="m"/>
    <connection from="1350000#2" to="1350000#3" fromLane="0" toLane="0" via=":1350028_4_0" dir="s" state="M"/>
    <connection from="1350000#2" to="1350000#3" fromLane="1" toLane="1" via=":1350028_4_1" dir="s" state="M"/>
    <connection from="1350000#3" to="1350001#0" fromLane="0" toLane="1" via=":1350000_2_0" dir="r" state="m"/>
    <connection from="1350000#3" to="1350001#0" fromLane="0" toLane="2" via=":1350000_2_1" dir="r" state="m"/>
    <connection from="1350000#3" to="1350000#0" fromLane="0" toLane="0" via=":1350000_4_0" dir="s" state="M"/>
    <connection from="1350000#3" to="1350000#0" fromLane="1" toLane="1" via=":1350000_4_1" dir="s" state="M"/>
    <connection from="1350001#0" to="1350001#1" fromLane="1" toLane="1" via=":1350038_2_0" dir="s" state="M"/>
    <connection from="1350001#0" to="1350001#1" fromLane="2" toLane="2" via=":1350038_2_1" dir="s" state="M"/>
    <connection from="1350001#1" to="1350001#2" fromLane="1" toLane="1" via=":1350039_2_0" dir="s" state="M"/>
    <connection from="1350001#1" to="1350001#2" fromLane="2" toLane="2" via=":1350039_2_1" dir="s" state="M"/>
    <connection from="1350002#0" to="1350002#1" fromLane="1" toLane="1" via=":1350042_2_0" dir="s" state="M"/>
    <connection from="1350002#0" to="1350002#1" fromLane="2" toLane="2" via=":1350042_2_1" dir="s" state="M"/>
    <connection from="1350002#1" to="1350002#2" fromLane="1" toLane="1" via=":1350043_2_0" dir="s" state="M"/>
    <connection from="1350002#1" to="1350002#2" fromLane="2" toLane="2" via=":1350043_2_1" dir="s" state="M"/>
    <connection from="1350003#0" to="1350003#1" fromLane="1" toLane="1" via=":1350046_0_0" dir="s" state="M"/>
    <connection from="1350003#0" to="1350003#1" fromLane="2" toLane="2" via=":1350046_0_1" dir="s" state="M"/>
    <connection from="1350003#1" to="1350003#2" fromLane="1" toLane="1" via=":1350047_0_0" dir="s" state="M"/>
    <connection from="1350003#1" to="1350003#2" fromLane="2" toLane="2" via=":1350047_0_1" dir="s" state="M"/>
    <connection from="1350004#0" to="1350004#1" fromLane="1" toLane="1" via=":1350050_2_0" dir="s" state="M"/>
    <connection from="1350004#0" to="1350004#1" fromLane="2" toLane="2" via=":1350050_2_1" dir="s" state="M"/>

    <connection from=":1350000_0" to="1350000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1350000_0" to="1350000#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1350000_2" to="1350001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1350000_2" to="1350001#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1350000_4" to="1350000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350000_4" to="1350000#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1350009_0" to="1350000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1350009_0" to="1350000#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1350009_2" to="1350002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1350009_2" to="1350002#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1350009_4" to="1350000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350009_4" to="1350000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1350019_0" to="1350000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1350019_0" to="1350000#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1350019_2" to="1350003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1350019_2" to="1350003#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1350019_4" to="1350000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350019_4" to="1350000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1350028_0" to="1350000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1350028_0" to="1350000#3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1350028_2" to="1350004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1350028_2" to="1350004#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1350028_4" to="1350000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350028_4" to="1350000#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1350038_0" to="-1350001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350038_0" to="-1350001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350038_2" to="1350001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350038_2" to="1350001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350039_0" to="-1350001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350039_0" to="-1350001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350039_2" to="1350001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350039_2" to="1350001#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350042_0" to="-1350002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350042_0" to="-1350002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350042_2" to="1350002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350042_2" to="1350002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350043_0" to="-1350002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350043_0" to="-1350002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350043_2" to="1350002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350043_2" to="1350002#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350046_0" to="1350003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350046_0" to="1350003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350046_2" to="-1350003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350046_2" to="-1350003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350047_0" to="1350003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350047_0" to="1350003#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350047_2" to="-1350003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350047_2" to="-1350003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350050_0" to="-1350004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350050_0" to="-1350004#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1350050_2" to="1350004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1350050_2" to="1350004#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1350000_c0" to=":1350000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350001#0" to=":1350000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350000_w1" to=":1350000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350000_w1" to="1350001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350009_c0" to=":1350009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350002#0" to=":1350009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350009_w1" to=":1350009_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350009_w1" to="1350002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350019_c0" to=":1350019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350003#0" to=":1350019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350019_w1" to=":1350019_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350019_w1" to="1350003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350028_c0" to=":1350028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350004#0" to=":1350028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350028_w1" to=":1350028_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350028_w1" to="1350004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350038_c0" to=":1350038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350038_c1" to=":1350038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350038_w0" to=":1350038_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350038_w0" to="-1350001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350001#1" to=":1350038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350038_w1" to=":1350038_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350038_w1" to="1350001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350001#0" to=":1350038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350039_c0" to=":1350039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350039_c1" to=":1350039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350039_w0" to=":1350039_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350039_w0" to="-1350001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350001#2" to=":1350039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350039_w1" to=":1350039_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350039_w1" to="1350001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350001#1" to=":1350039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350040_w0" to="-1350001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350001#2" to=":1350040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350042_c0" to=":1350042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350042_c1" to=":1350042_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350042_w0" to=":1350042_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350042_w0" to="-1350002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350002#1" to=":1350042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350042_w1" to=":1350042_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350042_w1" to="1350002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350002#0" to=":1350042_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350043_c0" to=":1350043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350043_c1" to=":1350043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350043_w0" to=":1350043_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350043_w0" to="-1350002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350002#2" to=":1350043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350043_w1" to=":1350043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350043_w1" to="1350002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350002#1" to=":1350043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350044_w0" to="-1350002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350002#2" to=":1350044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350046_c0" to=":1350046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350046_c1" to=":1350046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350046_w0" to=":1350046_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350046_w0" to="1350003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350003#0" to=":1350046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350046_w1" to=":1350046_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350046_w1" to="-1350003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350003#1" to=":1350046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350047_c0" to=":1350047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350047_c1" to=":1350047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350047_w0" to=":1350047_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350047_w0" to="1350003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350003#1" to=":1350047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350047_w1" to=":1350047_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350047_w1" to="-1350003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350003#2" to=":1350047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350048_w0" to="-1350003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350003#2" to=":1350048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350050_c0" to=":1350050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350050_c1" to=":1350050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350050_w0" to=":1350050_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350050_w0" to="-1350004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1350004#1" to=":1350050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350050_w1" to=":1350050_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1350050_w1" to="1350004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350004#0" to=":1350050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1350051_w0" to="-1350004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1350004#1" to=":1350051_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1350000 1350009 1350019 1350028" edges="1350000#0 1350000#1 1350000#2 1350000#3"/>

</net>
