def wait_until_round_the_corner(timeout: float = 25.0):
    """Wait until the person has turned the corner at the end of the lane (moved off sideways)."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            return
        wait(seconds=0.1)

def u_farmhouse_visitor_leaves_in_the_dark():
    """Glows orange from the start, turns to keep facing the visitor, and switches off after the corner."""
    set_leds(color="orange")
    for i in range(150):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            break
        if abs(p.bearing) > 0.2:
            face_person(person=p)
        wait(seconds=0.2)
    wait(seconds=0.5)
    leds_off()
    wait(seconds=0.5)
