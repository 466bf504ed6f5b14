def wait_until_round_the_corner(timeout: float = 25.0):
    """Wait until the person has turned the corner at the end of the lane (moved off sideways)."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            return
        wait(seconds=0.1)

def u_farmhouse_visitor_leaves_in_the_dark():
    """A warm yellow glow from the start, watching them down the lane, off a second after they turn the corner."""
    set_light(color="yellow", brightness=0.7)
    for i in range(150):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            break
        look_at_person(person=p)
        wait(seconds=0.1)
    wait(seconds=1.0)
    lights_off()
    wait(seconds=0.5)
