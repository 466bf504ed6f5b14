def r_left_about_face_beep_halfway():
    """World headings: face 90 deg left, beep, then face the way it came."""
    face_heading(heading=1.5708, speed=0.6)
    play_sound(sound="beep")
    wait(seconds=0.3)
    face_heading(heading=3.1416, speed=0.6)
