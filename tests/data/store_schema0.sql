-- A results store as suffosion wrote it before its schema had a version (user_version 0): a short run of
-- data/scenes/demo_sinkhole.toml (run.duration = 0.01) and one of traction_test.toml. Made with
-- `sqlite3 store.sqlite .dump`; the migration test builds a store from it.
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE runs (
      id INTEGER PRIMARY KEY,
      name TEXT NOT NULL, kind TEXT NOT NULL,
      scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
      started TEXT NOT NULL, ended TEXT,
      status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
      reason TEXT, wall_s REAL, out_dir TEXT);
INSERT INTO runs VALUES(1,'demo_sinkhole','sinkhole',replace('# Resolved scene: every value used by the run, defaults filled in (suffosion)\n# bond strength C = 9.88135 N/m (from the cohesion number)\n[dem]\naverage_wall_velocity = true\ndamage_exponent = 2.0\ndamage_rate = 0.0\ndamage_threshold = 0.5\nfill_dead_ends = true\nfluid_force_relaxation = 1.0\nfriction = 0.5\nhydraulic_ratio = 0.80000000000000004\nmoment_arm = 0.0\nnormal_stiffness = 4000000.0\nrestitution = 0.29999999999999999\nstiffness_ratio = 0.25\nsubsteps = 2\ntime_step = 1.5e-05\n\n[fluid]\ndensity = 1000.0\ninlet_pressure = 1000.0\noutlet_pressure = 0.0\nramp_time = 0.02\nvelocity_scale = 0.5\nviscosity = 4.0000000000000003e-05\n\n[geometry]\nconduit_height = 0.014999999999999999\norifice = 0.01\nwall_thickness = 0.0030000000000000001\nwater_height = 0.012\n\n[lattice]\ninterpolated_bounce_back = false\nlattice_speed = 10.0\nmagic = 0.1875\nmax_compressibility = 0.050000000000000003\nmax_lattice_velocity = 0.10000000000000001\nnodes_per_diameter = 10.0\nprecision = ''double''\nraise_speed = false\nsmagorinsky = 0.0\n\n[output]\ncheckpoint_interval = 0.5\ninterval = 0.02\nkeep_final_state = true\npng = true\nseries_interval = 0.0050000000000000001\nvtk = true\n\n[physics]\nbonds = true\nfluid = true\n\n[run]\nduration = 0.01\n\n[sample]\ncohesion_number = 95.0\ndeposition_step = 1.5e-05\nheight = 0.029999999999999999\nlength = 0.059999999999999998\nmean_radius = 0.0015\nradius_spread = 0.20000000000000001\nseed = 1\nsolid_density = 2500.0\n\n[scene]\nkind = ''sinkhole''\nname = ''demo_sinkhole''\n','\n',char(10)),'7d3f7b5a013936d7','0.1.0+6865b84-dirty',1,'2026-12-24T02:33:49Z','2026-12-24T02:33:50Z','finished','',0.05544761000000000134,'runs/short');
INSERT INTO runs VALUES(2,'traction_test','traction',replace('[scene]\nname = "traction_test"\nkind = "traction"\n\n[sample]\nlength = 0.04\nheight = 0.02\nmean_radius = 0.0015\nradius_spread = 0.2\nseed = 1\nbond_strength = 10\nfriction = 0.5\nnormal_stiffness = 4000000\ngrain_density = 2500\n\n[traction]\ngrip_width = 0.003\nwave_passes = 40\n','\n',char(10)),'480a661d2344d2f1','0.1.0+6865b84-dirty',1,'2026-12-24T02:33:50Z','2026-12-24T02:33:50Z','finished','',0.0051630699999999996388,'runs/traction');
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
INSERT INTO results VALUES(1,'simulated_s',0.010020000000000001127);
INSERT INTO results VALUES(1,'surface_final_m',0.030408369330971993932);
INSERT INTO results VALUES(1,'surface_initial_m',0.030410547773023637735);
INSERT INTO results VALUES(1,'ageing_bonds_end',0.0);
INSERT INTO results VALUES(1,'broken_bond_max_m',0.0);
INSERT INTO results VALUES(1,'cavity_top_max_m',0.0);
INSERT INTO results VALUES(1,'damaged_zone_max_m',0.0);
INSERT INTO results VALUES(1,'lambda_from_bonds',1.0);
INSERT INTO results VALUES(1,'late_erosion_fraction',0.0);
INSERT INTO results VALUES(1,'regime_code',0.0);
INSERT INTO results VALUES(1,'regime_confidence',0.99899733333333606832);
INSERT INTO results VALUES(1,'rule_variants',12.0);
INSERT INTO results VALUES(1,'rule_variants_agreeing',12.0);
INSERT INTO results VALUES(1,'surface_drop_final_m',1.503999999995925263e-06);
INSERT INTO results VALUES(2,'bonds',161.0);
INSERT INTO results VALUES(2,'grains',90.0);
INSERT INTO results VALUES(2,'kappa',0.53871975289063778191);
INSERT INTO results VALUES(2,'peak_displacement_m',2.3520000000000001816e-05);
INSERT INTO results VALUES(2,'peak_stress_pa',1795.7325096354591096);
CREATE TABLE timeseries (
      run_id INTEGER NOT NULL REFERENCES runs(id), time_s REAL NOT NULL, quantity TEXT NOT NULL, value REAL);
INSERT INTO timeseries VALUES(1,0.0,'eroded_mass_kg_m',0.0);
INSERT INTO timeseries VALUES(1,0.0,'broken_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.0,'surface_level_m',0.030410547999999999052);
INSERT INTO timeseries VALUES(1,0.0,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(1,0.0,'orifice_flux_m2_s',0.0);
INSERT INTO timeseries VALUES(1,0.0,'grain_kinetic_energy_j_m',0.0);
INSERT INTO timeseries VALUES(1,0.0,'grains',205.0);
INSERT INTO timeseries VALUES(1,0.0,'wall_s',0.0);
INSERT INTO timeseries VALUES(1,0.0,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.0,'bond_failure_rate_per_s',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'eroded_mass_kg_m',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'broken_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'surface_level_m',0.030409872999999996989);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'orifice_flux_m2_s',-1.6376323000000009124e-06);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'grain_kinetic_energy_j_m',3.2969955000000021479e-07);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'grains',205.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'wall_s',0.023229355999999999615);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'bond_failure_rate_per_s',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'eroded_mass_kg_m',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'broken_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'surface_level_m',0.030408369000000001064);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'orifice_flux_m2_s',1.6398733000000009388e-06);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'grain_kinetic_energy_j_m',2.5318709000000014378e-07);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'grains',205.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'wall_s',0.0415152000000000021);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'bond_failure_rate_per_s',0.0);
CREATE TABLE analyses (
      run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
      evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
INSERT INTO analyses VALUES(1,'stable cavity',0.99899733333333606832,'no grain was eroded: the cover held intact (a cavity of zero size; final surface drop 1.5e-06 m, highest broken bond 0 m; no bond near the orifice ages)','2026-12-24T02:33:50Z','no collapse');
CREATE INDEX timeseries_run ON timeseries (run_id, quantity, time_s);
COMMIT;
