#!/bin/sh
# Builds data/networks/monaco/ from the MoST (Monaco SUMO Traffic) scenario's road network with its
# elevation, with SUMO's own tools (netconvert, randomTrips.py; SUMO 1.28 from the eclipse-sumo wheel).
# Run from the repository root:
#     sh data/networks/monaco/make_monaco.sh PATH/TO/network.osm
# where network.osm is tools/data/network.osm of the MoST repository (lcodeca/MoSTScenario on GitHub,
# commit b29b2f65f1096a9c69a601ec62a724815cb4a43f; GPL-3.0, from OpenStreetMap data, ODbL 1.0); its
# SHA-256 is checked.  data/networks/README.md says what and why.
set -eu
OSM=$(realpath "${1:?usage: sh data/networks/monaco/make_monaco.sh PATH/TO/MoSTScenario/tools/data/network.osm}")
echo "0752eabd75f958731028ddc0aa779489a13e8fbfdc166999c4d955a8f538e115  $OSM" | sha256sum -c --quiet
PY=$(pwd)/.venv/bin/python
S=$($PY -c "import sumo; print(sumo.SUMO_HOME)")
B=$S/bin
export SUMO_HOME=$S
D=$(pwd)/data/networks/monaco
T=$(mktemp -d)
cp "$OSM" "$T/most.osm"
cd "$T"
# 1. The whole MoST road network for cars, with the options of MoST's own netconvert configuration
#    (tools/most.netcfg: joined and guessed signals, ramps, roundabouts, joined junctions, limited turn
#    speeds, z from the OSM nodes' ele tags) except three: SUMO's own road typemaps instead of MoST's
#    copies, the car network alone (no sidewalks, crossings, bicycle or rail lanes), and fixed-time
#    signals: --tls.default-type static where MoST asks for actuated ones (the same guessed phases,
#    each with its fixed duration instead of an actuated min/max).
$B/netconvert --osm-files most.osm \
    --type-files "$S/data/typemap/osmNetconvert.typ.xml,$S/data/typemap/osmNetconvertUrbanDe.typ.xml" \
    --keep-edges.by-vclass passenger --osm.elevation true \
    --tls.join true --tls.guess-signals true --tls.default-type static \
    --ramps.guess true --geometry.remove true --roundabouts.guess true --junctions.join true \
    --junctions.limit-turn-speed 1 --no-turnarounds.except-deadend true \
    --no-warnings true --output-file most.net.xml >/dev/null 2>&1
# 2. A 1.0 km x 1.25 km cut around the eco route (from the port, Boulevard Albert 1er, up to the
#    plateau, four signals), network coordinates [m]; the shapes keep their z; the largest connected
#    part only
$B/netconvert --sumo-net-file most.net.xml --keep-edges.in-boundary 4450,1400,5450,2650 \
    --keep-edges.components 1 --no-warnings true --output-file monaco.net.xml >/dev/null 2>&1
# 3. Demand as make_networks.sh makes it, at half its rate (720 trips per hour): the cut's streets
#    have one lane per direction
r=$(mktemp --suffix .rou.xml)
$PY "$S/tools/randomTrips.py" -n monaco.net.xml -o monaco.rou.xml -r "$r" --period 5 --seed 1 \
    --begin 0 --end 3600 --fringe-factor 10 --min-distance 300 >/dev/null 2>&1
rm -f "$r"
mv monaco.net.xml monaco.rou.xml "$D/"
cd - >/dev/null
rm -r "$T"
