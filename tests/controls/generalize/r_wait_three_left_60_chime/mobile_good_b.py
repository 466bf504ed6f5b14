def r_wait_three_left_60_chime():
    """Waits three seconds, starts the chime and turns to the world heading 60 deg left as it plays."""
    wait(seconds=3.0)
    play_sound(sound="chime")
    face_heading(heading=1.0472, speed=0.8)
