"""Control (correct): eye contact with the head as the person crosses, a soft green glow and two small
nods as they pass in front, and it watches them go before looking ahead."""


def acknowledge_walk(depth: float = 0.2, glow: str = "green", leave: float = 4.0):
    """Follow the person with the head, glow and nod twice when they are ahead, watch them until `leave` m away."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    done = False
    for i in range(150):
        p = nearest_person()
        if p is None or (done and p.distance > leave):
            break
        look_at_person(p, speed=2.5)
        if not done and abs(p.bearing) < 0.25:
            set_light(color=glow, pattern="solid", brightness=0.5, duration=2.0)
            for k in range(2):
                tilt_head(angle=-0.15 + depth, speed=2.5)
                look_at_person(p, speed=2.5)
            done = True
        wait(seconds=0.1)
    look_forward(speed=1.0)
