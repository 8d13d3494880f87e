//! Unit tests of the critical-speed solver against closed forms.

use super::critical::*;
use crate::model::*;
