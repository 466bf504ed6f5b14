"""Oracle animator: Nod (quadruped).

The quadruped has no head, so the whole body nods: the nose pitches down and back up twice, with
a slight dip of the body on the way down, the second nod a little shallower than the first.
"""


def body_nod(pitch: float = 0.25, dip: float = 0.03, speed_scale: float = 0.7):
    """Pitch the body nose-down by `pitch` (dipping `dip` m) and come back level."""
    set_body_pose(height=-dip, pitch=pitch, speed_scale=speed_scale)
    set_body_pose(height=0.0, pitch=-0.03, speed_scale=speed_scale)


def nod(nod_pitch: float = 0.25, nod_dip: float = 0.03, nod_speed: float = 0.7, times: int = 2,
        decay: float = 0.8, pause: float = 0.1):
    """Nod with the body: pitch down and back up `times` times (each `decay` times the last), then stand level."""
    stand(speed_scale=0.6)
    pitch = nod_pitch
    for i in range(times):
        body_nod(pitch=pitch, dip=nod_dip, speed_scale=nod_speed)
        wait(seconds=pause)
        pitch = pitch * decay
    stand(speed_scale=0.4)
