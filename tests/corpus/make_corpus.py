#!/usr/bin/env python3
"""Regenerate the bad-input corpus (tests/corpus/*). Run from the repository root:
    python3 tests/corpus/make_corpus.py
Each text file starts with a one-line comment naming the case; the command to run and the
substrings the error must contain are in tests/corpus/EXPECTATIONS.toml (binary files cannot
carry a comment)."""
import hashlib, os, random, struct

ROOT = os.path.dirname(os.path.abspath(__file__))

BASE = '''name = "corpus-base"
[survey]
stations = [
    [0.0, 0.0, 0.0],
    [500.0, 0.0, 0.0],
    [1000.0, 60.0, 0.0],
    [1500.0, 90.0, 0.0],
    [2000.0, 90.0, 0.0],
]

[wellbore]
open_hole_diameter = "8.5 in"

[[string]]
kind = "bit"
length = 0.3
od = "8.5 in"
id = "2 in"

[[string]]
kind = "hwdp"
length = 100.0
od = "5 in"
id = "3 in"

[[string]]
kind = "hot"
length = 4.0
od = "6.75 in"
id = "2.25 in"

[[string]]
kind = "dp"
length = "rest"
od = "5 in"
id = "4.276 in"

[fluid]
mud_density = 1200

[operation]
bit_md = 1800.0
wob = "40 kN"
rop = "12 m/h"

[hot]
amplitude = "20 kN"
frequency = 16
placement = 100.3
'''

CSV_SCENARIO = BASE.replace('''stations = [
    [0.0, 0.0, 0.0],
    [500.0, 0.0, 0.0],
    [1000.0, 60.0, 0.0],
    [1500.0, 90.0, 0.0],
    [2000.0, 90.0, 0.0],
]''', 'csv = "{csv}"')


def write(rel, text, comment):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w', encoding='utf-8', newline='') as f:
        f.write(f'# {comment}\n' + text if comment else text)


def sub(old, new, text=BASE):
    assert old in text, old
    return text.replace(old, new, 1)


def scenario(name, text, comment):
    write(f'scenario/{name}.toml', text, comment)


# --- scenario TOML -------------------------------------------------------------------------
scenario('valid', BASE, 'control: a valid scenario (static must succeed)')
write('scenario/empty.toml', '', None)
scenario('comments-only', '\n# nothing here\n', 'no tables at all')
scenario('truncated', BASE[:BASE.index('[1000.0, 60')+9], 'file cut inside the survey array')
scenario('truncated-table', BASE[:BASE.index('[hot]')+3], 'file cut inside a table header')
scenario('wrong-type-number', sub('[hot]\n', '[friction]\ncoulomb_mu = "high"\n\n[hot]\n'), 'a string where a number is expected')
scenario('wrong-type-quantity', sub('wob = "40 kN"', 'wob = "heavy"'), 'a string that is not a quantity')
scenario('wrong-type-bool', sub('wob = "40 kN"', 'wob = true'), 'a boolean where a quantity is expected')
scenario('wrong-type-table', sub('mud_density = 1200', 'mud_density = { value = 1200 }'), 'an inline table where a quantity is expected')
scenario('wrong-unit', sub('wob = "40 kN"', 'wob = "40 kg"'), 'a mass unit for a force')
scenario('unknown-key', sub('wob = "40 kN"', 'wob = "40 kN"\nwobb = "40 kN"'), 'misspelt key in [operation]')
scenario('unknown-table', BASE + '\n[optimise]\nseed = 1\n', 'misspelt table')
scenario('duplicate-key', sub('wob = "40 kN"', 'wob = "40 kN"\nwob = "50 kN"'), 'key given twice')
scenario('missing-table', BASE[:BASE.index('[hot]')], 'no [hot] table')
scenario('huge-1e308', sub('bit_md = 1800.0', 'bit_md = 1e308'), 'bit depth 1e308 m')
scenario('huge-1e400', sub('mud_density = 1200', 'mud_density = 1e400'), 'a float literal that overflows to infinity')
scenario('huge-survey-md', sub('[2000.0, 90.0, 0.0],', '[2000.0, 90.0, 0.0],\n    [1e300, 90.0, 0.0],', sub('bit_md = 1800.0', 'bit_md = 1e299')), 'a survey and bit depth of 1e299 m (a mesh of 1e298 elements)')
scenario('huge-integer', BASE + '\n[optimize]\nseed = 99999999999999999999999\n', 'an integer beyond 64 bits')
scenario('tiny-element', BASE + '\n[dynamics]\nelement_length = 1e-300\n', 'element length 1e-300 m (an impossible mesh)')
scenario('huge-duration', BASE + '\n[dynamics]\nduration = 1e300\n', 'simulated time 1e300 s')
scenario('nan-literal', sub('mud_density = 1200', 'mud_density = nan'), 'TOML nan literal')
scenario('nan-string', sub('wob = "40 kN"', 'wob = "NaN"'), 'NaN given as a string')
scenario('inf-string', sub('amplitude = "20 kN"', 'amplitude = "inf kN"'), 'infinity given as a string')
scenario('inf-literal', sub('frequency = 16', 'frequency = inf'), 'TOML inf literal')
scenario('nan-coulomb', sub('[hot]\n', '[friction]\ncoulomb_mu = nan\n\n[hot]\n'), 'NaN friction coefficient')
scenario('negative-length', sub('length = 100.0', 'length = -100.0'), 'negative section length')
scenario('zero-length', sub('length = 100.0', 'length = 0'), 'zero section length')
scenario('od-equals-id', sub('id = "3 in"', 'id = "5 in"'), 'inner diameter equal to the outer diameter')
scenario('od-below-id', sub('od = "5 in"\nid = "3 in"', 'od = "3 in"\nid = "5 in"'), 'inner diameter larger than the outer diameter')
scenario('zero-od', sub('od = "5 in"\nid = "3 in"', 'od = 0\nid = 0'), 'zero outer diameter')
scenario('zero-modulus', sub('id = "3 in"', 'id = "3 in"\nyoungs_modulus = 0'), "zero Young's modulus")
scenario('tiny-modulus', sub('id = "3 in"', 'id = "3 in"\nyoungs_modulus = "1 Pa"'), "Young's modulus of 1 Pa")
scenario('negative-mud-density', sub('mud_density = 1200', 'mud_density = -1200'), 'negative mud density')
scenario('negative-steel-density', sub('id = "3 in"', 'id = "3 in"\nsteel_density = -7850'), 'negative steel density')
scenario('mud-heavier-than-steel', sub('mud_density = 1200', 'mud_density = "9 g/cm3"'), 'mud heavier than steel')
scenario('zero-frequency', sub('frequency = 16', 'frequency = 0'), '0 Hz')
scenario('negative-frequency', sub('frequency = 16', 'frequency = "-16 Hz"'), 'negative frequency')
scenario('negative-amplitude', sub('amplitude = "20 kN"', 'amplitude = "-20 kN"'), 'negative amplitude')
scenario('hot-below-bit', sub('placement = 100.3', 'placement = -10'), 'HOT placed below the bit (negative placement)')
scenario('hot-beyond-string', sub('placement = 100.3', 'placement = 5000'), 'HOT placed beyond the top of the string')
scenario('no-hot-section', sub('kind = "hot"', 'kind = "dp"'), 'no section of kind hot')
scenario('bad-kind', sub('kind = "hwdp"', 'kind = "banana"'), 'unknown section kind')
scenario('rest-not-top', sub('length = 100.0', 'length = "rest"'), '"rest" on a section that is not the top one')
scenario('empty-string', BASE[:BASE.index('[[string]]')] + BASE[BASE.index('[fluid]'):].replace('placement = 100.3', ''), 'no [[string]] sections')
scenario('md-not-increasing', sub('[1000.0, 60.0, 0.0],', '[400.0, 60.0, 0.0],'), 'survey MD not increasing')
scenario('inclination-190', sub('[1000.0, 60.0, 0.0],', '[1000.0, 190.0, 0.0],'), 'inclination 190 degrees')
scenario('station-arity', sub('[1000.0, 60.0, 0.0],', '[1000.0, 60.0],'), 'a station with two values')
scenario('station-text', sub('[1000.0, 60.0, 0.0],', '[1000.0, "sixty", 0.0],'), 'text in a station')
scenario('single-station', sub('''stations = [
    [0.0, 0.0, 0.0],
    [500.0, 0.0, 0.0],
    [1000.0, 60.0, 0.0],
    [1500.0, 90.0, 0.0],
    [2000.0, 90.0, 0.0],
]''', 'stations = [[0.0, 0.0, 0.0]]'), 'a survey of one station')
scenario('string-longer-than-survey', sub('bit_md = 1800.0', 'bit_md = 2500.0'), 'bit deeper than the last survey station')
scenario('rop-bare-number', sub('rop = "12 m/h"', 'rop = 12'), 'ROP as a bare number (m/s in SI)')
scenario('courant-above-1', BASE + '\n[dynamics]\ncourant = 1.5\n', 'Courant factor above the stability limit')
scenario('survey-csv-and-stations', sub('[survey]\n', '[survey]\ncsv = "x.csv"\n'), 'both csv and stations')
scenario('bad-name', sub('name = "corpus-base"', 'name = "../../etc"'), 'a name that would leave the report folder')
scenario('deep-nesting', 'x = ' + '[' * 5000 + ']' * 5000 + '\n', 'arrays nested 5000 deep')
scenario('long-line', 'name = "' + 'a' * 200000 + '"\n', 'a 200 kB key value, nothing else')
scenario('recommendations-zero', BASE + '\n[optimize.uncertainty]\nrecommendations = 0\n', 'zero recommendations to re-evaluate: was silently raised to 1 (issue 14)')
scenario('dt-unstable', BASE + '\n[dynamics]\ndt = 0.01\n', 'a fixed time step far above the stability bound (issue 14)')

# tortuosity (issue 29 item 6): the table follows the inline stations
def tortuous(name, table, comment):
    scenario(name, sub('    [2000.0, 90.0, 0.0],\n]\n', '    [2000.0, 90.0, 0.0],\n]\n\n[survey.tortuosity]\n' + table + '\n'), comment)
tortuous('tortuosity-negative', 'amplitude_deg = -0.5', 'a negative tortuosity amplitude')
tortuous('tortuosity-above-10', 'amplitude_deg = 12.0', 'a tortuosity amplitude above 10 degrees')
tortuous('tortuosity-short-period', 'amplitude_deg = 1.0\nperiod = 1.0', 'a tortuosity period below the element length (5 m)')
tortuous('tortuosity-long-period', 'amplitude_deg = 1.0\nperiod = "2 km"', 'a tortuosity period above 1000 m')
tortuous('tortuosity-from-below-to', 'amplitude_deg = 1.0\nfrom = 1500.0\nto = 1500.0', 'a tortuosity interval with from = to')
tortuous('tortuosity-outside', 'amplitude_deg = 1.0\nto = 2500.0', 'a tortuosity interval beyond the survey')
tortuous('tortuosity-phase-nan', 'amplitude_deg = 1.0\nphase_deg = nan', 'a tortuosity phase that is not finite')

# --- survey CSV ----------------------------------------------------------------------------
def survey(name, csv, comment, csv_name=None):
    csv_name = csv_name or f'{name}.csv'
    if csv is not None:
        write(f'survey/{csv_name}', csv, comment)
    write(f'survey/{name}.toml', CSV_SCENARIO.replace('{csv}', csv_name), f'scenario reading {csv_name}')

GOOD = 'md,inc,azi\n0,0,0\n500,0,0\n1000,60,0\n1500,90,0\n2000,90,0\n'
survey('valid-csv', GOOD, 'control: a valid survey CSV')
survey('missing-columns', 'md,inc\n0,0\n500,0\n1000,60\n2000,90\n', 'no azimuth column')
survey('text-in-numbers', GOOD.replace('1000,60,0', '1000,sixty,0'), 'text in the inclination column')
survey('single-station', 'md,inc,azi\n0,0,0\n', 'one station only')
survey('header-only', 'md,inc,azi\n', 'a header and no rows')
write('survey/empty-csv.csv', '', None)
survey('empty-csv', None, None, 'empty-csv.csv')
survey('inclination-190-csv', GOOD.replace('1000,60,0', '1000,190,0'), 'inclination 190 degrees')
survey('md-decreasing', GOOD.replace('1000,60,0', '400,60,0'), 'MD going back')
survey('nan-csv', GOOD.replace('1000,60,0', '1000,NaN,0'), 'NaN in a number field')
survey('huge-csv', GOOD.replace('1000,60,0', '1e400,60,0'), 'a number beyond f64')
survey('short-row', GOOD.replace('1000,60,0', '1000,60'), 'a row with a missing field')
survey('unbalanced-quote', GOOD.replace('1000,60,0', '1000,"60,0'), 'an unclosed quote')
survey('missing-csv', None, None, 'no-such-survey.csv')
survey('binary-csv', None, None, '../binary/garbage.csv')
survey('nul-csv', None, None, '../binary/nul.csv')
survey('decimal-comma', 'md,inc,azi\n' + ''.join('%d,0,%d,0,0,0\n' % (md, inc) for md, inc in
        [(0, 0), (500, 0), (1000, 60), (1500, 90), (2000, 90)]), 'decimal commas in a comma-separated file (issue 14)')
survey('extra-field', GOOD.replace('1000,60,0', '1000,60,0,7'), 'a row with one field more than the header (issue 14)')

# --- hydraulics (issue 32): the base with a rheology and a bit, run by `hydraulics --flow` ---
HYD = sub('mud_density = 1200', 'mud_density = 1200\nfann_600 = 48\nfann_300 = 30\nfann_100 = 20\nfann_3 = 4') + '\n[bit]\nnozzles = "3x12"\n'
scenario('hyd-valid', HYD, 'control: a valid scenario with hydraulics (hydraulics must succeed)')
scenario('hyd-mud-zero', sub('mud_density = 1200', 'mud_density = 0', HYD), 'a mud density of 0 with hydraulics (the budget was NaN)')
scenario('hyd-pv-huge', sub('fann_600 = 48\nfann_300 = 30\nfann_100 = 20\nfann_3 = 4', 'plastic_viscosity = "1e300 cP"\nyield_point = "16 lbf/100ft2"', HYD), 'a plastic viscosity of 1e300 cP (the SPP was inf)')
scenario('hyd-datum-flow-tiny', HYD + '\n[surface]\npressure_drop = "0.7 MPa"\nflow_rate = "1e-300 L/s"\n', 'a surface datum flow of 1e-300 L/s (the SPP was inf)')
scenario('hyd-solid-pipe', sub('id = "4.276 in"', 'id = 0', HYD), 'the drill pipe solid (id = 0): it vanished from the budget')
scenario('hyd-motor-without-section', HYD + '\n[motor]\nno_load_pressure_drop = "1 MPa"\nno_load_flow_rate = "20 L/s"\ndifferential_pressure = "3 MPa"\nflow_range = ["15 L/s", "30 L/s"]\n', 'a [motor] sheet with no motor section (it was ignored)')
write('sweep/points-unknown-column.csv', 'amplitude_N,speed\n20000,3\n', 'a points file with an unknown column (was accepted)')

# --- sweep JSON lines (merge) --------------------------------------------------------------
def short_hash(text):
    """16 hex digits of SHA-256, as src/sweep/grid.rs computes point and grid ids."""
    return hashlib.sha256(text.encode()).hexdigest()[:16]

def point_id(scheme, amplitude, frequency, placement):
    bits = lambda x: '%016x' % struct.unpack('>Q', struct.pack('>d', x))[0]
    return short_hash('|'.join([scheme, bits(amplitude), bits(frequency), bits(placement)]))

# A real two-point grid (placement 100 and 200 m), so merge's row-against-grid checks pass.
IDS = [point_id('dr+dahl', 20000.0, 16.0, d) for d in (100.0, 200.0)]
HEADER = ('{"hotadvisor_sweep":1,"tool_version":"%s","scenario":"corpus-base","scenario_sha256":"%s",'
          '"grid":"scheme=dr+dahl,amplitude_N=20000,frequency_Hz=16,placement_m=100;200","grid_id":"'
          + short_hash(','.join(IDS)) + '","points":2,"shard":%s,"run":"reduced"}')
ROW = '{"index":%d,"point_id":"%s","scheme":"dr+dahl","amplitude_N":20000.0,"frequency_Hz":16.0,"placement_m":%s,"error":"not computed: corpus row"}'
VERSION = '0.1.0'
SHA_A = 'a' * 64
SHA_B = 'b' * 64
def jsonl(name, text, comment=None):
    write(f'sweep/{name}.jsonl', text, None)

jsonl('shard-1', HEADER % (VERSION, SHA_A, '"1/2"') + '\n' + ROW % (0, IDS[0], '100.0') + '\n')
jsonl('shard-2', HEADER % (VERSION, SHA_A, '"2/2"') + '\n' + ROW % (1, IDS[1], '200.0') + '\n')
jsonl('other-scenario', HEADER % (VERSION, SHA_B, '"2/2"') + '\n' + ROW % (1, IDS[1], '200.0') + '\n')
jsonl('corrupt-header', '{"hotadvisor_sweep":1,"tool_version":"0.1.0","scen\n' + ROW % (0, IDS[0], '100.0') + '\n')
jsonl('csv-not-jsonl', 'index,amplitude_N\n0,20000\n')
jsonl('empty', '')
jsonl('corrupt-row', HEADER % (VERSION, SHA_A, 'null') + '\n{"index":0,"point_id":\n' + ROW % (1, IDS[1], '200.0') + '\n')
jsonl('index-outside-grid', HEADER % (VERSION, SHA_A, 'null') + '\n' + ROW % (7, IDS[0], '100.0') + '\n')
jsonl('huge-number', HEADER % (VERSION, SHA_A, 'null') + '\n' + ROW % (0, IDS[0], '1e400') + '\n')
jsonl('format-2', HEADER.replace('"hotadvisor_sweep":1', '"hotadvisor_sweep":2') % (VERSION, SHA_A, 'null') + '\n')
# Rows edited so they are no longer points of the grid their header claims (issue 14).
SHARD_2 = HEADER % (VERSION, SHA_A, '"2/2"') + '\n'
jsonl('edited-placement', SHARD_2 + ROW % (1, IDS[1], '300.0') + '\n')
jsonl('zeroed-point-id', SHARD_2 + ROW % (1, '0' * 16, '200.0') + '\n')
jsonl('other-placement', SHARD_2 + ROW % (1, point_id('dr+dahl', 20000.0, 16.0, 300.0), '300.0') + '\n')
jsonl('extra-field', SHARD_2 + ROW.replace('{', '{"note":"x",', 1) % (1, IDS[1], '200.0') + '\n')
jsonl('grid-edited', (HEADER % (VERSION, SHA_A, '"2/2"')).replace('placement_m=100;200', 'placement_m=100;250') + '\n'
      + ROW % (1, IDS[1], '200.0') + '\n')
jsonl('conflict', HEADER % (VERSION, SHA_A, 'null') + '\n' + ROW.replace('corpus row', 'other') % (0, IDS[0], '100.0') + '\n')

# --- binary garbage ------------------------------------------------------------------------
rng = random.Random(7)
garbage = bytes(rng.randrange(256) for _ in range(4096))
os.makedirs(os.path.join(ROOT, 'binary'), exist_ok=True)
for name, data in [
    ('garbage.toml', garbage),
    ('garbage.csv', garbage),
    ('garbage.jsonl', garbage),
    ('nul.toml', b'name = "x"\n\x00\x00\x00\x00[survey]\n'),
    ('nul.csv', b'md,inc,azi\n0,0,0\n\x00\x00\x00,1,2\n2000,90,0\n'),
    ('invalid-utf8.toml', BASE.encode().replace(b'corpus-base', b'corpus-\xff\xfe-base')),
    ('utf16.toml', BASE.encode('utf-16')),
]:
    with open(os.path.join(ROOT, 'binary', name), 'wb') as f:
        f.write(data)
