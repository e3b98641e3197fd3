#!/bin/sh
# Builds the three example networks of `hevptm corridor --net` and their demand with SUMO's own
# generators (netgenerate, randomTrips.py; SUMO 1.28 from the eclipse-sumo wheel).  Run from the
# repository root: sh data/networks/make_networks.sh  (README.md of this folder: what and why).
set -eu
S=$(.venv/bin/python -c "import sumo; print(sumo.SUMO_HOME)")
B=$S/bin
export SUMO_HOME=$S
D=data/networks
PY=.venv/bin/python
# random trips over the whole network, 1440 per hour, seeded; randomTrips checks every trip with duarouter
# (its default --validate) and replaces those without a route (extra options: $3...)
# (duarouter's routes go to a temporary file: randomTrips writes them to ./routes.rou.xml otherwise)
trips() {
    net=$1; out=$2; shift 2
    r=$(mktemp --suffix .rou.xml)
    $PY "$S/tools/randomTrips.py" -n "$net" -o "$out" -r "$r" --period 2.5 --seed 1 --begin 0 --end 3600 \
        --fringe-factor 10 --min-distance 300 "$@" >/dev/null 2>&1
    rm -f "$r"
}

# grid: 4 x 3 junctions 400 m apart, 250-m approaches on the fringe, 2 lanes, 50 km/h, signals guessed
mkdir -p $D/grid
$B/netgenerate --grid --grid.x-number 4 --grid.y-number 3 --grid.length 400 --grid.attach-length 250 \
    --default.lanenumber 2 --default.speed 13.89 --tls.guess true --no-turnarounds true \
    --output-file $D/grid/grid.net.xml >/dev/null
trips $D/grid/grid.net.xml $D/grid/grid.rou.xml

# spider: 5 arms, 3 circles 200 m apart, 2 lanes, 50 km/h, every junction signalized (guessed)
mkdir -p $D/spider
$B/netgenerate --spider --spider.arm-number 5 --spider.circle-number 3 --spider.space-radius 200 \
    --default.lanenumber 2 --default.speed 13.89 --tls.guess true --no-turnarounds true --seed 42 \
    --output-file $D/spider/spider.net.xml >/dev/null 2>&1
trips $D/spider/spider.net.xml $D/spider/spider.rou.xml

# hilly: netgenerate's random network (seed 7), every junction signalized, then an elevation
# z = 12 sin(2 pi x / 1200 m) + 6 cos(2 pi y / 900 m) [m] given to its nodes and the network rebuilt
mkdir -p $D/hilly
T=$(mktemp -d)
$B/netgenerate --rand --rand.iterations 40 --rand.min-distance 150 --rand.max-distance 400 --rand.min-angle 60 \
    --default.lanenumber 2 --default.speed 13.89 --tls.guess true --tls.guess.threshold 0 --no-turnarounds true \
    --seed 7 --output-file $T/flat.net.xml >/dev/null
$B/netconvert --sumo-net-file $T/flat.net.xml --plain-output-prefix $T/p >/dev/null
$PY - "$T" <<'PYEOF'
import math, sys, xml.etree.ElementTree as ET
tree = ET.parse(f"{sys.argv[1]}/p.nod.xml")
for n in tree.getroot().iter("node"):
    x, y = float(n.get("x")), float(n.get("y"))
    n.set("z", f"{12 * math.sin(2 * math.pi * x / 1200) + 6 * math.cos(2 * math.pi * y / 900):.2f}")
tree.write(f"{sys.argv[1]}/pz.nod.xml")
PYEOF
$B/netconvert -n $T/pz.nod.xml -e $T/p.edg.xml -x $T/p.con.xml -i $T/p.tll.xml --no-turnarounds true \
    --no-warnings true --output-file $D/hilly/hilly.net.xml >/dev/null
trips $D/hilly/hilly.net.xml $D/hilly/hilly.rou.xml
rm -r "$T"
