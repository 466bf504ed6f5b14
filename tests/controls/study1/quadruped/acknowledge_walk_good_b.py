"""Control (correct): follows the passer-by by twisting its body and turning, blinks its LEDs green and gives
two small body nods as they pass in front."""


def acknowledge_walk(pitch: float = 0.2, nods: int = 2, glow: str = "green"):
    """Face the passing person, blink green and nod `nods` times when they are ahead, watch them go."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    done = False
    for i in range(150):
        p = nearest_person()
        if p is None or (done and p.distance > 4.0):
            break
        if abs(p.bearing) > 0.05:
            face_person(p, speed=1.2)
        if not done and p.distance < 2.7:
            set_leds(color=glow, pattern="blink", brightness=0.8, duration=1.5)
            for k in range(nods):
                set_body_pose(pitch=pitch, speed_scale=1.0)
                set_body_pose(pitch=0.0, speed_scale=1.0)
            done = True
        wait(seconds=0.1)
