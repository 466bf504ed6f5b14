"""Control (correct): turns on the spot to keep facing the passer-by and waves a front leg once as they pass
in front (no nod, no LEDs)."""


def acknowledge_walk(turn_speed: float = 1.2, wave_within: float = 2.8, leg: str = "right"):
    """Keep facing the passing person; when they come within `wave_within` m, wave a front leg once."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    waved = False
    for i in range(150):
        p = nearest_person()
        if p is None or (waved and p.distance > 4.2):
            break
        face_person(p, speed=turn_speed)
        if not waved and p.distance <= wave_within:
            wave_front_leg(leg=leg, times=1)
            waved = True
        wait(seconds=0.1)
