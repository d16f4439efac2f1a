import json,sys
names=sys.argv[1:]
worst={}
for s in ['pull','grasp','push','put']:
    base=None
    for n in names:
        c=json.load(open(f'/work/tol/{n}-{s}.json'))['curve']
        r=[round(x['success_rate'],2) for x in c]
        if base is None: base=r
        d=max(abs(a-b) for a,b in zip(r,base))
        worst[n]=max(worst.get(n,0),d)
        print(f"{s:6}{n:6}", ' '.join(f'{x:.2f}' for x in r), f' maxdiff {d:.2f}')
print('distances', [x['distance'] for x in c]); print('worst', worst)
