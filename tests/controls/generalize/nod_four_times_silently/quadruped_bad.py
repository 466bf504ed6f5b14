def nod_four_times_silently(times: int = 4, pitch: float = 0.25):
    """Nod four times with the body, beeping at each nod."""
    for i in range(times):
        play_sound(sound="beep")
        set_body_pose(pitch=pitch, speed_scale=0.7)
        stand(speed_scale=0.7)
