PRAGMA user_version = 2;
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE runs (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL, kind TEXT NOT NULL,
        scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
        started TEXT NOT NULL, ended TEXT,
        status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
        reason TEXT, wall_s REAL, out_dir TEXT);
INSERT INTO runs VALUES(1,'paper_cavity','assessment',replace('schema = "suffosion.site/1"\n[site]\nid = "paper_cavity"\n[cover]\nthickness_m = 0.135\nunit_weight_kn_m3 = 22.0\nporosity = 0.17\ngrain_diameter_mm = 3.0\ncohesion_kpa = 0.886\nfriction_angle_deg = 30.0\n[conduit]\nwidth_m = 0.045\n[hydrology]\nwater_table_depth_m = 0.0\n[[flood]]\nname = "P = 0.5 kPa"\npeak_head_m = 0.0509683995922528\n[assessment]\nsamples = 64\n\n# suffosion assess: site_file = /tmp/fx/site.toml\n# suffosion assess: command = suffosion assess /tmp/fx/site.toml --out /tmp/fx/a\n# suffosion assess: atlas = shipped\n# suffosion assess: atlas_hash = a8713932f52cae80\n# suffosion assess: survey_hash = none\n','\n',char(10)),'536a8d6a721b3757','0.1.0+06a57bf-dirty',1,'2026-12-24T07:00:16Z','2026-12-24T07:00:16Z','finished','',0.077353822000000002634,'/tmp/fx/a');
INSERT INTO runs VALUES(2,'paper_cavity','assessment',replace('schema = "suffosion.site/1"\n[site]\nid = "paper_cavity"\n[cover]\nthickness_m = 0.135\nunit_weight_kn_m3 = 22.0\nporosity = 0.17\ngrain_diameter_mm = 3.0\ncohesion_kpa = 0.886\nfriction_angle_deg = 30.0\n[conduit]\nwidth_m = 0.045\n[hydrology]\nwater_table_depth_m = 0.0\n[[flood]]\nname = "P = 0.5 kPa"\npeak_head_m = 0.0509683995922528\n[assessment]\nsamples = 64\n\n# suffosion assess: site_file = /tmp/fx/site.toml\n# suffosion assess: command = suffosion assess /tmp/fx/site.toml --out /tmp/fx/b\n# suffosion assess: atlas = shipped\n# suffosion assess: atlas_hash = a8713932f52cae80\n# suffosion assess: survey_hash = none\n','\n',char(10)),'632a59eff002604e','0.1.0+06a57bf-dirty',1,'2026-12-24T07:00:16Z','2026-12-24T07:00:16Z','finished','',0.084640970999999995405,'/tmp/fx/b');
CREATE TABLE results (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL,
        PRIMARY KEY (run_id, key));
INSERT INTO results VALUES(1,'convergence_1_seconds',0.076692756000000000815);
INSERT INTO results VALUES(1,'convergence_2_seconds',0.076773717000000005206);
INSERT INTO results VALUES(1,'convergence_3_seconds',0.076934886999999993473);
INSERT INTO results VALUES(1,'convergence_4_seconds',0.0772572180000000025);
INSERT INTO results VALUES(1,'paper_ph.flood_1.d_collapse_p50_m',0.25326445711160627816);
INSERT INTO results VALUES(1,'paper_ph.flood_1.in_domain_share',0.0);
INSERT INTO results VALUES(1,'paper_ph.flood_1.p_collapse',0.55579138143173067998);
INSERT INTO results VALUES(1,'paper_ph.flood_1.p_collapse_hi',0.79254647410127176954);
INSERT INTO results VALUES(1,'paper_ph.flood_1.p_collapse_lo',0.37797169156790877408);
INSERT INTO results VALUES(1,'paper_ph.flood_1.p_dropout',0.25145489740997828409);
INSERT INTO results VALUES(1,'paper_ph.flood_1.p_stable',0.44420861856826915348);
INSERT INTO results VALUES(1,'paper_ph.flood_1.p_subsidence',0.30433648402175206282);
INSERT INTO results VALUES(1,'similarity.flood_1.d_collapse_p50_m',0.26714229872740807847);
INSERT INTO results VALUES(1,'similarity.flood_1.in_domain_share',1.0);
INSERT INTO results VALUES(1,'similarity.flood_1.p_collapse',0.60966724753524814683);
INSERT INTO results VALUES(1,'similarity.flood_1.p_collapse_hi',0.8355069600318687506);
INSERT INTO results VALUES(1,'similarity.flood_1.p_collapse_lo',0.43933239458930434251);
INSERT INTO results VALUES(1,'similarity.flood_1.p_dropout',0.22896137911447664303);
INSERT INTO results VALUES(1,'similarity.flood_1.p_stable',0.39033275246475168662);
INSERT INTO results VALUES(1,'similarity.flood_1.p_subsidence',0.38070586842077219769);
INSERT INTO results VALUES(2,'convergence_1_seconds',0.083908447999999996591);
INSERT INTO results VALUES(2,'convergence_2_seconds',0.083989859999999999518);
INSERT INTO results VALUES(2,'convergence_3_seconds',0.084152912999999995857);
INSERT INTO results VALUES(2,'convergence_4_seconds',0.084541091999999998241);
INSERT INTO results VALUES(2,'paper_ph.flood_1.d_collapse_p50_m',0.25326445711160627816);
INSERT INTO results VALUES(2,'paper_ph.flood_1.in_domain_share',0.0);
INSERT INTO results VALUES(2,'paper_ph.flood_1.p_collapse',0.55579138143173067998);
INSERT INTO results VALUES(2,'paper_ph.flood_1.p_collapse_hi',0.79254647410127176954);
INSERT INTO results VALUES(2,'paper_ph.flood_1.p_collapse_lo',0.37797169156790877408);
INSERT INTO results VALUES(2,'paper_ph.flood_1.p_dropout',0.25145489740997828409);
INSERT INTO results VALUES(2,'paper_ph.flood_1.p_stable',0.44420861856826915348);
INSERT INTO results VALUES(2,'paper_ph.flood_1.p_subsidence',0.30433648402175206282);
INSERT INTO results VALUES(2,'similarity.flood_1.d_collapse_p50_m',0.26714229872740807847);
INSERT INTO results VALUES(2,'similarity.flood_1.in_domain_share',1.0);
INSERT INTO results VALUES(2,'similarity.flood_1.p_collapse',0.60966724753524814683);
INSERT INTO results VALUES(2,'similarity.flood_1.p_collapse_hi',0.8355069600318687506);
INSERT INTO results VALUES(2,'similarity.flood_1.p_collapse_lo',0.43933239458930434251);
INSERT INTO results VALUES(2,'similarity.flood_1.p_dropout',0.22896137911447664303);
INSERT INTO results VALUES(2,'similarity.flood_1.p_stable',0.39033275246475168662);
INSERT INTO results VALUES(2,'similarity.flood_1.p_subsidence',0.38070586842077219769);
CREATE TABLE timeseries (
        run_id INTEGER NOT NULL REFERENCES runs(id), time_s REAL NOT NULL, quantity TEXT NOT NULL, value REAL);
CREATE TABLE analyses (
        run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
        evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
CREATE TABLE run_params (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL NOT NULL, unit TEXT,
        PRIMARY KEY (run_id, key));
INSERT INTO run_params VALUES(1,'assessment.samples',64.0,NULL);
INSERT INTO run_params VALUES(1,'conduit.width_m',0.044999999999999998334,NULL);
INSERT INTO run_params VALUES(1,'cover.cohesion_kpa',0.88600000000000000976,NULL);
INSERT INTO run_params VALUES(1,'cover.friction_angle_deg',30.0,NULL);
INSERT INTO run_params VALUES(1,'cover.grain_diameter_mm',3.0,NULL);
INSERT INTO run_params VALUES(1,'cover.porosity',0.17000000000000001221,NULL);
INSERT INTO run_params VALUES(1,'cover.thickness_m',0.13500000000000000888,NULL);
INSERT INTO run_params VALUES(1,'cover.unit_weight_kn_m3',22.0,NULL);
INSERT INTO run_params VALUES(1,'flood[0].peak_head_m',0.050968399592252799923,NULL);
INSERT INTO run_params VALUES(1,'hydrology.water_table_depth_m',0.0,NULL);
INSERT INTO run_params VALUES(2,'assessment.samples',64.0,NULL);
INSERT INTO run_params VALUES(2,'conduit.width_m',0.044999999999999998334,NULL);
INSERT INTO run_params VALUES(2,'cover.cohesion_kpa',0.88600000000000000976,NULL);
INSERT INTO run_params VALUES(2,'cover.friction_angle_deg',30.0,NULL);
INSERT INTO run_params VALUES(2,'cover.grain_diameter_mm',3.0,NULL);
INSERT INTO run_params VALUES(2,'cover.porosity',0.17000000000000001221,NULL);
INSERT INTO run_params VALUES(2,'cover.thickness_m',0.13500000000000000888,NULL);
INSERT INTO run_params VALUES(2,'cover.unit_weight_kn_m3',22.0,NULL);
INSERT INTO run_params VALUES(2,'flood[0].peak_head_m',0.050968399592252799923,NULL);
INSERT INTO run_params VALUES(2,'hydrology.water_table_depth_m',0.0,NULL);
CREATE TABLE sweeps (
        id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map')), name TEXT NOT NULL,
        vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
CREATE TABLE sweep_runs (
        sweep_id INTEGER NOT NULL REFERENCES sweeps(id), run_id INTEGER NOT NULL REFERENCES runs(id),
        point TEXT NOT NULL, PRIMARY KEY (sweep_id, run_id));
CREATE INDEX timeseries_run ON timeseries (run_id, quantity, time_s);
COMMIT;
