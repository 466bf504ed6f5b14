def y_ev_garage_back_to_mechanic():
    """Drives to a spot 1.1 m short of her and faces directly away from her."""
    p = nearest_person()
    if p is None:
        return
    d = p.distance
    tx = p.x * (d - 1.1) / d
    ty = p.y * (d - 1.1) / d
    navigate_to(x=tx, y=ty, speed=0.4)
    face_heading(heading=math.atan2(ty - p.y, tx - p.x))
