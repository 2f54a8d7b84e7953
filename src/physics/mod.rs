//! Terramechanics and drive physics: soil, wheel–soil contact, closed-form metrics, motor.

pub mod bekker;
pub mod contact;
pub mod contact_table;
pub mod elastic;
pub mod motor;
pub mod quadrature;
mod rigid_quadrature;
pub mod soil;
mod table_memory;

pub use contact::{ContactAngles, Equilibrium, Wheel, WheelForces};
pub use contact_table::{ContactModel, ContactTable};
pub use elastic::WheelModel;
pub use motor::{Motor, MotorLaw};
pub use soil::{Soil, SoilEstimate};
