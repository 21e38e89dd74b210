name:	"x"
