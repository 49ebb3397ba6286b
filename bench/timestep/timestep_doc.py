#!/usr/bin/python3
"""Paste the tables of bench/timestep/stability_map.py and bench/timestep/accuracy_table.py (from their stored
runs in BUILD, default build) into doc/timestep.md, between its <!-- map-table --> and
<!-- acc-table --> markers; both scripts also redraw their figures in doc/.

    /usr/bin/python3 bench/timestep/timestep_doc.py [BUILD]
"""
import os
import re
import subprocess
import sys
top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the repository
def run(args):
    return subprocess.run(['/usr/bin/python3']+args, capture_output=True, text=True, cwd=top).stdout
build = sys.argv[1] if len(sys.argv) > 1 else 'build'
m=run(['bench/timestep/stability_map.py',build,'--table-only'])
m='\n'.join(l for l in m.splitlines() if l.startswith('|'))
a=run(['bench/timestep/accuracy_table.py',build])
a='\n'.join(l for l in a.splitlines() if l.startswith('|') or l.startswith('(') or l=='')
a=re.sub(r'\n{3,}','\n\n',a).strip()
p=top+'/doc/timestep.md'; s=open(p).read()
s=re.sub(r'<!-- map-table -->.*?<!-- /map-table -->', '<!-- map-table -->\n'+m+'\n<!-- /map-table -->', s, flags=re.S)
s=re.sub(r'<!-- acc-table -->.*?<!-- /acc-table -->', '<!-- acc-table -->\n'+a+'\n<!-- /acc-table -->', s, flags=re.S)
open(p,'w').write(s)
