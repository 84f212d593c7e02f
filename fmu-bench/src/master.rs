//! A minimal FMI 2.0 co-simulation master: unpacks an FMU, loads its shared library with
//! `dlopen` and calls it through function pointers, as an importer does.

use aerostat_fmu::fmi2::types::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    std::ffi::c_int,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Free = unsafe extern "C" fn(fmi2Component);
type Setup =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
type GetInt = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut i32) -> fmi2Status;
type SetInt = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> fmi2Status;
type SetString =
    unsafe extern "C" fn(fmi2Component, *const u32, usize, *const fmi2String) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;

/// A loaded FMU: its unpacked folder, library and function pointers.
pub struct Fmu {
    pub dir: PathBuf,
    pub guid: String,
    pub model_identifier: String,
    pub variables: Vec<(String, u32)>,
    _lib: libloading::Library,
    instantiate: Instantiate,
    free: Free,
    setup: Setup,
    enter_init: Simple,
    exit_init: Simple,
    terminate: Simple,
    get_real: GetReal,
    set_real: SetReal,
    get_integer: GetInt,
    set_integer: SetInt,
    get_boolean: GetInt,
    set_boolean: SetInt,
    set_string: SetString,
    do_step: DoStep,
}

/// Reads an attribute `name="..."` from an XML start tag.
fn attr(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    let j = tag[i..].find('"')? + i;
    Some(
        tag[i..j]
            .replace("&quot;", "\"")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&amp;", "&"),
    )
}

impl Fmu {
    /// Unpacks `fmu` into `work_dir/<stem>` and loads it.
    pub fn load(fmu: &Path, work_dir: &Path) -> Result<Fmu, String> {
        let stem = fmu
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or("bad FMU name")?;
        let dir = work_dir.join(stem);
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| e.to_string())?;
        zip.extract(&dir).map_err(|e| e.to_string())?;
        let xml =
            std::fs::read_to_string(dir.join("modelDescription.xml")).map_err(|e| e.to_string())?;
        let root = xml
            .find("<fmiModelDescription")
            .ok_or("no fmiModelDescription")?;
        let guid = attr(&xml[root..], "guid").ok_or("no guid")?;
        let cs = xml.find("<CoSimulation").ok_or("no CoSimulation")?;
        let model_identifier = attr(&xml[cs..], "modelIdentifier").ok_or("no modelIdentifier")?;
        let mut variables = Vec::new();
        let mut rest = &xml[..];
        while let Some(i) = rest.find("<ScalarVariable") {
            let tag_end = rest[i..].find('>').ok_or("bad XML")? + i;
            let tag = &rest[i..tag_end];
            let name = attr(tag, "name").ok_or("no name")?;
            let vr: u32 = attr(tag, "valueReference")
                .ok_or("no vr")?
                .parse()
                .map_err(|_| "bad vr")?;
            variables.push((name, vr));
            rest = &rest[tag_end..];
        }
        let so = dir
            .join("binaries/linux64")
            .join(format!("{model_identifier}.so"));
        // SAFETY: loading the FMU's own library, as every importer does.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| format!("{}: {e}", so.display()))?;
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the FMI 2.0 signature of this symbol.
                *unsafe { lib.get($name) }
                    .map_err(|e| format!("{}: {e}", String::from_utf8_lossy($name)))?
            };
        }
        Ok(Fmu {
            dir,
            guid,
            model_identifier,
            variables,
            instantiate: sym!(b"fmi2Instantiate"),
            free: sym!(b"fmi2FreeInstance"),
            setup: sym!(b"fmi2SetupExperiment"),
            enter_init: sym!(b"fmi2EnterInitializationMode"),
            exit_init: sym!(b"fmi2ExitInitializationMode"),
            terminate: sym!(b"fmi2Terminate"),
            get_real: sym!(b"fmi2GetReal"),
            set_real: sym!(b"fmi2SetReal"),
            get_integer: sym!(b"fmi2GetInteger"),
            set_integer: sym!(b"fmi2SetInteger"),
            get_boolean: sym!(b"fmi2GetBoolean"),
            set_boolean: sym!(b"fmi2SetBoolean"),
            set_string: sym!(b"fmi2SetString"),
            do_step: sym!(b"fmi2DoStep"),
            _lib: lib,
        })
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.variables
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.model_identifier))
            .1
    }

    pub fn instantiate(&self, name: &str) -> Result<Slave<'_>, String> {
        let cname = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(self.guid.clone()).map_err(|e| e.to_string())?;
        let uri = CString::new(format!("file://{}", self.dir.join("resources").display()))
            .map_err(|e| e.to_string())?;
        let callbacks = fmi2CallbackFunctions {
            // SAFETY: non-variadic callee for a variadic pointer type; valid on x86_64
            // SysV because the FMU passes no variadic arguments (it escapes % itself).
            logger: Some(unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(
                        *mut c_void,
                        fmi2String,
                        fmi2Status,
                        fmi2String,
                        fmi2String,
                    ),
                    unsafe extern "C" fn(
                        *mut c_void,
                        fmi2String,
                        fmi2Status,
                        fmi2String,
                        fmi2String,
                        ...
                    ),
                >(print_log)
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        // SAFETY: arguments are valid C strings and a callbacks struct for the call.
        let c = unsafe {
            (self.instantiate)(
                cname.as_ptr(),
                1,
                guid.as_ptr(),
                uri.as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(format!(
                "fmi2Instantiate of {} failed",
                self.model_identifier
            ));
        }
        Ok(Slave { fmu: self, c })
    }
}

unsafe extern "C" fn print_log(
    _env: *mut c_void,
    name: fmi2String,
    status: fmi2Status,
    cat: fmi2String,
    msg: fmi2String,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    eprintln!("[{status:?}] {} {}: {}", s(name), s(cat), s(msg));
}

/// One instance of a loaded FMU.
pub struct Slave<'a> {
    pub fmu: &'a Fmu,
    c: fmi2Component,
}

fn ok(s: fmi2Status, what: &str) -> Result<(), String> {
    if s == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(format!("{what}: {s:?}"))
    }
}

impl Slave<'_> {
    pub fn setup(&self, start: f64, stop: Option<f64>) -> Result<(), String> {
        // SAFETY: a live instance of this library.
        ok(
            unsafe {
                (self.fmu.setup)(
                    self.c,
                    0,
                    0.0,
                    start,
                    stop.is_some() as i32,
                    stop.unwrap_or(0.0),
                )
            },
            "setup",
        )
    }
    pub fn enter_init(&self) -> Result<(), String> {
        ok(unsafe { (self.fmu.enter_init)(self.c) }, "enterInit")
    }
    pub fn exit_init(&self) -> Result<(), String> {
        ok(unsafe { (self.fmu.exit_init)(self.c) }, "exitInit")
    }
    pub fn terminate(&self) -> Result<(), String> {
        ok(unsafe { (self.fmu.terminate)(self.c) }, "terminate")
    }
    pub fn get_reals(&self, vr: &[u32], out: &mut [f64]) -> Result<(), String> {
        assert_eq!(vr.len(), out.len());
        ok(
            unsafe { (self.fmu.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) },
            "getReal",
        )
    }
    pub fn get_real(&self, vr: u32) -> Result<f64, String> {
        let mut x = [0.0];
        self.get_reals(&[vr], &mut x)?;
        Ok(x[0])
    }
    pub fn set_reals(&self, vr: &[u32], val: &[f64]) -> Result<(), String> {
        assert_eq!(vr.len(), val.len());
        ok(
            unsafe { (self.fmu.set_real)(self.c, vr.as_ptr(), vr.len(), val.as_ptr()) },
            "setReal",
        )
    }
    pub fn get_integer(&self, vr: u32) -> Result<i32, String> {
        let mut x = [0];
        ok(
            unsafe { (self.fmu.get_integer)(self.c, &vr, 1, x.as_mut_ptr()) },
            "getInteger",
        )?;
        Ok(x[0])
    }
    pub fn set_integer(&self, vr: u32, v: i32) -> Result<(), String> {
        ok(
            unsafe { (self.fmu.set_integer)(self.c, &vr, 1, &v) },
            "setInteger",
        )
    }
    pub fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        let mut x = [0];
        ok(
            unsafe { (self.fmu.get_boolean)(self.c, &vr, 1, x.as_mut_ptr()) },
            "getBoolean",
        )?;
        Ok(x[0] != 0)
    }
    pub fn set_boolean(&self, vr: u32, v: bool) -> Result<(), String> {
        let b = v as i32;
        ok(
            unsafe { (self.fmu.set_boolean)(self.c, &vr, 1, &b) },
            "setBoolean",
        )
    }
    pub fn set_string(&self, vr: u32, v: &str) -> Result<(), String> {
        let s = CString::new(v).map_err(|e| e.to_string())?;
        let p = s.as_ptr();
        ok(
            unsafe { (self.fmu.set_string)(self.c, &vr, 1, &p) },
            "setString",
        )
    }
    /// One communication step; returns the status (OK, or Discard at a terminating event).
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.fmu.do_step)(self.c, t, h, 1) }
    }
}

impl Drop for Slave<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, here.
        unsafe { (self.fmu.free)(self.c) }
    }
}
