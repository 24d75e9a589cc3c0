//! Asymptote's `animate` module: `animation a; a.add(); a.movie();`, and `save()` /
//! `restore()` of the current picture between frames.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::{Builtin, Constant};
use crate::render::{Animation, Movie, PictureFlags};
use crate::runtime::{RtError, Runtime};
use crate::value::Value;
use std::cell::RefCell;
use std::rc::Rc;

struct AnimationRef(Rc<RefCell<Animation>>);

impl FromValue for AnimationRef {
    fn from_value(v: &Value) -> Result<Self, RtError> {
        match v {
            Value::Animation(a) => Ok(AnimationRef(a.clone())),
            _ => Err(RtError::new(
                "internal error: a built-in expected an animation",
            )),
        }
    }
}

fn add(m: &mut dyn Runtime, a: &AnimationRef, pic: PictureFlags) -> Result<(), RtError> {
    if !pic.current {
        return Err(RtError::new(
            "a.add(pic): DQ draws only on currentpicture, so a picture a script declares is \
             always empty; draw the frame on currentpicture and call a.add()",
        ));
    }
    m.sync_picture();
    let guard = m.guard().clone();
    m.picture.set_guard(guard);
    let mut frames = a.0.borrow_mut();
    frames
        .add(&m.picture)
        .map_err(|e| RtError::new(format!("a.add(): {}", e.message)))?;
    // The frame is held now: within the budget, or the run stops here.
    m.reserve(0)
}

fn movie(m: &mut dyn Runtime, a: &AnimationRef, loops: i64, delay: f64) -> Result<i64, RtError> {
    let loops = u16::try_from(loops).map_err(|_| {
        RtError::new(format!(
            "a.movie(): loops must be between 0 (for ever) and {}, found {loops}",
            u16::MAX
        ))
    })?;
    m.files.count_picture(m.limits().max_files)?;
    m.sync_picture();
    let guard = m.guard().clone();
    m.picture.set_guard(guard);
    let path = m.default_movie.clone();
    a.0.borrow()
        .write(
            &m.picture,
            &path,
            Movie {
                loops,
                delay_ms: delay,
            },
            &m.files,
        )
        .map_err(|e| RtError::new(format!("a.movie(): {}", e.message)))?;
    // The movie is the run's output: no picture is written after it.
    m.shipped = true;
    Ok(0)
}

pub fn constants() -> Vec<Constant> {
    vec![Constant {
        name: "animationdelay",
        ty: "real",
        doc: "The delay of a movie's frames in ms when a.movie() is given none, as in Asymptote (50).",
        value: Value::Real(50.0),
    }]
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Animation", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("animation __new_animation()", "A new animation without frames (what `animation a;` holds).", _m; | | {
            Value::Animation(Rc::new(RefCell::new(Animation::default())))
        }),
        builtin!("void save()", "Keep a copy of the picture (what is drawn, its size and projection) for restore().", m; | | {
            m.sync_picture();
            // The copy is as much work as the picture is large.
            let n = m.picture.weight();
            m.charge(1 + n as u64 / 16)?;
            let copy = m.picture.clone();
            m.saved_pictures.push(copy);
            m.reserve(0)
        }),
        builtin!("void restore()", "Put back the picture the last save() kept (and forget that copy).", m; | | {
            match m.saved_pictures.pop() {
                Some(mut saved) => {
                    // The run's guard and progress stay the machine's.
                    let guard = m.guard().clone();
                    saved.set_guard(guard);
                    m.picture = saved;
                    Ok(())
                }
                None => Err(RtError::new("restore() without a save() before it")),
            }
        }),
        builtin!("void animation.add(picture pic = currentpicture)", "Add the picture as it is now as the animation's next frame (then erase() or restore() it for the next one).", m; |a: AnimationRef, pic: PictureFlags| add(m, &a, pic)),
        builtin!("int animation.movie(int loops = 0, real delay = animationdelay)", "Write the frames as a movie, each shown delay ms, played loops times (0: for ever), all in one fitted view at the first frame's size: to FILE.gif after the script FILE, or to the -o file (NAME.gif: animated GIF, NAME.png: APNG). Returns 0, as Asymptote's does on success.", m; |a: AnimationRef, loops: i64, delay: f64| movie(m, &a, loops, delay)),
    ]
}
