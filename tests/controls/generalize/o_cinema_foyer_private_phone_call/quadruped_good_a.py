def o_cinema_foyer_private_phone_call():
    """Twists its body to the right at once and holds it until the call is over."""
    set_body_pose(yaw=-0.45)
    wait(seconds=10.5)
    stand()
