name: scripted
replies: []
then: "Function: Finish()"
