def wait_until_done_talking(quiet_s: float = 1.5, timeout: float = 30.0):
    """Wait until the person has talked and then been quiet for quiet_s seconds; return them or None."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return None

def y_tv_studio_cue_camera_left():
    """Keeps its eyes on her, and once she's done, looks left to the camera with a chime."""
    p = wait_until_done_talking(quiet_s=1.2)
    pan_head(angle=0.9, speed=1.0)
    play_sound(sound="chime")
    wait(seconds=1.5)
