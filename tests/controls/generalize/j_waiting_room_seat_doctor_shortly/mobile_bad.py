def j_waiting_room_seat_doctor_shortly():
    """Says it but nods politely after each sentence (wrong: no head movement at all)."""
    say(text="Please take a seat.")
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="The doctor will see you shortly.")
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
