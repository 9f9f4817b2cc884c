-- A results store of schema version 1, as suffosion 0.1.0+e82808b wrote it: a 0.004-s run of
-- data/scenes/demo_sinkhole.toml, without pictures. Made with `sqlite3 store.sqlite .dump` (its time series left
-- out); the migration test builds a store from it.
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE runs (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL, kind TEXT NOT NULL,
        scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
        started TEXT NOT NULL, ended TEXT,
        status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
        reason TEXT, wall_s REAL, out_dir TEXT);
INSERT INTO runs VALUES(1,'demo_sinkhole','sinkhole',replace('# Resolved scene: every value used by the run, defaults filled in (suffosion)\n# bond strength C = 9.88135 N/m (from the cohesion number)\n[dem]\naverage_wall_velocity = true\ndamage_exponent = 2.0\ndamage_rate = 0.0\ndamage_threshold = 0.5\nfill_dead_ends = true\nfluid_force_relaxation = 1.0\nfriction = 0.5\nhydraulic_ratio = 0.80000000000000004\nmoment_arm = 0.0\nnormal_stiffness = 4000000.0\nrestitution = 0.29999999999999999\nstiffness_ratio = 0.25\nsubsteps = 2\ntime_step = 1.5e-05\n\n[fluid]\ndensity = 1000.0\ninlet_pressure = 1000.0\noutlet_pressure = 0.0\nramp_time = 0.02\nvelocity_scale = 0.5\nviscosity = 4.0000000000000003e-05\n\n[geometry]\nconduit_height = 0.014999999999999999\norifice = 0.01\nwall_thickness = 0.0030000000000000001\nwater_height = 0.012\n\n[lattice]\ninterpolated_bounce_back = false\nlattice_speed = 10.0\nmagic = 0.1875\nmax_compressibility = 0.050000000000000003\nmax_lattice_velocity = 0.10000000000000001\nnodes_per_diameter = 10.0\nprecision = ''double''\nraise_speed = false\nsmagorinsky = 0.0\n\n[output]\ncheckpoint_interval = 0.5\ninterval = 0.02\nkeep_final_state = true\npng = false\nseries_interval = 0.0050000000000000001\nvtk = false\n\n[physics]\nbonds = true\nfluid = true\n\n[run]\nduration = 0.0040000000000000001\n\n[sample]\ncohesion_number = 95.0\ndeposition_step = 1.5e-05\nheight = 0.029999999999999999\nlength = 0.059999999999999998\nmean_radius = 0.0015\nradius_spread = 0.20000000000000001\nseed = 1\nsolid_density = 2500.0\n\n[scene]\nkind = ''sinkhole''\nname = ''demo_sinkhole''\n','\n',char(10)),'883cd685ac300e1f','0.1.0+e82808b',1,'2026-12-24T04:58:26Z','2026-12-24T04:58:28Z','finished','',1.5252998859999999936,'/tmp/v1store/demo');
CREATE TABLE results (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL,
        PRIMARY KEY (run_id, key));
INSERT INTO results VALUES(1,'bond_strength_n_m',9.8813495481064030911);
INSERT INTO results VALUES(1,'bonds_broken',0.0);
INSERT INTO results VALUES(1,'bonds_initial',400.0);
INSERT INTO results VALUES(1,'damage_front_m',0.0);
INSERT INTO results VALUES(1,'eroded_mass_kg_m',0.0);
INSERT INTO results VALUES(1,'grains_final',205.0);
INSERT INTO results VALUES(1,'grains_initial',205.0);
INSERT INTO results VALUES(1,'simulated_s',0.0040200000000000001357);
INSERT INTO results VALUES(1,'surface_final_m',0.030409807593270051645);
INSERT INTO results VALUES(1,'surface_initial_m',0.030410547773023637735);
INSERT INTO results VALUES(1,'ageing_bonds_end',0.0);
INSERT INTO results VALUES(1,'broken_bond_max_m',0.0);
INSERT INTO results VALUES(1,'cavity_top_max_m',0.0);
INSERT INTO results VALUES(1,'damaged_zone_max_m',0.0);
INSERT INTO results VALUES(1,'lambda_from_bonds',1.0);
INSERT INTO results VALUES(1,'late_erosion_fraction',0.0);
INSERT INTO results VALUES(1,'regime_code',0.0);
INSERT INTO results VALUES(1,'regime_confidence',0.99950666666666498905);
INSERT INTO results VALUES(1,'rule_variants',12.0);
INSERT INTO results VALUES(1,'rule_variants_agreeing',12.0);
INSERT INTO results VALUES(1,'surface_drop_final_m',7.400000000025441782e-07);
CREATE TABLE timeseries (
        run_id INTEGER NOT NULL REFERENCES runs(id), time_s REAL NOT NULL, quantity TEXT NOT NULL, value REAL);
CREATE TABLE analyses (
        run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
        evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
INSERT INTO analyses VALUES(1,'stable cavity',0.99950666666666498905,'no grain was eroded: the cover held intact (a cavity of zero size; final surface drop 7.4e-07 m, highest broken bond 0 m; no bond near the orifice ages)','2026-12-24T04:58:28Z','no collapse');
CREATE TABLE run_params (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL NOT NULL,
        PRIMARY KEY (run_id, key));
INSERT INTO run_params VALUES(1,'dem.average_wall_velocity',1.0);
INSERT INTO run_params VALUES(1,'dem.damage_exponent',2.0);
INSERT INTO run_params VALUES(1,'dem.damage_rate',0.0);
INSERT INTO run_params VALUES(1,'dem.damage_threshold',0.5);
INSERT INTO run_params VALUES(1,'dem.fill_dead_ends',1.0);
INSERT INTO run_params VALUES(1,'dem.fluid_force_relaxation',1.0);
INSERT INTO run_params VALUES(1,'dem.friction',0.5);
INSERT INTO run_params VALUES(1,'dem.hydraulic_ratio',0.8000000000000000444);
INSERT INTO run_params VALUES(1,'dem.moment_arm',0.0);
INSERT INTO run_params VALUES(1,'dem.normal_stiffness',4000000.0);
INSERT INTO run_params VALUES(1,'dem.restitution',0.29999999999999998889);
INSERT INTO run_params VALUES(1,'dem.stiffness_ratio',0.25);
INSERT INTO run_params VALUES(1,'dem.substeps',2.0);
INSERT INTO run_params VALUES(1,'dem.time_step',1.5000000000000000379e-05);
INSERT INTO run_params VALUES(1,'fluid.density',1000.0);
INSERT INTO run_params VALUES(1,'fluid.inlet_pressure',1000.0);
INSERT INTO run_params VALUES(1,'fluid.outlet_pressure',0.0);
INSERT INTO run_params VALUES(1,'fluid.ramp_time',0.020000000000000000416);
INSERT INTO run_params VALUES(1,'fluid.velocity_scale',0.5);
INSERT INTO run_params VALUES(1,'fluid.viscosity',4.0000000000000003269e-05);
INSERT INTO run_params VALUES(1,'geometry.conduit_height',0.014999999999999999444);
INSERT INTO run_params VALUES(1,'geometry.orifice',0.010000000000000000208);
INSERT INTO run_params VALUES(1,'geometry.wall_thickness',0.0030000000000000000624);
INSERT INTO run_params VALUES(1,'geometry.water_height',0.012000000000000000249);
INSERT INTO run_params VALUES(1,'lattice.interpolated_bounce_back',0.0);
INSERT INTO run_params VALUES(1,'lattice.lattice_speed',10.0);
INSERT INTO run_params VALUES(1,'lattice.magic',0.1875);
INSERT INTO run_params VALUES(1,'lattice.max_compressibility',0.050000000000000002775);
INSERT INTO run_params VALUES(1,'lattice.max_lattice_velocity',0.10000000000000000555);
INSERT INTO run_params VALUES(1,'lattice.nodes_per_diameter',10.0);
INSERT INTO run_params VALUES(1,'lattice.raise_speed',0.0);
INSERT INTO run_params VALUES(1,'lattice.smagorinsky',0.0);
INSERT INTO run_params VALUES(1,'output.checkpoint_interval',0.5);
INSERT INTO run_params VALUES(1,'output.interval',0.020000000000000000416);
INSERT INTO run_params VALUES(1,'output.keep_final_state',1.0);
INSERT INTO run_params VALUES(1,'output.png',0.0);
INSERT INTO run_params VALUES(1,'output.series_interval',0.005000000000000000104);
INSERT INTO run_params VALUES(1,'output.vtk',0.0);
INSERT INTO run_params VALUES(1,'physics.bonds',1.0);
INSERT INTO run_params VALUES(1,'physics.fluid',1.0);
INSERT INTO run_params VALUES(1,'run.duration',0.0040000000000000000832);
INSERT INTO run_params VALUES(1,'sample.cohesion_number',95.0);
INSERT INTO run_params VALUES(1,'sample.deposition_step',1.5000000000000000379e-05);
INSERT INTO run_params VALUES(1,'sample.height',0.029999999999999998889);
INSERT INTO run_params VALUES(1,'sample.length',0.059999999999999997779);
INSERT INTO run_params VALUES(1,'sample.mean_radius',0.0015000000000000000312);
INSERT INTO run_params VALUES(1,'sample.radius_spread',0.2000000000000000111);
INSERT INTO run_params VALUES(1,'sample.seed',1.0);
INSERT INTO run_params VALUES(1,'sample.solid_density',2500.0);
CREATE TABLE sweeps (
        id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map')), name TEXT NOT NULL,
        vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
CREATE TABLE sweep_runs (
        sweep_id INTEGER NOT NULL REFERENCES sweeps(id), run_id INTEGER NOT NULL REFERENCES runs(id),
        point TEXT NOT NULL, PRIMARY KEY (sweep_id, run_id));
CREATE INDEX timeseries_run ON timeseries (run_id, quantity, time_s);
COMMIT;
PRAGMA user_version = 1;
