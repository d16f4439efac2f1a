#!/bin/bash
# Replace idle_side_by_side.sh's whole paper.yaml run (~90 min here) by seeds 1-2 (projected, as the issue allows).
while ! grep -q "jscale_j2 wall" /work/sbs/idle_side_by_side.log; do sleep 2; done
while true; do
  pid=$(pgrep -f "compare --config /work/sbs/new/data/experiments/paper.yaml") && break
  sleep 1
done
sleep 2
kids=$(pgrep -P $pid)
kill -TERM $pid $kids
sleep 2
pkill -TERM -f "/work/sbs/out/paper/configs" 
while [ ! -e /work/sbs/DONE ]; do sleep 1; done
sleep 2
pgrep -fl "skillseq" | grep -v wtconfirm
bash /work/sbs/paper12.sh > /work/sbs/paper12.log 2>&1
echo done > /work/sbs/DONE12
