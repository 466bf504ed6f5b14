"""Control (correct): three quick nods, each with a small dip of the body, ending in a normal stance."""


def dip_nod(pitch: float = 0.25, dip: float = 0.05, speed_scale: float = 1.0):
    """One quick nod: nose down with the body dipping `dip` m, then level again."""
    set_body_pose(height=-dip, pitch=pitch, speed_scale=speed_scale)
    set_body_pose(height=0.0, pitch=0.0, speed_scale=speed_scale)


def nod(times: int = 3, pitch: float = 0.25, dip: float = 0.05):
    """Nod `times` times in quick succession, then stand normally."""
    for i in range(times):
        dip_nod(pitch=pitch, dip=dip, speed_scale=1.0)
    stand(speed_scale=0.5)
