PRAGMA user_version = 4;
-- Written by suffosion aa4d788: a one-seed ensemble of the dry demo scene, 10 ms (sqlite3 .dump).
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE runs (
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        name TEXT NOT NULL, kind TEXT NOT NULL,
        scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
        started TEXT NOT NULL, ended TEXT,
        status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
        reason TEXT, wall_s REAL, out_dir TEXT);
INSERT INTO runs VALUES(1,'demo_sinkhole','sinkhole',replace('# Resolved scene: every value used by the run, defaults filled in (suffosion)\n# bond strength C = 9.88135 N/m (from the cohesion number)\n[dem]\naverage_wall_velocity = true\ndamage_exponent = 2.0\ndamage_rate = 0.0\ndamage_threshold = 0.5\nfill_dead_ends = true\nfluid_force_relaxation = 1.0\nfriction = 0.5\nhydraulic_ratio = 0.80000000000000004\nmoment_arm = 0.0\nnormal_stiffness = 4000000.0\nrestitution = 0.29999999999999999\nstiffness_ratio = 0.25\nsubsteps = 2\ntime_step = 1.5e-05\n\n[fluid]\ndensity = 1000.0\ninlet_pressure = 1000.0\noutlet_pressure = 0.0\nramp_time = 0.02\nvelocity_scale = 0.5\nviscosity = 4.0000000000000003e-05\n\n[geometry]\nconduit_height = 0.014999999999999999\norifice = 0.01\nwall_thickness = 0.0030000000000000001\nwater_height = 0.012\n\n[lattice]\ninterpolated_bounce_back = false\nlattice_speed = 10.0\nmagic = 0.1875\nmax_compressibility = 0.050000000000000003\nmax_lattice_velocity = 0.10000000000000001\nnodes_per_diameter = 10.0\nprecision = ''double''\nraise_speed = false\nsmagorinsky = 0.0\n\n[output]\ncheckpoint_interval = 0.5\ninterval = 0.0\nkeep_final_state = true\npng = false\nseries_interval = 0.0050000000000000001\nvtk = false\n\n[physics]\nbonds = true\nfluid = false\n\n[run]\nduration = 0.01\n\n[sample]\ncohesion_number = 95.0\ndeposition_step = 1.5e-05\nheight = 0.029999999999999999\nlength = 0.059999999999999998\nmean_radius = 0.0015\nradius_spread = 0.20000000000000001\nseed = 1\nsolid_density = 2500.0\n\n[scene]\nkind = ''sinkhole''\nname = ''demo_sinkhole''\n','\n',char(10)),'c06af4c9a623527a','0.1.0+aa4d788',1,'2026-12-24T12:26:22Z','2026-12-24T12:26:22Z','finished','',0.017174625999999998393,'/tmp/s4/ens/seed_1');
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
INSERT INTO results VALUES(1,'simulated_s',0.010019999999999999393);
INSERT INTO results VALUES(1,'surface_final_m',0.03041048546106868769);
INSERT INTO results VALUES(1,'surface_initial_m',0.030410547773023637735);
INSERT INTO results VALUES(1,'ageing_bonds_end',0.0);
INSERT INTO results VALUES(1,'broken_bond_max_m',0.0);
INSERT INTO results VALUES(1,'cavity_top_max_m',0.0);
INSERT INTO results VALUES(1,'damaged_zone_max_m',0.0);
INSERT INTO results VALUES(1,'lambda_from_bonds',1.0);
INSERT INTO results VALUES(1,'late_erosion_fraction',0.0);
INSERT INTO results VALUES(1,'porosity',0.1951757812499999023);
INSERT INTO results VALUES(1,'regime_code',0.0);
INSERT INTO results VALUES(1,'regime_confidence',1.0);
INSERT INTO results VALUES(1,'rule_variants',12.0);
INSERT INTO results VALUES(1,'rule_variants_agreeing',12.0);
INSERT INTO results VALUES(1,'surface_drop_final_m',0.0);
INSERT INTO results VALUES(1,'trough_area_m2',0.0);
INSERT INTO results VALUES(1,'trough_depth_m',0.0);
INSERT INTO results VALUES(1,'trough_width_m',0.0);
INSERT INTO results VALUES(1,'trough_width_m_at_1_d',0.0);
INSERT INTO results VALUES(1,'trough_width_m_at_2_d',0.0);
INSERT INTO results VALUES(1,'trough_width_m_at_half_d',0.0);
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
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'surface_level_m',0.030409211999999997966);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'orifice_flux_m2_s',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'grain_kinetic_energy_j_m',8.8502882000000077985e-07);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'grains',205.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'wall_s',0.0081938209999999987026);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.0050099999999999996966,'bond_failure_rate_per_s',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'eroded_mass_kg_m',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'broken_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'surface_level_m',0.030410485000000000987);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'damage_front_m',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'orifice_flux_m2_s',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'grain_kinetic_energy_j_m',6.2618026000000042647e-07);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'grains',205.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'wall_s',0.016369656000000003259);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'ageing_bonds',0.0);
INSERT INTO timeseries VALUES(1,0.010019999999999999393,'bond_failure_rate_per_s',0.0);
CREATE TABLE analyses (
        run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
        evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
INSERT INTO analyses VALUES(1,'stable cavity',1.0,'no grain was eroded: the cover held intact (a cavity of zero size; final surface drop 0 m, highest broken bond 0 m; no bond near the orifice ages)','2026-12-24T12:26:23Z','no collapse');
CREATE TABLE run_params (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL NOT NULL, unit TEXT,
        PRIMARY KEY (run_id, key));
INSERT INTO run_params VALUES(1,'dem.average_wall_velocity',1.0,'bool');
INSERT INTO run_params VALUES(1,'dem.damage_exponent',2.0,'1');
INSERT INTO run_params VALUES(1,'dem.damage_rate',0.0,'1/s');
INSERT INTO run_params VALUES(1,'dem.damage_threshold',0.5,'1');
INSERT INTO run_params VALUES(1,'dem.fill_dead_ends',1.0,'bool');
INSERT INTO run_params VALUES(1,'dem.fluid_force_relaxation',1.0,'1');
INSERT INTO run_params VALUES(1,'dem.friction',0.5,'1');
INSERT INTO run_params VALUES(1,'dem.hydraulic_ratio',0.8000000000000000444,'1');
INSERT INTO run_params VALUES(1,'dem.moment_arm',0.0,'m');
INSERT INTO run_params VALUES(1,'dem.normal_stiffness',4000000.0,'N/m');
INSERT INTO run_params VALUES(1,'dem.restitution',0.29999999999999998889,'1');
INSERT INTO run_params VALUES(1,'dem.stiffness_ratio',0.25,'1');
INSERT INTO run_params VALUES(1,'dem.substeps',2.0,'1');
INSERT INTO run_params VALUES(1,'dem.time_step',1.5000000000000000379e-05,'s');
INSERT INTO run_params VALUES(1,'fluid.density',1000.0,'kg/m³');
INSERT INTO run_params VALUES(1,'fluid.inlet_pressure',1000.0,'Pa');
INSERT INTO run_params VALUES(1,'fluid.outlet_pressure',0.0,'Pa');
INSERT INTO run_params VALUES(1,'fluid.ramp_time',0.020000000000000000416,'s');
INSERT INTO run_params VALUES(1,'fluid.velocity_scale',0.5,'m/s');
INSERT INTO run_params VALUES(1,'fluid.viscosity',4.0000000000000003269e-05,'m²/s');
INSERT INTO run_params VALUES(1,'geometry.conduit_height',0.014999999999999999444,'m');
INSERT INTO run_params VALUES(1,'geometry.orifice',0.010000000000000000208,'m');
INSERT INTO run_params VALUES(1,'geometry.wall_thickness',0.0030000000000000000624,'m');
INSERT INTO run_params VALUES(1,'geometry.water_height',0.012000000000000000249,'m');
INSERT INTO run_params VALUES(1,'lattice.interpolated_bounce_back',0.0,'bool');
INSERT INTO run_params VALUES(1,'lattice.lattice_speed',10.0,'m/s');
INSERT INTO run_params VALUES(1,'lattice.magic',0.1875,'1');
INSERT INTO run_params VALUES(1,'lattice.max_compressibility',0.050000000000000002775,'1');
INSERT INTO run_params VALUES(1,'lattice.max_lattice_velocity',0.10000000000000000555,'1');
INSERT INTO run_params VALUES(1,'lattice.nodes_per_diameter',10.0,'1');
INSERT INTO run_params VALUES(1,'lattice.raise_speed',0.0,'bool');
INSERT INTO run_params VALUES(1,'lattice.smagorinsky',0.0,'1');
INSERT INTO run_params VALUES(1,'output.checkpoint_interval',0.5,'s');
INSERT INTO run_params VALUES(1,'output.interval',0.0,'s');
INSERT INTO run_params VALUES(1,'output.keep_final_state',1.0,'bool');
INSERT INTO run_params VALUES(1,'output.png',0.0,'bool');
INSERT INTO run_params VALUES(1,'output.series_interval',0.005000000000000000104,'s');
INSERT INTO run_params VALUES(1,'output.vtk',0.0,'bool');
INSERT INTO run_params VALUES(1,'physics.bonds',1.0,'bool');
INSERT INTO run_params VALUES(1,'physics.fluid',0.0,'bool');
INSERT INTO run_params VALUES(1,'run.duration',0.010000000000000000208,'s');
INSERT INTO run_params VALUES(1,'sample.cohesion_number',95.0,'1');
INSERT INTO run_params VALUES(1,'sample.deposition_step',1.5000000000000000379e-05,'s');
INSERT INTO run_params VALUES(1,'sample.height',0.029999999999999998889,'m');
INSERT INTO run_params VALUES(1,'sample.length',0.059999999999999997779,'m');
INSERT INTO run_params VALUES(1,'sample.mean_radius',0.0015000000000000000312,'m');
INSERT INTO run_params VALUES(1,'sample.radius_spread',0.2000000000000000111,'1');
INSERT INTO run_params VALUES(1,'sample.seed',1.0,'1');
INSERT INTO run_params VALUES(1,'sample.solid_density',2500.0,'kg/m³');
CREATE TABLE sweeps (
        id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map')), name TEXT NOT NULL,
        vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
INSERT INTO sweeps VALUES(1,'ensemble','demo_sinkhole','','/tmp/s4/ens','2026-12-24T12:26:22Z');
CREATE TABLE sweep_runs (
        sweep_id INTEGER NOT NULL REFERENCES sweeps(id), run_id INTEGER NOT NULL REFERENCES runs(id),
        point TEXT NOT NULL, PRIMARY KEY (sweep_id, run_id));
INSERT INTO sweep_runs VALUES(1,1,'');
CREATE TABLE run_files (
        run_id INTEGER NOT NULL REFERENCES runs(id), name TEXT NOT NULL, size INTEGER NOT NULL,
        hash TEXT NOT NULL, content BLOB NOT NULL, PRIMARY KEY (run_id, name));
INSERT INTO run_files VALUES(1,'profiles_across.csv',5586,'df1447d79d9bf245',X'789c95975b6edc300c45ffbb16d7d0c37a7835469a4c9a013a49914c8176f7b52492baf6380923203f997b2991a278e0ebf9725ade86bfcb65787bf9757e581e5fefeeafe797e7e1c7cbf3c3f2707a7e3b5fff2dbf4fafcbc50d6f7f5e1fefee4fcbd3e9fcf3e9ba5cbe99e1bb198d9b5d18cc18e394279fc2309535ae7f43fbd178eb026b532adadc94beaed1fba2f4364e267665ac51d3ec6c5ea57623357334b3cf2c9d5a506b6c282e57d7e81c1dc0c5103d6bbd6bdab6d9e04c595598f28cfbdb1a348572fac171525599e769fdb784342d6470be6665535963ca6dfb00e9d7544ad0b90861efb99e9c55a905acbbdce693ab9bb5a1452cf528216359634c4d0a31a756ce299623ec23fad0ab691d45b4a91e779f7a09c052db0e3ad125ed763719c29ab985a52a43f27e8db36e25c2dc82723b61955c2a256661a46ba79bc49cbc6da76769a083729930a7b5c69383fd7d0bdbf6fab8fac6b5b8a9b45839432e6bbd39bafa94fbdd1b430520e9b65675af6f354d12e6e6de0b1d5f006cefdc614ce3d7527b9252565cfd4db18c0f3688b2d52a713787b2c610dbf5f7bd23a553cfb393cd91ab0f17caf7b9ab51585b3293b2f5885cfd26a83753cf9c3a2fdddee6baf74c8fb33773f6d9e5db773c4f3c46e08524ae3b34a883ebe11797b83fb645b7b520244d74caf68e7783016f920683cc906d831aefa89160dc34e1dae8eb1aada5ddcd2c07a50996d3d45ee74e1a25208d441fe9c16f7b43c24dbbb900ef32f10382c1dd0abecf996731b0c01e36469d49b277434c98e9f150c9a9e6d9b5662bbd6bec5798840e0d9950afe2131a74944287825528d7100bf52a6e8181e91539835b7ea15a473174845d871dc00ce582341aeac75043870a6d68d0010e1c1acca15c013b94ab90870606df415374eea181e9178f9af4e0d20481fe70ba1301d1c01c3ce61b4d5a326c7068fc073c04838e8a606036de0e3f062388198f34558ff8086a152541af6225e8999835d3635e76b550f3a81d3a38c1a0c32718141005b50ea560500115f43aac7683c0b5d1e73dbc82410159507f8e5a102b800b6a0d7641ae832f189408b6ebfbfb1a82bb4387e0ae5722b81bb408ee0e1582bb5c87e0ae5722580c9f7e40a2560be0ee5001b8cbb500ee0e2580bb410b6071e800dce52a0077b912c0dda0fbf2448792c0dda024703768be4449ff15008b410b603130801933ef41580c9f7fa38258c960d12b192c7ad5576bd76bbe5d41ad45b018540816b516c162502258f45a04b34110dcf27d97c0a2571158d41a028b58456051eb082c722d81c5a021f07f3e193e6d');
INSERT INTO run_files VALUES(1,'profiles_column.csv',3113,'c127c2a6c6aaa4f0',X'789c8596db929b300c86effb2cd4e3f3e16998dd867699364927c94ddfbe3606218cac78f726d267212cfffff09aafd3f81cbea6f9d7d76bbc0ecffb9ff932fe7c7cfc78cdf7dbf079bf5dc6cb747bceaf7fe3dfe9315ef5f0f9b8ff9e6e2391fa2687ef524815b41b64f9db022e3401db12ba255443c8d41032b6846f09d712a625744b4844c06f11a5d156063b285396300680a5c20e685f96f00180e59922186563fe47a55ddda963c8cc606559905cde4524a5734ee6b2c76cac5b6d724bd69cba4a6bdba1165f9bdabbaac72b966c014e15ea407203d638155dd35e9d9f882ad9b29af6eab845f42e2c67722ebe5c10914c2a47a2dae2716dde95e5cfdbb5acdbb5f12aafe6e95ad5edf5bcd57922dad4ed525aaf1355dfd60a41fbe85422005f5fdfc590bc219e106a011b7459049074bd146629701a8fa9d74e46954fa3b4006f67d08d2d7748aa93e47018090f872d4d6b9a56248d0589c391a63d4d3b9a36344dbf3c16ed1a7e275d8455018714d7cb846785304ac628dd133342ba92460c276c8471f2de3156e408eb4a1d315dc12386933dc2bae247cc6601320b25995ea9be112066b3838c7666cb1a02c2565bf08b33f531c61c10b55a4439f172e83d8c318a9da2ed02e50fba51f9ce13a6b1870fa6b1872d4d6b9a56247d348d3d1c69dad3b4a36943d3f4cb1f4d6309bf370dc078d3008c360d48f74d0310c63480e14d0330de3436ec8d6900c69806308c6900c39b06608c6900138fb3eb94e24c0318ee1b0261bc7100c67d4f208c350ea0b66f8b75da3d8c358e8dea1907e477edfc07fdb254dc');
INSERT INTO run_files VALUES(1,'scene.resolved.toml',1454,'c06af4c9a623527a',X'789c65544d8fda3010bdfb5758da03bb52bb0596a86ca53df5de43af08598e3d21231c3bf2075dfe7dc7765820e4e699c97b6f3e9ff85f08ce9c40f3a0c0c22f0e27f0677e9226014f81eced99c71eb84ff61bd7d0c96462e01d1a433eb4fc39a4ae73019d7d614fbc759690a2077b883dffcd3ff8fbeb76bb7a6bf89f1f037feebc1b0a9a723de47fb84d430bfe85ed340c7b26895c1e40fc93c6881318a7309e0924fa044ccb21fbe07374166c24f3fa7579b17a19812ccbab25f61e42ef8c2ee68665c94283d402ac0e17d0ce24d4a2735e110618f9296396f5c15784d47954d33323f467ed297d54990d5db16e97f7df860d6e207542fa61d2639d1fa4112162d75908997a5383c9491a23c6f4c5b27e9f7decebbf1bd675c3426a438431a3ad59c401447e16e10d7c5f368ced4a6e7ba6c1865ac655e5446b208a91a843f270b5bb14678ea2500ea3c804f5bd6697be88a0a481a936270cca4d349bd75951de264107a0da447fde33457392308a1ef0d0c78abcdacc53771e3b5413f18a95a9883daae35446b22edf665c392c82bf475e13b9913112d89ed227ffe8e80d5ab42e596a7d2bd591623b6902b0295284114097f2501968a65015b8d5f66743cf4fa1dc506a852d9a9a390536f3dc4be805f266a609e841ba751a821849be4649a5027fa1272285a14ec942bbd41a58506b305c6556f1818452dd6c384e8228756aec982255bd07751c1d15409422d0964fedbb7b2ed91160141dda32b675b3cab68cf67025028f24f6fecf87f457ec14af9565bbb13f075461cff2a5b8dfc29b283a3634b7c9cbafbd2020b60b348a06f2f4d4eb21eaf5c857a6c98b0f631ec1ec98edc2ed303c6e98a9d7aab66fe6dcb201a4a5d5d3982e23b76a587d53e93d1d94ba920f8987697a181d58ba31d7355c37cbda977272f7ec8836072e02da231d2c6aac9565dd1674149db89aff034a8dc491');
INSERT INTO run_files VALUES(1,'timeseries.csv',320,'69506cc111f61ffc',X'789c558dfd6ec3200cc4ffefb3b0c890c0c8d358b43188858fc924ddfaf665c92675b264f974bf3b6f311336415c175a30bbd6700d98c595eb4a05afb52c4db49dbdbb1126ba53eae6e2b20b849e6bd9baac1c7decb64ffb3766d5eb02bb58708d85b678432ac4e1811f1d3d8c26be5c4a1deb25b184df273f1bbd8b696742761be12731b60b886306186192a0277b6aa1409fd7a57ba041be70302ba90e6d07ab4159abe80ddecf4ca7ad9c47abe45f5a02a87f5f267b769b4119694199d7b434a3998d3647fa09d3c95da0');
DELETE FROM sqlite_sequence;
INSERT INTO sqlite_sequence VALUES('runs',1);
CREATE INDEX timeseries_run ON timeseries (run_id, quantity, time_s);
COMMIT;
