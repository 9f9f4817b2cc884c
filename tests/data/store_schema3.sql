PRAGMA user_version = 3;
-- Written by suffosion afe9db7: a traction test run and a 5 ms demo sinkhole run.
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE runs (
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        name TEXT NOT NULL, kind TEXT NOT NULL,
        scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
        started TEXT NOT NULL, ended TEXT,
        status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
        reason TEXT, wall_s REAL, out_dir TEXT);
INSERT INTO runs VALUES(1,'traction_test','traction',replace('[sample]\nbond_strength = 10.0\nfriction = 0.5\ngrain_density = 2500.0\nheight = 0.02\nlength = 0.040000000000000001\nmean_radius = 0.0015\nnormal_stiffness = 4000000.0\nradius_spread = 0.20000000000000001\nseed = 1\n\n[scene]\nkind = ''traction''\nname = ''traction_test''\n\n[traction]\ngrip_width = 0.0030000000000000001\nwave_passes = 40.0\n','\n',char(10)),'93ba06bdb2673bfa','0.1.0+afe9db7',1,'2026-12-24T08:58:12Z','2026-12-24T08:58:12Z','finished','',0.0090672240000000004639,'/tmp/v3/traction');
INSERT INTO runs VALUES(2,'demo_sinkhole','sinkhole',replace('# Resolved scene: every value used by the run, defaults filled in (suffosion)\n# bond strength C = 9.88135 N/m (from the cohesion number)\n[dem]\naverage_wall_velocity = true\ndamage_exponent = 2.0\ndamage_rate = 0.0\ndamage_threshold = 0.5\nfill_dead_ends = true\nfluid_force_relaxation = 1.0\nfriction = 0.5\nhydraulic_ratio = 0.80000000000000004\nmoment_arm = 0.0\nnormal_stiffness = 4000000.0\nrestitution = 0.29999999999999999\nstiffness_ratio = 0.25\nsubsteps = 2\ntime_step = 1.5e-05\n\n[fluid]\ndensity = 1000.0\ninlet_pressure = 1000.0\noutlet_pressure = 0.0\nramp_time = 0.02\nvelocity_scale = 0.5\nviscosity = 4.0000000000000003e-05\n\n[geometry]\nconduit_height = 0.014999999999999999\norifice = 0.01\nwall_thickness = 0.0030000000000000001\nwater_height = 0.012\n\n[lattice]\ninterpolated_bounce_back = false\nlattice_speed = 10.0\nmagic = 0.1875\nmax_compressibility = 0.050000000000000003\nmax_lattice_velocity = 0.10000000000000001\nnodes_per_diameter = 10.0\nprecision = ''double''\nraise_speed = false\nsmagorinsky = 0.0\n\n[output]\ncheckpoint_interval = 0.5\ninterval = 0.02\nkeep_final_state = true\npng = true\nseries_interval = 0.0050000000000000001\nvtk = true\n\n[physics]\nbonds = true\nfluid = true\n\n[run]\nduration = 0.0050000000000000001\n\n[sample]\ncohesion_number = 95.0\ndeposition_step = 1.5e-05\nheight = 0.029999999999999999\nlength = 0.059999999999999998\nmean_radius = 0.0015\nradius_spread = 0.20000000000000001\nseed = 1\nsolid_density = 2500.0\n\n[scene]\nkind = ''sinkhole''\nname = ''demo_sinkhole''\n','\n',char(10)),'7e6dd8136fd83266','0.1.0+afe9db7',1,'2026-12-24T08:58:12Z','2026-12-24T08:58:14Z','finished','',2.0918563899999997879,'/tmp/v3/sink');
CREATE TABLE results (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL,
        PRIMARY KEY (run_id, key));
INSERT INTO results VALUES(1,'bonds',161.0);
INSERT INTO results VALUES(1,'grains',90.0);
INSERT INTO results VALUES(1,'kappa',0.53871975289063778191);
INSERT INTO results VALUES(1,'peak_displacement_m',2.3520000000000001816e-05);
INSERT INTO results VALUES(1,'peak_stress_pa',1795.7325096354591096);
INSERT INTO results VALUES(2,'bond_strength_n_m',9.8813495481064030911);
INSERT INTO results VALUES(2,'bonds_broken',0.0);
INSERT INTO results VALUES(2,'bonds_initial',400.0);
INSERT INTO results VALUES(2,'damage_front_m',0.0);
INSERT INTO results VALUES(2,'eroded_mass_kg_m',0.0);
INSERT INTO results VALUES(2,'grains_final',205.0);
INSERT INTO results VALUES(2,'grains_initial',205.0);
INSERT INTO results VALUES(2,'simulated_s',0.0050100000000000005639);
INSERT INTO results VALUES(2,'surface_final_m',0.030409872949282452242);
INSERT INTO results VALUES(2,'surface_initial_m',0.030410547773023637735);
INSERT INTO results VALUES(2,'ageing_bonds_end',0.0);
INSERT INTO results VALUES(2,'broken_bond_max_m',0.0);
INSERT INTO results VALUES(2,'cavity_top_max_m',0.0);
INSERT INTO results VALUES(2,'damaged_zone_max_m',0.0);
INSERT INTO results VALUES(2,'lambda_from_bonds',1.0);
INSERT INTO results VALUES(2,'late_erosion_fraction',0.0);
INSERT INTO results VALUES(2,'porosity',0.1951757812499999023);
INSERT INTO results VALUES(2,'regime_code',0.0);
INSERT INTO results VALUES(2,'regime_confidence',0.99954999999999860627);
INSERT INTO results VALUES(2,'rule_variants',12.0);
INSERT INTO results VALUES(2,'rule_variants_agreeing',12.0);
INSERT INTO results VALUES(2,'surface_drop_final_m',6.7500000000206283878e-07);
INSERT INTO results VALUES(2,'trough_area_m2',0.0);
INSERT INTO results VALUES(2,'trough_depth_m',0.0);
INSERT INTO results VALUES(2,'trough_width_m',0.0);
INSERT INTO results VALUES(2,'trough_width_m_at_1_d',0.0);
INSERT INTO results VALUES(2,'trough_width_m_at_2_d',0.0);
INSERT INTO results VALUES(2,'trough_width_m_at_half_d',0.0);
CREATE TABLE timeseries (
        run_id INTEGER NOT NULL REFERENCES runs(id), time_s REAL NOT NULL, quantity TEXT NOT NULL, value REAL);
INSERT INTO timeseries VALUES(2,0.0,'eroded_mass_kg_m',0.0);
INSERT INTO timeseries VALUES(2,0.0,'broken_bonds',0.0);
INSERT INTO timeseries VALUES(2,0.0,'surface_level_m',0.030410547999999999052);
INSERT INTO timeseries VALUES(2,0.0,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(2,0.0,'orifice_flux_m2_s',0.0);
INSERT INTO timeseries VALUES(2,0.0,'grain_kinetic_energy_j_m',0.0);
INSERT INTO timeseries VALUES(2,0.0,'grains',205.0);
INSERT INTO timeseries VALUES(2,0.0,'wall_s',0.0);
INSERT INTO timeseries VALUES(2,0.0,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(2,0.0,'bond_failure_rate_per_s',0.0);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'eroded_mass_kg_m',0.0);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'broken_bonds',0.0);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'surface_level_m',0.030409872999999996989);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'orifice_flux_m2_s',-1.6376323000000009124e-06);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'grain_kinetic_energy_j_m',3.2969955000000021479e-07);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'grains',205.0);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'wall_s',2.0116558999999991641);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(2,0.0050099999999999996966,'bond_failure_rate_per_s',0.0);
CREATE TABLE analyses (
        run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
        evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
INSERT INTO analyses VALUES(2,'stable cavity',0.99954999999999860627,'no grain was eroded: the cover held intact (a cavity of zero size; final surface drop 6.75e-07 m, highest broken bond 0 m; no bond near the orifice ages)','2026-12-24T08:58:14Z','no collapse');
CREATE TABLE run_params (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL NOT NULL, unit TEXT,
        PRIMARY KEY (run_id, key));
INSERT INTO run_params VALUES(1,'sample.bond_strength',10.0,'N/m');
INSERT INTO run_params VALUES(1,'sample.friction',0.5,'1');
INSERT INTO run_params VALUES(1,'sample.grain_density',2500.0,'kg/m³');
INSERT INTO run_params VALUES(1,'sample.height',0.020000000000000000416,'m');
INSERT INTO run_params VALUES(1,'sample.length',0.040000000000000000832,'m');
INSERT INTO run_params VALUES(1,'sample.mean_radius',0.0015000000000000000312,'m');
INSERT INTO run_params VALUES(1,'sample.normal_stiffness',4000000.0,'N/m');
INSERT INTO run_params VALUES(1,'sample.radius_spread',0.2000000000000000111,'1');
INSERT INTO run_params VALUES(1,'sample.seed',1.0,'1');
INSERT INTO run_params VALUES(1,'traction.grip_width',0.0030000000000000000624,'m');
INSERT INTO run_params VALUES(1,'traction.wave_passes',40.0,'1');
INSERT INTO run_params VALUES(2,'dem.average_wall_velocity',1.0,'bool');
INSERT INTO run_params VALUES(2,'dem.damage_exponent',2.0,'1');
INSERT INTO run_params VALUES(2,'dem.damage_rate',0.0,'1/s');
INSERT INTO run_params VALUES(2,'dem.damage_threshold',0.5,'1');
INSERT INTO run_params VALUES(2,'dem.fill_dead_ends',1.0,'bool');
INSERT INTO run_params VALUES(2,'dem.fluid_force_relaxation',1.0,'1');
INSERT INTO run_params VALUES(2,'dem.friction',0.5,'1');
INSERT INTO run_params VALUES(2,'dem.hydraulic_ratio',0.8000000000000000444,'1');
INSERT INTO run_params VALUES(2,'dem.moment_arm',0.0,'m');
INSERT INTO run_params VALUES(2,'dem.normal_stiffness',4000000.0,'N/m');
INSERT INTO run_params VALUES(2,'dem.restitution',0.29999999999999998889,'1');
INSERT INTO run_params VALUES(2,'dem.stiffness_ratio',0.25,'1');
INSERT INTO run_params VALUES(2,'dem.substeps',2.0,'1');
INSERT INTO run_params VALUES(2,'dem.time_step',1.5000000000000000379e-05,'s');
INSERT INTO run_params VALUES(2,'fluid.density',1000.0,'kg/m³');
INSERT INTO run_params VALUES(2,'fluid.inlet_pressure',1000.0,'Pa');
INSERT INTO run_params VALUES(2,'fluid.outlet_pressure',0.0,'Pa');
INSERT INTO run_params VALUES(2,'fluid.ramp_time',0.020000000000000000416,'s');
INSERT INTO run_params VALUES(2,'fluid.velocity_scale',0.5,'m/s');
INSERT INTO run_params VALUES(2,'fluid.viscosity',4.0000000000000003269e-05,'m²/s');
INSERT INTO run_params VALUES(2,'geometry.conduit_height',0.014999999999999999444,'m');
INSERT INTO run_params VALUES(2,'geometry.orifice',0.010000000000000000208,'m');
INSERT INTO run_params VALUES(2,'geometry.wall_thickness',0.0030000000000000000624,'m');
INSERT INTO run_params VALUES(2,'geometry.water_height',0.012000000000000000249,'m');
INSERT INTO run_params VALUES(2,'lattice.interpolated_bounce_back',0.0,'bool');
INSERT INTO run_params VALUES(2,'lattice.lattice_speed',10.0,'m/s');
INSERT INTO run_params VALUES(2,'lattice.magic',0.1875,'1');
INSERT INTO run_params VALUES(2,'lattice.max_compressibility',0.050000000000000002775,'1');
INSERT INTO run_params VALUES(2,'lattice.max_lattice_velocity',0.10000000000000000555,'1');
INSERT INTO run_params VALUES(2,'lattice.nodes_per_diameter',10.0,'1');
INSERT INTO run_params VALUES(2,'lattice.raise_speed',0.0,'bool');
INSERT INTO run_params VALUES(2,'lattice.smagorinsky',0.0,'1');
INSERT INTO run_params VALUES(2,'output.checkpoint_interval',0.5,'s');
INSERT INTO run_params VALUES(2,'output.interval',0.020000000000000000416,'s');
INSERT INTO run_params VALUES(2,'output.keep_final_state',1.0,'bool');
INSERT INTO run_params VALUES(2,'output.png',1.0,'bool');
INSERT INTO run_params VALUES(2,'output.series_interval',0.005000000000000000104,'s');
INSERT INTO run_params VALUES(2,'output.vtk',1.0,'bool');
INSERT INTO run_params VALUES(2,'physics.bonds',1.0,'bool');
INSERT INTO run_params VALUES(2,'physics.fluid',1.0,'bool');
INSERT INTO run_params VALUES(2,'run.duration',0.005000000000000000104,'s');
INSERT INTO run_params VALUES(2,'sample.cohesion_number',95.0,'1');
INSERT INTO run_params VALUES(2,'sample.deposition_step',1.5000000000000000379e-05,'s');
INSERT INTO run_params VALUES(2,'sample.height',0.029999999999999998889,'m');
INSERT INTO run_params VALUES(2,'sample.length',0.059999999999999997779,'m');
INSERT INTO run_params VALUES(2,'sample.mean_radius',0.0015000000000000000312,'m');
INSERT INTO run_params VALUES(2,'sample.radius_spread',0.2000000000000000111,'1');
INSERT INTO run_params VALUES(2,'sample.seed',1.0,'1');
INSERT INTO run_params VALUES(2,'sample.solid_density',2500.0,'kg/m³');
CREATE TABLE sweeps (
        id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map')), name TEXT NOT NULL,
        vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
CREATE TABLE sweep_runs (
        sweep_id INTEGER NOT NULL REFERENCES sweeps(id), run_id INTEGER NOT NULL REFERENCES runs(id),
        point TEXT NOT NULL, PRIMARY KEY (sweep_id, run_id));
DELETE FROM sqlite_sequence;
INSERT INTO sqlite_sequence VALUES('runs',2);
CREATE INDEX timeseries_run ON timeseries (run_id, quantity, time_s);
COMMIT;
