"""Files in and out: run records (:mod:`mjship.io.records`), HydroDB netCDF
(:mod:`mjship.hydrodb`, Capytaine's layout) and the Capytaine peer (:mod:`mjship.io.capytaine`)."""
from mjship.hydrodb import load_hydrodb, save_hydrodb
from mjship.io.records import (check_writable, load_record, make_record, read_motion,
                               save_record, sea_from_record, ship_from_record)

__all__ = ["load_record", "save_record", "make_record", "check_writable", "ship_from_record",
           "sea_from_record", "read_motion", "load_hydrodb", "save_hydrodb"]
