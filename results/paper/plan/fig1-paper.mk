# The shard plan of fig1, written by tools/shard-plan.sh from its calibration data/calibration/fig1.json
# (transient 0.397 CPU s; then 30.12 collisions per t0, 4.736e+06 collisions per CPU second).
PLAN_REPLICAS_fig1 := 4
PLAN_DURATION_fig1 := 12500000
PLAN_FLAGS_fig1_0 := 
PLAN_CPU_fig1_0 := 320
#shard fig1 0 0 4 319.596
PLAN_SHARDS_fig1 := 0
#run fig1 4 1.25e+07 1 319.596
