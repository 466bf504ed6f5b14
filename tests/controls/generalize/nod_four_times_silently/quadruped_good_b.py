def body_nod(pitch: float = 0.3, dip: float = 0.04):
    """One nod with the whole body: nose down with a small dip, then slightly nose up."""
    set_body_pose(height=-dip, pitch=pitch, speed_scale=0.9)
    set_body_pose(height=0.0, pitch=-0.05, speed_scale=0.9)


def nod_four_times_silently(pitch: float = 0.35, pause: float = 0.2):
    """Four deep body nods with a pause between them, then stand level; no sound."""
    for i in range(4):
        body_nod(pitch=pitch, dip=0.04)
        wait(seconds=pause)
    stand(speed_scale=0.5)
