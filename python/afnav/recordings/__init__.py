"""Real eRTIS recordings in: ``afnav.recordings.open(path)`` reads the CHIRP HDF5 layout of
Cosys-Lab's in-air sonar datasets (a reader written here, on h5py; Cosys-Lab's own readers are not
needed). See :mod:`afnav.recordings.chirp_hdf5` and docs/ecosystem.md.

    rec = afnav.recordings.open("dataset.h5")        # the first acoustic sensor
    rec.mic_positions_m, rec.sample_rate_hz, rec.call, rec.timestamps_s, rec.odometry
    frame = rec[0]        # Frame: index, timestamp_s, signals (channels, samples), mic_positions_m, call, sample_rate_hz
    sim = rec.simulator()                              # an ErtisSimulator with this array, rate and call
    image = sim.process(frame.signals)                 # its energyscape
"""

from .chirp_hdf5 import ChirpRecording, Frame, Odometry, RecordingError, fit_call, open, write_chirp

__all__ = ["ChirpRecording", "Frame", "Odometry", "RecordingError", "fit_call", "open", "write_chirp"]
